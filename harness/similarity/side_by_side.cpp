#include "similarity/side_by_side.hpp"

#include "similarity/compared_text.hpp"

#include <fmt/format.h>


namespace grader {

using json = nlohmann::json;

namespace {

constexpr int golden_hue_step = 137;  // consecutive runs get hues far apart

struct Mark {
    int run = -1;         // the shared run the line is in (-1: none)
    bool stub = false;    // the starter code's
    std::string other;    // "lines 10-14 of bob's"
};

json column(const std::string& name, const std::string& text, const std::vector<Mark>& marks)
{
    json lines = json::array();
    std::vector<std::string> const shown = text_lines(text);
    for (std::size_t k = 0; k < shown.size(); ++k) {
        Mark const& m = k < marks.size() ? marks[k] : Mark{};
        std::string style, cls = "plain", title;
        if (m.stub)
            cls = "stub", title = "the starter code";
        else if (m.run >= 0) {
            cls = "shared";
            style = fmt::format("background: hsl({}, 70%, 85%)", (m.run * golden_hue_step) % 360);
            title = fmt::format("shared passage {}: {}", m.run + 1, m.other);
        }
        lines.push_back({{"number", k + 1}, {"text", shown[k]}, {"class", cls}, {"style", style}, {"title", title}});
    }
    return {{"name", name}, {"lines", lines}};
}

void mark(std::vector<Mark>& marks, int first, int last, const std::function<void(Mark&)>& how)
{
    for (int line = std::max(first, 1); line <= last && line <= int(marks.size()); ++line)
        how(marks[line - 1]);
}

}  // namespace

json side_by_side(const FileSimilarity& file, const SideBySideText& left, const SideBySideText& right)
{
    SideBySideText const sides[2] = {left, right};
    std::vector<Mark> marks[2];
    for (int s = 0; s < 2; ++s) {
        marks[s].resize(text_lines(file.texts[sides[s].text]).size());
        if (file.stub >= 0)
            for (SimRun const& run : file.sim.runs_of(sides[s].text, file.stub)) {
                bool const first = run.a == sides[s].text;
                mark(marks[s], first ? run.a_first : run.b_first, first ? run.a_last : run.b_last, [](Mark& m) { m.stub = true; });
            }
    }
    int shared = 0;
    for (SimRun const& run : file.sim.runs_of(left.text, right.text)) {
        bool const left_is_a = run.a == left.text;
        int const id = shared++;
        int const first[2] = {left_is_a ? run.a_first : run.b_first, left_is_a ? run.b_first : run.a_first};
        int const last[2] = {left_is_a ? run.a_last : run.b_last, left_is_a ? run.b_last : run.a_last};
        for (int s = 0; s < 2; ++s)
            mark(marks[s], first[s], last[s], [&](Mark& m) {
                m.run = id, m.other = fmt::format("lines {}-{} of {}", first[1 - s], last[1 - s], sides[1 - s].name);
            });
    }
    return {{"columns", json::array({column(left.name, file.texts[left.text], marks[0]),
                                     column(right.name, file.texts[right.text], marks[1])})},
            {"shared_runs", shared}};
}

}  // namespace grader
