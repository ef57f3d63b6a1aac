// Stage 0 of a batch: what a class folder holds. Each subfolder, .zip, .tar.gz (.tgz, .tar) is
// one student's submission; it is unpacked if need be, its top folder found (the folder that
// holds most of the files exercises/ has, however deep an archive nests it), and the files the
// rubric grades copied into a clean folder: that folder is what gets graded, and `Taken` says
// what was taken from where and what was left.
#pragma once

#include "batch/earlier_names.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct SubmissionSource {
    std::string student;         // the entry's name, without the archive's extension, made safe for a file name
    std::filesystem::path path;  // the subfolder or the archive
    bool archive = false;
};

// What `ignored` adds to the name of a link in the class folder, which is not followed.
inline constexpr char const* link_not_followed = " (a symbolic link: not followed)";

// Sorted by student; names that would collide get a suffix, and an entry `earlier` names keeps
// its name (where no other entry already has it). Files that are neither folders nor archives, and
// links, are listed in `ignored`.
std::vector<SubmissionSource> find_submissions(const std::filesystem::path& class_folder,
                                               std::vector<std::string>& ignored, const EarlierNames& earlier = {});

// A shard names the class from the class folder alone, as every other shard does (its own folder
// knows the earlier names of its part only): a student of `mine` whose name was another entry's in
// the shard's earlier runs takes a fresh one ("-2", "-3"...) that no student of `everyone` has.
void keep_clear_of_others(std::vector<SubmissionSource>& mine, const std::vector<SubmissionSource>& everyone,
                          const EarlierNames& earlier);

struct TakenFile {
    std::string file;  // as exercises/ names it: scanline.cpp, shaders/phong.glsl
    std::string from;  // where it was, relative to the submission
};

struct Taken {
    std::string root;                // the folder taken as the top, relative to the submission ("" for itself)
    std::vector<TakenFile> files;    // graded
    std::vector<std::string> missing;  // expected and not found: their exercises score 0
    std::vector<std::string> ignored;  // other files in the submission (the first 50)
    std::vector<std::string> passed_over;  // links and the like, not taken: "bresenham.cpp (a symbolic link)"
    std::string problem;             // the archive could not be read (then nothing is taken)
};

// Unpacks `source` (an archive) into `unpack_dir`, and copies what is graded into `prepared_dir`
// (both emptied first).
Taken take_submission(const SubmissionSource& source, const std::filesystem::path& unpack_dir,
                      const std::filesystem::path& prepared_dir);

// For a student: "Taken from tp3/ in alice.zip: 9 files", "Missing (their exercises score 0): ..."
std::vector<std::string> describe_taken(const SubmissionSource& source, const Taken& taken);

}  // namespace grader
