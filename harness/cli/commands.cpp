#include "commands.hpp"

#include "did_you_mean.hpp"
#include "build/build_cache.hpp"
#include "files/text_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#ifndef GRADER_TOOLCHAIN_FILE
#error "GRADER_TOOLCHAIN_FILE must name the build's toolchain.json"
#endif

namespace grader::cli {

fs::path toolchain_path()
{
    char const* override_path = std::getenv("GRADER_TOOLCHAIN");
    return override_path && *override_path ? fs::path(override_path) : fs::path(GRADER_TOOLCHAIN_FILE);
}

Rubric load_rubric_or_default(const Toolchain& toolchain, const std::string& path)
{
    return load_rubric(path.empty() ? toolchain.repository / "grader.json" : fs::path(path));
}

void check_exercise_names(const Rubric& rubric, const std::vector<std::string>& names)
{
    std::vector<std::string> known;
    for (RubricExercise const& e : rubric.exercises)
        known.push_back(e.name);
    for (std::string const& name : names)
        if (!rubric.find(name))
            throw UsageError("--exercise " + name + ": not in " + rubric.path.string() + did_you_mean(name, known) +
                             "; it has " + listed(known));
}

void write_json(const fs::path& path, const nlohmann::ordered_json& j)
{
    write_text(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

bool can_draw_inputs(const Toolchain& toolchain)
{
    return std::all_of(toolchain.exercises.begin(), toolchain.exercises.end(),
                       [](auto const& e) { return !e.second.reference_program.empty(); });
}

void check_build_cache(const fs::path& folder, Isolation isolation)
{
    if (isolation == Isolation::none)
        throw UsageError("--cache " + folder.string() + ": a shared cache needs a sandbox. Unconfined (--sandbox off), "
                         "the students' code runs as you and could change what the cache gives the gradings after "
                         "it: grade with --sandbox auto, or leave out --cache (each grading then keeps its own)");
    try {
        BuildCache const cache(folder, "");
    } catch (std::exception const& e) {
        throw UsageError(std::string("--cache: ") + e.what());
    }
}

}  // namespace grader::cli
