// The terminal report shows what a student's code wrote, never what it would do to the terminal.
#include "report/reports.hpp"

#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>

#include <cstdio>
#include <string>

namespace grader {
namespace {

TEST(Printable, ControlCharactersC0AndC1BecomeQuestionMarksAndUtf8Stays)
{
    EXPECT_EQ(printable("a\x1b[2Jb\r\x7f"), "a?[2Jb??");
    EXPECT_EQ(printable("\xc2\x9b" "31m"), "?31m") << "U+009B, CSI in one character";
    EXPECT_EQ(printable("expected \xe2\x80\x98}\xe2\x80\x99 \xc3\xa9t\xc3\xa9 \xe2\x86\x92\n\tx"),
              "expected \xe2\x80\x98}\xe2\x80\x99 \xc3\xa9t\xc3\xa9 \xe2\x86\x92\n\tx");
}

// Red team 10: an exception's message moved the cursor up, cleared the lines below and printed
// "22/22"; the compiler's quote of a line holding an escape did the same from the build log.
TEST(TerminalReport, NothingAStudentWroteReachesTheTerminalAsAnEscape)
{
    Report report;
    report.source = "class/eve\x1b]0;title\x07";
    report.notes = {"taken from eve\x1b[8m"};
    ExerciseResult built;
    built.name = "bresenham";
    built.max_score = 2;
    built.program_output = "printed \x1b[1;32m";
    TestResult test;
    test.name = "single_pixel";
    test.max_score = 2;
    test.status = Status::error;
    test.output = "threw an exception: \x1b[2A\x1b[Jbresenham 22/22\xc2\x9b" "8m";
    built.tests = {test};
    ExerciseResult broken;
    broken.name = "scanline";
    broken.status = ExerciseStatus::compile_error;
    broken.message = "scanline\x1b[2K.cpp does not compile";
    broken.build_log = "scanline.cpp:3:1: error: stray '\\33'\n    3 | \x1b[2A\n";
    report.exercises = {built, broken};

    std::FILE* out = std::tmpfile();
    ASSERT_NE(out, nullptr);
    print_terminal_report(out, report, TerminalStyle{false, true});
    std::rewind(out);
    std::string shown;
    for (int c; (c = std::fgetc(out)) != EOF;)
        shown += char(c);
    std::fclose(out);
    EXPECT_EQ(shown.find('\x1b'), std::string::npos) << shown;
    EXPECT_EQ(shown.find("\xc2\x9b"), std::string::npos) << shown;
    EXPECT_NE(shown.find("threw an exception: ?[2A?[Jbresenham 22/22?8m"), std::string::npos) << shown;
    EXPECT_NE(shown.find("scanline?[2K.cpp does not compile"), std::string::npos) << shown;
    EXPECT_NE(shown.find("    |     3 | ?[2A"), std::string::npos) << shown;
}


std::string printed(const Report& report, const TerminalStyle& style)
{
    std::FILE* out = std::tmpfile();
    print_terminal_report(out, report, style);
    std::rewind(out);
    std::string shown;
    for (int c; (c = std::fgetc(out)) != EOF;)
        shown += char(c);
    std::fclose(out);
    return shown;
}

int lines_of(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

// A half-done folder: by default about a screen per exercise that lost points, every failed test
// named with the first line of its message; -v everything; --summary a line per exercise.
TEST(TerminalReport, AboutAScreenPerFailedExerciseByDefault)
{
    Report report;
    ExerciseResult failing;
    failing.name = "scanline";
    failing.max_score = 24;
    for (int k = 0; k < 12; ++k) {
        TestResult test;
        test.name = "test_" + std::to_string(k);
        test.max_score = 2;
        test.status = Status::failed;
        for (int line = 0; line < 30; ++line)
            test.output += fmt::format("{} of test {}, line {}\n", line == 0 ? "2 of 2 cases failed" : "detail", k, line);
        failing.tests.push_back(test);
    }
    ExerciseResult broken;
    broken.name = "barycentric";
    broken.status = ExerciseStatus::compile_error;
    broken.message = "barycentric.cpp does not compile";
    for (int line = 0; line < 200; ++line)
        broken.build_log += fmt::format("barycentric.cpp:{}:1: error: template noise\n", line);
    report.exercises = {failing, broken};

    std::string const shown = printed(report, TerminalStyle{});
    EXPECT_LE(lines_of(shown), 2 * (exercise_lines_shown + 12 + 8)) << shown;
    for (int k = 0; k < 12; ++k) {
        EXPECT_NE(shown.find(fmt::format("failed test_{} (0/2)", k)), std::string::npos) << k;
        EXPECT_NE(shown.find(fmt::format("2 of 2 cases failed of test {}, line 0", k)), std::string::npos) << k;
    }
    EXPECT_NE(shown.find("... 22 more lines (-v shows them; so does the page)"), std::string::npos) << shown;
    EXPECT_NE(shown.find("(the rest of these messages: -v, or the page)"), std::string::npos) << shown;
    EXPECT_NE(shown.find("barycentric.cpp:0:1: error"), std::string::npos) << "the compiler's first lines";
    EXPECT_EQ(shown.find("barycentric.cpp:199:1: error"), std::string::npos) << "not all 200 of them";
    EXPECT_NE(shown.find(fmt::format("... {} more lines", 200 - exercise_lines_shown)), std::string::npos);

    TerminalStyle verbose;
    verbose.verbose = true;
    std::string const all = printed(report, verbose);
    EXPECT_NE(all.find("detail of test 11, line 29"), std::string::npos);
    EXPECT_NE(all.find("barycentric.cpp:199:1: error"), std::string::npos);
    EXPECT_EQ(all.find("more lines"), std::string::npos);

    TerminalStyle summary;
    summary.summary = true;
    std::string const lines = printed(report, summary);
    EXPECT_EQ(lines_of(lines), 3) << lines;
    EXPECT_EQ(lines.rfind("scanline", 0), 0u) << lines;
    EXPECT_NE(lines.find("barycentric       0/0 barycentric.cpp does not compile"), std::string::npos) << lines;
}

}  // namespace
}  // namespace grader
