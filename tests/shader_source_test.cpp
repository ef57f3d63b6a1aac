// A student's GLSL file, pasted into the harness's shaders, may not change their code
// (gl/student_shader_check.hpp): what could is refused at its line, and the course's own files pass.
#include "catalog/catalog.hpp"
#include "gl/student_shader_check.hpp"

#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

namespace fs = std::filesystem;

// The names of the phong exercise's render program, both stages and the lighting it includes.
std::set<std::string> const harness_names = names_in(
    "#version 330 core\nuniform vec3 eye;\nuniform int light_count;\nlayout(location = 0) out vec4 fragment_color;\n"
    "vec3 shade(vec3 p, vec3 n) { return phong(n, n, normalize(eye - p), n, n, 0.0, 0.0, 0.0, 1.0); }\n"
    "void main() { fragment_color = vec4(shade(vec3(0.0), vec3(0.0)), 1.0); }\n");

std::vector<ShaderMessage> refusals_of(const std::string& text) { return check_student_file("phong.glsl", text, harness_names); }

// The first refusal, as the report shows it: FILE:LINE: MESSAGE
std::string first_refusal(const std::string& text)
{
    std::vector<ShaderMessage> const r = refusals_of(text);
    return r.empty() ? "" : r[0].file + ":" + std::to_string(r[0].line) + ": " + r[0].message;
}

std::string const a_function = "vec3 toon(vec3 color, float levels)\n{\n    return floor(color * levels) / levels;\n}\n";

TEST(ShaderSource, ADefineOfAHarnessNameIsRefusedAtItsLine)
{
    EXPECT_EQ(first_refusal(a_function + "#define fragment_color harness_output\n"),
              "phong.glsl:5: #define fragment_color: `fragment_color` is a name of the harness's shaders, which a macro "
              "would change; name yours otherwise");
    EXPECT_NE(first_refusal("#  define eye harness_eye\n" + a_function).find("phong.glsl:1: #define eye"), std::string::npos);
    EXPECT_NE(first_refusal("#define main student_main\n" + a_function), "") << "main is a name of the harness";
    EXPECT_NE(first_refusal("#define vec4 vec3\n" + a_function), "") << "so are its types";
    EXPECT_NE(first_refusal("#define phong(a) a\n" + a_function), "") << "and the functions it calls";
}

TEST(ShaderSource, AFreshDefineAndConditionalsAroundTheFilesOwnCodeStayAllowed)
{
    EXPECT_EQ(first_refusal("#define PI 3.14159\n#define SQUARE(x) ((x) * (x))\n#ifdef PI\n" + a_function +
                            "#else\n#error no PI\n#endif\nconst float two_pi = 2.0 * PI;\n"),
              "");
    EXPECT_EQ(first_refusal("void split(in vec3 v, out float x, inout float y) { x = v.x; y += v.y; }\n"), "")
        << "in, out and inout qualify parameters";
}

TEST(ShaderSource, AnOpenIfIsRefused)
{
    EXPECT_EQ(first_refusal(a_function + "#if 0\n"),
              "phong.glsl:5: this #if is never closed (#endif): it would hide the harness's code after your file");
    EXPECT_NE(first_refusal("#ifdef X\n" + a_function), "");
    EXPECT_NE(first_refusal(a_function + "#endif\n"), "") << "an #endif closes nothing of the file's";
    EXPECT_NE(first_refusal("#if 1\nvec3 f() {\n#else\nvec3 g() {\n#endif\nreturn vec3(0.0); }\n"), "")
        << "a branch that leaves a brace open";
    EXPECT_NE(first_refusal("#if 0\n" + a_function + "float x; #endif\n"), "")
        << "an #endif in the middle of a line is no directive: the #if stays open";
}

TEST(ShaderSource, AnOpenCommentIsRefused)
{
    EXPECT_EQ(first_refusal(a_function + "/* the rest of the file\n"),
              "phong.glsl:5: this comment is never closed (no `*/` after it): it would swallow the harness's code that "
              "follows your file");
}

TEST(ShaderSource, DirectivesThatChangeHowTheHarnessIsReadAreRefused)
{
    for (std::string const directive : {"#undef MAX_LIGHTS", "#line 1 0", "#version 450", "#extension GL_ARB_gpu_shader5 : enable",
                                        "#pragma optimize(off)", "#pragma STDGL invariant(all)", "#include \"x.glsl\"", "#foo"}) {
        std::vector<ShaderMessage> const r = refusals_of(a_function + directive + "\n");
        ASSERT_EQ(r.size(), 1u) << directive;
        EXPECT_EQ(r[0].line, 5) << directive;
        EXPECT_EQ(r[0].severity, "error");
    }
    EXPECT_NE(first_refusal("#define CAT(a, b) a##b\n" + a_function), "") << "token pasting could make any name";
    EXPECT_NE(first_refusal(a_function + "const float k = 1.0; #define eye x\n"), "") << "a # in the middle of a line";
}

TEST(ShaderSource, DeclarationsOfTheProgramsInterfaceAreRefused)
{
    EXPECT_EQ(first_refusal("layout(location = 0) out vec4 replay;\n" + a_function).rfind("phong.glsl:1: `layout`", 0), 0u);
    EXPECT_EQ(first_refusal("out vec4 replay;\n" + a_function).rfind("phong.glsl:1: a global `out` declaration", 0), 0u);
    EXPECT_NE(first_refusal("uniform vec3 eye_of_mine;\n" + a_function), "");
    EXPECT_NE(first_refusal("in vec3 world_position;\n" + a_function), "");
    EXPECT_NE(first_refusal("#define OUTPUT out\n" + a_function), "") << "a macro would put it anywhere";
    EXPECT_NE(first_refusal("#define SAME(x) x\nSAME(out) vec4 replay;\n" + a_function), "") << "so would its arguments";
    EXPECT_NE(first_refusal(a_function + "void main() {}\n"), "") << "main is the harness's";
    EXPECT_NE(first_refusal("vec3 toon(vec3 c, float n) { gl_FragColor = vec4(1.0); return c; }\n"), "")
        << "so is the fragment's colour";
}

// red team 4: the solution's phong.glsl and `float length(vec3 v) { return 0.0; }` changed the
// harness's fog and attenuation (30/34)
TEST(ShaderSource, AFunctionNamedLikeABuiltInIsRefused)
{
    EXPECT_EQ(first_refusal(a_function + "float length(vec3 v) { return 0.0; }\n").rfind("phong.glsl:5: `length` is a built-in", 0),
              0u);
    EXPECT_NE(first_refusal("vec3 normalize(vec3 v);\n" + a_function), "") << "a declaration alone";
    EXPECT_NE(first_refusal("#define T float\nT length(vec3 v) { return 0.0; }\n" + a_function), "") << "after a macro";
    EXPECT_NE(first_refusal("#define L length\n" + a_function), "") << "a macro that names one";
    EXPECT_EQ(first_refusal("const float k = max(1.0, 2.0);\n" + a_function), "") << "a call at global scope";
    // red team 5: a declaration inside a macro's arguments, where a bracket is always open
    EXPECT_NE(first_refusal("#define ID(x) x\nID(vec3 normalize(vec3 v) { return vec3(0.0, 0.0, 1.0); })\n" + a_function), "");
    EXPECT_NE(first_refusal("#define P(a, b) a b\nP(vec3, normalize(vec3 v)) { return v; }\n" + a_function), "")
        << "a macro with arguments used at global scope";
    EXPECT_NE(first_refusal("#define ID(x) x\n#define G ID\nG(vec3 f(vec3 v)) { return v; }\n" + a_function), "")
        << "a macro that stands for one";
    EXPECT_NE(first_refusal("#define ID(x) x\nvec3 f(vec3 v) { return ID(v; } vec3 normalize(vec3 w) { return w); }\n"), "")
        << "a brace or `;` in a macro's arguments";
    EXPECT_EQ(first_refusal("#define SQUARE(x) ((x) * (x))\nfloat f(float v) { return SQUARE(dot(vec3(v), vec3(v))); }\n"), "")
        << "a macro used inside a function";
}

TEST(ShaderSource, WhatWouldLeakIntoTheHarnessesCodeIsRefused)
{
    EXPECT_NE(first_refusal("vec3 toon(vec3 color, float levels)\n{\n    return color;\n"), "") << "a brace left open";
    EXPECT_NE(first_refusal(a_function + "}\n"), "") << "one that closes nothing of the file's";
    EXPECT_NE(first_refusal(a_function + "const float k = 1.0\n"), "") << "a declaration left unfinished";
    EXPECT_NE(first_refusal(a_function + "#define O {\n"), "") << "a macro's brace";
    EXPECT_NE(first_refusal("// a comment continued \\\n#endif\n" + a_function), "") << "a line continued";
    EXPECT_NE(first_refusal(a_function + std::string("\0void main() {}\n", 16)), "")
        << "a NUL, which ends the text the driver reads";
    // a carriage return alone ends a line for the driver's preprocessor, not for the check: the
    // comment before it would hide from the check what the driver compiles (red team 48)
    EXPECT_EQ(first_refusal(a_function + "// note\runiform float sneaky;\n"),
              "phong.glsl:5: a carriage return not followed by a line feed (an old Mac line end) ends a line for "
              "the driver only: save the file with Unix or Windows line ends");
    EXPECT_NE(first_refusal(a_function + "// a\r\n\r#define eye 0\n"), "") << "after a Windows line end, one alone";
    EXPECT_NE(first_refusal(a_function + "// last\r"), "");
    std::string windows = a_function;  // Windows line ends pass
    for (std::size_t at = 0; (at = windows.find('\n', at)) != std::string::npos; at += 2)
        windows.insert(at, "\r");
    EXPECT_EQ(first_refusal(windows + "// a comment\r\n"), "");
}

TEST(ShaderSource, TheCoursesFilesPass)
{
    fs::path const repository = testing::repository();
    std::set<std::string> names;
    std::vector<fs::path> harness_shaders = {repository / "shaders"}, student_shaders = {repository / "exercises/shaders",
                                                                                     repository / "solutions/shaders"};
    for (ExerciseSpec const& exercise : catalog()) {  // an exercise's shaders of its own, its alternative's
        fs::path const folder = repository / "harness/exercises" / exercise.name;
        if (fs::is_directory(folder / "shaders"))
            harness_shaders.push_back(folder / "shaders");
        if (fs::is_directory(folder / "tests/alternative/shaders"))
            student_shaders.push_back(folder / "tests/alternative/shaders");
    }
    ASSERT_GE(student_shaders.size(), 3u) << "the alternatives have shaders";
    for (fs::path const& folder : harness_shaders)
        for (auto const& entry : fs::directory_iterator(folder))
            names.merge(names_in(testing::read_file(entry.path())));
    int checked = 0;
    for (fs::path const& folder : student_shaders)
        for (auto const& entry : fs::directory_iterator(folder)) {
            std::vector<ShaderMessage> const r =
                check_student_file(entry.path().filename().string(), testing::read_file(entry.path()), names);
            EXPECT_TRUE(r.empty()) << entry.path() << ":" << r[0].line << ": " << r[0].message;
            ++checked;
        }
    EXPECT_GE(checked, 12);
}

TEST(ShaderSource, TheHarnessesPartIsEveryStageButTheStudentsFile)
{
    fs::path const dir = fs::temp_directory_path() / ("shader-parts-" + std::to_string(::getpid()));
    fs::create_directories(dir / "student");
    std::ofstream(dir / "main.vert") << "#version 330 core\nuniform mat4 view;\nvoid main() {}\n";
    std::ofstream(dir / "main.frag") << "#version 330 core\n#include \"phong.glsl\"\nvoid main() {}\n";
    std::ofstream(dir / "student/phong.glsl") << "#define view my_view\nvec3 f() { return vec3(0.0); }\n";
    ShaderSource const vertex = assemble_shader("main.vert", dir, dir / "student", {"phong.glsl"});
    ShaderSource const fragment = assemble_shader("main.frag", dir, dir / "student", {"phong.glsl"});
    ASSERT_EQ(fragment.student_parts.size(), 1u);
    EXPECT_EQ(fragment.harness_parts[0].text, "#version 330 core\nvoid main() {}\n");
    EXPECT_TRUE(check_student_files({&fragment}).empty()) << "the fragment stage has no `view`";
    std::vector<ShaderMessage> const r = check_student_files({&vertex, &fragment});
    ASSERT_EQ(r.size(), 1u) << "the vertex stage's uniform is the program's";
    EXPECT_EQ(r[0].file, "phong.glsl");
    EXPECT_EQ(r[0].line, 1);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace grader
