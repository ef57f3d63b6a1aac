#include "view/graded_renders.hpp"

#include "catalog/catalog.hpp"
#include "images/png_files.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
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

std::string verdict_of(const nlohmann::json& test)
{
    std::string const verdict = fmt::format("{} {:g}/{:g}", test.value("status", ""), test.value("score", 0.0), test.value("max_score", 0.0));
    if (!test.contains("render"))
        return verdict;
    nlohmann::json const& render = test.at("render");
    return fmt::format("{}, {:.2f} % of the pixels fail", verdict, 100 * render.value("failing_fraction", 0.0));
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

    std::ifstream in(report_folder / "report.json");
    if (!in)
        throw std::runtime_error(fmt::format("the grader wrote no report (exit status {})", result.grader_status));
    nlohmann::json const report = nlohmann::json::parse(in, nullptr, false);
    if (report.is_discarded() || !report.contains("exercises"))
        throw std::runtime_error("the grader's report cannot be read");
    PngFiles const png(png_module);
    for (nlohmann::json const& graded : report.at("exercises"))
        for (nlohmann::json const& test : graded.value("tests", nlohmann::json::array())) {
            std::string const name = test.value("name", "");
            if (!is_render_test(name))
                continue;
            nlohmann::json const images = test.contains("render") ? test.at("render").value("images", nlohmann::json::object())
                                                                   : nlohmann::json::object();
            auto const file = [&](const char* which) { return fs::path(images.value(which, "")); };
            GradedRender render{name, verdict_of(test), image_or_empty(png, file("student")), image_or_empty(png, file("reference")),
                                image_or_empty(png, file("difference"))};
            if (!render.reference.width)
                render.reference = image_or_empty(png, reference_images / (name + ".png"));
            result.renders.push_back(std::move(render));
        }
    return result;
}

}  // namespace grader
