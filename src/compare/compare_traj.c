/* compare_traj.c - two trajectories, channel by channel: max |A - B|, where it happens, and
 * whether it stays within abs + rel * peak|B| (the per-channel tolerance).
 *
 * Same time grid (same rows, same t within t_tol): row against row. Otherwise B is sampled at
 * A's times with rr_traj_sample (linear, flags held) over the common span; the result says so.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_parse.h"

void rr_traj_compare_opts_default(rr_traj_compare_opts *o) {
    memset(o, 0, sizeof *o);
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        o->tol[c].abs = 1e-9;
        o->tol[c].rel = 1e-6;
    }
    o->t_tol = 1e-9;
}

int rr_traj_tol_parse(rr_traj_compare_opts *o, const char *spec, rr_diag *d) {
    char name[128];
    const char *eq = spec ? strchr(spec, '=') : NULL;
    if (!eq || eq == spec || (size_t)(eq - spec) >= sizeof name) {
        rr_diag_set(d, "--tol", 0, NULL, "CHANNEL=ABS[:REL]", spec ? spec : "", NULL);
        return RR_EINVAL;
    }
    memcpy(name, spec, (size_t)(eq - spec));
    name[eq - spec] = '\0';
    /* ABS and REL each the whole of its piece, finite and >= 0 (rr_parse) */
    char abs_s[64] = "";
    const char *colon = strchr(eq + 1, ':');
    size_t al = colon ? (size_t)(colon - (eq + 1)) : strlen(eq + 1);
    double ab = -1, rel = -1;
    if (al < sizeof abs_s) {
        memcpy(abs_s, eq + 1, al);
        abs_s[al] = '\0';
    }
    if (al >= sizeof abs_s || rr_parse_double(abs_s, 0, DBL_MAX, &ab) != RR_OK) {
        rr_diag_set(d, "--tol", 0, name, "a tolerance >= 0 (a finite number)", eq + 1, NULL);
        return RR_EINVAL;
    }
    if (colon && rr_parse_double(colon + 1, 0, DBL_MAX, &rel) != RR_OK) {
        rr_diag_set(d, "--tol", 0, name, "a relative tolerance >= 0 (a finite number)", colon + 1,
                    NULL);
        return RR_EINVAL;
    }
    int lo = 0, hi = RR_TRAJ_NCH;
    if (strcmp(name, "*") != 0) {
        int ch = rr_channel_find(name);
        if (ch < 0) {
            rr_diag_set(d, "--tol", 0, name,
                        "* or a trajectory channel, one of:" RR_TRAJ_CHANNEL_LIST, name, NULL);
            return RR_EINVAL;
        }
        lo = ch;
        hi = ch + 1;
    }
    for (int c = lo; c < hi; c++) {
        o->tol[c].abs = ab;
        if (rel >= 0)
            o->tol[c].rel = rel;
    }
    return RR_OK;
}

static int same_grid(const rr_traj *a, int na, const rr_traj *b, int nb, double t_tol) {
    if (na != nb)
        return 0;
    for (int i = 0; i < na; i++)
        if (!(fabs(a->col[RR_CH_t][i] - b->col[RR_CH_t][i]) <= t_tol))
            return 0;
    return 1;
}

int rr_traj_compare(const rr_traj *a, const rr_traj *b, const rr_traj_compare_opts *o,
                    rr_traj_diff *out, rr_diag *d) {
    RR_ASSERT(a && b && o && out);
    memset(out, 0, sizeof *out);
    out->worst = -1;
    if (a->nrows < 1 || b->nrows < 1 || !a->present[RR_CH_t] || !b->present[RR_CH_t]) {
        rr_diag_set(d, NULL, 0, "t", "trajectories with a time channel and a row",
                    a->nrows < 1 || !a->present[RR_CH_t] ? "A without" : "B without", NULL);
        return RR_EINVAL;
    }
    const double *ta = a->col[RR_CH_t], *tb = b->col[RR_CH_t];
    const int na = rr_traj_model_rows(a), nb = rr_traj_model_rows(b);
    out->rows_a = a->nrows;
    out->rows_b = b->nrows;
    out->model_rows_a = na;
    out->model_rows_b = nb;
    out->t_cont_a = na < a->nrows ? ta[na] : NAN;
    out->t_cont_b = nb < b->nrows ? tb[nb] : NAN;
    if (na < 1 || nb < 1) {
        rr_diag_set(d, NULL, 0, "phase", "rows of the model before the roll-plane continuation",
                    na < 1 ? "A without" : "B without", NULL);
        memset(out, 0, sizeof *out);
        out->worst = -1;
        return RR_EINVAL;
    }
    out->t_end_a = ta[na - 1];
    out->t_end_b = tb[nb - 1];
    out->t0 = ta[0] > tb[0] ? ta[0] : tb[0];
    out->t1 = out->t_end_a < out->t_end_b ? out->t_end_a : out->t_end_b;
    out->span_differs =
        !(fabs(out->t_end_a - out->t_end_b) <= o->t_tol) || !(fabs(ta[0] - tb[0]) <= o->t_tol);
    int grid = same_grid(a, na, b, nb, o->t_tol);
    out->resampled = !grid;

    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        rr_traj_channel_diff *cd = &out->ch[c];
        if (c == RR_CH_t || o->skip[c])
            continue;
        int pa = a->present[c] && a->col[c], pb = b->present[c] && b->col[c];
        if (pa && pb)
            cd->state = 1;
        else if (pa || pb) {
            cd->state = pa ? 2 : 3;
            cd->over = 1;
            out->n_over++;
            continue;
        } else
            continue;
        out->n_compared++;
        for (int i = 0; i < nb; i++)
            if (fabs(b->col[c][i]) > cd->peak_b)
                cd->peak_b = fabs(b->col[c][i]);
    }

    double *row = NULL;
    if (!grid) {
        row = malloc(sizeof(double) * RR_TRAJ_NCH);
        if (!row) {
            memset(out, 0, sizeof *out);
            return RR_ENOMEM;
        }
    }
    for (int i = 0; i < na; i++) {
        double t = ta[i];
        int j = i;
        if (!grid) {
            if (t < out->t0 - o->t_tol || t > out->t1 + o->t_tol)
                continue;
            rr_traj_sample(b, t, row);
        }
        for (int c = 0; c < RR_TRAJ_NCH; c++) {
            rr_traj_channel_diff *cd = &out->ch[c];
            if (cd->state != 1)
                continue;
            double va = a->col[c][i], vb = grid ? b->col[c][j] : row[c];
            if (isnan(va) || isnan(vb)) {
                if (isnan(va) != isnan(vb))
                    cd->n_nan++;
                continue;
            }
            double e = fabs(va - vb);
            if (e > cd->max_abs) {
                cd->max_abs = e;
                cd->t_max = t;
            }
        }
    }
    free(row);

    double worst_ratio = -1;
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        rr_traj_channel_diff *cd = &out->ch[c];
        if (cd->state != 1)
            continue;
        cd->limit = o->tol[c].abs + o->tol[c].rel * cd->peak_b;
        cd->max_rel = cd->peak_b > 0 ? cd->max_abs / cd->peak_b : (cd->max_abs > 0 ? INFINITY : 0);
        cd->over = cd->max_abs > cd->limit || cd->n_nan > 0;
        if (cd->over)
            out->n_over++;
        double ratio = cd->n_nan > 0   ? INFINITY
                       : cd->limit > 0 ? cd->max_abs / cd->limit
                                       : (cd->max_abs > 0 ? INFINITY : 0);
        if (ratio > worst_ratio && (cd->max_abs > 0 || cd->n_nan > 0)) {
            worst_ratio = ratio;
            out->worst = c;
        }
    }
    out->differs = out->n_over > 0 || out->span_differs;
    return RR_OK;
}
