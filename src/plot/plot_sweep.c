/* plot_sweep.c - figures of a design study (a sweep directory's results.csv, docs/sweep.md):
 *   - every metric column against the first numeric varied key, one line per value of a second
 *     varied key (when it has at most 7 values), the spun-out cases marked;
 *   - with two numeric varied keys on a full grid: a filled map of min RCF (bilinear between the
 *     cases, bands at the colour bar's ticks, red below 0, blue above), the RCF = 0 boundary as a
 *     labelled black line, spun-out and failed cases marked;
 *   - with search: (threshold column): the same map of the threshold, cases where the criterion
 *     was not reached in the range marked.
 * Where more keys vary than a figure has axes for, each point is the worst case of its group:
 * the case with the lowest min RCF among the other keys' values (the caption says so). The
 * drawing is rr_plot_write's, so PNG, SVG and PDF come from one code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "plot_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_plot.h"

#define MAX_GROUPS 7 /* lines per figure (the eighth series marks the spun-out cases) */

typedef struct key_info {
    int col;       /* results.csv column */
    int numeric;   /* every case's value is a number */
    int n_values;  /* distinct values */
    double *value; /* sorted distinct numbers (numeric keys) */
    char **text;   /* distinct texts in order of first appearance (every key) */
} key_info;

typedef struct sweep_data {
    rr_table t;
    int status_col, rcf_col, spin_col, result_col;
    int n_keys;
    key_info key[16];
    int *worst; /* scratch: per group, the chosen row */
} sweep_data;

/* ---------------------------------------------------------------- labels */
/* "speed_kmh" -> "speed (km/h)", "max_abs_phi_rad" -> "max |φ| (deg)", with the factor from
 * SI to the unit shown; underscores never reach the drawing (they mean subscripts there) */
static double col_label_parts(const char *name, int angles_deg, char *out, size_t n, char *uout,
                              size_t un);
static double col_label(const char *name, int angles_deg, char *out, size_t n) {
    return col_label_parts(name, angles_deg, out, n, NULL, 0);
}
/* the same, with the words alone in out and the unit in uout when uout is given */
static double col_label_parts(const char *name, int angles_deg, char *out, size_t n, char *uout,
                              size_t un) {
    static const struct {
        const char *suffix, *unit, *want;
    } units[] = {{"_m2ps2", "m2ps2", ""}, {"_mps2", "mps2", ""}, {"_radps", "radps", ""},
                 {"_rad", "rad", ""},     {"_mps", "mps", ""},   {"_m", "m", "mm"},
                 {"_s", "s", ""},         {"_deg", "deg", ""},   {"_kmh", "km/h", ""},
                 {"_hz", "Hz", ""},       {"_kg", "kg", ""},     {"_pct", "%", ""}};
    char base[256], unit[32] = "";
    snprintf(base, sizeof base, "%s", name);
    double f = 1;
    size_t bl = strlen(base);
    for (size_t k = 0; k < sizeof units / sizeof units[0]; k++) {
        size_t sl = strlen(units[k].suffix);
        if (bl > sl && !strcmp(base + bl - sl, units[k].suffix)) {
            base[bl - sl] = '\0';
            if (!strcmp(units[k].unit, "deg") || !strcmp(units[k].unit, "km/h") ||
                !strcmp(units[k].unit, "Hz") || !strcmp(units[k].unit, "kg") ||
                !strcmp(units[k].unit, "%"))
                snprintf(unit, sizeof unit, "%s", units[k].unit);
            else
                f = rr_plot_display_unit(units[k].unit, angles_deg, units[k].want, unit,
                                         sizeof unit);
            break;
        }
    }
    if (!unit[0] && strstr(base, "rcf"))
        f = rr_plot_display_unit("m2ps2", angles_deg, "", unit, sizeof unit);
    /* words: rcf -> RCF, ltr -> LTR, phi -> φ, beta -> β, "abs X" -> |X| */
    char words[256] = "";
    size_t w = 0;
    int bar = 0;
    char *save = NULL;
    for (char *tok = strtok_r(base, "_", &save); tok; tok = strtok_r(NULL, "_", &save)) {
        if (!strcmp(tok, "abs")) {
            bar = 1;
            continue;
        }
        const char *shown = !strcmp(tok, "rcf")    ? "RCF"
                            : !strcmp(tok, "ltr")  ? "LTR"
                            : !strcmp(tok, "phi")  ? "\xcf\x86"
                            : !strcmp(tok, "beta") ? "\xce\xb2"
                            : !strcmp(tok, "ssf")  ? "SSF"
                                                   : tok;
        w += (size_t)snprintf(words + w, w < sizeof words ? sizeof words - w : 0, "%s%s%s%s",
                              w ? " " : "", bar ? "|" : "", shown, bar ? "|" : "");
        bar = 0;
        if (w >= sizeof words)
            break;
    }
    if (uout) {
        snprintf(uout, un, "%s", unit);
        snprintf(out, n, "%s", words);
    } else if (unit[0])
        snprintf(out, n, "%s (%s)", words, unit);
    else
        snprintf(out, n, "%s", words);
    return f;
}

/* a file-name part from a column name */
static void file_part(const char *name, char *out, size_t n) {
    size_t k = 0;
    for (const char *p = name; *p && k + 1 < n; p++)
        out[k++] = (char)((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') ||
                                  (*p >= '0' && *p <= '9') || *p == '.' || *p == '-' || *p == '_'
                              ? *p
                              : '-');
    out[k] = '\0';
}

/* ---------------------------------------------------------------- the table */
static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void free_data(sweep_data *sd) {
    for (int k = 0; k < sd->n_keys; k++) {
        free(sd->key[k].value);
        free(sd->key[k].text);
    }
    free(sd->worst);
    rr_table_free(&sd->t);
}

static int load_data(const char *dir, sweep_data *sd, rr_diag *d) {
    memset(sd, 0, sizeof *sd);
    char path[1200];
    snprintf(path, sizeof path, "%.1100s/results.csv", dir);
    int st = rr_table_read(path, &sd->t, d);
    if (st != RR_OK)
        return st;
    rr_table *t = &sd->t;
    sd->status_col = rr_table_find(t, "status");
    sd->rcf_col = rr_table_find(t, "min_rcf");
    sd->spin_col = rr_table_find(t, "t_spinout_s");
    sd->result_col = rr_table_find(t, "search_result");
    if (sd->status_col < 0 || rr_table_find(t, "input_hash") < 0) {
        rr_diag_set(d, path, 0, "status",
                    "a sweep's results table (index, input_hash, the varied "
                    "keys, status, ...)",
                    NULL, NULL);
        return RR_EPARSE;
    }
    if (t->nrows == 0) {
        rr_diag_set(d, path, 0, NULL, "at least one case", "none", NULL);
        return RR_EPARSE;
    }
    sd->worst = malloc((size_t)t->nrows * sizeof *sd->worst);
    if (!sd->worst)
        return RR_ENOMEM;
    for (int c = t->key_col; c < t->key_col + t->n_keys && sd->n_keys < 16; c++) {
        key_info *k = &sd->key[sd->n_keys];
        memset(k, 0, sizeof *k);
        k->col = c;
        k->numeric = 1;
        k->value = malloc((size_t)t->nrows * sizeof *k->value);
        k->text = malloc((size_t)t->nrows * sizeof *k->text);
        if (!k->value || !k->text) {
            free(k->value);
            free(k->text);
            return RR_ENOMEM;
        }
        int nt = 0;
        for (int r = 0; r < t->nrows; r++) {
            const char *s = rr_table_text(t, r, c);
            int seen = 0;
            for (int j = 0; j < nt && !seen; j++)
                seen = !strcmp(k->text[j], s);
            if (!seen)
                k->text[nt++] = (char *)s;
            if (!isfinite(rr_table_num(t, r, c)))
                k->numeric = 0;
        }
        k->n_values = nt;
        if (k->numeric) {
            for (int j = 0; j < nt; j++)
                k->value[j] = strtod(k->text[j], NULL);
            qsort(k->value, (size_t)nt, sizeof *k->value, cmp_double);
            /* "1" and "1.0" are one value */
            int u = 0;
            for (int j = 0; j < nt; j++)
                if (u == 0 || k->value[j] != k->value[u - 1])
                    k->value[u++] = k->value[j];
            k->n_values = u;
        }
        if (k->n_values > 1) /* only keys that vary */
            sd->n_keys++;
        else {
            free(k->value);
            free(k->text);
        }
    }
    return RR_OK;
}

static const char *status_of(const sweep_data *sd, int r) {
    return rr_table_text(&sd->t, r, sd->status_col);
}
static int spun_out(const sweep_data *sd, int r) {
    return !strcmp(status_of(sd, r), "spun_out") ||
           (sd->spin_col >= 0 && isfinite(rr_table_num(&sd->t, r, sd->spin_col)));
}
static int failed(const sweep_data *sd, int r) {
    const char *s = status_of(sd, r);
    return !strcmp(s, "non_finite") || !strcmp(s, "error");
}
/* the worst-case order: lower min RCF first (no value last), then the lower index */
static int worse(const sweep_data *sd, int a, int b) {
    double ra = sd->rcf_col >= 0 ? rr_table_num(&sd->t, a, sd->rcf_col) : NAN,
           rb = sd->rcf_col >= 0 ? rr_table_num(&sd->t, b, sd->rcf_col) : NAN;
    if (isnan(ra))
        ra = INFINITY;
    if (isnan(rb))
        rb = INFINITY;
    return ra < rb || (ra == rb && a < b);
}

/* the group of row r by up to two keys: the index of its value in each key (-1: no key) */
static int value_index(const key_info *k, const rr_table *t, int r) {
    if (k->numeric) {
        double v = rr_table_num(t, r, k->col);
        for (int j = 0; j < k->n_values; j++)
            if (k->value[j] == v)
                return j;
        return -1;
    }
    const char *s = rr_table_text(t, r, k->col);
    for (int j = 0; j < k->n_values; j++)
        if (!strcmp(k->text[j], s))
            return j;
    return -1;
}

/* per cell (a, b) of keys ka x kb (kb nullable: one dimension), the worst row, or -1 */
static void pick_worst(const sweep_data *sd, const key_info *ka, const key_info *kb, int *cell) {
    int na = ka->n_values, nb = kb ? kb->n_values : 1;
    for (int c = 0; c < na * nb; c++)
        cell[c] = -1;
    for (int r = 0; r < sd->t.nrows; r++) {
        int a = value_index(ka, &sd->t, r), b = kb ? value_index(kb, &sd->t, r) : 0;
        if (a < 0 || b < 0)
            continue;
        int *c = &cell[b * na + a];
        if (*c < 0 || worse(sd, r, *c))
            *c = r;
    }
}

/* ---------------------------------------------------------------- writing */
static int write_all(const rr_plot_set *style, rr_plot_figure *f, const char *outdir,
                     const char *name, rr_plot_stats *st, rr_diag *d) {
    for (int fmt = 0; fmt < 3; fmt++) {
        if (!(style->formats & (1u << fmt)))
            continue;
        char path[1300];
        snprintf(path, sizeof path, "%.1000s/%.250s.%s", outdir, name,
                 rr_plot_format_ext((rr_plot_format)fmt));
        int rc = rr_plot_write(f, (rr_plot_format)fmt, path, d);
        if (rc != RR_OK)
            return rc;
        st->n_files++;
    }
    st->n_figures++;
    return RR_OK;
}

static void style_figure(const rr_plot_set *style, rr_plot_figure *f) {
    rr_plot_figure_init(f);
    f->width_in = style->width_in;
    f->height_in = style->height_in;
    f->dpi = style->dpi;
    f->max_pixels = style->max_pixels;
    f->font_pt = style->font_pt;
    snprintf(f->font_family, sizeof f->font_family, "%s", style->font_family);
    f->legend_pos = style->legend_pos;
    f->svg_text = style->svg_text;
    f->panel[0].grid = style->grid;
    f->n_panels = 1;
}

typedef struct md_line {
    char name[256], title[512];
} md_line;

/* one metric against key kx, one line per value of key kg (nullable) */
static int line_figure(const rr_plot_set *style, const sweep_data *sd, int metric_col,
                       const key_info *kx, const key_info *kg, const char *sweep_name,
                       const char *outdir, int angles, rr_plot_figure *f, md_line *md,
                       rr_plot_stats *st, rr_diag *d) {
    const rr_table *t = &sd->t;
    const int nx = kx->n_values, ng = kg ? kg->n_values : 1;
    int *cell = malloc((size_t)nx * (size_t)ng * sizeof *cell);
    double *xs = malloc((size_t)nx * (size_t)ng * sizeof *xs);
    double *ys = malloc((size_t)nx * (size_t)ng * sizeof *ys);
    double *sx = malloc((size_t)nx * (size_t)ng * sizeof *sx);
    double *sy = malloc((size_t)nx * (size_t)ng * sizeof *sy);
    int rc = RR_ENOMEM;
    if (!cell || !xs || !ys || !sx || !sy)
        goto done;
    pick_worst(sd, kx, kg, cell);
    char xl[256], yl[256], gl[256] = "", gu[32] = "";
    double fx = col_label(t->col[kx->col], angles, xl, sizeof xl);
    double fy = col_label(t->col[metric_col], angles, yl, sizeof yl);
    if (kg)
        col_label_parts(t->col[kg->col], angles, gl, sizeof gl, gu, sizeof gu);
    style_figure(style, f);
    rr_plot_panel *p = &f->panel[0];
    snprintf(p->xlabel, sizeof p->xlabel, "%.180s", xl);
    snprintf(p->ylabel, sizeof p->ylabel, "%.120s", yl);
    int ns = 0, any = 0;
    for (int g = 0; g < ng; g++) {
        int n = 0;
        for (int a = 0; a < nx; a++) {
            int r = cell[g * nx + a];
            if (r < 0)
                continue;
            xs[g * nx + n] = kx->value[a] * fx;
            ys[g * nx + n] = rr_table_num(t, r, metric_col) * fy;
            any |= isfinite(ys[g * nx + n]);
            if (spun_out(sd, r) && isfinite(ys[g * nx + n])) {
                sx[ns] = xs[g * nx + n];
                sy[ns++] = ys[g * nx + n];
            }
            n++;
        }
        char lab[128] = "";
        if (kg) {
            const char *v = kg->numeric ? NULL : kg->text[g];
            char num[64];
            if (!v) {
                rr_format_double(num, sizeof num, kg->value[g]);
                v = num;
            }
            snprintf(lab, sizeof lab, "%.80s = %.30s%s%.12s", gl, v, gu[0] ? " " : "", gu);
        }
        rr_plot_panel_add(p, xs + g * nx, ys + g * nx, n, lab);
        p->series[p->n_series - 1].markers = 1;
        p->series[p->n_series - 1].marker_shape = 1 + g % 4; /* the cross marks spin-out */
    }
    if (ns > 0) {
        rr_plot_panel_add(p, sx, sy, ns, "spun out");
        rr_plot_series *s = &p->series[p->n_series - 1];
        s->markers = 2;
        s->marker_shape = 1 + 4; /* a cross */
        s->color = 1;
        s->width_pt = 1.3;
    }
    if (!any) {
        rc = RR_OK; /* nothing to draw: no file */
        goto done;
    }
    snprintf(f->title, sizeof f->title, "%.60s: %.90s against %.90s", sweep_name, yl, xl);
    snprintf(
        f->caption, sizeof f->caption,
        "%d cases of sweep %.60s.%s%.100s%s Points are cases; a gap is a case without a value.%s",
        t->nrows, sweep_name, kg ? " One line per value of " : "", kg ? gl : "", kg ? "." : "",
        sd->n_keys > (kg ? 2 : 1)
            ? " More keys vary than the figure has axes for: each point is the worst case "
              "of its group (the lowest min RCF over the other keys' values)."
            : "");
    if (ns > 0) {
        size_t l = strlen(f->caption);
        snprintf(f->caption + l, sizeof f->caption - l,
                 " Crosses: cases that spun out (|body slip| over the limit; the run after it is "
                 "not physical).");
    }
    char fx_name[128], fy_name[128];
    file_part(t->col[kx->col], fx_name, sizeof fx_name);
    file_part(t->col[metric_col], fy_name, sizeof fy_name);
    snprintf(md->name, sizeof md->name, "%.120s_vs_%.120s", fy_name, fx_name);
    snprintf(md->title, sizeof md->title, "%s", f->title);
    rc = write_all(style, f, outdir, md->name, st, d);
done:
    free(cell);
    free(xs);
    free(ys);
    free(sx);
    free(sy);
    return rc;
}

/* a filled map of column z_col over keys kx x ky (both numeric); rcf: the RCF = 0 boundary */
static int map_figure(const rr_plot_set *style, const sweep_data *sd, int z_col, const key_info *kx,
                      const key_info *ky, int rcf, const char *sweep_name, const char *outdir,
                      int angles, rr_plot_figure *f, md_line *md, rr_plot_stats *st, rr_diag *d) {
    const rr_table *t = &sd->t;
    const int nx = kx->n_values, ny = ky->n_values;
    const size_t n = (size_t)nx * (size_t)ny;
    int *cell = malloc(n * sizeof *cell);
    double *gx = malloc((size_t)nx * sizeof *gx), *gy = malloc((size_t)ny * sizeof *gy);
    double *z = malloc(n * sizeof *z);
    double *m = malloc(4 * n * sizeof *m); /* marks: spun out x, y; failed / not reached x, y */
    rr_plot_field *fz = calloc(1, sizeof *fz);
    int rc = RR_ENOMEM;
    if (!cell || !gx || !gy || !z || !m || !fz)
        goto done;
    pick_worst(sd, kx, ky, cell);
    char xl[256], yl[256], zl[256];
    double fx = col_label(t->col[kx->col], angles, xl, sizeof xl);
    double fy = col_label(t->col[ky->col], angles, yl, sizeof yl);
    double fzv = col_label(t->col[z_col], angles, zl, sizeof zl);
    for (int i = 0; i < nx; i++)
        gx[i] = kx->value[i] * fx;
    for (int j = 0; j < ny; j++)
        gy[j] = ky->value[j] * fy;
    int n_spun = 0, n_fail = 0, n_val = 0;
    double *spx = m, *spy = m + n, *fax = m + 2 * n, *fay = m + 3 * n;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int r = cell[j * nx + i];
            z[j * nx + i] = r >= 0 ? rr_table_num(t, r, z_col) * fzv : NAN;
            n_val += isfinite(z[j * nx + i]);
            if (r < 0)
                continue;
            int not_reached = !rcf && sd->result_col >= 0 &&
                              strcmp(rr_table_text(t, r, sd->result_col), "found") &&
                              strcmp(rr_table_text(t, r, sd->result_col), "holds_at_from");
            if (spun_out(sd, r)) {
                spx[n_spun] = gx[i];
                spy[n_spun++] = gy[j];
            }
            if (failed(sd, r) || not_reached) {
                fax[n_fail] = gx[i];
                fay[n_fail++] = gy[j];
            }
        }
    if (n_val == 0) {
        rc = RR_OK;
        goto done;
    }
    style_figure(style, f);
    rr_plot_panel *p = &f->panel[0];
    p->grid = 0;
    p->xmin = gx[0];
    p->xmax = gx[nx - 1];
    p->ymin = gy[0];
    p->ymax = gy[ny - 1];
    snprintf(p->xlabel, sizeof p->xlabel, "%.180s", xl);
    snprintf(p->ylabel, sizeof p->ylabel, "%.120s", yl);
    fz->x = gx;
    fz->y = gy;
    fz->z = z;
    fz->nx = nx;
    fz->ny = ny;
    fz->zmin = fz->zmax = NAN;
    fz->level = rcf ? 0 : NAN;
    fz->diverging = rcf;
    if (rcf)
        snprintf(fz->level_label, sizeof fz->level_label, "RCF = 0");
    snprintf(fz->zlabel, sizeof fz->zlabel, "%.120s", zl);
    p->field = fz;
    if (n_spun > 0) {
        rr_plot_panel_add(p, spx, spy, n_spun, "spun out");
        rr_plot_series *s = &p->series[p->n_series - 1];
        s->markers = 2;
        s->marker_shape = 1 + 4;
        s->color = 0;
        s->width_pt = 1.4;
    }
    if (n_fail > 0) {
        rr_plot_panel_add(p, fax, fay, n_fail,
                          rcf ? "non-finite or error" : "not reached in range");
        rr_plot_series *s = &p->series[p->n_series - 1];
        s->markers = 2;
        s->marker_shape = 1 + 0; /* a circle */
        s->color = 0;
        s->width_pt = 1.2;
    }
    snprintf(f->title, sizeof f->title, "%.50s: %.70s over %.60s and %.60s", sweep_name, zl, xl,
             yl);
    snprintf(f->caption, sizeof f->caption,
             "%d cases of sweep %.60s on a %d x %d grid; the map interpolates bilinearly between "
             "the cases, in bands of half a tick of the colour bar.%s%s%s",
             t->nrows, sweep_name, nx, ny,
             rcf ? " Red: RCF below 0 (the vehicle is past its rollover limit), blue above; the "
                   "black line is the RCF = 0 boundary (linear interpolation on each cell edge)."
                 : " Blank cells: no threshold in the search range.",
             sd->n_keys > 2 ? " More keys vary: each cell is the worst case of its group (the "
                              "lowest min RCF over the other keys' values)."
                            : "",
             n_spun ? " Crosses: cases that spun out." : "");
    char fx_name[128], fy_name[128], fz_name[128];
    file_part(t->col[kx->col], fx_name, sizeof fx_name);
    file_part(t->col[ky->col], fy_name, sizeof fy_name);
    file_part(t->col[z_col], fz_name, sizeof fz_name);
    snprintf(md->name, sizeof md->name, "%.80s_map_%.80s_%.80s", fz_name, fx_name, fy_name);
    snprintf(md->title, sizeof md->title, "%s", f->title);
    rc = write_all(style, f, outdir, md->name, st, d);
done:
    free(cell);
    free(gx);
    free(gy);
    free(z);
    free(m);
    free(fz);
    return rc;
}

typedef struct md_job {
    const char *name;
    const md_line *lines;
    int n;
    const char *skipped;
} md_job;

static int write_md(FILE *f, void *user) {
    const md_job *j = user;
    fprintf(f, "# Figures of sweep %s\n\n", j->name);
    for (int k = 0; k < j->n; k++)
        fprintf(f, "- `%s`: %s\n", j->lines[k].name, j->lines[k].title);
    if (j->skipped[0])
        fprintf(f, "\nNot drawn (the same value in every case, or none): %s\n", j->skipped);
    return ferror(f) ? RR_EIO : RR_OK;
}

static int is_text_column(const char *name) {
    return !strcmp(name, "status") || !strcmp(name, "message") || !strcmp(name, "worst_state") ||
           !strcmp(name, "state_at_end") || !strcmp(name, "search_result");
}

int rr_plot_sweep_outputs_free(const char *outdir, rr_diag *d) {
    char path[1200];
    struct stat sb;
    snprintf(path, sizeof path, "%.1100s/FIGURES.md", outdir);
    if (lstat(path, &sb) != 0)
        return RR_OK;
    rr_diag_set(d, path, 0, NULL, NULL, NULL,
                "already exists (figures of a sweep); use --force to overwrite the figures, or -o "
                "another directory");
    return RR_EEXIST;
}

int rr_plot_sweep_make(const rr_plot_set *style, const char *dir, const char *outdir,
                       rr_plot_stats *st, rr_diag *d) {
    RR_ASSERT(style && dir && outdir);
    double t0 = rr_clock_s();
    rr_plot_stats local = {0};
    sweep_data *sd = calloc(1, sizeof *sd);
    rr_plot_figure *f = malloc(sizeof *f);
    md_line *md = NULL;
    char *skipped = calloc(1, 4096);
    int rc = RR_ENOMEM;
    if (!sd || !f || !skipped)
        goto done;
    if ((rc = load_data(dir, sd, d)) != RR_OK)
        goto done;
    const rr_table *t = &sd->t;
    const char *name = rr_table_meta(t, "sweep");
    if (!name)
        name = "sweep";
    const int angles = style->angles_deg == 0 ? 0 : 1;
    /* axes: the first numeric varied key on x; lines per the next varied key with few values;
     * the map over the first two numeric keys */
    const key_info *kx = NULL, *kg = NULL, *ky = NULL;
    for (int k = 0; k < sd->n_keys; k++) {
        const key_info *ki = &sd->key[k];
        if (!kx && ki->numeric)
            kx = ki;
        else if (kx && !ky && ki->numeric)
            ky = ki;
    }
    for (int k = 0; k < sd->n_keys && kx; k++)
        if (&sd->key[k] != kx && sd->key[k].n_values <= MAX_GROUPS) {
            kg = &sd->key[k];
            break;
        }
    if (!kx) {
        rr_diag_set(d, dir, 0, "vary", "a sweep with a numeric key that varies",
                    sd->n_keys ? "only keys with text values" : "no varied key", NULL);
        rc = RR_EINVAL;
        goto done;
    }
    if ((rc = rr_mkdirs(outdir, d)) != RR_OK)
        goto done;
    md = calloc((size_t)t->ncols + 4, sizeof *md);
    if (!md) {
        rc = RR_ENOMEM;
        goto done;
    }
    int n_md = 0;
    size_t sk = 0;
    /* metric columns: after "message", numbers, not the same in every case */
    int first = rr_table_find(t, "message") + 1;
    for (int c = first > 0 ? first : t->key_col + t->n_keys; c < t->ncols && rc == RR_OK; c++) {
        if (is_text_column(t->col[c]))
            continue;
        double lo = INFINITY, hi = -INFINITY;
        for (int r = 0; r < t->nrows; r++) {
            double v = rr_table_num(t, r, c);
            if (isfinite(v)) {
                lo = fmin(lo, v);
                hi = fmax(hi, v);
            }
        }
        if (!(hi > lo)) {
            sk += (size_t)snprintf(skipped + sk, sk < 4000 ? 4000 - sk : 0, "%s%s", sk ? ", " : "",
                                   t->col[c]);
            continue;
        }
        rc = line_figure(style, sd, c, kx, kg, name, outdir, angles, f, &md[n_md], &local, d);
        if (rc == RR_OK && md[n_md].name[0])
            n_md++;
    }
    if (rc == RR_OK && ky && sd->rcf_col >= 0) {
        rc = map_figure(style, sd, sd->rcf_col, kx, ky, 1, name, outdir, angles, f, &md[n_md],
                        &local, d);
        if (rc == RR_OK && md[n_md].name[0])
            n_md++;
    }
    for (int c = 0; c < t->ncols && rc == RR_OK && ky; c++)
        if (!strncmp(t->col[c], "threshold_", 10)) {
            rc = map_figure(style, sd, c, kx, ky, 0, name, outdir, angles, f, &md[n_md], &local, d);
            if (rc == RR_OK && md[n_md].name[0])
                n_md++;
        }
    if (rc == RR_OK) {
        char path[1200];
        snprintf(path, sizeof path, "%.1100s/FIGURES.md", outdir);
        md_job j = {name, md, n_md, skipped};
        rc = rr_write_atomic(path, write_md, &j, d);
        local.n_files += rc == RR_OK;
    }
done:
    if (sd)
        free_data(sd);
    free(sd);
    free(f);
    free(md);
    free(skipped);
    local.seconds = rr_clock_s() - t0;
    if (st)
        *st = local;
    return rc;
}

/* ---------------------------------------------------------------- sweep runs in figure sets */
/* sorted distinct finite values of column c into out (nullable); returns the count */
static int distinct(const rr_table *t, int c, double *out) {
    double *v = malloc(((size_t)t->nrows + 1) * sizeof *v);
    if (!v)
        return 0;
    int n = 0;
    for (int r = 0; r < t->nrows; r++) {
        double x = rr_table_num(t, r, c);
        if (isfinite(x))
            v[n++] = x;
    }
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    int u = 0;
    for (int k = 0; k < n; k++)
        if (u == 0 || v[k] != v[u - 1])
            v[u++] = v[k];
    if (out)
        memcpy(out, v, (size_t)u * sizeof *v);
    free(v);
    return u;
}

int rr_plot_sweep_run_load(rr_plot_set *s, int i, rr_diag *d) {
    rr_plot_run *r = &s->run[i];
    const char *spec = s->path[0] ? s->path : "figures";
    char key[96];
    snprintf(key, sizeof key, "runs.%s", r->id);
    rr_diag sub;
    rr_diag_clear(&sub);
    int rc = rr_table_read(r->traj_path, &r->table, &sub);
    if (rc != RR_OK) {
        if (d)
            *d = sub;
        return rc;
    }
    r->loaded = 1;
    if (r->table.nrows == 0 || rr_table_find(&r->table, "status") < 0) {
        rr_diag_set(d, spec, r->line, key, "a sweep's results table with cases", r->traj_path,
                    NULL);
        return RR_EPARSE;
    }
    /* every column a panel of this run names is in the table */
    for (int f = 0; f < s->n_figs; f++)
        for (int p = 0; p < s->fig[f].n_panels; p++) {
            const rr_plot_panel_spec *ps = &s->fig[f].panel[p];
            int uses = 0;
            for (int k = 0; k < ps->n_runs; k++)
                uses |= ps->run[k] == i;
            if (!uses || ps->kind < RR_PANEL_SWEEP)
                continue;
            const char *names[4 + RR_PLOT_MAX_YCH] = {ps->col_x, ps->col_by, ps->col_map};
            const char *keys[4 + RR_PLOT_MAX_YCH] = {"panels.x", "panels.by", "panels.map"};
            int n = 3;
            for (int k = 0; k < ps->n_y; k++) {
                names[n] = ps->col_y[k];
                keys[n++] = "panels.y";
            }
            for (int k = 0; k < n; k++)
                if (names[k][0] && rr_table_find(&r->table, names[k]) < 0) {
                    char exp[200];
                    snprintf(exp, sizeof exp, "a column of %.150s", r->traj_path);
                    rr_diag_set(d, spec, ps->line, keys[k], exp, names[k], "run %s", r->id);
                    return RR_ENOTFOUND;
                }
        }
    return RR_OK;
}

size_t rr_plot_sweep_panel_len(const rr_table *t, const rr_plot_panel_spec *ps) {
    if (ps->kind == RR_PANEL_SWEEP_MAP) {
        size_t nx = (size_t)distinct(t, rr_table_find(t, ps->col_x), NULL),
               ny = (size_t)distinct(t, rr_table_find(t, ps->col_y[0]), NULL);
        return nx + ny + nx * ny + 2 * (size_t)t->nrows + 8;
    }
    return 2 * (size_t)t->nrows * (size_t)ps->n_y + 8;
}

/* rows sorted by x, then by worst (lowest min RCF), then index */
typedef struct row_key {
    double x, rcf;
    int row;
} row_key;

static int cmp_row(const void *a, const void *b) {
    const row_key *p = a, *q = b;
    if (p->x != q->x)
        return p->x < q->x ? -1 : 1;
    if (p->rcf != q->rcf)
        return p->rcf < q->rcf ? -1 : 1;
    return p->row - q->row;
}

int rr_plot_sweep_panel(const rr_plot_set *s, const rr_plot_panel_spec *ps, rr_plot_panel *p,
                        rr_plot_field *fz, double *scratch, size_t *used, rr_diag *d) {
    const int angles = rr_plot_set_angles(s);
    const rr_plot_run *run0 = &s->run[ps->run[0]];
    const rr_table *t0 = &run0->table;
    char xl[256], yl[256];
    double fx = col_label(ps->col_x, angles, xl, sizeof xl);
    double fy = col_label(ps->col_y[0], angles, yl, sizeof yl);
    snprintf(p->xlabel, sizeof p->xlabel, "%.180s", xl);
    snprintf(p->ylabel, sizeof p->ylabel, "%.120s", ps->ylabel[0] ? ps->ylabel : yl);
    if (ps->kind == RR_PANEL_SWEEP_MAP) {
        const int cx = rr_table_find(t0, ps->col_x), cy = rr_table_find(t0, ps->col_y[0]),
                  cz = rr_table_find(t0, ps->col_map), cr = rr_table_find(t0, "min_rcf"),
                  cs = rr_table_find(t0, "status");
        double *gx = scratch + *used;
        int nx = distinct(t0, cx, gx);
        double *gy = gx + nx;
        int ny = distinct(t0, cy, gy);
        double *z = gy + ny, *mx = z + (size_t)nx * (size_t)ny, *my = mx + t0->nrows;
        *used += (size_t)nx + (size_t)ny + (size_t)nx * (size_t)ny + 2 * (size_t)t0->nrows;
        if (nx < 2 || ny < 2) {
            rr_diag_set(d, s->path, ps->line, "panels.map", "x and y columns with 2 values or more",
                        nx < 2 ? ps->col_x : ps->col_y[0], "run %s", run0->id);
            return RR_EINVAL;
        }
        /* each cell: the worst case (lowest min RCF) with those x and y */
        double *best = malloc((size_t)nx * (size_t)ny * sizeof *best);
        int *who = malloc((size_t)nx * (size_t)ny * sizeof *who);
        if (!best || !who) {
            free(best);
            free(who);
            return RR_ENOMEM;
        }
        int nm = 0;
        const int csp = rr_table_find(t0, "t_spinout_s");
        for (int k = 0; k < nx * ny; k++) {
            z[k] = best[k] = NAN;
            who[k] = -1;
        }
        for (int r = 0; r < t0->nrows; r++) {
            double x = rr_table_num(t0, r, cx), y = rr_table_num(t0, r, cy);
            int i = 0, j = 0;
            while (i < nx && gx[i] != x)
                i++;
            while (j < ny && gy[j] != y)
                j++;
            if (i == nx || j == ny)
                continue;
            double rc = cr >= 0 ? rr_table_num(t0, r, cr) : NAN;
            if (isnan(rc))
                rc = INFINITY;
            if (isnan(best[j * nx + i]) || rc < best[j * nx + i]) {
                best[j * nx + i] = rc;
                z[j * nx + i] = rr_table_num(t0, r, cz);
                who[j * nx + i] = r;
            }
        }
        /* the cells whose case (the worst of the cell) spun out */
        for (int k = 0; k < nx * ny; k++) {
            int r = who[k];
            if (r >= 0 && (!strcmp(rr_table_text(t0, r, cs), "spun_out") ||
                           (csp >= 0 && isfinite(rr_table_num(t0, r, csp))))) {
                mx[nm] = gx[k % nx];
                my[nm++] = gy[k / nx];
            }
        }
        free(best);
        free(who);
        char zl[256];
        double fzv = col_label(ps->col_map, angles, zl, sizeof zl);
        for (int i = 0; i < nx; i++)
            gx[i] *= fx;
        for (int j = 0; j < ny; j++)
            gy[j] *= fy;
        for (int k = 0; k < nx * ny; k++)
            z[k] *= fzv;
        for (int k = 0; k < nm; k++) {
            mx[k] *= fx;
            my[k] *= fy;
        }
        memset(fz, 0, sizeof *fz);
        fz->x = gx;
        fz->y = gy;
        fz->z = z;
        fz->nx = nx;
        fz->ny = ny;
        fz->zmin = fz->zmax = NAN;
        const int rcf = strstr(ps->col_map, "rcf") != NULL;
        fz->level = rcf ? 0 : NAN;
        fz->diverging = rcf;
        if (rcf)
            snprintf(fz->level_label, sizeof fz->level_label, "RCF = 0");
        snprintf(fz->zlabel, sizeof fz->zlabel, "%.120s", zl);
        p->field = fz;
        p->grid = 0;
        if (isnan(p->xmin))
            p->xmin = gx[0];
        if (isnan(p->xmax))
            p->xmax = gx[nx - 1];
        if (isnan(p->ymin))
            p->ymin = gy[0];
        if (isnan(p->ymax))
            p->ymax = gy[ny - 1];
        if (nm > 0) {
            rr_plot_panel_add(p, mx, my, nm, "spun out");
            rr_plot_series *se = &p->series[p->n_series - 1];
            se->markers = 2;
            se->marker_shape = 5;
            se->color = 0;
            se->width_pt = 1.4;
        }
        return RR_OK;
    }
    /* lines: per run and y column, one line per value of by (or one), points sorted by x, the
     * worst case where several cases share an x */
    for (int ri = 0; ri < ps->n_runs; ri++) {
        const rr_plot_run *run = &s->run[ps->run[ri]];
        const rr_table *t = &run->table;
        const int cx = rr_table_find(t, ps->col_x),
                  cb = ps->col_by[0] ? rr_table_find(t, ps->col_by) : -1,
                  cr = rr_table_find(t, "min_rcf");
        double byv[MAX_GROUPS + 1];
        int nb = cb >= 0 ? distinct(t, cb, NULL) : 1;
        if (nb > MAX_GROUPS || nb < 1) {
            rr_diag_set(d, s->path, ps->line, "panels.by", "a column with 1 to 7 numeric values",
                        ps->col_by, "run %s", run->id);
            return RR_EINVAL;
        }
        if (cb >= 0)
            distinct(t, cb, byv);
        row_key *rk = malloc(((size_t)t->nrows + 1) * sizeof *rk);
        if (!rk)
            return RR_ENOMEM;
        for (int yi = 0; yi < ps->n_y; yi++) {
            const int cy = rr_table_find(t, ps->col_y[yi]);
            char u[256];
            double fyy = col_label(ps->col_y[yi], angles, u, sizeof u);
            for (int g = 0; g < nb; g++) {
                int m = 0;
                for (int r = 0; r < t->nrows; r++) {
                    if (cb >= 0 && rr_table_num(t, r, cb) != byv[g])
                        continue;
                    double x = rr_table_num(t, r, cx), rc = cr >= 0 ? rr_table_num(t, r, cr) : NAN;
                    if (!isfinite(x))
                        continue;
                    rk[m++] = (row_key){x, isnan(rc) ? INFINITY : rc, r};
                }
                qsort(rk, (size_t)m, sizeof *rk, cmp_row);
                double *xs = scratch + *used, *ys = xs + m;
                int n = 0;
                for (int k = 0; k < m; k++) {
                    if (n > 0 && rk[k].x * fx == xs[n - 1])
                        continue; /* the same x: the worst case came first */
                    xs[n] = rk[k].x * fx;
                    ys[n++] = rr_table_num(t, rk[k].row, cy) * fyy;
                }
                memmove(ys - (m - n), ys, (size_t)n * sizeof *ys); /* keep x then y packed */
                ys -= m - n;
                *used += 2 * (size_t)n;
                char lab[128], num[40] = "";
                if (cb >= 0) {
                    char bl[128], bu[32];
                    col_label_parts(ps->col_by, angles, bl, sizeof bl, bu, sizeof bu);
                    rr_format_double(num, sizeof num, byv[g]);
                    snprintf(lab, sizeof lab, "%.30s%s%.30s%s%.30s = %.20s%s%.10s",
                             ps->n_runs > 1 ? run->label : "", ps->n_runs > 1 ? ", " : "",
                             ps->n_y > 1 ? u : "", ps->n_y > 1 ? ", " : "", bl, num,
                             bu[0] ? " " : "", bu);
                } else {
                    snprintf(lab, sizeof lab, "%.60s%s%.60s", run->label, ps->n_y > 1 ? ", " : "",
                             ps->n_y > 1 ? u : "");
                }
                if (rr_plot_panel_add(p, xs, ys, n, lab) != RR_OK) {
                    free(rk);
                    rr_diag_set(d, s->path, ps->line, "panels", "at most 8 series per panel", NULL,
                                NULL);
                    return RR_ERANGE;
                }
                p->series[p->n_series - 1].markers = 1;
            }
        }
        free(rk);
    }
    return RR_OK;
}
