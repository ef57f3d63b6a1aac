#include "exercise_tests.hpp"

#include <fmt/format.h>

namespace grader::testing {

std::string cpp(float x) { return fmt::format("{:.9e}f", x); }
std::string cpp(glm::vec2 v) { return fmt::format("glm::vec2({}, {})", cpp(v.x), cpp(v.y)); }
std::string cpp(glm::vec3 v) { return fmt::format("glm::vec3({}, {}, {})", cpp(v.x), cpp(v.y), cpp(v.z)); }
std::string cpp(glm::ivec2 v) { return fmt::format("glm::ivec2({}, {})", v.x, v.y); }
std::string cpp(glm::mat3 m) { return fmt::format("glm::mat3({}, {}, {})", cpp(m[0]), cpp(m[1]), cpp(m[2])); }
std::string glsl(const std::string& name, float x) { return fmt::format("abs({} - {:.9e}) < 1e-6", name, x); }
std::string glsl(const std::string& name, glm::vec2 v) { return fmt::format("distance({}, vec2({:.9e}, {:.9e})) < 1e-6", name, v.x, v.y); }
std::string glsl(const std::string& name, glm::vec3 v)
{
    return fmt::format("distance({}, vec3({:.9e}, {:.9e}, {:.9e})) < 1e-6", name, v.x, v.y, v.z);
}

std::string show(glm::vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

std::set<std::string> exercises_instantiating(const std::string& suite)
{
    std::set<std::string> found;
    ::testing::UnitTest const& unit = *::testing::UnitTest::GetInstance();
    std::string const ending = "/" + suite;
    for (int k = 0; k < unit.total_test_suite_count(); ++k) {
        std::string const name = unit.GetTestSuite(k)->name();
        if (name.size() > ending.size() && name.compare(name.size() - ending.size(), ending.size(), ending) == 0)
            found.insert(name.substr(0, name.size() - ending.size()));
    }
    return found;
}

}  // namespace grader::testing
