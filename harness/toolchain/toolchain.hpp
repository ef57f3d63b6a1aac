// How to build a test program, as the harness's CMake configuration wrote it to
// BUILD/toolchain.json: the compiler, the flags (with the precompiled GLM header), and for each
// exercise the prebuilt test-program library, the reference solution and its observations.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace grader {

struct ExerciseToolchain {
    // C++: the test program without the student's code (a static library); GLSL: the whole
    // test program, which reads the student's shaders when it runs
    std::filesystem::path probe_library;
    std::vector<std::string> link_libraries;       // C++ test programs that render: -lEGL ...
    std::filesystem::path reference_program;       // the reference solution's test program
    std::filesystem::path timed_reference_program; // the reference's, compiled as a student's file is: timed tests
    std::filesystem::path reference_library;       // solutions/NAME.cpp compiled; empty without solutions/
    std::filesystem::path prerequisite_client;     // for an exercise others build on: its functions, calling
                                                   // the prerequisite server (probes/prerequisite_wire.hpp)
    std::filesystem::path reference_observations;  // what the reference solution gave on every test
    std::filesystem::path reference_images;        // GLSL: the committed renders, TEST.png
    std::filesystem::path reference_shaders;       // GLSL: solutions/shaders
};

struct Toolchain {
    std::filesystem::path compiler;
    std::vector<std::string> compile_flags;  // for a student's file: standard, warnings, PCH, includes
    // the same with the whole standard library in the prelude: a file that does not compile with
    // compile_flags is compiled again with these (build/student_prelude_quick.hpp)
    std::vector<std::string> whole_library_compile_flags;
    // what the whole prelude declares and the quick one does not (build/quick_prelude_leaves_out.cpp):
    // a file that names any of it is compiled with whole_library_compile_flags alone; none read
    // (no list in toolchain.json, or none there): every file is
    std::shared_ptr<const std::set<std::string>> quick_prelude_leaves_out;
    std::vector<std::string> link_flags;
    std::filesystem::path repository;        // the harness's checkout: grader.json, exercises/
    std::filesystem::path build_directory;   // the harness's build
    std::filesystem::path prerequisite_server;  // the references others build on, answering calls; empty in a kit
    // what a confined compiler or test program may see of the harness: the exercises' headers, its
    // shaders, and the build's public/ (the precompiled header, the test programs without a student)
    std::vector<std::filesystem::path> public_paths;
    std::filesystem::path png_module;        // the image module (libpng), loaded when needed
    // preloaded into the compiler and the linker: their large mappings in huge pages
    // (build/huge_page_mappings.cpp); empty where this build has none
    std::filesystem::path compiler_preload;
    // given to an untimed GL program as LD_AUDIT: its libraries' writable pages faulted in at once
    // as they load (run/libraries_faulted_in.cpp); empty where this build has none
    std::filesystem::path loader_audit;
    std::map<std::string, ExerciseToolchain> exercises;
};

// Throws std::runtime_error naming the file when it is missing or malformed.
Toolchain load_toolchain(const std::filesystem::path& path);

}  // namespace grader
