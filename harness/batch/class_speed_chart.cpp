#include "batch/class_speed_chart.hpp"

#include "files/text_files.hpp"
#include "report/page_template.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// the frame, in pixels
constexpr int left = 60, right = 520, top = 30, bottom = 300;
constexpr int column_x = 534, column_width = 64, width = 610, height = bottom + 46;
constexpr double lowest_ratio = 0.25, highest_ratio = 16;  // the x axis; beyond, a point sits on its edge
constexpr double right_from = 0.9;                         // "right": 90 % of the exercise's other points

double x_of(double ratio)
{
    double const r = std::clamp(ratio, lowest_ratio, highest_ratio);
    return left + (right - left) * (std::log2(r) - std::log2(lowest_ratio)) / (std::log2(highest_ratio) - std::log2(lowest_ratio));
}

// a band above 100 % and below 0 % for the corners' labels, where no point is
constexpr int label_band = 22;
double y_of(double accuracy) { return bottom - label_band - (bottom - top - 2 * label_band) * std::clamp(accuracy, 0.0, 1.0); }

std::string ratio_text(double r) { return r >= 10 ? fmt::format("{:.0f}", r) : r >= 1 ? fmt::format("{:.2g}", r) : fmt::format("{:.2f}", r); }

struct Point {
    std::string name, link;
    double accuracy = 0;
    std::optional<double> ratio;
    double speed_fraction = 0;
};

json chart_view(const std::string& exercise, const std::string& test, const std::vector<Point>& points,
                double full_marks_at, double zero_marks_at)
{
    json view = {{"exercise", exercise}, {"test", test}, {"width", width}, {"height", height}, {"left", left},
                 {"right", right}, {"top", top}, {"bottom", bottom}, {"plot_width", right - left},
                 {"plot_height", bottom - top}, {"column_x", column_x}, {"column_width", column_width},
                 {"column_middle", column_x + column_width / 2}, {"bottom_label", bottom + 14},
                 {"corner_left", left + 6}, {"corner_right", right - 6}, {"corner_top", top + 15},
                 {"corner_bottom", bottom - 7}, {"x_label_x", (left + right) / 2}, {"x_label_y", bottom + 36},
                 {"y_label_y", (top + bottom) / 2}, {"reference_x", x_of(1)}, {"reference_y_top", y_of(1) - 6},
                 {"point_count", points.size()}};
    json x_ticks = json::array(), y_ticks = json::array(), bounds = json::array();
    for (double r = lowest_ratio; r <= highest_ratio; r *= 2)
        x_ticks.push_back({{"x", x_of(r)}, {"label", ratio_text(r) + (r == highest_ratio ? "+" : "")}, {"label_y", bottom + 14}});
    for (int p = 0; p <= 100; p += 25)
        y_ticks.push_back({{"y", y_of(p / 100.0)}, {"label", fmt::format("{} %", p)}, {"label_x", left - 6},
                           {"label_y", y_of(p / 100.0) + 4}});
    for (auto const& [at, what] : {std::pair{full_marks_at, "full marks"}, std::pair{zero_marks_at, "none"}})
        bounds.push_back({{"x", x_of(at)}, {"label", fmt::format("{} ({}x)", what, ratio_text(at))}, {"label_y", top - 6}});
    json shown = json::array();
    int timed = 0, right_and_fast = 0, right_and_slow = 0, fast_and_wrong = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        Point const& p = points[k];
        double const jitter = double(int(k * 37 % 9) - 4);  // apart, the same place every time
        double x;
        std::string ratio;
        if (p.ratio) {
            ++timed;
            x = x_of(*p.ratio) + jitter * 0.5;
            ratio = "ratio " + ratio_text(*p.ratio);
            bool const right_ = p.accuracy >= right_from, fast = *p.ratio <= full_marks_at;
            right_and_fast += right_ && fast;
            right_and_slow += right_ && !fast;
            fast_and_wrong += !right_ && fast;
        }
        else {
            x = column_x + 8 + double(k * 13 % (column_width - 16));
            ratio = "not timed";
        }
        shown.push_back({{"x", x}, {"y", y_of(p.accuracy) + jitter * 0.4}, {"hue", std::lround(120 * p.speed_fraction)},
                         {"link", p.link},
                         {"title", fmt::format("{}: accuracy {} %, {}, speed {} % of its points", p.name,
                                               std::lround(100 * p.accuracy), ratio, std::lround(100 * p.speed_fraction))}});
    }
    view.update({{"x_ticks", x_ticks}, {"y_ticks", y_ticks}, {"bounds", bounds}, {"points", shown}, {"timed", timed},
                 {"not_timed", int(points.size()) - timed}, {"right_and_fast", right_and_fast},
                 {"right_and_slow", right_and_slow}, {"fast_and_wrong", fast_and_wrong}});
    return view;
}

json speed_view(const json& summary, bool anonymous)
{
    try {
        json const& students = summary.at("students");
        // the names shown: pseudonyms 1..N for the students charted, in an order drawn anew
        std::vector<std::string> names, shown;
        std::vector<std::size_t> charted;
        for (json const& s : students) {
            names.push_back(s.at("student").get<std::string>());
            shown.push_back(names.back());
            if (s.contains("exercises"))
                for (auto const& [exercise, e] : s.at("exercises").items())
                    if (e.contains("speed")) {
                        charted.push_back(names.size() - 1);
                        break;
                    }
        }
        if (anonymous) {
            std::shuffle(charted.begin(), charted.end(), std::mt19937(std::random_device{}()));
            for (std::size_t k = 0; k < charted.size(); ++k)
                shown[charted[k]] = fmt::format("student {}", k + 1);
        }

        // the speed tests, in the summary's order: exercise -> test -> the points
        std::vector<std::pair<std::string, std::string>> tests;
        std::map<std::pair<std::string, std::string>, std::vector<Point>> points;
        std::map<std::pair<std::string, std::string>, std::pair<double, double>> bounds;
        for (std::size_t k = 0; k < students.size(); ++k) {
            json const& s = students[k];
            if (!s.contains("exercises"))
                continue;
            for (auto const& [exercise, e] : s.at("exercises").items()) {
                if (!e.contains("speed"))
                    continue;
                double timed_score = 0, timed_max = 0;
                for (auto const& [test, t] : e.at("speed").items()) {
                    timed_score += t.at("score").get<double>();
                    timed_max += t.at("max_score").get<double>();
                }
                double const rest = e.at("max_score").get<double>() - timed_max;
                // clamped: a summary's odd numbers (red team 21: a max_score of 1e-300) draw no point off the chart
                double const accuracy = rest > 1e-9 ? std::clamp((e.at("score").get<double>() - timed_score) / rest, 0.0, 1.0) : 1;
                for (auto const& [test, t] : e.at("speed").items()) {
                    std::pair<std::string, std::string> const key{exercise, test};
                    if (!points.count(key))
                        tests.push_back(key);
                    bounds[key] = {t.at("full_marks_at").get<double>(), t.at("zero_marks_at").get<double>()};
                    double const max = t.at("max_score").get<double>();
                    Point p{shown[k], anonymous ? "" : "students/" + names[k] + "/index.html", accuracy};
                    if (!t.at("ratio").is_null())
                        p.ratio = t.at("ratio").get<double>();
                    p.speed_fraction = max > 1e-9 ? std::clamp(t.at("score").get<double>() / max, 0.0, 1.0) : 0;
                    points[key].push_back(p);
                }
            }
        }
        json charts = json::array();
        for (auto const& key : tests) {
            std::vector<Point>& list = points[key];
            if (anonymous)  // in the pseudonyms' order: the order of the names would tell them
                std::sort(list.begin(), list.end(), [](const Point& a, const Point& b) { return a.name < b.name; });
            charts.push_back(chart_view(key.first, key.second, list, bounds[key].first, bounds[key].second));
        }
        return {{"anonymous", anonymous}, {"students", students.size()}, {"charts", charts}};
    } catch (json::exception const& e) {
        throw std::runtime_error(std::string("summary.json: ") + e.what());
    }
}

}  // namespace

std::string class_speed_page(const json& summary, bool anonymous)
{
    return render_page("Speed against accuracy", class_speed_template(), speed_view(summary, anonymous));
}

int write_class_speed_page(const fs::path& graded, const fs::path& page, bool anonymous)
{
    json const summary = read_json_or_null(graded / "summary.json");
    if (summary.is_null())
        throw std::runtime_error((graded / "summary.json").string() + ": missing or not JSON (is it a `grader batch` --out?)");
    json const view = speed_view(summary, anonymous);
    write_text(page.empty() ? graded / "speed.html" : page, render_page("Speed against accuracy", class_speed_template(), view));
    return int(view["charts"].size());
}

}  // namespace grader
