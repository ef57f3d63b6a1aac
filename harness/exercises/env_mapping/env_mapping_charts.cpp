// The directions family: the reflected and refracted directions against the exact ones, computed
// here in double precision, over the angle of incidence — where the textbook formula meets
// grazing rays and, out of glass, the critical angle.
#include "charts/families.hpp"

#include <glm/glm.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace grader {

namespace {

// The exact direction (the notes' formulas on the normalised inputs, in double), or nothing when
// the ray is totally reflected.
std::optional<glm::dvec3> exact(const std::string& function, glm::dvec3 I, glm::dvec3 N, double eta)
{
    glm::dvec3 const i = glm::normalize(I);
    glm::dvec3 n = glm::normalize(N);
    if (function == "reflected")
        return glm::normalize(i - 2.0 * glm::dot(n, i) * n);
    if (glm::dot(n, i) > 0)
        n = -n;
    double const c = -glm::dot(n, i), k = 1 - eta * eta * (1 - c * c);
    if (k < 0)
        return std::nullopt;
    return glm::normalize(eta * i + (eta * c - std::sqrt(k)) * n);
}

// The angle between what was returned and the exact direction, in degrees: 0 for a zero vector
// where the ray is totally reflected, 180 for anything else there or a zero vector elsewhere.
double error_degrees(glm::dvec3 returned, const std::optional<glm::dvec3>& truth)
{
    double const length = glm::length(returned);
    if (!std::isfinite(length))
        return 180;
    if (!truth)
        return length < 1e-6 ? 0 : 180;
    if (length < 1e-6)
        return 180;
    // from the chord between the unit vectors: acos of their dot product loses small angles
    return glm::degrees(2 * std::asin(std::min(1.0, glm::length(returned / length - *truth) / 2)));
}

}  // namespace

std::vector<Chart> env_mapping_charts(Measurer& measurer)
{
    Measurement const m = measurer.measure("env_mapping", "measure_directions");
    Chart chart{
        .id = "env_mapping_directions",
        .title = "Environment mapping: reflected and refracted directions against the exact ones",
        .x_label = "angle of incidence (degrees)",
        .y_label = "angle to the exact direction (degrees)",
        .log_y = true,
        .caption = "The incident direction I (length 3) turned from the normal (length 2) to grazing, in float on the GPU, "
                   "against the notes' formulas in double. Into glass (eta = 1/1.5) the ray always refracts; out of it "
                   "(eta = 1.5) it is totally reflected beyond 41.8 degrees, where refracted_direction must return vec3(0): "
                   "a point at 180 degrees (the wrong way, or a direction where there is none, or none where there is one) "
                   "is a mistake. Float keeps about 1e-5 "
                   "degrees, until the grazing angles."};
    for (auto [who, o] : {std::pair{"reference", &m.reference}, std::pair{"yours", &m.student}}) {
        if (!*o)
            continue;
        std::map<std::string, ChartSeries> series;
        int unreadable = 0;
        for (auto const& [k, value] : (*o)->values) {
            try {
                std::string const function = value.at("function");
                double const eta = value.at("eta"), degrees = value.at("degrees");
                glm::dvec3 const I = decode_vec<3, float>(value.at("I")), N = decode_vec<3, float>(value.at("N"));
                glm::dvec3 const returned = decode_vec<3, float>(value.at("result"));
                std::string const name = function == "reflected" ? "reflected"
                                         : eta < 1             ? "refracted into glass"
                                                               : "refracted out of glass";
                ChartSeries& s = series[name];
                s.name = name + ", " + who;
                s.points.push_back({degrees, std::max(1e-7, error_degrees(returned, exact(function, I, N, eta))), ""});
            } catch (const std::exception&) {
                ++unreadable;
            }
        }
        if (unreadable > 0)
            chart.notes.push_back(fmt::format("{} of {} values of {} could not be read", unreadable, (*o)->values.size(),
                                              std::string(who) == "yours" ? "your code" : "the reference"));
        for (auto& [name, s] : series)
            chart.series.push_back(s);
    }
    add_problems(chart, m);
    return {chart};
}

}  // namespace grader
