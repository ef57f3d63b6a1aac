#include "measure.hpp"

#include "build/build_shader_program.hpp"
#include "catalog/catalog.hpp"
#include "run/run_test_program.hpp"

namespace grader {

namespace fs = std::filesystem;

namespace {

Limits measurement_limits()
{
    Limits limits;
    limits.time_s = 120;
    limits.memory_mb = 4096;
    limits.output_kb = 64;
    return limits;
}

// How the charts run a program: the grader's measurements, on the machine as it is.
RunOptions unconfined(const std::vector<std::string>& arguments, const fs::path& work_dir,
                      const fs::path& prerequisite_server = {})
{
    RunOptions options;
    options.prerequisite_server = prerequisite_server;
    options.prerequisite_caller = "*";  // a measurement, not a grading: any call is answered
    options.arguments = arguments;
    options.environment = timed_graphics_environment(graphics_environment());  // frames are timed
    options.view.scratch = work_dir / "scratch";
    return options;
}

// The pseudo-test's observations, or why there are none.
std::optional<TestObservations> observe(const fs::path& program, const std::vector<std::string>& arguments,
                                        const std::string& pseudo_test, const fs::path& work_dir, std::string& problem,
                                        const fs::path& prerequisite_server = {})
{
    fs::create_directories(work_dir);
    ProgramRun const run = run_test_program(program, {pseudo_test}, measurement_limits(),
                                            unconfined(arguments, work_dir, prerequisite_server));
    TestRun const& test = run.tests.at(pseudo_test);
    if (test.outcome != TestRun::Outcome::completed) {
        problem = test.reason;
        return std::nullopt;
    }
    return test.observations;
}

}  // namespace

Measurer::Measurer(const Toolchain& toolchain, fs::path source_dir, fs::path work_dir)
    : toolchain_(toolchain), source_dir_(std::move(source_dir)), work_dir_(std::move(work_dir))
{
}

const BuildResult& Measurer::student_program(const std::string& exercise)
{
    auto const found = built_.find(exercise);
    if (found != built_.end())
        return found->second;
    ExerciseSpec const& spec = *find_exercise(exercise);
    fs::path const dir = work_dir_ / "student" / exercise;
    fs::create_directories(dir);
    RunOptions const running = unconfined({}, dir);
    // with the student's own files for the exercises it builds on, as a kit builds it: a chart
    // times the student's code as it runs, not through calls to the references' process (the
    // solution's scanline, which calls barycentric() per pixel, took minutes that way)
    Toolchain own = toolchain_;
    own.prerequisite_server.clear();
    BuildResult build = spec.language == Language::glsl
                            ? build_shader_program(toolchain_, spec, source_dir_, dir, measurement_limits(), running)
                            : build_test_program(own, spec, source_dir_, dir);
    if (spec.language == Language::cpp && build.ok() && !spec.shader_files.empty())
        check_student_shaders(spec, source_dir_, dir, measurement_limits(), build, running);
    return built_.emplace(exercise, std::move(build)).first->second;
}

Measurement Measurer::measure(const std::string& exercise, const std::string& pseudo_test)
{
    Measurement m;
    ExerciseToolchain const& tools = toolchain_.exercises.at(exercise);
    if (tools.reference_program.empty())
        m.reference_problem = "no reference solution (solutions/ is missing)";
    else
        m.reference = observe(tools.reference_program, {"--shaders=" + tools.reference_shaders.string()}, pseudo_test,
                              work_dir_ / "reference" / exercise, m.reference_problem);
    BuildResult const& build = student_program(exercise);
    if (!build.ok())
        m.student_problem = build.message;
    else {
        std::vector<std::string> arguments = build.run_arguments;
        arguments.push_back("--compare-shaders=" + tools.reference_shaders.string());  // timings beside the reference's
        m.student = observe(build.executable, arguments, pseudo_test, work_dir_ / "student" / exercise, m.student_problem,
                            build.prerequisite_server);
    }
    return m;
}

}  // namespace grader
