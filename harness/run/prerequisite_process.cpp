#include "prerequisite_process.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace grader {

namespace {

void close_end(int& fd)
{
    if (fd >= 0)
        close(fd);
    fd = -1;
}

}  // namespace

PrerequisiteProcess::PrerequisiteProcess(const std::filesystem::path& server, const std::vector<std::string>& arguments,
                                         const ProcessLimits& limits, SpawnOptions& test_program)
{
    if (pipe2(calls_, O_CLOEXEC) != 0 || pipe2(answers_, O_CLOEXEC) != 0) {
        std::string const why = std::strerror(errno);
        for (int* ends : {calls_, answers_}) {
            close_end(ends[0]);
            close_end(ends[1]);
        }
        throw std::runtime_error("prerequisite server: pipe: " + why);
    }
    SpawnOptions options;
    options.argv = {server.string()};
    options.argv.insert(options.argv.end(), arguments.begin(), arguments.end());
    options.environment = minimal_environment();
    options.limits = limits;
    options.limits.processes = 0;
    options.pass = {{calls_[0], 3}, {answers_[1], 4}};
    server_.emplace(Child::spawn(options));
    close_end(calls_[0]);
    close_end(answers_[1]);
    test_program.pass.push_back({calls_[1], 7});
    test_program.pass.push_back({answers_[0], 8});
}

void PrerequisiteProcess::test_program_started()
{
    close_end(calls_[1]);
    close_end(answers_[0]);
}

PrerequisiteProcess::~PrerequisiteProcess()
{
    for (int* ends : {calls_, answers_}) {
        close_end(ends[0]);
        close_end(ends[1]);
    }
    if (server_)
        server_->kill_group();  // and the Child reaps it
}

}  // namespace grader
