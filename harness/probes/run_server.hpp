// A test program kept loaded, that forks a run of itself for each request: probe --serve-runs
// (grader batch starts one for each exercise that renders, for its reference's runs under the
// students' seeds: batch/reference_servers.hpp). An OpenGL program's start costs most of its
// untimed runs' CPU time (the loader mapping and relocating libLLVM and Mesa's driver, about
// 50 ms a run): the server loads them once, before any fork, and each run is its child from there.
// The run is what a spawn of the program would be (process/process.hpp): its own session, its
// pipes on 1, 2, 3 and 4, /dev/null on 0, nothing else open, every signal at its default, the
// limits and the environment it is sent, then main's work on its arguments.
// The requests come on the listening Unix socket it is given as file descriptor 3, from a process of
// its own user only (the wire: process/served_run_wire.hpp). It serves until the grader that
// started it is gone.
#pragma once

namespace grader::probe {

int serve_runs(int listening_socket, int (*run)(int argc, char** argv));

}  // namespace grader::probe
