// The spread of the speed test: bresenham's `speed` graded RUNS times for the reference's code and
// for a correct one that inserts each pixel at the front (a ratio between the rubric's bounds),
// with the ratio and the points of each run. Usage: speed_spread [RUNS]
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
    int const runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    fs::path const slow = fs::temp_directory_path() / "grader-speed-spread";
    fs::remove_all(slow);
    fs::create_directories(slow);
    std::ifstream in(toolchain.repository / "solutions/bresenham.cpp");
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    source = std::regex_replace(source, std::regex(R"(pixels\.push_back\(\{x, y\}\);)"), "pixels.insert(pixels.begin(), glm::ivec2(x, y));");
    source = std::regex_replace(source, std::regex(R"(    \}\n    return pixels;\n\}\n\n\}  // namespace\n)"),
                                "    }\n    std::reverse(pixels.begin(), pixels.end());\n    return pixels;\n}\n\n}  // namespace\n");
    std::ofstream(slow / "bresenham.cpp") << source;

    for (auto [name, folder] : {std::pair{"the reference's code", toolchain.repository / "solutions"},
                                std::pair{"inserting at the front", slow}}) {
        std::vector<double> ratios;
        std::map<double, int> points;
        for (int k = 0; k < runs; ++k) {
            fs::path const report = slow / "report.json";
            grader::SpawnOptions options;
            options.argv = {GRADER_BENCH_GRADER, "grade", "--source", folder.string(), "--exercise", "bresenham", "--out", "",
                            "--json", report.string()};
            options.environment = grader::minimal_environment({"TMPDIR"});
            grader::run_command(options, 120, 1 << 20);
            std::ifstream r(report);
            nlohmann::json const j = nlohmann::json::parse(r);
            for (auto const& t : j["exercises"][0]["tests"])
                if (t["name"] == "speed") {
                    std::smatch m;
                    std::string const output = t["output"];
                    if (std::regex_search(output, m, std::regex(R"(ratio ([0-9.]+))")))
                        ratios.push_back(std::stod(m[1]));
                    ++points[t["score"].get<double>()];
                }
        }
        std::sort(ratios.begin(), ratios.end());
        std::string p;
        for (auto [score, count] : points)
            p += fmt::format("{}{:g} x{}", p.empty() ? "" : ", ", score, count);
        fmt::print("{:<24} ratio min {:.2f}, median {:.2f}, max {:.2f}; points: {}\n", name, ratios.front(),
                   ratios[ratios.size() / 2], ratios.back(), p);
    }
    fs::remove_all(slow);
    return 0;
}
