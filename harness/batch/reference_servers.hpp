// grader batch's servers of the references' runs under the students' seeds: for each exercise
// that renders, its reference's test program kept loaded (probe --serve-runs, probes/run_server.hpp),
// listening on a socket in a folder of the batch's own. Only the grader's own user can reach it:
// the folder is its alone (0700), the server answers its own user only, and no confined program
// can make a socket (the sandbox's seccomp filter). A grader given the folder (grade
// --reference-servers) forks its references' runs from them; where a server is gone, or cannot
// start, each run is a program of its own, as without the folder.
#pragma once

#include "catalog/catalog.hpp"
#include "files/temporary_folder.hpp"
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grader {

class ReferenceServers {
public:
    // The servers of these exercises (those that have one, has_a_reference_server, and a reference's program).
    ReferenceServers(const Toolchain& toolchain, const std::vector<std::string>& exercises);
    const std::filesystem::path& folder() const { return folder_.path(); }
    std::size_t size() const { return servers_.size(); }
    // Why a server could not start, one line an exercise ("phong: the socket's path ... is too long")
    const std::vector<std::string>& problems() const { return problems_; }
    // What the batch says of them: how many serve, and why any could not.
    std::string described() const;

private:
    void start(const std::string& name, const std::filesystem::path& program, const std::filesystem::path& socket,
               const std::vector<std::string>& environment);
    TemporaryFolder folder_;
    std::vector<Child> servers_;  // killed with this (and with the grader: they die with their parent)
    std::vector<std::string> problems_;
};

// Whether an exercise's reference runs are forked from a server: those that open an OpenGL context
// (a GLSL exercise's, a C++ one's with render tests), which is what a server has loaded. Another's
// start costs less than a fork of the server (matrices': 10 ms).
bool has_a_reference_server(const ExerciseSpec& spec);

// The socket of an exercise's server in `folder`.
std::filesystem::path reference_server_socket(const std::filesystem::path& folder, const std::string& exercise);

// Whether an exercise's timed reference is forked from a server too: where it is the reference's
// program with its shaders (a GLSL exercise's, parallax), timed as the student's same program is,
// which starts loaded as by default (no audit module, no tunables: the server is started so);
// its blocks are timed after its warm-ups, and what a fork saves is the start. The C++ timed
// references open no GL context: their start costs little.
bool has_a_timed_reference_server(const ExerciseSpec& spec, const ExerciseToolchain& tools);
std::filesystem::path timed_reference_server_socket(const std::filesystem::path& folder, const std::string& exercise);

}  // namespace grader
