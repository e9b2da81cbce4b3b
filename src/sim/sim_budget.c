/* sim_budget.c - what a run will write and hold, known before it starts (rr_sim_memory_estimate,
 * rr_sim.h): the same sample count rr_simulate reserves for the trajectory. */
#include <math.h>
#include <stdio.h>

#include "rollreplay/rr_sim.h"
#include "rollreplay/rr_traj.h"

double rr_sim_memory_estimate(const rr_sim_opts *o, long long *samples) {
    RR_ASSERT(o);
    double n = 0.0;
    if (o->output_dt > 0 && o->duration > 0)
        n = floor(o->duration / o->output_dt + 1e-9) + 1.0; /* rr_simulate's n_out */
    if (samples)
        *samples = n < 9e18 ? (long long)n : (long long)9e18;
    /* each channel a column of doubles (n_out + 1 reserved); the model, its cache and the
     * metrics are a few KiB */
    return (n + 1.0) * (double)RR_TRAJ_NCH * (double)sizeof(double) + 65536.0;
}

/* the largest |eigenvalue| of m x'' + c x' + k x = 0 */
static double mode_rate(double m, double c, double k) {
    double a = c / (2.0 * m), disc = a * a - k / m;
    return disc >= 0.0 ? a + sqrt(disc) : sqrt(k / m);
}

int rr_sim_check_step(const rr_model *m, const rr_sim_opts *o, rr_diag *d) {
    RR_ASSERT(m && o);
    if (m->opts.kind != RR_MODEL_9DOF || m->opts.frozen_unsprung || o->integrator != RR_INT_RK4)
        return RR_OK;
    const rr_vehicle *v = &m->veh;
    const double bound = 2.5;
    for (int i = 0; i < 4; i++) {
        double k = v->ks[i] * v->ks_scale + v->kt, c = v->cs[i] * v->cs_scale;
        double lam = mode_rate(v->mu[i], c, k);
        if (!(lam * o->dt <= bound)) {
            /* the lightest wheel this step follows: bisection on the mass (lam falls with m) */
            double lo = v->mu[i], hi = fmax(1.0, v->mu[i]);
            while (mode_rate(hi, c, k) * o->dt > bound && hi < 1e12)
                hi *= 2.0;
            for (int it = 0; it < 100; it++) {
                double mid = 0.5 * (lo + hi);
                if (mode_rate(mid, c, k) * o->dt > bound)
                    lo = mid;
                else
                    hi = mid;
            }
            char exp[256], found[64];
            snprintf(exp, sizeof exp,
                     "an unsprung mass of at least %.3g kg at dt_s = %g s (or dt_s <= %.3g s)", hi,
                     o->dt, bound / lam);
            snprintf(found, sizeof found, "%.6g kg (wheel %d)", v->mu[i], i + 1);
            rr_diag_set(d, NULL, 0, "mu", exp, found,
                        "the wheel's vertical mode (|lambda| = %.3g 1/s from ks, kt, cs and mu) "
                        "needs |lambda| dt <= %.1f for RK4, else the run diverges in its first "
                        "steps",
                        lam, bound);
            return RR_ERANGE;
        }
    }
    return RR_OK;
}
