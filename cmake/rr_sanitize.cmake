# rr_sanitize: INTERFACE target adding ASan + UBSan when RR_SANITIZE=ON. GCC leaves
# float-cast-overflow (a double outside an integer type's range converted to it) out of
# -fsanitize=undefined, clang does not: it is named, so the gcc ASan build catches what the clang
# fuzzers found (FITTYP = 1e99 as an int).
add_library(rr_sanitize INTERFACE)
if(RR_SANITIZE)
  target_compile_options(rr_sanitize INTERFACE
    -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined,float-cast-overflow)
  target_link_options(rr_sanitize INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
# RR_FUZZ (clang): coverage for libFuzzer in every library; tests/fuzz.cmake links the fuzzers
if(RR_FUZZ)
  target_compile_options(rr_sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()
