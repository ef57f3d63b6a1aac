// The cases as data (cases/sent_cases.hpp): what a student's test program is sent under a seed.
// GLM's vectors and matrices as arrays of their numbers (a matrix column by column). The file is
// CBOR, which keeps every float exactly, NaN and infinities included.
#pragma once

#include "scenes/mesh_view.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace nlohmann {

template <glm::length_t N, class T, glm::qualifier Q>
struct adl_serializer<glm::vec<N, T, Q>> {
    static void to_json(json& j, const glm::vec<N, T, Q>& v)
    {
        j = json::array();
        for (glm::length_t k = 0; k < N; ++k)
            j.push_back(v[k]);
    }
    static void from_json(const json& j, glm::vec<N, T, Q>& v)
    {
        if (!j.is_array() || j.size() != std::size_t(N))
            throw std::runtime_error("a vector of " + std::to_string(N) + " numbers expected");
        for (glm::length_t k = 0; k < N; ++k)
            v[k] = j[k].get<T>();
    }
};

template <glm::length_t C, glm::length_t R, class T, glm::qualifier Q>
struct adl_serializer<glm::mat<C, R, T, Q>> {
    static void to_json(json& j, const glm::mat<C, R, T, Q>& m)
    {
        j = json::array();
        for (glm::length_t c = 0; c < C; ++c)
            j.push_back(m[c]);
    }
    static void from_json(const json& j, glm::mat<C, R, T, Q>& m)
    {
        if (!j.is_array() || j.size() != std::size_t(C))
            throw std::runtime_error("a matrix of " + std::to_string(C) + " columns expected");
        for (glm::length_t c = 0; c < C; ++c)
            m[c] = j[c].get<glm::vec<R, T, Q>>();
    }
};

}  // namespace nlohmann

namespace grader {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MeshView, model, eye, target, up, light, color, shading, width, height)

}  // namespace grader
