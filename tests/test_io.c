/* test_io.c - atomic writes, mkdir -p, SHA-256, PNG (round trip bit-identical, any colour type to
 * RGBA8, failed writes leave nothing behind) and the trajectory CSV (round trip, partial files,
 * errors with line and column). */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <png.h>

#include "rollreplay/rr_io.h"
#include "rr_test.h"
#include "rr_test_cli.h"

static char tmpdir[512];

static const char *tmp_path(const char *name) {
    static char buf[4][768];
    static int k = 0;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

/* number of directory entries whose name starts with prefix */
static int count_prefix(const char *dir, const char *prefix) {
    DIR *dp = opendir(dir);
    int n = 0;
    struct dirent *e;
    if (!dp)
        return -1;
    while ((e = readdir(dp)))
        if (!strncmp(e->d_name, prefix, strlen(prefix)))
            n++;
    closedir(dp);
    return n;
}

/* ---------------------------------------------------------------- atomic writes */
static int write_hello(FILE *f, void *user) {
    fputs((const char *)user, f);
    return RR_OK;
}

static int write_then_fail(FILE *f, void *user) {
    (void)user;
    fputs("partial content that must never appear", f);
    return RR_EIO;
}

static void test_atomic_write(void) {
    rr_diag d;
    const char *p = tmp_path("atomic.txt");
    RR_CHECK(rr_write_atomic(p, write_hello, "first\n", &d) == RR_OK);
    char *s = rr_test_slurp(p, NULL);
    RR_CHECK(s && !strcmp(s, "first\n"));
    free(s);
    /* an interrupted write leaves the old file and no temp */
    rr_diag_clear(&d);
    RR_CHECK(rr_write_atomic(p, write_then_fail, NULL, &d) == RR_EIO);
    s = rr_test_slurp(p, NULL);
    RR_CHECK(s && !strcmp(s, "first\n"));
    free(s);
    RR_CHECK(count_prefix(tmpdir, ".atomic.txt.") == 0);
    /* a failed first write leaves no file at all */
    const char *q = tmp_path("never.txt");
    RR_CHECK(rr_write_atomic(q, write_then_fail, NULL, &d) == RR_EIO);
    RR_CHECK(access(q, F_OK) != 0);
    RR_CHECK(count_prefix(tmpdir, ".never.txt.") == 0 && count_prefix(tmpdir, "never.txt") == 0);
    /* a missing directory is an error naming the path */
    rr_diag_clear(&d);
    RR_CHECK(rr_write_atomic(tmp_path("no/such/dir/x.txt"), write_hello, "x", &d) == RR_ENOTFOUND);
    RR_CHECK(strstr(d.file, "no/such/dir/x.txt") != NULL);
}

static void test_mkdirs(void) {
    rr_diag d;
    const char *p = tmp_path("a/b/c/d");
    RR_CHECK(rr_mkdirs(p, &d) == RR_OK);
    struct stat sb;
    RR_CHECK(stat(p, &sb) == 0 && S_ISDIR(sb.st_mode));
    RR_CHECK(rr_mkdirs(p, &d) == RR_OK); /* exists: fine */
    RR_CHECK(rr_write_atomic(tmp_path("a/file"), write_hello, "x", &d) == RR_OK);
    RR_CHECK(rr_mkdirs(tmp_path("a/file/sub"), &d) == RR_EIO); /* a file in the way */
}

static void test_sha256(void) {
    rr_diag d;
    char hex[65];
    const char *p = tmp_path("abc.txt");
    RR_CHECK(rr_write_atomic(p, write_hello, "abc", &d) == RR_OK);
    RR_CHECK(rr_file_sha256(p, hex, &d) == RR_OK);
    /* FIPS 180-2 test vector */
    RR_CHECK(!strcmp(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
    const char *e = tmp_path("empty.txt");
    RR_CHECK(rr_write_atomic(e, write_hello, "", &d) == RR_OK);
    RR_CHECK(rr_file_sha256(e, hex, &d) == RR_OK);
    RR_CHECK(!strcmp(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
    RR_CHECK(rr_file_sha256(tmp_path("missing"), hex, &d) == RR_ENOTFOUND);
}

/* ---------------------------------------------------------------- PNG */
static uint32_t lcg(uint32_t *s) {
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static void fill_random(rr_image *img, uint32_t seed) {
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < 4 * img->w; x++)
            img->rgba[(size_t)y * (size_t)img->stride + (size_t)x] = (uint8_t)lcg(&seed);
}

static int same_pixels(const rr_image *a, const rr_image *b, int ignore_alpha) {
    if (a->w != b->w || a->h != b->h)
        return 0;
    for (int y = 0; y < a->h; y++)
        for (int x = 0; x < 4 * a->w; x++) {
            if (ignore_alpha && x % 4 == 3)
                continue;
            if (a->rgba[(size_t)y * (size_t)a->stride + (size_t)x] !=
                b->rgba[(size_t)y * (size_t)b->stride + (size_t)x])
                return 0;
        }
    return 1;
}

static void test_png_round_trip(void) {
    rr_image img, back;
    rr_diag d;
    RR_CHECK(rr_image_init(&img, 67, 33) == RR_OK);
    fill_random(&img, 7);
    for (int level = 0; level <= 9; level += 3) {
        const char *p = tmp_path("rt.png");
        RR_CHECK(rr_png_write_atomic(p, &img, level, 0, &d) == RR_OK);
        RR_CHECK(rr_png_read(p, &back, &d) == RR_OK);
        RR_CHECK_MSG(same_pixels(&img, &back, 0), "level %d", level);
        rr_image_free(&back);
    }
    /* RGB: colour identical, alpha read back as opaque */
    const char *p = tmp_path("rgb.png");
    RR_CHECK(rr_png_write_atomic(p, &img, 1, 1, &d) == RR_OK);
    RR_CHECK(rr_png_read(p, &back, &d) == RR_OK);
    RR_CHECK(same_pixels(&img, &back, 1));
    int opaque = 1;
    for (int i = 0; i < back.w * back.h; i++)
        opaque &= back.rgba[4 * i + 3] == 255;
    RR_CHECK(opaque);
    rr_image_free(&back);
    /* a padded stride is honoured */
    rr_image pad = img;
    pad.stride = 4 * 60;
    pad.w = 50;
    RR_CHECK(rr_png_write_atomic(p, &pad, 1, 0, &d) == RR_OK);
    RR_CHECK(rr_png_read(p, &back, &d) == RR_OK);
    RR_CHECK(back.w == 50 && back.h == 33 && same_pixels(&pad, &back, 0));
    rr_image_free(&back);
    /* level 1 (no filter) is bigger than level 9 on smooth content */
    for (int y = 0; y < img.h; y++)
        for (int x = 0; x < 4 * img.w; x++)
            img.rgba[(size_t)y * (size_t)img.stride + (size_t)x] = (uint8_t)(x + y);
    size_t n1 = 0, n9 = 0;
    RR_CHECK(rr_png_write_atomic(tmp_path("l1.png"), &img, 1, 0, &d) == RR_OK);
    RR_CHECK(rr_png_write_atomic(tmp_path("l9.png"), &img, 9, 0, &d) == RR_OK);
    free(rr_test_slurp(tmp_path("l1.png"), &n1));
    free(rr_test_slurp(tmp_path("l9.png"), &n9));
    RR_CHECK_MSG(n9 < n1, "level 9 %zu bytes, level 1 %zu bytes", n9, n1);
    rr_image_free(&img);
}

/* level 1 (io_png_rle.c): pixels read back by libpng as written, RGB and RGBA, on noise (every
 * literal), flat areas (runs up to 258 bytes and across rows), gradients, one pixel, one column,
 * rows longer than a Huffman block and images of many blocks; the same bytes twice */
static void test_png_level1(void) {
    static const int size[][2] = {{1, 1}, {1, 300}, {300, 1}, {300, 200}, {12000, 3}, {64, 64}};
    for (int k = 0; k < (int)(sizeof size / sizeof size[0]); k++) {
        for (int content = 0; content < 4; content++) {
            rr_image img, back;
            rr_diag d;
            RR_CHECK(rr_image_init(&img, size[k][0], size[k][1]) == RR_OK);
            fill_random(&img, 11u + (uint32_t)k);
            for (int y = 0; y < img.h && content > 0; y++)
                for (int x = 0; x < 4 * img.w; x++) {
                    uint8_t *v = img.rgba + (size_t)y * (size_t)img.stride + (size_t)x;
                    if (content == 1)
                        *v = 200; /* flat */
                    else if (content == 2)
                        *v = (uint8_t)(x / 4 + 3 * y); /* gradient */
                    else if ((x / 4 + y) % 97 > 7)
                        *v = (uint8_t)(x % 4 * 60); /* flat with noisy stripes */
                }
            for (int alpha = 0; alpha < 2; alpha++) {
                const char *p = tmp_path("l1rt.png");
                size_t n1 = 0, n2 = 0;
                RR_CHECK(rr_png_write_atomic(p, &img, 1, !alpha, &d) == RR_OK);
                char *b1 = rr_test_slurp(p, &n1);
                RR_CHECK(rr_png_read(p, &back, &d) == RR_OK);
                RR_CHECK_MSG(same_pixels(&img, &back, !alpha), "%dx%d content %d alpha %d", img.w,
                             img.h, content, alpha);
                rr_image_free(&back);
                RR_CHECK(rr_png_write_atomic(p, &img, 1, !alpha, &d) == RR_OK);
                char *b2 = rr_test_slurp(p, &n2);
                RR_CHECK(b1 && b2 && n1 == n2 && !memcmp(b1, b2, n1));
                free(b1);
                free(b2);
            }
            rr_image_free(&img);
        }
    }
}

/* writes a PNG of any colour type with libpng directly */
/* level 1 on many seeded random images: widths 1-700 (every eleventh up to 3000), 1-12 rows,
 * strides padded by 0-8 bytes, made of runs of random length 1-300 (across the encoder's bounds
 * of 3 and 258 bytes and the row ends) of a random or the previous value, RGB and RGBA; pixels
 * read back by libpng as written (under ASan also: no read or write outside the buffers) */
static void test_png_level1_random(void) {
    uint32_t seed = 2026;
    int bad = 0;
    for (int k = 0; k < 300 && !bad; k++) {
        const int w = 1 + (int)(lcg(&seed) % (k % 11 == 0 ? 3000u : 700u));
        const int h = 1 + (int)(lcg(&seed) % 12u);
        rr_image img = {w, h, 4 * w + 4 * (int)(lcg(&seed) % 3u), NULL}, back;
        rr_diag d;
        img.rgba = malloc((size_t)img.stride * (size_t)h);
        RR_CHECK(img.rgba != NULL);
        if (!img.rgba)
            return;
        size_t i = 0, n = (size_t)img.stride * (size_t)h;
        uint8_t v = 0;
        while (i < n) {
            size_t run = 1 + lcg(&seed) % 300u;
            if (lcg(&seed) % 4u)
                v = (uint8_t)lcg(&seed);
            for (; run > 0 && i < n; run--)
                img.rgba[i++] = v;
        }
        const int alpha = (int)(lcg(&seed) & 1u);
        const char *p = tmp_path("l1rand.png");
        RR_CHECK(rr_png_write_atomic(p, &img, 1, !alpha, &d) == RR_OK);
        RR_CHECK(rr_png_read(p, &back, &d) == RR_OK);
        bad = !same_pixels(&img, &back, !alpha);
        RR_CHECK_MSG(!bad, "image %d: %dx%d stride %d alpha %d", k, w, h, img.stride, alpha);
        rr_image_free(&back);
        free(img.rgba);
    }
}

static void raw_png(const char *path, int w, int h, int color, int depth, const uint8_t *data,
                    const png_color *pal, int npal, const uint8_t *trns, int ntrns) {
    FILE *f = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fclose(f);
        return;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (pal)
        png_set_PLTE(png, info, pal, npal);
    if (trns)
        png_set_tRNS(png, info, trns, ntrns, NULL);
    png_write_info(png, info);
    size_t rowbytes = png_get_rowbytes(png, info);
    for (int y = 0; y < h; y++)
        png_write_row(png, data + (size_t)y * rowbytes);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

static void test_png_read_formats(void) {
    rr_image img;
    rr_diag d;
    /* 16-bit gray: high byte is kept */
    uint8_t g16[2 * 2 * 2] = {0x12, 0x34, 0xff, 0xff, 0x00, 0x01, 0x80, 0x00};
    raw_png(tmp_path("g16.png"), 2, 2, PNG_COLOR_TYPE_GRAY, 16, g16, NULL, 0, NULL, 0);
    RR_CHECK(rr_png_read(tmp_path("g16.png"), &img, &d) == RR_OK);
    RR_CHECK(img.w == 2 && img.h == 2);
    if (img.rgba) {
        RR_CHECK(img.rgba[0] == 0x12 && img.rgba[1] == 0x12 && img.rgba[2] == 0x12 &&
                 img.rgba[3] == 255);
        RR_CHECK(img.rgba[4] == 0xff && img.rgba[8] == 0x00 && img.rgba[12] == 0x80);
    }
    rr_image_free(&img);
    /* palette with transparency, 4-bit indices */
    png_color pal[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    uint8_t trns[3] = {255, 128, 0};
    uint8_t idx[2] = {0x01, 0x20}; /* row 0: 0, 1; row 1: 2, 0 (4-bit, 2 px per row) */
    raw_png(tmp_path("pal.png"), 2, 2, PNG_COLOR_TYPE_PALETTE, 4, idx, pal, 3, trns, 3);
    RR_CHECK(rr_png_read(tmp_path("pal.png"), &img, &d) == RR_OK);
    if (img.rgba) {
        const uint8_t want[16] = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 255, 0, 0, 255};
        RR_CHECK(!memcmp(img.rgba, want, 16));
    }
    rr_image_free(&img);
    /* 1-bit gray */
    uint8_t g1[2] = {0x80, 0x40}; /* row 0: 1 0, row 1: 0 1 */
    raw_png(tmp_path("g1.png"), 2, 2, PNG_COLOR_TYPE_GRAY, 1, g1, NULL, 0, NULL, 0);
    RR_CHECK(rr_png_read(tmp_path("g1.png"), &img, &d) == RR_OK);
    if (img.rgba)
        RR_CHECK(img.rgba[0] == 255 && img.rgba[4] == 0 && img.rgba[8] == 0 &&
                 img.rgba[12] == 255 && img.rgba[15] == 255);
    rr_image_free(&img);
    /* gray + alpha 8-bit */
    uint8_t ga[4] = {10, 20, 30, 40};
    raw_png(tmp_path("ga.png"), 2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, ga, NULL, 0, NULL, 0);
    RR_CHECK(rr_png_read(tmp_path("ga.png"), &img, &d) == RR_OK);
    if (img.rgba) {
        const uint8_t want[8] = {10, 10, 10, 20, 30, 30, 30, 40};
        RR_CHECK(!memcmp(img.rgba, want, 8));
    }
    rr_image_free(&img);
    /* not a PNG, truncated PNG, missing file */
    RR_CHECK(rr_write_atomic(tmp_path("fake.png"), write_hello, "GIF89a....", &d) == RR_OK);
    RR_CHECK(rr_png_read(tmp_path("fake.png"), &img, &d) == RR_EPARSE);
    RR_CHECK(img.rgba == NULL);
    size_t n = 0;
    char *whole = rr_test_slurp(tmp_path("g16.png"), &n);
    FILE *f = fopen(tmp_path("trunc.png"), "wb");
    fwrite(whole, 1, n / 2, f);
    fclose(f);
    free(whole);
    rr_diag_clear(&d);
    RR_CHECK(rr_png_read(tmp_path("trunc.png"), &img, &d) == RR_EPARSE);
    RR_CHECK(img.rgba == NULL && strstr(d.msg, "libpng") != NULL);
    RR_CHECK(rr_png_read(tmp_path("none.png"), &img, &d) == RR_ENOTFOUND);
}

static void test_png_failed_write(void) {
    rr_image img;
    rr_diag d;
    RR_CHECK(rr_image_init(&img, 16, 16) == RR_OK);
    const char *p = tmp_path("keep.png");
    RR_CHECK(rr_png_write_atomic(p, &img, 1, 0, &d) == RR_OK);
    size_t n0 = 0, n1 = 0;
    char *before = rr_test_slurp(p, &n0);
    /* invalid level and a bad image fail before touching the file */
    RR_CHECK(rr_png_write_atomic(p, &img, 12, 0, &d) == RR_ERANGE);
    rr_image bad = img;
    bad.stride = 8;
    RR_CHECK(rr_png_write_atomic(p, &bad, 1, 0, &d) == RR_EINVAL);
    char *after = rr_test_slurp(p, &n1);
    RR_CHECK(n0 == n1 && before && after && !memcmp(before, after, n0));
    RR_CHECK(count_prefix(tmpdir, ".keep.png.") == 0);
    free(before);
    free(after);
    rr_image_free(&img);
}

/* ---------------------------------------------------------------- trajectory CSV */
static void test_traj_round_trip(void) {
    rr_traj tr, back;
    rr_diag d;
    const int n = 200;
    RR_CHECK(rr_traj_init(&tr, n) == RR_OK);
    uint32_t seed = 3;
    double row[RR_TRAJ_NCH];
    for (int i = 0; i < n; i++) {
        for (int c = 0; c < RR_TRAJ_NCH; c++) {
            /* values over many magnitudes, with sign */
            double u = (double)lcg(&seed) / 16777216.0;
            double mag = pow(10.0, (double)(c % 9) - 4.0);
            row[c] = (u - 0.5) * mag;
        }
        row[RR_CH_t] = 0.01 * i;
        row[RR_CH_lift2] = i % 2;
        RR_CHECK(rr_traj_append(&tr, row) == RR_OK);
    }
    rr_traj_meta_set(&tr, "scene", "paper/fishhook_9dof");
    char u0s[32];
    snprintf(u0s, sizeof u0s, "%.17g", 75 / 3.6); /* every bit, not put_num's %.9g */
    rr_traj_meta_set(&tr, "u0", u0s);
    const char *p = tmp_path("traj.csv");
    RR_CHECK(rr_traj_write(p, &tr, &d) == RR_OK);
    char *s = rr_test_slurp(p, NULL);
    RR_CHECK(
        s &&
        !strncmp(s, "# rollreplay trajectory\n# format = 1\n# scene = paper/fishhook_9dof\n", 66));
    RR_CHECK(s && strstr(s, "\nt_s,swa_rad,delta1_rad,") != NULL);
    free(s);
    unsigned char missing[RR_TRAJ_NCH];
    RR_CHECK(rr_traj_read(p, &back, missing, &d) == RR_OK);
    RR_CHECK(back.nrows == n);
    int nmiss = 0;
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        nmiss += missing[c];
    RR_CHECK(nmiss == 0);
    /* %.9g keeps 9 significant digits: relative error at most 5e-9 */
    double worst = 0;
    for (int c = 0; c < RR_TRAJ_NCH && back.nrows == n; c++)
        for (int i = 0; i < n; i++) {
            double a = tr.col[c][i], b = back.col[c][i];
            double rel = a == 0 ? fabs(b) : fabs(a - b) / fabs(a);
            if (rel > worst)
                worst = rel;
        }
    RR_CHECK_MSG(worst <= 5e-9, "worst relative error %g", worst);
    const char *sc = rr_traj_meta_get(&back, "scene");
    RR_CHECK(sc && !strcmp(sc, "paper/fishhook_9dof"));
    double u0 = 0;
    RR_CHECK(rr_traj_meta_get_num(&back, RR_META_u0, &u0) && u0 == 75 / 3.6);
    const char *fmt = rr_traj_meta_get(&back, "format");
    RR_CHECK(fmt && !strcmp(fmt, "1"));
    /* writing what was read gives the same bytes */
    RR_CHECK(rr_traj_write(tmp_path("traj2.csv"), &back, &d) == RR_OK);
    char *a = rr_test_slurp(p, NULL), *b = rr_test_slurp(tmp_path("traj2.csv"), NULL);
    RR_CHECK(a && b && !strcmp(a, b));
    free(a);
    free(b);
    rr_traj_free(&back);
    rr_traj_free(&tr);
}

static void test_traj_exact_values(void) {
    /* values with at most 9 significant digits come back bit-exactly */
    rr_traj tr, back;
    rr_diag d;
    rr_traj_init_empty(&tr);
    RR_CHECK(rr_traj_reserve(&tr, 64) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_t) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_rcf) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_lift1) == RR_OK);
    double row[RR_TRAJ_NCH] = {0};
    for (int i = 0; i < 64; i++) {
        row[RR_CH_t] = i / 64.0;
        row[RR_CH_rcf] = (471 - 8 * i) / 64.0; /* dyadic, 7 digits */
        row[RR_CH_lift1] = i > 40;
        RR_CHECK(rr_traj_append(&tr, row) == RR_OK);
    }
    const char *p = tmp_path("exact.csv");
    RR_CHECK(rr_traj_write(p, &tr, &d) == RR_OK);
    unsigned char missing[RR_TRAJ_NCH];
    RR_CHECK(rr_traj_read(p, &back, missing, &d) == RR_OK);
    RR_CHECK(back.nrows == 64 && back.present[RR_CH_rcf] && !back.present[RR_CH_phi]);
    RR_CHECK(missing[RR_CH_phi] && !missing[RR_CH_t] && !missing[RR_CH_rcf]);
    int exact = back.nrows == 64;
    for (int i = 0; exact && i < 64; i++)
        exact = back.col[RR_CH_t][i] == tr.col[RR_CH_t][i] &&
                back.col[RR_CH_rcf][i] == tr.col[RR_CH_rcf][i] &&
                back.col[RR_CH_lift1][i] == tr.col[RR_CH_lift1][i];
    RR_CHECK(exact);
    rr_traj_free(&back);
    rr_traj_free(&tr);
}

static void test_traj_partial(void) {
    rr_traj tr;
    rr_diag d;
    unsigned char missing[RR_TRAJ_NCH];
    RR_CHECK(rr_traj_read(rr_test_src("tests/data/good/traj_partial_crlf.csv"), &tr, missing, &d) ==
             RR_OK);
    RR_CHECK(tr.nrows == 3);
    RR_CHECK(tr.present[RR_CH_t] && tr.present[RR_CH_phi] && tr.present[RR_CH_ay]);
    RR_CHECK(missing[RR_CH_r] && missing[RR_CH_fz1] && !missing[RR_CH_phi]);
    if (tr.nrows == 3) {
        RR_CHECK_NEAR(tr.col[RR_CH_t][2], 0.02, 0, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_phi][1], 0.02, 0, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_ay][2], 1.0, 0, 0);
    }
    RR_CHECK(strstr(d.msg, "speed_kph") != NULL); /* unknown column listed */
    double u0 = 0;
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_u0, &u0) && u0 == 20);
    rr_traj_free(&tr);
}

static void check_bad_traj(const char *name, int status, int line, const char *key) {
    rr_traj tr;
    rr_diag d;
    char rel[256];
    snprintf(rel, sizeof rel, "tests/data/bad/traj/%s", name);
    rr_diag_clear(&d);
    int st = rr_traj_read(rr_test_src(rel), &tr, NULL, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == status, "%s: status %d (%s), want %d", name, st, msg, status);
    RR_CHECK_MSG(d.line == line, "%s: line %d, want %d (%s)", name, d.line, line, msg);
    RR_CHECK_MSG(!strcmp(d.key, key), "%s: key '%s', want '%s'", name, d.key, key);
    RR_CHECK(tr.nrows == 0 && tr.col[RR_CH_t] == NULL);
}

static void test_traj_errors(void) {
    check_bad_traj("nonnumeric.csv", RR_EPARSE, 3, "phi_rad");
    check_bad_traj("decreasing_t.csv", RR_EPARSE, 4, "t_s");
    check_bad_traj("no_time.csv", RR_EPARSE, 2, "t_s");
    check_bad_traj("field_count.csv", RR_EPARSE, 3, "");
    check_bad_traj("future_format.csv", RR_EUNSUPPORTED, 1, "format");
    rr_traj tr;
    RR_CHECK(rr_traj_read(tmp_path("absent.csv"), &tr, NULL, NULL) == RR_ENOTFOUND);
}

/* flock locks: one holder at a time (a second descriptor of this process is refused too), the
 * holder's pid in the file, released on release and when the holder dies by SIGKILL */
static void test_lock(void) {
    const char *p = tmp_path("frames.lock");
    rr_lock a, b;
    rr_diag d;
    RR_CHECK(rr_lock_held(p, NULL) == 0); /* absent */
    RR_CHECK(rr_lock_acquire(&a, p, &d) == RR_OK && a.fd >= 0);
    long holder = -1;
    RR_CHECK(rr_lock_held(p, &holder) == 1 && holder == (long)getpid());
    rr_diag_clear(&d);
    RR_CHECK(rr_lock_acquire(&b, p, &d) == RR_EEXIST && b.fd == -1);
    char want[64];
    snprintf(want, sizeof want, "pid %ld", (long)getpid());
    RR_CHECK_MSG(strstr(d.msg, want) != NULL, "%s", d.msg);
    rr_lock_release(&a);
    RR_CHECK(a.fd == -1 && rr_lock_held(p, NULL) == 0);
    /* a child takes it and is killed: the kernel releases the lock */
    int fds[2];
    RR_CHECK(pipe(fds) == 0);
    pid_t pid = fork();
    if (pid == 0) {
        rr_lock c;
        char ok = rr_lock_acquire(&c, p, NULL) == RR_OK ? 'y' : 'n';
        if (write(fds[1], &ok, 1) != 1)
            _exit(1);
        for (;;)
            pause();
    }
    char got = 0;
    RR_CHECK(read(fds[0], &got, 1) == 1 && got == 'y');
    RR_CHECK(rr_lock_held(p, &holder) == 1 && holder == (long)pid);
    RR_CHECK(rr_lock_acquire(&b, p, NULL) == RR_EEXIST);
    kill(pid, SIGKILL);
    waitpid(pid, NULL, 0);
    close(fds[0]);
    close(fds[1]);
    RR_CHECK(rr_lock_held(p, NULL) == 0);
    RR_CHECK(rr_lock_acquire(&b, p, NULL) == RR_OK);
    rr_lock_release(&b);
    rr_lock_release(&b); /* not held: left alone */
}

/* docs/trajectory-format.md is generated from the channel and metadata tables and kept current */
static void test_traj_doc_up_to_date(void) {
    char *gen = rr_test_generated_doc("docs/trajectory-format.md", rr_traj_doc_write, "test_io");
    if (!gen)
        return;
    /* every metadata key and channel is in it */
    for (int k = 0; k < RR_TRAJ_NMETA; k++) {
        char row[96];
        snprintf(row, sizeof row, "| `%s` |", rr_meta_name(k));
        RR_CHECK_MSG(strstr(gen, row) != NULL, "metadata key %s not documented", rr_meta_name(k));
    }
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        char row[96];
        snprintf(row, sizeof row, "| `%s_%s` |", rr_channel_name(c), rr_channel_unit(c));
        RR_CHECK_MSG(strstr(gen, row) != NULL, "channel %s not documented", rr_channel_name(c));
    }
    free(gen);
}

/* a scene given where a trajectory goes is named as such (it read "line 6: expected 1 fields") */
static void test_traj_not_a_scene(void) {
    rr_traj tr;
    rr_diag d;
    RR_CHECK(rr_traj_read(rr_test_src("scenes/fishhook.yaml"), &tr, NULL, &d) == RR_EPARSE);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(strstr(msg, "got a YAML file") && strstr(msg, "rollreplay run") && d.line == 0,
                 "%s", msg);
    rr_traj_free(&tr);
}

int main(void) {
    const char *base = getenv("RR_BUILD_DIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/test_io_tmp.%ld", base ? base : "/tmp", (long)getpid());
    if (rr_mkdirs(tmpdir, NULL) != RR_OK) {
        fprintf(stderr, "cannot create %s\n", tmpdir);
        return EXIT_FAILURE;
    }
    RR_RUN(test_traj_not_a_scene);
    RR_RUN(test_atomic_write);
    RR_RUN(test_mkdirs);
    RR_RUN(test_lock);
    RR_RUN(test_sha256);
    RR_RUN(test_png_round_trip);
    RR_RUN(test_png_level1);
    RR_RUN(test_png_level1_random);
    RR_RUN(test_png_read_formats);
    RR_RUN(test_png_failed_write);
    RR_RUN(test_traj_round_trip);
    RR_RUN(test_traj_exact_values);
    RR_RUN(test_traj_partial);
    RR_RUN(test_traj_errors);
    RR_RUN(test_traj_doc_up_to_date);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (!rr_test_failures && system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmpdir);
    return RR_TEST_RESULT();
}
