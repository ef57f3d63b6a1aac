#include "make_references.hpp"

#include "files/temporary_folder.hpp"

#include "catalog/catalog.hpp"
#include "images/png_files.hpp"
#include "run/run_test_program.hpp"

#include <cstdlib>
#include <stdexcept>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

ReferenceRun make_reference_images(const Toolchain& toolchain, const std::vector<std::string>& exercises,
                                   const fs::path& folder)
{
    PngFiles const png(toolchain.png_module);
    ReferenceRun result;
    TemporaryFolder const work("grader-references");
    fs::path const& work_dir = work.path();

    for (ExerciseSpec const& spec : catalog()) {
        if (!spec.has_render_tests() || (!exercises.empty() && std::find(exercises.begin(), exercises.end(), spec.name) == exercises.end()))
            continue;
        ExerciseToolchain const& tools = toolchain.exercises.at(spec.name);
        if (tools.reference_program.empty())
            throw std::runtime_error(spec.name + ": no reference solution to render (solutions/ is missing)");
        Limits limits;
        limits.time_s = 30;
        limits.memory_mb = 4096;
        RunOptions options;
        options.arguments = {"--shaders=" + tools.reference_shaders.string()};
        options.environment = timed_graphics_environment(graphics_environment());  // as the driver draws by default
        options.view.scratch = work_dir / "scratch";
        std::vector<std::string> tests = {"compile_shaders"};
        for (std::string const& test : spec.tests)
            if (is_render_test(test))
                tests.push_back(test);
        ProgramRun const run = run_test_program(tools.reference_program, tests, limits, options);
        TestRun const& compile = run.tests.at("compile_shaders");
        if (compile.outcome != TestRun::Outcome::completed || !compile.observations.values.count(0))
            throw std::runtime_error(spec.name + ": the reference program has no OpenGL context: " + compile.reason);
        result.renderer = compile.observations.values.at(0).value("renderer", "");
        for (std::string const& test : tests) {
            if (test == "compile_shaders")
                continue;
            TestRun const& t = run.tests.at(test);
            auto const value = t.observations.values.find(0);
            if (value == t.observations.values.end() || !value->second.is_object() || !value->second.contains("rgba"))
                continue;  // not a render
            if (t.outcome != TestRun::Outcome::completed)
                throw std::runtime_error(spec.name + "." + test + ": " + t.reason);
            Image const image = decode_image(value->second);
            fs::path const file = folder / spec.name / (test + ".png");
            bool const changed = !fs::exists(file) || !(png.read(file) == image);
            if (changed)
                png.write(file, image);
            result.images.push_back({spec.name, test, file, changed});
        }
    }
    return result;
}

}  // namespace grader
