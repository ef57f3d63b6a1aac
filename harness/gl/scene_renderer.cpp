#include "scene_renderer.hpp"

#include "gl/framebuffer.hpp"
#include "gl/uniforms.hpp"
#include "scenes/meshes.hpp"

#include <string>

namespace grader {

Image render_scene(GL& gl, GLuint program, const Scene& scene)
{
    Framebuffer target(gl, scene.width, scene.height, Framebuffer::Format::rgba8);
    target.bind();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.ClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program);

    Uniforms u{gl, program};
    u.set("model", scene.model);
    u.set("view", scene.view());
    u.set("projection", scene.projection());
    u.set("eye", scene.eye);
    u.set("shading", int(scene.shading));
    u.set("light_count", int(std::min<std::size_t>(scene.lights.size(), 4)));
    for (std::size_t k = 0; k < scene.lights.size() && k < 4; ++k) {
        u.set("light_position[" + std::to_string(k) + "]", scene.lights[k].position);
        u.set("light_color[" + std::to_string(k) + "]", scene.lights[k].color);
    }
    u.set("material_albedo", scene.material.albedo);
    u.set("material_ka", scene.material.ka);
    u.set("material_kd", scene.material.kd);
    u.set("material_ks", scene.material.ks);
    u.set("material_shininess", scene.material.shininess);
    u.set("attenuation_distance", scene.attenuation_distance);
    u.set("fog_distance", scene.fog_distance);
    u.set("fog_color", scene.fog_color);
    u.set("toon_levels", scene.toon_levels);

    std::vector<SceneVertex> const vertices = scene.mesh == MeshKind::sphere
                                                  ? sphere_mesh(scene.mesh_resolution, scene.mesh_resolution / 2)
                                                  : plane_mesh(scene.mesh_resolution);
    GLuint buffer = 0;
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(SceneVertex)), vertices.data(), GL_STATIC_DRAW);
    for (GLuint attribute = 0; attribute < 4; ++attribute) {
        gl.EnableVertexAttribArray(attribute);
        gl.VertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, sizeof(SceneVertex),
                               reinterpret_cast<void*>(std::uintptr_t(attribute * sizeof(glm::vec3))));
    }
    gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
    Image image{scene.width, scene.height, target.read_rgba8()};
    gl.DeleteBuffers(1, &buffer);
    return image;
}

}  // namespace grader
