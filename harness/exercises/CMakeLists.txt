# The course, one folder an exercise. Each folder's CMakeLists.txt declares its exercise with
# grader_exercise(); the folders are taken in the order of grader.json's "exercises" (the course's
# order: the catalog's and the reports'), then any other in alphabetical order. Adding an exercise
# is adding a folder (docs/architecture.md, "Adding an exercise").
#
# grader_exercise(NAME
#   LANGUAGE cpp|glsl       a student's NAME.cpp linked with a prebuilt test program, or a test
#                           program that reads the student's shaders/NAME.glsl at run time
#   [DEPENDS EXERCISE...]   the exercises whose functions it calls (the references answer them,
#                           in the prerequisite server)
#   [RENDERS]               a C++ exercise whose test program draws with OpenGL (GLSL ones all do)
#   [TIMED]                 it has a speed test: its reference is timed in a program of its own
#                           (with the references of what it DEPENDS on, -O2 too), and the student's
#                           program for it is built with the student's own files of those
#                           (grade/grade_submission.cpp: never the references' code, no server);
#                           a GLSL one's is its own test program given the reference's shaders
#   CASES FILE...           the cases: linked into the test program and into the grader
#   PROBE FILE...           the test program's own part: runs the cases on the student's code
#   JUDGE FILE...           the grader's part (trusted): NAME_exercise.cpp, the judge, the charts
#   [VIEW FILE...]          what `grader view` draws live (view/live_scenes.hpp), linked into the viewer
#                           with the cases; without it the viewer shows the grader's images
#   [SHADERS FILE...]       shaders of its own that its test program builds (copied into the build's
#                           public files, public/shaders/NAME/, which the sandbox shows; the probe
#                           finds them at GRADER_EXERCISE_SHADERS_OF_ITS_OWN)
#   [PREREQUISITE_CLIENT FILE...  PREREQUISITE_SERVER FILE...]
#                           for an exercise others build on: its functions as a dependent's test
#                           program calls them, and as the prerequisite server answers them)
#   [TESTS FILE...]         its own tests (tests/NAME_test.cpp: its seeded test, its renders' scenes,
#                           its cases as data; tests/support/exercise_tests.hpp), built into the
#                           harness's test suite. Its folder tests/ also holds its calibration.json and
#                           its alternative/ solution; the kit and the Gradescope package leave it out.
#   [BENCH FILE...]         benchmarks of its own, run by hand (tests/FILE.cpp: build/bench/FILE, with
#                           GRADER_BUILD_BENCHMARKS, as bench/'s are): studies of this exercise
#
# Targets: NAME_cases (objects), probe_NAME (the test program's library, or the GLSL test program),
# NAME_judge (objects of the grader, marked trusted: no target linked with student code may reach it).

function(grader_exercise name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RENDERS;TIMED" "LANGUAGE"
                        "DEPENDS;CASES;PROBE;JUDGE;SHADERS;VIEW;PREREQUISITE_CLIENT;PREREQUISITE_SERVER;TESTS;BENCH")
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(NOT name STREQUAL folder)
    message(FATAL_ERROR "harness/exercises/${folder}: declares grader_exercise(${name}); an exercise is named as its folder")
  endif()
  if(NOT arg_LANGUAGE MATCHES "^(cpp|glsl)$")
    message(FATAL_ERROR "grader_exercise(${name}): LANGUAGE must be cpp or glsl, not '${arg_LANGUAGE}'")
  endif()
  foreach(part CASES PROBE JUDGE)
    if(NOT arg_${part})
      message(FATAL_ERROR "grader_exercise(${name}): ${part} names no file")
    endif()
  endforeach()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "grader_exercise(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(renders ${arg_RENDERS})
  if(arg_LANGUAGE STREQUAL "glsl")
    set(renders TRUE)
  endif()

  add_library(${name}_cases OBJECT ${arg_CASES})
  target_link_libraries(${name}_cases PUBLIC grader_shared grader_scenes)
  target_precompile_headers(${name}_cases REUSE_FROM grader_shared)

  set(probe_main $<TARGET_OBJECTS:grader_probe_main>)  # compiled once (harness/CMakeLists.txt)
  if(arg_LANGUAGE STREQUAL "glsl")
    add_executable(probe_${name} ${probe_main} ${arg_PROBE} $<TARGET_OBJECTS:${name}_cases>)
    target_link_libraries(probe_${name} PRIVATE grader_shared grader_scenes grader_gl grader_gpu_probe)
    set_target_properties(probe_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${public_dir}/bin)
  elseif(renders)
    add_library(probe_${name} STATIC ${probe_main} ${arg_PROBE} $<TARGET_OBJECTS:${name}_cases>
                $<TARGET_OBJECTS:grader_shared> $<TARGET_OBJECTS:grader_scenes> $<TARGET_OBJECTS:grader_gl>
                $<TARGET_OBJECTS:grader_gpu_probe>)
    target_link_libraries(probe_${name} PUBLIC grader_shared grader_gl PkgConfig::EGL fmt::fmt ${CMAKE_DL_LIBS})
  else()
    add_library(probe_${name} STATIC ${probe_main} ${arg_PROBE} $<TARGET_OBJECTS:${name}_cases>
                $<TARGET_OBJECTS:grader_shared>)
    target_link_libraries(probe_${name} PUBLIC grader_shared)
  endif()
  if(arg_LANGUAGE STREQUAL "cpp")
    target_include_directories(probe_${name} PUBLIC ${CMAKE_SOURCE_DIR}/exercises)
    set_target_properties(probe_${name} PROPERTIES ARCHIVE_OUTPUT_DIRECTORY ${public_dir}/lib)
    # what a student's file is linked with: the library sealed (harness/cmake/seal_probe.cmake)
    set(sealed ${public_dir}/lib/probe_${name}.o)
    add_custom_command(OUTPUT ${sealed}
      COMMAND ${CMAKE_COMMAND} -DARCHIVE=$<TARGET_FILE:probe_${name}> -DOUTPUT=${sealed} -DLINKER=${CMAKE_LINKER}
              -DOBJCOPY=${CMAKE_OBJCOPY} -DNM=${CMAKE_NM} -P ${GRADER_HARNESS_DIR}/cmake/seal_probe.cmake
      DEPENDS probe_${name} ${GRADER_HARNESS_DIR}/cmake/seal_probe.cmake
      COMMENT "Sealing the test program library of ${name}")
    add_custom_target(sealed_probe_${name} ALL DEPENDS ${sealed})
    set_property(GLOBAL PROPERTY GRADER_${name}_SEALED_PROBE ${sealed})
  endif()

  set(own_shaders ${public_dir}/shaders/${name})
  foreach(shader IN LISTS arg_SHADERS)
    get_filename_component(shader_name ${shader} NAME)
    configure_file(${shader} ${own_shaders}/${shader_name} COPYONLY)
    set_property(GLOBAL APPEND PROPERTY GRADER_EXERCISE_SHADER_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${shader})
  endforeach()
  target_compile_definitions(probe_${name} PRIVATE GRADER_EXERCISE_SHADERS_OF_ITS_OWN="${own_shaders}")

  add_library(${name}_judge OBJECT ${arg_JUDGE})
  target_link_libraries(${name}_judge PUBLIC grader_shared grader_scenes fmt::fmt)
  target_compile_options(${name}_judge PRIVATE -Wall -Wextra)
  target_precompile_headers(${name}_judge REUSE_FROM grader_trusted_pch)
  # one translation unit an exercise (its definition, judge and charts): the layout by exercise
  # had tripled them, and each pays the precompiled header's load and the templates' code again
  set_target_properties(${name}_judge PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  grader_mark_trusted(${name}_judge)

  if(arg_PREREQUISITE_CLIENT)
    add_library(prerequisite_client_${name} STATIC ${arg_PREREQUISITE_CLIENT})
    target_include_directories(prerequisite_client_${name} PRIVATE ${CMAKE_SOURCE_DIR}/exercises ${GRADER_HARNESS_DIR})
    target_link_libraries(prerequisite_client_${name} PRIVATE glm::glm)
    set_target_properties(prerequisite_client_${name} PROPERTIES ARCHIVE_OUTPUT_DIRECTORY ${public_dir}/lib)
    add_library(${name}_prerequisite_answers OBJECT ${arg_PREREQUISITE_SERVER})
    target_include_directories(${name}_prerequisite_answers PRIVATE ${CMAKE_SOURCE_DIR}/exercises ${GRADER_HARNESS_DIR})
    target_link_libraries(${name}_prerequisite_answers PRIVATE glm::glm)
    set_property(GLOBAL APPEND PROPERTY GRADER_SERVED_EXERCISES ${name})
  endif()

  foreach(file IN LISTS arg_VIEW)
    set_property(GLOBAL APPEND PROPERTY GRADER_VIEW_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  if(arg_VIEW)
    set_property(GLOBAL APPEND PROPERTY GRADER_VIEW_SOURCES $<TARGET_OBJECTS:${name}_cases>)
  endif()

  foreach(file IN LISTS arg_TESTS)  # (absent from a kit, which builds no tests)
    set_property(GLOBAL APPEND PROPERTY GRADER_EXERCISE_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  foreach(file IN LISTS arg_BENCH)  # (bench/CMakeLists.txt builds them)
    set_property(GLOBAL APPEND PROPERTY GRADER_EXERCISE_BENCHES ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()

  set_property(GLOBAL APPEND PROPERTY GRADER_EXERCISES ${name})
  set_property(GLOBAL PROPERTY GRADER_${name}_LANGUAGE ${arg_LANGUAGE})
  set_property(GLOBAL PROPERTY GRADER_${name}_DEPENDS ${arg_DEPENDS})
  set_property(GLOBAL PROPERTY GRADER_${name}_RENDERS ${renders})
  set_property(GLOBAL PROPERTY GRADER_${name}_TIMED ${arg_TIMED})
endfunction()

# The folders, in grader.json's order, then the others.
file(GLOB entries RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
set(folders "")
foreach(entry IN LISTS entries)
  get_filename_component(folder ${entry} DIRECTORY)
  list(APPEND folders ${folder})
endforeach()
list(SORT folders)
# (CMake's JSON reader gives an object's keys sorted: the order is read off the text, where each
# exercise's name first appears after "exercises")
set(ordered "")
file(READ ${CMAKE_SOURCE_DIR}/grader.json rubric_text)
string(FIND "${rubric_text}" "\"exercises\"" exercises_at)
if(exercises_at LESS 0)
  message(WARNING "grader.json has no \"exercises\": the exercises are taken in alphabetical order")
else()
  string(SUBSTRING "${rubric_text}" ${exercises_at} -1 exercises_text)
  set(positions "")
  foreach(folder IN LISTS folders)
    string(FIND "${exercises_text}" "\"${folder}\"" at)
    if(at GREATER_EQUAL 0)
      string(LENGTH "${at}" digits)
      math(EXPR zeros "12 - ${digits}")
      string(REPEAT "0" ${zeros} padding)
      list(APPEND positions "${padding}${at}:${folder}")
    endif()
  endforeach()
  list(SORT positions)
  foreach(position IN LISTS positions)
    string(REGEX REPLACE "^[0-9]+:" "" folder "${position}")
    list(APPEND ordered ${folder})
  endforeach()
endif()
foreach(folder IN LISTS folders)
  if(NOT folder IN_LIST ordered)
    list(APPEND ordered ${folder})
  endif()
endforeach()
foreach(folder IN LISTS ordered)
  add_subdirectory(${folder})
endforeach()
