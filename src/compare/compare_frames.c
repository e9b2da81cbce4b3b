/* compare_frames.c - frame sets: list the PNGs of two directories, match them by name, compare
 * each pair and keep A, B and the diff image of every differing frame in DIFFDIR/img/.
 * One pair is decoded at a time; the two decode buffers and the diff image are reused.
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

void rr_names_free(char **names, int n) {
    if (!names)
        return;
    for (int i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

static int cmp_str(const void *x, const void *y) {
    return strcmp(*(char *const *)x, *(char *const *)y);
}

static int has_png_ext(const char *s) {
    size_t n = strlen(s);
    return n > 4 && (strcmp(s + n - 4, ".png") == 0 || strcmp(s + n - 4, ".PNG") == 0);
}

int rr_png_list(const char *dir, char ***names, int *n, rr_diag *d) {
    *names = NULL;
    *n = 0;
    DIR *dh = opendir(dir);
    if (!dh) {
        rr_diag_set(d, dir, 0, NULL, "a directory of PNG frames", NULL, "%s", strerror(errno));
        return RR_ENOTFOUND;
    }
    char **v = NULL;
    int cnt = 0, cap = 0, rc = RR_OK;
    struct dirent *e;
    while ((e = readdir(dh)) != NULL) {
        if (e->d_name[0] == '.' || !has_png_ext(e->d_name))
            continue;
        if (cnt == cap) {
            int nc = cap ? 2 * cap : 64;
            char **nv = realloc(v, sizeof *nv * (size_t)nc);
            if (!nv) {
                rc = RR_ENOMEM;
                break;
            }
            v = nv;
            cap = nc;
        }
        size_t len = strlen(e->d_name);
        v[cnt] = malloc(len + 1);
        if (!v[cnt]) {
            rc = RR_ENOMEM;
            break;
        }
        memcpy(v[cnt], e->d_name, len + 1);
        cnt++;
    }
    closedir(dh);
    if (rc != RR_OK) {
        rr_names_free(v, cnt);
        return rc;
    }
    if (cnt > 1)
        qsort(v, (size_t)cnt, sizeof *v, cmp_str);
    *names = v;
    *n = cnt;
    return RR_OK;
}

void rr_frameset_diff_free(rr_frameset_diff *fs) {
    if (!fs)
        return;
    free(fs->frames);
    memset(fs, 0, sizeof *fs);
}

/* ---------------------------------------------------------------- copying files */
typedef struct copy_src {
    const char *path;
} copy_src;

static int copy_cb(FILE *f, void *user) {
    const copy_src *s = user;
    FILE *in = rr_fopen_regular(s->path, NULL, NULL);
    if (!in)
        return RR_EIO;
    char buf[65536];
    size_t k;
    int rc = RR_OK;
    while ((k = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, k, f) != k) {
            rc = RR_EIO;
            break;
        }
    if (ferror(in))
        rc = RR_EIO;
    fclose(in);
    return rc;
}

int rr_compare_copy_file(const char *src, const char *dst, rr_diag *d) {
    int st = RR_EIO;
    FILE *in = rr_fopen_regular(src, &st, d); /* a FIFO never blocks */
    if (!in)
        return st == RR_ENOTFOUND ? RR_EIO : st;
    fclose(in);
    copy_src s = {src};
    return rr_write_atomic(dst, copy_cb, &s, d);
}

/* stem of a file name (without ".png") */
static void stem_of(const char *name, char *out, size_t n) {
    snprintf(out, n, "%s", name);
    size_t k = strlen(out);
    if (k > 4 && has_png_ext(out))
        out[k - 4] = '\0';
}

static int keep_images(const char *diffdir, const char *name, const char *pa, const char *pb,
                       const rr_image *diff, rr_diag *d) {
    char dir[4096], stem[256], path[4600];
    snprintf(dir, sizeof dir, "%s/img", diffdir);
    int rc = rr_mkdirs(dir, d);
    if (rc != RR_OK)
        return rc;
    stem_of(name, stem, sizeof stem);
    snprintf(path, sizeof path, "%s/%s.a.png", dir, stem);
    if ((rc = rr_compare_copy_file(pa, path, d)) != RR_OK)
        return rc;
    snprintf(path, sizeof path, "%s/%s.b.png", dir, stem);
    if ((rc = rr_compare_copy_file(pb, path, d)) != RR_OK)
        return rc;
    snprintf(path, sizeof path, "%s/%s.diff.png", dir, stem);
    return rr_png_write_atomic(path, diff, 3, 1, d);
}

/* ---------------------------------------------------------------- one pair */
typedef struct workspace {
    rr_image a, b, diff;
} workspace;

static void ws_free(workspace *w) {
    rr_image_free(&w->a);
    rr_image_free(&w->b);
    rr_image_free(&w->diff);
}

static void set_error(rr_frame_result *fr, int status, const rr_diag *dg) {
    fr->status = RR_FRAME_ERROR;
    fr->error = status;
    fr->error_msg[0] = '\0';
    if (dg)
        rr_diag_format(dg, fr->error_msg, sizeof fr->error_msg); /* truncates safely */
    if (!fr->error_msg[0])
        snprintf(fr->error_msg, sizeof fr->error_msg, "%s", rr_strerror(status));
}

/* Compares one pair into fr. Returns RR_OK or a failure writing into diffdir / RR_ENOMEM. */
static int compare_pair(const char *pa, const char *pb, const rr_image_compare_opts *opts,
                        const char *diffdir, workspace *w, rr_frame_result *fr, rr_diag *d) {
    rr_diag dg;
    rr_diag_clear(&dg);
    rr_image_free(&w->a);
    rr_image_free(&w->b);
    long long mp = opts->max_pixels > 0 ? opts->max_pixels : RR_BUDGET_PIXELS;
    int rc = rr_png_check_pixels(pa, mp, &dg);
    if (rc == RR_OK)
        rc = rr_png_check_pixels(pb, mp, &dg);
    if (rc == RR_OK)
        rc = rr_png_read(pa, &w->a, &dg);
    if (rc == RR_OK)
        rc = rr_png_read(pb, &w->b, &dg);
    if (rc != RR_OK) {
        set_error(fr, rc, &dg);
        return RR_OK;
    }
    rr_diag_clear(&dg);
    rc = rr_image_compare(&w->a, &w->b, opts, &fr->st, diffdir ? &w->diff : NULL, &dg);
    if (rc == RR_ENOMEM)
        return rc;
    if (rc != RR_OK) {
        if (!dg.file[0])
            snprintf(dg.file, sizeof dg.file, "%s", pb);
        set_error(fr, rc, &dg);
        return RR_OK;
    }
    fr->status = fr->st.pass ? RR_FRAME_SAME : RR_FRAME_DIFFERENT;
    if (diffdir && fr->st.n_diff > 0) {
        rc = keep_images(diffdir, fr->name, pa, pb, &w->diff, d);
        if (rc != RR_OK)
            return rc;
        fr->has_images = 1;
    }
    return RR_OK;
}

static void tally(rr_frameset_diff *fs) {
    fs->n_same = fs->n_different = fs->n_only_a = fs->n_only_b = fs->n_error = 0;
    fs->total_diff_pixels = 0;
    fs->min_ssim = 1.0;
    fs->min_psnr = INFINITY;
    for (int i = 0; i < fs->n; i++) {
        const rr_frame_result *f = &fs->frames[i];
        switch (f->status) {
        case RR_FRAME_SAME:
            fs->n_same++;
            break;
        case RR_FRAME_DIFFERENT:
            fs->n_different++;
            break;
        case RR_FRAME_ONLY_A:
            fs->n_only_a++;
            break;
        case RR_FRAME_ONLY_B:
            fs->n_only_b++;
            break;
        default:
            fs->n_error++;
            break;
        }
        if (f->status == RR_FRAME_SAME || f->status == RR_FRAME_DIFFERENT) {
            fs->total_diff_pixels += f->st.n_diff;
            if (f->st.ssim < fs->min_ssim)
                fs->min_ssim = f->st.ssim;
            if (f->st.psnr < fs->min_psnr)
                fs->min_psnr = f->st.psnr;
        }
    }
}

static const char *base_name(const char *p) {
    const char *s = strrchr(p, '/');
    return s ? s + 1 : p;
}

int rr_compare_png_files(const char *path_a, const char *path_b, const rr_image_compare_opts *opts,
                         const char *diffdir, rr_frameset_diff *out, rr_diag *d) {
    memset(out, 0, sizeof *out);
    out->frames = calloc(1, sizeof *out->frames);
    if (!out->frames)
        return RR_ENOMEM;
    out->n = 1;
    out->frames[0].t = NAN;
    snprintf(out->frames[0].name, sizeof out->frames[0].name, "%s", base_name(path_b));
    workspace w;
    memset(&w, 0, sizeof w);
    int rc = compare_pair(path_a, path_b, opts, diffdir, &w, &out->frames[0], d);
    ws_free(&w);
    if (rc != RR_OK) {
        rr_frameset_diff_free(out);
        return rc;
    }
    tally(out);
    return RR_OK;
}

int rr_compare_frame_dirs(const char *dir_a, const char *dir_b, const rr_image_compare_opts *opts,
                          const char *diffdir, rr_frameset_diff *out, rr_diag *d) {
    memset(out, 0, sizeof *out);
    char **na = NULL, **nb = NULL;
    int ka = 0, kb = 0;
    int rc = rr_png_list(dir_a, &na, &ka, d);
    if (rc != RR_OK)
        return rc;
    rc = rr_png_list(dir_b, &nb, &kb, d);
    if (rc != RR_OK) {
        rr_names_free(na, ka);
        return rc;
    }
    out->frames = calloc((size_t)(ka + kb) + 1, sizeof *out->frames);
    if (!out->frames) {
        rr_names_free(na, ka);
        rr_names_free(nb, kb);
        return RR_ENOMEM;
    }
    workspace w;
    memset(&w, 0, sizeof w);
    char pa[4096], pb[4096];
    int i = 0, j = 0;
    /* merge the two sorted lists */
    while (rc == RR_OK && (i < ka || j < kb)) {
        int c = i >= ka ? 1 : j >= kb ? -1 : strcmp(na[i], nb[j]);
        rr_frame_result *fr = &out->frames[out->n++];
        fr->t = NAN;
        if (c < 0) {
            snprintf(fr->name, sizeof fr->name, "%s", na[i++]);
            fr->status = RR_FRAME_ONLY_A;
        } else if (c > 0) {
            snprintf(fr->name, sizeof fr->name, "%s", nb[j++]);
            fr->status = RR_FRAME_ONLY_B;
        } else {
            snprintf(fr->name, sizeof fr->name, "%s", na[i]);
            snprintf(pa, sizeof pa, "%s/%s", dir_a, na[i++]);
            snprintf(pb, sizeof pb, "%s/%s", dir_b, nb[j++]);
            rc = compare_pair(pa, pb, opts, diffdir, &w, fr, d);
        }
    }
    ws_free(&w);
    rr_names_free(na, ka);
    rr_names_free(nb, kb);
    if (rc != RR_OK) {
        rr_frameset_diff_free(out);
        return rc;
    }
    tally(out);
    return RR_OK;
}

int rr_compare_frame_pairs(const char *dir_a, const char *dir_b, const char *const *names_a,
                           const char *const *names_b, const double *t, int n,
                           const rr_image_compare_opts *opts, const char *diffdir,
                           rr_frameset_diff *out, rr_diag *d) {
    memset(out, 0, sizeof *out);
    out->frames = calloc((size_t)n + 1, sizeof *out->frames);
    if (!out->frames)
        return RR_ENOMEM;
    workspace w;
    memset(&w, 0, sizeof w);
    char pa[4096], pb[4096];
    int rc = RR_OK;
    for (int k = 0; k < n && rc == RR_OK; k++) {
        rr_frame_result *fr = &out->frames[out->n++];
        snprintf(fr->name, sizeof fr->name, "%s", names_a[k]);
        if (strcmp(names_a[k], names_b[k]))
            snprintf(fr->name_b, sizeof fr->name_b, "%s", names_b[k]);
        fr->t = t ? t[k] : NAN;
        snprintf(pa, sizeof pa, "%s/%s", dir_a, names_a[k]);
        snprintf(pb, sizeof pb, "%s/%s", dir_b, names_b[k]);
        rc = compare_pair(pa, pb, opts, diffdir, &w, fr, d);
    }
    ws_free(&w);
    if (rc != RR_OK) {
        rr_frameset_diff_free(out);
        return rc;
    }
    tally(out);
    return RR_OK;
}

/* worst first: errors and missing frames, then more counted pixels, lower SSIM, name */
static int rank(const rr_frame_result *f) {
    switch (f->status) {
    case RR_FRAME_ERROR:
        return 0;
    case RR_FRAME_ONLY_A:
    case RR_FRAME_ONLY_B:
        return 1;
    case RR_FRAME_DIFFERENT:
        return 2;
    default:
        return 3;
    }
}

static int worse(const rr_frame_result *a, const rr_frame_result *b) {
    int ra = rank(a), rb = rank(b);
    if (ra != rb)
        return ra < rb;
    if (a->st.n_diff != b->st.n_diff)
        return a->st.n_diff > b->st.n_diff;
    if (a->st.ssim != b->st.ssim)
        return a->st.ssim < b->st.ssim;
    return strcmp(a->name, b->name) < 0;
}

void rr_frameset_order_worst_first(const rr_frameset_diff *fs, int *idx) {
    /* insertion sort: frame sets are small, and C11 qsort has no context pointer */
    for (int i = 0; i < fs->n; i++) {
        int k = i;
        while (k > 0 && worse(&fs->frames[i], &fs->frames[idx[k - 1]])) {
            idx[k] = idx[k - 1];
            k--;
        }
        idx[k] = i;
    }
}
