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
// links nothing, not even the C library (its one system call is its own), so that it costs no
// second libc. An object whose header the loader does not show where its load address is (none
// here, but a library linked at a fixed address) is left alone, as is any call the kernel refuses
// (before Linux 5.14).
#include <link.h>
#include <sys/syscall.h>

#include <cstdint>

namespace {

constexpr std::uintptr_t page = 4096;
constexpr long populate_write = 23;  // MADV_POPULATE_WRITE (Linux 5.14)

long system_call(long number, std::uintptr_t a, std::uintptr_t b, std::uintptr_t c)
{
#if defined(__x86_64__)
    long result;
    asm volatile("syscall" : "=a"(result) : "a"(number), "D"(a), "S"(b), "d"(c) : "rcx", "r11", "memory");
    return result;
#else
    return -1;  // elsewhere: nothing done
#endif
}

bool mapped(std::uintptr_t address)
{
    unsigned char resident = 0;
    return system_call(SYS_mincore, address & ~(page - 1), page, reinterpret_cast<std::uintptr_t>(&resident)) == 0;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) unsigned la_version(unsigned version)
{
    return version < LAV_CURRENT ? version : LAV_CURRENT;
}

__attribute__((visibility("default"))) unsigned la_objopen(struct link_map* map, Lmid_t, std::uintptr_t*)
{
    std::uintptr_t const base = map->l_addr;
    if (base == 0 || !mapped(base))
        return 0;
    auto const* header = reinterpret_cast<const ElfW(Ehdr)*>(base);
    if (header->e_ident[EI_MAG0] != ELFMAG0 || header->e_ident[EI_MAG1] != ELFMAG1 ||
        header->e_ident[EI_MAG2] != ELFMAG2 || header->e_ident[EI_MAG3] != ELFMAG3 ||
        header->e_phentsize != sizeof(ElfW(Phdr)))
        return 0;
    std::uintptr_t const headers = base + header->e_phoff;
    if (!mapped(headers) || !mapped(headers + header->e_phnum * sizeof(ElfW(Phdr)) - 1))
        return 0;
    auto const* segments = reinterpret_cast<const ElfW(Phdr)*>(headers);
    for (int k = 0; k < header->e_phnum; ++k) {
        ElfW(Phdr) const& segment = segments[k];
        if (segment.p_type != PT_LOAD || !(segment.p_flags & PF_W) || segment.p_filesz == 0)
            continue;
        std::uintptr_t const start = (base + segment.p_vaddr) & ~(page - 1);
        std::uintptr_t const end = (base + segment.p_vaddr + segment.p_filesz + page - 1) & ~(page - 1);
        system_call(SYS_madvise, start, end - start, populate_write);
    }
    return 0;
}

}  // extern "C"
