// Stage 1 of the flow: a submission's file for one exercise becomes a test program.
// The student's NAME.cpp is copied into a private folder of its own and compiled there against
// the harness's own headers (a modified header in the submission is not used), then linked with
// the prebuilt test program and, for the exercises it builds on, the calls to the reference solutions,
// which answer in a process of their own (probes/prerequisite_wire.hpp): no process that holds
// student code holds any reference's code.
#pragma once

#include "build/diagnostics.hpp"
#include "build/graphics_context.hpp"
#include "catalog/catalog.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grader {

struct BuildResult {
    enum class Failure { none, missing_file, compile_error, link_error, harness_error };
    Failure failure = Failure::none;
    std::string message;                  // one line for a failure
    std::string log;                      // the compiler's and linker's output, paths as the student knows them
    std::vector<Diagnostic> diagnostics;
    std::filesystem::path executable;
    std::string executable_key;           // its content key: checked before each start (What runs is what was built)
    std::vector<std::string> run_arguments;  // what the test program needs besides the tests
    std::optional<GraphicsContext> graphics;
    std::vector<std::string> reference_dependencies;  // exercises whose reference answers its calls
    std::filesystem::path prerequisite_server;        // the process that answers them (run with it)
    std::vector<std::string> notes;       // what the student should know (a header that was not used)
    double compile_seconds = 0;           // compiling and linking (a shader: compiling)
    bool from_cache = false;              // the test program was the build cache's: nothing compiled
    std::vector<std::string> objects_from_cache;  // else the files whose objects it held (not compiled)
    bool ok() const { return failure == Failure::none; }
};

class BuildCache;

// The compiler's and the linker's environment, with which the benchmarks' compile-only floors
// compile too: the minimal one, a fixed date for __DATE__, malloc and their large mappings in huge
// pages (toolchain.compiler_preload).
std::vector<std::string> compiler_environment(const Toolchain& toolchain);

// The flags a student's file (its text) is compiled with first, as the floors compile it too: the
// quick prelude's, or the whole one's for a file that names what the quick one leaves out
// (build/student_prelude_quick.hpp).
std::vector<std::string> const& first_compile_flags(const Toolchain& toolchain, const std::string& source_text);

// exercise_dir must exist and be private to this exercise: the build goes into its build/. With a
// cache (build/build_cache.hpp), the objects and the test program it holds are taken from it, and
// what is made is kept there.
BuildResult build_test_program(const Toolchain& toolchain, const ExerciseSpec& exercise,
                               const std::filesystem::path& source_dir, const std::filesystem::path& exercise_dir,
                               const Confinement& confinement = {}, BuildCache* cache = nullptr);

}  // namespace grader
