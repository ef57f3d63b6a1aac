#include "merge_shards.hpp"

#include "batch/student_outcome_json.hpp"
#include "files/text_files.hpp"
#include "report/report_json.hpp"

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
void move_image_paths(Report& report, const fs::path& from, const fs::path& to)
{
    for (ExerciseResult& exercise : report.exercises)
        for (TestResult& test : exercise.tests)
            if (test.render)
                for (std::string* path : {&test.render->student_path, &test.render->reference_path, &test.render->difference_path}) {
                    fs::path const relative = fs::path(*path).lexically_relative(from);
                    if (!relative.empty() && *relative.begin() != "..")
                        *path = (to / relative).string();
                }
}

StudentOutcome outcome_of(const StrictJson& entry, const fs::path& folder)
{
    StudentOutcome outcome = student_outcome_from(entry);
    if (!outcome.failed) {
        try {
            outcome.report = read_report(folder / "report.json");
        } catch (JsonShapeError const& e) {
            outcome.error = e.what();
        }
        if (!outcome.report) {
            outcome.failed = true;
            if (outcome.error.empty())
                outcome.error = "no report.json in " + folder.string();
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
        json const& summary = summaries.emplace_back(read_summary(shard));
        StrictJson const fields(summary, (shard / "summary.json").string());
        std::string const label = fields.get<std::string>("shard");
        int index = 0, of = 0;
        if (std::sscanf(label.c_str(), "%d/%d", &index, &of) != 2 || index < 1 || index > of)
            throw MergeError(fmt::format("{}: summary.json has shard \"{}\", not i/N", shard.string(), label));
        if (count && of != count)
            throw MergeError(fmt::format("{} is shard {} but {} is one of {}: shards of different batches",
                                         shard.string(), label, shard_numbers.begin()->second.string(), count));
        if (!rubric.empty() && fields.get<std::string>("rubric_key") != rubric)
            throw MergeError(fmt::format("{} and {} were graded against different rubrics", shard.string(),
                                         shard_numbers.begin()->second.string()));
        count = of;
        rubric = fields.get<std::string>("rubric_key");
        if (!shard_numbers.emplace(index, shard).second)
            throw MergeError(fmt::format("shard {} given twice: {} and {}", label, shard_numbers[index].string(),
                                         shard.string()));
        for (StrictJson const& s : fields.elements("students")) {
            std::string const student = s.get<std::string>("student");
            if (student.empty() || student.find('/') != std::string::npos || student == "." || student == "..")
                throw MergeError(fmt::format("{}: a student named \"{}\" in summary.json", shard.string(), student));
            auto const [where, first] = graded_by.emplace(student, shard);
            if (!first)
                throw MergeError(fmt::format("{} was graded by two shards: {} and {}", student, where->second.string(),
                                             shard.string()));
        }
    }
    for (int k = 1; k <= count; ++k)
        if (!shard_numbers.count(k))
            throw MergeError(fmt::format("shard {}/{} is missing: give every shard's --out", k, count));

    for (std::size_t k = 0; k < shards.size(); ++k) {
        StrictJson const fields(summaries[k], (shards[k] / "summary.json").string());
        for (std::string const& name : fields.get<std::vector<std::string>>("not_submissions"))
            ignored.insert(name);
        merged.seconds = std::max(merged.seconds, fields.get<double>("seconds"));
        for (StrictJson const& s : fields.elements("students")) {
            std::string const student = s.get<std::string>("student");
            fs::path const from = fs::absolute(shards[k]) / "students" / student;
            fs::path const to = fs::absolute(out) / "students" / student;
            fs::remove_all(to);
            fs::create_directories(to);
            if (fs::exists(from))
                fs::copy(from, to, fs::copy_options::recursive);
            StudentOutcome outcome = outcome_of(s, to);
            if (outcome.report) {
                move_image_paths(*outcome.report, from, to);
                write_report(*outcome.report, to / "report.json");
            }
            merged.students.push_back(std::move(outcome));
        }
    }
    std::sort(merged.students.begin(), merged.students.end(),
              [](const StudentOutcome& a, const StudentOutcome& b) { return a.source.student < b.source.student; });
    merged.ignored.assign(ignored.begin(), ignored.end());
    return merged;
}

}  // namespace grader
