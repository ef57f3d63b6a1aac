# Configures the project beside this file in a fresh folder (a folder left by an earlier run, or
# by another generator, is removed first) and prints what CMake said; fails when CMake did.
# cmake -DHOW=... -DBINARY=... -DGENERATOR=... -DMAKE_PROGRAM=... -DCXX=... -DHARNESS_CMAKE=... -P configure.cmake
file(REMOVE_RECURSE ${BINARY})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${BINARY} -DHOW=${HOW} -G ${GENERATOR}
                        -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM} -DCMAKE_CXX_COMPILER=${CXX} -DGRADER_HARNESS_CMAKE=${HARNESS_CMAKE}
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message("${output}${errors}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the configuration failed")
endif()
