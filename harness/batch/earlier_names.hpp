// The names a batch's earlier runs gave its students, read back from its output folder: each
// student's folder (students/NAME/) holds a taken.json that names the entry of the class folder it
// was taken from. A student keeps the name they had, and no one is given a folder that was
// another's, whoever else comes or goes between the runs (red team 37: a new folder `dave_` took
// the name, folder and history of an earlier `dave `, whose name a folder cannot keep).
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace grader {

// An entry is known by its name less an archive's extension (submission_stem): a student who
// handed in a folder and then a .zip of it is the same student.
struct EarlierNames {
    std::map<std::string, std::string> name_of;    // an entry's stem -> the name it had last
    std::map<std::string, std::string> source_of;  // a name given (a folder of students/) -> its entry's stem
};

// "dave" for dave/ and dave.zip, "Dave Martin" for Dave Martin.tar.gz.
std::string submission_stem(const std::filesystem::path& entry, bool archive);

// Folders without a readable taken.json are no one's. Where one entry had several names (an older
// grader named it otherwise), the name of its most recent taken.json is the one it keeps.
EarlierNames earlier_names(const std::filesystem::path& students_folder);

}  // namespace grader
