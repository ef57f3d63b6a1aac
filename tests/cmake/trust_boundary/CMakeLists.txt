# A project the size of a test: a judge marked trusted, and a test program's library that reaches
# it (or not) in one of the ways CMake links, as -DHOW= says. The harness's check must stop the
# configuration each time it is reached, and let it through when it is not.
cmake_minimum_required(VERSION 3.22)
project(trust_boundary_check LANGUAGES CXX)
include(${GRADER_HARNESS_CMAKE}/trust_boundary.cmake)

file(WRITE ${CMAKE_BINARY_DIR}/judge.cpp "int judge() { return 1; }\n")
file(WRITE ${CMAKE_BINARY_DIR}/probe.cpp "int probe() { return 2; }\n")
add_library(some_judge OBJECT ${CMAKE_BINARY_DIR}/judge.cpp)
grader_mark_trusted(some_judge)
add_library(helper INTERFACE)

if(HOW STREQUAL "objects")          # the judge's objects among the probe's sources
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp $<TARGET_OBJECTS:some_judge>)
elseif(HOW STREQUAL "linked")       # linked directly
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp)
  target_link_libraries(probe_x PRIVATE some_judge)
elseif(HOW STREQUAL "through")      # through another library's usage requirements
  target_link_libraries(helper INTERFACE some_judge)
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp)
  target_link_libraries(probe_x PUBLIC helper)
elseif(HOW STREQUAL "added_later")  # sources added after the library was made
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp)
  target_sources(probe_x PRIVATE $<TARGET_OBJECTS:some_judge>)
elseif(HOW STREQUAL "after_the_check")  # linked once the check was asked for
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp)
  grader_refuse_trusted_in(probe_x)
  target_link_libraries(probe_x PRIVATE some_judge)
  return()
else()                              # "apart": the probe does not reach the judge
  add_library(probe_x STATIC ${CMAKE_BINARY_DIR}/probe.cpp)
  target_link_libraries(probe_x PRIVATE helper)
endif()
grader_refuse_trusted_in(probe_x)
