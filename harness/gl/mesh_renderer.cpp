#include "mesh_renderer.hpp"

#include "gl/framebuffer.hpp"
#include "gl/uniforms.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <stdexcept>

namespace grader {

namespace {

template <class V>
bool finite(const std::vector<V>& values)
{
    for (V const& v : values)
        for (int k = 0; k < V::length(); ++k)
            if (!std::isfinite(v[k]))
                return false;
    return true;
}

template <class V>
GLuint upload(GL& gl, GLuint attribute, const std::vector<V>& values)
{
    if (values.empty()) {
        gl.DisableVertexAttribArray(attribute);  // the attribute reads (0, 0, 0, 1)
        return 0;
    }
    GLuint buffer = 0;
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(V)), values.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(attribute);
    gl.VertexAttribPointer(attribute, V::length(), GL_FLOAT, GL_FALSE, 0, nullptr);
    return buffer;
}

}  // namespace

std::string mesh_problem(const RenderMesh& mesh)
{
    std::size_t const n = mesh.position.size();
    if (n == 0 || mesh.connectivity.empty())
        return "the mesh is empty";
    if (mesh.normal.size() != n)
        return std::to_string(mesh.normal.size()) + " normals for " + std::to_string(n) + " positions";
    if (!mesh.uv.empty() && mesh.uv.size() != n)
        return std::to_string(mesh.uv.size()) + " uvs for " + std::to_string(n) + " positions";
    if (!mesh.tangent.empty() && mesh.tangent.size() != n)
        return std::to_string(mesh.tangent.size()) + " tangents for " + std::to_string(n) + " positions";
    for (glm::uvec3 const& t : mesh.connectivity)
        if (t.x >= n || t.y >= n || t.z >= n)
            return "a triangle names a vertex beyond the " + std::to_string(n) + " positions";
    if (!finite(mesh.position) || !finite(mesh.normal) || !finite(mesh.uv) || !finite(mesh.tangent))
        return "the mesh holds NaN or infinite values";
    return "";
}

Image render_mesh(GL& gl, GLuint program, const RenderMesh& mesh, const MeshView& view, GLuint color_map, GLuint normal_map)
{
    std::string const problem = mesh_problem(mesh);
    if (!problem.empty())
        throw std::invalid_argument("cannot draw the mesh: " + problem);

    Framebuffer target(gl, view.width, view.height, Framebuffer::Format::rgba8);
    target.bind();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.ClearColor(0.1f, 0.1f, 0.12f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program);

    Uniforms u{gl, program};
    u.set("model", view.model);
    u.set("view", glm::lookAt(view.eye, view.target, view.up));
    u.set("projection", glm::perspective(glm::radians(45.0f), float(view.width) / float(view.height), 0.1f, 50.0f));
    u.set("eye", view.eye);
    u.set("light_position", view.light);
    u.set("base_color", view.color);
    u.set("shading", int(view.shading));
    for (auto [name, unit, texture] : {std::tuple{"color_map", 0, color_map}, std::tuple{"normal_map", 1, normal_map}}) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl.BindTexture(GL_TEXTURE_2D, texture);
        u.set(name, unit);
    }

    GLuint const buffers[] = {upload(gl, 0, mesh.position), upload(gl, 1, mesh.normal), upload(gl, 2, mesh.uv),
                              upload(gl, 3, mesh.tangent)};
    GLuint indices = 0;
    gl.GenBuffers(1, &indices);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.connectivity.size() * sizeof(glm::uvec3)),
                  mesh.connectivity.data(), GL_STATIC_DRAW);
    gl.DrawElements(GL_TRIANGLES, GLsizei(mesh.connectivity.size() * 3), GL_UNSIGNED_INT, nullptr);
    Image image{view.width, view.height, target.read_rgba8()};

    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    gl.DeleteBuffers(1, &indices);
    for (GLuint buffer : buffers)
        if (buffer)
            gl.DeleteBuffers(1, &buffer);
    for (GLuint attribute = 0; attribute < 4; ++attribute)
        gl.DisableVertexAttribArray(attribute);
    return image;
}

}  // namespace grader
