/* sim_loads_v4.h - the tyre loads of the models without wheel dynamics (frozen 9-DOF, 3-DOF) in
 * a run's usual case, inline in their derivatives; internal to src/sim.
 *
 * rr_solve_loads (sim_wheel.c, derivation in sim_internal.h) linearises the tyres at a start x0
 * of the couples: its loads f0 -+ x0 need this derivative's f0 (spring forces, roll moment), so
 * the tyre evaluation waits for them, and its Newton step for the evaluation. Here the
 * linearisation point is a prediction of the loads themselves, the same extrapolation over the
 * last three steps at the same stage (rr_loads_extrap) applied to the four converged loads. It
 * needs nothing of the derivative but the slip and camber angles, so the tyres (the four-lane
 * kernel with dFy/dFz, sim_tyre_v4.h, taken into the derivative's body) run beside the body's
 * sines, springs and mass matrix, as in the free model, where the loads are states.
 *
 * With the forces linearised at the predicted loads z~_i, Fy_i(z) = Fy~_i + Fy'_i (z - z~_i), and
 * the loads z_i = f0_i -+ x_a (left -, right +), the couple equations x = G(S) are linear in x:
 *     S_b = sum_i cd_i Fy_i = A_b - sigma_b x_b,
 *     A_b = sum_{i in b} cd_i (Fy~_i + Fy'_i (f0_i - z~_i)),  sigma_b = cd_l Fy'_l - cd_r Fy'_r,
 *     (I + g diag(sigma)) x = g A,  g = dG/dS (rr_loads_coeffs),
 * a 2x2 system solved directly (the Jacobian of rr_solve_loads' Newton step, I - g dS/dx, with
 * dS_b/dx_b = -sigma_b). Its solution is accepted by rr_solve_loads' one-step bound with each
 * wheel's own load change dz_i = z_i - z~_i (there dz = -+dx for both wheels of an axle): the
 * linearised forces miss the true ones by at most K_a dz_i^2 / 2, so the residual is at most
 *     |R_a| <= |g_aa| e_a + |g_ab| e_b,  e_b = (|cd_b,l| dz_b,l^2 + |cd_b,r| dz_b,r^2) K_b / 2,
 * accepted where that is within both axles' tolerance, each wheel's two loads lie in the band
 * where K holds (or it is lifted at both: no force, exactly) and the solution is finite. Else, and
 * where the prediction does not apply (the first 3 p + 1 solves of a run, the period unknown,
 * DOPRI5, the paper load path, a tyre off the four-lane path), rr_solve_loads as before.
 * The results differ from rr_solve_loads' within the tolerance (both meet it): the frozen and
 * 3-DOF fingerprints changed with this path (issue 16), the paper results within 1e-9. */
#ifndef RR_SIM_LOADS_V4_H
#define RR_SIM_LOADS_V4_H

#include <math.h>

#include "sim_internal.h"
#include "sim_tyre_v4.h"

#if defined(__GNUC__)
/* rr_solve_loads' result through the predicted linearisation above, or 0 with *w undefined and
 * c->loads unchanged (the caller then calls rr_solve_loads). alpha, gamma paired per axle. */
static RR_V4_INLINE int rr_loads_fast(const rr_model *m, rr_model_cache *c, double h_rc,
                                      const double f0[4], const double alpha[4],
                                      const double gamma[4], const double cd[4], const double sd[4],
                                      rr_wheel_loads *w) {
    rr_loads_warm *warm = &c->loads;
    double zp[4]; /* the predicted loads */
    if (!(c->axles.lean && m->opts.load_path != RR_LOAD_PAPER && warm->kfy[0] > 0.0 &&
          warm->kfy[1] > 0.0 && rr_loads_extrap(warm, 2, 6, zp)))
        return 0;
    if (!(alpha[0] == alpha[1] && gamma[0] == gamma[1] && alpha[2] == alpha[3] &&
          gamma[2] == gamma[3]))
        return 0;
    for (int i = 0; i < 4; i++) /* a lifted wheel's history is zeros: a prediction of 0 */
        zp[i] = zp[i] > 0.0 ? zp[i] : 0.0;
    const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gamma[0], gamma[2]};
    double fy[4], mz[4], dfy[4], dmz[4];
    if (!axles_lean_body(&c->axles, al, ga, zp, m->u0, NULL, 1, dfy, dmz, fy, mz))
        return 0;
    if (!m->opts.aligning_moment)
        for (int i = 0; i < 4; i++)
            mz[i] = dmz[i] = 0.0;
    /* the linear couple equations */
    const rr_loads_coef kc = rr_loads_coeffs(m, c, h_rc, f0);
    double A[2], sig[2];
    for (int b = 0; b < 2; b++) {
        const int l = 2 * b, r = 2 * b + 1;
        A[b] =
            cd[l] * (fy[l] + dfy[l] * (f0[l] - zp[l])) + cd[r] * (fy[r] + dfy[r] * (f0[r] - zp[r]));
        sig[b] = cd[l] * dfy[l] - cd[r] * dfy[r];
    }
    const double j00 = 1.0 + kc.g[0][0] * sig[0], j01 = kc.g[0][1] * sig[1];
    const double j10 = kc.g[1][0] * sig[0], j11 = 1.0 + kc.g[1][1] * sig[1];
    const double b0 = kc.g[0][0] * A[0] + kc.g[0][1] * A[1];
    const double b1 = kc.g[1][0] * A[0] + kc.g[1][1] * A[1];
    const double det = j00 * j11 - j01 * j10;
    if (!(fabs(det) > 1e-9))
        return 0;
    const double idet = 1.0 / det;
    const double x[2] = {(j11 * b0 - j01 * b1) * idet, (j00 * b1 - j10 * b0) * idet};
    /* the acceptance */
    double fz[4], dz[4], e[2];
    for (int i = 0; i < 4; i++) {
        const int a = i >> 1;
        const double react = f0[i] - ((i & 1) ? -x[a] : x[a]);
        fz[i] = react > 0 ? react : 0.0; /* NaN: 0, and zp > 0 or the bound below refuses */
        if (zp[i] > 0.0) {
            if (!(fz[i] >= warm->kz_lo[a] && fz[i] <= warm->kz_hi[a] && zp[i] >= warm->kz_lo[a] &&
                  zp[i] <= warm->kz_hi[a]))
                return 0;
        } else if (fz[i] > 0.0) {
            return 0;
        }
        dz[i] = fz[i] - zp[i];
    }
    for (int b = 0; b < 2; b++)
        e[b] = 0.5 * warm->kfy[b] *
               (fabs(cd[2 * b]) * dz[2 * b] * dz[2 * b] +
                fabs(cd[2 * b + 1]) * dz[2 * b + 1] * dz[2 * b + 1]);
    for (int a = 0; a < 2; a++)
        if (!(fabs(kc.g[a][a]) * e[a] + fabs(kc.g[a][1 - a]) * e[1 - a] <= kc.tol[a]))
            return 0;
    if (!(isfinite(x[0]) && isfinite(x[1])))
        return 0;
    for (int i = 0; i < 4; i++) {
        w->fz[i] = fz[i];
        w->fy[i] = fy[i] + dfy[i] * dz[i];
        w->mz[i] = mz[i] + dmz[i] * dz[i];
        w->fy_sv[i] = w->fy[i] * cd[i];
        w->fx_sv[i] = -w->fy[i] * sd[i];
    }
    const double S0 = w->fy_sv[0] + w->fy_sv[1], S1 = w->fy_sv[2] + w->fy_sv[3];
    w->J[0] = kc.g[0][0] * S0 + kc.g[0][1] * S1;
    w->J[1] = -w->J[0];
    w->J[2] = kc.g[1][0] * S0 + kc.g[1][1] * S1;
    w->J[3] = -w->J[2];
    w->res[0] = x[0] - w->J[0];
    w->res[1] = x[1] - w->J[2];
    w->iters = 1;
    w->converged = 1;
    rr_loads_push(warm, x, fz);
    warm->solves++;
    warm->evals++;
    warm->linear++;
    return 1;
}
#else
static inline int rr_loads_fast(const rr_model *m, rr_model_cache *c, double h_rc,
                                const double f0[4], const double alpha[4], const double gamma[4],
                                const double cd[4], const double sd[4], rr_wheel_loads *w) {
    (void)m, (void)c, (void)h_rc, (void)f0, (void)alpha, (void)gamma, (void)cd, (void)sd, (void)w;
    return 0;
}
#endif

/* The tyre loads of the frozen 9-DOF and 3-DOF models: rr_loads_fast, else rr_solve_loads. */
#if defined(__GNUC__)
#define RR_LOADS_INLINE_ RR_V4_INLINE
#else
#define RR_LOADS_INLINE_ inline
#endif
static RR_LOADS_INLINE_ void rr_loads(const rr_model *m, rr_model_cache *c, double h_rc,
                                      const double f0[4], const double alpha[4],
                                      const double gamma[4], const double cd[4], const double sd[4],
                                      rr_wheel_loads *w) {
    if (!rr_loads_fast(m, c, h_rc, f0, alpha, gamma, cd, sd, w))
        rr_solve_loads(m, c, h_rc, f0, alpha, gamma, cd, sd, &c->loads, w);
}

#endif
