#include "view/graded_renders.hpp"

#include "catalog/catalog.hpp"
#include "images/png_files.hpp"
#include "report/report_json.hpp"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace grader {
namespace {

namespace fs = std::filesystem;

int run(std::vector<std::string> arguments)
{
    std::vector<char*> argv;
    for (std::string& a : arguments)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t const child = fork();
    if (child < 0)
        throw std::runtime_error(fmt::format("cannot start the grader: {}", std::strerror(errno)));
    if (child == 0) {
        execv(argv[0], argv.data());
        fmt::print(stderr, "grader view: cannot run {}: {}\n", argv[0], std::strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string verdict_of(const TestResult& test)
{
    std::string const verdict = fmt::format("{} {:g}/{:g}", to_string(test.status), test.score, test.max_score);
    if (!test.render)
        return verdict;
    return fmt::format("{}, {:.2f} % of the pixels fail", verdict, 100 * test.render->comparison.failing_fraction);
}

Image image_or_empty(const PngFiles& png, const fs::path& file)
{
    try {
        return file.empty() || !fs::is_regular_file(file) ? Image{} : png.read(file);
    } catch (std::exception const&) {
        return {};
    }
}

}  // namespace

GradedRenders grade_and_load_renders(const fs::path& grader, const std::string& exercise, const std::string& source,
                                     const fs::path& report_folder, const fs::path& reference_images, const fs::path& png_module)
{
    std::vector<std::string> arguments = {grader.string(), "grade", "--exercise", exercise, "--out", report_folder.string()};
    if (!source.empty())
        arguments.insert(arguments.end(), {"--source", source});
    GradedRenders result;
    result.grader_status = run(arguments);

    std::optional<Report> const report = read_report(report_folder / "report.json");  // throws, naming the key, if not one
    if (!report)
        throw std::runtime_error(fmt::format("the grader wrote no report (exit status {})", result.grader_status));
    PngFiles const png(png_module);
    for (ExerciseResult const& graded : report->exercises)
        for (TestResult const& test : graded.tests) {
            if (!is_render_test(test.name))
                continue;
            RenderOutcome const& images = test.render ? *test.render : RenderOutcome{};  // none: the program crashed
            GradedRender render{.test = test.name,
                                .verdict = verdict_of(test),
                                .student = image_or_empty(png, images.student_path),
                                .reference = image_or_empty(png, images.reference_path),
                                .difference = image_or_empty(png, images.difference_path)};
            if (!render.reference.width)
                render.reference = image_or_empty(png, reference_images / (test.name + ".png"));
            result.renders.push_back(std::move(render));
        }
    return result;
}

}  // namespace grader
