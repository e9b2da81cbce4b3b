# One executable per module (STYLE.md 1.5), registered with add_test and LABELS.
# rr_add_test(NAME name SOURCES ... LIBS ... LABELS ... [TIMEOUT s] [ENV ...])
function(rr_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;ENV;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_include_directories(${T_NAME} PRIVATE ${RR_SOURCE_DIR}/tests ${RR_SOURCE_DIR}/src)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} rr_warnings rr_sanitize)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS} WORKING_DIRECTORY ${RR_SOURCE_DIR})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "RR_SOURCE_DIR=${RR_SOURCE_DIR};RR_BUILD_DIR=${CMAKE_BINARY_DIR};${T_ENV}")
endfunction()

# The libFuzzer build (RR_FUZZ, clang) has the fuzz targets only.
if(RR_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz.cmake)
  return()
endif()
# Per-module test lists, each owned with its module.
foreach(mod common sim tyre io assets view render hud plot compare video replay cli sweep slurm hardening fuzz docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${mod}.cmake)
  endif()
endforeach()
