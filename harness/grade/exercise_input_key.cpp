#include "exercise_input_key.hpp"

#include "batch/content_key.hpp"
#include "files/text_files.hpp"

#include <nlohmann/json.hpp>

namespace grader {

namespace fs = std::filesystem;

namespace {

// grader.json without the other exercises, nor what decides nothing of a grading
std::string rubric_part(const Rubric& rubric, const std::string& exercise)
{
    if (rubric.path.empty())
        return "";
    nlohmann::ordered_json part = nlohmann::ordered_json::parse(read_text(rubric.path));
    for (char const* nothing_graded : {"course", "description", "similarity"})
        part.erase(nothing_graded);
    nlohmann::ordered_json const own = part.contains("exercises") && part["exercises"].contains(exercise)
                                           ? part["exercises"][exercise]
                                           : nlohmann::ordered_json();
    part["exercises"] = {{exercise, own}};
    return part.dump();
}

std::string folder_key_if_any(const fs::path& folder)
{
    std::error_code ec;
    return !folder.empty() && fs::is_directory(folder, ec) ? folder_key(folder) : "(none)";
}

}  // namespace

std::string exercise_input_key(const Toolchain& toolchain, const ExerciseSpec& exercise, const Rubric& rubric,
                               const fs::path& source_dir, std::uint64_t seed, const std::string& isolation)
{
    ExerciseToolchain const& tools = toolchain.exercises.at(exercise.name);
    std::vector<fs::path> grader_parts = {"/proc/self/exe",
                                          toolchain.build_directory / "toolchain.json",
                                          tools.probe_library,
                                          tools.reference_program,
                                          tools.timed_reference_program,
                                          tools.reference_library,
                                          tools.prerequisite_client,
                                          tools.reference_observations,
                                          toolchain.prerequisite_server,
                                          toolchain.repository / "exercises" / (exercise.name + ".hpp")};
    std::vector<fs::path> handed_in;
    for (std::string const& file : exercise.submitted_files())
        handed_in.push_back(source_dir / file);
    for (std::string const& dependency : exercise.depends_on)
        if (ExerciseSpec const* spec = find_exercise(dependency))
            for (std::string const& file : spec->submitted_files())
                handed_in.push_back(source_dir / file);
    std::string const folders = folder_key_if_any(tools.reference_images) + folder_key_if_any(tools.reference_shaders) +
                                folder_key_if_any(toolchain.repository / "shaders");
    return text_key(exercise.name + "\n" + files_key(grader_parts) + "\n" + folders + "\n" +
                    rubric_part(rubric, exercise.name) + "\n" + isolation + "\n" + std::to_string(seed) + "\n" +
                    files_key(handed_in));
}

}  // namespace grader
