#include "gpu_programs.hpp"

#include "probe.hpp"

#include "gl/framebuffer.hpp"

#include <cstdlib>
#include <stdexcept>

namespace grader::probe {

GLuint GpuPrograms::program(const std::string& name) const
{
    ProgramBuild const& build = programs.at(name);
    if (!build.program)
        throw std::runtime_error("the shaders do not compile:\n" + build.log);
    return build.program;
}

GpuPrograms& gpu_programs(const std::vector<ProgramFiles>& programs, const std::vector<std::string>& student_files)
{
    static std::unique_ptr<GpuPrograms> instance;
    if (!instance) {
        auto gpu = std::make_unique<GpuPrograms>();
        gpu->context = HeadlessContext::create();
        GL& gl = gpu->context->gl;
        gl.GenVertexArrays(1, &gpu->vertex_array);
        gl.BindVertexArray(gpu->vertex_array);
        std::string const student_dir = option("shaders", GRADER_EXERCISE_SHADERS);
        std::string const compare_dir = option("compare-shaders");
        for (ProgramFiles const& p : programs) {
            gpu->programs[p.name] =
                build_program(gl, assemble_shader(p.vertex, GRADER_HARNESS_SHADERS, student_dir, student_files),
                              assemble_shader(p.fragment, GRADER_HARNESS_SHADERS, student_dir, student_files));
            if (!compare_dir.empty())
                gpu->programs[p.name + "@compare"] =
                    build_program(gl, assemble_shader(p.vertex, GRADER_HARNESS_SHADERS, compare_dir, student_files),
                                  assemble_shader(p.fragment, GRADER_HARNESS_SHADERS, compare_dir, student_files));
        }
        instance = std::move(gpu);
    }
    return *instance;
}

std::vector<glm::vec4> evaluate_cases(GpuPrograms& gpu, GLuint program, int case_count,
                                      const std::function<void(int)>& set_case)
{
    GL& gl = gpu.gl();
    Framebuffer target(gl, case_count, 1, Framebuffer::Format::rgba32f);
    target.bind();
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(program);
    gl.BindVertexArray(gpu.vertex_array);
    for (int k = 0; k < case_count; ++k) {
        set_case(k);
        gl.Viewport(k, 0, 1, 1);  // this case's fragment
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    std::vector<float> const pixels = target.read_rgba32f();
    std::vector<glm::vec4> values;
    for (int k = 0; k < case_count; ++k)
        values.emplace_back(pixels[std::size_t(k) * 4], pixels[std::size_t(k) * 4 + 1], pixels[std::size_t(k) * 4 + 2],
                            pixels[std::size_t(k) * 4 + 3]);
    return values;
}

MeshView sized(MeshView view)
{
    if (int const size = std::atoi(option("render-size", "0").c_str()); size > 0)
        view.width = view.height = size;
    return view;
}

json rendered(const std::function<Image()>& render)
{
    try {
        return encode(render());
    } catch (std::invalid_argument const& e) {
        return {{"unrenderable", e.what()}};
    }
}

json compile_report(const GpuPrograms& gpu)
{
    json messages = json::array();
    bool compiled = true;
    std::string log;
    for (auto const& [name, build] : gpu.programs) {
        compiled = compiled && build.program != 0;
        log += build.log;
        for (ShaderMessage const& m : build.messages)
            messages.push_back({{"file", m.file}, {"line", m.line}, {"column", m.column}, {"severity", m.severity},
                                {"message", m.message}});
    }
    return {{"compiled", compiled},
            {"messages", messages},
            {"log", log},
            {"backend", gpu.context->backend()},
            {"renderer", gpu.context->renderer()},
            {"version", gpu.context->version()}};
}

}  // namespace grader::probe
