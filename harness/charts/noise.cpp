#include "noise.hpp"

#include <fmt/format.h>

#include <map>

namespace grader {

namespace {

struct Timed {
    std::size_t series;
    Spread spread;
};

bool overlap(const Spread& a, const Spread& b) { return a.low <= b.high && b.low <= a.high; }

}  // namespace

void mark_noise(Chart& chart)
{
    int compared = 0, noisy = 0;
    std::vector<std::string> examples;
    for (bool const cost_on_x : {true, false}) {
        std::map<std::string, std::vector<Timed>> at;  // by the place on the other axis
        for (std::size_t s = 0; s < chart.series.size(); ++s)
            for (ChartPoint const& p : chart.series[s].points) {
                std::optional<Spread> const& spread = cost_on_x ? p.x_spread : p.y_spread;
                if (spread)
                    at[p.label.empty() ? fmt::format("{:g}", cost_on_x ? p.y : p.x) : p.label].push_back({s, *spread});
            }
        for (auto const& [place, timed] : at)
            for (std::size_t a = 0; a < timed.size(); ++a)
                for (std::size_t b = a + 1; b < timed.size(); ++b) {
                    if (timed[a].series == timed[b].series)
                        continue;
                    ++compared;
                    if (!overlap(timed[a].spread, timed[b].spread))
                        continue;
                    ++noisy;
                    if (examples.size() < 3)
                        examples.push_back(fmt::format("\"{}\" and \"{}\" at {}", chart.series[timed[a].series].name,
                                                       chart.series[timed[b].series].name, place));
                }
    }
    if (noisy == 0)
        return;
    std::string named;
    for (std::string const& e : examples)
        named += (named.empty() ? "" : "; ") + e;
    chart.noise = fmt::format("{} of the {} pairs of costs compared differ by less than their spread (the middle half of "
                              "the runs, drawn as bars): read them as equal, e.g. {}",
                              noisy, compared, named);
}

}  // namespace grader
