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
    std::map<std::string, std::string> source_of;  // a name of students/ -> its entry's stem ("": no folder's)
};

// "dave" for dave/ and dave.zip, "Dave Martin" for Dave Martin.tar.gz.
std::string submission_stem(const std::filesystem::path& entry, bool archive);
// The stem's bytes in hexadecimal, as taken.json's "entry" keeps them (a name need not be UTF-8).
std::string stem_as_hex(const std::string& stem);

// A name in students/ is held by the entry its taken.json names; one that is not a folder (a link,
// a file) is given to no one, since nothing may be written through it. A folder without a taken.json
// that can be read (a run stopped before it wrote one) is free for the usual rule. Where one entry
// had several names, the name of its most recent taken.json is the one it keeps.
EarlierNames earlier_names(const std::filesystem::path& students_folder);

}  // namespace grader
