#include "timed_protocol.hpp"

#include <cerrno>

#include <unistd.h>

namespace grader::timed {

namespace {

bool read_all(int fd, char* data, std::size_t size)
{
    while (size > 0) {
        ssize_t const n = ::read(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        data += n;
        size -= std::size_t(n);
    }
    return true;
}

bool write_all(int fd, const char* data, std::size_t size)
{
    while (size > 0) {
        ssize_t const n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        data += n;
        size -= std::size_t(n);
    }
    return true;
}

}  // namespace

bool Server::next(Command& command)
{
    answer_.clear();
    return read_all(command_fd_, reinterpret_cast<char*>(&command), sizeof command) && command.stop == 0;
}

void Server::send()
{
    std::uint64_t const size = answer_.size();
    write_all(answer_fd_, reinterpret_cast<const char*>(&size), sizeof size);
    write_all(answer_fd_, answer_.data(), answer_.size());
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
