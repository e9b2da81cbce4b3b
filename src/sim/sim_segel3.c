/* sim_segel3.c - equations of motion of the 3-DOF Segel roll-yaw model (paper section 3).
 *
 * Source: Segel 1956 as used by Zhang, Dong & Du 2008 section 3, with Table A2 derived from the
 * 9-DOF vehicle (rr_segel_from_vehicle, checked against the paper's table by test_vehicle), in
 * ISO 8855 axes. Lateral v, roll phi and yaw r about the whole vehicle's CG: the sprung mass (CG
 * c ahead of it, hs above the roll axis at hra) rolls against the roll stiffness and damping
 * K_R = sum Ks t^2 and C_R = sum Cs t^2; the non-rolling (unsprung) mass is one rigid body at
 * e behind the CG with its own yaw inertia. Derived by Kane's method like the 9-DOF model
 * (sim_vehicle9.c), nonlinear in phi (the rolled body's Iyy enters at second order).
 * Tyre loads: the static loads plus the elastic roll moment K_R phi + C_R p split by the axles'
 * roll-stiffness shares, plus the same link couple as the 9-DOF model's roll-axis load path
 * (it depends on Fy(Fz): rr_solve_loads, Newton to convergence, derivation in sim_internal.h).
 * Slip, camber, roll steer and the Magic Formula are the 9-DOF model's (helpers in sim_wheel.c).
 * Left out: heave, pitch, unsprung vertical motion (the 3-DOF model has none), u0 variation.
 * Validated by tests/test_vehicle.c: static equilibrium, the roll gradient against
 * ms hs / (K_R - ms g hs), and agreement with the 9-DOF model with frozen unsprung masses in the
 * linear range (0.04-0.2 %).
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"
#include "sim_loads_v4.h"

/* State use: v is the lateral velocity of the ground point below the whole-vehicle CG, x, y the
 * path of that point; outputs report v at the sprung CG's ground point (v + c r), like 9-DOF. */
RR_SIM_CLONES int rr_segel_derivs(const rr_model *m, rr_model_cache *mc, const double s[RR_NSTATE],
                                  double swa, double ds[RR_NSTATE], rr_outputs *out) {
    const rr_vehicle *veh = &m->veh;
    const rr_segel_params *sp = &mc->segel;
    const double u0 = m->u0, g = RR_G, hs = sp->hs, ms = sp->ms, c = sp->c;
    const double v = s[RR_S_V], r = s[RR_S_R], phi = s[RR_S_PHI], p = s[RR_S_P];
    /* sines and cosines of roll, the front and rear steer angles and yaw, as the 9-DOF model
     * takes them (rr_fast_sincos3_1: rr_fast_sincos4's and rr_fast_sincos' values, within a few
     * ulp of libm, deterministic) */
    double delta[4];
    delta[0] = delta[1] = swa / veh->steer_ratio;
    delta[2] = delta[3] = veh->c_delta_phi * phi;
    double sn[4], cs[4];
    rr_fast_sincos3_1(phi, delta[0], delta[2], s[RR_S_PSI], sn, cs);
    const double spsi = sn[3], cpsi = cs[3];
    const double sf = sn[0], cf = cs[0];

    /* sprung CG relative to the origin: (c, -hs sin phi, hra + hs cos phi) */
    const double rho_y = -hs * sf, rdy = -hs * cf * p, rdz = -hs * sf * p;
    const double Vc[3] = {u0 - r * rho_y, v + r * c + rdy, rdz};
    double Arem[3] = {0.0, hs * sf * p * p, -hs * cf * p * p};
    Arem[0] += -r * rdy - r * Vc[1];
    Arem[1] += r * Vc[0];
    /* speeds (v, p, r): the partial velocities of the sprung CG V_v = (0, 1, 0), V_p = (0,
     * -hs cf, -hs sf), V_r = (-rho_y, c, 0) and angular velocities W_v = 0, W_p = (1, 0, 0),
     * W_r = (0, sf, cf) (body axes), written out below for their nonzero components */
    const double om[3] = {p, r * sf, r * cf};
    const double arem[3] = {0.0, cf * p * r, -sf * p * r};
    /* Table A2 has no Iyy: a rolled body yawing also turns about its own y axis, so the 9-DOF
     * vehicle's Iyy is used (it only matters at second order in phi). I = [Ixx 0 -Ixz; 0 Iyy 0;
     * -Ixz 0 Izz]. */
    const double Ixx = sp->Ixx_s, Ixz = sp->Ixz_s, Izz = sp->Izz_s, Iyy = veh->Iyy;
    const double Iom[3] = {Ixx * om[0] - Ixz * om[2], Iyy * om[1], -Ixz * om[0] + Izz * om[2]};
    const double Iarem[3] = {-Ixz * arem[2], Iyy * arem[1], Izz * arem[2]};
    const double gyro[3] = {om[1] * Iom[2] - om[2] * Iom[1], om[2] * Iom[0] - om[0] * Iom[2],
                            om[0] * Iom[1] - om[1] * Iom[0]};
    const double Vp1 = -hs * cf, Vp2 = -hs * sf, Vr0 = -rho_y;

    /* wheel positions from the vehicle CG */
    const double xi[4] = {sp->a, sp->a, -sp->b, -sp->b};
    const double yi[4] = {veh->tf, -veh->tf, veh->tr, -veh->tr};
    double alpha[4], gam[4];
    gam[0] = gam[1] = gam[2] = gam[3] = veh->c_gamma * phi;
    if (m->opts.slip == RR_SLIP_PAPER) { /* eqs. 26-27 do not depend on y_i: one per axle */
        alpha[0] = alpha[1] = (v + r * xi[0]) * mc->seg_iu0 - delta[0];
        alpha[2] = alpha[3] = (v + r * xi[2]) * mc->seg_iu0 - delta[2];
    } else {
        for (int i = 0; i < 4; i++)
            alpha[i] = rr_slip_angle(m, v, r, xi[i], yi[i], delta[i]);
    }
    /* the loads predicted and the tyres evaluated there (rr_loads_predict; the four-lane
     * kernel, sim_tyre_v4.h), before the loads' own terms */
    double zp[4], fyp[4], mzp[4];
    const int lin = rr_loads_predict_forces(m, mc, alpha, gam, zp, fyp, mzp);
    /* tyre loads: static + elastic roll moment per axle + link couple, which depends on Fy(Fz):
     * solved by rr_loads_finish (sim_loads_v4.h; rr_solve_loads, derivation in sim_internal.h) */
    double f0[4];
    const double mroll = sp->k_roll * phi + sp->c_roll * p;
    double cd[4], sd[4]; /* the steer angles' cosines and sines */
    for (int i = 0; i < 4; i++) {
        cd[i] = cs[1 + (i >> 1)];
        sd[i] = sn[1 + (i >> 1)];
    }
    for (int ax = 0; ax < 2; ax++) {
        const double d_el = mroll * mc->seg_el[ax]; /* phi > 0: right side loaded */
        for (int k = 0; k < 2; k++) {
            int i = 2 * ax + k;
            f0[i] = mc->fz0[i] + (k == 0 ? -d_el : d_el); /* rr_static_loads + elastic part */
        }
    }
    double fz[4], fy[4], mz[4], fy_sv[4], fx_sv[4];
    (void)rr_loads_finish(m, mc, veh->hra, f0, alpha, gam, cd, sd, lin, zp, fyp, mzp, fz, fy, mz);
    for (int i = 0; i < 4; i++) { /* as rr_solve_loads takes them */
        fy_sv[i] = fy[i] * cd[i];
        fx_sv[i] = -fy[i] * sd[i];
    }

    double Q[3] = {0, 0, 0};
    Q[1] = ms * g * hs * sf - mroll;
    for (int i = 0; i < 4; i++) {
        Q[0] += fy_sv[i];
        Q[2] += xi[i] * fy_sv[i] - yi[i] * fx_sv[i] + mz[i];
    }
    /* Kane: M[k][l] = ms V_k.V_l + W_k.I W_l (plus the non-rolling mass at x = -e, lateral and
     * yaw, own yaw inertia Izz_u), f[k] = Q[k] - ms V_k.Arem - W_k.(I arem + om x I om) */
    const double mu = sp->mu, e = sp->e;
    const double M00 = ms + mu, M10 = ms * Vp1, M11 = ms * (Vp1 * Vp1 + Vp2 * Vp2) + Ixx;
    const double M20 = ms * c - mu * e, M21 = ms * (c * Vp1) - Ixz * cf;
    const double M22 =
        ms * (Vr0 * Vr0 + c * c) + (sf * Iyy * sf + cf * Izz * cf) + (mu * e * e + sp->Izz_u);
    double f[3];
    f[0] = Q[0] - ms * Arem[1] - mu * r * u0;
    f[1] = Q[1] - ms * (Vp1 * Arem[1] + Vp2 * Arem[2]) - (Iarem[0] + gyro[0]);
    f[2] = Q[2] - ms * (Vr0 * Arem[0] + c * Arem[1]) -
           (sf * (Iarem[1] + gyro[1]) + cf * (Iarem[2] + gyro[2])) + mu * e * r * u0;
    /* the 3 x 3 SPD solve by LDL^T, written out (three divisions, no roots) */
    if (!(M00 > 0))
        return RR_ENONFINITE;
    const double i0 = 1.0 / M00, l10 = M10 * i0, l20 = M20 * i0;
    const double d1 = M11 - l10 * M10;
    if (!(d1 > 0))
        return RR_ENONFINITE;
    const double i1 = 1.0 / d1, u21 = M21 - l20 * M10, l21 = u21 * i1;
    const double d2 = M22 - l20 * M20 - l21 * u21;
    if (!(d2 > 0))
        return RR_ENONFINITE;
    const double i2 = 1.0 / d2; /* (the mass matrix is factored while the loads are solved) */
    const double z1 = f[1] - l10 * f[0], z2 = f[2] - l20 * f[0] - l21 * z1;
    f[2] = z2 * i2;
    f[1] = z1 * i1 - l21 * f[2];
    f[0] = f[0] * i0 - l10 * f[1] - l20 * f[2];
    const double vd = f[0], pd = f[1], rd = f[2];

    memset(ds, 0, sizeof(double) * RR_NSTATE);
    ds[RR_S_X] = u0 * cpsi - v * spsi;
    ds[RR_S_Y] = u0 * spsi + v * cpsi;
    ds[RR_S_PSI] = r;
    ds[RR_S_V] = vd;
    ds[RR_S_R] = rd;
    ds[RR_S_PHI] = p;
    ds[RR_S_P] = pd;
    if (!rr_all_finite(ds, RR_NSTATE))
        return RR_ENONFINITE;
    if (out) {
        const double ay = Arem[1] + vd + Vp1 * pd + c * rd; /* Arem_y + sum_k V_k,y du_k/dt */
        out->swa = swa;
        out->ay = ay;
        out->phidd = pd;
        out->beta = atan((v + c * r) / u0);
        out->cg_rise = hs * (cf - 1.0);
        rr_wheel_outputs(out, delta, fz, fy, mz, alpha, gam);
        for (int i = 0; i < 4; i++) { /* no wheel travel: lifted means the load is clipped */
            out->gap[i] = 0.0;
            out->lifted[i] = fz[i] <= 0.0;
        }
        out->rcf = rr_rcf(veh, phi, ay, out->cg_rise, pd);
    }
    return RR_OK;
}
