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

/* State use: v is the lateral velocity of the ground point below the whole-vehicle CG, x, y the
 * path of that point; outputs report v at the sprung CG's ground point (v + c r), like 9-DOF. */
int rr_segel_derivs(const rr_model *m, rr_model_cache *mc, const double s[RR_NSTATE], double swa,
                    double ds[RR_NSTATE], rr_outputs *out) {
    const rr_vehicle *veh = &m->veh;
    const rr_segel_params sp = mc->segel;
    const double u0 = m->u0, g = RR_G, hs = sp.hs, ms = sp.ms, c = sp.c;
    const double v = s[RR_S_V], r = s[RR_S_R], phi = s[RR_S_PHI], p = s[RR_S_P];
    /* sines and cosines of roll, the front and rear steer angles and yaw, as the 9-DOF model
     * takes them (rr_fast_sincos4, rr_fast_sincos: within a few ulp of libm, deterministic) */
    double delta[4];
    delta[0] = delta[1] = swa / veh->steer_ratio;
    delta[2] = delta[3] = veh->c_delta_phi * phi;
    double sn[4], cs[4], spsi, cpsi;
    rr_fast_sincos4(phi, delta[0], delta[2], 0.0, sn, cs);
    rr_fast_sincos(s[RR_S_PSI], &spsi, &cpsi);
    const double sf = sn[0], cf = cs[0];

    /* sprung CG relative to the origin: (c, -hs sin phi, hra + hs cos phi) */
    const double rho_y = -hs * sf, rdy = -hs * cf * p, rdz = -hs * sf * p;
    const double Vc[3] = {u0 - r * rho_y, v + r * c + rdy, rdz};
    double Arem[3] = {0.0, hs * sf * p * p, -hs * cf * p * p};
    Arem[0] += -r * rdy - r * Vc[1];
    Arem[1] += r * Vc[0];
    /* speeds (v, p, r) */
    const double Vk[3][3] = {{0, 1, 0}, {0, -hs * cf, -hs * sf}, {-rho_y, c, 0}};
    const double Wk[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, sf, cf}};
    const double om[3] = {p, r * sf, r * cf};
    const double arem[3] = {0.0, cf * p * r, -sf * p * r};
    /* Table A2 has no Iyy: a rolled body yawing also turns about its own y axis, so the 9-DOF
     * vehicle's Iyy is used (it only matters at second order in phi) */
    const double I[3][3] = {{sp.Ixx_s, 0, -sp.Ixz_s}, {0, veh->Iyy, 0}, {-sp.Ixz_s, 0, sp.Izz_s}};
    double Iom[3], Iarem[3], gyro[3];
    for (int a = 0; a < 3; a++) {
        Iom[a] = I[a][0] * om[0] + I[a][1] * om[1] + I[a][2] * om[2];
        Iarem[a] = I[a][0] * arem[0] + I[a][1] * arem[1] + I[a][2] * arem[2];
    }
    gyro[0] = om[1] * Iom[2] - om[2] * Iom[1];
    gyro[1] = om[2] * Iom[0] - om[0] * Iom[2];
    gyro[2] = om[0] * Iom[1] - om[1] * Iom[0];

    /* wheel positions from the vehicle CG */
    const double xi[4] = {sp.a, sp.a, -sp.b, -sp.b};
    const double yi[4] = {veh->tf, -veh->tf, veh->tr, -veh->tr};
    double alpha[4], gam[4];
    for (int i = 0; i < 4; i++) {
        gam[i] = veh->c_gamma * phi;
        alpha[i] = rr_slip_angle(m, v, r, xi[i], yi[i], delta[i]);
    }
    /* tyre loads: static + elastic roll moment per axle + link couple, which depends on Fy(Fz):
     * solved by rr_solve_loads (the derivation is in sim_internal.h) */
    double f0[4], fz[4], fy[4], mz[4], fy_sv[4], fx_sv[4];
    const double mroll = sp.k_roll * phi + sp.c_roll * p;
    const double share[2] = {sp.k_roll_front_share, 1.0 - sp.k_roll_front_share};
    double cd[4], sd[4]; /* the steer angles' cosines and sines */
    for (int i = 0; i < 4; i++) {
        cd[i] = cs[1 + (i >> 1)];
        sd[i] = sn[1 + (i >> 1)];
    }
    for (int ax = 0; ax < 2; ax++) {
        double t = ax == 0 ? veh->tf : veh->tr;
        double d_el = share[ax] * mroll / (2.0 * t); /* phi > 0: right side loaded */
        for (int k = 0; k < 2; k++) {
            int i = 2 * ax + k;
            f0[i] = mc->fz0[i] + (k == 0 ? -d_el : d_el); /* rr_static_loads + elastic part */
        }
    }
    rr_wheel_loads wl;
    rr_solve_loads(m, mc, veh->hra, f0, alpha, gam, cd, sd, &mc->loads, &wl);
    for (int i = 0; i < 4; i++) {
        fz[i] = wl.fz[i];
        fy[i] = wl.fy[i];
        mz[i] = wl.mz[i];
        fy_sv[i] = wl.fy_sv[i];
        fx_sv[i] = wl.fx_sv[i];
    }

    double Q[3] = {0, 0, 0};
    Q[1] = ms * g * hs * sf - mroll;
    for (int i = 0; i < 4; i++) {
        Q[0] += fy_sv[i];
        Q[2] += xi[i] * fy_sv[i] - yi[i] * fx_sv[i] + mz[i];
    }
    double M[5][5] = {{0}}, f[5] = {0};
    for (int k = 0; k < 3; k++) {
        for (int l = 0; l <= k; l++) {
            double mv = ms * (Vk[k][0] * Vk[l][0] + Vk[k][1] * Vk[l][1] + Vk[k][2] * Vk[l][2]);
            double iw = 0.0;
            for (int a = 0; a < 3; a++)
                iw += Wk[k][a] * (I[a][0] * Wk[l][0] + I[a][1] * Wk[l][1] + I[a][2] * Wk[l][2]);
            M[k][l] = M[l][k] = mv + iw;
        }
        f[k] = Q[k] - ms * (Vk[k][0] * Arem[0] + Vk[k][1] * Arem[1] + Vk[k][2] * Arem[2]) -
               (Wk[k][0] * (Iarem[0] + gyro[0]) + Wk[k][1] * (Iarem[1] + gyro[1]) +
                Wk[k][2] * (Iarem[2] + gyro[2]));
    }
    /* non-rolling mass at x = -e: lateral and yaw, own yaw inertia Izz_u */
    const double mu = sp.mu, e = sp.e;
    M[0][0] += mu;
    M[0][2] += -mu * e;
    M[2][0] += -mu * e;
    M[2][2] += mu * e * e + sp.Izz_u;
    f[0] -= mu * r * u0;
    f[2] -= mu * (-e) * r * u0;
    int rc = rr_chol_solve(3, M, f);
    if (rc != RR_OK)
        return rc;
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
        const double ud[3] = {vd, pd, rd};
        double ay = Arem[1];
        for (int k = 0; k < 3; k++)
            ay += Vk[k][1] * ud[k];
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
