/* io_png_rle.h - the PNG writer of level 1 (io_png_rle.c), for rr_png_write_atomic (io_png.c).
 * Not public API. */
#ifndef RR_IO_PNG_RLE_H
#define RR_IO_PNG_RLE_H

#include <stdio.h>

#include "rollreplay/rr_io.h"

/* Writes img as a PNG file to f (RGB when drop_alpha, else RGBA; 8 bits): every scanline with
 * the Sub filter, compressed by run-length deflate (RFC 1951: literals, and repeats of the byte
 * before, in dynamic Huffman blocks). RR_ENOMEM, or RR_EIO with *errnum the errno of the failed
 * write. */
int rr_png_rle_write(FILE *f, const rr_image *img, int drop_alpha, int *errnum);

#endif
