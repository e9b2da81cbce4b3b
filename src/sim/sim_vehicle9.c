/* sim_vehicle9.c - equations of motion of the 9-DOF full-car model.
 *
 * Source: Zhang, Dong & Du 2008 (VSD 46:4) section 2, corrected as SPEC.md section 3 says, in
 * ISO 8855 axes. The paper's eqs. 8, 21 and 22 drop angular-momentum terms; here the equations
 * are derived with Kane's method, exactly (no small-angle linearisation of rigid-body terms):
 *
 *   Frame Sv yaws with the vehicle (rate r) and translates with (u0, v, 0) (u0 constant), origin
 *   on the ground below the sprung CG at rest. The sprung mass pivots about P = (0, 0, hra + zs)
 *   on the roll axis (fixed roll-axis concept): its CG is at P + Ry(theta) Rx(phi) (0, 0, hs), so
 *   zs is the heave of the pivot and the CG rises by zs + hs (cos theta cos phi - 1) (SPEC, eq. 1).
 *   Generalised speeds u = (v, w = dzs/dt, p = dphi/dt, q = dtheta/dt, r) for the body and
 *   dzu_i/dt for the unsprung masses, which move laterally and yaw with Sv but do not roll or
 * pitch. Kane: for each speed k, sum over bodies V_k.(F - m a) + W_k.(T - I alpha - w x I w) = 0,
 * with V_k, W_k the partial velocities. This gives M(q) du/dt = f(q, u), a 5x5 symmetric positive
 *   definite system for the body (solved by Cholesky); the unsprung vertical equations decouple
 *   because Sv's z axis is the inertial vertical.
 *
 *   Suspension i (paper eqs. 15-19, signs corrected): a vertical spring-damper between the body
 *   point B_i = P + R (x_i, y_i, 0) and unsprung mass i; extension
 *   e_i = zs - x_i sin(theta) + y_i sin(phi) cos(theta) - zu_i (left side rises with phi > 0);
 *   force on the body Fs0_i - Ks_i e_i - Cs_i de_i/dt (upward) with the static preload Fs0_i; its
 *   generalised forces follow from de_i/du_k (virtual work), so the roll and pitch moments are
 *   the nonlinear ones.
 *   Tyre i: Fz_i = Kt max(0, d0_i - zu_i) (d0 static deflection; clipped at 0, the wheel then
 *   hangs free: wheel lift) (eq. 20 with preloads); lateral force Fy_i and aligning moment Mz_i
 *   from the Magic Formula at the contact patch on the unsprung mass, steered by delta_i:
 *   Fy_i enters the lateral and yaw equations only (eqs. 12, 13, 23), never the roll equation
 *   directly: the lateral force reaches the body through the roll axis.
 *   Load path (rr_load_path): with RR_LOAD_ROLL_AXIS the overturning moment of each axle's
 *   lateral force about its roll centre, M = h_rc sum(Fy) - (h_rc - R0) m_u,axle a_y, is reacted
 *   by the suspension links as a vertical couple +-M/(2t) on that axle's two unsprung masses (the
 *   geometric load transfer of the roll-centre concept); a_y is approximated by the whole
 *   vehicle's sum(Fy)/m so that no acceleration enters the tyre loads. RR_LOAD_PAPER omits the
 *   couple: the tyre loads change only through the springs, as the paper's eqs. 20-21 read.
 *   Frozen unsprung masses (paper figs. 10-11, 16-17): zu_i = 0, Fz_i is the reaction of eq. 20
 *   with d2zu/dt2 = 0, i.e. spring force + unsprung weight + link couple, clipped at 0; the
 *   couple depends on Fy(Fz), so the loads solve a nonlinear 2x2 system (rr_solve_loads, by
 *   Newton to convergence; derivation in sim_internal.h).
 *   Slip angles: eqs. 26-27 (alpha_f = (v + a r)/u0 - delta_f, alpha_r = (v - b r)/u0 - delta_r,
 *   which in ISO axes are the ISO-W slip angles), or per wheel from the contact-point velocity
 *   with atan2. Rear roll steer delta_r = C_dphi phi; camber gamma_i = C_gamma phi
 * (road-referenced).
 *
 * The 3-DOF Segel model (sim_segel3.c) shares this file's tyre, slip, load-path and solver
 * helpers (declared in sim_internal.h).
 *
 * Left out: longitudinal dynamics (u0 constant), tyre vertical damping, relaxation length, road
 * input zg (flat road), anti-pitch geometry, jacking of the body by the links.
 * Validated by tests/test_vehicle.c: static equilibrium, symmetry, RK4 order, roll gradient,
 * yaw gain against the bicycle model, 9-DOF frozen vs 3-DOF.
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"
#include "sim_loads_v4.h"
#include "sim_tyre_v4.h"

/* The 5x5 SPD solve of the 9-DOF model as an LDL^T factorisation written out: no square roots
 * and five divisions (the reciprocals of the pivots) instead of Cholesky's five roots and twenty
 * divisions, which form the longest dependency chain of a derivative evaluation. Split in the
 * factorisation, which needs the mass matrix only (roll and pitch), and the substitutions, which
 * need the forces: derivs9 factors before the tyre forces are evaluated, so that the two
 * dependency chains overlap in the processor. ldl_factor5 returns 0, or -1 if A is not positive
 * definite (a pivot <= 0); it reads the lower triangle. */
typedef struct ldl5 {
    double i0, i1, i2, i3, i4;                               /* reciprocals of the pivots */
    double l10, l20, l30, l40, l21, l31, l41, l32, l42, l43; /* L below the diagonal */
} ldl5;
static inline int ldl_factor5(double A[5][5], ldl5 *F) {
    const double d0 = A[0][0];
    if (!(d0 > 0))
        return -1;
    const double i0 = 1.0 / d0;
    const double l10 = A[1][0] * i0, l20 = A[2][0] * i0, l30 = A[3][0] * i0, l40 = A[4][0] * i0;
    const double d1 = A[1][1] - l10 * A[1][0];
    if (!(d1 > 0))
        return -1;
    const double i1 = 1.0 / d1;
    const double u21 = A[2][1] - l20 * A[1][0], u31 = A[3][1] - l30 * A[1][0],
                 u41 = A[4][1] - l40 * A[1][0]; /* l_k1 d1 */
    const double l21 = u21 * i1, l31 = u31 * i1, l41 = u41 * i1;
    const double d2 = A[2][2] - l20 * A[2][0] - l21 * u21;
    if (!(d2 > 0))
        return -1;
    const double i2 = 1.0 / d2;
    const double u32 = A[3][2] - l30 * A[2][0] - l31 * u21,
                 u42 = A[4][2] - l40 * A[2][0] - l41 * u21; /* l_k2 d2 */
    const double l32 = u32 * i2, l42 = u42 * i2;
    const double d3 = A[3][3] - l30 * A[3][0] - l31 * u31 - l32 * u32;
    if (!(d3 > 0))
        return -1;
    const double i3 = 1.0 / d3;
    const double u43 = A[4][3] - l40 * A[3][0] - l41 * u31 - l42 * u32; /* l43 d3 */
    const double l43 = u43 * i3;
    const double d4 = A[4][4] - l40 * A[4][0] - l41 * u41 - l42 * u42 - l43 * u43;
    if (!(d4 > 0))
        return -1;
    F->i0 = i0;
    F->i1 = i1;
    F->i2 = i2;
    F->i3 = i3;
    F->i4 = 1.0 / d4;
    F->l10 = l10;
    F->l20 = l20;
    F->l30 = l30;
    F->l40 = l40;
    F->l21 = l21;
    F->l31 = l31;
    F->l41 = l41;
    F->l32 = l32;
    F->l42 = l42;
    F->l43 = l43;
    return 0;
}
/* L z = b, then D y = z, then L^T x = y (b becomes x) */
static inline void ldl_subst5(const ldl5 *F, double b[5]) {
    const double z0 = b[0];
    const double z1 = b[1] - F->l10 * z0;
    const double z2 = b[2] - F->l20 * z0 - F->l21 * z1;
    const double z3 = b[3] - F->l30 * z0 - F->l31 * z1 - F->l32 * z2;
    const double z4 = b[4] - F->l40 * z0 - F->l41 * z1 - F->l42 * z2 - F->l43 * z3;
    b[4] = z4 * F->i4;
    b[3] = z3 * F->i3 - F->l43 * b[4];
    b[2] = z2 * F->i2 - F->l32 * b[3] - F->l42 * b[4];
    b[1] = z1 * F->i1 - F->l21 * b[2] - F->l31 * b[3] - F->l41 * b[4];
    b[0] = z0 * F->i0 - F->l10 * b[1] - F->l20 * b[2] - F->l30 * b[3] - F->l40 * b[4];
}

/* ------------------------------------------------------------------------------ 9-DOF */
#if defined(__GNUC__)
#define RR_ALWAYS_INLINE_ inline __attribute__((always_inline))
#else
#define RR_ALWAYS_INLINE_ inline
#endif
/* The 9-DOF derivative; frozen is a constant in each of the two instances below. */
static RR_ALWAYS_INLINE_ int derivs9_body(const rr_model *m, rr_model_cache *c,
                                          const double s[RR_NSTATE], double swa,
                                          double ds[RR_NSTATE], rr_outputs *out, const int frozen) {
    const rr_vehicle *veh = &m->veh;
    const double u0 = m->u0, g = RR_G, hs = veh->hs, ms = veh->ms;
    const double v = s[RR_S_V], r = s[RR_S_R], zs = s[RR_S_ZS], w = s[RR_S_W];
    const double phi = s[RR_S_PHI], p = s[RR_S_P], th = s[RR_S_THETA], q = s[RR_S_Q];
    /* sines and cosines of roll, pitch, the front and rear steer angles and yaw, in one call */
    double delta[4];
    delta[0] = delta[1] = swa / veh->steer_ratio;
    delta[2] = delta[3] = veh->c_delta_phi * phi;
    double sn[5], cs[5];
    rr_fast_sincos4(phi, th, delta[0], delta[2], sn, cs);
    rr_fast_sincos(s[RR_S_PSI], &sn[4], &cs[4]);
    const double sf = sn[0], cf = cs[0], st = sn[1], ct = cs[1];
    const double sd[2] = {sn[2], sn[3]}, cd[2] = {cs[2], cs[3]};
    const double *xi = c->xi, *yi = c->yi;

    /* sprung CG offset from the pivot and its derivatives (ISO: rho = R (0, 0, hs)) */
    const double rho[3] = {hs * cf * st, -hs * sf, hs * cf * ct};
    const double rp[3] = {-hs * sf * st, -hs * cf, -hs * sf * ct}; /* d rho / d phi */
    const double rt[3] = {hs * cf * ct, 0.0, -hs * cf * st};       /* d rho / d theta */
    const double rpp[3] = {-hs * cf * st, hs * sf, -hs * cf * ct};
    const double rpt[3] = {-hs * sf * ct, 0.0, hs * sf * st};
    const double rtt[3] = {-hs * cf * st, 0.0, -hs * cf * ct};
    double rdot[3], Vc[3], Arem[3];
    for (int k = 0; k < 3; k++)
        rdot[k] = rp[k] * p + rt[k] * q;
    Vc[0] = u0 - r * rho[1] + rdot[0];
    Vc[1] = v + r * rho[0] + rdot[1];
    Vc[2] = w + rdot[2];
    for (int k = 0; k < 3; k++)
        Arem[k] = rpp[k] * p * p + 2.0 * rpt[k] * p * q + rtt[k] * q * q;
    Arem[0] += -r * rdot[1] - r * Vc[1];
    Arem[1] += r * rdot[0] + r * Vc[0];

    /* partial velocities of the sprung CG (Sv) and angular velocities (body axes), speeds
     * ordered (v, w, p, q, r): V_v = e_y, V_w = e_z, V_p = rp, V_q = rt, V_r = (-rho_y, rho_x, 0);
     * W_v = W_w = 0, W_p = e_x, and: */
    const double Wq[3] = {0, cf, -sf}, Wr[3] = {-st, ct * sf, ct * cf};
    const double Vr[2] = {-rho[1], rho[0]}; /* V_r, z component 0 */
    const double om[3] = {p - r * st, q * cf + r * ct * sf, -q * sf + r * ct * cf};
    /* angular acceleration remainder: dW_q/dt q + dW_r/dt r */
    const double arem[3] = {-ct * q * r, -sf * p * q + (-st * sf * q + ct * cf * p) * r,
                            -cf * p * q + (-st * cf * q - ct * sf * p) * r};
    const double Ixx = veh->Ixx, Iyy = veh->Iyy, Izz = veh->Izz, Ixz = veh->Ixz;
    /* I a for the inertia I = [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz] */
#define RR_IMUL_(a, o)                                                                             \
    o[0] = Ixx * a[0] - Ixz * a[2];                                                                \
    o[1] = Iyy * a[1];                                                                             \
    o[2] = -Ixz * a[0] + Izz * a[2]
    double Iom[3], Iarem[3], gyro[3];
    RR_IMUL_(om, Iom);
    RR_IMUL_(arem, Iarem);
    gyro[0] = om[1] * Iom[2] - om[2] * Iom[1];
    gyro[1] = om[2] * Iom[0] - om[0] * Iom[2];
    gyro[2] = om[0] * Iom[1] - om[1] * Iom[0];

    /* mass matrix M[k][l] = ms V_k.V_l + W_k.I W_l (and below the right-hand side
     * f[k] = Q[k] - ms V_k.Arem - W_k.(I arem + om x I om)), written out for the nonzero
     * components of the partial velocities above (rt[1] = 0); factored here, before the
     * forces (ldl_factor5) */
    double M[5][5], IWq[3], IWr[3];
    RR_IMUL_(Wq, IWq);
    RR_IMUL_(Wr, IWr);
#undef RR_IMUL_
    const double Tin[3] = {Iarem[0] + gyro[0], Iarem[1] + gyro[1], Iarem[2] + gyro[2]};
    M[0][0] = ms;
    M[0][1] = 0.0;
    M[0][2] = ms * rp[1];
    M[0][3] = 0.0;
    M[0][4] = ms * Vr[1];
    M[1][1] = ms;
    M[1][2] = ms * rp[2];
    M[1][3] = ms * rt[2];
    M[1][4] = 0.0;
    M[2][2] = ms * (rp[0] * rp[0] + rp[1] * rp[1] + rp[2] * rp[2]) + Ixx;
    M[2][3] = ms * (rp[0] * rt[0] + rp[2] * rt[2]) + IWq[0];
    M[2][4] = ms * (rp[0] * Vr[0] + rp[1] * Vr[1]) + IWr[0];
    M[3][3] = ms * (rt[0] * rt[0] + rt[2] * rt[2]) + Wq[1] * IWq[1] + Wq[2] * IWq[2];
    M[3][4] = ms * (rt[0] * Vr[0]) + Wq[1] * IWr[1] + Wq[2] * IWr[2];
    M[4][4] =
        ms * (Vr[0] * Vr[0] + Vr[1] * Vr[1]) + Wr[0] * IWr[0] + Wr[1] * IWr[1] + Wr[2] * IWr[2];
    /* the unsprung masses' share (lateral and yaw with the frame; see below) */
    M[0][0] += c->mu_sum;
    M[0][4] += c->mu_x;
    M[4][4] += c->mu_izz;
    for (int k = 1; k < 5; k++) /* symmetric: ldl_factor5 reads the lower triangle */
        for (int l = 0; l < k; l++)
            M[k][l] = M[l][k];
    ldl5 F;
    if (ldl_factor5(M, &F) != 0)
        return RR_ENONFINITE;

    /* suspension: extension, rate and force on the body (upward) */
    double fs_body[4], dz_dp[4], dz_dq[4];
    const double zu_[4] = {frozen ? 0 : s[RR_S_ZU], frozen ? 0 : s[RR_S_ZU + 1],
                           frozen ? 0 : s[RR_S_ZU + 2], frozen ? 0 : s[RR_S_ZU + 3]};
    const double wu_[4] = {frozen ? 0 : s[RR_S_WU], frozen ? 0 : s[RR_S_WU + 1],
                           frozen ? 0 : s[RR_S_WU + 2], frozen ? 0 : s[RR_S_WU + 3]};
    for (int i = 0; i < 4; i++) {
        double fs0 = c->fs0[i]; /* fz0 - mu g */
        dz_dp[i] = yi[i] * cf * ct;
        dz_dq[i] = -xi[i] * ct - yi[i] * sf * st;
        double e = zs - xi[i] * st + yi[i] * sf * ct - zu_[i];
        double ed = w + dz_dp[i] * p + dz_dq[i] * q - wu_[i];
        fs_body[i] = fs0 - c->ks[i] * e - c->cs[i] * ed; /* ks, cs with their scales */
    }

    /* steering, camber, slip */
    double alpha[4], gam[4];
    gam[0] = gam[1] = gam[2] = gam[3] = veh->c_gamma * phi;
    const int paired = m->opts.slip == RR_SLIP_PAPER && xi[0] == xi[1] && xi[2] == xi[3];
    if (paired) {
        /* eqs. 26-27 do not depend on y_i: one slip angle per axle */
        alpha[0] = alpha[1] = rr_slip_angle(m, v, r, xi[0], yi[0], delta[0]);
        alpha[2] = alpha[3] = rr_slip_angle(m, v, r, xi[2], yi[2], delta[2]);
    } else {
        for (int i = 0; i < 4; i++)
            alpha[i] = rr_slip_angle(m, v, r, xi[i], yi[i], delta[i]);
    }

    /* tyre loads and forces: the free model's loads are states; the frozen model's are
     * predicted (rr_loads_predict), the tyres evaluated there at the same call site, and the
     * loads then solved through that linearisation (rr_loads_finish; rr_solve_loads where it
     * does not apply) */
    const double h_rc = veh->hra + zs;
    double fz[4], fy[4], mz[4], fy_sv[4], fx_sv[4], J[4], defl[4];
    int lin = 0; /* frozen: fz holds the predicted loads and fy, mz the forces there */
    if (!frozen) {
        for (int i = 0; i < 4; i++) {
            defl[i] = c->fz0_kt[i] - zu_[i]; /* fz0 / kt - zu */
            fz[i] = defl[i] > 0 ? veh->kt * defl[i] : 0.0;
        }
    } else {
        lin = rr_loads_predict(m, c, fz);
    }
#if defined(__GNUC__)
    /* both axles paired and lean: rr_tyre_eval_axles_fy_mz's four-lane kernel, taken into this
     * body (sim_tyre_v4.h) */
    const double al[2] = {alpha[0], alpha[2]}, ga[2] = {gam[0], gam[2]};
    const int kern = (!frozen || lin) && __builtin_expect(paired & c->axles.lean, 1) &&
                     axles_lean_body(&c->axles, al, ga, fz, m->u0, NULL, 0, NULL, NULL, fy, mz);
    if (kern && !m->opts.aligning_moment)
        mz[0] = mz[1] = mz[2] = mz[3] = 0.0;
    if (!frozen && !kern)
        rr_tyre_forces4(m, c, alpha, gam, fz, fy, mz);
    lin = lin && kern;
#else
    if (!frozen)
        rr_tyre_forces4(m, c, alpha, gam, fz, fy, mz);
#endif
    if (frozen) {
        /* reactions of eq. 20 with zu'' = 0 and the link couple, which depends on Fy(Fz); fz, fy,
         * mz become the solution's */
        double f0[4];
        const double cd4[4] = {cd[0], cd[0], cd[1], cd[1]}, sd4[4] = {sd[0], sd[0], sd[1], sd[1]};
        for (int i = 0; i < 4; i++)
            f0[i] = fs_body[i] + veh->mu[i] * g;
        (void)rr_loads_finish(m, c, h_rc, f0, alpha, gam, cd4, sd4, lin, fz, fy, mz, fz, fy, mz);
    }
    for (int i = 0; i < 4; i++) {
        fy_sv[i] = fy[i] * cd[i >> 1];
        fx_sv[i] = -fy[i] * sd[i >> 1];
    }
    if (!frozen) /* the frozen model's couple is in its loads; no unsprung equation takes it */
        rr_link_couple(m, c, h_rc, fy_sv, J);

    /* generalised forces (v, w, p, q, r) and the right-hand side */
    double f[5];
    double Q[5] = {0, 0, 0, 0, 0};
    Q[1] = -ms * g;
    Q[2] = ms * g * hs * sf * ct;
    Q[3] = ms * g * hs * cf * st;
    for (int i = 0; i < 4; i++) {
        Q[1] += fs_body[i];
        Q[2] += fs_body[i] * dz_dp[i];
        Q[3] += fs_body[i] * dz_dq[i];
        Q[0] += fy_sv[i];
        Q[4] += xi[i] * fy_sv[i] - yi[i] * fx_sv[i] + mz[i];
    }

    f[0] = Q[0] - ms * Arem[1];
    f[1] = Q[1] - ms * Arem[2];
    f[2] = Q[2] - ms * (rp[0] * Arem[0] + rp[1] * Arem[1] + rp[2] * Arem[2]) - Tin[0];
    f[3] = Q[3] - ms * (rt[0] * Arem[0] + rt[2] * Arem[2]) - (Wq[1] * Tin[1] + Wq[2] * Tin[2]);
    f[4] = Q[4] - ms * (Vr[0] * Arem[0] + Vr[1] * Arem[1]) -
           (Wr[0] * Tin[0] + Wr[1] * Tin[1] + Wr[2] * Tin[2]);
    /* unsprung masses: lateral and yaw with the frame. Mass i at (x_i, y_i) has the remainder
     * acceleration (aux, auy) = (-r (v + r x_i), r (u0 - r y_i)); summed over the wheels,
     * sum mu auy = r (u0 sum mu - r sum mu y) and sum mu (x auy - y aux) = r (u0 sum mu x +
     * v sum mu y) (the r^2 x y terms cancel); the sums are model constants (rr_model_cache). */
    f[0] -= r * (u0 * c->mu_sum - r * c->mu_y);
    f[4] -= r * (u0 * c->mu_x + v * c->mu_y);
    ldl_subst5(&F, f);
    const double vd = f[0], wd = f[1], pd = f[2], qd = f[3], rd = f[4];

    /* unsprung vertical: mu zu'' = Fz - (spring force on the body) - mu g + J */
    for (int i = 0; i < 4; i++) {
        if (frozen) {
            ds[RR_S_ZU + i] = ds[RR_S_WU + i] = 0.0;
            continue;
        }
        ds[RR_S_ZU + i] = s[RR_S_WU + i];
        ds[RR_S_WU + i] = (fz[i] - fs_body[i] - veh->mu[i] * g + J[i]) / veh->mu[i];
    }
    const double spsi = sn[4], cpsi = cs[4];
    ds[RR_S_X] = u0 * cpsi - v * spsi;
    ds[RR_S_Y] = u0 * spsi + v * cpsi;
    ds[RR_S_PSI] = r;
    ds[RR_S_V] = vd;
    ds[RR_S_R] = rd;
    ds[RR_S_ZS] = w;
    ds[RR_S_W] = wd;
    ds[RR_S_PHI] = p;
    ds[RR_S_P] = pd;
    ds[RR_S_THETA] = q;
    ds[RR_S_Q] = qd;
    if (!rr_all_finite(ds, RR_NSTATE))
        return RR_ENONFINITE;

    if (out) {
        /* ay = Arem_y + sum_k V_k,y du_k/dt (V_v,y = 1, V_p,y = rp[1], V_r,y = rho[0]) */
        double ay = Arem[1] + vd + rp[1] * pd + Vr[1] * rd;
        out->swa = swa;
        out->ay = ay;
        out->phidd = pd;
        out->beta = atan(v / u0);
        out->cg_rise = zs + hs * (ct * cf - 1.0);
        rr_wheel_outputs(out, delta, fz, fy, mz, alpha, gam);
        for (int i = 0; i < 4; i++) {
            /* the gap to the ground and the lift flag (frozen: the load's clip) */
            out->gap[i] = frozen ? 0.0 : defl[i] < 0 ? -defl[i] : 0.0;
            out->lifted[i] = frozen ? fz[i] <= 0.0 : defl[i] <= 0;
        }
        out->rcf = rr_rcf(veh, phi, ay, out->cg_rise, pd);
    }
    return RR_OK;
}

/* the two instances, each built for AVX2 where the CPU has it (RR_SIM_CLONES) */
RR_SIM_CLONES static int derivs9_free(const rr_model *m, rr_model_cache *c,
                                      const double s[RR_NSTATE], double swa, double ds[RR_NSTATE],
                                      rr_outputs *out) {
    return derivs9_body(m, c, s, swa, ds, out, 0);
}
RR_SIM_CLONES static int derivs9_frozen(const rr_model *m, rr_model_cache *c,
                                        const double s[RR_NSTATE], double swa, double ds[RR_NSTATE],
                                        rr_outputs *out) {
    return derivs9_body(m, c, s, swa, ds, out, 1);
}

int rr_derivs_cached(const rr_model *m, rr_model_cache *c, const double s[RR_NSTATE], double swa,
                     double ds[RR_NSTATE], rr_outputs *out) {
    if (!rr_all_finite(s, RR_NSTATE) || !isfinite(swa))
        return RR_ENONFINITE;
    if (m->opts.kind == RR_MODEL_3DOF)
        return rr_segel_derivs(m, c, s, swa, ds, out);
    return m->opts.frozen_unsprung ? derivs9_frozen(m, c, s, swa, ds, out)
                                   : derivs9_free(m, c, s, swa, ds, out);
    if (m->opts.kind == RR_MODEL_3DOF)
        return rr_all_finite(s, RR_S_THETA) && isfinite(swa)
                   ? rr_segel_derivs(m, c, s, swa, ds, out)
                   : RR_ENONFINITE;
    return rr_all_finite(s, RR_S_ZU) && isfinite(swa) ? derivs9_frozen(m, c, s, swa, ds, out)
                                                      : RR_ENONFINITE;
}

int rr_derivs(const rr_model *m, double t, const double s[RR_NSTATE], double swa,
              double ds[RR_NSTATE], rr_outputs *out) {
    (void)t;
    rr_model_cache c;
    rr_model_cache_init(m, &c);
    return rr_derivs_cached(m, &c, s, swa, ds, out);
}
