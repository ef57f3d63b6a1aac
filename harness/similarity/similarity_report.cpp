#include "similarity/similarity_report.hpp"

#include "files/csv.hpp"
#include "files/text_files.hpp"
#include "report/page_template.hpp"
#include "similarity/side_by_side.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr std::size_t pages_per_file = 100;  // side-by-side pages, the most similar pairs first
constexpr std::size_t rows_per_file = 200;   // the page's rows of pairs; similarity.csv has every pair kept
constexpr const char* reference_name = "the reference solution";
constexpr const char* pages_marker = ".similarity-pages";

std::string percent(double fraction) { return std::to_string(std::lround(100 * fraction)); }

// "scanline-scanline.cpp", "phong-shaders-phong.glsl": a file's folder and anchor
std::string file_key(const ComparedFile& f)
{
    std::string key = f.input.exercise + "-" + f.input.file;
    for (char& c : key)
        if (c == '/' || c == '.')
            c = '-';
    return key;
}

// Writes the side-by-side page of two texts in OUT/similarity/KEY/PAGE.html; returns its link from OUT.
std::string write_pair_page(const ComparedFile& f, const SideBySideText& a, const SideBySideText& b, double similarity,
                            const std::string& summary, const std::string& page, const fs::path& out)
{
    json view = side_by_side(f.result, a, b);
    std::string const link = "similarity/" + file_key(f) + "/" + page + ".html";
    view.update({{"percent", percent(similarity)}, {"summary", summary}, {"anchor", file_key(f)}});
    write_text(out / link, render_page(f.input.file + ": " + a.name + " and " + b.name, similarity_pair_template(), view));
    return link;
}

// A student's text in the comparison (-1 when theirs was not compared)
int text_of(const FileSimilarity& r, const std::string& student)
{
    auto const it = r.text_of_student.find(student);
    return it == r.text_of_student.end() || r.texts.empty() ? -1 : it->second;
}

}  // namespace

std::optional<std::string> pages_folder_problem(const fs::path& out)
{
    fs::path const pages = out / "similarity";
    std::error_code error;
    if (!fs::exists(fs::symlink_status(pages, error)))
        return std::nullopt;
    if (fs::is_directory(fs::symlink_status(pages, error)) && fs::is_regular_file(fs::symlink_status(pages / pages_marker, error)))
        return std::nullopt;
    return pages.string() + " is not the similarity report's pages folder (it has no " + pages_marker +
           "): move it, or give another --out";
}

std::string similarity_outcome(const ClassSimilarity& similarity)
{
    std::size_t flagged = 0, near = 0;
    std::string problems;
    for (ComparedFile const& f : similarity.files) {
        for (SimilarPair const& p : f.result.pairs)
            flagged += p.similarity >= similarity.threshold;
        near += f.result.near_reference.size();
        if (!f.result.problem.empty())
            problems += "\nnot compared: " + f.input.file + ": " + f.result.problem;
    }
    return fmt::format("{} pair{} at or above {} %, {} submitted file{} close to the reference{}", flagged,
                       flagged == 1 ? "" : "s", percent(similarity.threshold), near, near == 1 ? "" : "s", problems);
}

void write_similarity_report(const ClassSimilarity& similarity, const fs::path& out, bool in_class_report)
{
    // OUT/similarity/ is the report's own: an earlier run's pages are removed (their pairs may be
    // gone), but a folder of that name the report did not make (a class folder called similarity,
    // red team 21) is never touched
    fs::path const pages = out / "similarity";
    if (auto const problem = pages_folder_problem(out))
        throw std::runtime_error(*problem);
    fs::remove_all(pages);
    write_text(pages / pages_marker, "the side-by-side pages of the similarity report (similarity.html): rewritten by each run\n");
    json files = json::array(), near = json::array(), problems = json::array();
    nlohmann::ordered_json stored = {{"threshold", similarity.threshold}, {"tool", similarity.tool},
                                     {"submissions", similarity.submissions}, {"files", nlohmann::ordered_json::array()}};
    std::string csv = csv_row({"exercise", "file", "student", "other", "similarity", "first_in_second", "second_in_first",
                               "flagged", "note"});
    bool has_reference = false;
    for (ComparedFile const& f : similarity.files) {
        FileSimilarity const& r = f.result;
        has_reference = has_reference || f.input.reference.has_value();
        if (!r.problem.empty())
            problems.push_back(f.input.file + ": not compared: " + r.problem);
        std::size_t pages = 0, flagged = 0;
        for (NearReference const& n : r.near_reference) {
            std::string link;
            if (int const text = text_of(r, n.student); text >= 0 && pages < pages_per_file)
                link = write_pair_page(f, {text, n.student}, {r.reference, reference_name}, n.similarity,
                                       n.student + "'s file and the reference solution.", fmt::format("reference-{}", pages++),
                                       out);
            near.push_back({{"exercise", f.input.exercise}, {"file", f.input.file}, {"student", n.student},
                            {"percent", percent(n.similarity)}, {"link", link}});
            csv += csv_row({f.input.exercise, f.input.file, n.student, "(the reference solution)",
                            fmt::format("{:.2f}", n.similarity), "", "", "yes", "close to the reference"});
        }
        json pairs = json::array();
        nlohmann::ordered_json stored_pairs = nlohmann::ordered_json::array();
        for (SimilarPair const& p : r.pairs) {
            bool const above = p.similarity >= similarity.threshold;
            flagged += above;
            std::string const note = p.both_near_reference ? "both close to the reference" : "";
            std::string link;
            if (above && pages < pages_per_file)
                if (int const a = text_of(r, p.a), b = text_of(r, p.b); a >= 0 && b >= 0)
                    link = write_pair_page(f, {a, p.a}, {b, p.b}, p.similarity,
                                           fmt::format("{} of {}'s own code is found in {}'s, {} of {}'s in {}'s.",
                                                       percent(p.a_in_b) + " %", p.a, p.b, percent(p.b_in_a) + " %", p.b, p.a),
                                           fmt::format("pair-{}", pages++), out);
            if (pairs.size() < rows_per_file)
                pairs.push_back({{"percent", percent(p.similarity)}, {"a", p.a}, {"b", p.b}, {"a_in_b", percent(p.a_in_b)},
                                 {"b_in_a", percent(p.b_in_a)}, {"class", above ? "failed" : "below"}, {"note", note},
                                 {"link", link}});
            stored_pairs.push_back({{"a", p.a}, {"b", p.b}, {"similarity", p.similarity}, {"a_in_b", p.a_in_b},
                                    {"b_in_a", p.b_in_a}, {"flagged", above}, {"both_near_reference", p.both_near_reference}});
            csv += csv_row({f.input.exercise, f.input.file, p.a, p.b, fmt::format("{:.2f}", p.similarity),
                            fmt::format("{:.2f}", p.a_in_b), fmt::format("{:.2f}", p.b_in_a), above ? "yes" : "no", note});
        }
        std::string too_large, too_repetitive;
        for (std::string const& s : r.too_large)
            too_large += (too_large.empty() ? "" : ", ") + s;
        for (std::string const& s : r.too_repetitive)
            too_repetitive += (too_repetitive.empty() ? "" : ", ") + s;
        files.push_back({{"exercise", f.input.exercise}, {"file", f.input.file}, {"anchor", file_key(f)},
                         {"handed_in", r.handed_in}, {"distinct", r.distinct}, {"compared", r.compared},
                         {"too_large", too_large}, {"too_repetitive", too_repetitive}, {"problem", r.problem}, {"flagged", flagged},
                         {"more", r.pairs.size() > rows_per_file ? std::to_string(r.pairs.size() - rows_per_file) : ""},
                         {"has_pairs", !pairs.empty()}, {"pairs", pairs}});
        nlohmann::ordered_json near_stored = nlohmann::ordered_json::array();
        for (NearReference const& n : r.near_reference)
            near_stored.push_back({{"student", n.student}, {"similarity", n.similarity}});
        stored["files"].push_back({{"exercise", f.input.exercise}, {"file", f.input.file}, {"handed_in", r.handed_in},
                                   {"distinct", r.distinct}, {"compared", r.compared}, {"too_large", r.too_large},
                                   {"too_repetitive", r.too_repetitive},
                                   {"problem", r.problem}, {"near_reference", near_stored},
                                   {"pairs", stored_pairs}});
    }
    json const view = {{"in_class_report", in_class_report}, {"submissions", similarity.submissions},
                       {"tool", similarity.tool}, {"seconds", fmt::format("{:.1f}", similarity.seconds)},
                       {"threshold", percent(similarity.threshold)}, {"least_own_tokens", least_own_tokens},
                       {"problems", problems}, {"has_reference", has_reference}, {"has_near", !near.empty()},
                       {"near", near}, {"files", files}};
    write_text(out / "similarity.html", render_page("Similar submissions", similarity_template(), view));
    write_text(out / "similarity.csv", csv);
    write_text(out / "similarity.json", stored.dump() + "\n");  // compact: a class of 300 keeps 10^5 pairs
}

}  // namespace grader
