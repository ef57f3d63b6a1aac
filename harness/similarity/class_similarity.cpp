#include "similarity/class_similarity.hpp"

#include "batch/submissions.hpp"
#include "catalog/catalog.hpp"
#include "files/text_files.hpp"
#include "process/process.hpp"

#include <algorithm>
#include <atomic>
#include <system_error>
#include <thread>

namespace grader {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> text_of(const fs::path& file)
{
    std::error_code error;
    if (!fs::is_regular_file(fs::symlink_status(file, error)))  // a link is not followed
        return std::nullopt;
    try {
        return read_text(file);
    } catch (std::runtime_error const&) {
        return std::nullopt;
    }
}

}  // namespace

bool is_graded_folder(const fs::path& folder)
{
    return fs::is_regular_file(folder / "summary.json") && fs::is_directory(folder / "students");
}

std::vector<StudentFolder> submissions_to_compare(const fs::path& folder, const fs::path& taken_into,
                                                  std::vector<std::string>& not_taken)
{
    std::vector<StudentFolder> found;
    if (is_graded_folder(folder)) {
        for (fs::directory_entry const& entry : fs::directory_iterator(folder / "students"))
            if (fs::is_directory(entry.symlink_status()) && fs::is_directory(entry.path() / "submission"))
                found.push_back({entry.path().filename().string(), entry.path() / "submission"});
        std::sort(found.begin(), found.end(), [](auto const& a, auto const& b) { return a.student < b.student; });
        return found;
    }
    std::vector<std::string> ignored;
    fs::remove_all(taken_into);
    for (SubmissionSource const& source : find_submissions(folder, ignored)) {
        fs::path const prepared = taken_into / "students" / source.student;
        try {
            Taken const taken = take_submission(source, taken_into / "unpacked" / source.student, prepared);
            if (!taken.problem.empty())
                not_taken.push_back(source.student + ": " + taken.problem);
            else
                found.push_back({source.student, prepared});
        } catch (std::exception const& e) {  // a name the file system refuses (red team 21), a folder it cannot read
            not_taken.push_back(source.student + ": " + e.what());
        }
    }
    return found;
}

ClassSimilarity compare_class(const std::vector<StudentFolder>& submissions, const Rubric& rubric,
                              const Toolchain& toolchain, const std::vector<std::string>& exercises,
                              const SimOptions& options, int jobs)
{
    auto const start = Clock::now();
    ClassSimilarity result;
    result.threshold = rubric.similarity.report_above;
    result.submissions = submissions.size();
    result.tool = "sim_c++ and sim_c (Debian's similarity-tester)";
    for (RubricExercise const& e : rubric.exercises) {
        ExerciseSpec const* spec = find_exercise(e.name);
        if (!spec || (!exercises.empty() && std::find(exercises.begin(), exercises.end(), e.name) == exercises.end()))
            continue;
        for (std::string const& file : spec->submitted_files()) {
            ComparedFile compared;
            compared.input.exercise = e.name;
            compared.input.file = file;
            compared.input.threshold = result.threshold;
            compared.input.stub = text_of(toolchain.repository / "exercises" / file).value_or("");
            compared.input.reference = text_of(toolchain.repository / "solutions" / file);
            for (StudentFolder const& s : submissions)
                if (auto text = text_of(s.folder / file))
                    compared.input.handed_in.push_back({s.student, std::move(*text)});
            result.files.push_back(std::move(compared));
        }
    }
    // each file's sim on its own, as many at once as there are cores
    std::atomic<std::size_t> next{0};
    int const threads = std::max(1, jobs > 0 ? jobs : int(std::thread::hardware_concurrency()));
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
        workers.emplace_back([&] {
            for (std::size_t k; (k = next++) < result.files.size();)
                result.files[k].result = compare_file(result.files[k].input, options);
        });
    for (std::thread& worker : workers)
        worker.join();
    result.seconds = seconds_since(start);
    return result;
}

}  // namespace grader
