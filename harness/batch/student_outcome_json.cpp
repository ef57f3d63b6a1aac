#include "student_outcome_json.hpp"

namespace grader {

using ojson = nlohmann::ordered_json;

ojson student_outcome_json(const StudentOutcome& s)
{
    ojson taken = ojson::array();
    for (TakenFile const& f : s.taken.files)
        taken.push_back({{"file", f.file}, {"from", f.from}});
    ojson changes = ojson::array();
    for (ScoreChange const& c : s.changes)
        changes.push_back({{"exercise", c.exercise}, {"test", c.test}, {"before", c.before}, {"after", c.after}, {"why", c.why}});
    return {{"student", s.source.student}, {"source", s.source.path.string()}, {"state", s.state},
            {"failed", s.failed},          {"error", s.error},                 {"seconds", s.seconds},
            {"root", s.taken.root},        {"taken", taken},                   {"missing", s.taken.missing},
            {"ignored", s.taken.ignored},  {"passed_over", s.taken.passed_over}, {"problem", s.taken.problem},
            {"changes", changes}};
}

StudentOutcome student_outcome_from(const StrictJson& j)
{
    StudentOutcome s;
    s.source.student = j.get<std::string>("student");
    s.source.path = j.get<std::string>("source");
    s.state = j.get<std::string>("state");
    s.failed = j.get<bool>("failed");
    s.error = j.get<std::string>("error");
    s.seconds = j.get<double>("seconds");
    s.taken.root = j.get<std::string>("root");
    for (StrictJson const& f : j.elements("taken"))
        s.taken.files.push_back({f.get<std::string>("file"), f.get<std::string>("from")});
    s.taken.missing = j.get<std::vector<std::string>>("missing");
    s.taken.ignored = j.get<std::vector<std::string>>("ignored");
    if (j.has("passed_over"))  // (summaries written before it)
        s.taken.passed_over = j.get<std::vector<std::string>>("passed_over");
    s.taken.problem = j.get<std::string>("problem");
    for (StrictJson const& c : j.elements("changes"))
        s.changes.push_back({c.get<std::string>("exercise"), c.get<std::string>("test"), c.get<double>("before"),
                             c.get<double>("after"), c.get<std::string>("why")});
    return s;
}

}  // namespace grader
