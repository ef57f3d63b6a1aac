// The driver's messages go back to the file and line they are about.
#include "gl/shader_program.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace grader {
namespace {

std::vector<std::string> const files = {"render.frag", "phong.glsl"};

TEST(ShaderLog, MesaMessagesByTheSourceNumberOrTheLineNumber)
{
    std::vector<ShaderMessage> const m = parse_shader_log(
        "1:7(2): error: syntax error, unexpected BASIC_TYPE_TOK\n"
        "0:100016(12): warning: `unused' used uninitialized\n"
        "0:12(3): error: `x' undeclared\n"
        "error: linking failed\n",
        files);
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m[0].file, "phong.glsl");
    EXPECT_EQ(m[0].line, 7);
    EXPECT_EQ(m[0].column, 2);
    EXPECT_EQ(m[0].severity, "error");
    EXPECT_EQ(m[1].file, "phong.glsl") << "a warning Mesa gives source number 0";
    EXPECT_EQ(m[1].line, 16);
    EXPECT_EQ(m[1].severity, "warning");
    EXPECT_EQ(m[2].file, "render.frag");
    EXPECT_EQ(m[2].line, 12);
    EXPECT_EQ(m[3].file, "");
    EXPECT_EQ(m[3].message, "error: linking failed");
}

TEST(ShaderLog, NvidiaMessages)
{
    std::vector<ShaderMessage> const m = parse_shader_log("1(100005) : error C1008: undefined variable \"y\"\n", files);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].file, "phong.glsl");
    EXPECT_EQ(m[0].line, 5);
    EXPECT_EQ(m[0].message, "undefined variable \"y\"");
}

TEST(ShaderSource, IncludesArePastedBetweenLineDirectives)
{
    namespace fs = std::filesystem;
    fs::path const dir = fs::temp_directory_path() / ("shader-source-" + std::to_string(::getpid()));
    fs::create_directories(dir / "student");
    std::ofstream(dir / "main.frag") << "#version 330 core\n#include \"phong.glsl\"\nvoid main() {}\n";
    std::ofstream(dir / "student/phong.glsl") << "vec3 f() { return vec3(0.0); }";
    ShaderSource const s = assemble_shader("main.frag", dir, dir / "student", {"phong.glsl"});
    EXPECT_EQ(s.text, "#version 330 core\n#line 100001 1\nvec3 f() { return vec3(0.0); }\n#line 3 0\nvoid main() {}\n");
    EXPECT_EQ(s.files, (std::vector<std::string>{"main.frag", "phong.glsl"}));
    EXPECT_THROW(assemble_shader("main.frag", dir, dir / "nowhere", {"phong.glsl"}), std::runtime_error);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace grader
