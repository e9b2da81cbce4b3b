/* cycles.c - per-cycle statistics of a sine run (rr_rules.h), the one definition the simulator
 * (sim_metrics.c, every integration step) and the figures (plot_runs.c, trajectory rows) feed.
 * Validated by tests/test_traj.c (analytic sine: lag p / w) and tests/test_plot.c (the
 * simulator's statistics against the same ones recomputed from its trajectory). */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_rules.h"

int rr_cycles_init(rr_cycle_acc *a, rr_cycle_stats *c, int n, double t_start, double period,
                   int direction) {
    if (n > RR_MAX_CYCLES)
        n = RR_MAX_CYCLES;
    if (n < 0 || !(period > 0))
        n = 0;
    a->t_start = t_start;
    a->period = period;
    a->dir = direction >= 0 ? 1.0 : -1.0;
    a->n = n;
    a->last_t = a->last_ay = NAN;
    for (int k = 0; k < n; k++) {
        memset(&c[k], 0, sizeof c[k]);
        c[k].index = k + 1;
        c[k].t0 = t_start + k * period;
        c[k].t1 = t_start + (k + 1) * period;
        c[k].min_rcf = INFINITY;
        c[k].max_abs_ay = c[k].max_cg_rise = c[k].max_abs_phi = c[k].max_abs_phidd = -INFINITY;
        c[k].lag_s = NAN;
    }
    return n;
}

/* the cycle holding time t (boundaries to the earlier cycle), -1 if none */
static int cycle_of(const rr_cycle_acc *a, const rr_cycle_stats *c, double t) {
    if (!(t > a->t_start))
        return -1;
    int k = (int)floor((t - a->t_start) / a->period);
    if (k < 0 || k > a->n)
        return -1;
    if (k == a->n || (k > 0 && t - c[k].t0 < 1e-12))
        k--;
    return k;
}

void rr_cycles_feed(rr_cycle_acc *a, rr_cycle_stats *c, double t, double rcf, double ay,
                    double cg_rise, double phi, double phidd) {
    if (a->n <= 0)
        return;
    int k = cycle_of(a, c, t);
    if (k >= 0) {
        rr_cycle_stats *s = &c[k];
        s->min_rcf = rr_run_min(s->min_rcf, rcf); /* (a NaN value leaves each as it was) */
        s->max_abs_ay = rr_run_max(s->max_abs_ay, fabs(ay));
        s->max_cg_rise = rr_run_max(s->max_cg_rise, cg_rise);
        s->max_abs_phi = rr_run_max(s->max_abs_phi, fabs(phi));
        s->max_abs_phidd = rr_run_max(s->max_abs_phidd, fabs(phidd));
    }
    /* lag: ay's first return through zero (against the steer's first direction) at or after
     * each cycle's mid-point, where the steer itself returns through zero */
    double y = a->dir * ay;
    if (!isnan(a->last_t) && !isnan(a->last_ay) && !isnan(y) && a->last_ay > 0.0 && y <= 0.0) {
        double tc = a->last_t + (t - a->last_t) * a->last_ay / (a->last_ay - y);
        double half = 0.5 * a->period;
        int j = (int)floor((tc - a->t_start - half) / a->period);
        if (j >= 0 && j < a->n && isnan(c[j].lag_s) && tc >= c[j].t0 + half)
            c[j].lag_s = tc - (c[j].t0 + half);
    }
    a->last_t = t;
    a->last_ay = y;
}

void rr_cycles_finish(const rr_cycle_acc *a, rr_cycle_stats *c, double t_spinout) {
    for (int k = 0; k < a->n; k++) {
        rr_cycle_stats *s = &c[k];
        if (!isfinite(s->min_rcf))
            s->min_rcf = NAN;
        if (!isfinite(s->max_abs_ay))
            s->max_abs_ay = NAN;
        if (!isfinite(s->max_cg_rise))
            s->max_cg_rise = NAN;
        if (!isfinite(s->max_abs_phi))
            s->max_abs_phi = NAN;
        if (!isfinite(s->max_abs_phidd))
            s->max_abs_phidd = NAN;
        s->after_spinout = !isnan(t_spinout) && s->t1 > t_spinout;
    }
}
