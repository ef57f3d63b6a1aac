// What the compiler made, shared by content (issue 13, part 1): a student's object and a test
// program, each stored under a fingerprint of every input that changes it (the harness's key:
// compiler, flags, headers, probe libraries; the files' names and bytes), so that a stub left
// untouched by fifty students, or a file built twice (scanline's speed test links the student's
// bresenham.o again), is compiled once.
//
// An entry keeps its inputs whole beside what was made, and a lookup compares them byte for byte:
// a fingerprint that collides (xxHash resists no forgery) finds another file's inputs and misses,
// so the cache never hands one submission what another's different bytes made. Entries appear
// whole (written aside, then renamed) and go whole, the least recently used first, once the
// folder holds more than its bound. Only the grader reads and writes it: its folder is the
// grader's alone (0700) and hidden from every confined process (grade_submission.cpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace grader {

class BuildCache {
public:
    static constexpr std::uintmax_t default_max_bytes = std::uintmax_t(512) << 20;

    struct Made {
        std::string file;  // the object's or program's bytes
        std::string log;   // what the compiler said making it, paths as the student knows them
    };

    // `harness`: the harness's key (grade/exercise_input_key.hpp), a part of every entry's inputs.
    BuildCache(std::filesystem::path folder, std::string harness, std::uintmax_t max_bytes = default_max_bytes);

    // `inputs`: the rest of what makes the file, whole (a source's name and bytes, say).
    std::optional<Made> find(const std::string& inputs) const;
    // Keeps a copy (nothing when the folder cannot be written: a cache only saves time).
    void store(const std::string& inputs, const Made& made);

    const std::filesystem::path& folder() const { return folder_; }
    std::uintmax_t bytes_held() const;  // what its entries hold now

private:
    std::filesystem::path entry_of(const std::string& whole_inputs) const;
    void keep_within_bound();

    std::filesystem::path folder_;
    std::string harness_;
    std::uintmax_t max_bytes_;
};

}  // namespace grader
