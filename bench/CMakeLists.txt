# Benchmarks: run by hand (they are not tests). See the README's "Speed" section.

# A benchmark that runs the built `grader`: it knows the program and its toolchain.
function(add_grader_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE grader_core)
  target_compile_definitions(${name} PRIVATE
    GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
    GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json")
  add_dependencies(${name} grader)
endfunction()

add_grader_benchmark(grade_cost)
add_grader_benchmark(speed_spread)
add_grader_benchmark(scene_size)
add_grader_benchmark(batch_throughput)
add_grader_benchmark(isolation_cost)
add_grader_benchmark(class_benchmark)
add_grader_benchmark(served_references)
add_executable(page_fault_cost page_fault_cost.cpp)  # the machine alone: no grader

# the exercises' own (BENCH in their grader_exercise()), e.g. phong's render_cost: they render too
get_property(exercise_benches GLOBAL PROPERTY GRADER_EXERCISE_BENCHES)
foreach(file IN LISTS exercise_benches)
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE grader_gl grader_core)
  target_compile_definitions(${name} PRIVATE
    GRADER_BENCH_GRADER="$<TARGET_FILE:grader>"
    GRADER_BENCH_TOOLCHAIN="${CMAKE_BINARY_DIR}/toolchain.json"
    GRADER_BENCH_SHADERS="${CMAKE_SOURCE_DIR}/shaders"
    GRADER_BENCH_REFERENCE_SHADERS="${CMAKE_SOURCE_DIR}/solutions/shaders")
endforeach()
