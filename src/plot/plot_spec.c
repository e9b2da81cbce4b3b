/* plot_spec.c - figure-set YAML (libfyaml): runs, figures, panels and the paper's claims.
 *
 * Errors follow the scene loader: "file:line: key: expected X, got Y", RR_EPARSE, unknown keys
 * are errors. Run paths are relative to the working directory (where "rollreplay run" writes
 * out/<scene>), not to the spec file. Nothing is read from the runs here (plot_runs.c does it).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "plot_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_plot.h"

typedef struct ctx {
    const char *file;
    rr_diag *d;
} ctx;

/* 1-based line of a node: a scalar's own token; a mapping's first key; a list's first item
 * (libfyaml 0.7 has no start mark for collections) */
static int line_of(struct fy_node *n) {
    if (!n)
        return 0;
    if (fy_node_get_type(n) == FYNT_SCALAR) {
        struct fy_token *t = fy_node_get_scalar_token(n);
        const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
        return m ? m->line + 1 : 0;
    }
    void *it = NULL;
    if (fy_node_get_type(n) == FYNT_MAPPING) {
        struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
        return p ? line_of(fy_node_pair_key(p)) : 0;
    }
    return line_of(fy_node_sequence_iterate(n, &it));
}

static const char *type_name(struct fy_node *n) {
    switch (fy_node_get_type(n)) {
    case FYNT_SCALAR:
        return "a scalar";
    case FYNT_SEQUENCE:
        return "a list";
    case FYNT_MAPPING:
        return "a mapping";
    }
    return "?";
}

static int fail(ctx *c, struct fy_node *n, const char *key, const char *expected,
                const char *found) {
    rr_diag_set(c->d, c->file, line_of(n), key, expected, found, NULL);
    return RR_EPARSE;
}

static int get_str(ctx *c, struct fy_node *n, const char *key, char *out, size_t len) {
    if (fy_node_get_type(n) != FYNT_SCALAR)
        return fail(c, n, key, "a string", type_name(n));
    const char *s = fy_node_get_scalar0(n);
    if (!s)
        return fail(c, n, key, "a string", "nothing");
    if (strlen(s) >= len) {
        char exp[64];
        snprintf(exp, sizeof exp, "a string of at most %zu characters", len - 1);
        return fail(c, n, key, exp, "a longer one");
    }
    snprintf(out, len, "%s", s);
    return RR_OK;
}

static int get_num(ctx *c, struct fy_node *n, const char *key, double lo, double hi, double *out) {
    if (fy_node_get_type(n) != FYNT_SCALAR)
        return fail(c, n, key, "a number", type_name(n));
    const char *s = fy_node_get_scalar0(n);
    double v; /* the whole scalar, finite (rr_parse) */
    if (!s || rr_parse_double(s, -DBL_MAX, DBL_MAX, &v) != RR_OK)
        return fail(c, n, key, "a number", s ? s : "nothing");
    if (v < lo || v > hi) {
        char exp[96];
        snprintf(exp, sizeof exp, "a number in [%g, %g]", lo, hi);
        return fail(c, n, key, exp, s);
    }
    *out = v;
    return RR_OK;
}

static int get_bool(ctx *c, struct fy_node *n, const char *key, int *out) {
    const char *s = fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar0(n) : NULL;
    if (s && (!strcmp(s, "true") || !strcmp(s, "yes") || !strcmp(s, "on")))
        *out = 1;
    else if (s && (!strcmp(s, "false") || !strcmp(s, "no") || !strcmp(s, "off")))
        *out = 0;
    else
        return fail(c, n, key, "true or false", s ? s : type_name(n));
    return RR_OK;
}

/* a list of exactly two numbers */
static int get_pair(ctx *c, struct fy_node *n, const char *key, double lo, double hi,
                    double out[2]) {
    if (fy_node_get_type(n) != FYNT_SEQUENCE || fy_node_sequence_item_count(n) != 2)
        return fail(c, n, key, "a list of two numbers [a, b]", type_name(n));
    for (int i = 0; i < 2; i++) {
        int rc = get_num(c, fy_node_sequence_get_by_index(n, i), key, lo, hi, &out[i]);
        if (rc)
            return rc;
    }
    return RR_OK;
}

/* channel by name, with the list of names in the error */
static int get_channel(ctx *c, struct fy_node *n, const char *key, int *out) {
    char name[64];
    int rc = get_str(c, n, key, name, sizeof name);
    if (rc)
        return rc;
    int ch = rr_channel_find(name);
    if (ch < 0)
        return fail(c, n, key, "a trajectory channel, one of:" RR_TRAJ_CHANNEL_LIST, name);
    *out = ch;
    return RR_OK;
}

static const char *const stat_names[RR_CYC_N] = {"min_rcf",     "max_abs_ay",    "max_cg_rise",
                                                 "max_abs_phi", "max_abs_phidd", "lag"};

int rr_plot_stat_parse(const char *s) {
    for (int k = 0; k < RR_CYC_N; k++)
        if (!strcmp(s, stat_names[k]))
            return k;
    return -1;
}

const char *rr_plot_stat_name(int k) { return (k >= 0 && k < RR_CYC_N) ? stat_names[k] : "?"; }

static int get_stat(ctx *c, struct fy_node *n, const char *key, rr_plot_cycle_stat *out) {
    char name[64];
    int rc = get_str(c, n, key, name, sizeof name);
    if (rc)
        return rc;
    int k = rr_plot_stat_parse(name);
    if (k < 0)
        return fail(c, n, key,
                    "a cycle statistic (min_rcf, max_abs_ay, max_cg_rise, max_abs_phi, "
                    "max_abs_phidd, lag)",
                    name);
    *out = (rr_plot_cycle_stat)k;
    return RR_OK;
}

static int find_run(const rr_plot_set *s, const char *id) {
    for (int i = 0; i < s->n_runs; i++)
        if (!strcmp(s->run[i].id, id))
            return i;
    return -1;
}

/* a list of run ids defined in runs: */
static int get_runs(ctx *c, const rr_plot_set *s, struct fy_node *n, const char *key, int *idx,
                    int *count) {
    if (fy_node_get_type(n) != FYNT_SEQUENCE)
        return fail(c, n, key, "a list of run names", type_name(n));
    int k = fy_node_sequence_item_count(n);
    if (k < 1 || k > RR_PLOT_MAX_SERIES)
        return fail(c, n, key, "1 to 8 run names", k < 1 ? "an empty list" : "more");
    for (int i = 0; i < k; i++) {
        struct fy_node *it = fy_node_sequence_get_by_index(n, i);
        char id[64];
        int rc = get_str(c, it, key, id, sizeof id);
        if (rc)
            return rc;
        int r = find_run(s, id);
        if (r < 0) {
            rr_diag_set(c->d, c->file, line_of(it), key, "a run defined under runs:", id,
                        "run not found");
            return RR_EPARSE;
        }
        idx[i] = r;
    }
    *count = k;
    return RR_OK;
}

#define FOR_PAIRS(map, pair, iter)                                                                 \
    for (void *iter = NULL; (pair = fy_node_mapping_iterate(map, &iter)) != NULL;)

static int key_of(ctx *c, struct fy_node_pair *pr, char *out, size_t n) {
    struct fy_node *k = fy_node_pair_key(pr);
    if (!k || fy_node_get_type(k) != FYNT_SCALAR)
        return fail(c, k, "key", "a scalar key", k ? type_name(k) : "nothing");
    return get_str(c, k, "key", out, n);
}

static int unknown(ctx *c, struct fy_node_pair *pr, const char *key, const char *allowed) {
    return fail(c, fy_node_pair_key(pr), key, allowed, "an unknown key");
}

/* ---------------------------------------------------------------- sections */
static int parse_runs(ctx *c, rr_plot_set *s, struct fy_node *map) {
    if (fy_node_get_type(map) != FYNT_MAPPING)
        return fail(c, map, "runs", "a mapping of run name -> path or {path, label}",
                    type_name(map));
    struct fy_node_pair *pr;
    FOR_PAIRS(map, pr, it) {
        char id[64], path[512] = "", label[128] = "";
        int rc = key_of(c, pr, id, sizeof id);
        if (rc)
            return rc;
        struct fy_node *v = fy_node_pair_value(pr);
        if (!v)
            return fail(c, fy_node_pair_key(pr), id, "a path or {path, label}", "nothing");
        if (fy_node_get_type(v) == FYNT_SCALAR) {
            if ((rc = get_str(c, v, id, path, sizeof path)))
                return rc;
        } else if (fy_node_get_type(v) == FYNT_MAPPING) {
            struct fy_node_pair *q;
            FOR_PAIRS(v, q, it2) {
                char k[64];
                if ((rc = key_of(c, q, k, sizeof k)))
                    return rc;
                struct fy_node *w = fy_node_pair_value(q);
                char full[160];
                snprintf(full, sizeof full, "runs.%s.%s", id, k);
                if (!strcmp(k, "path"))
                    rc = get_str(c, w, full, path, sizeof path);
                else if (!strcmp(k, "label"))
                    rc = get_str(c, w, full, label, sizeof label);
                else
                    rc = unknown(c, q, full, "path or label");
                if (rc)
                    return rc;
            }
        } else {
            return fail(c, v, id, "a path or {path, label}", type_name(v));
        }
        if (!path[0])
            return fail(c, v, id, "a path (run directory, trajectory CSV or scene YAML)", "none");
        if (find_run(s, id) >= 0)
            return fail(c, fy_node_pair_key(pr), id, "a run name used once", "a duplicate");
        rc = rr_plot_set_add_run(s, id, path, label[0] ? label : id, c->d);
        if (rc)
            return rc;
        s->run[s->n_runs - 1].line = line_of(fy_node_pair_key(pr));
    }
    return RR_OK;
}

static int parse_panel(ctx *c, const rr_plot_set *s, struct fy_node *map, rr_plot_panel_spec *p) {
    memset(p, 0, sizeof *p);
    p->kind = RR_PANEL_TIME;
    p->x_ch = RR_CH_t;
    p->ylim[0] = p->ylim[1] = p->xlim[0] = p->xlim[1] = NAN;
    p->weight = 1;
    p->line = line_of(map);
    if (fy_node_get_type(map) != FYNT_MAPPING)
        return fail(c, map, "panels", "a mapping {y: ..., runs: [...]}", type_name(map));
    int have_y = 0, have_cycles = 0, have_runs = 0, have_x = 0, have_map = 0, have_by = 0, rc;
    /* a panel of sweep runs names results.csv columns, not channels: look at its runs first */
    int sweep = 0;
    {
        struct fy_node *rn = fy_node_mapping_lookup_by_string(map, "runs", (size_t)-1);
        if (rn && fy_node_get_type(rn) == FYNT_SEQUENCE) {
            int k = fy_node_sequence_item_count(rn);
            sweep = k > 0;
            for (int i = 0; i < k; i++) {
                struct fy_node *it = fy_node_sequence_get_by_index(rn, i);
                const char *id =
                    it && fy_node_get_type(it) == FYNT_SCALAR ? fy_node_get_scalar0(it) : NULL;
                int r = id ? find_run(s, id) : -1;
                sweep = sweep && r >= 0 && s->run[r].is_sweep;
            }
        }
    }
    struct fy_node_pair *pr;
    FOR_PAIRS(map, pr, it) {
        char k[64];
        if ((rc = key_of(c, pr, k, sizeof k)))
            return rc;
        struct fy_node *v = fy_node_pair_value(pr);
        char full[96];
        snprintf(full, sizeof full, "panels.%s", k);
        if (!v)
            return fail(c, fy_node_pair_key(pr), full, "a value", "nothing");
        if (sweep &&
            (!strcmp(k, "y") || !strcmp(k, "x") || !strcmp(k, "by") || !strcmp(k, "map"))) {
            /* results.csv columns, checked against the table when it is read */
            if (!strcmp(k, "y") && fy_node_get_type(v) == FYNT_SEQUENCE) {
                int m = fy_node_sequence_item_count(v);
                if (m < 1 || m > RR_PLOT_MAX_YCH)
                    return fail(c, v, full, "1 to 4 columns", "another count");
                for (int i = 0; i < m && !rc; i++)
                    rc = get_str(c, fy_node_sequence_get_by_index(v, i), full, p->col_y[i],
                                 sizeof p->col_y[i]);
                p->n_y = m;
            } else {
                char *dst = !strcmp(k, "y")    ? p->col_y[0]
                            : !strcmp(k, "x")  ? p->col_x
                            : !strcmp(k, "by") ? p->col_by
                                               : p->col_map;
                rc = get_str(c, v, full, dst, sizeof p->col_x);
                if (!strcmp(k, "y"))
                    p->n_y = 1;
            }
            have_y |= !strcmp(k, "y");
            have_x |= !strcmp(k, "x");
            have_by |= !strcmp(k, "by");
            have_map |= !strcmp(k, "map");
        } else if (!strcmp(k, "y")) {
            have_y = 1;
            if (fy_node_get_type(v) == FYNT_SEQUENCE) {
                int m = fy_node_sequence_item_count(v);
                if (m < 1 || m > RR_PLOT_MAX_YCH)
                    return fail(c, v, full, "1 to 4 channels", "another count");
                for (int i = 0; i < m && !rc; i++)
                    rc = get_channel(c, fy_node_sequence_get_by_index(v, i), full, &p->y_ch[i]);
                p->n_y = m;
            } else {
                rc = get_channel(c, v, full, &p->y_ch[0]);
                p->n_y = 1;
            }
        } else if (!strcmp(k, "x")) {
            have_x = 1;
            rc = get_channel(c, v, full, &p->x_ch);
        } else if (!strcmp(k, "cycles")) {
            have_cycles = 1;
            rc = get_stat(c, v, full, &p->stat);
        } else if (!strcmp(k, "runs")) {
            have_runs = 1;
            rc = get_runs(c, s, v, full, p->run, &p->n_runs);
        } else if (!strcmp(k, "ylabel")) {
            rc = get_str(c, v, full, p->ylabel, sizeof p->ylabel);
        } else if (!strcmp(k, "unit")) {
            rc = get_str(c, v, full, p->unit, sizeof p->unit);
        } else if (!strcmp(k, "ylim")) {
            rc = get_pair(c, v, full, -1e12, 1e12, p->ylim);
            if (!rc && !(p->ylim[1] > p->ylim[0]))
                rc = fail(c, v, full, "[low, high] with low < high", "low >= high");
        } else if (!strcmp(k, "xlim")) {
            rc = get_pair(c, v, full, -1e12, 1e12, p->xlim);
            if (!rc && !(p->xlim[1] > p->xlim[0]))
                rc = fail(c, v, full, "[low, high] with low < high", "low >= high");
        } else if (!strcmp(k, "weight")) {
            rc = get_num(c, v, full, 0.1, 10, &p->weight);
        } else {
            rc = unknown(c, pr, full,
                         sweep ? "y, x, by, map, runs, ylabel, ylim, xlim or weight (a sweep "
                                 "panel)"
                               : "y, x, cycles, runs, ylabel, unit, ylim, xlim or weight");
        }
        if (rc)
            return rc;
    }
    if (sweep) {
        /* {x: COLUMN, y: COLUMN(S), by: COLUMN} or {map: COLUMN, x: COLUMN, y: COLUMN} */
        if (!have_x || !have_y)
            return fail(c, map, have_x ? "panels.y" : "panels.x",
                        "results.csv columns x and y (a sweep panel)", "none");
        if (have_map && (have_by || p->n_y != 1))
            return fail(c, map, "panels.map", "map with one x and one y column, no by",
                        have_by ? "by" : "several y");
        p->kind = have_map ? RR_PANEL_SWEEP_MAP : RR_PANEL_SWEEP;
        return RR_OK;
    }
    if (have_by || have_map)
        return fail(c, map, have_by ? "panels.by" : "panels.map",
                    "by and map only in panels of sweep runs (runs that are sweep directories)",
                    "a run that is not a sweep");
    if (have_y == have_cycles)
        return fail(c, map, "panels", "exactly one of y (channels) or cycles (a statistic)",
                    have_y ? "both" : "neither");
    if (!have_runs)
        return fail(c, map, "panels.runs", "a list of run names", "none");
    if (have_cycles)
        p->kind = RR_PANEL_CYCLES;
    else if (have_x && p->x_ch != RR_CH_t)
        p->kind = RR_PANEL_XY;
    if (p->kind == RR_PANEL_CYCLES && have_x)
        return fail(c, map, "panels.x", "no x for a cycles panel (x is the cycle number)", "x");
    return RR_OK;
}

static int parse_figure(ctx *c, rr_plot_set *s, struct fy_node *map, rr_plot_fig_spec *f) {
    memset(f, 0, sizeof *f);
    f->paper_error_pct = NAN;
    f->line = line_of(map);
    if (fy_node_get_type(map) != FYNT_MAPPING)
        return fail(c, map, "figures", "a mapping {name: ..., panels: [...]}", type_name(map));
    int rc;
    struct fy_node_pair *pr;
    struct fy_node *panels = NULL;
    FOR_PAIRS(map, pr, it) {
        char k[64];
        if ((rc = key_of(c, pr, k, sizeof k)))
            return rc;
        struct fy_node *v = fy_node_pair_value(pr);
        char full[96];
        snprintf(full, sizeof full, "figures.%s", k);
        if (!v)
            return fail(c, fy_node_pair_key(pr), full, "a value", "nothing");
        double num, pair[2];
        if (!strcmp(k, "name")) {
            rc = get_str(c, v, full, f->name, sizeof f->name);
            if (!rc && (strchr(f->name, '/') || !f->name[0] || f->name[0] == '.'))
                rc = fail(c, v, full, "a file stem without '/'", f->name);
        } else if (!strcmp(k, "title")) {
            rc = get_str(c, v, full, f->title, sizeof f->title);
        } else if (!strcmp(k, "caption")) {
            rc = get_str(c, v, full, f->caption, sizeof f->caption);
        } else if (!strcmp(k, "paper_figure")) {
            rc = get_num(c, v, full, 1, 999, &num);
            f->paper_figure = (int)num;
        } else if (!strcmp(k, "paper_error_pct")) {
            rc = get_num(c, v, full, -1e6, 1e6, &f->paper_error_pct);
        } else if (!strcmp(k, "compare")) {
            rc = get_bool(c, v, full, &f->compare);
        } else if (!strcmp(k, "size_in")) {
            rc = get_pair(c, v, full, 1, 40, pair);
            f->width_in = pair[0];
            f->height_in = pair[1];
        } else if (!strcmp(k, "panels")) {
            panels = v;
        } else {
            rc = unknown(c, pr, full,
                         "name, title, caption, paper_figure, paper_error_pct, compare, size_in "
                         "or panels");
        }
        if (rc)
            return rc;
    }
    if (!f->name[0])
        return fail(c, map, "figures.name", "a figure name (the output file stem)", "none");
    for (int i = 0; i < s->n_figs; i++)
        if (!strcmp(s->fig[i].name, f->name))
            return fail(c, map, "figures.name", "a name used once", f->name);
    if (!panels || fy_node_get_type(panels) != FYNT_SEQUENCE ||
        fy_node_sequence_item_count(panels) < 1 ||
        fy_node_sequence_item_count(panels) > RR_PLOT_MAX_PANELS)
        return fail(c, panels ? panels : map, "figures.panels", "a list of 1 to 4 panels",
                    panels ? type_name(panels) : "none");
    f->n_panels = fy_node_sequence_item_count(panels);
    for (int i = 0; i < f->n_panels; i++)
        if ((rc = parse_panel(c, s, fy_node_sequence_get_by_index(panels, i), &f->panel[i])))
            return rc;
    if (f->compare) {
        const rr_plot_panel_spec *p = &f->panel[0];
        if (p->kind == RR_PANEL_CYCLES || p->n_runs < 2)
            return fail(c, map, "figures.compare",
                        "a first panel with a channel and at least two runs", "another panel");
    }
    return RR_OK;
}

static int parse_claim(ctx *c, rr_plot_set *s, struct fy_node *map, rr_plot_claim *cl) {
    memset(cl, 0, sizeof *cl);
    cl->lo = cl->hi = NAN;
    cl->ch = -1;
    cl->line = line_of(map);
    if (fy_node_get_type(map) != FYNT_MAPPING)
        return fail(c, map, "claims", "a mapping {id, text, kind, ...}", type_name(map));
    int rc, have_kind = 0, have_stat = 0;
    struct fy_node_pair *pr;
    FOR_PAIRS(map, pr, it) {
        char k[64];
        if ((rc = key_of(c, pr, k, sizeof k)))
            return rc;
        struct fy_node *v = fy_node_pair_value(pr);
        char full[96], kind[32];
        snprintf(full, sizeof full, "claims.%s", k);
        if (!v)
            return fail(c, fy_node_pair_key(pr), full, "a value", "nothing");
        double num;
        if (!strcmp(k, "id")) {
            rc = get_str(c, v, full, cl->id, sizeof cl->id);
        } else if (!strcmp(k, "text")) {
            rc = get_str(c, v, full, cl->text, sizeof cl->text);
        } else if (!strcmp(k, "paper")) {
            rc = get_str(c, v, full, cl->paper, sizeof cl->paper);
        } else if (!strcmp(k, "figure")) {
            rc = get_str(c, v, full, cl->figure, sizeof cl->figure);
        } else if (!strcmp(k, "kind")) {
            have_kind = 1;
            rc = get_str(c, v, full, kind, sizeof kind);
            if (rc)
                return rc;
            if (!strcmp(kind, "peak_error"))
                cl->kind = RR_CLAIM_PEAK_ERROR;
            else if (!strcmp(kind, "min_diff"))
                cl->kind = RR_CLAIM_MIN_DIFF;
            else if (!strcmp(kind, "cycle_negative"))
                cl->kind = RR_CLAIM_CYCLE_NEGATIVE;
            else if (!strcmp(kind, "cycle_positive"))
                cl->kind = RR_CLAIM_CYCLE_POSITIVE;
            else
                rc = fail(c, v, full, "peak_error, min_diff, cycle_negative or cycle_positive",
                          kind);
        } else if (!strcmp(k, "runs")) {
            rc = get_runs(c, s, v, full, cl->run, &cl->n_runs);
        } else if (!strcmp(k, "channel")) {
            rc = get_channel(c, v, full, &cl->ch);
        } else if (!strcmp(k, "stat")) {
            have_stat = 1;
            rc = get_stat(c, v, full, &cl->stat);
        } else if (!strcmp(k, "min")) {
            rc = get_num(c, v, full, -1e12, 1e12, &cl->lo);
        } else if (!strcmp(k, "max")) {
            rc = get_num(c, v, full, -1e12, 1e12, &cl->hi);
        } else if (!strcmp(k, "cycle")) {
            rc = get_num(c, v, full, 1, RR_MAX_CYCLES, &num);
            cl->cycle = (int)num;
        } else {
            rc = unknown(c, pr, full,
                         "id, text, paper, figure, kind, runs, channel, stat, min, max or cycle");
        }
        if (rc)
            return rc;
    }
    if (!cl->id[0] || !cl->text[0] || !have_kind || cl->n_runs < 1)
        return fail(c, map, "claims", "id, text, kind and runs", "a claim lacking one");
    int need_ch = cl->kind == RR_CLAIM_PEAK_ERROR || cl->kind == RR_CLAIM_MIN_DIFF;
    if (need_ch && cl->ch < 0)
        return fail(c, map, "claims.channel", "a channel for this kind", "none");
    if (!need_ch && !have_stat)
        return fail(c, map, "claims.stat", "a cycle statistic for this kind", "none");
    if (need_ch && cl->n_runs < 2)
        return fail(c, map, "claims.runs", "at least two runs for this kind", "one");
    if (cl->kind == RR_CLAIM_CYCLE_NEGATIVE && cl->cycle < 1)
        return fail(c, map, "claims.cycle", "the paper's first negative cycle", "none");
    return RR_OK;
}

static int parse_root(ctx *c, rr_plot_set *s, struct fy_node *root) {
    if (!root || fy_node_get_type(root) != FYNT_MAPPING)
        return fail(c, root, "document",
                    "a mapping with runs: and figures:", root ? type_name(root) : "an empty file");
    int rc;
    struct fy_node *runs = NULL, *figs = NULL, *claims = NULL;
    struct fy_node_pair *pr;
    FOR_PAIRS(root, pr, it) {
        char k[64];
        if ((rc = key_of(c, pr, k, sizeof k)))
            return rc;
        struct fy_node *v = fy_node_pair_value(pr);
        if (!v)
            return fail(c, fy_node_pair_key(pr), k, "a value", "nothing");
        double pair[2], num;
        if (!strcmp(k, "title")) {
            rc = get_str(c, v, k, s->title, sizeof s->title);
        } else if (!strcmp(k, "notes")) {
            rc = get_str(c, v, k, s->notes, sizeof s->notes);
        } else if (!strcmp(k, "output")) {
            rc = get_str(c, v, k, s->output, sizeof s->output);
        } else if (!strcmp(k, "report")) {
            rc = get_str(c, v, k, s->report, sizeof s->report);
            if (!rc && strchr(s->report, '/'))
                rc = fail(c, v, k, "a file name without '/'", s->report);
        } else if (!strcmp(k, "formats")) {
            if (fy_node_get_type(v) != FYNT_SEQUENCE || fy_node_sequence_item_count(v) < 1)
                return fail(c, v, k, "a list of png, svg, pdf", type_name(v));
            s->formats = 0;
            for (int i = 0; i < fy_node_sequence_item_count(v); i++) {
                char f[16];
                struct fy_node *it2 = fy_node_sequence_get_by_index(v, i);
                if ((rc = get_str(c, it2, k, f, sizeof f)))
                    return rc;
                int fmt = rr_plot_format_parse(f);
                if (fmt < 0)
                    return fail(c, it2, k, "png, svg or pdf", f);
                s->formats |= 1u << fmt;
            }
        } else if (!strcmp(k, "size_in")) {
            rc = get_pair(c, v, k, 1, 40, pair);
            s->width_in = pair[0];
            s->height_in = pair[1];
        } else if (!strcmp(k, "dpi")) {
            rc = get_num(c, v, k, 10, 2400, &s->dpi);
        } else if (!strcmp(k, "font_pt")) {
            rc = get_num(c, v, k, 3, 72, &s->font_pt);
        } else if (!strcmp(k, "grid")) {
            rc = get_bool(c, v, k, &s->grid);
        } else if (!strcmp(k, "angles")) {
            char a[16];
            rc = get_str(c, v, k, a, sizeof a);
            if (!rc) {
                if (!strcmp(a, "deg"))
                    s->angles_deg = 1;
                else if (!strcmp(a, "rad"))
                    s->angles_deg = 0;
                else if (!strcmp(a, "scene"))
                    s->angles_deg = -1;
                else
                    rc = fail(c, v, k, "deg, rad or scene", a);
            }
        } else if (!strcmp(k, "font_family")) {
            rc = get_str(c, v, k, s->font_family, sizeof s->font_family);
        } else if (!strcmp(k, "legend")) {
            char a[32];
            rc = get_str(c, v, k, a, sizeof a);
            if (!rc && (s->legend_pos = rr_plot_legend_parse(a)) < 0)
                rc = fail(c, v, k, "best, outside, ne, nw, se, sw or none", a);
        } else if (!strcmp(k, "preset")) {
            char a[32];
            rc = get_str(c, v, k, a, sizeof a);
            if (!rc && rr_plot_set_preset(s, a) != RR_OK)
                rc = fail(c, v, k, "single (3.5 in) or double (7 in)", a);
        } else if (!strcmp(k, "titles")) {
            int on = 1;
            rc = get_bool(c, v, k, &on);
            s->no_title = !on;
        } else if (!strcmp(k, "captions")) {
            int on = 1;
            rc = get_bool(c, v, k, &on);
            s->no_caption = !on;
        } else if (!strcmp(k, "svg_text")) {
            rc = get_bool(c, v, k, &s->svg_text);
        } else if (!strcmp(k, "runs")) {
            runs = v;
        } else if (!strcmp(k, "figures")) {
            figs = v;
        } else if (!strcmp(k, "claims")) {
            claims = v;
        } else {
            (void)num;
            rc = unknown(c, pr, k,
                         "title, output, report, notes, formats, size_in, dpi, font_pt, "
                         "font_family, legend, preset, titles, captions, svg_text, grid, "
                         "angles, runs, figures or claims");
        }
        if (rc)
            return rc;
    }
    if (!runs)
        return fail(c, root, "runs", "a runs: mapping", "none");
    if ((rc = parse_runs(c, s, runs)))
        return rc;
    if (!figs || fy_node_get_type(figs) != FYNT_SEQUENCE)
        return fail(c, figs ? figs : root, "figures", "a list of figures",
                    figs ? type_name(figs) : "none");
    int nf = fy_node_sequence_item_count(figs);
    if (nf < 1 || nf > RR_PLOT_MAX_FIGS)
        return fail(c, figs, "figures", "1 to 48 figures", nf < 1 ? "none" : "more");
    for (int i = 0; i < nf; i++) {
        if ((rc = parse_figure(c, s, fy_node_sequence_get_by_index(figs, i), &s->fig[i])))
            return rc;
        s->n_figs = i + 1;
    }
    if (claims) {
        if (fy_node_get_type(claims) != FYNT_SEQUENCE ||
            fy_node_sequence_item_count(claims) > RR_PLOT_MAX_CLAIMS)
            return fail(c, claims, "claims", "a list of at most 24 claims", type_name(claims));
        for (int i = 0; i < fy_node_sequence_item_count(claims); i++) {
            if ((rc = parse_claim(c, s, fy_node_sequence_get_by_index(claims, i), &s->claim[i])))
                return rc;
            s->n_claims = i + 1;
        }
    }
    return RR_OK;
}

/* libfyaml's collected syntax errors -> rr_diag */
int rr_plot_set_load(const char *path, rr_plot_set *s, rr_diag *d) {
    ctx c = {path, d};
    rr_diag_clear(d);
    snprintf(s->path, sizeof s->path, "%s", path);
    FILE *probe = rr_fopen_regular(path, NULL, NULL); /* a FIFO never blocks */
    if (!probe) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot open the figure spec");
        return RR_ENOTFOUND;
    }
    fclose(probe);
    /* checked text only: libfyaml's directive scanner spins for ever on a '%' line with a byte
     * that is not UTF-8 (the two-byte file '%\xff' hung `figures` before) */
    char *text = NULL;
    size_t len = 0;
    int tst = rr_text_load(path, RR_TEXT_MAX_BYTES, &text, &len, d);
    if (tst != RR_OK)
        return tst;
    struct fy_document *doc = NULL;
    rr_yaml_error ye;
    int rc = rr_yaml_build(text, len, &doc, &ye);
    if (rc == RR_EPARSE) {
        rr_diag_set(d, path, ye.line, "yaml", "valid YAML", NULL, "%s",
                    ye.msg[0] ? ye.msg : "YAML syntax error");
    } else if (rc == RR_OK) {
        rc = parse_root(&c, s, fy_document_root(doc));
        fy_document_destroy(doc); /* before the text it points into */
    }
    free(text);
    return rc;
}
