#include "release_kit.hpp"

#include "catalog/catalog.hpp"
#include "files/text_files.hpp"
#include "lms/grading_files.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>

namespace grader {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

// The rubric without its hidden tests and its timed ones (timed against the reference, which the
// kit does not have); an exercise left with none goes too. `left_out` gets them.
ojson public_rubric(ojson rubric, std::vector<std::string>& left_out, std::vector<std::string>& timed)
{
    ojson& exercises = rubric["exercises"];
    for (auto exercise = exercises.begin(); exercise != exercises.end();) {
        ojson& tests = (*exercise)["tests"];
        for (auto test = tests.begin(); test != tests.end();) {
            bool const hidden = test->value("visibility", "visible") == "hidden", is_timed = test->contains("speed");
            if (hidden || is_timed) {
                (hidden ? left_out : timed).push_back(exercise.key() + "." + test.key());
                test = tests.erase(test);
            } else {
                ++test;
            }
        }
        exercise = tests.empty() ? exercises.erase(exercise) : std::next(exercise);
    }
    return rubric;
}

// The reference's observations of the tests kept: each test's lines run from {"begin": T} to {"end": T}.
std::string public_observations(const std::string& jsonl, const std::set<std::string>& kept)
{
    std::istringstream in(jsonl);
    std::string line, out;
    bool keeping = true;
    while (std::getline(in, line)) {
        nlohmann::json const j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_object() && j.contains("begin"))
            keeping = kept.count(j["begin"].get<std::string>()) > 0;
        if (keeping)
            out += line + "\n";
        if (j.is_object() && j.contains("end"))
            keeping = true;
    }
    return out;
}

}  // namespace

ReleasedKit write_release_kit(const Toolchain& toolchain, const fs::path& rubric_file, const fs::path& kit)
{
    fs::path const repository = toolchain.repository;
    if (!fs::is_directory(repository / "solutions"))
        throw ReleaseError(repository.string() + " has no solutions/: a kit is released from the instructor's checkout");
    if (fs::exists(kit) && !(fs::is_directory(kit) && fs::is_empty(kit)))
        throw ReleaseError(kit.string() + " exists and is not empty: remove it first (a kit is written whole)");
    fs::path const full = fs::absolute(kit).lexically_normal(), from = fs::absolute(repository).lexically_normal();
    if (full.string().rfind(from.string() + "/", 0) == 0)
        throw ReleaseError(kit.string() + " is inside the repository: write the kit elsewhere");

    ReleasedKit released;
    for (std::string const& file : grading_files(repository, false)) {
        fs::create_directories((kit / file).parent_path());
        fs::copy_file(repository / file, kit / file);
        ++released.files;
    }

    std::ifstream rubric_in(rubric_file);
    ojson rubric;
    try {
        rubric = ojson::parse(rubric_in);
    } catch (ojson::exception const& e) {
        throw ReleaseError(rubric_file.string() + ": " + e.what());
    }
    ojson const kept_rubric = public_rubric(rubric, released.hidden_tests, released.timed_tests);
    write_text(kit / "grader.json", kept_rubric.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");

    // what the references give on the public tests; no reference's code, not even compiled: a
    // student could hand it in as their own (its machine code pasted into an asm block)
    for (auto const& [name, tools] : toolchain.exercises) {
        std::set<std::string> kept;
        if (kept_rubric["exercises"].contains(name))
            for (auto const& [test, spec] : kept_rubric["exercises"][name]["tests"].items())
                kept.insert(test);
        fs::path const observations = kit / "prebuilt/reference" / (name + ".jsonl");
        write_text(observations, public_observations(read_text(tools.reference_observations), kept));
        released.prebuilt.push_back(observations.lexically_relative(kit).string());
    }

    write_text(kit / ".github/workflows/classroom.yml", read_text(repository / "deploy/github-classroom/classroom.yml"));
    write_text(kit / "README.md", read_text(repository / "deploy/kit/README.md"));
    write_text(kit / ".gitignore", "build/\ngrader-report/\nclassroom.json\n");
    released.files += 4 + released.prebuilt.size();
    return released;
}

}  // namespace grader
