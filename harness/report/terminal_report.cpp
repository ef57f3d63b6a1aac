#include "reports.hpp"

#include <fmt/color.h>
#include <fmt/format.h>

#include <algorithm>
#include <sstream>

namespace grader {

namespace {

std::string paint(const TerminalStyle& style, fmt::text_style text_style, const std::string& text)
{
    return style.color ? fmt::format(text_style, "{}", text) : text;
}

fmt::text_style status_style(Status status)
{
    switch (status) {
    case Status::passed: return fg(fmt::terminal_color::green);
    case Status::failed: return fg(fmt::terminal_color::red);
    default: return fg(fmt::terminal_color::magenta) | fmt::emphasis::bold;
    }
}

// Every block a student's code may have written into (its output, a test's message, the
// compiler's log, which quotes the student's lines), each line indented and printable.
std::string indent(const std::string& text, const std::string& prefix)
{
    std::istringstream lines(printable(text));
    std::string out;
    for (std::string line; std::getline(lines, line);)
        out += prefix + line + "\n";
    return out;
}

std::string score_text(double score, double max) { return fmt::format("{:.4g}/{:g}", score, max); }

// `text` indented, at most `most` of its lines (all when verbose); `budget` counts down the lines
// an exercise still may show. What is left out is said, with where to see it; once the budget is
// spent, a message shows its first line only (the count of its failed cases) and `cut` is set,
// for one line at the end of the exercise.
std::string indent_some(const std::string& text, const std::string& prefix, int most, int& budget, bool verbose,
                        bool& cut)
{
    std::string const all = indent(text, prefix);
    if (verbose)
        return all;
    if (budget <= 0) {
        std::size_t const first = all.find('\n');
        cut = cut || (first != std::string::npos && first + 1 < all.size());
        return first == std::string::npos ? all : all.substr(0, first + 1);
    }
    int const shown = std::min(most, budget);
    std::size_t end = 0;
    int lines = 0;
    while (lines < shown && end < all.size()) {
        end = all.find('\n', end) + 1;
        ++lines;
    }
    budget -= lines;
    long const left = std::count(all.begin() + long(end), all.end(), '\n');
    if (left == 0)
        return all;
    return all.substr(0, end) + fmt::format("{}... {} more line{} (-v shows them; so does the page)\n", prefix, left,
                                            left == 1 ? "" : "s");
}

}  // namespace

std::string printable(std::string text)
{
    for (std::size_t k = 0; k < text.size(); ++k) {
        unsigned char const c = static_cast<unsigned char>(text[k]);
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f)
            text[k] = '?';
        else if (c == 0xc2 && k + 1 < text.size() && static_cast<unsigned char>(text[k + 1]) >= 0x80 &&
                 static_cast<unsigned char>(text[k + 1]) <= 0x9f)  // U+0080..U+009F, C1: CSI among them
            text.replace(k, 2, "?");
    }
    return text;
}

void print_exercise_line(std::FILE* out, const ExerciseResult& e, const TerminalStyle& style)
{
    int passed = 0;
    for (TestResult const& t : e.tests)
        passed += t.status == Status::passed;
    bool const full = e.score == e.max_score;
    std::string const summary =
        (e.status == ExerciseStatus::graded ? fmt::format("{} of {} tests passed", passed, e.tests.size()) : e.message) +
        (e.kept_from_the_class ? " (kept: the stubs as handed out, graded once for the class)"
         : e.kept              ? " (kept: unchanged since the earlier report)"
                               : "");
    fmt::print(out, "{:<13} {} {}\n", e.name,
               paint(style, (full ? fg(fmt::terminal_color::green) : fg(fmt::terminal_color::red)) | fmt::emphasis::bold,
                     fmt::format("{:>7}", score_text(e.score, e.max_score))),
               printable(summary));
}

void print_terminal_report(std::FILE* out, const Report& report, const TerminalStyle& style)
{
    if (!report.seed.empty())
        fmt::print(out, "The cases labelled \"drawn for you\" were drawn from \"{}\"\n", printable(report.seed));
    if (style.summary) {
        for (ExerciseResult const& e : report.exercises)
            print_exercise_line(out, e, style);
        fmt::print(out, "{} {} in {:.1f} s\n", paint(style, fmt::emphasis::bold, "Total"),
                   paint(style, fmt::emphasis::bold, score_text(report.score, report.max_score)), report.execution_time);
        return;
    }
    for (ExerciseResult const& e : report.exercises) {
        fmt::print(out, "\n");
        print_exercise_line(out, e, style);
        int budget = exercise_lines_shown;
        bool cut = false;
        if (!e.reference_dependencies.empty()) {
            std::string deps;
            for (std::string const& d : e.reference_dependencies)
                deps += (deps.empty() ? "" : ", ") + d;
            bool const timed_own = std::any_of(e.tests.begin(), e.tests.end(), [](const TestResult& t) { return t.name == "speed"; });
            fmt::print(out, "    (the reference {} answered its calls, so a bug there costs no points here{})\n", deps,
                       timed_own ? " but in the speed test, which times your own" : "");
        }
        if (e.graphics)
            fmt::print(out, "    (OpenGL {} on {}, through {})\n", e.graphics->version, e.graphics->renderer, e.graphics->backend);
        for (std::string const& note : e.notes)
            fmt::print(out, "    note: {}\n", printable(note));
        if (did_not_build(e.status)) {
            fmt::print(out, "{}", indent_some(e.build_log, "    | ", exercise_lines_shown, budget, style.verbose, cut));
            continue;
        }
        bool const warned = std::any_of(e.diagnostics.begin(), e.diagnostics.end(),
                                        [](const Diagnostic& d) { return d.severity == "warning"; });
        if (warned)
            fmt::print(out, "  the compiler's warnings:\n{}", indent(e.build_log.substr(0, 3000), "    | "));
        for (TestResult const& t : e.tests) {
            if (t.status == Status::passed && !style.verbose)
                continue;
            std::string const mark = t.status == Status::passed ? "ok" : to_string(t.status);
            fmt::print(out, "  {} {} ({})\n", paint(style, status_style(t.status), fmt::format("{:>7}", mark)), t.name,
                       score_text(t.score, t.max_score));
            if (t.status != Status::passed || style.verbose)
                fmt::print(out, "{}", indent_some(t.output, "          ", message_lines_shown, budget, style.verbose, cut));
            if (t.render && !t.render->difference_path.empty() && t.status != Status::passed) {
                if (style.verbose || budget-- > 0)
                    fmt::print(out, "          images: {} (yours), .reference.png, .difference.png\n",
                               t.render->student_path);
                else
                    cut = true;
            }
        }
        if (cut)
            fmt::print(out, "  (the rest of these messages: -v, or the page)\n");
        if (!e.program_output.empty() && (style.verbose || e.score < e.max_score))
            fmt::print(out, "  what your code printed:\n{}", indent(e.program_output.substr(0, 2000), "    > "));
    }
    fmt::print(out, "\n{} {} in {:.1f} s\n", paint(style, fmt::emphasis::bold, "Total"),
               paint(style, fmt::emphasis::bold, score_text(report.score, report.max_score)), report.execution_time);
}

}  // namespace grader
