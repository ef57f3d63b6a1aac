// The student's side of a prerequisite call (prerequisite_wire.hpp): sends the call, and returns a
// reader of its answer once the server has begun to answer.
#pragma once

#include "prerequisite_wire.hpp"

namespace grader::prerequisites {

inline Reader call(const Writer& call)
{
    write_all(call_fd, call.bytes);
    Reader answer(answer_fd);
    return answer;
}

// The answer's first byte: `refused` and a message (thrown), or the first byte of the result.
inline void check_refusal(Reader& answer, std::uint8_t first)
{
    if (first == refused) {
        auto const message = answer.array<char>();
        throw std::invalid_argument("the reference refused the call: " + std::string(message.begin(), message.end()));
    }
}

}  // namespace grader::prerequisites
