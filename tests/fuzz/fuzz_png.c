/* fuzz_png.c - the PNG reader compare uses (rr_png_read, through libpng). */
#include "fuzz_util.h"
#include "rollreplay/rr_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    const char *path = rr_fuzz_write("", ".png", data, size);
    rr_image img;
    rr_diag d;
    rr_diag_clear(&d);
    if (rr_png_read(path, &img, &d) == RR_OK)
        rr_image_free(&img);
    return 0;
}
