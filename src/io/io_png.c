/* io_png.c - PNG write (RGBA or RGB) through rr_write_atomic: level 1 by run-length deflate
 * (io_png_rle.c, the frames' default), the other levels by libpng with that zlib level (0:
 * unfiltered); and PNG read of any colour type / bit depth into RGBA8 (libpng).
 * libpng reports errors by longjmp; each setjmp frame keeps its locals volatile or allocated
 * before the jump point. */
#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>

#include "io_png_rle.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

typedef struct png_err {
    char msg[256];
    int errnum; /* errno of a failed write, for "No space left on device" */
} png_err;

static void on_error(png_structp png, png_const_charp msg) {
    png_err *e = png_get_error_ptr(png);
    if (e)
        snprintf(e->msg, sizeof e->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg) {
    (void)png; /* libraries never print */
    (void)msg;
}

typedef struct png_job {
    const rr_image *img;
    int level, drop_alpha;
    png_err err;
    unsigned char *row; /* RGB row buffer when dropping alpha */
} png_job;

/* fwrite that keeps errno: libpng's own says only "Write Error" */
static void write_data(png_structp png, png_bytep data, size_t n) {
    png_err *e = png_get_error_ptr(png);
    FILE *f = png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, n, f) != n) {
        if (e)
            e->errnum = errno ? errno : EIO;
        png_error(png, "Write Error");
    }
}

static void flush_data(png_structp png) { (void)png; }

static int write_png(FILE *f, void *user) {
    png_job *job = user;
    const rr_image *img = job->img;
    if (job->level == 1)
        return rr_png_rle_write(f, img, job->drop_alpha, &job->err.errnum);
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &job->err, on_error, on_warning);
    if (!png)
        return RR_ENOMEM;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return RR_ENOMEM;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return RR_EIO;
    }
    png_set_write_fn(png, f, write_data, flush_data);
    png_set_compression_level(png, job->level);
    if (job->level == 0)
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, (png_uint_32)img->w, (png_uint_32)img->h, 8,
                 job->drop_alpha ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img->h; y++) {
        const uint8_t *src = img->rgba + (size_t)y * (size_t)img->stride;
        if (job->drop_alpha) {
            for (int x = 0; x < img->w; x++) {
                job->row[3 * x] = src[4 * x];
                job->row[3 * x + 1] = src[4 * x + 1];
                job->row[3 * x + 2] = src[4 * x + 2];
            }
            png_write_row(png, job->row);
        } else {
            png_write_row(png, (png_const_bytep)src);
        }
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return RR_OK;
}

int rr_png_write_atomic(const char *path, const rr_image *img, int level, int drop_alpha,
                        rr_diag *d) {
    RR_ASSERT(path && img);
    if (!img->rgba || img->w <= 0 || img->h <= 0 || img->stride < 4 * img->w) {
        rr_diag_set(d, path, 0, NULL, "a non-empty RGBA image", NULL, NULL);
        return RR_EINVAL;
    }
    if (level < 0 || level > 9) {
        char got[32];
        snprintf(got, sizeof got, "%d", level);
        rr_diag_set(d, path, 0, "png_level", "0..9", got, NULL);
        return RR_ERANGE;
    }
    png_job job;
    memset(&job, 0, sizeof job);
    job.img = img;
    job.level = level;
    job.drop_alpha = drop_alpha != 0;
    if (job.drop_alpha && level != 1) {
        job.row = malloc((size_t)img->w * 3);
        if (!job.row)
            return RR_ENOMEM;
    }
    rr_diag tmp;
    rr_diag_clear(&tmp);
    int st = rr_write_atomic(path, write_png, &job, &tmp);
    free(job.row);
    if (st != RR_OK) {
        if (job.err.errnum)
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "writing failed: %s",
                        strerror(job.err.errnum));
        else if (job.err.msg[0])
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "libpng: %s", job.err.msg);
        else if (d)
            *d = tmp;
    }
    return st;
}

int rr_png_read(const char *path, rr_image *img, rr_diag *d) {
    RR_ASSERT(path && img);
    memset(img, 0, sizeof *img);
    int ost = RR_EIO;
    FILE *f = rr_fopen_regular(path, &ost, d); /* a FIFO never blocks */
    if (!f)
        return ost;
    unsigned char sig[8];
    if (fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
        fclose(f);
        rr_diag_set(d, path, 0, NULL, "a PNG signature", "something else", NULL);
        return RR_EPARSE;
    }
    png_err err;
    memset(&err, 0, sizeof err);
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return RR_ENOMEM;
    }
    /* volatile: modified between setjmp and a possible longjmp */
    png_bytep *volatile rows = NULL;
    rr_image *volatile out = img;
    if (setjmp(png_jmpbuf(png))) {
        free(rows);
        rr_image_free(out);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "libpng: %s", err.msg[0] ? err.msg : "error");
        return RR_EPARSE;
    }
    png_init_io(png, f);
    png_set_sig_bytes(png, 8);
    /* refuse huge images before libpng allocates for them (it would take up to 2^31 a side) */
    png_set_user_limits(png, 16384, 16384);
    png_set_chunk_malloc_max(png, (png_alloc_size_t)64 << 20);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    int ct = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    /* everything to 8-bit RGBA */
    if (ct == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (ct == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (depth == 16)
        png_set_strip_16(png);
    if (ct == PNG_COLOR_TYPE_GRAY || ct == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (!(ct & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    (void)png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != (size_t)w * 4 || w > 16384 || h > 16384) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        rr_diag_set(d, path, 0, NULL, "an image up to 16384x16384 convertible to RGBA8", NULL,
                    NULL);
        return RR_EUNSUPPORTED;
    }
    int st = rr_image_init(out, (int)w, (int)h);
    if (st != RR_OK) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return st;
    }
    rows = malloc(sizeof(png_bytep) * h);
    if (!rows) {
        rr_image_free(out);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return RR_ENOMEM;
    }
    for (png_uint_32 y = 0; y < h; y++)
        rows[y] = out->rgba + (size_t)y * (size_t)out->stride;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return RR_OK;
}
