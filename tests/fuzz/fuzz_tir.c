/* fuzz_tir.c - the .tir property-file reader (rr_tir_load). */
#include "fuzz_util.h"
#include "rollreplay/rr_scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    const char *path = rr_fuzz_write("", ".tir", data, size);
    rr_tyre_params p;
    rr_diag d;
    rr_diag_clear(&d);
    (void)rr_tir_load(path, &p, &d);
    return 0;
}
