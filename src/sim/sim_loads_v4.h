/* sim_loads_v4.h - the tyre loads of the models without wheel dynamics (frozen 9-DOF, 3-DOF) in
 * a run's usual case, inline in their derivatives; internal to src/sim.
 *
 * rr_solve_loads (sim_wheel.c, derivation in sim_internal.h) linearises the tyres at a start x0
 * of the couples: its loads f0 -+ x0 need this derivative's f0 (spring forces, roll moment), so
 * the tyre evaluation waits for them, and its Newton step for the evaluation. Here the
 * linearisation point is a prediction of the loads themselves: the extrapolation of the
 * increments over the last RR_LOADS_STEPS steps at the same stage (rr_loads_extrap; the quadratic
 * over three that starts rr_solve_loads left a constant 2.2e-7 N bias at two of RK4's four stages
 * in the bench sine, a quartic over five 1e-10 to 1e-8 N). It needs nothing of the derivative but
 * the slip and camber angles, so the tyres (the four-lane kernel, sim_tyre_v4.h, taken into the
 * derivative's body) run beside the body's sines, springs and mass matrix, as in the free model,
 * where the loads are states. The path comes in two halves around that evaluation:
 * rr_loads_predict (the loads) and rr_loads_accept (the solve below), with the kernel at the
 * caller's call site, which in the 9-DOF body is the free model's own (sim_vehicle9.c): inside
 * one function of this header with the solve around it the compiler kept fewer of the kernel's
 * constants in registers (bench_sim frozen: 2540 instructions per derivative, 2480 split, the
 * free model 2170; 3-DOF 2296 and 2228).
 *
 * With the forces linearised at the predicted loads z~_i, Fy_i(z) = Fy~_i + Fy'_i (z - z~_i), and
 * the loads z_i = f0_i -+ x_a (left -, right +), the couple equations x = G(S) are linear in x:
 *     S_b = sum_i cd_i Fy_i = A_b - sigma_b x_b,
 *     A_b = sum_{i in b} cd_i (Fy~_i + Fy'_i (f0_i - z~_i)),  sigma_b = cd_l Fy'_l - cd_r Fy'_r,
 *     (I + g diag(sigma)) x = g A,  g = dG/dS (rr_loads_coeffs),
 * a 2x2 system solved directly (the Jacobian of rr_solve_loads' Newton step, I - g dS/dx, with
 * dS_b/dx_b = -sigma_b). With slopes s_i off the true Fy'_i(z~) by at most eps_i, the linearised
 * forces miss the true ones by at most eps_i |dz_i| + K_a dz_i^2 / 2 (dz_i = z_i - z~_i, K_a >=
 * |d2Fy/dFz2|), so the residual is at most
 *     |R_a| <= |g_aa| e_a + |g_ab| e_b,  e_b = sum_{i in b} |cd_i| (eps_i |dz_i| + K_b dz_i^2 / 2),
 * accepted where that is within both axles' tolerance, each wheel's two loads lie in the band
 * where K holds (or it is lifted at both: no force, exactly) and the solution is finite.
 * The slopes: those of the last point where they were taken (loads z^, angles alpha^, gamma^),
 * eps_i = K |z~_i - z^_i| + K_alpha |alpha - alpha^| + K_gamma |gamma - gamma^| (the mean value
 * theorem; K_alpha, K_gamma bound the mixed derivatives, measured with K per run), with the bound
 * held to RR_LOADS_STALE of the tolerance; where that fails, new slopes at z~ (the chain rule in
 * the four-lane kernel, eps 0). Else, and where the prediction does not apply (a run's first
 * RR_LOADS_STEPS p + 1 solves, the period unknown, DOPRI5, the paper load path, the atan2 slip,
 * a tyre set off the four-lane path: rr_loads_fast_init), rr_solve_loads as before. The results
 * differ from rr_solve_loads' within the tolerance (both meet it): the frozen and 3-DOF
 * fingerprints changed with this path (issue 16); against a Newton reference at 1e-14 the paper
 * scenes lie within 3e-10 of a channel's range, as the Newton path does. */
#ifndef RR_SIM_LOADS_V4_H
#define RR_SIM_LOADS_V4_H

#include <math.h>

#include "sim_internal.h"
#include "sim_tyre_v4.h"

/* always inline where the four-lane path exists (the derivative is one function) */
#if defined(__GNUC__)
#define RR_LOADS_INLINE_ RR_V4_INLINE
#else
#define RR_LOADS_INLINE_ inline
#endif

#if defined(__GNUC__)
/* The share of the tolerance the bound may take with slopes from an earlier point. Measured with
 * the five-step prediction: at the whole tolerance the frozen 9-DOF in the paper's sine at Ks x1.4
 * (11 cycles of a lightly damped roll response) drifted from the Newton solves by 4.7e-9 of a
 * channel's range at 22 s (the roll rate; 1.4 % of the evaluations took new slopes), at 1/32 by
 * 2.8e-10 (6.0 %), at 1/100 by 1.6e-10 (7.9 %: the Newton path's own drift once its start moved).
 * With seven steps and 1/32: 1.5e-10, new slopes for 1.0 %. */
#define RR_LOADS_STALE (1.0 / 32.0)
/* The solution of the linear path: the loads and the forces linearised there (lanes: wheels). */
typedef struct rr_loads_v4 {
    v4d fz, fy, mz;
} rr_loads_v4;
/* The linear couple equations above with the forces fy, mz at the predicted loads zp and the
 * slopes dfy, dmz (their error bound eps_i, 0 for the slopes at zp); 1 with *o and x set where the
 * bound is within the share tf of the tolerance, else 0. Four lanes: the wheels. */
static RR_V4_INLINE int loads_lin(const rr_loads_coef *kc, const rr_loads_warm *warm, v4d f0v,
                                  v4d cdv, v4d zp, v4d fy, v4d mz, v4d dfy, v4d dmz, v4d eps,
                                  double tf, double x[2], rr_loads_v4 *o) {
    const v4d t = cdv * (fy + dfy * (f0v - zp)), u = cdv * dfy;
    const double A0 = t[0] + t[1], A1 = t[2] + t[3], sig0 = u[0] - u[1], sig1 = u[2] - u[3];
    const double(*g)[2] = kc->g;
    const double j00 = 1.0 + g[0][0] * sig0, j01 = g[0][1] * sig1;
    const double j10 = g[1][0] * sig0, j11 = 1.0 + g[1][1] * sig1;
    const double b0 = g[0][0] * A0 + g[0][1] * A1, b1 = g[1][0] * A0 + g[1][1] * A1;
    const double det = j00 * j11 - j01 * j10;
    if (!(fabs(det) > 1e-9))
        return 0;
    const double idet = 1.0 / det;
    const double x0 = (j11 * b0 - j01 * b1) * idet, x1 = (j00 * b1 - j10 * b0) * idet;
    /* the loads (left -x, right +x) and the acceptance: each wheel loaded at both ends and inside
     * the band of the bounds, or lifted at both (no force either way) */
    const v4d react = f0v - (v4d){x0, -x0, x1, -x1};
    const v4l pos = react > v4splat(0.0), was = zp > v4splat(0.0);
    const v4d fz = v4sel(pos, react, v4splat(0.0)); /* NaN: 0, and refused below */
    const v4d lo = v4load(warm->kz_lo4), hi = v4load(warm->kz_hi4);
    const v4l inband = (fz >= lo) & (fz <= hi) & (zp >= lo) & (zp <= hi);
    const v4d dz = fz - zp;
    const v4d e = v4abs(cdv) * (eps * v4abs(dz) + v4load(warm->kfy4) * dz * dz);
    const double e0 = e[0] + e[1], e1 = e[2] + e[3];
    if (v4any((was & ~inband) | (was ^ pos)) |
        !(fabs(g[0][0]) * e0 + fabs(g[0][1]) * e1 <= tf * kc->tol[0]) |
        !(fabs(g[1][1]) * e1 + fabs(g[1][0]) * e0 <= tf * kc->tol[1]) | !isfinite(x0 - x1))
        return 0;
    o->fz = fz;
    o->fy = fy + dfy * dz;
    o->mz = mz + dmz * dz;
    x[0] = x0;
    x[1] = x1;
    return 1;
}

/* rr_loads_extrap over RR_LOADS_STEPS steps for the four loads (lanes 2..5), four lanes at once:
 * the same sums in the same order, so the same bits. 1 with *out set, else 0. */
static RR_V4_INLINE int loads_extrap4(const rr_loads_warm *w, v4d *out) {
    /* RK4's four solves per step, the one period of the path (rr_loads_fast_init) */
    enum { P = RR_LOADS_FAST_PERIOD, STEPS = RR_LOADS_STEPS };
    _Static_assert(STEPS * P < RR_LOADS_HIST, "the ring holds the seven steps");
    if (!(w->period == P && w->n > STEPS * P))
        return 0;
    /* (-1)^(j+1) binomial(7, j), the values rr_loads_extrap's recurrence gives */
    static const double cj[STEPS] = {7.0, -21.0, 35.0, -35.0, 21.0, -7.0, 1.0};
    _Static_assert(STEPS == 7, "loads_extrap4's coefficients are those of seven steps");
    v4d acc = v4splat(0.0);
    for (int j = 0; j < STEPS; j++)
        acc += v4splat(cj[j]) * v4load(w->d[(w->head + 1 - P * (j + 1)) & (RR_LOADS_HIST - 1)] + 2);
    *out = acc + v4load(rr_loads_newest(w) + 2);
    return 1;
}

/* rr_loads_push of the couples x0, x1 and the loads fz where a solve is in (n > 0: the same
 * differences), two lanes and four, then the next solve's prediction (rr_loads_warm.next). */
static RR_V4_INLINE void loads_push4(rr_loads_warm *w, double x0, double x1, v4d fz) {
    w->head = (w->head + 1) & (RR_LOADS_HIST - 1);
    double *e = w->d[w->head];
    const v4d d = fz - v4load(w->last + 2);
    e[0] = x0 - w->last[0];
    e[1] = x1 - w->last[1];
    memcpy(e + 2, &d, sizeof d);
    w->last[0] = x0;
    w->last[1] = x1;
    memcpy(w->last + 2, &fz, sizeof fz);
    w->n += w->n < RR_LOADS_HIST;
    v4d nx = v4splat(0.0);
    w->next_ok = loads_extrap4(w, &nx);
    memcpy(w->next, &nx, sizeof nx);
}

/* The first half of the path: the loads predicted for this derivative (zp; a lifted wheel's
 * 0), where the path applies (1), else 0 with nothing written. They need nothing of the
 * derivative, so the caller evaluates the tyres at them (the four-lane kernel, sim_tyre_v4.h, at
 * the one call site it shares with the free model) beside the body's sines, springs and mass
 * matrix, and passes the forces to rr_loads_accept. */
static RR_V4_INLINE int rr_loads_predict(const rr_model *m, rr_model_cache *c, double zp[4]) {
    rr_loads_warm *warm = &c->loads;
    v4d zp0;
    if (warm->next_ok) /* taken after the last solve (loads_push4) */
        zp0 = v4load(warm->next);
    else if (!((warm->fast > 0 || rr_loads_fast_init(m, c)) && loads_extrap4(warm, &zp0)))
        return 0;
    const v4d z = v4sel(zp0 > v4splat(0.0), zp0, v4splat(0.0));
    memcpy(zp, &z, sizeof z);
    return 1;
}

/* The second half: rr_solve_loads' loads and forces through the predicted linearisation above,
 * from the forces fy, mz (0 without the aligning moment) at the predicted loads zpa: 1 with *o
 * set; or 0 with *o undefined and c->loads unchanged but for its slopes (the caller then calls
 * rr_solve_loads).
 * alpha, gamma paired per axle (warm->fast): al, ga per axle. */
static RR_V4_INLINE int rr_loads_accept(const rr_model *m, rr_model_cache *c, double h_rc,
                                        const double f0[4], const double al[2], const double ga[2],
                                        const double cd[4], const double zpa[4],
                                        const double fy_p[4], const double mz_p[4],
                                        rr_loads_v4 *o) {
    rr_loads_warm *warm = &c->loads;
    const v4d zp = v4load(zpa);
    const rr_loads_coef kc = rr_loads_coeffs(m, c, h_rc, f0);
    /* built from the elements (registers where the caller's arrays are): a vector load of four
     * values just stored one by one would wait for the stores */
    const v4d f0v = {f0[0], f0[1], f0[2], f0[3]}, cdv = {cd[0], cd[1], cd[2], cd[3]};
    double x[2];
    warm->evals++;
    /* first the slopes of the last linearisation point, where each wheel is loaded or lifted at
     * both points: off by at most eps_i = K |zp_i - z_i| + K_alpha |alpha - alpha_ref| +
     * K_gamma |gamma - gamma_ref| (the mean value theorem; loads_lin checks zp in the band) */
    int stale = 0;
    if (warm->ref_ok && !v4any((v4load(warm->ref_z) > v4splat(0.0)) ^ (zp > v4splat(0.0)))) {
        const v4d eps = v4sel(zp > v4splat(0.0),
                              v4load(warm->kfy4) * v4splat(2.0) * v4abs(zp - v4load(warm->ref_z)) +
                                  v4pair(warm->kfa[0] * fabs(al[0] - warm->ref_al[0]) +
                                             warm->kfg[0] * fabs(ga[0] - warm->ref_ga[0]),
                                         warm->kfa[1] * fabs(al[1] - warm->ref_al[1]) +
                                             warm->kfg[1] * fabs(ga[1] - warm->ref_ga[1])),
                              v4splat(0.0)); /* a wheel lifted at both: no force, no slope */
        stale = loads_lin(&kc, warm, f0v, cdv, zp, v4load(fy_p), v4load(mz_p),
                          v4load(warm->ref_dfy), v4load(warm->ref_dmz), eps, RR_LOADS_STALE, x, o);
    }
    if (!stale) { /* new slopes at zp, by the chain rule: the linearisation exact to first order */
        rr_tyre_force tf[4];
        double fy[4], mz[4], dfy[4], dmz[4];
        if (!rr_tyre_eval_axles_dfz(&c->axles, al, ga, zpa, m->u0, tf, dfy, dmz))
            return 0;
        const int amz = m->opts.aligning_moment;
        for (int i = 0; i < 4; i++) {
            fy[i] = tf[i].fy;
            mz[i] = amz ? tf[i].mz : 0.0;
            dmz[i] = amz ? dmz[i] : 0.0;
        }
        /* kept for reuse where each load lies in the band or the wheel is lifted, and the mixed
         * bounds exist */
        const v4l in =
            ((zp >= v4load(warm->kz_lo4)) & (zp <= v4load(warm->kz_hi4))) | (zp <= v4splat(0.0));
        warm->ref_ok = v4all(in) && warm->kfa[0] >= 0.0 && warm->kfa[1] >= 0.0 &&
                       warm->kfg[0] >= 0.0 && warm->kfg[1] >= 0.0;
        for (int i = 0; i < 4; i++) {
            warm->ref_z[i] = zpa[i];
            warm->ref_dfy[i] = dfy[i];
            warm->ref_dmz[i] = dmz[i];
        }
        for (int a = 0; a < 2; a++) {
            warm->ref_al[a] = al[a];
            warm->ref_ga[a] = ga[a];
        }
        warm->slopes++;
        warm->evals++;
        if (!loads_lin(&kc, warm, f0v, cdv, zp, v4load(fy), v4load(mz), v4load(dfy), v4load(dmz),
                       v4splat(0.0), 1.0, x, o))
            return 0;
    }
    loads_push4(warm, x[0], x[1], o->fz);
    warm->solves++;
    warm->linear++;
    return 1;
}
#else
static inline int rr_loads_predict(const rr_model *m, rr_model_cache *c, double zp[4]) {
    (void)m, (void)c, (void)zp;
    return 0;
}
#endif

/* rr_loads_predict with the tyres evaluated at the predicted loads (the four-lane kernel; mz 0
 * without the aligning moment): 1, or 0 where the path does not apply. alpha, gamma paired per
 * axle where it does (the paper's slip). */
static RR_LOADS_INLINE_ int rr_loads_predict_forces(const rr_model *m, rr_model_cache *c,
                                                    const double alpha[4], const double gamma[4],
                                                    double zp[4], double fy[4], double mz[4]) {
    int lin = rr_loads_predict(m, c, zp); /* only with the paper's slip (rr_loads_fast_init) */
#if defined(__GNUC__)
    if (lin) {
        const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gamma[0], gamma[2]};
        lin = axles_lean_body(&c->axles, al, ga, zp, m->u0, NULL, 0, NULL, NULL, fy, mz);
        if (lin && !m->opts.aligning_moment)
            mz[0] = mz[1] = mz[2] = mz[3] = 0.0;
    }
#else
    (void)alpha, (void)gamma, (void)fy, (void)mz;
#endif
    return lin;
}

/* The tyre loads of the frozen 9-DOF and 3-DOF models and the forces there: rr_loads_accept where
 * lin (the loads predicted and the tyres evaluated at them: zp, fy_p, mz_p), else rr_solve_loads
 * (rr_solve_loads_forces). fz, fy, mz may be zp, fy_p, mz_p (in place). 1 where the loads meet
 * the tolerance (the linear path always; rr_solve_loads' converged). The models' path, which the
 * tests call too (test_vehicle: rr_loads_predict_forces, then this). */
static RR_LOADS_INLINE_ int rr_loads_finish(const rr_model *m, rr_model_cache *c, double h_rc,
                                            const double f0[4], const double alpha[4],
                                            const double gamma[4], const double cd[4],
                                            const double sd[4], int lin, const double zp[4],
                                            const double fy_p[4], const double mz_p[4],
                                            double fz[4], double fy[4], double mz[4]) {
#if defined(__GNUC__)
    const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gamma[0], gamma[2]};
    rr_loads_v4 o;
    if (lin && rr_loads_accept(m, c, h_rc, f0, al, ga, cd, zp, fy_p, mz_p, &o)) {
        memcpy(fz, &o.fz, sizeof o.fz);
        memcpy(fy, &o.fy, sizeof o.fy);
        memcpy(mz, &o.mz, sizeof o.mz);
        return 1;
    }
#else
    (void)lin, (void)zp, (void)fy_p, (void)mz_p;
#endif
    return rr_solve_loads_forces(m, c, h_rc, f0, alpha, gamma, cd, sd, fz, fy, mz);
}

#endif
