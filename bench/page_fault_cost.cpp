// What a page fault costs on this machine: 256 MiB of fresh anonymous memory touched a page at a
// time, in 4 KiB pages and then advised into huge pages (MADV_HUGEPAGE), three rounds each,
// alternating. Under PVM, where a page table's change is the hypervisor's, the 4 KiB fault is
// about ten times its cost on bare metal (README, "Speed"). Usage: page_fault_cost [MIB]
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {

double touch_ms(std::size_t bytes, bool huge)
{
    auto* const memory = static_cast<char*>(mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    if (memory == MAP_FAILED) {
        std::perror("mmap");
        std::exit(1);
    }
    if (huge)
        madvise(memory, bytes, MADV_HUGEPAGE);
    auto const start = std::chrono::steady_clock::now();
    for (std::size_t at = 0; at < bytes; at += 4096)
        memory[at] = 1;
    double const ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    munmap(memory, bytes);
    return ms;
}

}  // namespace

int main(int argc, char** argv)
{
    std::size_t const mib = argc > 1 ? std::size_t(std::max(1, std::atoi(argv[1]))) : 256;
    std::size_t const bytes = mib << 20, pages = bytes / 4096;
    for (int round = 0; round < 3; ++round)
        for (bool huge : {false, true}) {
            double const ms = touch_ms(bytes, huge);
            std::printf("%zu MiB, %s: %7.1f ms, %.2f us a 4 KiB page\n", mib, huge ? "huge pages" : "4 KiB pages", ms,
                        ms * 1000 / double(pages));
        }
}
