// The processes alive now (zombies left out: they only wait for their parent) whose real user
// lies in a range, read from /proc: what a sandbox's users left running.
#pragma once

#include <vector>

namespace grader {

struct LiveProcess {
    int pid = 0;
    unsigned user = 0;
};

std::vector<LiveProcess> live_processes_of_users(unsigned first, unsigned count);

}  // namespace grader
