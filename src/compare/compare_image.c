/* compare_image.c - one image pair: YIQ threshold, anti-aliasing detection, masks, PSNR, SSIM
 * and the diff image.
 *
 * Sources: the YIQ distance of Kotsarenko & Ramos (2010) with the weights 0.5053 / 0.299 /
 * 0.1957 and the largest distance 35215, as popularised by pixelmatch; the anti-aliased pixel
 * test of Vysniauskas (2009) in pixelmatch's form (8 neighbours, "more than 2 equal siblings"
 * rules a pixel out, the darkest or brightest neighbour must have 3+ equal siblings in both
 * images). Written from the description so that counts agree with pixelmatch 5.x; the cross
 * check is tests/data/compare/pixelmatch_counts.txt.
 *
 * Speed: rows equal in both images are skipped with memcmp; pixels are compared as 32-bit words
 * first; the YIQ arithmetic runs only on changed pixels; SSIM only on 8x8 windows that hold a
 * changed pixel (an unchanged window has SSIM 1 exactly). No allocation per pixel.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_parse.h"

#define YIQ_MAX_DELTA 35215.0
#define SSIM_WIN 8
/* largest eigenvalue of the YIQ quadratic form 0.5053 yy' + 0.299 ii' + 0.1957 qq' (0.2560781,
 * by power iteration), rounded up: delta <= YIQ_LMAX * (dr^2 + dg^2 + db^2) for opaque pixels */
#define YIQ_LMAX 0.25609

void rr_image_compare_opts_default(rr_image_compare_opts *o) {
    memset(o, 0, sizeof *o);
    o->threshold = 0.1;
    o->max_diff_pixels = -1;
    o->max_diff_ratio = -1;
    o->alpha = 0.1;
    o->max_pixels = RR_BUDGET_PIXELS;
    o->diff_color[0] = 255;
    o->diff_color_alt[0] = 255;
    o->aa_color[0] = 255;
    o->aa_color[1] = 255;
    o->mask_color[2] = 255;
    o->mask_color[1] = 96;
}

int rr_png_check_pixels(const char *path, long long max_pixels, rr_diag *d) {
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char h[24];
    FILE *f = rr_fopen_regular(path, NULL, NULL); /* a FIFO: rr_png_read says so */
    if (!f)
        return RR_OK;
    size_t got = fread(h, 1, sizeof h, f);
    fclose(f);
    if (got < sizeof h || memcmp(h, sig, 8) || memcmp(h + 12, "IHDR", 4))
        return RR_OK;
    long long w = (long long)h[16] << 24 | h[17] << 16 | h[18] << 8 | h[19];
    long long ht = (long long)h[20] << 24 | h[21] << 16 | h[22] << 8 | h[23];
    rr_budget b;
    rr_budget_default(&b);
    b.max_pixels = max_pixels;
    if (rr_budget_check_pixels(&b, w, ht, d) == RR_OK)
        return RR_OK;
    if (d)
        snprintf(d->file, sizeof d->file, "%s", path);
    return RR_ERANGE;
}

int rr_rect_parse(const char *s, rr_rect *r) {
    /* each the whole of its piece (rr_parse); 2^24 keeps x + w inside an int */
    long v[4];
    if (rr_parse_longs(s, ',', 4, -(1L << 24), 1L << 24, v) != RR_OK || v[2] < 0 || v[3] < 0)
        return RR_EINVAL;
    r->x = (int)v[0];
    r->y = (int)v[1];
    r->w = (int)v[2];
    r->h = (int)v[3];
    return RR_OK;
}

int rr_image_gate(const rr_image_compare_opts *opts, rr_image_stats *st) {
    int pass = 1;
    if (opts->max_diff_pixels < 0 && opts->max_diff_ratio < 0)
        pass = st->n_diff == 0;
    if (opts->max_diff_pixels >= 0 && st->n_diff > opts->max_diff_pixels)
        pass = 0;
    if (opts->max_diff_ratio >= 0 && st->diff_ratio > opts->max_diff_ratio)
        pass = 0;
    st->pass = pass;
    return pass;
}

/* ---------------------------------------------------------------- colour */
static inline uint32_t word(const uint8_t *p) {
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
}

static inline double luma_yiq(double r, double g, double b) {
    return r * 0.29889531 + g * 0.58662247 + b * 0.11448223;
}
static inline double chroma_i(double r, double g, double b) {
    return r * 0.59597799 - g * 0.27417610 - b * 0.32180189;
}
static inline double chroma_q(double r, double g, double b) {
    return r * 0.21147017 - g * 0.52261711 + b * 0.31114694;
}
/* colour c at opacity a (0..1) over white */
static inline double over_white(double c, double a) { return 255.0 + (c - 255.0) * a; }

/* squared YIQ distance of p and q; negative when p is the brighter one. With y_only, the signed
 * luma difference Y(p) - Y(q) instead. */
static double yiq_delta(const uint8_t *p, const uint8_t *q, int y_only) {
    if (word(p) == word(q))
        return 0.0;
    double r1 = p[0], g1 = p[1], b1 = p[2], r2 = q[0], g2 = q[1], b2 = q[2];
    if (p[3] < 255) {
        double a = p[3] / 255.0;
        r1 = over_white(r1, a);
        g1 = over_white(g1, a);
        b1 = over_white(b1, a);
    }
    if (q[3] < 255) {
        double a = q[3] / 255.0;
        r2 = over_white(r2, a);
        g2 = over_white(g2, a);
        b2 = over_white(b2, a);
    }
    double y1 = luma_yiq(r1, g1, b1), y2 = luma_yiq(r2, g2, b2), dy = y1 - y2;
    if (y_only)
        return dy;
    double di = chroma_i(r1, g1, b1) - chroma_i(r2, g2, b2);
    double dq = chroma_q(r1, g1, b1) - chroma_q(r2, g2, b2);
    double delta = 0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq;
    return y1 > y2 ? -delta : delta;
}

/* ---------------------------------------------------------------- anti-aliasing */
typedef struct view {
    const uint8_t *px;
    int stride, w, h; /* w, h: the common area */
} view;

static inline const uint8_t *at(const view *v, int x, int y) {
    return v->px + (size_t)y * (size_t)v->stride + 4 * (size_t)x;
}

/* 1 when the pixel has 3 or more neighbours of exactly its colour (image borders count as one). */
static int many_siblings(const view *v, int x1, int y1) {
    int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
    int x2 = x1 < v->w - 1 ? x1 + 1 : v->w - 1, y2 = y1 < v->h - 1 ? y1 + 1 : v->h - 1;
    uint32_t c = word(at(v, x1, y1));
    int same = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    for (int x = x0; x <= x2; x++)
        for (int y = y0; y <= y2; y++) {
            if (x == x1 && y == y1)
                continue;
            same += word(at(v, x, y)) == c;
            if (same > 2)
                return 1;
        }
    return 0;
}

/* 1 when pixel (x1, y1) of img looks like anti-aliasing on an intensity slope; other is the
 * second image (the slope's ends must be flat in both). Neighbours are scanned column by column
 * (x outer) so ties pick the same darkest / brightest neighbour as pixelmatch. */
static int antialiased(const view *img, const view *other, int x1, int y1) {
    int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
    int x2 = x1 < img->w - 1 ? x1 + 1 : img->w - 1, y2 = y1 < img->h - 1 ? y1 + 1 : img->h - 1;
    const uint8_t *c = at(img, x1, y1);
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    double lo = 0, hi = 0;
    int lox = 0, loy = 0, hix = 0, hiy = 0;
    for (int x = x0; x <= x2; x++)
        for (int y = y0; y <= y2; y++) {
            if (x == x1 && y == y1)
                continue;
            double dy = yiq_delta(c, at(img, x, y), 1);
            if (dy == 0) {
                if (++zeroes > 2)
                    return 0;
            } else if (dy < lo) {
                lo = dy;
                lox = x;
                loy = y;
            } else if (dy > hi) {
                hi = dy;
                hix = x;
                hiy = y;
            }
        }
    if (lo == 0 || hi == 0)
        return 0;
    return (many_siblings(img, lox, loy) && many_siblings(other, lox, loy)) ||
           (many_siblings(img, hix, hiy) && many_siblings(other, hix, hiy));
}

/* ---------------------------------------------------------------- diff image */
/* grey value of A's pixel faded towards white: 255 + (Y - 255) * alpha * a / 255, in 16.16 */
typedef struct fade {
    int32_t ky[3]; /* luma weights in 1/65536 */
    int32_t f255;  /* fade factor for opaque pixels in 1/65536 */
    double alpha;
} fade;

static inline uint8_t fade_px(const fade *f, const uint8_t *p) {
    int32_t y16 = f->ky[0] * p[0] + f->ky[1] * p[1] + f->ky[2] * p[2]; /* 0 .. 255 << 16 */
    int32_t k = p[3] == 255 ? f->f255 : (int32_t)(f->alpha * p[3] / 255.0 * 65536.0 + 0.5);
    int64_t dark = (int64_t)((255 << 16) - y16) * k; /* << 32 */
    int64_t v = ((int64_t)255 << 32) - dark;
    return (uint8_t)((v + ((int64_t)1 << 31)) >> 32);
}

static inline void put(uint8_t *o, uint8_t r, uint8_t g, uint8_t b) {
    o[0] = r;
    o[1] = g;
    o[2] = b;
    o[3] = 255;
}
static inline void put_grey(uint8_t *o, uint8_t v) { put(o, v, v, v); }
static inline void put_tint(uint8_t *o, const uint8_t c[3], uint8_t g) {
    put(o, (uint8_t)((c[0] + g) / 2), (uint8_t)((c[1] + g) / 2), (uint8_t)((c[2] + g) / 2));
}

/* ---------------------------------------------------------------- SSIM on one window */
/* BT.601 luma in thousandths: exact integers for opaque pixels, over white otherwise */
static int64_t luma601k(const uint8_t *p) {
    if (p[3] == 255)
        return 299 * (int64_t)p[0] + 587 * (int64_t)p[1] + 114 * (int64_t)p[2];
    double a = p[3] / 255.0;
    return (int64_t)lround(299 * over_white(p[0], a) + 587 * over_white(p[1], a) +
                           114 * over_white(p[2], a));
}

/* SSIM of the window at block (bx, by); masked pixels take A's value on both sides. Sums are
 * exact integers, so the result does not depend on the summation order. */
static double ssim_window(const view *a, const view *b, const uint8_t *mask, int mask_w, int bx,
                          int by, int *npx) {
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    int x0 = bx * SSIM_WIN, y0 = by * SSIM_WIN;
    int x1 = x0 + SSIM_WIN < a->w ? x0 + SSIM_WIN : a->w;
    int y1 = y0 + SSIM_WIN < a->h ? y0 + SSIM_WIN : a->h;
    int64_t sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    int n = 0;
    for (int y = y0; y < y1; y++) {
        const uint8_t *pa = at(a, x0, y), *pb = at(b, x0, y);
        const uint8_t *pm = mask ? mask + (size_t)y * (size_t)mask_w : NULL;
        for (int x = x0; x < x1; x++, pa += 4, pb += 4) {
            int64_t va = luma601k(pa), vb = (pm && pm[x]) ? va : luma601k(pb);
            sa += va;
            sb += vb;
            saa += va * va;
            sbb += vb * vb;
            sab += va * vb;
            n++;
        }
    }
    *npx = n;
    /* back to 0..255 units: sums / 1000, squares / 1e6 */
    double nn = (double)n, ma = sa / (1e3 * nn), mb = sb / (1e3 * nn);
    double va = ((double)saa * nn - (double)sa * (double)sa) / (1e6 * nn * nn);
    double vb = ((double)sbb * nn - (double)sb * (double)sb) / (1e6 * nn * nn);
    double cov = ((double)sab * nn - (double)sa * (double)sb) / (1e6 * nn * nn);
    return ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
}

/* ---------------------------------------------------------------- the comparison */
static void bbox_add(int *x0, int *y0, int *x1, int *y1, int x, int y) {
    if (x < *x0)
        *x0 = x;
    if (y < *y0)
        *y0 = y;
    if (x > *x1)
        *x1 = x;
    if (y > *y1)
        *y1 = y;
}

static int valid_image(const rr_image *im) {
    return im && im->rgba && im->w > 0 && im->h > 0 && im->stride >= 4 * im->w;
}

int rr_image_compare(const rr_image *a, const rr_image *b, const rr_image_compare_opts *opts,
                     rr_image_stats *st, rr_image *diff, rr_diag *d) {
    RR_ASSERT(opts && st);
    memset(st, 0, sizeof *st);
    if (!valid_image(a) || !valid_image(b)) {
        rr_diag_set(d, NULL, 0, "image", "a non-empty RGBA image", "an empty image", "%s",
                    "cannot compare");
        return RR_EINVAL;
    }
    if (!(opts->threshold >= 0 && opts->threshold <= 1)) {
        rr_diag_set(d, NULL, 0, "threshold", "0..1", NULL, "threshold %g", opts->threshold);
        return RR_EINVAL;
    }
    if ((a->w != b->w || a->h != b->h) && !opts->allow_size_mismatch) {
        char e[64], f[64];
        snprintf(e, sizeof e, "%dx%d", a->w, a->h);
        snprintf(f, sizeof f, "%dx%d", b->w, b->h);
        rr_diag_set(d, NULL, 0, "size", e, f, "%s", "image sizes differ");
        return RR_EINVAL;
    }
    int W = a->w > b->w ? a->w : b->w, H = a->h > b->h ? a->h : b->h;
    int ow = a->w < b->w ? a->w : b->w, oh = a->h < b->h ? a->h : b->h;
    const rr_image *mi = opts->mask_image;
    if (mi && (!valid_image(mi) || mi->w != W || mi->h != H)) {
        char e[64], f[64];
        snprintf(e, sizeof e, "%dx%d", W, H);
        snprintf(f, sizeof f, "%dx%d", mi ? mi->w : 0, mi ? mi->h : 0);
        rr_diag_set(d, NULL, 0, "mask", e, f, "%s", "mask image size differs");
        return RR_EINVAL;
    }

    /* masks as one byte per pixel over W x H, only when there are any */
    int has_mask = mi != NULL;
    for (int k = 0; k < opts->n_masks; k++)
        if (opts->masks[k].w > 0 && opts->masks[k].h > 0)
            has_mask = 1;
    uint8_t *mask = NULL;
    size_t nbx = ((size_t)ow + SSIM_WIN - 1) / SSIM_WIN,
           nby = ((size_t)oh + SSIM_WIN - 1) / SSIM_WIN;
    uint8_t *dirty = calloc(nbx * nby, 1);
    if (!dirty)
        return RR_ENOMEM;
    if (has_mask) {
        mask = calloc((size_t)W * (size_t)H, 1);
        if (!mask) {
            free(dirty);
            return RR_ENOMEM;
        }
        for (int k = 0; k < opts->n_masks; k++) {
            const rr_rect *r = &opts->masks[k];
            int x0 = r->x < 0 ? 0 : r->x, y0 = r->y < 0 ? 0 : r->y;
            long long xe = (long long)r->x + r->w, ye = (long long)r->y + r->h;
            int x1 = xe > W ? W : (int)xe, y1 = ye > H ? H : (int)ye;
            for (int y = y0; y < y1; y++)
                if (x1 > x0)
                    memset(mask + (size_t)y * W + x0, 1, (size_t)(x1 - x0));
        }
        if (mi)
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                    if (mi->rgba[(size_t)y * mi->stride + 4 * (size_t)x + 3])
                        mask[(size_t)y * W + x] = 1;
        for (size_t i = 0; i < (size_t)W * H; i++)
            st->n_masked += mask[i];
    }

    if (diff && !(diff->rgba && diff->w == W && diff->h == H)) {
        rr_image fresh;
        if (rr_image_init(&fresh, W, H) != RR_OK) {
            free(mask);
            free(dirty);
            return RR_ENOMEM;
        }
        rr_image_free(diff);
        *diff = fresh;
    }

    view va = {a->rgba, a->stride, ow, oh}, vb = {b->rgba, b->stride, ow, oh};
    fade fd = {{19588, 38445, 7503}, (int32_t)(opts->alpha * 65536.0 + 0.5), opts->alpha};
    const double thr = YIQ_MAX_DELTA * opts->threshold * opts->threshold;
    double max_d = 0;
    uint64_t se = 0; /* squared error over R, G, B (over white: exact for opaque pixels) */
    double se_frac = 0;
    long long n_cmp = 0;
    int bx0 = W, by0 = H, bx1 = -1, by1 = -1;

    for (int y = 0; y < oh; y++) {
        const uint8_t *ra = a->rgba + (size_t)y * a->stride, *rb = b->rgba + (size_t)y * b->stride;
        const uint8_t *rm = mask ? mask + (size_t)y * W : NULL;
        uint8_t *ro = diff ? diff->rgba + (size_t)y * diff->stride : NULL;
        if (memcmp(ra, rb, 4 * (size_t)ow) == 0) {
            if (ro)
                for (int x = 0; x < ow; x++) {
                    uint8_t g = fade_px(&fd, ra + 4 * x);
                    if (rm && rm[x])
                        put_tint(ro + 4 * x, opts->mask_color, g);
                    else
                        put_grey(ro + 4 * x, g);
                }
            continue;
        }
        for (int x = 0; x < ow; x++) {
            const uint8_t *pa = ra + 4 * x, *pb = rb + 4 * x;
            uint8_t *po = ro ? ro + 4 * x : NULL;
            if (rm && rm[x]) {
                if (po)
                    put_tint(po, opts->mask_color, fade_px(&fd, pa));
                continue;
            }
            if (word(pa) == word(pb)) {
                if (po)
                    put_grey(po, fade_px(&fd, pa));
                continue;
            }
            /* a changed pixel: raw statistics first */
            st->n_changed++;
            dirty[(size_t)(y / SSIM_WIN) * nbx + (size_t)(x / SSIM_WIN)] = 1;
            int dr = (int)pa[0] - pb[0], dg = (int)pa[1] - pb[1], db = (int)pa[2] - pb[2];
            int da = (int)pa[3] - pb[3];
            int m = abs(dr) > abs(dg) ? abs(dr) : abs(dg);
            m = abs(db) > m ? abs(db) : m;
            m = abs(da) > m ? abs(da) : m;
            if (m > st->max_channel_diff)
                st->max_channel_diff = m;
            double delta, ad;
            if (pa[3] == 255 && pb[3] == 255) {
                int n2 = dr * dr + dg * dg + db * db;
                se += (uint64_t)n2;
                /* the YIQ distance is a quadratic form in (dr, dg, db): pixels whose bound
                 * reaches neither the threshold nor the running maximum skip the YIQ work */
                double bound = YIQ_LMAX * n2;
                if (bound <= thr && bound <= max_d) {
                    if (po)
                        put_grey(po, fade_px(&fd, pa));
                    continue;
                }
            } else {
                for (int c = 0; c < 3; c++) {
                    double dc = over_white(pa[c], pa[3] / 255.0) - over_white(pb[c], pb[3] / 255.0);
                    se_frac += dc * dc;
                }
            }
            delta = yiq_delta(pa, pb, 0);
            ad = fabs(delta);
            if (ad > max_d)
                max_d = ad;
            if (ad <= thr) {
                if (po)
                    put_grey(po, fade_px(&fd, pa));
                continue;
            }
            if (!opts->include_aa && (antialiased(&va, &vb, x, y) || antialiased(&vb, &va, x, y))) {
                st->n_aa++;
                if (po)
                    put(po, opts->aa_color[0], opts->aa_color[1], opts->aa_color[2]);
                continue;
            }
            st->n_diff++;
            bbox_add(&bx0, &by0, &bx1, &by1, x, y);
            if (po) {
                const uint8_t *c = delta < 0 ? opts->diff_color_alt : opts->diff_color;
                put(po, c[0], c[1], c[2]);
            }
        }
    }

    /* outside the common area: every unmasked pixel differs */
    for (int y = 0; y < H; y++) {
        int xs = y < oh ? ow : 0;
        for (int x = xs; x < W; x++) {
            uint8_t *po = diff ? diff->rgba + (size_t)y * diff->stride + 4 * (size_t)x : NULL;
            if (mask && mask[(size_t)y * W + x]) {
                if (po)
                    put_tint(po, opts->mask_color, 255);
                continue;
            }
            st->n_diff++;
            bbox_add(&bx0, &by0, &bx1, &by1, x, y);
            if (po)
                put(po, opts->diff_color[0], opts->diff_color[1], opts->diff_color[2]);
        }
    }

    /* PSNR over the unmasked common area, SSIM over its changed windows */
    n_cmp = (long long)ow * oh;
    if (mask)
        for (int y = 0; y < oh; y++)
            for (int x = 0; x < ow; x++)
                n_cmp -= mask[(size_t)y * W + x];
    st->mse = n_cmp > 0 ? ((double)se + se_frac) / (3.0 * (double)n_cmp) : 0.0;
    st->psnr = st->mse > 0 ? 10.0 * log10(255.0 * 255.0 / st->mse) : INFINITY;
    double ssim_sum = 0;
    long long ssim_n = 0;
    for (size_t by = 0; by < nby; by++)
        for (size_t bx = 0; bx < nbx; bx++) {
            int wx = (int)((bx + 1) * SSIM_WIN < (size_t)ow ? SSIM_WIN : ow - bx * SSIM_WIN);
            int wy = (int)((by + 1) * SSIM_WIN < (size_t)oh ? SSIM_WIN : oh - by * SSIM_WIN);
            int n = wx * wy;
            double s = 1.0;
            if (dirty[by * nbx + bx])
                s = ssim_window(&va, &vb, mask, W, (int)bx, (int)by, &n);
            ssim_sum += s * n;
            ssim_n += n;
        }
    st->ssim = ssim_n > 0 ? ssim_sum / (double)ssim_n : 1.0;

    st->w = W;
    st->h = H;
    st->n_pixels = (long long)W * H;
    st->max_delta = sqrt(max_d / YIQ_MAX_DELTA);
    if (st->max_delta > 1)
        st->max_delta = 1;
    long long denom = st->n_pixels - st->n_masked;
    st->diff_ratio = denom > 0 ? (double)st->n_diff / (double)denom : 0.0;
    if (bx1 >= 0) {
        st->bbox.x = bx0;
        st->bbox.y = by0;
        st->bbox.w = bx1 - bx0 + 1;
        st->bbox.h = by1 - by0 + 1;
    }
    rr_image_gate(opts, st);
    free(mask);
    free(dirty);
    return RR_OK;
}
