#pragma once
// A duration as the messages show it: "0.25 s", three significant digits.
#include <cstdio>
#include <string>

namespace grader {

inline std::string seconds_text(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g s", seconds);
    return text;
}

}  // namespace grader
