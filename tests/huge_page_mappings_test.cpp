// The compiler's large mappings in huge pages (harness/build/huge_page_mappings.cpp, preloaded into
// the compiler and the linker): a private file mapping read into memory is the file's bytes, an
// anonymous one is advised, what is neither is the system's own, and the objects do not change.
#include "build/build_test_program.hpp"
#include "support/grader_fixture.hpp"

#include "process/process.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace grader::testing {
namespace {

using Mmap = void* (*)(void*, std::size_t, int, int, int, off_t);

struct Mapping {
    std::string path;     // "" for anonymous memory
    bool huge = false;    // THPeligible: 1
    bool found = false;
};

// What /proc/self/smaps says of the mapping that holds `address`.
Mapping mapping_of(const void* address)
{
    std::ifstream smaps("/proc/self/smaps");
    auto const at = reinterpret_cast<std::uintptr_t>(address);
    Mapping m;
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        std::uintptr_t start = 0, end = 0;
        char dash = 0;
        std::istringstream fields(line);
        if (line.find(':') > line.find(' ') && (fields >> std::hex >> start >> dash >> end) && dash == '-') {
            if (inside)
                break;
            inside = start <= at && at < end;
            if (inside) {
                std::string permissions, offset, device, inode;
                fields >> permissions >> offset >> device >> inode;
                std::getline(fields >> std::ws, m.path);
                m.found = true;
            }
        } else if (inside && line.rfind("THPeligible:", 0) == 0) {
            m.huge = line.find('1') != std::string::npos;
        }
    }
    return m;
}

bool kernel_gives_huge_pages()
{
    std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode;
    std::getline(mode_file, mode);
    return !mode.empty() && mode.find("[never]") == std::string::npos;
}

TEST(HugePageMappings, APrivateFileMappingIsTheFilesBytesInHugePages)
{
    if (!kernel_gives_huge_pages())
        GTEST_SKIP() << "this kernel gives no transparent huge page";
    ASSERT_FALSE(toolchain().compiler_preload.empty()) << "the build has no compiler_preload";
    void* const library = dlopen(toolchain().compiler_preload.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library, nullptr) << dlerror();
    auto const huge_mmap = reinterpret_cast<Mmap>(dlsym(library, "mmap"));
    ASSERT_NE(huge_mmap, nullptr);

    fs::path const folder = fresh_folder("huge_pages");
    std::string bytes(std::size_t(6) << 20, '\0');
    for (std::size_t k = 0; k < bytes.size(); ++k)
        bytes[k] = char((k * 7 + k / 4096) % 251);
    write_file(folder / "file.gch", bytes);
    int const fd = open((folder / "file.gch").c_str(), O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0);

    std::size_t const size = bytes.size();
    auto* const copy = static_cast<char*>(huge_mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE, fd, 0));
    ASSERT_NE(copy, MAP_FAILED);
    EXPECT_EQ(std::memcmp(copy, bytes.data(), size), 0);
    Mapping const m = mapping_of(copy);
    ASSERT_TRUE(m.found);
    EXPECT_EQ(m.path, "") << "read into memory, not the file mapped";
    EXPECT_TRUE(m.huge);
    copy[0] = char(copy[0] + 1);  // private: the file keeps its bytes
    EXPECT_EQ(read_file(folder / "file.gch"), bytes);

    std::size_t const offset = std::size_t(1) << 20;  // from an offset
    auto* const part = static_cast<char*>(huge_mmap(nullptr, size - offset, PROT_READ | PROT_WRITE, MAP_PRIVATE, fd, off_t(offset)));
    ASSERT_NE(part, MAP_FAILED);
    EXPECT_EQ(std::memcmp(part, bytes.data() + offset, size - offset), 0);

    // what it does not take: read only, shared, small, longer than the file: the file itself is mapped
    auto const system_mapped = [&](std::size_t length, int protection, int flags) {
        void* const p = huge_mmap(nullptr, length, protection, flags, fd, 0);
        EXPECT_NE(p, MAP_FAILED);
        EXPECT_EQ(std::memcmp(p, bytes.data(), std::min(length, size)), 0);
        std::string const path = mapping_of(p).path;
        munmap(p, length);
        return path;
    };
    std::string const file = (folder / "file.gch").string();
    EXPECT_EQ(system_mapped(size, PROT_READ, MAP_PRIVATE), file);
    EXPECT_EQ(system_mapped(size, PROT_READ, MAP_SHARED), file);
    EXPECT_EQ(system_mapped(std::size_t(1) << 20, PROT_READ | PROT_WRITE, MAP_PRIVATE), file);
    EXPECT_EQ(system_mapped(size + (std::size_t(2) << 20), PROT_READ | PROT_WRITE, MAP_PRIVATE), file);
    EXPECT_EQ(huge_mmap(nullptr, size - 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE, fd, 100), MAP_FAILED)
        << "an offset off a page is refused, as the system refuses it";

    auto* const anonymous = static_cast<char*>(
        huge_mmap(nullptr, std::size_t(4) << 20, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    ASSERT_NE(anonymous, MAP_FAILED);
    EXPECT_TRUE(mapping_of(anonymous).huge);
    munmap(copy, size);
    munmap(part, size - offset);
    munmap(anonymous, std::size_t(4) << 20);
    close(fd);
    dlclose(library);
    fs::remove_all(folder);
}

// The same object, byte for byte, with the library preloaded and without (the build cache holds
// objects made either way), and the compiler's environment names a library that is there.
TEST(HugePageMappings, TheCompilerMakesTheSameObjectWithThem)
{
    std::vector<std::string> const with = compiler_environment(toolchain());
    auto const preload = std::find_if(with.begin(), with.end(), [](const std::string& v) { return v.rfind("LD_PRELOAD=", 0) == 0; });
    ASSERT_NE(preload, with.end());
    EXPECT_TRUE(fs::is_regular_file(preload->substr(std::strlen("LD_PRELOAD="))));
    std::vector<std::string> without = with;
    without.erase(without.begin() + (preload - with.begin()));

    fs::path const folder = fresh_folder("same_object");
    auto const compile = [&](const std::vector<std::string>& environment, const std::string& object) {
        SpawnOptions options;
        options.argv = {toolchain().compiler.string()};
        options.argv.insert(options.argv.end(), toolchain().compile_flags.begin(), toolchain().compile_flags.end());
        options.argv.insert(options.argv.end(), {"-frandom-seed=scanline.cpp", "-c",
                                                 (repository() / "solutions/scanline.cpp").string(), "-o",
                                                 (folder / object).string()});
        options.environment = environment;
        CommandResult const r = run_command(options, 120, 1 << 20);
        EXPECT_TRUE(r.succeeded()) << r.output;
        EXPECT_EQ(r.output, "") << "no word from the loader or the compiler";
        return read_file(folder / object);
    };
    std::string const a = compile(with, "with.o"), b = compile(without, "without.o");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << "the objects differ";
    fs::remove_all(folder);
}

}  // namespace
}  // namespace grader::testing
