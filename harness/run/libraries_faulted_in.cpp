// Given to an untimed GL program as LD_AUDIT (toolchain.json's loader_audit): as the dynamic loader
// maps each library, before it relocates it, the library's writable pages are faulted in by one
// call (madvise MADV_POPULATE_WRITE) rather than one page fault each as the relocations reach them.
// libLLVM alone, which llvmpipe loads at eglInitialize, has 8 MB of pointers to relocate (362,000
// relocations, some 2,100 pages); on this project's virtual machines a page fault costs about 9 us
// (the hypervisor changes the page table). eglInitialize: 3,680 page faults, 1,330 with this; its
// CPU time a tenth less (README, "Speed"). The pages are the same ones, written the same way a
// moment later: nothing the program computes changes.
//
// An audit module loads in a namespace of its own, with its own copy of what it links: this one
// links nothing, not even the C library (its system calls are its own), so that it costs no second
// libc. It reads a library's program headers from the library's file, never from the memory the
// loader mapped (red team 44: a valid library whose headers lie in an inaccessible gap of its
// mapping crashed the program when they were read there): a system call says where a read fails.
// The program itself (its name empty: a student's code and data) and the vDSO (no file) are left
// alone, as is any call the kernel refuses (madvise's before Linux 5.14).
#include <fcntl.h>
#include <link.h>
#include <sys/syscall.h>

#include <cstdint>

namespace {

constexpr std::uintptr_t page = 4096;
constexpr long populate_write = 23;  // MADV_POPULATE_WRITE (Linux 5.14)
constexpr int most_segments = 64;

long system_call(long number, std::uintptr_t a, std::uintptr_t b = 0, std::uintptr_t c = 0, std::uintptr_t d = 0)
{
#if defined(__x86_64__)
    long result;
    register std::uintptr_t r10 asm("r10") = d;
    asm volatile("syscall" : "=a"(result) : "a"(number), "D"(a), "S"(b), "d"(c), "r"(r10) : "rcx", "r11", "memory");
    return result;
#else
    return -1;  // elsewhere: nothing done
#endif
}

template <class T>
std::uintptr_t address_of(T* p)
{
    return reinterpret_cast<std::uintptr_t>(p);
}

// `length` bytes of the file at `offset`, all of them, or false.
bool read_at(long fd, void* into, std::uintptr_t length, std::uintptr_t offset)
{
    return system_call(SYS_pread64, std::uintptr_t(fd), address_of(into), length, offset) == long(length);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) unsigned la_version(unsigned version)
{
    return version < LAV_CURRENT ? version : LAV_CURRENT;
}

__attribute__((visibility("default"))) unsigned la_objopen(struct link_map* map, Lmid_t, std::uintptr_t*)
{
    if (map->l_addr == 0 || map->l_name == nullptr || map->l_name[0] == 0)
        return 0;
    long const fd = system_call(SYS_open, address_of(map->l_name), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    ElfW(Ehdr) header{};
    ElfW(Phdr) segments[most_segments];
    bool const read = read_at(fd, &header, sizeof header, 0) && header.e_ident[EI_MAG0] == ELFMAG0 &&
                      header.e_ident[EI_MAG1] == ELFMAG1 && header.e_ident[EI_MAG2] == ELFMAG2 &&
                      header.e_ident[EI_MAG3] == ELFMAG3 && header.e_phentsize == sizeof(ElfW(Phdr)) &&
                      header.e_phnum <= most_segments &&
                      read_at(fd, segments, header.e_phnum * sizeof(ElfW(Phdr)), header.e_phoff);
    system_call(SYS_close, std::uintptr_t(fd));
    if (!read)
        return 0;
    for (int k = 0; k < header.e_phnum; ++k) {  // where the loader mapped them: l_addr + p_vaddr
        ElfW(Phdr) const& segment = segments[k];
        if (segment.p_type != PT_LOAD || !(segment.p_flags & PF_W) || segment.p_filesz == 0)
            continue;
        std::uintptr_t const start = (map->l_addr + segment.p_vaddr) & ~(page - 1);
        std::uintptr_t const end = (map->l_addr + segment.p_vaddr + segment.p_filesz + page - 1) & ~(page - 1);
        system_call(SYS_madvise, start, end - start, populate_write);  // never a fault: an error at worst
    }
    return 0;
}

}  // extern "C"
