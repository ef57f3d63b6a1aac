// The prerequisite server of a dependent exercise's test program (probes/prerequisite_wire.hpp):
// the reference functions it may call, in a process of their own beside it, connected by two
// pipes. Started before each start of the test program, gone with this.
#pragma once

#include "process/process.hpp"

#include <filesystem>
#include <optional>

namespace grader {

class PrerequisiteProcess {
public:
    // Starts `server` with the memory and CPU limits given, for `arguments` (the calling exercise,
    // the test program's seed and tests: what it may be asked, probes/prerequisite_server.hpp);
    // the test program's SpawnOptions get the descriptors it calls and reads the answers on.
    PrerequisiteProcess(const std::filesystem::path& server, const std::vector<std::string>& arguments,
                        const ProcessLimits& limits, SpawnOptions& test_program);
    PrerequisiteProcess(const PrerequisiteProcess&) = delete;
    PrerequisiteProcess& operator=(const PrerequisiteProcess&) = delete;
    ~PrerequisiteProcess();
    void test_program_started();  // the grader's copies of the test program's ends are closed

private:
    int calls_[2] = {-1, -1}, answers_[2] = {-1, -1};
    std::optional<Child> server_;
};

}  // namespace grader
