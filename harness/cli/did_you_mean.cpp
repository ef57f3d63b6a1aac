#include "did_you_mean.hpp"

#include <algorithm>
#include <numeric>

namespace grader::cli {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t(0));
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t const above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string did_you_mean(const std::string& given, const std::vector<std::string>& known)
{
    std::string best;
    std::size_t best_distance = 3;
    for (std::string const& name : known) {
        std::size_t const d = !given.empty() && name.rfind(given, 0) == 0 ? 0 : edit_distance(given, name);
        if (d < best_distance)
            best = name, best_distance = d;
    }
    return best.empty() ? "" : " (did you mean " + best + "?)";
}

std::string listed(const std::vector<std::string>& names)
{
    std::string text;
    for (std::string const& name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text;
}

}  // namespace grader::cli
