// The protocol of a timed test (run/timed_comparison.hpp), between the grader and a test program
// started with --timed TEST. The program waits for commands on file descriptor 4 and answers
// each on file descriptor 3:
//   command (grader -> program), 16 bytes: u64 seed, u32 count, u32 stop (1: end the test)
//   answer  (program -> grader): u64 size, then `size` bytes: `count` records, each a u32 length
//           and that many bytes, the output for one of the `count` inputs the exercise draws
//           from `seed` (cases), in the exercise's layout
// The program reports no time: the grader reads each process's CPU time from the kernel around
// each exchange. Inputs drawn when the command arrives cannot be cached or computed ahead, and a
// block's outputs all arrive within the block, so none can be computed after it.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace grader::timed {

struct Command {
    std::uint64_t seed = 0;
    std::uint32_t count = 0;
    std::uint32_t stop = 0;
};
static_assert(sizeof(Command) == 16);

// Program side.
class Server {
public:
    Server(int command_fd, int answer_fd) : command_fd_(command_fd), answer_fd_(answer_fd) {}
    bool next(Command& command);        // false: stop, or the grader has gone
    std::string& answer() { return answer_; }  // cleared by next(); records added by the exercise
    void send();

private:
    int command_fd_, answer_fd_;
    std::string answer_;
};

// One record: the elements of a contiguous array, as bytes.
template <class T>
void add_record(std::string& answer, const std::vector<T>& elements)
{
    std::uint32_t const length = std::uint32_t(elements.size() * sizeof(T));
    answer.append(reinterpret_cast<const char*>(&length), sizeof length);
    answer.append(reinterpret_cast<const char*>(elements.data()), length);
}

// Grader side: the records of an answer; false when it is not `count` well-formed records.
bool split_records(const std::string& answer, std::uint32_t count, std::vector<std::string_view>& records);

template <class T>
std::vector<T> elements_of(std::string_view record)
{
    std::vector<T> elements(record.size() / sizeof(T));
    if (!elements.empty())
        std::memcpy(elements.data(), record.data(), elements.size() * sizeof(T));
    return elements;
}

}  // namespace grader::timed
