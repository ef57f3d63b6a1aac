# The grader of CSC-43043-EP. One build: the harness (the `grader` command, the prebuilt test
# programs, the reference solutions and their observations), its tests and its benchmarks.
# A submission is not built by CMake: `grader grade` compiles the student's files against this
# build (see harness/CMakeLists.txt and docs/architecture.md).
cmake_minimum_required(VERSION 3.22)
project(csc43043_grader VERSION 0.1 LANGUAGES CXX)

# C++17, the course's. The harness names the fields of its larger aggregates (Chart{.id = ...,
# .title = ...}): C++20's designated initialisers, which GCC and Clang accept in C++17 too (a
# warning under -Wpedantic only). The harness built as C++20 took 20 % longer (fmt checks its
# format strings at compile time there; the standard headers are heavier).
set(CMAKE_CXX_STANDARD 17)
add_compile_options(-Wno-missing-field-initializers)  # (-Wextra would ask for every member left to its default)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(GRADER_BUILD_TESTS "build the harness's own tests" ON)
option(GRADER_BUILD_BENCHMARKS "build the benchmarks" ON)

# Compiled through ccache where it is installed (setup.sh installs it): the tests that build the
# grader again from a Gradescope package or a student kit (tests/gradescope_test.cpp,
# release_test.cpp) then reuse this build's objects. Paths are taken relative to the source
# folder, so that a copy of the sources elsewhere hits the same entries; the locale is fixed, as
# ccache keys on it (the tests build in a minimal environment); the precompiled headers need the
# sloppinesses. A student's file is not compiled by CMake: never through ccache.
option(GRADER_CCACHE "compile through ccache when it is installed" ON)
find_program(GRADER_CCACHE_PROGRAM ccache)
if(GRADER_CCACHE AND GRADER_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env --unset=LC_CTYPE --unset=LC_MESSAGES LANG=C.UTF-8 LC_ALL=C.UTF-8
      CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      CCACHE_NOHASHDIR=1 ${GRADER_CCACHE_PROGRAM})
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(PNG REQUIRED)
pkg_check_modules(ARCHIVE REQUIRED IMPORTED_TARGET libarchive)  # grader batch: students' .zip and .tar.gz
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)    # grader batch: what changed since the last run
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp) # --sandbox users: no channel between test programs
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)   # the HTML pages (libkainjow-mustache-dev)

# The exercises are declared in harness/exercises/, one folder each.
add_subdirectory(harness)

if(GRADER_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests)  # a student kit has neither
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRADER_BUILD_BENCHMARKS AND EXISTS ${CMAKE_SOURCE_DIR}/bench)
  add_subdirectory(bench)
endif()
