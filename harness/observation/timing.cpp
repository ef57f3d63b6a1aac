#include "timing.hpp"

#include <algorithm>

namespace grader {

Timing timing_of(std::vector<double> samples)
{
    if (samples.empty())
        return {};
    std::sort(samples.begin(), samples.end());
    auto const at = [&](double q) { return samples[std::size_t(q * double(samples.size() - 1) + 0.5)]; };
    return {samples[samples.size() / 2], at(0.25), at(0.75)};
}

nlohmann::json timing_json(const std::vector<double>& samples)
{
    Timing const t = timing_of(samples);
    return {{"median", t.median}, {"q1", t.q1}, {"q3", t.q3}};
}

Timing timing_from(const nlohmann::json& value)
{
    if (value.is_number())
        return {value.get<double>(), value.get<double>(), value.get<double>()};
    return {value.at("median").get<double>(), value.at("q1").get<double>(), value.at("q3").get<double>()};
}

}  // namespace grader
