#include "env_mapping_environment.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#ifndef GL_TEXTURE_CUBE_MAP_SEAMLESS
#define GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F
#endif

namespace grader::env_mapping {

glm::vec3 environment(glm::vec3 d)
{
    d = glm::normalize(d);
    float const pi = glm::pi<float>();
    float const elevation = std::asin(glm::clamp(d.y, -1.0f, 1.0f));
    float const azimuth = std::atan2(d.x, -d.z);  // 0 towards -z, pi/2 towards +x
    glm::vec3 const sun = glm::normalize(glm::vec3(0.5f, 0.6f, -0.6f));
    if (glm::dot(d, sun) > std::cos(glm::radians(6.0f)))
        return {1.0f, 0.95f, 0.6f};
    glm::vec3 const pillars[] = {{0.9f, 0.15f, 0.1f}, {0.1f, 0.75f, 0.2f}, {0.15f, 0.3f, 0.95f}, {0.95f, 0.85f, 0.1f}};
    for (int k = 0; k < 4; ++k) {  // at azimuths 0, 90, 180 and 270 degrees, up to 35 degrees high
        float gap = std::remainder(azimuth - float(k) * pi / 2, 2 * pi);
        if (std::abs(gap) < glm::radians(7.0f) && elevation < glm::radians(35.0f))
            return pillars[k];
    }
    if (d.y >= 0) {
        float const t = std::sqrt(d.y);
        return glm::mix(glm::vec3(0.85f, 0.9f, 0.95f), glm::vec3(0.2f, 0.4f, 0.85f), t);
    }
    // a checker on the ground, 12 sectors around and bands towards the horizon
    int const sector = int(std::floor(azimuth / (pi / 6))), band = int(std::floor(-elevation / (pi / 16)));
    return (sector + band) % 2 == 0 ? glm::vec3(0.45f, 0.32f, 0.2f) : glm::vec3(0.25f, 0.17f, 0.1f);
}

GLuint upload_environment(GL& gl, int size)
{
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
    std::vector<std::uint8_t> texels(std::size_t(size) * std::size_t(size) * 4);
    for (int face = 0; face < 6; ++face) {
        for (int row = 0; row < size; ++row)
            for (int column = 0; column < size; ++column) {
                // the direction of the texel, by the cube map's table of faces (OpenGL 3.3, 3.8.10)
                float const sc = 2 * (float(column) + 0.5f) / float(size) - 1, tc = 2 * (float(row) + 0.5f) / float(size) - 1;
                glm::vec3 const directions[] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                                {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
                glm::vec3 const c = environment(directions[face]);
                std::uint8_t* texel = &texels[(std::size_t(row) * std::size_t(size) + std::size_t(column)) * 4];
                for (int k = 0; k < 3; ++k)
                    texel[k] = std::uint8_t(std::lround(glm::clamp(c[k], 0.0f, 1.0f) * 255));
                texel[3] = 255;
            }
        gl.TexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      texels.data());
    }
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    return texture;
}

}  // namespace grader::env_mapping
