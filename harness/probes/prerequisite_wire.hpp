// The reference functions that a dependent exercise may call (scanline: bresenham's and
// barycentric's, uv_grid: normals'), answered by a process of their own, so that no code of a
// reference is in the student's process, where their code could read it (and hand it in as their
// own). The student's test program links prerequisite_client_NAME.cpp, whose functions have the
// exercise's signatures and send each call to the prerequisite server (prerequisite_server.cpp,
// linked with the references) on file descriptor 7, and read its answer on 8:
//   call   the function's name (a u8 length and its bytes), then its arguments, each as below
//   answer its result, or u8 0xff and a message (an argument the server refuses)
// A value is its bytes (glm types, float, int), an array a u32 count and the elements, an optional
// a u8 and the value. The grader starts a server for each start of such a test program.
#pragma once

#include "observation/whole_io.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader::prerequisites {

inline constexpr int call_fd = 7, answer_fd = 8;
inline constexpr std::uint8_t answered = 0, refused = 0xff;
inline constexpr std::uint32_t most_elements = 1u << 24;  // an array longer than this is refused

// Bytes in, bytes out.
struct Writer {
    std::string bytes;
    template <class T>
    void value(const T& v)
    {
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void function(const std::string& name)
    {
        std::string const kept = name.substr(0, 0xff);
        value(std::uint8_t(kept.size()));
        bytes += kept;
    }
    template <class T>
    void array(const std::vector<T>& v)
    {
        value(std::uint32_t(v.size()));
        bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
};

// The other side has gone (its end of the pipe closed).
struct Ended : std::runtime_error {
    Ended() : std::runtime_error("the prerequisite server stopped") {}
};

// Reads from a file descriptor; throws Ended when it ends, std::runtime_error when it breaks the format.
class Reader {
public:
    explicit Reader(int fd) : fd_(fd) {}
    void bytes(void* into, std::size_t size)
    {
        if (!read_whole(fd_, into, size))
            throw Ended();
    }
    template <class T>
    T value()
    {
        T v;
        bytes(&v, sizeof v);
        return v;
    }
    std::string function()
    {
        std::string name(value<std::uint8_t>(), '\0');
        if (!name.empty())
            bytes(name.data(), name.size());
        return name;
    }
    template <class T>
    std::vector<T> array()
    {
        auto const count = value<std::uint32_t>();
        if (count > most_elements)
            throw std::runtime_error("an array of " + std::to_string(count) + " elements");
        std::vector<T> v(count);
        if (count)
            bytes(v.data(), count * sizeof(T));
        return v;
    }

private:
    int fd_;
};

// Throws std::runtime_error when it cannot.
inline void write_all(int fd, const std::string& bytes)
{
    if (!write_whole(fd, bytes.data(), bytes.size()))
        throw std::runtime_error("the prerequisite server cannot be reached");
}

}  // namespace grader::prerequisites
