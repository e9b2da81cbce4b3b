/* compare_info.c - what a render was (frames.json: size, fps, time span, cameras, renderer) and
 * the trajectory time of each frame (frames.csv, read with libcsv), so that comparisons pair
 * frames by time and refuse renders made with other settings; the report directory replaced as
 * a whole; units as people write them. */
#include <csv.h>
#include <dirent.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <json-c/json.h>

#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

void rr_frames_info_free(rr_frames_info *fi) {
    if (!fi)
        return;
    free(fi->t);
    memset(fi, 0, sizeof *fi);
}

static const char *jstr(json_object *o, const char *k) {
    json_object *v;
    return json_object_object_get_ex(o, k, &v) && json_object_is_type(v, json_type_string)
               ? json_object_get_string(v)
               : "";
}

static double jnum(json_object *o, const char *k) {
    json_object *v;
    return json_object_object_get_ex(o, k, &v) ? json_object_get_double(v) : NAN;
}

/* frames.csv: the t_s column of each row, in row order (libcsv) */
typedef struct csv_read {
    int col, row, t_col;
    long n, cap;
    double *t;
    int err;
} csv_read;

static void on_field(void *s, size_t len, void *user) {
    csv_read *c = user;
    if (c->row == 0) {
        if (len == 3 && !memcmp(s, "t_s", 3))
            c->t_col = c->col;
    } else if (c->col == c->t_col) {
        char buf[64];
        size_t k = len < sizeof buf - 1 ? len : sizeof buf - 1;
        memcpy(buf, s, k);
        buf[k] = '\0';
        double v; /* the whole cell, finite (rr_parse), else not a time */
        if (rr_parse_double(buf, -DBL_MAX, DBL_MAX, &v) != RR_OK)
            v = NAN;
        if (c->n == c->cap) {
            long nc = c->cap ? 2 * c->cap : 256;
            double *nt = realloc(c->t, (size_t)nc * sizeof *nt);
            if (!nt) {
                c->err = RR_ENOMEM;
                return;
            }
            c->t = nt;
            c->cap = nc;
        }
        c->t[c->n++] = v;
    }
    c->col++;
}

static void on_row(int ch, void *user) {
    (void)ch;
    csv_read *c = user;
    c->row++;
    c->col = 0;
}

static int read_times(const char *path, rr_frames_info *fi, rr_diag *d) {
    FILE *f = rr_fopen_regular(path, NULL, NULL); /* a FIFO never blocks */
    if (!f)
        return RR_OK; /* no frames.csv: times unknown */
    struct csv_parser p;
    if (csv_init(&p, CSV_APPEND_NULL) != 0) {
        fclose(f);
        return RR_ENOMEM;
    }
    csv_read c = {0, 0, -1, 0, 0, NULL, 0};
    char buf[65536];
    size_t got;
    int st = RR_OK;
    while ((got = fread(buf, 1, sizeof buf, f)) > 0) {
        if (csv_parse(&p, buf, got, on_field, on_row, &c) != got) {
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "%s", csv_strerror(csv_error(&p)));
            st = RR_EPARSE;
            break;
        }
    }
    if (st == RR_OK)
        csv_fini(&p, on_field, on_row, &c);
    csv_free(&p);
    fclose(f);
    if (st == RR_OK && c.err)
        st = c.err;
    if (st == RR_OK && c.t_col < 0) {
        rr_diag_set(d, path, 1, "t_s", "a t_s column", NULL, NULL);
        st = RR_EPARSE;
    }
    if (st != RR_OK) {
        free(c.t);
        return st;
    }
    fi->t = c.t;
    fi->n_t = c.n;
    return RR_OK;
}

int rr_frames_info_load(const char *dir, rr_frames_info *fi, rr_diag *d) {
    memset(fi, 0, sizeof *fi);
    char base[1100], p[1200];
    snprintf(base, sizeof base, "%.1000s", dir);
    snprintf(p, sizeof p, "%s/frames.json", base);
    struct stat sb;
    if (stat(p, &sb) != 0) {
        /* DIR/frames: the render's files are one level up */
        size_t k = strlen(base);
        while (k > 1 && base[k - 1] == '/')
            base[--k] = '\0';
        const char *slash = strrchr(base, '/');
        const char *leaf = slash ? slash + 1 : base;
        if (strcmp(leaf, "frames") != 0)
            return RR_OK;
        if (slash)
            base[slash == base ? 1 : (size_t)(slash - base)] = '\0';
        else
            snprintf(base, sizeof base, ".");
        snprintf(p, sizeof p, "%s/frames.json", base);
        if (stat(p, &sb) != 0)
            return RR_OK;
    }
    json_object *o = json_object_from_file(p);
    if (!o || !json_object_is_type(o, json_type_object)) {
        json_object_put(o);
        rr_diag_set(d, p, 0, NULL, "a JSON object", NULL, "%s", json_util_get_last_err());
        return RR_EPARSE;
    }
    fi->have_json = 1;
    snprintf(fi->json_path, sizeof fi->json_path, "%.1090s", p);
    fi->count = (long)jnum(o, "count");
    fi->width = (int)jnum(o, "width");
    fi->height = (int)jnum(o, "height");
    fi->fps = jnum(o, "fps");
    fi->slowmo = jnum(o, "slowmo");
    fi->t_start = jnum(o, "t_start");
    fi->t_end = jnum(o, "t_end");
    json_object *op = NULL, *ren = NULL;
    if (json_object_object_get_ex(o, "options", &op)) {
        snprintf(fi->camera, sizeof fi->camera, "%s", jstr(op, "camera"));
        snprintf(fi->inset, sizeof fi->inset, "%s", jstr(op, "inset"));
    }
    if (json_object_object_get_ex(o, "renderer", &ren))
        snprintf(fi->renderer, sizeof fi->renderer, "%.250s | %.250s | %.60s",
                 jstr(ren, "GL_RENDERER"), jstr(ren, "GL_VERSION"), jstr(ren, "backend"));
    json_object_put(o);
    snprintf(p, sizeof p, "%s/frames.csv", base);
    return read_times(p, fi, d);
}

static void add_diff(char *buf, size_t n, int *k, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void add_diff(char *buf, size_t n, int *k, const char *fmt, ...) {
    size_t len = strlen(buf);
    if (len && len + 2 < n) {
        snprintf(buf + len, n - len, "; ");
        len += 2;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + len, n - len, fmt, ap);
    va_end(ap);
    (*k)++;
}

static int differ(double a, double b) { return !(fabs(a - b) <= 1e-9 * (1 + fabs(a))); }

int rr_frames_info_diff(const rr_frames_info *a, const rr_frames_info *b, char *buf, size_t n) {
    int k = 0;
    buf[0] = '\0';
    if (a->width != b->width || a->height != b->height)
        add_diff(buf, n, &k, "size %dx%d (A) vs %dx%d (B)", a->width, a->height, b->width,
                 b->height);
    if (differ(a->fps, b->fps))
        add_diff(buf, n, &k, "fps %g (A) vs %g (B)", a->fps, b->fps);
    if (differ(a->t_start, b->t_start) || differ(a->t_end, b->t_end))
        add_diff(buf, n, &k, "time range %g..%g s (A) vs %g..%g s (B)", a->t_start, a->t_end,
                 b->t_start, b->t_end);
    if (differ(a->slowmo, b->slowmo))
        add_diff(buf, n, &k, "slow motion %g (A) vs %g (B)", a->slowmo, b->slowmo);
    if (strcmp(a->camera, b->camera) || strcmp(a->inset, b->inset))
        add_diff(buf, n, &k, "camera %s + inset %s (A) vs %s + inset %s (B)", a->camera, a->inset,
                 b->camera, b->inset);
    if (strcmp(a->renderer, b->renderer))
        add_diff(buf, n, &k, "renderer '%s' (A) vs '%s' (B)", a->renderer, b->renderer);
    return k;
}

/* ---------------------------------------------------------------- report directory */
int rr_compare_diffdir_begin(const char *diffdir, int force, char *tmp, size_t n, rr_diag *d) {
    struct stat sb;
    if (stat(diffdir, &sb) == 0) {
        if (!S_ISDIR(sb.st_mode)) {
            rr_diag_set(d, diffdir, 0, NULL, "a directory for the report", "a file", NULL);
            return RR_EEXIST;
        }
        char rj[1200];
        snprintf(rj, sizeof rj, "%.1100s/report.json", diffdir);
        DIR *dd = opendir(diffdir);
        int entries = 0;
        struct dirent *e;
        while (dd && (e = readdir(dd)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
                entries++;
        if (dd)
            closedir(dd);
        char ih[1200];
        snprintf(ih, sizeof ih, "%.1100s/index.html", diffdir);
        if (!force && (stat(rj, &sb) == 0 || stat(ih, &sb) == 0)) {
            rr_diag_set(d, stat(rj, &sb) == 0 ? rj : ih, 0, NULL, NULL, NULL,
                        "already exists (an earlier report); use --force to replace the report, "
                        "or -o another directory");
            return RR_EEXIST;
        }
        if (entries && stat(rj, &sb) != 0 && stat(ih, &sb) != 0) {
            rr_diag_set(d, diffdir, 0, NULL, NULL, NULL,
                        "holds files that are not a compare report (no report.json or index.html): "
                        "give an "
                        "empty or new directory");
            return RR_EEXIST;
        }
    }
    char parent[1100];
    rr_path_dirname(diffdir, parent, sizeof parent);
    int st = rr_mkdirs(parent, d);
    if (st)
        return st;
    return rr_tempdir_make(diffdir, tmp, n, d);
}

int rr_compare_diffdir_commit(const char *diffdir, const char *tmp, int force, rr_diag *d) {
    return rr_tempdir_commit(tmp, diffdir, force ? RR_WRITE_REPLACE : RR_WRITE_NOREPLACE, d);
}

void rr_compare_diffdir_abort(const char *tmp) { rr_tempdir_remove(tmp); }

/* ---------------------------------------------------------------- units */
const char *rr_compare_unit_label(const char *unit) {
    static const char *const map[][2] = {{"mps", "m/s"},
                                         {"mps2", "m/s\xc2\xb2"},
                                         {"radps", "rad/s"},
                                         {"radps2", "rad/s\xc2\xb2"},
                                         {"n", "N"},
                                         {"nm", "N\xc2\xb7m"},
                                         {"m2ps2", "m\xc2\xb2/s\xc2\xb2"},
                                         {"1", ""},
                                         {"kmh", "km/h"}};
    if (!unit)
        return "";
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(unit, map[i][0]))
            return map[i][1];
    return unit;
}
