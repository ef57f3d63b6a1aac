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

// the harness's own files, through their links (files_key reaches no file through a final link)
fs::path itself(const fs::path& path)
{
    std::error_code ec;
    fs::path const real = fs::canonical(path, ec);
    return ec ? path : real;
}

}  // namespace

std::string harness_key(const Toolchain& toolchain)
{
    nlohmann::json loaded = {{"compiler", toolchain.compiler.string()},         {"compile_flags", toolchain.compile_flags},
                             {"whole_library_compile_flags", toolchain.whole_library_compile_flags},
                             {"link_flags", toolchain.link_flags},              {"png_module", toolchain.png_module.string()},
                             {"prerequisite_server", toolchain.prerequisite_server.string()}};
    if (toolchain.quick_prelude_leaves_out)  // which prelude a file is compiled with first
        loaded["quick_prelude_leaves_out"] = *toolchain.quick_prelude_leaves_out;
    std::vector<fs::path> files = {itself("/proc/self/exe"), itself(toolchain.compiler), itself(toolchain.png_module),
                                   toolchain.prerequisite_server};
    std::string folders;
    for (auto const& [name, tools] : toolchain.exercises) {
        loaded["exercises"][name] = {tools.probe_library.string(),         tools.reference_program.string(),
                                     tools.timed_reference_program.string(), tools.reference_library.string(),
                                     tools.prerequisite_client.string(),     tools.reference_observations.string(),
                                     tools.reference_images.string(),        tools.reference_shaders.string(),
                                     tools.link_libraries};
        for (fs::path const& file : {tools.probe_library, tools.reference_program, tools.timed_reference_program,
                                     tools.reference_library, tools.prerequisite_client, tools.reference_observations})
            files.push_back(file);
        folders += name + ":" + folder_key_if_any(tools.reference_images) + folder_key_if_any(tools.reference_shaders) + "\n";
    }
    for (fs::path const& path : toolchain.public_paths)
        folders += path.string() + ":" + folder_key_if_any(path) + "\n";
    return text_key(loaded.dump() + "\n" + files_key(files) + "\n" + folders);
}

std::string exercise_input_key(const std::string& harness, const ExerciseSpec& exercise, const Rubric& rubric,
                               const fs::path& source_dir, std::uint64_t seed, const std::string& isolation)
{
    std::vector<fs::path> handed_in;
    for (std::string const& file : exercise.submitted_files())
        handed_in.push_back(source_dir / file);
    for (std::string const& dependency : exercise.depends_on)
        if (ExerciseSpec const* spec = find_exercise(dependency))
            for (std::string const& file : spec->submitted_files())
                handed_in.push_back(source_dir / file);
    std::string kinds;  // what files_key cannot tell apart: missing, empty, a link (which the build refuses)
    for (fs::path const& file : handed_in) {
        std::error_code ec;
        fs::file_status const status = fs::symlink_status(file, ec);
        kinds += fs::is_symlink(status) ? "link " : fs::is_regular_file(status) ? "file " : fs::exists(status) ? "other " : "none ";
    }
    return text_key(harness + "\n" + exercise.name + "\n" + rubric_part(rubric, exercise.name) + "\n" + isolation + "\n" +
                    std::to_string(seed) + "\n" + kinds + "\n" + files_key(handed_in));
}

}  // namespace grader
