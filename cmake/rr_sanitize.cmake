# rr_sanitize: INTERFACE target adding ASan + UBSan when RR_SANITIZE=ON.
add_library(rr_sanitize INTERFACE)
if(RR_SANITIZE)
  target_compile_options(rr_sanitize INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rr_sanitize INTERFACE -fsanitize=address,undefined)
endif()
# RR_FUZZ (clang): coverage for libFuzzer in every library; tests/fuzz.cmake links the fuzzers
if(RR_FUZZ)
  target_compile_options(rr_sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()
