# Fuzz targets (issue 14): tests/fuzz/fuzz_<target>.c, one entry point each
# (LLVMFuzzerTestOneInput). Built two ways:
#   - every build: fuzz_regress_<target> (the entry point + tests/fuzz/fuzz_regress_main.c) runs
#     tests/fuzz/regress/<target>/ (every crash or hang found, kept) and the seed corpora as
#     ctest test_fuzz_regress_<target>, so they run in the gcc Release and ASan+UBSan builds;
#   - RR_FUZZ=ON (clang; tools/fuzz.sh configures build-fuzz): fuzz_<target>, libFuzzer with
#     ASan+UBSan, the libraries instrumented for coverage (cmake/rr_sanitize.cmake).
# Seeds and dictionaries: tools/fuzz.sh and tests/fuzz/dict/.
set(RR_FUZZ_DIR ${RR_SOURCE_DIR}/tests/fuzz)
set(RR_FUZZ_TARGETS scene tir traj png)
set(RR_FUZZ_LIBS_scene rr_scene)
set(RR_FUZZ_LIBS_tir rr_scene)
set(RR_FUZZ_LIBS_traj rr_io)
set(RR_FUZZ_LIBS_png rr_io)
# seeds run by the regress tests (the shipped and test files tools/fuzz.sh also seeds with)
set(RR_FUZZ_SEEDS_scene ${RR_SOURCE_DIR}/scenes ${RR_SOURCE_DIR}/tests/data/good
  ${RR_SOURCE_DIR}/tests/data/bad/scenes)
set(RR_FUZZ_SEEDS_tir ${RR_SOURCE_DIR}/assets/tyres ${RR_SOURCE_DIR}/tests/data/bad/tir)
set(RR_FUZZ_SEEDS_traj ${RR_SOURCE_DIR}/tests/data/bad/traj ${RR_SOURCE_DIR}/tests/data/good)
set(RR_FUZZ_SEEDS_png ${RR_FUZZ_DIR}/seeds/png)
if(TARGET rr_render)
  list(APPEND RR_FUZZ_TARGETS mesh)
  set(RR_FUZZ_LIBS_mesh rr_render)
  set(RR_FUZZ_SEEDS_mesh ${RR_FUZZ_DIR}/seeds/mesh)
endif()
foreach(t ${RR_FUZZ_TARGETS})
  set(srcs ${RR_FUZZ_DIR}/fuzz_${t}.c ${RR_FUZZ_DIR}/fuzz_util.c)
  if(RR_FUZZ)
    add_executable(fuzz_${t} ${srcs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set(exe fuzz_${t})
  else()
    add_executable(fuzz_regress_${t} ${srcs} ${RR_FUZZ_DIR}/fuzz_regress_main.c)
    set(exe fuzz_regress_${t})
    file(GLOB regress CONFIGURE_DEPENDS ${RR_FUZZ_DIR}/regress/${t}/*)
    list(FILTER regress EXCLUDE REGEX "/README$")
    set(dirs ${RR_FUZZ_SEEDS_${t}})
    if(IS_DIRECTORY ${RR_FUZZ_DIR}/corpus/${t})
      list(APPEND dirs ${RR_FUZZ_DIR}/corpus/${t})
    endif()
    if(regress)
      list(PREPEND dirs ${RR_FUZZ_DIR}/regress/${t})
    endif()
    add_test(NAME test_fuzz_regress_${t} COMMAND fuzz_regress_${t} ${dirs}
      WORKING_DIRECTORY ${RR_SOURCE_DIR})
    set_tests_properties(test_fuzz_regress_${t} PROPERTIES LABELS "fuzz" TIMEOUT 300
      ENVIRONMENT "${RR_RENDER_TEST_ENV}")
  endif()
  target_include_directories(${exe} PRIVATE ${RR_FUZZ_DIR} ${RR_SOURCE_DIR}/include)
  target_compile_definitions(${exe} PRIVATE RR_SOURCE_DIR="${RR_SOURCE_DIR}")
  target_link_libraries(${exe} PRIVATE ${RR_FUZZ_LIBS_${t}} rr_warnings rr_sanitize)
endforeach()
