/* sim_internal.h - integrator entry points shared inside src/sim (not public API). */
#ifndef RR_SIM_INTERNAL_H
#define RR_SIM_INTERNAL_H

#include <math.h>

#include "rollreplay/rr_sim.h"

/* The recent converged solves of rr_solve_loads in a run (frozen 9-DOF, 3-DOF), where the next
 * solve starts (the derivation in the comment of rr_solve_loads below): with the integrator's
 * solves per step p known, the newest plus the increment from the solve before, extrapolated over
 * the same increment of the last steps at the same stage (rr_loads_extrap); else the newest plus
 * the increment two solves back (in RK4's order every other derivative lies half a step later
 * than the one before, and the change two solves back spans the same half step). Where the order
 * breaks (split steps, a countersteer's extra derivative) it is still a start near the root. Each
 * solve keeps six lanes: the couples (J_1, J_3) in [0..1], the four wheel loads in [2..5]. */
#define RR_LOADS_HIST 32 /* a power of two */
/* Steps of rr_loads_predict's prediction of the loads (loads_extrap4, as rr_loads_extrap): the
 * increments' polynomial of degree 6 through the last seven steps. In the bench sine (frozen) 5, 6
 * and 7 steps left 5.9 %, 2.4 % and 1.0 % of the solves to new slopes (the start misses the slopes'
 * bound less often), each within 3.5e-10 of a 1e-14 Newton reference in every scene. Needs 7 period
 * < RR_LOADS_HIST. */
#define RR_LOADS_STEPS 7
/* The period of that prediction: RK4's four solves per step (other periods, and none, take
 * rr_solve_loads). */
#define RR_LOADS_FAST_PERIOD 4
typedef struct rr_loads_warm {
    double last[6];             /* the newest solve */
    double d[RR_LOADS_HIST][6]; /* increments, a ring: rr_loads_diff */
    int head;                   /* where the newest increment is */
    int n;                      /* how many solves are in: 0 a cold start (x = 0) */
    /* The integrator's solves per step, at most (RR_LOADS_HIST - 1) / RR_LOADS_STEPS; 0: unknown.
     * rr_simulate sets 4 for RK4 and 0 for DOPRI5, whose adaptive steps (8 ms in the bench sine)
     * change the stage increments too much: 6 gave 3.9 tyre evaluations per solve there, 0
     * gives 3.4. */
    int period;
    /* The curvature bound of each axle's tyre, K_a >= |d2Fy/dFz2| on the load band
     * [kz_lo, kz_hi] (rr_solve_loads: the one-step acceptance), measured at the first solve that
     * can use it (0: not yet; -1: none, the tyre is not on the chain-rule path). */
    double kfy[2], kz_lo[2], kz_hi[2];
    double kfy4[4], kz_lo4[4], kz_hi4[4]; /* per wheel: kfy / 2, kz_lo, kz_hi of its axle */
    /* Bounds of the mixed derivatives |d2Fy/dFz dalpha| and |d2Fy/dFz dgamma| of each axle's tyre
     * on the same band and every slip and camber angle, measured with kfy (-1: none), for
     * rr_loads_accept's slopes from an earlier linearisation point (sim_loads_v4.h). */
    double kfa[2], kfg[2];
    /* rr_loads_accept in this run (set with the bounds): 0 not yet known, 1 yes, -1 no */
    int fast;
    /* That point: loads, slip and camber angles, and the slopes dFy/dFz, dMz/dFz there (ref_ok 0:
     * none to reuse). */
    double ref_z[4], ref_al[2], ref_ga[2], ref_dfy[4], ref_dmz[4];
    int ref_ok;
    /* The prediction for the next solve (loads_extrap4), taken by rr_loads_accept right after
     * its push, while the rest of the derivative runs, so that the next derivative's tyres need
     * not wait for it; valid while next_ok (any other push clears it). */
    double next[4];
    int next_ok;
    long solves, evals, linear; /* solves, tyre evaluations, solves accepted after one step */
    long slopes;                /* rr_loads_accept: evaluations with dFy/dFz (new slopes) */
} rr_loads_warm;

/* The newest solve's lanes (n > 0). */
static inline const double *rr_loads_newest(const rr_loads_warm *w) { return w->last; }
/* The increment from the solve i + 1 back to the one i back (0: to the newest; i < n - 1). */
static inline const double *rr_loads_diff(const rr_loads_warm *w, int i) {
    return w->d[(w->head - i) & (RR_LOADS_HIST - 1)];
}
/* Pushes converged couples x and their wheel loads fz in front (no copying of the older ones).
 * Nullable: fz (zero loads: only a worse start for rr_loads_accept, which then falls back). */
static inline void rr_loads_push(rr_loads_warm *w, const double x[2], const double fz[4]) {
    const double v[6] = {
        x[0], x[1], fz ? fz[0] : 0.0, fz ? fz[1] : 0.0, fz ? fz[2] : 0.0, fz ? fz[3] : 0.0};
    w->head = (w->head + 1) & (RR_LOADS_HIST - 1);
    double *e = w->d[w->head];
    for (int k = 0; k < 6; k++) {
        e[k] = w->n > 0 ? v[k] - w->last[k] : 0.0;
        w->last[k] = v[k];
    }
    w->n += w->n < RR_LOADS_HIST;
    w->next_ok = 0;
}
/* The start from the last `steps` steps at the same stage (rr_solve_loads' derivation below) of
 * the lanes [lo, hi): the newest plus the increment from the solve before, extrapolated by a
 * polynomial of degree steps - 1 through the same increment at the same stage of the last `steps`
 * steps: x[0] + sum_j c_j d(jp - 1), c = (3, -3, 1) for three steps, (5, -10, 10, -5, 1) for
 * five. 1; or 0 with nothing written while the period is unknown or fewer than steps p + 1 solves
 * are in. */
static inline int rr_loads_extrap(const rr_loads_warm *w, int steps, int lo, int hi, double *out) {
    const int p = w->period;
    if (!(p > 0 && steps * p < RR_LOADS_HIST && w->n > steps * p))
        return 0;
    for (int k = lo; k < hi; k++)
        out[k - lo] = 0.0;
    double cj = steps; /* (-1)^(j+1) binomial(steps, j) */
    for (int j = 1; j <= steps; j++) {
        const double *dj = rr_loads_diff(w, j * p - 1);
        for (int k = lo; k < hi; k++)
            out[k - lo] += cj * dj[k];
        cj = -cj * (steps - j) / (j + 1);
    }
    for (int k = lo; k < hi; k++)
        out[k - lo] += w->last[k];
    return 1;
}

/* Model constants the derivative needs at every call, computed once per run by
 * rr_model_cache_init (rr_simulate, rr_step_rk4) and valid while the model is unchanged. */
typedef struct rr_model_cache {
    double xi[4], yi[4];       /* wheel positions in vehicle axes */
    double fz0[4];             /* static wheel loads (rr_static_loads) */
    double fs0[4];             /* spring preloads fz0 - mu g */
    double ks[4], cs[4];       /* ks * ks_scale, cs * cs_scale */
    double fz0_kt[4];          /* static tyre deflections fz0 / kt */
    double mtot;               /* ms + sum mu */
    double mu_sum, mu_x, mu_y; /* sum mu, sum mu x, sum mu y over the unsprung masses */
    double mu_izz;             /* sum mu (x^2 + y^2) + Izz_u: their yaw inertia about the origin */
    double lc_it2[2], lc_mum[2]; /* rr_solve_loads: 1 / (2 t_a), (mu_a,l + mu_a,r) / mtot */
    double seg_el[2], seg_iu0;   /* 3-DOF: roll-stiffness share_a / (2 t_a), 1 / u0 */
    /* The states the model moves, a prefix of the state vector (rr_model_nstate): past it the
     * derivatives are 0 and the states stay as they are, so RK4 skips them (the same bits:
     * s + h 0 = s; bench_sim: 433 instructions per step for 19 states, 303 for the frozen
     * model's 11). The finiteness checks keep the whole vector (cheaper in fours). */
    int nstate;
    rr_tyre_prep tyre[2];     /* prepared front and rear tyres (point into the model) */
    rr_tyre_axles_prep axles; /* both, for the four wheels at once (points to tyre[]) */
    rr_segel_params segel;    /* the 3-DOF model's parameters (rr_segel_from_vehicle) */
    /* The one member the derivative writes (hence the non-const cache on the derivative's
     * path): the run's recent load solves, where the next one starts (rr_loads_warm). Zero
     * from rr_model_cache_init (a cold start), so a cache belongs to one run on one thread; the
     * run's derivatives come in a fixed order, so the same run gives the same bits. */
    rr_loads_warm loads;
} rr_model_cache;
void rr_model_cache_init(const rr_model *m, rr_model_cache *c);

/* rr_derivs with the model's cache (the same results within rr_solve_loads' tolerance: it
 * updates c->loads). */
int rr_derivs_cached(const rr_model *m, rr_model_cache *c, const double s[RR_NSTATE], double swa,
                     double ds[RR_NSTATE], rr_outputs *out);

/* Shared by the 9-DOF and 3-DOF models (sim_wheel.c). */
/* Solves the n x n SPD system A x = b in place by Cholesky: RR_OK, or RR_ENONFINITE if A is not
 * SPD. */
int rr_chol_solve(int n, double A[5][5], double b[5]);
/* Slip angle of a wheel at (xi, yi) steered by delta (ISO-W, tyre axes of the steered wheel):
 * eqs. 26-27 or atan2 (model option). */
static inline double rr_slip_angle(const rr_model *m, double v, double r, double xi, double yi,
                                   double delta) {
    if (m->opts.slip == RR_SLIP_ATAN2) {
        double vx = m->u0 - r * yi, vy = v + r * xi;
        double vxw = vx * cos(delta) + vy * sin(delta);
        double vyw = -vx * sin(delta) + vy * cos(delta);
        return atan2(vyw, fabs(vxw));
    }
    return (v + r * xi) / m->u0 - delta; /* eqs. 26-27 */
}

/* rr_tyre_eval_axles_prep's four-lane path with the forces written to fy[4] and mz[4] (the same
 * bits): 1, or 0 with nothing written where that path does not apply (sim_tyre_mf.c). */
int rr_tyre_eval_axles_fy_mz(const rr_tyre_axles_prep *a, const double alpha[2],
                             const double gamma[2], const double fz[4], double vx, double fy[4],
                             double mz[4]);
/* Tyre lateral forces and aligning moments of the four wheels from loads fz (>= 0). Inline, like
 * rr_link_couple: both run at every derivative. An axle whose two wheels see the same
 * alpha and gamma (always with the paper's slip formula) is evaluated as a pair: same results,
 * tan(alpha) and sin(gamma) taken once. */
static inline void rr_tyre_forces4(const rr_model *m, const rr_model_cache *c,
                                   const double alpha[4], const double gamma[4], const double fz[4],
                                   double fy[4], double mz[4]) {
    if (alpha[0] == alpha[1] && gamma[0] == gamma[1] && alpha[2] == alpha[3] &&
        gamma[2] == gamma[3]) { /* both axles as pairs, evaluated side by side */
        const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gamma[0], gamma[2]};
        if (rr_tyre_eval_axles_fy_mz(&c->axles, al, ga, fz, m->u0, fy, mz)) {
            if (!m->opts.aligning_moment)
                mz[0] = mz[1] = mz[2] = mz[3] = 0.0;
            return;
        }
        rr_tyre_force f[4];
        rr_tyre_eval_axles_prep(&c->axles, al, ga, fz, m->u0, f);
        for (int i = 0; i < 4; i++) {
            fy[i] = f[i].fy;
            mz[i] = m->opts.aligning_moment ? f[i].mz : 0.0;
        }
        return;
    }
    for (int ax = 0; ax < 2; ax++) {
        const int l = 2 * ax, rgt = 2 * ax + 1;
        rr_tyre_force f[2];
        if (alpha[l] == alpha[rgt] && gamma[l] == gamma[rgt]) {
            rr_tyre_eval_axle_prep(&c->tyre[ax], alpha[l], gamma[l], &fz[l], m->u0, f);
        } else {
            rr_tyre_eval_mounted_prep(&c->tyre[ax], +1, alpha[l], gamma[l], fz[l], m->u0, &f[0]);
            rr_tyre_eval_mounted_prep(&c->tyre[ax], -1, alpha[rgt], gamma[rgt], fz[rgt], m->u0,
                                      &f[1]);
        }
        for (int k = 0; k < 2; k++) {
            fy[l + k] = f[k].fy;
            mz[l + k] = m->opts.aligning_moment ? f[k].mz : 0.0;
        }
    }
}

/* Roll-axis load path: vertical link couple per wheel (upward on unsprung mass i), 0 for the
 * paper load path. */
static inline void rr_link_couple(const rr_model *m, const rr_model_cache *c, double h_rc,
                                  const double fy_sv[4], double J[4]) {
    const rr_vehicle *veh = &m->veh;
    if (m->opts.load_path == RR_LOAD_PAPER) {
        J[0] = J[1] = J[2] = J[3] = 0.0;
        return;
    }
    const double mtot = c->mtot;
    double ay = (fy_sv[0] + fy_sv[1] + fy_sv[2] + fy_sv[3]) / mtot;
    double R0 = veh->tyre_radius;
    for (int ax = 0; ax < 2; ax++) {
        int l = 2 * ax, rgt = 2 * ax + 1;
        double t = ax == 0 ? veh->tf : veh->tr;
        double M = h_rc * (fy_sv[l] + fy_sv[rgt]) - (h_rc - R0) * (veh->mu[l] + veh->mu[rgt]) * ay;
        J[l] = M / (2.0 * t);    /* pushes the left unsprung mass up ... */
        J[rgt] = -M / (2.0 * t); /* ... and the right one down when M > 0 (left turn) */
    }
}

/* Tyre loads of the models without wheel dynamics: the 9-DOF model with frozen unsprung masses
 * and the 3-DOF model.
 *
 * What is solved. Wheel i has a load f0_i that does not depend on the tyre forces (frozen 9-DOF:
 * spring force on the body + unsprung weight, eq. 20 with zu'' = 0; 3-DOF: static load +
 * elastic roll moment split by the axles' roll stiffness) and, with the roll-axis load path, the
 * link couple J_i of its axle on top:
 *     Fz_i = max(0, f0_i - J_i),  J_1 = -J_2 = G_f,  J_3 = -J_4 = G_r,
 *     G_a = (h S_a - (h - R0)(mu_a,l + mu_a,r) a_y) / (2 t_a),  a_y = (S_f + S_r) / mtot,
 *     S_a = cos(delta_a) (Fy_a,l(Fz_a,l) + Fy_a,r(Fz_a,r))       (rr_link_couple).
 * G is linear in the lateral forces, but the forces are not linear in the loads: the Magic
 * Formula's load sensitivity (Dy = mu_y(dfz) Fz, Kya's sin(2 atan(Fz / ...)), By, SHy) makes
 * Fy(Fz) concave, which is the mechanism by which load transfer costs an axle grip. So the
 * unknowns (the two axle couples x = (J_1, J_3)) enter nonlinearly and there is no closed form:
 *     R(x) = x - G(S(x)) = 0,   dR/dx = I - dG/dS dS/dx,
 *     dS_a/dx_a = cos(delta_a) (dFy_a,r/dFz [Fz_a,r > 0] - dFy_a,l/dFz [Fz_a,l > 0]),
 *     dG_a/dx_b = (h [a = b] - (h - R0) mu_a / mtot) dS_b/dx_b / (2 t_a).
 * Newton's method on this 2x2 system, from the run's previous converged x (warm start,
 * rr_model_cache.loads, rr_loads_warm; x = 0 at a run's first derivative), with dFy/dFz by the
 * chain rule through the Magic Formula (rr_tyre_eval_axles_dfz; a forward difference where it does
 * not apply) at the first evaluation; later steps keep that Jacobian (chord steps, evaluations
 * without dFy/dFz) while each shrinks the residual a hundredfold, else it is taken afresh,
 * until both residuals are below RR_LOADS_RTOL of their axle's load.
 *
 * The start. With the integrator's solves per step known (rr_loads_warm.period: RK4's 4), the start
 * is the newest solve plus the change from the one before, extrapolated quadratically over the
 * last three steps at the same stage: x_k ~ x_k-1 + 3 d_k-p - 3 d_k-2p + d_k-3p, d_j = x_j -
 * x_j-1. Each d is one stage's increment, a smooth function of the step, so the start misses by
 * O(h^3) in the step's scale: in the bench sine (frozen) 5e-8 N median, 1e-4 N at the 99th
 * percentile, against 2e-3 and 4e-2 N for the former newest + (x_k-2 - x_k-3), which remains the
 * start for other orders (and until 3 period + 1 solves are in). In a run the models take their
 * loads through rr_loads_predict and rr_loads_accept first (sim_loads_v4.h: the tyres linearised at
 * loads predicted the same way over RR_LOADS_STEPS steps); this solve is its fallback.
 *
 * The one-step acceptance. After a Newton step dx from x0 with the chain-rule dFy/dFz of the
 * evaluation at x0, the load of wheel i changes by dz_i = -+dx_a (exactly), and the forces at x1
 * = x0 + dx are Fy_i(x0) + dFy_i/dFz dz_i + r_i with |r_i| <= K_a dz_i^2 / 2 (Taylor, K_a >=
 * |d2Fy/dFz2| of axle a's tyre over the loads crossed). The step solves the linearised equations
 * exactly, so with those linearised forces J = G(S_lin) = x1 and the true residual is
 * R_a(x1) = -sum_b dG_a/dS_b (S_b - S_b,lin), hence
 *     |R_a(x1)| <= (|h - k_a| e_a + |k_a| e_b) / (2 t_a),
 *     e_b = (|cd_b,l| + |cd_b,r|) K_b dx_b^2 / 2,   k_a = (h - R0) mu_a / mtot.
 * Where that bound is within the tolerance of both axles, x1 is accepted with the linearised forces
 * (and Mz + dMz/dFz dz) without evaluating the tyres there; else the tyres are evaluated at x1 (the
 * fallback) and the iteration goes on. K_a is measured once per run (loads_curvature in
 * sim_wheel.c: twice the largest |d2Fy/dFz2| over a grid of loads 0.01-4 Fz0', slip angles and
 * cambers; PacejkaBook_Defaults.tir: 7.6e-4 /N, the grid maximum 3.8e-4, an eight times finer
 * grid's 3.95e-4); the acceptance needs both loads of a wheel in that band (or a lifted wheel that
 * stays lifted) and the chain-rule path, so only lean MF 6.1 sets use it. In a run 1e-12 of a 7 kN
 * axle load is 7e-9 N: steps up to ~1e-2 N pass. The step is taken even from a start already
 * within the tolerance (15-25 % of the solves; testing for it first was a mispredicted branch).
 * In the bench sine all but 41 of 100005 solves (frozen; 3-DOF 29) take one evaluation, the
 * fallback and a run's first solves the rest; the residual re-evaluated at the accepted points
 * (a debug build) was at most 0.11 of the tolerance (paper scenes, bench, the scenes/ files frozen
 * and 3-DOF). A chord step from the start with a stale Jacobian (the slopes of the run's last
 * chain-rule evaluation, a plain evaluation at x0, the bound widened by each wheel's slope error K
 * |Fz - Fz~| + K_alpha |alpha - alpha~| + K_gamma |gamma - gamma~| times |dz|, mixed derivatives
 * measured per run: 30 and 3.4 /rad) was tried (issue 16, branch wip/sim5-chord). With this
 * start the RK4 stages at a new time (alpha moves ~3e-4 rad, the start misses by ~1e-5 N frozen)
 * refuse it, so half the solves used it; with a quartic start over four steps 92 % (frozen) and
 * 94 % (3-DOF) did. Neither was faster (bench_sim 5 - V pairs: frozen 1400 -> 1438 ns/step,
 * 3-DOF 1202 -> 1246): leaving out dFy/dFz saves 20-30 ns per tyre call in isolation, but in the
 * run that saving did not show and the chord bookkeeping and its scan cost as much or more.
 * Before: one evaluation with dFy/dFz and 1.03 without per solve, the second to check the residual.
 * The four fixed-point iterations used before the Newton solve were not converged: their
 * contraction factor |dG/dS dS/dx| reaches 0.2-0.6 at large load transfer, and at the 4th iteration
 * J still changed by up to 1.1 %. The returned loads, forces and couples are those of the last
 * evaluation, or of the accepted linearisation (J = G(S) there; Fz from the x it was evaluated at,
 * |x - J| <= the tolerance). */
#define RR_LOADS_RTOL 1e-12
#define RR_LOADS_MAXIT 20
typedef struct rr_wheel_loads {
    double fz[4], fy[4], mz[4]; /* loads, lateral forces, aligning moments */
    double fy_sv[4], fx_sv[4];  /* the forces in the vehicle axes */
    double J[4];                /* link couples, upward on unsprung mass i */
    double res[2];              /* the last residuals x - G (front, rear), N */
    int iters;                  /* tyre evaluations used */
    int converged;              /* 1 if the residuals met the tolerance */
} rr_wheel_loads;
/* The solve's tolerances (RR_LOADS_RTOL of each axle's load) and the couple's coefficients
 * g[a][b] = dG_a/dS_b = ([a = b] h - (h - R0) mu_a / mtot) / (2 t_a) at the roll centre height h.
 */
typedef struct rr_loads_coef {
    double tol[2], g[2][2];
} rr_loads_coef;
static inline rr_loads_coef rr_loads_coeffs(const rr_model *m, const rr_model_cache *c, double h_rc,
                                            const double f0[4]) {
    const double hm = h_rc - m->veh.tyre_radius, k0 = hm * c->lc_mum[0], k1 = hm * c->lc_mum[1];
    const rr_loads_coef k = {
        {RR_LOADS_RTOL * (fabs(f0[0]) + fabs(f0[1])), RR_LOADS_RTOL * (fabs(f0[2]) + fabs(f0[3]))},
        {{(h_rc - k0) * c->lc_it2[0], -k0 * c->lc_it2[0]},
         {-k1 * c->lc_it2[1], (h_rc - k1) * c->lc_it2[1]}}};
    return k;
}
/* The couples of the load solve from the vehicle-axes forces: J_l = G_a = sum_b g[a][b] S_b,
 * J_r = -G_a, S_b = fy_sv,l + fy_sv,r (rr_link_couple's G, linear in S, with the coefficients of
 * rr_loads_coeffs). */
static inline void rr_loads_couple(const double g[2][2], const double fy_sv[4], double J[4]) {
    const double S0 = fy_sv[0] + fy_sv[1], S1 = fy_sv[2] + fy_sv[3];
    J[0] = g[0][0] * S0 + g[0][1] * S1;
    J[1] = -J[0];
    J[2] = g[1][0] * S0 + g[1][1] * S1;
    J[3] = -J[2];
}
/* warm: the start (rr_loads_warm; NULL or n = 0: cold), the converged couples pushed in front
 * (left as they came if the solve did not converge to finite values). */
int rr_solve_loads(const rr_model *m, const rr_model_cache *c, double h_rc, const double f0[4],
                   const double alpha[4], const double gamma[4], const double cd[4],
                   const double sd[4], rr_loads_warm *warm, rr_wheel_loads *w);

/* rr_solve_loads with its warm start in c and only the loads and forces kept (the models'
 * fallback from rr_loads_accept; a call, off the derivative's inlined path); its converged. */
int rr_solve_loads_forces(const rr_model *m, rr_model_cache *c, double h_rc, const double f0[4],
                          const double alpha[4], const double gamma[4], const double cd[4],
                          const double sd[4], double fz[4], double fy[4], double mz[4]);

/* 1 if rr_loads_accept applies to the run, measuring the tyres' bounds (rr_loads_warm) once the
 * history for its prediction is in; 0 not (yet) (sim_wheel.c). Only the lean MF 6.1 sets of the
 * four-lane kernel (no curvature Ey, no |gamma| terms): in the other sets Ey is clamped at 1 and
 * changes with sgn(alpha_y) (4.E24; Sedan_Pac02Tire.tir's PEY3 = -10, PEY4 = -760 reach the clamp
 * within the load band), so dFy/dFz has steps and twice a grid's largest |d2Fy/dFz2| grows under
 * refinement instead of settling (Sedan_Pac02Tire.tir, cambers within 35 deg: 1.06, 0.25, 2.37 /N
 * on 16x17x7, 64x65x9 and 128x129x17 grids; mf_185_80R14.tir 0.039, 0.068, 0.17;
 * PacejkaBook_Defaults.tir 4.81e-4, 4.98e-4, 5.01e-4): no bound to hold the linearisation to, so
 * they keep the Newton iteration, whose residuals are evaluated. */
int rr_loads_fast_init(const rr_model *m, rr_model_cache *c);

/* Copies the per-wheel steer, loads, forces, slip and camber into out and computes the LTR per
 * axle and whole from the loads (gap and lift flags are the model's to set). */
void rr_wheel_outputs(rr_outputs *out, const double delta[4], const double fz[4],
                      const double fy[4], const double mz[4], const double alpha[4],
                      const double gamma[4]);
/* 1 if all n values are finite: x * 0 is 0 for a finite x and NaN for inf or NaN, so the sums
 * stay 0 (in any order) unless one value is not finite. Inline: it runs twice per derivative. */
static inline int rr_all_finite(const double *x, int n) {
    double z0 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
    int i = 0;
    for (; i + 3 < n; i += 4) {
        z0 += x[i] * 0.0;
        z1 += x[i + 1] * 0.0;
        z2 += x[i + 2] * 0.0;
        z3 += x[i + 3] * 0.0;
    }
    for (; i < n; i++)
        z0 += x[i] * 0.0;
    return (z0 + z1) + (z2 + z3) == 0.0;
}
/* The derivatives (9-DOF, 3-DOF) are each built for AVX2 too where the CPU has it, picked at load
 * time (IEEE double either way, no fma: the same bits); the four-lane tyre kernel inlined into
 * them (sim_tyre_v4.h) then runs in 256-bit vectors. */
#if defined(__GNUC__) && defined(__x86_64__)
#define RR_SIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RR_SIM_CLONES
#endif
/* The 3-DOF Segel model's derivative (sim_segel3.c). */
int rr_segel_derivs(const rr_model *m, rr_model_cache *c, const double s[RR_NSTATE], double swa,
                    double ds[RR_NSTATE], rr_outputs *out);

/* The prefix of the state vector that model m moves: all RR_NSTATE for the 9-DOF model, up to
 * the unsprung masses (RR_S_ZU) with them frozen, and for the 3-DOF model up to the pitch
 * (RR_S_THETA: path, yaw, lateral, heave (held 0) and roll). */
static inline int rr_model_nstate(const rr_model *m) {
    return m->opts.kind == RR_MODEL_3DOF ? RR_S_THETA
           : m->opts.frozen_unsprung     ? RR_S_ZU
                                         : RR_NSTATE;
}

/* RK4 step of size h from st, with k1 = f(t, s) already evaluated, over the model's moving states
 * (c->nstate; the others keep their values). All or nothing. swa_end, if not NULL, receives the
 * hand-wheel angle at the new st->t (the last stage's). */
int rr_rk4_step_k1(const rr_model *m, rr_model_cache *c, const rr_steer *sr, rr_state *st, double h,
                   const double k1[RR_NSTATE], double *swa_end);

/* One Dormand-Prince 5(4) trial step: y_out = 5th-order solution, k7_out = f(t+h, y_out) (the
 * next step's k1: FSAL), err_norm = RMS of the error estimate scaled by atol + rtol |y|. */
int rr_dopri5_try(const rr_model *m, rr_model_cache *c, const rr_steer *sr, const rr_state *st,
                  double h, const double k1[RR_NSTATE], double rtol, double atol,
                  double y_out[RR_NSTATE], double k7_out[RR_NSTATE], double *err_norm);

/* Fast atan, sin, cos, sin and cos together, tan (sim_tyre_mf.c): within a few ulp of libm,
 * deterministic; libm's value outside their fast range (|x| >= 2^60 for atan, >= 1e5 for the
 * others) and for inf and NaN. */
double rr_fast_atan(double x);
double rr_fast_sin(double x);
double rr_fast_cos(double x);
void rr_fast_sincos(double x, double *sn, double *cs);
/* rr_fast_sincos of x[0..n-1] in one call (the same values) */
void rr_fast_sincos_n(int n, const double *x, double *sn, double *cs);
/* rr_fast_sincos of x0..x3 in one call (the same values) */
void rr_fast_sincos4(double x0, double x1, double x2, double x3, double sn[4], double cs[4]);
/* rr_fast_sincos4 of three angles and rr_fast_sincos of a fourth of any size y (a heading) in one
 * call (the same values): y reduced as rr_fast_sincos reduces it, its polynomials in the fourth
 * lane of the three small angles' */
void rr_fast_sincos3_1(double x0, double x1, double x2, double y, double sn[4], double cs[4]);
double rr_fast_tan(double x);

#endif
