# The harness's own tests (GoogleTest, run by ctest). Unit tests of the harness's parts, and
# end-to-end tests that run the real `grader` on real submissions (solutions/, exercises/,
# tests/submissions/).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(grader_test_support STATIC support/grader_fixture.cpp support/reference_answers.cpp support/exercise_tests.cpp)
target_link_libraries(grader_test_support PUBLIC grader_core GTest::gtest)
target_compile_definitions(grader_test_support PUBLIC
  GRADER_TEST_REPOSITORY="${CMAKE_SOURCE_DIR}"
  GRADER_TEST_GRADER="$<TARGET_FILE:grader>"
  GRADER_TEST_PNG_MODULE="$<TARGET_FILE:grader_png>"
  GRADER_TEST_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")
target_include_directories(grader_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# the tests' heavy headers, parsed once for all of them
target_precompile_headers(grader_test_support PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <fmt/format.h> <filesystem>
  <string> <vector> <map> <fstream> <sstream>)

add_executable(unit_tests
  rubric_test.cpp observation_test.cpp process_test.cpp diagnostics_test.cpp judge_test.cpp shader_log_test.cpp shader_source_test.cpp
  compare_images_test.cpp report_json_test.cpp page_template_test.cpp temporary_folder_test.cpp terminal_report_test.cpp
  rubric_fuzz_test.cpp rescore_test.cpp class_speed_chart_test.cpp build_cache_test.cpp)
target_precompile_headers(unit_tests REUSE_FROM grader_test_support)
target_link_libraries(unit_tests PRIVATE grader_gl grader_test_support GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 30)

# with each exercise's own tests (TESTS in its grader_exercise(): harness/exercises/NAME/tests/)
get_property(exercise_tests GLOBAL PROPERTY GRADER_EXERCISE_TESTS)
add_executable(grading_tests grading_test.cpp student_page_test.cpp hostile_test.cpp calibration_test.cpp cli_test.cpp viewer_test.cpp
  chart_test.cpp sandbox_test.cpp batch_test.cpp shard_test.cpp seed_test.cpp keyed_tables_test.cpp load_test.cpp class_fuzz_test.cpp
  similarity_test.cpp reuse_test.cpp shared_builds_test.cpp huge_page_mappings_test.cpp timed_turns_test.cpp graphics_environment_test.cpp served_runs_test.cpp
  ${exercise_tests})
target_precompile_headers(grading_tests REUSE_FROM grader_test_support)
target_link_libraries(grading_tests PRIVATE grader_test_support GTest::gtest_main)
add_dependencies(grading_tests grader)
gtest_discover_tests(grading_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

# Slow: each builds the grader again from what it hands out (a few minutes on 2 cores).
add_executable(package_tests gradescope_test.cpp release_test.cpp)
target_precompile_headers(package_tests REUSE_FROM grader_test_support)
target_link_libraries(package_tests PRIVATE grader_test_support GTest::gtest_main)
add_dependencies(package_tests grader)
gtest_discover_tests(package_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 2400)

# The build's trust boundary (harness/cmake/trust_boundary.cmake): a small project that links a
# judge into a test program's library in each way CMake can is refused; one that does not is not.
foreach(how objects linked through added_later after_the_check apart)
  add_test(NAME TrustBoundary.${how}
           COMMAND ${CMAKE_COMMAND} -DHOW=${how} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/trust_boundary_${how}
                   "-DGENERATOR=${CMAKE_GENERATOR}" -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX=${CMAKE_CXX_COMPILER}
                   -DHARNESS_CMAKE=${CMAKE_SOURCE_DIR}/harness/cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/trust_boundary/configure.cmake)
  if(NOT how STREQUAL "apart")
    set_tests_properties(TrustBoundary.${how} PROPERTIES PASS_REGULAR_EXPRESSION "reaches[\n ]+some_judge")
  endif()
endforeach()
