// grader view: a window with an exercise's render tests: yours, the reference's, and their
// difference as the grader measures it. An exercise that offers live scenes (view/live_scenes.hpp)
// is drawn by the viewer itself as the camera orbits; any other that renders is graded first and
// shown from the images the grader wrote.
//   1 / 2 / 3  yours / reference / difference     Tab, Shift+Tab  next / previous test
//   drag       orbit (live)                        scroll          zoom (live)
//   F          the test's resolution / the window's (live)   R  reset the camera   Esc, Q  quit
#include "cli/did_you_mean.hpp"
#include "gl/scene_renderer.hpp"
#include "gl/shader_program.hpp"
#include "images/compare_images.hpp"
#include "images/png_files.hpp"
#include "toolchain/toolchain.hpp"
#include "view/graded_renders.hpp"
#include "view/live_scenes.hpp"

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using namespace grader;

enum class Show { student, reference, difference };

struct Viewer {
    GL gl;
    GLuint student = 0, reference = 0, blit = 0, texture = 0, vertex_array = 0;
    std::vector<LiveScene> live;         // drawn here, as the camera moves
    std::vector<GradedRender> graded;    // or the grader's images
    int current = 0;
    Show show = Show::student;
    bool full_resolution = false;
    float yaw = 0, pitch = 0, distance_scale = 1;
    bool dragging = false;
    double last_x = 0, last_y = 0;
    bool dirty = true;
    std::string status;

    int count() const { return int(live.empty() ? graded.size() : live.size()); }
    std::string name(int k) const { return live.empty() ? graded[std::size_t(k)].test : live[std::size_t(k)].name; }

    Scene scene(int window_width, int window_height) const
    {
        Scene s = live[std::size_t(current)].scene;
        glm::vec3 const offset = s.eye - s.target;
        float const radius = glm::length(offset) * distance_scale;
        float const base_yaw = std::atan2(offset.x, offset.z), base_pitch = std::asin(offset.y / glm::length(offset));
        float const p = glm::clamp(base_pitch + pitch, -1.5f, 1.5f), y = base_yaw + yaw;
        s.eye = s.target + radius * glm::vec3(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
        if (full_resolution) {
            s.width = window_width;
            s.height = window_height;
        }
        return s;
    }
};

GLuint build_or_report(GL& gl, const ShaderSource& vertex, const ShaderSource& fragment, const std::string& what)
{
    ProgramBuild const build = build_program(gl, vertex, fragment);
    for (ShaderMessage const& m : build.messages)
        fmt::print(stderr, "{}: {}:{}:{}: {}: {}\n", what, m.file, m.line, m.column, m.severity, m.message);
    return build.program;
}

// What the window shows now, and the line that says how it compares.
Image drawn_live(Viewer& v, int width, int height)
{
    Scene const scene = v.scene(width, height);
    GL& gl = v.gl;
    gl.BindVertexArray(v.vertex_array);
    Image const yours = v.student ? render_scene(gl, v.student, scene) : Image{};
    Image const theirs = v.reference ? render_scene(gl, v.reference, scene) : Image{};
    Image shown = v.show == Show::student ? yours : theirs;
    v.status = "";
    if (v.student && v.reference) {
        ImageComparison const c = compare_images(yours, theirs, ImageTolerance{});
        v.status = fmt::format("{:.2f} % of the pixels fail, score {:.2f}", 100 * c.failing_fraction, c.score);
        if (v.show == Show::difference)
            shown = c.difference;
    }
    return shown;
}

Image drawn_by_the_grader(Viewer& v)
{
    GradedRender const& render = v.graded[std::size_t(v.current)];
    Image const& shown = v.show == Show::student ? render.student : v.show == Show::reference ? render.reference : render.difference;
    v.status = render.verdict + (shown.width ? "" : "; the grading drew no such image (the test failed before it drew)");
    return shown;
}

void draw(Viewer& v, GLFWwindow* window)
{
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    GL& gl = v.gl;
    Image const shown = v.live.empty() ? drawn_by_the_grader(v) : drawn_live(v, width, height);
    char const* names[] = {"yours", "reference", "difference"};
    glfwSetWindowTitle(window, fmt::format("{} - {} - {}{} - 1/2/3 switch, Tab next test{}", v.name(v.current),
                                           names[int(v.show)], v.status, shown.width || v.live.empty() ? "" : " (not available)",
                                           v.live.empty() ? "" : ", drag orbit, F resolution")
                                   .c_str());

    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Viewport(0, 0, width, height);
    gl.Disable(GL_DEPTH_TEST);
    gl.ClearColor(0.05f, 0.05f, 0.05f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (shown.width) {
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, v.texture);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, shown.width, shown.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, shown.rgba.data());
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // the graded pixels, enlarged
        gl.UseProgram(v.blit);
        gl.Uniform1i(gl.GetUniformLocation(v.blit, "image"), 0);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    v.dirty = false;
}

Image window_pixels(GL& gl, GLFWwindow* window)
{
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    std::vector<std::uint8_t> bottom_up(std::size_t(width) * height * 4);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    Image image{width, height, std::vector<std::uint8_t>(bottom_up.size())};
    std::size_t const row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(&bottom_up[std::size_t(height - 1 - y) * row], row, &image.rgba[std::size_t(y) * row]);
    return image;
}

Viewer* viewer_of(GLFWwindow* window) { return static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow* window, int key, int, int action, int mods)
{
    if (action != GLFW_PRESS && action != GLFW_REPEAT)
        return;
    Viewer& v = *viewer_of(window);
    int const count = v.count();
    switch (key) {
    case GLFW_KEY_1: v.show = Show::student; break;
    case GLFW_KEY_2: v.show = Show::reference; break;
    case GLFW_KEY_3: v.show = Show::difference; break;
    case GLFW_KEY_TAB: v.current = (v.current + (mods & GLFW_MOD_SHIFT ? count - 1 : 1)) % count; break;
    case GLFW_KEY_F: v.full_resolution = !v.full_resolution; break;
    case GLFW_KEY_R: v.yaw = v.pitch = 0, v.distance_scale = 1; break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window, 1); break;
    default: return;
    }
    v.dirty = true;
}

void on_button(GLFWwindow* window, int button, int action, int)
{
    Viewer& v = *viewer_of(window);
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        v.dragging = action == GLFW_PRESS;
        glfwGetCursorPos(window, &v.last_x, &v.last_y);
    }
}

void on_move(GLFWwindow* window, double x, double y)
{
    Viewer& v = *viewer_of(window);
    if (!v.dragging)
        return;
    v.yaw -= float(x - v.last_x) * 0.01f;
    v.pitch += float(y - v.last_y) * 0.01f;
    v.last_x = x, v.last_y = y;
    v.dirty = true;
}

void on_scroll(GLFWwindow* window, double, double dy)
{
    Viewer& v = *viewer_of(window);
    v.distance_scale = glm::clamp(v.distance_scale * float(std::pow(0.9, dy)), 0.3f, 3.0f);
    v.dirty = true;
}

constexpr int usage_error = 2, no_display = 3, failure = 1;

// Opens GLFW, or says why not and what to do instead.
bool open_display(const std::string& exercise)
{
    if (glfwInit())
        return true;
    char const* description = nullptr;
    glfwGetError(&description);
    fmt::print(stderr,
               "grader view needs a display: {}.\nRun it on a desktop, or without one under a virtual display: "
               "xvfb-run -a build/grader view {}\n",
               description ? description : "none found", exercise);
    return false;
}

GLuint build_live_program(GL& gl, const fs::path& harness_shaders, const fs::path& dir, const LiveScenes& live,
                          const std::string& what)
{
    auto const shader = [&](const std::string& name) { return assemble_shader(name, harness_shaders, dir, live.student_files); };
    return build_or_report(gl, shader("render.vert"), shader("render.frag"), what);
}

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"grader view: an exercise's render tests in a window, as your code draws them, as the reference\n"
                 "draws them, and their difference as the grader measures it."};
    std::string exercise, source, test, show = "student", screenshot, grader, out = "grader-report";
    std::vector<std::string> rendering;  // given by `grader view`: the exercises that render, the first the default
    int frames = 0, size = 512;
    app.add_option("--exercises-that-render", rendering)->group("")->delimiter(',');  // "a, b": listed()
    app.add_option("--grader", grader)->group("");
    app.add_option("exercise", exercise, "the exercise (default: the first that renders)");
    app.add_option("--source", source, "the submission's folder (default: the repository's exercises/)");
    app.add_option("--test", test, "start on this render test");
    app.add_option("--out", out, "where the grading writes its report, for an exercise drawn from the grader's images")
        ->capture_default_str();
    app.add_option("--show", show, "start by showing this")->check(CLI::IsMember({"student", "reference", "difference"}))->capture_default_str();
    app.add_option("--size", size, "the window's width and height")->check(CLI::Range(64, 4096))->capture_default_str();
    app.add_option("--screenshot", screenshot, "save the window as a PNG after the first frames, then quit");
    app.add_option("--frames", frames, "quit after this many frames (with --screenshot: 3)");
    app.footer("\nAn exercise with live scenes is drawn as you orbit the camera; any other is graded first (its report\n"
               "on the terminal and in --out) and shown from the grader's images.\n"
               "Keys: 1 yours, 2 reference, 3 difference, Tab next test, drag to orbit, scroll to zoom,\n"
               "F render at the window's resolution, R reset the camera, Esc quit.\n\n"
               "Examples:\n"
               "  grader view                                   the first exercise that renders, from exercises/\n"
               "  grader view normals --source DIR              graded, then shown\n"
               "  xvfb-run -a grader view phong --screenshot view.png   without a display\n"
               "Exit status: 0 shown, 2 a usage error, 3 no display, 1 the grading or the window failed.");
    try {
        app.parse(argc, argv);
    } catch (CLI::ParseError const& e) {
        return app.exit(e) == 0 ? 0 : usage_error;
    }
    for (std::string& name : rendering)
        name.erase(0, name.find_first_not_of(' '));
    if (exercise.empty() && !rendering.empty())
        exercise = rendering.front();
    if (std::find(rendering.begin(), rendering.end(), exercise) == rendering.end()) {
        fmt::print(stderr, "grader view: {}: not an exercise that renders{}; those that do are {}\n", exercise,
                   cli::did_you_mean(exercise, rendering), cli::listed(rendering));
        return usage_error;
    }

    Toolchain const toolchain = load_toolchain(GRADER_TOOLCHAIN_FILE);
    fs::path const shaders = source.empty() ? toolchain.repository / "exercises/shaders" : fs::path(source) / "shaders";
    fs::path const harness_shaders = toolchain.repository / "shaders";
    LiveScenes const* const live = find_live_scenes(exercise);
    if (!open_display(exercise))
        return no_display;

    Viewer v;
    if (live)
        v.live = live->scenes();
    else {
        try {
            auto const found = toolchain.exercises.find(exercise);
            fs::path const references = found == toolchain.exercises.end() ? fs::path() : found->second.reference_images;
            v.graded = grade_and_load_renders(grader, exercise, source, out, references, toolchain.png_module).renders;
        } catch (std::exception const& e) {
            fmt::print(stderr, "grader view: {}: {}\n", exercise, e.what());
            glfwTerminate();
            return failure;
        }
        if (v.graded.empty()) {
            fmt::print(stderr, "grader view: {}: the report has no render test to show\n", exercise);
            glfwTerminate();
            return failure;
        }
    }

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(size, size, "grader view", nullptr, nullptr);
    if (!window) {
        fmt::print(stderr, "grader view: cannot open an OpenGL 3.3 core window\n");
        glfwTerminate();
        return failure;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);

    std::string const missing = v.gl.load([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    if (!missing.empty()) {
        fmt::print(stderr, "grader view: the window's OpenGL lacks {}\n", missing);
        return failure;
    }
    v.show = show == "reference" ? Show::reference : show == "difference" ? Show::difference : Show::student;
    for (int k = 0; k < v.count(); ++k)
        if (v.name(k) == test)
            v.current = k;
    GL& gl = v.gl;
    gl.GenVertexArrays(1, &v.vertex_array);
    gl.BindVertexArray(v.vertex_array);
    gl.GenTextures(1, &v.texture);
    try {
        if (live) {
            v.student = build_live_program(gl, harness_shaders, shaders, *live, "yours");
            fs::path const reference = toolchain.exercises.at(exercise).reference_shaders;
            if (fs::exists(reference / live->student_files.at(0)))
                v.reference = build_live_program(gl, harness_shaders, reference, *live, "reference");
            if (!v.student)
                fmt::print(stderr, "grader view: your shaders do not compile (above); showing the reference only\n");
        }
        v.blit = build_or_report(gl, assemble_shader("viewer.vert", harness_shaders, shaders, {}),
                                 assemble_shader("viewer.frag", harness_shaders, shaders, {}), "viewer");
    } catch (std::exception const& e) {
        fmt::print(stderr, "grader view: {}\n", e.what());
        return failure;
    }

    glfwSetWindowUserPointer(window, &v);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetCursorPosCallback(window, on_move);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { viewer_of(w)->dirty = true; });

    if (!screenshot.empty() && frames == 0)
        frames = 3;
    for (int frame = 1; !glfwWindowShouldClose(window); ++frame) {
        draw(v, window);
        if (frames > 0 && frame >= frames) {
            if (!screenshot.empty()) {
                try {
                    PngFiles(toolchain.png_module).write(screenshot, window_pixels(gl, window));
                } catch (std::exception const& e) {
                    fmt::print(stderr, "grader view: {}\n", e.what());
                    return failure;
                }
                fmt::print("{}: {} - {}\n", screenshot, v.name(v.current), v.status);
            }
            break;
        }
        glfwSwapBuffers(window);
        if (frames > 0)
            glfwPollEvents();
        else
            glfwWaitEvents();  // nothing changes on screen until an event says so
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}
