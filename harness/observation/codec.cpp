#include "codec.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace grader {

json encode(float x)
{
    if (std::isnan(x))
        return "nan";
    if (std::isinf(x))
        return x > 0 ? "inf" : "-inf";
    return x;
}

namespace {

char const base64_digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

std::string to_base64(std::string_view bytes_text)
{
    std::vector<std::uint8_t> const bytes(bytes_text.begin(), bytes_text.end());
    return to_base64(bytes);
}

std::string to_base64(const std::vector<std::uint8_t>& bytes)
{
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t k = 0; k < bytes.size(); k += 3) {
        std::uint32_t const n = std::uint32_t(bytes[k]) << 16 | (k + 1 < bytes.size() ? bytes[k + 1] << 8 : 0) |
                                (k + 2 < bytes.size() ? bytes[k + 2] : 0);
        text += base64_digits[n >> 18 & 63];
        text += base64_digits[n >> 12 & 63];
        text += k + 1 < bytes.size() ? base64_digits[n >> 6 & 63] : '=';
        text += k + 2 < bytes.size() ? base64_digits[n & 63] : '=';
    }
    return text;
}

namespace {

std::vector<std::uint8_t> from_base64(const std::string& text)
{
    // each character's digit, 64 for none (a table: a render's 16,384 pixels are 21,848 of them)
    static std::array<std::uint8_t, 256> const digits = [] {
        std::array<std::uint8_t, 256> table;
        table.fill(64);
        for (std::uint8_t k = 0; base64_digits[k]; ++k)
            table[std::uint8_t(base64_digits[k])] = k;
        return table;
    }();
    std::vector<std::uint8_t> bytes;
    bytes.reserve(text.size() / 4 * 3);
    std::uint32_t n = 0;
    int bits = 0;
    for (char c : text) {
        if (c == '=')
            break;
        std::uint8_t const digit = digits[std::uint8_t(c)];
        if (digit == 64)
            throw DecodeError("an image's pixels are not base64");
        n = n << 6 | digit;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes.push_back(std::uint8_t(n >> bits & 255));
        }
    }
    return bytes;
}

}  // namespace

json encode(const Image& image)
{
    return {{"width", image.width}, {"height", image.height}, {"rgba", to_base64(image.rgba)}};
}

Image decode_image(const json& j)
{
    if (!j.is_object() || !j.contains("width") || !j.contains("height") || !j.contains("rgba") || !j["rgba"].is_string())
        throw DecodeError("expected an image");
    Image image{decode_int(j["width"]), decode_int(j["height"]), from_base64(j["rgba"].get<std::string>())};
    if (image.width <= 0 || image.height <= 0 || image.width > 4096 || image.height > 4096 ||
        image.rgba.size() != std::size_t(image.width) * image.height * 4)
        throw DecodeError("the image has the wrong size");
    return image;
}

float decode_float(const json& j)
{
    if (j.is_number())
        return j.get<float>();
    if (j == "nan")
        return std::numeric_limits<float>::quiet_NaN();
    if (j == "inf")
        return std::numeric_limits<float>::infinity();
    if (j == "-inf")
        return -std::numeric_limits<float>::infinity();
    throw DecodeError("expected a number, found " + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

int decode_int(const json& j)
{
    if (!j.is_number_integer())
        throw DecodeError("expected an integer, found " + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    return j.get<int>();
}

bool decode_bool(const json& j)
{
    if (!j.is_boolean())
        throw DecodeError("expected true or false, found " + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    return j.get<bool>();
}

}  // namespace grader
