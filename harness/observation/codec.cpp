#include "codec.hpp"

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
    throw DecodeError("expected a number, found " + j.dump());
}

int decode_int(const json& j)
{
    if (!j.is_number_integer())
        throw DecodeError("expected an integer, found " + j.dump());
    return j.get<int>();
}

bool decode_bool(const json& j)
{
    if (!j.is_boolean())
        throw DecodeError("expected true or false, found " + j.dump());
    return j.get<bool>();
}

}  // namespace grader
