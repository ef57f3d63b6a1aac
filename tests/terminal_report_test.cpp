// The terminal report shows what a student's code wrote, never what it would do to the terminal.
#include "report/reports.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace grader
