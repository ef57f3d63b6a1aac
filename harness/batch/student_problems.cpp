#include "student_problems.hpp"

#include "catalog/catalog.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

namespace grader {

const std::vector<std::string>& problem_kinds()
{
    static std::vector<std::string> const kinds = {"not graded",  "unreadable archive", "does not compile", "does not link",
                                                    "harness error", "timed out",        "crashed",          "files missing",
                                                    "files skipped"};
    return kinds;
}

std::string StudentProblem::text() const
{
    std::string listed;
    for (std::string const& w : where)
        listed += (listed.empty() ? "" : ", ") + w;
    return listed.empty() ? kind : kind + ": " + listed;
}

namespace {

// The exercise whose file it is (NAME.cpp, shaders/NAME.glsl, or another of its shaders).
std::string exercise_of_file(const std::string& file)
{
    for (ExerciseSpec const& e : catalog()) {
        std::vector<std::string> const files = e.submitted_files();
        if (std::find(files.begin(), files.end(), file) != files.end())
            return e.name;
    }
    return "";
}

// A skipped file the instructor should hear of: not a header (the harness compiles against its
// own, the contract's), nor an archiver's or a system's own (.DS_Store, __MACOSX/, .git/).
bool worth_saying(const std::string& file)
{
    std::filesystem::path const path(file);
    for (std::filesystem::path const& part : path)
        if (part.string().rfind('.', 0) == 0 || part == "__MACOSX")
            return false;
    std::string const extension = path.extension().string();
    return extension != ".hpp" && extension != ".h";
}

}  // namespace

std::vector<StudentProblem> problems_of(const StudentOutcome& student)
{
    std::vector<StudentProblem> found;
    for (std::string const& kind : problem_kinds())
        found.push_back({kind, {}});
    auto const add = [&](const std::string& kind, const std::string& where, const std::string& exercise = "") {
        auto const it = std::find_if(found.begin(), found.end(), [&](const StudentProblem& p) { return p.kind == kind; });
        it->where.push_back(where);
        if (!exercise.empty() && std::find(it->exercises.begin(), it->exercises.end(), exercise) == it->exercises.end())
            it->exercises.push_back(exercise);
    };
    if (student.failed)
        add("not graded", student.error);
    if (!student.taken.problem.empty())
        add("unreadable archive", student.taken.problem);
    if (student.report && student.taken.problem.empty())
        for (ExerciseResult const& e : student.report->exercises) {
            switch (e.status) {
            case ExerciseStatus::compile_error: add("does not compile", e.name, e.name); break;
            case ExerciseStatus::link_error: add("does not link", e.name, e.name); break;
            case ExerciseStatus::harness_error: add("harness error", e.name, e.name); break;
            case ExerciseStatus::graded:
            case ExerciseStatus::missing: break;
            }
            for (auto const& [status, kind] : {std::pair{Status::timeout, "timed out"}, std::pair{Status::crashed, "crashed"}}) {
                std::vector<std::string> tests;
                for (TestResult const& t : e.tests)
                    if (t.status == status)
                        tests.push_back(e.name + "." + t.name);
                if (!tests.empty() && tests.size() == e.tests.size())
                    add(kind, e.name, e.name);  // every test: the exercise
                else
                    for (std::string const& test : tests)
                        add(kind, test, e.name);
            }
        }
    if (student.taken.problem.empty()) {
        for (std::string const& file : student.taken.missing) {
            std::string const exercise = exercise_of_file(file);
            bool const graded = !student.report || std::any_of(student.report->exercises.begin(), student.report->exercises.end(),
                                                               [&](const ExerciseResult& e) { return e.name == exercise; });
            if (graded)  // (a batch of some exercises: the others' files are not looked for)
                add("files missing", file, exercise);
        }
        for (std::string const& file : student.taken.ignored)
            if (worth_saying(file))
                add("files skipped", file);
        for (std::string const& entry : student.taken.passed_over)
            add("files skipped", entry);
    }
    found.erase(std::remove_if(found.begin(), found.end(), [](const StudentProblem& p) { return p.where.empty(); }), found.end());
    return found;
}

std::string problems_text(const std::vector<StudentProblem>& problems)
{
    std::string text;
    for (StudentProblem const& p : problems)
        text += (text.empty() ? "" : "; ") + p.text();
    return text;
}

bool not_graded(const StudentOutcome& student) { return student.failed || !student.taken.problem.empty(); }

}  // namespace grader
