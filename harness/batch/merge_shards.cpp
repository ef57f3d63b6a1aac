#include "merge_shards.hpp"

#include "files/text_files.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <set>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json read_summary(const fs::path& shard)
{
    fs::path const path = shard / "summary.json";
    std::ifstream in(path);
    if (!in)
        throw MergeError(fmt::format("{}: no summary.json (is it the --out of a `grader batch`?)", shard.string()));
    try {
        return json::parse(in);
    } catch (json::exception const& e) {
        throw MergeError(fmt::format("{}: {}", path.string(), e.what()));
    }
}

// The report's image paths pointed into the shard; they now point into `out`.
void move_image_paths(json& report, const fs::path& from, const fs::path& to)
{
    if (!report.is_object() || !report.contains("exercises"))
        return;
    for (json& exercise : report["exercises"]) {
        if (!exercise.contains("tests"))
            continue;
        for (json& test : exercise["tests"])
            if (test.contains("render") && test["render"].contains("images"))
                for (auto& [which, path] : test["render"]["images"].items()) {
                    fs::path const relative = fs::path(path.get<std::string>()).lexically_relative(from);
                    if (!relative.empty() && *relative.begin() != "..")
                        path = (to / relative).string();
                }
    }
}

StudentOutcome outcome_of(const json& s, const fs::path& folder)
{
    StudentOutcome outcome;
    outcome.source.student = s.at("student").get<std::string>();
    outcome.source.path = s.value("source", "");
    outcome.state = s.value("state", "");
    outcome.failed = s.value("failed", false);
    outcome.error = s.value("error", "");
    outcome.seconds = s.value("seconds", 0.0);
    outcome.taken.root = s.value("root", "");
    for (json const& f : s.value("taken", json::array()))
        outcome.taken.files.push_back({f.value("file", ""), f.value("from", "")});
    outcome.taken.missing = s.value("missing", std::vector<std::string>{});
    outcome.taken.ignored = s.value("ignored", std::vector<std::string>{});
    outcome.taken.problem = s.value("problem", "");
    for (json const& c : s.value("changes", json::array()))
        outcome.changes.push_back({c.value("exercise", ""), c.value("test", ""), c.value("before", 0.0),
                                   c.value("after", 0.0), c.value("why", "")});
    if (!outcome.failed) {
        outcome.report = read_json_or_null(folder / "report.json");
        if (outcome.report.is_null()) {
            outcome.failed = true;
            outcome.error = "no readable report.json in " + folder.string();
        }
    }
    return outcome;
}

}  // namespace

BatchResult merge_shards(const std::vector<fs::path>& shards, const fs::path& out)
{
    BatchResult merged;
    std::map<std::string, fs::path> graded_by;  // student -> shard
    std::map<int, fs::path> shard_numbers;
    std::set<std::string> ignored;
    int count = 0;
    std::string rubric;
    std::vector<json> summaries;
    for (fs::path const& shard : shards) {
        json summary = read_summary(shard);
        std::string const label = summary.value("shard", "1/1");
        int index = 0, of = 0;
        if (std::sscanf(label.c_str(), "%d/%d", &index, &of) != 2 || index < 1 || index > of)
            throw MergeError(fmt::format("{}: summary.json has shard \"{}\", not i/N", shard.string(), label));
        if (count && of != count)
            throw MergeError(fmt::format("{} is shard {} but {} is one of {}: shards of different batches",
                                         shard.string(), label, shard_numbers.begin()->second.string(), count));
        if (!rubric.empty() && summary.value("rubric_key", "") != rubric)
            throw MergeError(fmt::format("{} and {} were graded against different rubrics", shard.string(),
                                         shard_numbers.begin()->second.string()));
        count = of;
        rubric = summary.value("rubric_key", "");
        if (!shard_numbers.emplace(index, shard).second)
            throw MergeError(fmt::format("shard {} given twice: {} and {}", label, shard_numbers[index].string(),
                                         shard.string()));
        for (json const& s : summary.value("students", json::array())) {
            std::string const student = s.value("student", "");
            if (student.empty() || student.find('/') != std::string::npos || student == "." || student == "..")
                throw MergeError(fmt::format("{}: a student named \"{}\" in summary.json", shard.string(), student));
            auto const [where, first] = graded_by.emplace(student, shard);
            if (!first)
                throw MergeError(fmt::format("{} was graded by two shards: {} and {}", student, where->second.string(),
                                             shard.string()));
        }
        summaries.push_back(std::move(summary));
    }
    for (int k = 1; k <= count; ++k)
        if (!shard_numbers.count(k))
            throw MergeError(fmt::format("shard {}/{} is missing: give every shard's --out", k, count));

    for (std::size_t k = 0; k < shards.size(); ++k) {
        json const& summary = summaries[k];
        for (std::string const& name : summary.value("not_submissions", std::vector<std::string>{}))
            ignored.insert(name);
        merged.seconds = std::max(merged.seconds, summary.value("seconds", 0.0));
        for (json const& s : summary.value("students", json::array())) {
            std::string const student = s.value("student", "");
            fs::path const from = fs::absolute(shards[k]) / "students" / student;
            fs::path const to = fs::absolute(out) / "students" / student;
            fs::remove_all(to);
            fs::create_directories(to);
            if (fs::exists(from))
                fs::copy(from, to, fs::copy_options::recursive);
            StudentOutcome outcome = outcome_of(s, to);
            move_image_paths(outcome.report, from, to);
            if (!outcome.report.is_null())
                write_text(to / "report.json", outcome.report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
            merged.students.push_back(std::move(outcome));
        }
    }
    std::sort(merged.students.begin(), merged.students.end(),
              [](const StudentOutcome& a, const StudentOutcome& b) { return a.source.student < b.source.student; });
    merged.ignored.assign(ignored.begin(), ignored.end());
    return merged;
}

}  // namespace grader
