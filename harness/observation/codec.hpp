// Values travel from the test program to the judge as JSON. Floats are written exactly (JSON
// numbers round-trip a float), and NaN and infinities as the strings "nan", "inf", "-inf",
// since JSON has no number for them. nullopt is null.
#pragma once

#include "images/image.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

using json = nlohmann::json;

// A value the judge cannot read: wrong shape or type.
struct DecodeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

json encode(float x);
std::string to_base64(const std::vector<std::uint8_t>& bytes);  // RFC 4648, with padding
std::string to_base64(std::string_view bytes);
inline json encode(int x) { return x; }
inline json encode(unsigned x) { return x; }
inline json encode(bool b) { return b; }

template <glm::length_t N, class T, glm::qualifier Q>
json encode(const glm::vec<N, T, Q>& v)
{
    json array = json::array();
    for (glm::length_t k = 0; k < N; ++k)
        array.push_back(encode(v[k]));
    return array;
}

// column by column, as GLM stores it
template <glm::length_t C, glm::length_t R, glm::qualifier Q>
json encode(const glm::mat<C, R, float, Q>& m)
{
    json array = json::array();
    for (glm::length_t c = 0; c < C; ++c)
        for (glm::length_t r = 0; r < R; ++r)
            array.push_back(encode(m[c][r]));
    return array;
}

template <class T>
json encode(const std::optional<T>& value)
{
    return value ? encode(*value) : json(nullptr);
}

template <class T>
json encode(const std::vector<T>& values)
{
    json array = json::array();
    for (T const& v : values)
        array.push_back(encode(v));
    return array;
}

// an image as {"width": W, "height": H, "rgba": BASE64}
json encode(const Image& image);
Image decode_image(const json& j);

float decode_float(const json& j);
int decode_int(const json& j);
bool decode_bool(const json& j);

template <glm::length_t N, class T>
glm::vec<N, T> decode_vec(const json& j)
{
    if (!j.is_array() || j.size() != N)
        throw DecodeError("expected an array of " + std::to_string(N) + " numbers");
    glm::vec<N, T> v;
    for (glm::length_t k = 0; k < N; ++k) {
        if constexpr (std::is_same_v<T, int>)
            v[k] = decode_int(j[k]);
        else
            v[k] = decode_float(j[k]);
    }
    return v;
}

template <glm::length_t C, glm::length_t R>
glm::mat<C, R, float> decode_mat(const json& j)
{
    if (!j.is_array() || j.size() != std::size_t(C * R))
        throw DecodeError("expected an array of " + std::to_string(C * R) + " numbers");
    glm::mat<C, R, float> m;
    for (glm::length_t c = 0; c < C; ++c)
        for (glm::length_t r = 0; r < R; ++r)
            m[c][r] = decode_float(j[c * R + r]);
    return m;
}

template <class Decode>
auto decode_optional(const json& j, Decode decode) -> std::optional<decltype(decode(j))>
{
    if (j.is_null())
        return std::nullopt;
    return decode(j);
}

template <class Decode>
auto decode_vector(const json& j, Decode decode) -> std::vector<decltype(decode(j))>
{
    if (!j.is_array())
        throw DecodeError("expected an array");
    std::vector<decltype(decode(j))> values;
    values.reserve(j.size());
    for (json const& element : j)
        values.push_back(decode(element));
    return values;
}

}  // namespace grader
