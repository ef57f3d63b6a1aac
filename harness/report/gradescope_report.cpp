#include "reports.hpp"

#include "files/whole_file.hpp"
#include "observation/codec.hpp"
#include "report/page_template.hpp"
#include "report/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace grader {

namespace {

constexpr std::size_t inline_image_cap = 64 << 10;  // a render's PNG is 1 to 5 KB; a student's forged one, up to MBs

// A render test's output as HTML: its text, then its three images under their captions, inline as
// data URIs (Gradescope shows a test's output, no file of the results folder). None when the images
// were not written (grade without --out), or when one is over the cap (a program that wrote an
// image of its own, 4096 pixels wide: red team 20), and then `too_large` says so.
std::optional<std::string> render_output_html(const TestResult& test, const std::string& text, bool& too_large)
{
    if (!test.render)
        return std::nullopt;
    nlohmann::json images = nlohmann::json::array();
    auto const paths = image_paths(*test.render);
    for (int k = 0; k < 3; ++k) {
        std::optional<std::string> const png = paths[k]->empty() ? std::nullopt : read_whole_file(*paths[k]);
        if (!png)
            return std::nullopt;
        if (png->size() > inline_image_cap) {
            too_large = true;
            return std::nullopt;
        }
        images.push_back({{"caption", render_captions[k].caption}, {"src", "data:image/png;base64," + to_base64(*png)}});
    }
    return render_fragment(gradescope_render_template(), {{"output", text}, {"images", images}});
}

// The first lines of a build log, indented under its exercise's line.
std::string compiler_lines(const std::string& log)
{
    constexpr int most = 40;
    std::string out;
    int lines = 0;
    std::size_t at = 0;
    for (; at < log.size() && lines < most; ++lines) {
        std::size_t const end = std::min(log.find('\n', at), log.size());
        out += "    | " + log.substr(at, end - at) + "\n";
        at = end + 1;
    }
    if (at < log.size())
        out += "    | ...\n";
    return out;
}

}  // namespace

nlohmann::ordered_json gradescope_report(const Report& report)
{
    using ojson = nlohmann::ordered_json;
    ojson tests = ojson::array();
    std::string summary;
    for (std::string const& note : report.notes)
        summary += note + "\n";
    if (!report.seed.empty())
        summary += "The cases labelled \"drawn for you\" were drawn from " + report.seed + "\n";
    for (std::size_t e = 0; e < report.exercises.size(); ++e) {
        ExerciseResult const& exercise = report.exercises[e];
        // what a student sees: hidden tests count in no line of theirs
        double shown = 0, shown_max = 0;
        bool hidden = false;
        for (TestResult const& test : exercise.tests) {
            bool const secret = test.visibility == Visibility::hidden;
            hidden = hidden || secret;
            shown += secret ? 0 : test.score;
            shown_max += secret ? 0 : test.max_score;
        }
        summary += fmt::format("{}: {:g}/{:g}{}{}\n", exercise.name, shown, shown_max, hidden ? " and hidden tests" : "",
                               exercise.status == ExerciseStatus::graded ? "" : " (" + exercise.message + ")");
        if (did_not_build(exercise.status))  // the compiler's messages once, line and caret, as on the terminal
            summary += compiler_lines(exercise.build_log);
        for (std::size_t t = 0; t < exercise.tests.size(); ++t) {
            TestResult const& test = exercise.tests[t];
            std::string output = test.output;
            if (test.status != Status::passed && test.status != Status::failed)
                output = std::string(to_string(test.status)) + ": " + output;
            bool too_large = false;
            std::optional<std::string> const html = render_output_html(test, output, too_large);
            if (too_large)
                output += fmt::format("\n(its images are over {} KB each: not shown here)", inline_image_cap >> 10);
            tests.push_back({{"name", exercise.name + "." + test.name},
                             {"number", fmt::format("{}.{}", e + 1, t + 1)},
                             {"score", test.score},
                             {"max_score", test.max_score},
                             {"status", test.status == Status::passed ? "passed" : "failed"},
                             {"output", html ? *html : output},
                             {"output_format", html ? "html" : "text"},
                             {"visibility", to_string(test.visibility)}});
        }
    }
    return {{"score", report.score},
            {"execution_time", report.execution_time},
            {"output", summary},
            {"output_format", "text"},
            {"visibility", "visible"},
            {"stdout_visibility", "hidden"},
            {"tests", tests}};
}

}  // namespace grader
