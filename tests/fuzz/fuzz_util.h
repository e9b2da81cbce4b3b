/* fuzz_util.h - shared by the fuzz targets (tests/fuzz/fuzz_*.c): the readers under test take
 * paths, so each input is written to a file in a private temporary directory of this process
 * (made once, removed at exit). Built two ways: with clang -fsanitize=fuzzer (RR_FUZZ=ON) for
 * libFuzzer, and with fuzz_regress_main.c (every build) to run tests/fuzz/regress and the seeds. */
#ifndef RR_FUZZ_UTIL_H
#define RR_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>

/* The private directory (TMPDIR or /tmp, rr_fuzz.XXXXXX), with the symlinks a scene's relative
 * paths need: DIR/assets and DIR/a/b/assets -> the source tree's assets, DIR/a/b/c/vehicles ->
 * scenes/vehicles. Scene inputs are written to DIR/a/b/c/. NULL if it cannot be made. */
const char *rr_fuzz_dir(void);
/* Writes data to DIR/<sub>/input<ext> (sub "" or "a/b/c") and returns the path (static). */
const char *rr_fuzz_write(const char *sub, const char *ext, const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

#endif
