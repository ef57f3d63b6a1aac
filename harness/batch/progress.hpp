// A batch's progress on standard error: on a terminal, one line redrawn in place (a bar, the
// count, the rate and the time left); otherwise (a log, CI) a plain line per submission.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace grader {

class Progress {
public:
    // `rescored`: the submissions scored again from their reports, which it does not go through
    Progress(std::size_t total, std::FILE* out, std::size_t rescored = 0);
    // One more submission done; `line` says how it went.
    void done(const std::string& line);
    void finish();

private:
    void draw();
    std::size_t total_, rescored_, count_ = 0;
    std::FILE* out_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::mutex mutex_;
};

std::string duration_text(double seconds);  // "45 s", "3 min 10 s", "1 h 05 min"

}  // namespace grader
