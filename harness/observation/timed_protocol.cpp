#include "timed_protocol.hpp"

#include "whole_io.hpp"

namespace grader::timed {


bool Server::next(Command& command)
{
    answer_.clear();
    return read_whole(command_fd_, &command, sizeof command) && command.stop == 0;
}

void Server::send()
{
    std::uint64_t const size = answer_.size();
    if (write_whole(answer_fd_, &size, sizeof size))
        write_whole(answer_fd_, answer_.data(), answer_.size());
}

bool split_records(const std::string& answer, std::uint32_t count, std::vector<std::string_view>& records)
{
    records.clear();
    std::size_t at = 0;
    while (at < answer.size() && records.size() < count) {
        std::uint32_t length = 0;
        if (answer.size() - at < sizeof length)
            return false;
        std::memcpy(&length, answer.data() + at, sizeof length);
        at += sizeof length;
        if (answer.size() - at < length)
            return false;
        records.emplace_back(answer.data() + at, length);
        at += length;
    }
    return records.size() == count && at == answer.size();
}

}  // namespace grader::timed
