#include "toolchain.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace grader {

Toolchain load_toolchain(const std::filesystem::path& path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path.string() + ": missing; build the harness first (cmake --build build)");
    try {
        nlohmann::json const j = nlohmann::json::parse(in);
        Toolchain toolchain;
        toolchain.compiler = j.at("compiler").get<std::string>();
        toolchain.compile_flags = j.at("compile_flags").get<std::vector<std::string>>();
        toolchain.whole_library_compile_flags = j.at("whole_library_compile_flags").get<std::vector<std::string>>();
        toolchain.link_flags = j.at("link_flags").get<std::vector<std::string>>();
        if (std::ifstream names{j.value("quick_prelude_leaves_out", "")}) {
            auto left_out = std::make_shared<std::set<std::string>>();
            for (std::string name; std::getline(names, name);)
                if (!name.empty())
                    left_out->insert(name);
            if (!left_out->empty())
                toolchain.quick_prelude_leaves_out = left_out;
        }
        toolchain.repository = j.at("repository").get<std::string>();
        toolchain.png_module = j.at("png_module").get<std::string>();
        toolchain.compiler_preload = j.value("compiler_preload", "");
        if (!toolchain.compiler_preload.empty() && !std::filesystem::is_regular_file(toolchain.compiler_preload))
            toolchain.compiler_preload.clear();  // (the loader would say so in every compiler message)
        toolchain.loader_audit = j.value("loader_audit", "");
        if (!toolchain.loader_audit.empty() && !std::filesystem::is_regular_file(toolchain.loader_audit))
            toolchain.loader_audit.clear();  // (and in every GL program's)
        toolchain.build_directory = j.at("build_directory").get<std::string>();
        toolchain.prerequisite_server = j.value("prerequisite_server", "");
        for (std::string const& path : j.at("public_paths").get<std::vector<std::string>>())
            toolchain.public_paths.push_back(path);
        for (auto const& [name, e] : j.at("exercises").items()) {
            ExerciseToolchain& exercise = toolchain.exercises[name];
            exercise.probe_library = e.at("probe_library").get<std::string>();
            exercise.reference_library = e.value("reference_library", "");
            exercise.link_libraries = e.value("link_libraries", std::vector<std::string>{});
            exercise.reference_program = e.value("reference_program", "");
            exercise.timed_reference_program = e.value("timed_reference_program", "");
            exercise.prerequisite_client = e.value("prerequisite_client", "");
            exercise.reference_observations = e.value("reference_observations", "");
            exercise.reference_images = e.value("reference_images", "");
            exercise.reference_shaders = e.value("reference_shaders", "");
            if (!exercise.reference_library.empty() && !std::filesystem::exists(exercise.reference_library))
                exercise.reference_library.clear();
        }
        return toolchain;
    } catch (nlohmann::json::exception const& e) {
        throw std::runtime_error(path.string() + ": malformed (" + e.what() + "); reconfigure the build");
    }
}

}  // namespace grader
