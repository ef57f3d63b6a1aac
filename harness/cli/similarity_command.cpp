// grader similarity: the similarity report of a class folder, or of a batch's output folder.
#include "commands.hpp"

#include "files/temporary_folder.hpp"
#include "similarity/class_similarity.hpp"
#include "similarity/similarity_report.hpp"

#include <fmt/format.h>

namespace grader::cli {

namespace {

bool inside(const fs::path& path, const fs::path& folder)
{
    fs::path const p = fs::weakly_canonical(path), f = fs::weakly_canonical(folder);
    return p == f || p.string().rfind(f.string() + "/", 0) == 0;
}

}  // namespace

ClassSimilarity similarity_of_class(const std::vector<StudentFolder>& submissions, const Rubric& rubric,
                                    const Toolchain& toolchain, const std::vector<std::string>& exercises,
                                    const fs::path& out, Isolation isolation, bool in_class_report)
{
    SimOptions const options{isolation};
    ClassSimilarity const similarity = compare_class(submissions, rubric, toolchain, exercises, options);
    write_similarity_report(similarity, out, in_class_report);
    return similarity;
}

int similarity(const SimilarityArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric rubric = load_rubric_or_default(toolchain, args.rubric);
    check_exercise_names(rubric, args.exercises);
    if (args.above)
        rubric.similarity.report_above = *args.above;
    fs::path const folder = args.folder;
    if (!fs::is_directory(folder))
        throw UsageError(args.folder + ": not a folder");
    for (SimLanguage language : {SimLanguage::cpp, SimLanguage::c})
        if (auto const missing = sim_missing(language))
            throw UsageError(*missing);
    bool const graded = is_graded_folder(folder);
    fs::path const out = !args.out.empty() ? fs::path(args.out) : graded ? folder : fs::path("grader-similarity");
    if (!graded && inside(out, folder))
        throw UsageError("--out " + out.string() + ": must not be inside the class folder (it would be compared too)");
    if (auto const problem = pages_folder_problem(out))
        throw UsageError(*problem);
    Isolation isolation;
    try {
        isolation = choose_isolation(args.sandbox);
    } catch (std::runtime_error const& e) {
        throw UsageError(e.what());
    }
    TemporaryFolder const taken("grader-similarity-taken");
    std::vector<std::string> not_taken;
    std::vector<StudentFolder> const submissions = submissions_to_compare(folder, taken.path() / "class", not_taken);
    for (std::string const& problem : not_taken)
        fmt::print(stderr, "grader: not compared: {}\n", problem);
    ClassSimilarity const similarity = similarity_of_class(submissions, rubric, toolchain, args.exercises, out, isolation,
                                                           graded && fs::equivalent(out, folder));
    fmt::print("{} submission{} compared in {:.1f} s: {}\nSimilarity report: {}\n", submissions.size(),
               submissions.size() == 1 ? "" : "s", similarity.seconds, similarity_outcome(similarity),
               (out / "similarity.html").string());
    return ExitCode::graded;
}

}  // namespace grader::cli
