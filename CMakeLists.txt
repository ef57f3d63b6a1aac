# The grader of CSC-43043-EP. One build: the harness (the `grader` command, the prebuilt test
# programs, the reference solutions and their observations), its tests and its benchmarks.
# A submission is not built by CMake: `grader grade` compiles the student's files against this
# build (see harness/CMakeLists.txt and docs/architecture.md).
cmake_minimum_required(VERSION 3.22)
project(csc43043_grader VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

option(GRADER_BUILD_TESTS "build the harness's own tests" ON)
option(GRADER_BUILD_BENCHMARKS "build the benchmarks" ON)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# The exercises, in the course's order, and those each one builds on (linked from solutions/).
set(GRADER_EXERCISES barycentric bresenham scanline matrices)
set(GRADER_DEPENDS_scanline bresenham barycentric)

add_subdirectory(harness)

if(GRADER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRADER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
