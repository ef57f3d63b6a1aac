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

// What a student's program printed, as the terminal should show it: its control characters (an
// escape sequence that would move the cursor, clear the screen or forge a line) as '?'.
std::string printable(std::string text)
{
    for (char& c : text)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f)
            c = '?';
    return text;
}

std::string indent(const std::string& text, const std::string& prefix)
{
    std::istringstream lines(text);
    std::string out;
    for (std::string line; std::getline(lines, line);)
        out += prefix + line + "\n";
    return out;
}

std::string score_text(double score, double max) { return fmt::format("{:.4g}/{:g}", score, max); }

}  // namespace

void print_exercise_line(std::FILE* out, const ExerciseResult& e, const TerminalStyle& style)
{
    int passed = 0;
    for (TestResult const& t : e.tests)
        passed += t.status == Status::passed;
    bool const full = e.score == e.max_score;
    std::string const summary =
        e.status == ExerciseStatus::graded ? fmt::format("{} of {} tests passed", passed, e.tests.size()) : e.message;
    fmt::print(out, "{:<13} {} {}\n", e.name,
               paint(style, (full ? fg(fmt::terminal_color::green) : fg(fmt::terminal_color::red)) | fmt::emphasis::bold,
                     fmt::format("{:>7}", score_text(e.score, e.max_score))),
               summary);
}

void print_terminal_report(std::FILE* out, const Report& report, const TerminalStyle& style)
{
    if (!report.seed.empty())
        fmt::print(out, "The cases labelled \"drawn for you\" were drawn from \"{}\"\n", report.seed);
    for (ExerciseResult const& e : report.exercises) {
        fmt::print(out, "\n");
        print_exercise_line(out, e, style);
        if (!e.reference_dependencies.empty()) {
            std::string deps;
            for (std::string const& d : e.reference_dependencies)
                deps += (deps.empty() ? "" : ", ") + d;
            fmt::print(out, "    (the reference {} answered its calls, so a bug there costs no points here)\n", deps);
        }
        if (e.graphics)
            fmt::print(out, "    (OpenGL {} on {}, through {})\n", e.graphics->version, e.graphics->renderer, e.graphics->backend);
        for (std::string const& note : e.notes)
            fmt::print(out, "    note: {}\n", note);
        if (did_not_build(e.status)) {
            fmt::print(out, "{}", indent(e.build_log, "    | "));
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
                fmt::print(out, "{}", indent(t.output, "          "));
            if (t.render && !t.render->difference_path.empty() && t.status != Status::passed)
                fmt::print(out, "          images: {} (yours), .reference.png, .difference.png\n",
                           t.render->student_path);
        }
        if (!e.program_output.empty() && (style.verbose || e.score < e.max_score))
            fmt::print(out, "  what your code printed:\n{}", indent(printable(e.program_output.substr(0, 2000)), "    > "));
    }
    fmt::print(out, "\n{} {} in {:.1f} s\n", paint(style, fmt::emphasis::bold, "Total"),
               paint(style, fmt::emphasis::bold, score_text(report.score, report.max_score)), report.execution_time);
}

}  // namespace grader
