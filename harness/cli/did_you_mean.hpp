// A name the command line did not know, and the known one it was probably meant to be.
#pragma once

#include <string>
#include <vector>

namespace grader::cli {

// " (did you mean NAME?)" for the known name closest to `given`: at most two letters changed,
// added or removed, or `given` its beginning; "" if none is that close.
std::string did_you_mean(const std::string& given, const std::vector<std::string>& known);

// "a, b, c"
std::string listed(const std::vector<std::string>& names);

}  // namespace grader::cli
