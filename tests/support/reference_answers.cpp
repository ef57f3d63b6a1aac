#include "reference_answers.hpp"

#include "cases/seed.hpp"
#include "support/grader_fixture.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace grader::testing {

ReferenceObservations reference_answers(const std::string& exercise, const std::string& seed)
{
    fs::path const file = fresh_folder("answers-" + exercise + "-" + seed) / "observations.jsonl";
    ExerciseToolchain const& tools = toolchain().exercises.at(exercise);
    std::string const command = fmt::format("'{}' --write-to '{}' --seed={} --shaders='{}' --all >/dev/null 2>&1",
                                            tools.reference_program.string(), file.string(), cases::seed_of(seed),
                                            tools.reference_shaders.string());
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    ReferenceObservations answers = load_reference_observations(file);
    fs::remove_all(file.parent_path());
    return answers;
}

bool differ(const nlohmann::json& a, const nlohmann::json& b)
{
    if (a.is_number() && b.is_number())
        return std::abs(a.get<double>() - b.get<double>()) > 1e-3 * (1 + std::abs(a.get<double>()));
    if (a.type() != b.type() || a.size() != b.size())
        return true;
    if (a.is_array()) {
        for (std::size_t k = 0; k < a.size(); ++k)
            if (differ(a[k], b[k]))
                return true;
        return false;
    }
    if (a.is_object()) {
        for (auto const& [key, value] : a.items())
            if (!b.contains(key) || differ(value, b[key]))
                return true;
        return false;
    }
    return a != b;
}

}  // namespace grader::testing
