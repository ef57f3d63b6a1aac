# Seals a C++ exercise's test program library (cmake -P): one relocatable object in which every
# function and variable the harness defines is local, but main and the exercise's own functions
# (ex::, which a prerequisite's client defines for a dependent). A student's file linked with it
# cannot call the harness's code by name, however it declares it (the cases and their seed, the
# harness's own grid of exercise 7, the probe): the link fails. Inline functions and templates
# (weak symbols) stay as they are: their code is in the public headers anyway.
#   -DARCHIVE=libprobe_NAME.a -DOUTPUT=probe_NAME.o -DLINKER=ld -DOBJCOPY=objcopy -DNM=nm
foreach(tool LINKER OBJCOPY NM)
  if(NOT ${tool})
    message(FATAL_ERROR "seal_probe.cmake: no ${tool}")
  endif()
endforeach()
set(merged ${OUTPUT}.merged.o)
execute_process(COMMAND ${LINKER} -r -o ${merged} --whole-archive ${ARCHIVE} --no-whole-archive
                RESULT_VARIABLE failed ERROR_VARIABLE errors)
if(failed)
  message(FATAL_ERROR "seal_probe.cmake: ${LINKER} -r ${ARCHIVE}: ${errors}")
endif()
execute_process(COMMAND ${NM} --defined-only --extern-only ${merged} OUTPUT_VARIABLE symbols RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "seal_probe.cmake: ${NM} ${merged} failed")
endif()
string(REPLACE "\n" ";" lines "${symbols}")
set(hidden "")
foreach(line IN LISTS lines)
  # "ADDRESS TYPE NAME": T, D, B, R (a definition of its own), u (one per program: a static of an
  # inline function) are made local; W and V (weak: inline, templates) stay
  if(line MATCHES "^[0-9a-fA-F]* ([TDBRu]) (.+)$")
    set(name ${CMAKE_MATCH_2})
    if(NOT name STREQUAL "main" AND NOT name MATCHES "^_ZN2ex")
      string(APPEND hidden "${name}\n")
    endif()
  endif()
endforeach()
file(WRITE ${OUTPUT}.hidden "${hidden}")
execute_process(COMMAND ${OBJCOPY} --localize-symbols=${OUTPUT}.hidden ${merged} ${OUTPUT}
                RESULT_VARIABLE failed ERROR_VARIABLE errors)
if(failed)
  message(FATAL_ERROR "seal_probe.cmake: ${OBJCOPY} ${merged}: ${errors}")
endif()
file(REMOVE ${merged})
