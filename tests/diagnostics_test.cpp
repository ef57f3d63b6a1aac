#include "build/diagnostics.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

// GCC echoes a student's line: one of a million characters (a garbage file) is read, not a stack
// overflow (std::regex recurses once a character: a random class's file of 300 000 'x' crashed
// the grader).
TEST(Diagnostics, ALineOfAnyLengthIsRead)
{
    std::string const line = "barycentric.cpp:1:1: error: '" + std::string(1000000, 'x') + "' does not name a type\n" +
                             std::string(1000000, 'x') + "\n";
    std::vector<Diagnostic> const found = parse_diagnostics(line);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].file, "barycentric.cpp");
    EXPECT_EQ(found[0].line, 1);
    EXPECT_LT(found[0].message.size(), 3000u);
}

TEST(Diagnostics, ReadsCompilerAndLinkerMessages)
{
    std::string const output =
        "scanline.cpp: In function 'void f()':\n"
        "scanline.cpp:9:5: error: expected initializer before 'table'\n"
        "    9 |     table.push_back(x);\n"
        "/usr/include/x.hpp:3:1: note: declared here\n"
        "barycentric.cpp:12:10: warning: unused variable 'k' [-Wunused-variable]\n"
        "/usr/bin/ld: barycentric.o: in function `main':\n"
        "probe_main.cpp:(.text+0x1e): undefined reference to `ex::barycentric(glm::vec<3, float>)'\n"
        "matrices.cpp:4:10: fatal error: glm/nope.hpp: No such file or directory\n"
        "uv_grid.cpp:function ex::grid(int): error: undefined reference to 'helper(int)'\n";
    std::vector<Diagnostic> const d = parse_diagnostics(output);
    ASSERT_EQ(d.size(), 6u);
    EXPECT_EQ(d[0].file, "scanline.cpp");
    EXPECT_EQ(d[0].line, 9);
    EXPECT_EQ(d[0].column, 5);
    EXPECT_EQ(d[0].severity, "error");
    EXPECT_EQ(d[0].message, "expected initializer before 'table'");
    EXPECT_EQ(d[1].severity, "note");
    EXPECT_EQ(d[2].severity, "warning");
    EXPECT_EQ(d[3].severity, "error");
    EXPECT_EQ(d[3].message.rfind("undefined reference to `ex::barycentric", 0), 0u);
    EXPECT_EQ(d[4].severity, "error");
    EXPECT_EQ(d[4].line, 4);
    EXPECT_EQ(d[5].file, "uv_grid.cpp");
    EXPECT_EQ(d[5].message, "undefined reference to 'helper(int)' (in ex::grid(int))");
}

TEST(Diagnostics, ReplaceAllRewritesEveryPath)
{
    EXPECT_EQ(replace_all("/tmp/w/a.cpp:1: x /tmp/w/a.cpp", "/tmp/w/a.cpp", "a.cpp"), "a.cpp:1: x a.cpp");
    EXPECT_EQ(replace_all("aaa", "a", "aa"), "aaaaaa");
}

}  // namespace
}  // namespace grader
