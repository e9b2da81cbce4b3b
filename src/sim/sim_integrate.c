/* sim_integrate.c - fixed-step classic RK4 and the Dormand-Prince 5(4) embedded pair.
 *
 * The hand-wheel angle is evaluated at each stage's own time (once for RK4's k2 and k3, which
 * share t + h/2); callers split steps at the maneuver's breakpoints (sim_run.c), so every stage
 * sees a smooth input and RK4 keeps its fourth order across ramp starts and ends. No allocation:
 * everything lives on the stack. All or nothing (ODE's contract): on RR_ENONFINITE the state is
 * unchanged.
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"

#if defined(__GNUC__)
#define RR_RK4_INLINE_ inline __attribute__((always_inline))
#else
#define RR_RK4_INLINE_ inline
#endif
/* The step over the first n states (a constant in each instance below); y past n is the state
 * itself, which the derivative may read but does not move. */
static RR_RK4_INLINE_ int rk4_step_n(const rr_model *m, rr_model_cache *c, const rr_steer *sr,
                                     rr_state *st, double h, const double k1[RR_NSTATE],
                                     double *swa_end, const int n) {
    double k2[RR_NSTATE], k3[RR_NSTATE], k4[RR_NSTATE], y[RR_NSTATE];
    const double t = st->t;
    int rc;
    for (int i = n; i < RR_NSTATE; i++)
        y[i] = st->s[i];
    const double swa_mid = rr_steer_eval(sr, t + 0.5 * h); /* k2 and k3: the same time */
    for (int i = 0; i < n; i++)
        y[i] = st->s[i] + 0.5 * h * k1[i];
    if ((rc = rr_derivs_cached(m, c, y, swa_mid, k2, NULL)))
        return rc;
    for (int i = 0; i < n; i++)
        y[i] = st->s[i] + 0.5 * h * k2[i];
    if ((rc = rr_derivs_cached(m, c, y, swa_mid, k3, NULL)))
        return rc;
    for (int i = 0; i < n; i++)
        y[i] = st->s[i] + h * k3[i];
    const double swa_h = rr_steer_eval(sr, t + h);
    if ((rc = rr_derivs_cached(m, c, y, swa_h, k4, NULL)))
        return rc;
    double z = 0.0; /* stays 0 while every y[i] is finite (inf * 0 and NaN * 0 are NaN) */
    for (int i = 0; i < n; i++) {
        y[i] = st->s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        z += y[i] * 0.0;
    }
    if (z != 0.0)
        return RR_ENONFINITE;
    memcpy(st->s, y, sizeof(double) * (size_t)n);
    st->t = t + h;
    if (swa_end)
        *swa_end = swa_h;
    return RR_OK;
}

int rr_rk4_step_k1(const rr_model *m, rr_model_cache *c, const rr_steer *sr, rr_state *st, double h,
                   const double k1[RR_NSTATE], double *swa_end) {
    switch (c->nstate) { /* rr_model_nstate's three prefixes, each with its loops unrolled */
    case RR_S_THETA:
        return rk4_step_n(m, c, sr, st, h, k1, swa_end, RR_S_THETA);
    case RR_S_ZU:
        return rk4_step_n(m, c, sr, st, h, k1, swa_end, RR_S_ZU);
    default:
        return rk4_step_n(m, c, sr, st, h, k1, swa_end, RR_NSTATE);
    }
}

int rr_step_rk4(const rr_model *m, const rr_maneuver *man, rr_state *st, double h) {
    double k1[RR_NSTATE];
    rr_model_cache c;
    rr_model_cache_init(m, &c);
    rr_steer sr;
    rr_steer_start(&sr, man);
    int rc = rr_derivs_cached(m, &c, st->s, rr_steer_eval(&sr, st->t), k1, NULL);
    if (rc)
        return rc;
    return rr_rk4_step_k1(m, &c, &sr, st, h, k1, NULL);
}

/* Dormand & Prince (1980) RK5(4)7M coefficients. */
static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                    a65 = -5103.0 / 18656;
static const double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                    b6 = 11.0 / 84;
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                    e6 = 22.0 / 525, e7 = -1.0 / 40;

int rr_dopri5_try(const rr_model *m, rr_model_cache *c, const rr_steer *sr, const rr_state *st,
                  double h, const double k1[RR_NSTATE], double rtol, double atol,
                  double y_out[RR_NSTATE], double k7_out[RR_NSTATE], double *err_norm) {
    double k2[RR_NSTATE], k3[RR_NSTATE], k4[RR_NSTATE], k5[RR_NSTATE], k6[RR_NSTATE], y[RR_NSTATE];
    const double t = st->t;
    const double *s = st->s;
    int rc;
#define STAGE(kout, cc, EXPR)                                                                      \
    for (int i = 0; i < RR_NSTATE; i++)                                                            \
        y[i] = s[i] + h * (EXPR);                                                                  \
    if ((rc = rr_derivs_cached(m, c, y, rr_steer_eval(sr, t + (cc)*h), kout, NULL)))               \
        return rc;
    STAGE(k2, c2, a21 * k1[i])
    STAGE(k3, c3, a31 * k1[i] + a32 * k2[i])
    STAGE(k4, c4, a41 * k1[i] + a42 * k2[i] + a43 * k3[i])
    STAGE(k5, c5, a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i])
    STAGE(k6, 1.0, a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i])
#undef STAGE
    for (int i = 0; i < RR_NSTATE; i++)
        y_out[i] = s[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    if ((rc = rr_derivs_cached(m, c, y_out, rr_steer_eval(sr, t + h), k7_out, NULL)))
        return rc;
    double sum = 0.0;
    for (int i = 0; i < RR_NSTATE; i++) {
        double ei =
            h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7_out[i]);
        double sc = atol + rtol * fmax(fabs(s[i]), fabs(y_out[i]));
        sum += (ei / sc) * (ei / sc);
    }
    *err_norm = sqrt(sum / RR_NSTATE);
    return isfinite(*err_norm) ? RR_OK : RR_ENONFINITE;
}
