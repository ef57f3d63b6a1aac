# The harness: what grading a submission needs, built once.

# --- How a student's file is compiled. The precompiled header is made with the same flags.
set(student_flags -std=c++17 -O2 -DGLM_ENABLE_EXPERIMENTAL -Wall -fdiagnostics-color=never)
# What a confined compiler or test program may see of the build is in public/ (run/sandbox.hpp):
# the precompiled header, the test-program libraries and the GLSL test programs; nothing of the
# reference solutions.
set(public_dir ${CMAKE_BINARY_DIR}/public)
set(pch_dir ${public_dir}/pch)
# Two preludes: a student's file is compiled with the quick one first, and again with the whole
# one where that fails (build/student_prelude_quick.hpp says why).
set(student_preludes student_prelude student_prelude_quick)
configure_file(build/student_prelude_common.hpp ${pch_dir}/student_prelude_common.hpp COPYONLY)
set(student_pch_files "")
foreach(prelude IN LISTS student_preludes)
  configure_file(build/${prelude}.hpp ${pch_dir}/${prelude}.hpp COPYONLY)
  add_custom_command(
    OUTPUT ${pch_dir}/${prelude}.hpp.gch
    COMMAND ${CMAKE_CXX_COMPILER} ${student_flags} -x c++-header ${pch_dir}/${prelude}.hpp
            -o ${pch_dir}/${prelude}.hpp.gch
    DEPENDS ${pch_dir}/${prelude}.hpp ${pch_dir}/student_prelude_common.hpp
    COMMENT "Precompiling GLM for student files (${prelude})"
    VERBATIM)
  list(APPEND student_pch_files ${pch_dir}/${prelude}.hpp.gch)
endforeach()
# What the quick prelude leaves out, asked of the compiler: a file that names any of it is compiled
# with the whole prelude alone (build/quick_prelude_leaves_out.cpp)
add_executable(quick_prelude_leaves_out build/quick_prelude_leaves_out.cpp)
set(quick_prelude_names ${CMAKE_BINARY_DIR}/quick_prelude_leaves_out.txt)
add_custom_command(
  OUTPUT ${quick_prelude_names}
  COMMAND quick_prelude_leaves_out ${quick_prelude_names} ${CMAKE_CURRENT_BINARY_DIR}/quick_prelude_probes
          ${pch_dir}/student_prelude.hpp ${pch_dir}/student_prelude_quick.hpp ${CMAKE_CXX_COMPILER} ${student_flags}
  DEPENDS quick_prelude_leaves_out ${student_pch_files}
  COMMENT "Listing what the quick prelude leaves out"
  VERBATIM)
add_custom_target(student_pch DEPENDS ${student_pch_files} ${quick_prelude_names})

include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=gold" GRADER_HAVE_GOLD)  # links a test program in a third of the time
# -s: the test program keeps no symbol table, so that the harness's functions, local to its
# sealed library (cmake/seal_probe.cmake), cannot be found by name in /proc/self/exe either
set(student_link_flags -s)
if(GRADER_HAVE_GOLD)
  list(APPEND student_link_flags -fuse-ld=gold)
endif()

# --- Shared by the test programs and the judge: the cases and the observation protocol.
# (Nothing here may need a library: a student's file is linked with it by a bare g++ command.)
add_library(grader_shared OBJECT
  cases/seed.cpp cases/sent_cases.cpp cases/variation.cpp scenes/grid.cpp observation/codec.cpp observation/timing.cpp observation/observation_stream.cpp observation/timed_protocol.cpp)
target_include_directories(grader_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_shared PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(grader_shared PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_precompile_headers(grader_shared PRIVATE <nlohmann/json.hpp> <glm/glm.hpp> <string> <vector>)
# the scenes and cases of the render exercises
add_library(grader_scenes OBJECT scenes/scene.cpp scenes/meshes.cpp scenes/textures.cpp scenes/height_field.cpp)
target_link_libraries(grader_scenes PUBLIC grader_shared fmt::fmt)

# --- Headless OpenGL, for the test programs that render (GLSL exercises, and the C++ ones that
# draw what the student's code computed).
add_library(grader_gl OBJECT
  gl/gl_functions.cpp gl/headless_context.cpp gl/framebuffer.cpp gl/shader_program.cpp gl/scene_renderer.cpp
  gl/texture.cpp gl/mesh_renderer.cpp gl/glsl_lexer.cpp gl/student_shader_check.cpp)
target_include_directories(grader_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_gl PUBLIC grader_shared glm::glm fmt::fmt PkgConfig::EGL ${CMAKE_DL_LIBS})
# the part of a test program that builds the exercise's programs from the harness's shaders and
# the student's (--shaders=DIR)
add_library(grader_gpu_probe OBJECT probes/gpu_programs.cpp)
target_link_libraries(grader_gpu_probe PUBLIC grader_gl)
target_compile_definitions(grader_gpu_probe PRIVATE
  GRADER_HARNESS_SHADERS="${CMAKE_SOURCE_DIR}/shaders"
  GRADER_EXERCISE_SHADERS="${CMAKE_SOURCE_DIR}/exercises/shaders")
set(gl_link_libraries -lEGL -lfmt)  # what a student's file links with, when its exercise renders
if(CMAKE_DL_LIBS)
  list(APPEND gl_link_libraries -l${CMAKE_DL_LIBS})
endif()
list(TRANSFORM gl_link_libraries PREPEND "\"")
list(TRANSFORM gl_link_libraries APPEND "\"")
list(JOIN gl_link_libraries ", " gl_link_libraries_json)

# The grader's heavy headers, parsed once for the engine and every exercise's judge (they are
# compiled with the same flags; a third of their build time)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pch_anchor.cpp "// the precompiled header's own object\n")
add_library(grader_trusted_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch_anchor.cpp)
target_link_libraries(grader_trusted_pch PUBLIC grader_shared grader_scenes fmt::fmt)
target_compile_options(grader_trusted_pch PRIVATE -Wall -Wextra)
target_precompile_headers(grader_trusted_pch PRIVATE <nlohmann/json.hpp> <fmt/format.h> <glm/glm.hpp> <filesystem>
  <string> <vector> <map> <set> <optional> <algorithm> <fstream> <sstream> <stdexcept> <cmath>)

# Every test program's main(): compiled once, its own object (its weak serve_timed is overridden
# by an exercise's own)
add_library(grader_probe_main OBJECT probes/probe_main.cpp probes/run_server.cpp)
target_link_libraries(grader_probe_main PUBLIC grader_shared)
target_precompile_headers(grader_probe_main REUSE_FROM grader_shared)

# --- The exercises (harness/exercises/NAME/, declared there with grader_exercise()): their cases,
# test programs and judges. Then, per exercise, the reference solution and what it gives on every test.
set(GRADER_HARNESS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/trust_boundary.cmake)
add_subdirectory(exercises)
get_property(GRADER_EXERCISES GLOBAL PROPERTY GRADER_EXERCISES)
get_property(served_exercises GLOBAL PROPERTY GRADER_SERVED_EXERCISES)
foreach(ex IN LISTS GRADER_EXERCISES)
  get_property(language_${ex} GLOBAL PROPERTY GRADER_${ex}_LANGUAGE)
  get_property(depends_${ex} GLOBAL PROPERTY GRADER_${ex}_DEPENDS)
  get_property(renders_${ex} GLOBAL PROPERTY GRADER_${ex}_RENDERS)
  get_property(timed_${ex} GLOBAL PROPERTY GRADER_${ex}_TIMED)
  foreach(dependency IN LISTS depends_${ex})
    if(NOT dependency IN_LIST served_exercises)
      message(FATAL_ERROR "grader_exercise(${ex}): DEPENDS ${dependency}, which is no exercise that others can build "
                          "on (one with PREREQUISITE_CLIENT and PREREQUISITE_SERVER)")
    endif()
  endforeach()
endforeach()

set(have_solutions FALSE)
if(EXISTS ${CMAKE_SOURCE_DIR}/solutions)
  set(have_solutions TRUE)
endif()
# A student kit (`grader release`) has no solutions/: what the references give on the public tests
# comes prebuilt from the instructor's build; no reference's code does (the exercises that build on
# others link the student's own, and there is no speed test).
set(prebuilt ${CMAKE_SOURCE_DIR}/prebuilt)
set(solution_shaders "")
if(have_solutions)
  set(solution_shaders ${CMAKE_SOURCE_DIR}/solutions/shaders)
endif()
set(toolchain_exercises "")
set(observation_files "")
file(GLOB reference_shaders ${CMAKE_SOURCE_DIR}/solutions/shaders/*.glsl ${CMAKE_SOURCE_DIR}/shaders/*)
get_property(exercise_shaders GLOBAL PROPERTY GRADER_EXERCISE_SHADER_FILES)
list(APPEND reference_shaders ${exercise_shaders})
set(programs_the_grader_runs "")
# what every object compiled from solutions/ carries, for the sandbox's tests to look for
set(reference_marker -include ${CMAKE_CURRENT_SOURCE_DIR}/build/reference_marker.hpp)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/no_sources.cpp "// the program is its libraries\n")

# What the reference gives on every test: its observations, made when the harness is built.
function(observe_reference ex program)
  set(observations ${CMAKE_BINARY_DIR}/reference/${ex}.jsonl)
  add_custom_command(
    OUTPUT ${observations}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/reference
    COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DISABLE=true
            $<TARGET_FILE:${program}> --shaders=${CMAKE_SOURCE_DIR}/solutions/shaders --write-to ${observations} --all
    DEPENDS ${program} ${reference_shaders}
    COMMENT "Observing the reference solution of ${ex}"
    VERBATIM)
endfunction()

# A reference solution as the timed programs link it: compiled as a student's file is (-O2).
function(timed_reference_library ex)
  if(NOT TARGET timed_reference_${ex})
    add_library(timed_reference_${ex} STATIC ${CMAKE_SOURCE_DIR}/solutions/${ex}.cpp)
    target_include_directories(timed_reference_${ex} PRIVATE ${CMAKE_SOURCE_DIR}/exercises)
    target_link_libraries(timed_reference_${ex} PRIVATE glm::glm)
    target_compile_options(timed_reference_${ex} PRIVATE -O2 ${reference_marker})  # the students' optimisation
  endif()
endfunction()

foreach(ex IN LISTS GRADER_EXERCISES)
  grader_refuse_trusted_in(probe_${ex})
  set(observations ${prebuilt}/reference/${ex}.jsonl)
  set(reference_program "")
  if(have_solutions)
    set(observations ${CMAKE_BINARY_DIR}/reference/${ex}.jsonl)
    list(APPEND observation_files ${observations})
  endif()
  set(common "\"reference_observations\": \"${observations}\", \"reference_images\": \"${CMAKE_SOURCE_DIR}/reference_images/${ex}\", \"reference_shaders\": \"${solution_shaders}\"")
  if(language_${ex} STREQUAL "glsl")
    # the test program is complete without the student's code: it reads the student's shaders at run time
    set(timed_reference_program "")
    if(have_solutions)
      observe_reference(${ex} probe_${ex})
      set(reference_program "$<TARGET_FILE:probe_${ex}>")
      if(timed_${ex})  # the same program, given the reference's shaders
        set(timed_reference_program "${reference_program}")
      endif()
    endif()
    list(APPEND toolchain_exercises
      "    \"${ex}\": {\"kind\": \"glsl\", \"probe_library\": \"$<TARGET_FILE:probe_${ex}>\", \"reference_program\": \"${reference_program}\", \"timed_reference_program\": \"${timed_reference_program}\", ${common}}")
    continue()
  endif()

  set(link_libraries_json "")
  if(renders_${ex})
    set(link_libraries_json "${gl_link_libraries_json}")
  endif()
  set(prerequisite_client "")
  if(ex IN_LIST served_exercises)
    grader_refuse_trusted_in(prerequisite_client_${ex})
    set(prerequisite_client "$<TARGET_FILE:prerequisite_client_${ex}>")
    list(APPEND programs_the_grader_runs prerequisite_client_${ex})
  endif()
  get_property(sealed_probe GLOBAL PROPERTY GRADER_${ex}_SEALED_PROBE)
  list(APPEND programs_the_grader_runs sealed_probe_${ex})
  set(reference_library "")
  set(timed_reference_program "")
  if(have_solutions)
    add_library(reference_${ex} STATIC ${CMAKE_SOURCE_DIR}/solutions/${ex}.cpp)
    target_include_directories(reference_${ex} PUBLIC ${CMAKE_SOURCE_DIR}/exercises)
    target_link_libraries(reference_${ex} PUBLIC glm::glm)
    target_compile_options(reference_${ex} PRIVATE ${reference_marker})

    add_executable(reference_probe_${ex} ${CMAKE_SOURCE_DIR}/solutions/${ex}.cpp)
    target_compile_options(reference_probe_${ex} PRIVATE ${reference_marker})
    target_link_libraries(reference_probe_${ex} PRIVATE probe_${ex})
    foreach(dependency IN LISTS depends_${ex})
      target_link_libraries(reference_probe_${ex} PRIVATE reference_${dependency})
    endforeach()
    observe_reference(${ex} reference_probe_${ex})
    set(reference_library "$<TARGET_FILE:reference_${ex}>")
    set(reference_program "$<TARGET_FILE:reference_probe_${ex}>")
  endif()
  if(timed_${ex} AND have_solutions)  # a kit has no reference to time against
    # timed in a program of its own, compiled as a student's file is (-O2), never in the
    # student's (run/timed_comparison.hpp); with the references of the exercises it builds on,
    # compiled the same way, as the student's is timed with the student's own (scanline)
    timed_reference_library(${ex})
    add_executable(timed_reference_probe_${ex} ${CMAKE_CURRENT_BINARY_DIR}/no_sources.cpp)
    target_link_libraries(timed_reference_probe_${ex} PRIVATE probe_${ex} timed_reference_${ex})
    foreach(dependency IN LISTS depends_${ex})
      timed_reference_library(${dependency})
      target_link_libraries(timed_reference_probe_${ex} PRIVATE timed_reference_${dependency})
    endforeach()
    set(timed_reference_program "$<TARGET_FILE:timed_reference_probe_${ex}>")
    list(APPEND programs_the_grader_runs timed_reference_probe_${ex})
  endif()
  list(APPEND toolchain_exercises
    "    \"${ex}\": {\"kind\": \"cpp\", \"probe_library\": \"${sealed_probe}\", \"link_libraries\": [${link_libraries_json}], \"reference_library\": \"${reference_library}\", \"reference_program\": \"${reference_program}\", \"timed_reference_program\": \"${timed_reference_program}\", \"prerequisite_client\": \"${prerequisite_client}\", ${common}}")
endforeach()

# The references that others build on, answering in a process of their own (probes/prerequisite_wire.hpp):
# a dependent's test program calls them; the calls are public, the server is not.
set(prerequisite_server "")
set(served_declarations "")
set(served_entries "")
foreach(ex IN LISTS served_exercises)
  string(APPEND served_declarations "std::vector<ServedFunction> ${ex}_served_functions();\n")
  string(APPEND served_entries "    for (ServedFunction const& f : ${ex}_served_functions())\n        all.push_back(f);\n")
endforeach()
# and what each dependent may ask them (exercises/NAME/NAME_prerequisite_calls.cpp)
set(caller_declarations "")
set(caller_entries "")
foreach(ex IN LISTS GRADER_EXERCISES)
  if(depends_${ex})
    string(APPEND caller_declarations "CallerCases ${ex}_caller_cases(const std::vector<std::string>& tests);\n")
    string(APPEND caller_entries "    if (dependent == \"${ex}\")\n        return ${ex}_caller_cases(tests);\n")
  endif()
endforeach()
configure_file(probes/prerequisite_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/prerequisite_registry.cpp @ONLY)
if(have_solutions)
  add_executable(prerequisite_server probes/prerequisite_server.cpp ${CMAKE_CURRENT_BINARY_DIR}/prerequisite_registry.cpp)
  target_include_directories(prerequisite_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(prerequisite_server PRIVATE glm::glm)
  foreach(ex IN LISTS served_exercises)
    target_sources(prerequisite_server PRIVATE $<TARGET_OBJECTS:${ex}_prerequisite_answers>)
    target_link_libraries(prerequisite_server PRIVATE reference_${ex})
  endforeach()
  foreach(ex IN LISTS GRADER_EXERCISES)
    if(depends_${ex})
      target_sources(prerequisite_server PRIVATE exercises/${ex}/${ex}_prerequisite_calls.cpp $<TARGET_OBJECTS:${ex}_cases>)
      target_include_directories(prerequisite_server PRIVATE exercises/${ex})
      target_link_libraries(prerequisite_server PRIVATE reference_${ex})  # its cases' reference inputs
    endif()
  endforeach()
  target_link_libraries(prerequisite_server PRIVATE grader_shared grader_scenes)
  set(prerequisite_server "$<TARGET_FILE:prerequisite_server>")
  list(APPEND programs_the_grader_runs prerequisite_server)
endif()

# The catalog (catalog/catalog.hpp), made from the declarations.
set(registry_declarations "")
set(registry_entries "")
foreach(ex IN LISTS GRADER_EXERCISES)
  string(APPEND registry_declarations "ExerciseSpec ${ex}_exercise();  // harness/exercises/${ex}/${ex}_exercise.cpp\n")
  set(depends "")
  foreach(dependency IN LISTS depends_${ex})
    string(APPEND depends "${depends_comma}\"${dependency}\"")
    set(depends_comma ", ")
  endforeach()
  set(depends_comma "")
  set(renders "false")
  if(renders_${ex})
    set(renders "true")
  endif()
  string(APPEND registry_entries
         "        declared(${ex}_exercise(), \"${ex}\", Language::${language_${ex}}, {${depends}}, ${renders}),\n")
endforeach()
configure_file(catalog/exercise_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/exercise_registry.cpp @ONLY)
add_custom_target(reference_observations DEPENDS ${observation_files})

# --- grader view: a window (GLFW) with the render tests, yours, the reference's, the difference.
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# The exercises' live scenes (grader_exercise(... VIEW)) come with their cases, which may draw from a seed.
get_property(view_sources GLOBAL PROPERTY GRADER_VIEW_SOURCES)
add_executable(grader_viewer view/viewer_main.cpp view/live_scenes.cpp view/graded_renders.cpp cli/did_you_mean.cpp images/png_files.cpp
  images/compare_images.cpp toolchain/toolchain.cpp cases/seed.cpp cases/sent_cases.cpp cases/variation.cpp
  report/report_json.cpp judge/results.cpp rubric/visibility.cpp files/strict_json.cpp files/text_files.cpp ${view_sources})
target_link_libraries(grader_viewer PRIVATE grader_scenes grader_gl PkgConfig::GLFW CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(grader_viewer PRIVATE GRADER_TOOLCHAIN_FILE="${CMAKE_BINARY_DIR}/toolchain.json")
set_target_properties(grader_viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- Image files (PNG through libpng), loaded by the grader only when it needs them (it was
# OpenImageIO, whose libraries cost a third of a second to load: FACTS.md).
add_library(grader_png MODULE images/png_module.cpp)
target_link_libraries(grader_png PRIVATE PNG::PNG)
target_include_directories(grader_png PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(grader_png PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The compiler's and linker's large mappings in huge pages (build/huge_page_mappings.cpp): in public/,
# which the confined compiler sees; the C library alone.
add_library(grader_huge_pages SHARED build/huge_page_mappings.cpp)
target_compile_options(grader_huge_pages PRIVATE -fno-exceptions -fno-rtti -fvisibility=hidden)
target_link_options(grader_huge_pages PRIVATE -nodefaultlibs)
target_link_libraries(grader_huge_pages PRIVATE c)
set_target_properties(grader_huge_pages PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${public_dir}/lib)

# An untimed GL program's libraries, their writable pages faulted in at once as they load
# (run/libraries_faulted_in.cpp, LD_AUDIT): in public/, which the confined program sees; no library.
add_library(grader_libraries_faulted_in SHARED run/libraries_faulted_in.cpp)
target_compile_options(grader_libraries_faulted_in PRIVATE -fno-exceptions -fno-rtti -fvisibility=hidden
                       -fno-stack-protector)
target_link_options(grader_libraries_faulted_in PRIVATE -nostdlib)
set_target_properties(grader_libraries_faulted_in PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${public_dir}/lib)

# --- toolchain.json: how `grader grade` builds a test program from a student's file.
function(json_strings out)
  set(words ${ARGN})
  list(TRANSFORM words REPLACE "\"" "\\\\\"")
  list(TRANSFORM words PREPEND "\"")
  list(TRANSFORM words APPEND "\"")
  list(JOIN words ", " joined)
  set(${out} "${joined}" PARENT_SCOPE)
endfunction()
json_strings(compile_flags_json ${student_flags} -Winvalid-pch -include ${pch_dir}/student_prelude_quick.hpp
             -I${CMAKE_SOURCE_DIR}/exercises)
json_strings(whole_library_compile_flags_json ${student_flags} -Winvalid-pch -include ${pch_dir}/student_prelude.hpp
             -I${CMAKE_SOURCE_DIR}/exercises)
json_strings(link_flags_json ${student_link_flags})
list(JOIN toolchain_exercises ",\n" toolchain_exercises_json)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/toolchain.json CONTENT "{
  \"compiler\": \"${CMAKE_CXX_COMPILER}\",
  \"compile_flags\": [${compile_flags_json}],
  \"whole_library_compile_flags\": [${whole_library_compile_flags_json}],
  \"link_flags\": [${link_flags_json}],
  \"repository\": \"${CMAKE_SOURCE_DIR}\",
  \"build_directory\": \"${CMAKE_BINARY_DIR}\",
  \"prerequisite_server\": \"${prerequisite_server}\",
  \"public_paths\": [\"${CMAKE_SOURCE_DIR}/exercises\", \"${CMAKE_SOURCE_DIR}/shaders\", \"${public_dir}\"],
  \"png_module\": \"$<TARGET_FILE:grader_png>\",
  \"compiler_preload\": \"$<TARGET_FILE:grader_huge_pages>\",
  \"loader_audit\": \"$<TARGET_FILE:grader_libraries_faulted_in>\",
  \"quick_prelude_leaves_out\": \"${quick_prelude_names}\",
  \"exercises\": {
${toolchain_exercises_json}
  }
}
")

# --- The HTML pages' mustache templates, built into the grader (report/page_template.hpp).
set(page_templates_cpp ${CMAKE_CURRENT_BINARY_DIR}/page_templates.cpp)
string(CONCAT page_templates_text "// Made by harness/CMakeLists.txt from harness/report/templates/: edit those.\n"
              "#include \"report/page_template.hpp\"\n\nnamespace grader {\n")
foreach(page frame class_report student_page charts_page gradescope_render similarity similarity_pair class_speed)
  set(template_file ${CMAKE_CURRENT_SOURCE_DIR}/report/templates/${page}.html.mustache)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${template_file})
  file(READ ${template_file} template_text)
  string(FIND "${template_text}" ")mustache\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${template_file} holds )mustache\", which ends the string it is built into")
  endif()
  string(APPEND page_templates_text "std::string_view ${page}_template() { return R\"mustache(${template_text})mustache\"; }\n")
endforeach()
string(APPEND page_templates_text "}  // namespace grader\n")
file(WRITE ${page_templates_cpp}.new "${page_templates_text}")
configure_file(${page_templates_cpp}.new ${page_templates_cpp} COPYONLY)  # touched only when it changed

# --- The grading engine and the `grader` command.
add_library(grader_core STATIC
  $<TARGET_OBJECTS:grader_shared> $<TARGET_OBJECTS:grader_scenes>
  catalog/catalog.cpp ${CMAKE_CURRENT_BINARY_DIR}/exercise_registry.cpp
  rubric/rubric.cpp rubric/visibility.cpp
  toolchain/toolchain.cpp
  process/process.cpp process/served_child.cpp process/self_restriction.cpp process/file_lock.cpp
  build/diagnostics.cpp build/build_test_program.cpp build/build_cache.cpp build/handed_in_file.cpp
  run/run_test_program.cpp run/sandbox.cpp run/user_sweep.cpp run/live_processes.cpp run/folder_access.cpp run/disk_use.cpp
  run/timed_comparison.cpp run/prerequisite_process.cpp judge/speed_score.cpp
  judge/results.cpp judge/show.cpp judge/raster_picture.cpp judge/verdict.cpp judge/judge_exercise.cpp judge/render_judge.cpp judge/replayed_renders.cpp
  report/report_json.cpp report/page_template.cpp ${page_templates_cpp} report/report_page.cpp report/gradescope_report.cpp report/classroom_report.cpp report/terminal_report.cpp
  images/png_files.cpp images/compare_images.cpp build/build_shader_program.cpp report/render_images.cpp
  references/make_references.cpp
  charts/chart.cpp charts/failing_methods.cpp charts/noise.cpp charts/label_placement.cpp charts/write_charts.cpp charts/measure.cpp charts/families.cpp
  grade/grade_submission.cpp grade/exercise_input_key.cpp grade/program_turns.cpp grade/stub_results.cpp
  batch/submissions.cpp batch/earlier_names.cpp batch/unpack_archive.cpp batch/content_key.cpp batch/progress.cpp batch/score_changes.cpp
  batch/grade_class.cpp batch/rescore.cpp batch/student_problems.cpp batch/class_summary.cpp batch/class_report_html.cpp batch/write_archive.cpp
  batch/merge_shards.cpp batch/reference_servers.cpp batch/student_outcome_json.cpp batch/class_speed_chart.cpp lms/gradescope_package.cpp lms/release_kit.cpp lms/grading_files.cpp files/text_files.cpp files/clear_way.cpp files/strict_json.cpp files/csv.cpp
  files/temporary_folder.cpp
  similarity/sim_tester.cpp similarity/compared_text.cpp similarity/similarity.cpp similarity/class_similarity.cpp similarity/side_by_side.cpp
  similarity/similarity_report.cpp)
foreach(ex IN LISTS GRADER_EXERCISES)
  target_sources(grader_core PRIVATE $<TARGET_OBJECTS:${ex}_cases> $<TARGET_OBJECTS:${ex}_judge>)
endforeach()
grader_mark_trusted(grader_core)
target_include_directories(grader_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MUSTACHE_INCLUDE_DIR})
target_link_libraries(grader_core PUBLIC glm::glm nlohmann_json::nlohmann_json fmt::fmt Threads::Threads ${CMAKE_DL_LIBS}
  PkgConfig::ARCHIVE PkgConfig::XXHASH PkgConfig::SECCOMP)
target_compile_definitions(grader_core PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_compile_options(grader_core PRIVATE -Wall -Wextra)
target_precompile_headers(grader_core REUSE_FROM grader_trusted_pch)

find_package(Threads REQUIRED)
add_executable(grader cli/main.cpp cli/commands.cpp cli/did_you_mean.cpp cli/grade_command.cpp cli/class_commands.cpp cli/lms_commands.cpp
  cli/harness_commands.cpp cli/similarity_command.cpp)
target_link_libraries(grader PRIVATE grader_core CLI11::CLI11)
target_compile_definitions(grader PRIVATE GRADER_TOOLCHAIN_FILE="${CMAKE_BINARY_DIR}/toolchain.json"
                                         GRADER_VIEWER="$<TARGET_FILE:grader_viewer>")
set_target_properties(grader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(grader student_pch reference_observations grader_png grader_huge_pages grader_libraries_faulted_in
                 grader_viewer ${programs_the_grader_runs})
foreach(ex IN LISTS GRADER_EXERCISES)
  add_dependencies(grader probe_${ex})
  if(TARGET reference_${ex})
    add_dependencies(grader reference_${ex})
  endif()
endforeach()
