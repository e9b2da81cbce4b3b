/* sim_wheel.c - what the 9-DOF (sim_vehicle9.c) and 3-DOF (sim_segel3.c) models share: the
 * per-run model cache, the wheel positions, slip angles (paper eqs. 26-27 or atan2), the four
 * tyres' Magic Formula forces, the roll-axis link couple, the per-wheel outputs and LTR, the SPD
 * solve and the finiteness test. Declared in sim_internal.h; the physics of each is written down
 * in the header comment of sim_vehicle9.c.
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"

/* wheel positions in vehicle axes: 1 LF, 2 RF, 3 LR, 4 RR */
static void wheel_xy(const rr_vehicle *v, double x[4], double y[4]) {
    x[0] = x[1] = v->a;
    x[2] = x[3] = -v->b;
    y[0] = v->tf;
    y[1] = -v->tf;
    y[2] = v->tr;
    y[3] = -v->tr;
}

void rr_model_cache_init(const rr_model *m, rr_model_cache *c) {
    const rr_vehicle *veh = &m->veh;
    memset(c, 0, sizeof *c);
    wheel_xy(veh, c->xi, c->yi);
    rr_static_loads(m, c->fz0);
    c->mtot = veh->ms;
    for (int i = 0; i < 4; i++) {
        c->mu_sum += veh->mu[i];
        c->mu_x += veh->mu[i] * c->xi[i];
        c->mu_y += veh->mu[i] * c->yi[i];
        c->mu_izz += veh->mu[i] * (c->xi[i] * c->xi[i] + c->yi[i] * c->yi[i]) + veh->Izz_u;
        c->fs0[i] = c->fz0[i] - veh->mu[i] * RR_G;
        c->ks[i] = veh->ks[i] * veh->ks_scale;
        c->cs[i] = veh->cs[i] * veh->cs_scale;
        c->fz0_kt[i] = c->fz0[i] / veh->kt;
        c->mtot += veh->mu[i];
    }
    for (int a = 0; a < 2; a++) { /* rr_solve_loads' couple coefficients */
        c->lc_it2[a] = 1.0 / (2.0 * (a == 0 ? veh->tf : veh->tr));
        c->lc_mum[a] = (veh->mu[2 * a] + veh->mu[2 * a + 1]) / c->mtot;
    }
    rr_tyre_prepare(&veh->tyre[0], &c->tyre[0]);
    rr_tyre_prepare(&veh->tyre[1], &c->tyre[1]);
    rr_tyre_prepare_axles(&c->tyre[0], &c->tyre[1], &c->axles);
    rr_segel_from_vehicle(veh, &c->segel);
    c->seg_el[0] = c->segel.k_roll_front_share / (2.0 * veh->tf);
    c->seg_el[1] = (1.0 - c->segel.k_roll_front_share) / (2.0 * veh->tr);
    c->seg_iu0 = 1.0 / m->u0;
    c->nstate = rr_model_nstate(m);
}

/* Solves the n x n SPD system A x = b in place (b becomes x) by Cholesky. Returns RR_OK, or
 * RR_ENONFINITE if A is not positive definite. Only the lower triangle of L is written and read. */
int rr_chol_solve(int n, double A[5][5], double b[5]) {
    double L[5][5];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j <= i; j++) {
            double s = A[i][j];
            for (int k = 0; k < j; k++)
                s -= L[i][k] * L[j][k];
            if (i == j) {
                if (!(s > 0))
                    return RR_ENONFINITE;
                L[i][i] = sqrt(s);
            } else {
                L[i][j] = s / L[j][j];
            }
        }
    }
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= L[i][k] * b[k];
        b[i] = s / L[i][i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++)
            s -= L[k][i] * b[k];
        b[i] = s / L[i][i];
    }
    return RR_OK;
}

/* rr_tyre_forces4 and each wheel's dFy/dFz and dMz/dFz: by the chain rule in the four-lane path,
 * otherwise by a forward difference (step 1e-6 of the load: a relative error of about 1e-7,
 * which only slows Newton's last step by that factor; the root it converges to is the same). */
static int tyre_forces4_dfz(const rr_model *m, const rr_model_cache *c, const double alpha[4],
                            const double gamma[4], const double fz[4], double fy[4], double mz[4],
                            double dfy[4], double dmz[4]) {
    if (alpha[0] == alpha[1] && gamma[0] == gamma[1] && alpha[2] == alpha[3] &&
        gamma[2] == gamma[3]) {
        const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gamma[0], gamma[2]};
        rr_tyre_force f[4];
        if (rr_tyre_eval_axles_dfz(&c->axles, al, ga, fz, m->u0, f, dfy, dmz)) {
            for (int i = 0; i < 4; i++) {
                fy[i] = f[i].fy;
                mz[i] = m->opts.aligning_moment ? f[i].mz : 0.0;
                dmz[i] = m->opts.aligning_moment ? dmz[i] : 0.0;
            }
            return 1;
        }
    }
    rr_tyre_forces4(m, c, alpha, gamma, fz, fy, mz);
    double fp[4], fyp[4], mzp[4];
    for (int i = 0; i < 4; i++) /* each wheel's forces depend on its own load only */
        fp[i] = fz[i] + 1e-6 * (fz[i] > 100.0 ? fz[i] : 100.0);
    rr_tyre_forces4(m, c, alpha, gamma, fp, fyp, mzp);
    for (int i = 0; i < 4; i++) {
        dfy[i] = (fyp[i] - fy[i]) / (fp[i] - fz[i]);
        dmz[i] = (mzp[i] - mz[i]) / (fp[i] - fz[i]);
    }
    return 0;
}

/* dFy/dFz of the four wheels (alpha, gamma per axle) by the chain rule in the four-lane path: 0
 * off it. */
static int curv_slopes(const rr_model *m, const rr_model_cache *c, const double al[2],
                       const double ga[2], const double z[4], double dfy[4]) {
    rr_tyre_force f[4];
    double dmz[4];
    return rr_tyre_eval_axles_dfz(&c->axles, al, ga, z, m->u0, f, dfy, dmz);
}

/* The curvature bound of rr_solve_loads' one-step acceptance (the derivation is in
 * sim_internal.h): K_a = 2 max |d2Fy/dFz2| of axle a's tyre over a grid of loads (16, geometric,
 * 0.01-4 Fz0'), slip angles (17, -89.4..89.4 deg; past 90 deg tan repeats) and cambers (7,
 * -90..90 deg: every sin(gamma)), the second derivative a central difference of the chain-rule
 * dFy/dFz (step 1e-4 Fz). The factor 2 covers what lies between the grid points: the grid's
 * maximum for PacejkaBook_Defaults.tir is 3.82e-4 /N (at 2 Fz0', gamma -90 deg), a 64 x 65 x 9
 * grid's 3.92e-4 and a 128 x 129 x 17 grid's 3.95e-4 (at gamma = 0 at most 1.3e-4). With the
 * same tyre on both axles each call takes four loads (952 calls): 0.14 ms once per run (two
 * loads per call and pow in the loop: 0.31 ms, the same K). -1 where the tyre is not on the
 * chain-rule path. On the same grid the bounds of the mixed derivatives that rr_loads_accept needs
 * (sim_loads_v4.h), K_alpha = 2 max |d2Fy/dFz dalpha| and K_gamma = 2 max |d2Fy/dFz dgamma|:
 * central differences of the chain-rule dFy/dFz over +-1e-5 rad. The grid's maxima for
 * PacejkaBook_Defaults.tir are 15.00 and 1.70 /rad (64 x 65 x 9: 15.03, 1.74; 128 x 129 x 17:
 * 15.03, 1.78); four more evaluations per grid point, 0.39 ms per run in all. Also sets
 * rr_loads_warm.fast. */
static void loads_curvature(const rr_model *m, const rr_model_cache *c, rr_loads_warm *w) {
    enum { NZ = 16, NA = 17, NG = 7 };
    const double hm = 1e-5; /* the step of the mixed derivatives' central differences, rad */
    double kmax[2] = {0.0, 0.0}, kamax[2] = {0.0, 0.0}, kgmax[2] = {0.0, 0.0}, zg[NZ][2];
    int mixed = 1; /* 0 once an evaluation of the mixed derivatives fell off the four-lane path */
    w->kfa[0] = w->kfa[1] = w->kfg[0] = w->kfg[1] = -1.0;
    for (int a = 0; a < 2; a++) {
        w->kz_lo[a] = 0.01 * c->tyre[a].fz0p;
        w->kz_hi[a] = 4.0 * c->tyre[a].fz0p;
        for (int iz = 0; iz < NZ; iz++)
            zg[iz][a] = w->kz_lo[a] * pow(400.0, iz / (double)(NZ - 1));
    }
    /* the same tyre on both axles (the same lane constants and band): four loads per call, each
     * on the side it has otherwise (the same values lane by lane), half the calls */
    int same = w->kz_lo[0] == w->kz_lo[1];
    for (int k = 0; k < RR_TYRE_AXLES_NK && same; k++)
        same = !memcmp(&c->axles.k[k][0], &c->axles.k[k][2], 2 * sizeof(double));
    const int zstep = same ? 4 : 2;
    for (int ig = 0; ig < NG; ig++) {
        for (int ia = 0; ia < NA; ia++) {
            const double g = -0.5 * RR_PI + RR_PI * ig / (NG - 1);
            const double al = -1.56 + 3.12 * ia / (NA - 1);
            const double alpha[2] = {al, al}, gamma[2] = {g, g};
            for (int iz = 0; iz < NZ; iz += zstep) { /* a left and a right wheel's load each */
                double z[4], dfy[2][4];
                for (int i = 0; i < 4; i++)
                    z[i] = same ? zg[iz + i][0] : zg[iz + (i & 1)][i >> 1];
                for (int sg = 0; sg < 2; sg++) {
                    double fz[4];
                    for (int i = 0; i < 4; i++)
                        fz[i] = z[i] * (sg ? 1.0 + 1e-4 : 1.0 - 1e-4);
                    if (!curv_slopes(m, c, alpha, gamma, fz, dfy[sg])) {
                        w->kfy[0] = w->kfy[1] = -1.0;
                        w->fast = -1;
                        return;
                    }
                }
                for (int i = 0; i < 4; i++) {
                    const double k = fabs(dfy[1][i] - dfy[0][i]) / (2e-4 * z[i]);
                    kmax[i >> 1] = k > kmax[i >> 1] ? k : kmax[i >> 1]; /* NaN: left out */
                }
                /* the mixed derivatives: dFy/dFz at alpha -+ hm, gamma -+ hm */
                double dm[4][4];
                for (int k = 0; k < 4 && mixed; k++) {
                    const double ak = al + (k == 0 ? -hm : k == 1 ? hm : 0.0);
                    const double gk = g + (k == 2 ? -hm : k == 3 ? hm : 0.0);
                    const double a2[2] = {ak, ak}, g2[2] = {gk, gk};
                    mixed = curv_slopes(m, c, a2, g2, z, dm[k]);
                }
                for (int i = 0; i < 4 && mixed; i++) {
                    const double ka = fabs(dm[1][i] - dm[0][i]) / (2.0 * hm);
                    const double kg = fabs(dm[3][i] - dm[2][i]) / (2.0 * hm);
                    kamax[i >> 1] = ka > kamax[i >> 1] ? ka : kamax[i >> 1];
                    kgmax[i >> 1] = kg > kgmax[i >> 1] ? kg : kgmax[i >> 1];
                }
            }
        }
    }
    if (same) { /* both axles' lanes held loads of the one tyre */
        kmax[0] = kmax[1] = fmax(kmax[0], kmax[1]);
        kamax[0] = kamax[1] = fmax(kamax[0], kamax[1]);
        kgmax[0] = kgmax[1] = fmax(kgmax[0], kgmax[1]);
    }
    for (int a = 0; a < 2; a++) {
        w->kfy[a] = kmax[a] > 0.0 && isfinite(kmax[a]) ? 2.0 * kmax[a] : -1.0;
        w->kfa[a] = mixed && kamax[a] > 0.0 && isfinite(kamax[a]) ? 2.0 * kamax[a] : -1.0;
        w->kfg[a] = mixed && kgmax[a] >= 0.0 && isfinite(kgmax[a]) ? 2.0 * kgmax[a] : -1.0;
    }
    for (int i = 0; i < 4; i++) {
        w->kfy4[i] = 0.5 * w->kfy[i >> 1];
        w->kz_lo4[i] = w->kz_lo[i >> 1];
        w->kz_hi4[i] = w->kz_hi[i >> 1];
    }
    /* rr_loads_accept: both axles paired (the paper's slip formula), the couple, the bounds */
    const int ok = m->opts.load_path != RR_LOAD_PAPER && m->opts.slip == RR_SLIP_PAPER &&
                   w->kfy[0] > 0.0 && w->kfy[1] > 0.0;
    w->fast = ok && c->axles.lean ? 1 : -1;
}

int rr_loads_fast_init(const rr_model *m, rr_model_cache *c) {
    rr_loads_warm *w = &c->loads;
    if (w->fast != 0)
        return w->fast > 0;
    if (m->opts.load_path == RR_LOAD_PAPER || m->opts.slip != RR_SLIP_PAPER || !c->axles.lean ||
        w->period != RR_LOADS_FAST_PERIOD) { /* the period is set before a run's first solve */
        w->fast = -1;
        return 0;
    }
    if (!(w->n > RR_LOADS_STEPS * w->period))
        return 0; /* not yet: the prediction needs the history */
    loads_curvature(m, c, w);
    return w->fast > 0;
}

/* Tyre loads without wheel dynamics (frozen 9-DOF, 3-DOF): the derivation is in sim_internal.h.
 * Unknowns: the left wheels' couples x = (J_1, J_3) (J_2 = -J_1, J_4 = -J_3). Residual
 * R(x) = x - G(S(x)), Newton with the analytic Jacobian I - dG/dx. From a warm start (the
 * run's previous solves, rr_loads_warm) the first step already lands near the root, so the Jacobian
 * of the first evaluation is kept for the next steps (a chord step: the same root, the same
 * tolerance, a tyre evaluation without dFy/dFz), and refreshed only when a step fails to shrink the
 * residual a hundredfold. */
/* Pushes the converged couples x in front of the warm start. */
static void warm_push(rr_loads_warm *warm, const double x[2], const double fz[4]) {
    if (warm && isfinite(x[0]) && isfinite(x[1]))
        rr_loads_push(warm, x, fz);
}

/* The one-step acceptance of rr_solve_loads (derivation in sim_internal.h): after a Newton step
 * dx to x with the chain-rule dFy/dFz of the evaluation before it (w holds that evaluation), the
 * loads at x and the forces linearised there, Fy + dFy/dFz dFz, leave a residual of at most
 * sum_b |g[a][b]| (|cd_b,l| + |cd_b,r|) K_b dx_b^2 / 2 (g = dG/dS). If that is within tol for both
 * axles, w becomes the solution at x (forces linearised, J = G(S) of them) and 1 is returned;
 * else 0 and w is left alone (the caller evaluates at x). Also 0 where a wheel's load leaves the
 * band where K holds ([kz_lo, kz_hi]) or changes from lifted to loaded over the step. */
static int one_step(const rr_model *m, const rr_model_cache *c, const double g[2][2],
                    const double f0[4], const double tol[2], const double dx[2], const double x[2],
                    const double dfy[4], const double dmz[4], const double cd[4],
                    const double sd[4], rr_loads_warm *warm, rr_wheel_loads *w) {
    if (warm->kfy[0] == 0.0)
        loads_curvature(m, c, warm);
    if (!(warm->kfy[0] > 0.0 && warm->kfy[1] > 0.0))
        return 0;
    double fz[4], dz[4], e[2];
    for (int i = 0; i < 4; i++) {
        const int a = i >> 1;
        const double react = f0[i] - ((i & 1) ? -x[a] : x[a]);
        fz[i] = react > 0 ? react : 0.0;
        if (w->fz[i] > 0.0) { /* loaded before and after, inside the band of K */
            if (!(fz[i] >= warm->kz_lo[a] && fz[i] <= warm->kz_hi[a] &&
                  w->fz[i] >= warm->kz_lo[a] && w->fz[i] <= warm->kz_hi[a]))
                return 0;
        } else if (fz[i] > 0.0) { /* lifted before, loaded now */
            return 0;
        }
        dz[i] = fz[i] - w->fz[i];
    }
    for (int b = 0; b < 2; b++) /* |S_b - S_b,lin| <= e_b */
        e[b] = 0.5 * (fabs(cd[2 * b]) + fabs(cd[2 * b + 1])) * warm->kfy[b] * dx[b] * dx[b];
    for (int a = 0; a < 2; a++)
        if (!(fabs(g[a][a]) * e[a] + fabs(g[a][1 - a]) * e[1 - a] <= tol[a]))
            return 0;
    for (int i = 0; i < 4; i++) {
        w->fz[i] = fz[i];
        w->fy[i] += dfy[i] * dz[i];
        w->mz[i] += dmz[i] * dz[i];
        w->fy_sv[i] = w->fy[i] * cd[i];
        w->fx_sv[i] = -w->fy[i] * sd[i];
    }
    rr_loads_couple(g, w->fy_sv, w->J);
    w->res[0] = x[0] - w->J[0];
    w->res[1] = x[1] - w->J[2];
    w->converged = 1;
    warm_push(warm, x, w->fz);
    warm->linear++;
    return 1;
}

int rr_solve_loads(const rr_model *m, const rr_model_cache *c, double h_rc, const double f0[4],
                   const double alpha[4], const double gamma[4], const double cd[4],
                   const double sd[4], rr_loads_warm *warm, rr_wheel_loads *w) {
    const int couple = m->opts.load_path != RR_LOAD_PAPER;
    double x[2] = {0.0, 0.0}, dfy[4], dmz[4];
    if (couple && warm && warm->n > 0) {
        const double *x0 = rr_loads_newest(warm);
        x[0] = x0[0];
        x[1] = x0[1];
        double px[2] = {x[0], x[1]};
        /* the newest plus the increment from the solve before at the same stage, extrapolated
         * quadratically over the last three steps (a smooth function of the step) */
        if (!rr_loads_extrap(warm, 3, 0, 2, px) && warm->n >= 3) {
            const double *d1 = rr_loads_diff(warm, 1); /* else the increment two solves back */
            for (int a = 0; a < 2; a++)
                px[a] += d1[a];
        }
        if (isfinite(px[0]) && isfinite(px[1])) {
            x[0] = px[0];
            x[1] = px[1];
        }
    }
    /* the iteration stops when both residuals are below RR_LOADS_RTOL of their axle's load;
     * G's coefficients g[a][b] = dG_a/dS_b (rr_loads_couple) */
    const rr_loads_coef kc = rr_loads_coeffs(m, c, h_rc, f0);
    const double(*g)[2] = kc.g;
    const double *tol = kc.tol;
    double jac[2][2] = {{1.0, 0.0}, {0.0, 1.0}}, idet = 0.0;
    double last = INFINITY; /* the previous residual, in tolerances */
    int fresh = 1;          /* evaluate dFy/dFz (a Newton step) at this iteration */
    w->iters = 0;
    w->converged = !couple;
    for (int it = 0; it < RR_LOADS_MAXIT; it++) {
        for (int i = 0; i < 4; i++) {
            double react = f0[i] - ((i & 1) ? -x[i >> 1] : x[i >> 1]);
            w->fz[i] = react > 0 ? react : 0.0;
        }
        w->iters++;
        int chain = 0; /* dFy/dFz by the chain rule at this x (a Newton step may be accepted) */
        if (!couple || !fresh) {
            rr_tyre_forces4(m, c, alpha, gamma, w->fz, w->fy, w->mz);
        } else {
            chain = tyre_forces4_dfz(m, c, alpha, gamma, w->fz, w->fy, w->mz, dfy, dmz);
        }
        for (int i = 0; i < 4; i++) {
            w->fy_sv[i] = w->fy[i] * cd[i];
            w->fx_sv[i] = -w->fy[i] * sd[i];
        }
        if (!couple) {
            w->J[0] = w->J[1] = w->J[2] = w->J[3] = 0.0;
            break;
        }
        rr_loads_couple(g, w->fy_sv, w->J);
        const double R[2] = {x[0] - w->J[0], x[1] - w->J[2]};
        w->res[0] = R[0];
        w->res[1] = R[1];
        /* in a run the step below is taken even from a start within the tolerance (one_step
         * accepts its end): the test at the start would be a branch the processor mispredicts
         * on one solve in four to six */
        const int within = fabs(R[0]) <= tol[0] && fabs(R[1]) <= tol[1];
        const int linear = chain && warm && warm->solves >= 8;
        if (within && !linear) {
            w->converged = 1;
            warm_push(warm, x, w->fz); /* for the next solve's start */
            break;
        }
        const int newton = fresh;
        if (fresh) {
            /* s_a = dS_a/dx_a: the left load falls by dx, the right one rises (where loaded) */
            double sa[2];
            for (int a = 0; a < 2; a++) {
                const int l = 2 * a, r = 2 * a + 1;
                sa[a] =
                    (w->fz[r] > 0 ? cd[r] * dfy[r] : 0.0) - (w->fz[l] > 0 ? cd[l] * dfy[l] : 0.0);
            }
            for (int a = 0; a < 2; a++) /* dR/dx = I - dG/dS dS/dx */
                for (int b = 0; b < 2; b++)
                    jac[a][b] = (a == b ? 1.0 : 0.0) - g[a][b] * sa[b];
            const double det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
            idet = fabs(det) > 1e-9 && isfinite(det) ? 1.0 / det : 0.0;
            fresh = 0;
        } else {
            /* a chord step, while each shrinks the residual a hundredfold */
            const double size = fmax(fabs(R[0]) / tol[0], fabs(R[1]) / tol[1]);
            if (!(size <= 1e-2 * last)) { /* no longer: a fresh Jacobian at this x next */
                fresh = 1;
                last = INFINITY;
                continue;
            }
            last = size;
        }
        if (idet == 0.0) { /* no slope to follow: a fixed-point step */
            x[0] = w->J[0];
            x[1] = w->J[2];
            fresh = 1;
            last = INFINITY;
            continue;
        }
        const double dx[2] = {-(jac[1][1] * R[0] - jac[0][1] * R[1]) * idet,
                              -(jac[0][0] * R[1] - jac[1][0] * R[0]) * idet};
        const double xs[2] = {x[0], x[1]};
        x[0] += dx[0];
        x[1] += dx[1];
        if (linear) {
            if (one_step(m, c, g, f0, tol, dx, x, dfy, dmz, cd, sd, warm, w))
                break;    /* the step's linearisation is within the tolerance: no evaluation at x */
            if (within) { /* the start was (w still holds its evaluation) */
                w->converged = 1;
                warm_push(warm, xs, w->fz);
                break;
            }
        }
        if (newton)
            last = fmax(fabs(R[0]) / tol[0], fabs(R[1]) / tol[1]);
    }
    if (warm) {
        warm->solves++;
        warm->evals += w->iters;
    }
    return w->converged;
}

void rr_wheel_outputs(rr_outputs *out, const double delta[4], const double fz[4],
                      const double fy[4], const double mz[4], const double alpha[4],
                      const double gamma[4]) {
    for (int i = 0; i < 4; i++) {
        out->delta[i] = delta[i];
        out->fz[i] = fz[i];
        out->fy[i] = fy[i];
        out->mz[i] = mz[i];
        out->alpha[i] = alpha[i];
        out->gamma[i] = gamma[i];
    }
    double fl = fz[0], fr = fz[1], rl = fz[2], rr = fz[3];
    out->ltr_f = (fl + fr) > 0 ? (fr - fl) / (fl + fr) : 0.0;
    out->ltr_r = (rl + rr) > 0 ? (rr - rl) / (rl + rr) : 0.0;
    double L = fl + rl, R = fr + rr;
    out->ltr = (L + R) > 0 ? (R - L) / (L + R) : 0.0;
}

int rr_solve_loads_forces(const rr_model *m, rr_model_cache *c, double h_rc, const double f0[4],
                          const double alpha[4], const double gamma[4], const double cd[4],
                          const double sd[4], double fz[4], double fy[4], double mz[4]) {
    rr_wheel_loads w;
    const int converged = rr_solve_loads(m, c, h_rc, f0, alpha, gamma, cd, sd, &c->loads, &w);
    for (int i = 0; i < 4; i++) {
        fz[i] = w.fz[i];
        fy[i] = w.fy[i];
        mz[i] = w.mz[i];
    }
    return converged;
}
