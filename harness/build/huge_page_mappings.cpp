// Preloaded into the compiler and the linker (LD_PRELOAD: toolchain.json's compiler_preload), it
// puts their large mappings in transparent huge pages, where the machine's setting (`madvise`)
// gives them only to memory that asks. On this project's virtual machines a page fault costs about
// 9 us (a page table's change is the hypervisor's work): cc1plus faulted in some 7,700 pages a
// file, most of them the precompiled header's (GCC maps the 49 MB .gch privately and writes into
// it) and its garbage collector's pools (which it maps itself, out of malloc's reach).
// - A private, writable mapping of a plain file of 2 MiB or more (the .gch) is read into an
//   anonymous mapping in huge pages instead: the same bytes, a private copy either way.
// - An anonymous mapping of 2 MiB or more is advised into huge pages.
// Anything else, or any failure, is the system's own mmap. Only the C library is linked: it loads
// into `as` and `collect2` too, at no cost to them.
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstddef>

namespace {

constexpr std::size_t large = std::size_t(2) << 20;

void* system_mmap(void* address, std::size_t length, int protection, int flags, int fd, off_t offset)
{
    return reinterpret_cast<void*>(syscall(SYS_mmap, address, length, protection, flags, fd, offset));
}

bool plain_file(int fd)
{
    struct stat st {};
    return fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
}

// The file's bytes from `offset`, all `length` of them, or nothing (then the system maps the file).
void* read_into_huge_pages(void* address, std::size_t length, int protection, int flags, int fd, off_t offset)
{
    void* const memory = system_mmap(address, length, protection, (flags & ~MAP_FILE) | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED)
        return MAP_FAILED;
    madvise(memory, length, MADV_HUGEPAGE);
    std::size_t done = 0;
    for (ssize_t n; done < length && (n = pread(fd, static_cast<char*>(memory) + done, length - done,
                                                offset + off_t(done))) > 0;)
        done += std::size_t(n);
    if (done == length)
        return memory;
    if (!(flags & MAP_FIXED))  // (a MAP_FIXED one is replaced by the system's mapping at the same place)
        munmap(memory, length);
    return MAP_FAILED;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void* mmap(void* address, std::size_t length, int protection,
                                                            int flags, int fd, off_t offset)
{
    bool const anonymous = flags & MAP_ANONYMOUS;
    bool const page_aligned = offset % sysconf(_SC_PAGESIZE) == 0;  // else the system's answer, EINVAL (red team 39)
    if (!anonymous && fd >= 0 && length >= large && (flags & MAP_TYPE) == MAP_PRIVATE && (protection & PROT_WRITE) &&
        page_aligned && plain_file(fd))
        if (void* const copy = read_into_huge_pages(address, length, protection, flags, fd, offset); copy != MAP_FAILED)
            return copy;
    void* const memory = system_mmap(address, length, protection, flags, fd, offset);
    if (memory != MAP_FAILED && anonymous && length >= large)
        madvise(memory, length, MADV_HUGEPAGE);
    return memory;
}

extern "C" __attribute__((visibility("default"))) void* mmap64(void* address, std::size_t length, int protection,
                                                              int flags, int fd, off_t offset)
{
    return mmap(address, length, protection, flags, fd, offset);
}
