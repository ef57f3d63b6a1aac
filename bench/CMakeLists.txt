# Benchmarks: run by hand (they are not tests). See the README's "Speed" section.
add_executable(grade_cost grade_cost.cpp)
target_link_libraries(grade_cost PRIVATE grader_core)
target_compile_definitions(grade_cost PRIVATE
  GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
  GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")
add_dependencies(grade_cost grader)

add_executable(render_cost render_cost.cpp)
target_link_libraries(render_cost PRIVATE grader_gl grader_core)
target_compile_definitions(render_cost PRIVATE
  GRADER_BENCH_SHADERS="${CMAKE_SOURCE_DIR}/shaders"
  GRADER_BENCH_REFERENCE_SHADERS="${CMAKE_SOURCE_DIR}/solutions/shaders")

add_executable(speed_spread speed_spread.cpp)
target_link_libraries(speed_spread PRIVATE grader_core)
target_compile_definitions(speed_spread PRIVATE
  GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
  GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")

add_executable(scene_size scene_size.cpp)
target_link_libraries(scene_size PRIVATE grader_core)
target_compile_definitions(scene_size PRIVATE
  GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
  GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")

add_executable(batch_throughput batch_throughput.cpp)
target_link_libraries(batch_throughput PRIVATE grader_core)
target_compile_definitions(batch_throughput PRIVATE
  GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
  GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")
add_dependencies(batch_throughput grader)
