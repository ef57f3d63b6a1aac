#include "content_key.hpp"

#include "files/whole_file.hpp"

#include <xxhash.h>

#include <algorithm>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

using State = std::unique_ptr<XXH3_state_t, XXH_errorcode (*)(XXH3_state_t*)>;

State fresh_state()
{
    State state(XXH3_createState(), XXH3_freeState);
    XXH3_64bits_reset(state.get());
    return state;
}

void add_text(XXH3_state_t* state, const std::string& text)
{
    std::uint64_t const size = text.size();
    XXH3_64bits_update(state, &size, sizeof size);  // so that "ab"+"c" differs from "a"+"bc"
    XXH3_64bits_update(state, text.data(), text.size());
}

// A regular file's bytes, reached through no final link; anything else (a FIFO, which would block,
// a link to /dev/zero, which would never end: red team 10) by its kind alone.
void add_file(XXH3_state_t* state, const fs::path& file)
{
    int const fd = open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    struct stat st{};
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        if (fd >= 0)
            close(fd);
        add_text(state, fd < 0 ? "" : "(not a regular file)");  // a missing file counts as empty
        return;
    }
    std::uint64_t const size = std::uint64_t(st.st_size);
    XXH3_64bits_update(state, &size, sizeof size);
    char buffer[1 << 16];
    for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;)
        XXH3_64bits_update(state, buffer, std::size_t(n));
    close(fd);
}

std::string digest(XXH3_state_t* state) { return fmt::format("{:016x}", XXH3_64bits_digest(state)); }

}  // namespace

std::string folder_key(const fs::path& folder)
{
    std::vector<fs::path> files;
    for (auto const& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file())
            files.push_back(entry.path().lexically_relative(folder));
    std::sort(files.begin(), files.end());
    State const state = fresh_state();
    for (fs::path const& file : files) {
        add_text(state.get(), file.generic_string());
        add_file(state.get(), folder / file);
    }
    return digest(state.get());
}

std::string text_key(const std::string& text)
{
    State const state = fresh_state();
    add_text(state.get(), text);
    return digest(state.get());
}

std::string files_key(const std::vector<fs::path>& files)
{
    State const state = fresh_state();
    for (fs::path const& file : files)
        add_file(state.get(), file);
    return digest(state.get());
}

}  // namespace grader
