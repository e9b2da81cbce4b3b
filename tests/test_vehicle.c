/* test_vehicle.c - the vehicle models against analytic results and the paper's findings.
 *
 * Reference numbers come from formulas written here independently of src/sim:
 *   - static equilibrium (no motion without steer),
 *   - steady-state roll gradient phi/ay = ms hs / (K_phi - ms g hs) (roll-plane moment balance
 *     about the roll axis; K_phi = sum Ks t^2, in series with the tyres' sum Kt t^2 when the
 *     unsprung masses move),
 *   - linear single-track (bicycle) steady state with the tyres' cornering and aligning
 *     stiffness at the static loads,
 *   - RK4's fourth order (error ratio ~16 when dt halves),
 *   - mirror symmetry, RCF at rest, 9-DOF frozen vs 3-DOF, and the paper's qualitative findings.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"
#include "rr_test.h"
#include "sim/sim_internal.h"
#include "sim/sim_loads_v4.h"

static rr_tyre_params g_tyre;

static void make_model(rr_model *m, rr_model_kind kind, int frozen, rr_load_path lp) {
    memset(m, 0, sizeof *m);
    rr_vehicle_default(&m->veh);
    m->veh.tyre[0] = g_tyre;
    m->veh.tyre[1] = g_tyre;
    m->veh.tyre_radius = g_tyre.UNLOADED_RADIUS;
    rr_model_opts_default(&m->opts);
    m->opts.kind = kind;
    m->opts.frozen_unsprung = frozen;
    m->opts.load_path = lp;
    m->u0 = 75.0 / 3.6;
}

typedef struct run_out {
    rr_traj traj;
    rr_run_result res;
    rr_diag diag;
} run_out;

static int run(const rr_model *m, const rr_maneuver *man, double duration, double dt, double out_dt,
               rr_integrator integ, run_out *ro) {
    rr_sim_opts o;
    rr_sim_opts_default(&o);
    o.duration = duration;
    o.dt = dt;
    o.output_dt = out_dt;
    o.integrator = integ;
    RR_ASSERT(rr_traj_init(&ro->traj, 16) == RR_OK);
    return rr_simulate(m, man, &o, &ro->traj, &ro->res, NULL, NULL, &ro->diag);
}

static double col_at(const rr_traj *tr, int ch, double t) {
    double row[RR_TRAJ_NCH];
    rr_traj_sample(tr, t, row);
    return row[ch];
}

static double max_abs(const rr_traj *tr, int ch, double t_max) {
    double mx = 0;
    for (int i = 0; i < tr->nrows; i++)
        if (tr->col[RR_CH_t][i] <= t_max)
            mx = fmax(mx, fabs(tr->col[ch][i]));
    return mx;
}

/* ------------------------------------------------------------------ static equilibrium */
static void test_static_equilibrium(void) {
    for (int kind = 0; kind < 2; kind++) {
        for (int frozen = 0; frozen < 2; frozen++) {
            rr_model m;
            make_model(&m, kind, frozen, RR_LOAD_ROLL_AXIS);
            rr_maneuver man;
            rr_maneuver_default(&man, RR_MAN_NONE);
            run_out ro;
            RR_CHECK(run(&m, &man, 3.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
            int n = ro.traj.nrows - 1;
            RR_CHECK_NEAR(ro.traj.col[RR_CH_t][n], 3.0, 1e-9, 0);
            const int chans[] = {RR_CH_v,   RR_CH_r,   RR_CH_phi, RR_CH_theta, RR_CH_zs,
                                 RR_CH_zu1, RR_CH_zu4, RR_CH_y,   RR_CH_psi,   RR_CH_ay};
            for (size_t k = 0; k < sizeof chans / sizeof chans[0]; k++)
                RR_CHECK_MSG(max_abs(&ro.traj, chans[k], 9) < 1e-9, "%s drifts: %g (kind %d)",
                             rr_channel_name(chans[k]), max_abs(&ro.traj, chans[k], 9), kind);
            /* straight line at u0 */
            RR_CHECK_NEAR(ro.traj.col[RR_CH_x][n] - ro.traj.col[RR_CH_x][0], 3.0 * m.u0, 1e-9,
                          1e-12);
            /* static loads: ms g b/L per front axle side plus the unsprung weight */
            double fz0[4];
            rr_static_loads(&m, fz0);
            RR_CHECK_NEAR(fz0[0], 0.5 * 1350 * RR_G * 1.508 / 2.761 + 42 * RR_G, 1e-9, 0);
            RR_CHECK_NEAR(ro.traj.col[RR_CH_fz1][n], fz0[0], 1e-6, 0);
            RR_CHECK_NEAR(ro.traj.col[RR_CH_fz4][n], fz0[3], 1e-6, 0);
            RR_CHECK_NEAR(fz0[0] + fz0[1] + fz0[2] + fz0[3], (1350 + 168) * RR_G, 1e-9, 0);
            /* RCF at rest = g (tf + tr)/2 (paper figure 18 starts there) */
            RR_CHECK_NEAR(ro.traj.col[RR_CH_rcf][n], RR_G * 0.75, 1e-9, 0);
            RR_CHECK_NEAR(ro.res.metrics.rcf_static, 7.3575, 1e-12, 0);
            RR_CHECK_NEAR(ro.res.metrics.ssf, 1.25, 1e-12, 0);
            rr_traj_free(&ro.traj);
        }
    }
}

/* ------------------------------------------------------------------ table A2 derivation */
static void test_segel_parameters(void) {
    rr_vehicle v;
    rr_vehicle_default(&v);
    rr_segel_params sp;
    rr_segel_from_vehicle(&v, &sp);
    /* paper Table A2 and SPEC 2's consistency check */
    RR_CHECK_NEAR(sp.k_roll, 45000.0, 1e-9, 0);
    RR_CHECK_NEAR(sp.c_roll, 3375.0, 1e-9, 0);
    RR_CHECK_NEAR(sp.a, 1.26711, 2e-5, 0);
    RR_CHECK_NEAR(sp.b, 1.49389, 2e-5, 0);
    RR_CHECK_NEAR(sp.c, 0.01411, 2e-5, 0);
    RR_CHECK_NEAR(sp.e, 0.1134, 2e-4, 0);
    RR_CHECK_NEAR(sp.mu, 168.0, 1e-12, 0);
    RR_CHECK_NEAR(sp.tw, 1.5, 1e-12, 0);
    /* Table A2 lists 416.83 kg m^2; lumping the four wheels (and their own 1 kg m^2) about their
     * common CG gives 418.7: within 0.5 % */
    RR_CHECK_NEAR(sp.Izz_u, 416.83, 0, 0.005);
}

/* ------------------------------------------------------------------ mirror symmetry */
static void test_mirror_symmetry(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    rr_maneuver left, right;
    rr_maneuver_default(&left, RR_MAN_FISHHOOK);
    left.amplitude_rad = 90 * RR_DEG;
    right = left;
    right.direction = -1;
    run_out a, b;
    RR_CHECK(run(&m, &left, 5.0, 1e-3, 0.01, RR_INT_RK4, &a) == RR_OK);
    RR_CHECK(run(&m, &right, 5.0, 1e-3, 0.01, RR_INT_RK4, &b) == RR_OK);
    RR_CHECK(a.traj.nrows == b.traj.nrows);
    double worst_odd = 0, worst_even = 0, worst_swap = 0;
    const int odd[] = {RR_CH_v, RR_CH_r,   RR_CH_phi, RR_CH_p,  RR_CH_ay,
                       RR_CH_y, RR_CH_psi, RR_CH_swa, RR_CH_ltr};
    const int even[] = {RR_CH_zs, RR_CH_theta, RR_CH_x, RR_CH_rcf, RR_CH_cgrise};
    for (int i = 0; i < a.traj.nrows; i++) {
        for (size_t k = 0; k < sizeof odd / sizeof odd[0]; k++)
            worst_odd = fmax(worst_odd, fabs(a.traj.col[odd[k]][i] + b.traj.col[odd[k]][i]));
        for (size_t k = 0; k < sizeof even / sizeof even[0]; k++)
            worst_even = fmax(worst_even, fabs(a.traj.col[even[k]][i] - b.traj.col[even[k]][i]));
        /* left wheels of one run are the right wheels of the other */
        worst_swap = fmax(worst_swap, fabs(a.traj.col[RR_CH_fz1][i] - b.traj.col[RR_CH_fz2][i]));
        worst_swap = fmax(worst_swap, fabs(a.traj.col[RR_CH_fz3][i] - b.traj.col[RR_CH_fz4][i]));
    }
    RR_CHECK_MSG(worst_odd < 1e-9, "odd channels differ by %g", worst_odd);
    RR_CHECK_MSG(worst_even < 1e-9, "even channels differ by %g", worst_even);
    RR_CHECK_MSG(worst_swap < 1e-6, "wheel loads differ by %g N", worst_swap);
    /* positive steer: left turn, positive yaw rate, body rolls right side down (phi > 0) */
    RR_CHECK(col_at(&a.traj, RR_CH_r, 0.6) > 0);
    RR_CHECK(col_at(&a.traj, RR_CH_phi, 0.6) > 0);
    RR_CHECK(col_at(&a.traj, RR_CH_ay, 0.6) > 0);
    RR_CHECK(col_at(&a.traj, RR_CH_fz2, 0.6) > col_at(&a.traj, RR_CH_fz1, 0.6));
    rr_traj_free(&a.traj);
    rr_traj_free(&b.traj);
}

/* ------------------------------------------------------------------ RK4 order */
static double run_error(const rr_model *m, const rr_maneuver *man0, double dt, const rr_traj *ref) {
    rr_maneuver man = *man0;
    run_out ro;
    RR_CHECK(run(m, &man, 2.5, dt, 0.02, RR_INT_RK4, &ro) == RR_OK);
    double err = 0;
    const int chans[] = {RR_CH_phi, RR_CH_r, RR_CH_v, RR_CH_zs, RR_CH_zu2};
    const double scale[] = {1.0, 1.0, 1.0, 10.0, 10.0};
    for (int i = 0; i < ro.traj.nrows && i < ref->nrows; i++)
        for (int k = 0; k < 5; k++)
            err = fmax(err, scale[k] * fabs(ro.traj.col[chans[k]][i] - ref->col[chans[k]][i]));
    rr_traj_free(&ro.traj);
    return err;
}

static void test_rk4_convergence(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_FISHHOOK);
    man.amplitude_rad = 60 * RR_DEG;
    man.start_s = 0.1237; /* kinks off the step grid: steps must land on them */
    rr_maneuver mref = man;
    run_out ref;
    RR_CHECK(run(&m, &mref, 2.5, 1e-4, 0.02, RR_INT_RK4, &ref) == RR_OK);
    double e4 = run_error(&m, &man, 4e-3, &ref.traj);
    double e2 = run_error(&m, &man, 2e-3, &ref.traj);
    double e1 = run_error(&m, &man, 1e-3, &ref.traj);
    fprintf(stderr, "  RK4 max error: dt=4ms %.3e, 2ms %.3e, 1ms %.3e; ratios %.2f %.2f\n", e4, e2,
            e1, e4 / e2, e2 / e1);
    RR_CHECK_MSG(e4 / e2 > 12 && e4 / e2 < 20, "ratio 4ms/2ms = %g", e4 / e2);
    RR_CHECK_MSG(e2 / e1 > 12 && e2 / e1 < 20, "ratio 2ms/1ms = %g", e2 / e1);
    /* the adaptive pair agrees with the fine RK4 reference */
    rr_maneuver mdp = man;
    run_out dp;
    RR_CHECK(run(&m, &mdp, 2.5, 1e-3, 0.02, RR_INT_DOPRI5, &dp) == RR_OK);
    double ed = 0;
    for (int i = 0; i < dp.traj.nrows && i < ref.traj.nrows; i++)
        ed = fmax(ed, fabs(dp.traj.col[RR_CH_phi][i] - ref.traj.col[RR_CH_phi][i]));
    fprintf(stderr, "  DOPRI5 vs RK4(0.1 ms) max |dphi| %.3e rad, %ld steps, %ld rejected\n", ed,
            dp.res.n_steps, dp.res.n_rejected);
    RR_CHECK(ed < 1e-6);
    RR_CHECK(dp.traj.nrows == ref.traj.nrows);
    rr_traj_free(&dp.traj);
    rr_traj_free(&ref.traj);
}

/* ------------------------------------------------------------------ roll gradient */
static double steady(const rr_traj *tr, int ch) { return tr->col[ch][tr->nrows - 1]; }

static void test_roll_gradient(void) {
    const double ms = 1350, hs = 0.3, g = RR_G, kphi_s = 45000.0, kphi_t = 4 * 200000.0 * 0.5625;
    struct {
        rr_model_kind kind;
        int frozen;
        double kphi;
        const char *name;
    } cases[] = {
        {RR_MODEL_9DOF, 1, kphi_s, "9-DOF frozen"},
        {RR_MODEL_9DOF, 0, kphi_s * kphi_t / (kphi_s + kphi_t), "9-DOF free (tyres in series)"},
        {RR_MODEL_3DOF, 0, kphi_s, "3-DOF"},
    };
    for (int c = 0; c < 3; c++) {
        rr_model m;
        make_model(&m, cases[c].kind, cases[c].frozen, RR_LOAD_PAPER);
        rr_maneuver man;
        rr_maneuver_default(&man, RR_MAN_STEP);
        man.amplitude_rad = 20 * RR_DEG; /* 1 deg at the road wheels */
        run_out ro;
        RR_CHECK(run(&m, &man, 8.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
        double r = steady(&ro.traj, RR_CH_r), phi = steady(&ro.traj, RR_CH_phi);
        double ay = m.u0 * r; /* centripetal acceleration in the steady turn */
        double expect = ms * hs * ay / (cases[c].kphi - ms * g * hs);
        fprintf(stderr, "  %s: ay %.3f m/s^2, phi %.5f rad, analytic %.5f (gradient %.3f deg/g)\n",
                cases[c].name, ay, phi, expect, phi / ay * g / RR_DEG);
        RR_CHECK(fabs(ro.traj.col[RR_CH_p][ro.traj.nrows - 1]) < 1e-6); /* steady */
        RR_CHECK_NEAR(phi, expect, 0, 0.01);
        RR_CHECK_NEAR(steady(&ro.traj, RR_CH_ay), ay, 0, 0.01);
        rr_traj_free(&ro.traj);
    }
}

/* ------------------------------------------------------------------ yaw gain */
static void test_yaw_gain_bicycle(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_PAPER);
    m.veh.c_delta_phi = 0; /* the bicycle model has neither roll steer ... */
    m.veh.c_gamma = 0;     /* ... nor roll camber */
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_STEP);
    man.amplitude_rad = 10 * RR_DEG; /* 0.5 deg road wheel */
    run_out ro;
    RR_CHECK(run(&m, &man, 8.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    const double delta = man.amplitude_rad / m.veh.steer_ratio;
    double fz0[4];
    rr_static_loads(&m, fz0);
    /* per-axle lateral and aligning stiffness at the static loads (central differences) */
    double K[2], N[2];
    for (int ax = 0; ax < 2; ax++) {
        const double h = 1e-6;
        rr_tyre_slip sp = {0, h, 0, fz0[2 * ax], m.u0}, sm = {0, -h, 0, fz0[2 * ax], m.u0};
        rr_tyre_force fp, fm;
        rr_tyre_mf_eval(&g_tyre, &sp, &fp);
        rr_tyre_mf_eval(&g_tyre, &sm, &fm);
        K[ax] = 2 * (fp.fy - fm.fy) / (2 * h);
        N[ax] = 2 * (fp.mz - fm.mz) / (2 * h);
    }
    const double a = m.veh.a, b = m.veh.b, u0 = m.u0;
    const double mt = 1350 + 168, S = 84 * (a - b); /* unsprung first moment about the origin */
    /* steady state about the origin (below the sprung CG):
     *   K_f af + K_r ar             = m u0 r
     *   a K_f af - b K_r ar + N_f af + N_r ar = S u0 r
     * with af = (v + a r)/u0 - delta, ar = (v - b r)/u0 (eqs. 26-27) */
    double A11 = (K[0] + K[1]) / u0, A12 = (K[0] * a - K[1] * b) / u0 - mt * u0;
    double A21 = (a * K[0] - b * K[1] + N[0] + N[1]) / u0;
    double A22 = (a * a * K[0] + b * b * K[1] + N[0] * a - N[1] * b) / u0 - S * u0;
    double B1 = K[0] * delta, B2 = (a * K[0] + N[0]) * delta;
    double det = A11 * A22 - A12 * A21;
    double r_exp = (A11 * B2 - A21 * B1) / det;
    double r_sim = steady(&ro.traj, RR_CH_r);
    fprintf(stderr, "  yaw gain r/delta: simulated %.5f 1/s, bicycle model %.5f 1/s\n",
            r_sim / delta, r_exp / delta);
    RR_CHECK_NEAR(r_sim, r_exp, 0, 0.005);
    /* the classic understeer formula without aligning moments is close (Mz adds understeer) */
    double Kus = mt / (a + b) * (b / (-K[0]) - a / (-K[1]));
    double r_classic = u0 / ((a + b) + Kus * u0 * u0) * delta;
    RR_CHECK(r_sim < r_classic * 1.02);
    rr_traj_free(&ro.traj);
}

/* ------------------------------------------------------------------ 9-DOF frozen vs 3-DOF */
static void test_frozen_vs_segel(void) {
    rr_model m9, m3;
    make_model(&m9, RR_MODEL_9DOF, 1, RR_LOAD_ROLL_AXIS);
    make_model(&m3, RR_MODEL_3DOF, 0, RR_LOAD_ROLL_AXIS);
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_SINE);
    man.amplitude_rad = 30 * RR_DEG;
    man.frequency_hz = 0.3;
    man.cycles = 3;
    rr_maneuver man3 = man;
    run_out a, b;
    RR_CHECK(run(&m9, &man, 10.0, 1e-3, 0.01, RR_INT_RK4, &a) == RR_OK);
    RR_CHECK(run(&m3, &man3, 10.0, 1e-3, 0.01, RR_INT_RK4, &b) == RR_OK);
    const int chans[] = {RR_CH_phi, RR_CH_r, RR_CH_ay, RR_CH_p};
    for (int k = 0; k < 4; k++) {
        double pa = max_abs(&a.traj, chans[k], 99), pb = max_abs(&b.traj, chans[k], 99), d = 0;
        for (int i = 0; i < a.traj.nrows; i++)
            d = fmax(d, fabs(a.traj.col[chans[k]][i] - b.traj.col[chans[k]][i]));
        fprintf(stderr,
                "  linear range, %s: peak 9-DOF frozen %.5g, 3-DOF %.5g (%.2f %%), "
                "pointwise max %.2f %%\n",
                rr_channel_name(chans[k]), pa, pb, 100 * (pa - pb) / pb, 100 * d / pb);
        RR_CHECK_NEAR(pa, pb, 0, 0.03);
        RR_CHECK(d / pb < 0.05);
    }
    rr_traj_free(&a.traj);
    rr_traj_free(&b.traj);
}

/* ------------------------------------------------------------------ paper findings */
static void test_paper_roll_gap(void) {
    /* free 9-DOF rolls clearly more than the 3-DOF model; freezing the unsprung masses removes
     * most of that gap (paper figures 7, 10; at 90 deg, well below the spin-out boundary) */
    double peak[3];
    for (int c = 0; c < 3; c++) {
        rr_model m;
        make_model(&m, c == 2 ? RR_MODEL_3DOF : RR_MODEL_9DOF, c == 1, RR_LOAD_ROLL_AXIS);
        rr_maneuver man;
        rr_maneuver_default(&man, RR_MAN_FISHHOOK);
        man.amplitude_rad = 90 * RR_DEG;
        run_out ro;
        RR_CHECK(run(&m, &man, 8.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
        peak[c] = max_abs(&ro.traj, RR_CH_phi, 99);
        RR_CHECK(isnan(ro.res.metrics.t_spinout));
        rr_traj_free(&ro.traj);
    }
    double gap_free = (peak[0] - peak[2]) / peak[2], gap_frozen = (peak[1] - peak[2]) / peak[2];
    fprintf(stderr,
            "  fishhook 90 deg peak roll: 9-DOF %.3f deg, frozen %.3f deg, 3-DOF %.3f deg"
            " (+%.1f %% / %+.1f %%)\n",
            peak[0] / RR_DEG, peak[1] / RR_DEG, peak[2] / RR_DEG, 100 * gap_free, 100 * gap_frozen);
    RR_CHECK(gap_free > 0.05);
    RR_CHECK(fabs(gap_frozen) < 0.5 * gap_free);
}

static void test_paper_softer_vehicle_lower_rcf(void) {
    /* paper figure 18: Ks x0.6 with hs 0.4, hra 0.2 has clearly lower RCF than Ks x1.0 */
    double min_rcf[3];
    const double scale[3] = {0.6, 1.0, 1.4};
    for (int c = 0; c < 3; c++) {
        rr_model m;
        make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
        m.veh.ks_scale = scale[c];
        if (c == 0) {
            m.veh.hs = 0.4;
            m.veh.hra = 0.2;
        }
        rr_maneuver man;
        rr_maneuver_default(&man, RR_MAN_FISHHOOK);
        run_out ro;
        RR_CHECK(run(&m, &man, 7.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
        /* compare up to spin-out (SPEC 7) */
        double t_lim = isnan(ro.res.metrics.t_spinout) ? 99 : ro.res.metrics.t_spinout;
        double mn = INFINITY;
        for (int i = 0; i < ro.traj.nrows; i++)
            if (ro.traj.col[RR_CH_t][i] <= t_lim)
                mn = fmin(mn, ro.traj.col[RR_CH_rcf][i]);
        min_rcf[c] = mn;
        fprintf(stderr, "  fishhook 270 deg, Ks x%.1f: min RCF %.3f (spin-out %s)\n", scale[c], mn,
                isnan(ro.res.metrics.t_spinout) ? "none" : "yes");
        rr_traj_free(&ro.traj);
    }
    RR_CHECK(min_rcf[0] < min_rcf[1] - 0.3);
}

/* ------------------------------------------------------------------ spin-out, non-finite */
static void test_spinout_event(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    m.u0 = 120 / 3.6;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_SINE);
    man.amplitude_rad = 360 * RR_DEG;
    man.frequency_hz = 0.5;
    man.cycles = 3;
    run_out ro;
    RR_CHECK(run(&m, &man, 6.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    double ts = ro.res.metrics.t_spinout;
    fprintf(stderr, "  spin-out at t = %.3f s\n", ts);
    RR_CHECK(!isnan(ts));
    int found = 0;
    for (int i = 0; i < ro.res.metrics.n_events && !found; i++)
        if (ro.res.metrics.events[i].kind == RR_EV_SPINOUT) {
            found = 1; /* the first spin-out event starts at t_spinout */
            RR_CHECK_NEAR(ro.res.metrics.events[i].t_start, ts, 1e-12, 0);
        }
    RR_CHECK(found);
    /* the body slip really passed 15 deg there, and the trajectory marks what follows */
    RR_CHECK(fabs(col_at(&ro.traj, RR_CH_beta, ts + 0.01)) > 14.9 * RR_DEG);
    RR_CHECK(col_at(&ro.traj, RR_CH_spun, ts + 0.02) == 1.0);
    RR_CHECK(col_at(&ro.traj, RR_CH_spun, ts - 0.02) == 0.0);
    rr_traj_free(&ro.traj);

    /* stop_at_spinout ends the run there */
    m.opts.stop_at_spinout = 1;
    RR_CHECK(run(&m, &man, 6.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    RR_CHECK(ro.res.t_end < ts + 0.002);
    rr_traj_free(&ro.traj);
}

static void test_nonfinite_stops(void) {
    rr_model m;
    /* the 3-DOF model (no wheels to lift, so no tip-over ends it first) with negative roll
     * damping: the roll grows without bound */
    make_model(&m, RR_MODEL_3DOF, 0, RR_LOAD_ROLL_AXIS);
    m.veh.cs_scale = -40.0;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_FISHHOOK);
    run_out ro;
    int st = run(&m, &man, 2.0, 1e-3, 0.01, RR_INT_RK4, &ro);
    RR_CHECK_MSG(st == RR_ENONFINITE, "status %d, t_end %.3f, rolled over at %.3f", st,
                 ro.res.t_end, ro.res.metrics.t_rolled_over);
    RR_CHECK(strstr(ro.diag.msg, "t = ") != NULL);
    RR_CHECK(strstr(ro.diag.msg, "zu1=") != NULL);
    RR_CHECK(ro.res.t_end < 2.0);
    /* the metrics stop at the last finite step: all finite */
    const rr_metrics *mt = &ro.res.metrics;
    RR_CHECK(isfinite(mt->min_rcf) && isfinite(mt->max_abs_ay) && isfinite(mt->max_abs_phi));
    RR_CHECK(isfinite(mt->max_abs_r) && isfinite(mt->max_cg_rise) && isfinite(mt->max_abs_ltr));
    rr_traj_free(&ro.traj);
    double s[RR_NSTATE] = {0}, ds[RR_NSTATE];
    s[RR_S_PHI] = NAN;
    RR_CHECK(rr_derivs(&m, 0, s, 0, ds, NULL) == RR_ENONFINITE);
}

/* ------------------------------------------------------------------ wheel lift */
static void check_lift_invariants(const rr_traj *tr) {
    /* a lifted wheel carries no load and its gap is the rise of its contact point */
    int bad = 0;
    for (int i = 0; i < tr->nrows; i++)
        for (int w = 0; w < 4; w++) {
            if (tr->col[RR_CH_lift1 + w][i] > 0.5)
                bad += !(tr->col[RR_CH_fz1 + w][i] == 0.0 && tr->col[RR_CH_gap1 + w][i] >= 0.0);
            else
                bad += !(tr->col[RR_CH_gap1 + w][i] == 0.0 && tr->col[RR_CH_fz1 + w][i] > 0.0);
        }
    RR_CHECK_MSG(bad == 0, "%d samples break the lift invariants", bad);
}

static void test_paper_roll_instability_case(void) {
    /* the default scene: Ks x0.6, hs 0.4, hra 0.2, fishhook 270 deg at 75 km/h. With the mu = 1
     * PacejkaBook tyre the body rolls ~16 deg, the load transfer comes close to lifting the inner
     * wheels and RCF falls below zero (roll instability, paper section 4). */
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    m.veh.ks_scale = 0.6;
    m.veh.hs = 0.4;
    m.veh.hra = 0.2;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_FISHHOOK);
    run_out ro;
    RR_CHECK(run(&m, &man, 7.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    fprintf(stderr,
            "  paper roll-instability case: max roll %.2f deg, max |LTR| %.3f, min RCF %.3f "
            "at %.2f s, RCF < 0 at %.3f s, first lift %.3f s\n",
            mt->max_abs_phi / RR_DEG, mt->max_abs_ltr, mt->min_rcf, mt->t_min_rcf,
            mt->t_rcf_negative, mt->t_first_lift);
    RR_CHECK(mt->max_abs_phi > 10 * RR_DEG);
    RR_CHECK(mt->max_abs_ltr > 0.9);
    RR_CHECK(mt->min_rcf < 0.5);
    check_lift_invariants(&ro.traj);
    rr_traj_free(&ro.traj);
}

static void test_two_wheel_lift(void) {
    /* a higher CG (hs 0.5, hra 0.2: SSF 1.07, SUV-like) lifts both right wheels by more than
     * 50.8 mm after the countersteer, then lands again */
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    m.veh.hs = 0.5;
    m.veh.hra = 0.2;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_FISHHOOK);
    run_out ro;
    RR_CHECK(run(&m, &man, 7.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    fprintf(stderr,
            "  SSF 1.07: first lift %.3f s, two-wheel lift %.3f s, max gaps %.1f %.1f %.1f "
            "%.1f mm, RCF < 0 at %.3f s\n",
            mt->t_first_lift, mt->t_two_wheel_lift, 1e3 * mt->max_gap[0], 1e3 * mt->max_gap[1],
            1e3 * mt->max_gap[2], 1e3 * mt->max_gap[3], mt->t_rcf_negative);
    RR_CHECK(!isnan(mt->t_first_lift));
    RR_CHECK(!isnan(mt->t_two_wheel_lift));
    RR_CHECK(mt->t_first_lift <= mt->t_two_wheel_lift);
    RR_CHECK(mt->max_gap[1] > RR_TWO_WHEEL_LIFT_GAP && mt->max_gap[3] > RR_TWO_WHEEL_LIFT_GAP);
    RR_CHECK(!isnan(mt->t_rcf_negative) && mt->t_rcf_negative < mt->t_first_lift + 0.2);
    int twl = 0;
    for (int i = 0; i < mt->n_events; i++)
        if (mt->events[i].kind == RR_EV_TWO_WHEEL_LIFT) {
            twl++;
            RR_CHECK(mt->events[i].wheel == -1);     /* right side */
            RR_CHECK(isfinite(mt->events[i].t_end)); /* it lands again */
            RR_CHECK(mt->events[i].max_gap >= RR_TWO_WHEEL_LIFT_GAP);
        }
    RR_CHECK(twl >= 1);
    /* the wheels are back on the road at the end */
    int n = ro.traj.nrows - 1;
    for (int w = 0; w < 4; w++)
        RR_CHECK(ro.traj.col[RR_CH_lift1 + w][n] == 0.0);
    check_lift_invariants(&ro.traj);
    rr_traj_free(&ro.traj);
}

/* ------------------------------------------------------------------ maneuvers */
static void test_maneuvers(void) {
    rr_maneuver f;
    rr_maneuver_default(&f, RR_MAN_FISHHOOK);
    const double A = 270 * RR_DEG;
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 0.375), A, 1e-12, 0); /* 270/720 s */
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 0.5), A, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 0.625 + 0.375), 0.0, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 1.375), -A, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 4.375), -A, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&f, 4.75), 0.0, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_next_breakpoint(&f, 0.1), 0.375, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_next_breakpoint(&f, 0.375), 0.625, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_end_time(&f), 4.75, 1e-12, 0);
    rr_maneuver s;
    rr_maneuver_default(&s, RR_MAN_SINE);
    s.frequency_hz = 0.46;
    s.cycles = 11;
    RR_CHECK_NEAR(rr_maneuver_eval(&s, 0.25 / 0.46), A, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_end_time(&s), 11 / 0.46, 1e-12, 0);
    RR_CHECK(rr_maneuver_eval(&s, 11 / 0.46 + 0.1) == 0.0);
    rr_maneuver sd;
    rr_maneuver_default(&sd, RR_MAN_SINE_DWELL);
    RR_CHECK_NEAR(rr_maneuver_eval(&sd, 0.75 / 0.7 + 0.25), -A, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&sd, 0.75 / 0.7 + 0.5 + 0.125 / 0.7), -A * sin(RR_PI / 4), 1e-9,
                  0);
    double tt[3] = {0, 1, 2}, sw[3] = {0, 1, -1};
    rr_maneuver tb;
    rr_maneuver_default(&tb, RR_MAN_TABLE);
    tb.n_table = 3;
    tb.table_t = tt;
    tb.table_swa = sw;
    RR_CHECK_NEAR(rr_maneuver_eval(&tb, 1.5), 0.0, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_eval(&tb, 5), -1.0, 1e-12, 0);
    RR_CHECK_NEAR(rr_maneuver_next_breakpoint(&tb, 1.0), 2.0, 1e-12, 0);
    RR_CHECK(rr_maneuver_check(&tb, NULL) == RR_OK);
    sw[1] = NAN;
    RR_CHECK(rr_maneuver_check(&tb, NULL) == RR_ERANGE);
}

static void test_roll_rate_feedback(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_FISHHOOK);
    man.amplitude_rad = 120 * RR_DEG;
    man.roll_rate_feedback = 1;
    run_out ro;
    RR_CHECK(run(&m, &man, 6.0, 1e-3, 0.01, RR_INT_RK4, &ro) == RR_OK);
    fprintf(stderr, "  roll-rate feedback countersteer at t = %.3f s\n", ro.res.t_countersteer);
    RR_CHECK(isfinite(ro.res.t_countersteer));
    RR_CHECK(ro.res.t_countersteer > 120.0 / 720.0);
    /* at the trigger the roll rate is at the threshold and the body is near its first peak */
    double p = col_at(&ro.traj, RR_CH_p, ro.res.t_countersteer);
    RR_CHECK(fabs(p) < 2.5 * RR_DEG);
    RR_CHECK(col_at(&ro.traj, RR_CH_swa, ro.res.t_countersteer + 0.1) < man.amplitude_rad);
    rr_traj_free(&ro.traj);
}

static void test_determinism(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS);
    rr_maneuver a, b;
    rr_maneuver_default(&a, RR_MAN_FISHHOOK);
    b = a;
    run_out x, y;
    RR_CHECK(run(&m, &a, 3.0, 1e-3, 0.01, RR_INT_RK4, &x) == RR_OK);
    RR_CHECK(run(&m, &b, 3.0, 1e-3, 0.01, RR_INT_RK4, &y) == RR_OK);
    int same = x.traj.nrows == y.traj.nrows;
    for (int c = 0; c < RR_TRAJ_NCH && same; c++)
        same = memcmp(x.traj.col[c], y.traj.col[c], sizeof(double) * (size_t)x.traj.nrows) == 0;
    RR_CHECK(same);
    rr_traj_free(&x.traj);
    rr_traj_free(&y.traj);
}

/* The metadata table's geometry defaults (what a reader assumes for a trajectory without them)
 * are the default vehicle's: one set of numbers, kept equal here. */
static void test_meta_defaults_are_the_default_vehicle(void) {
    rr_model m;
    make_model(&m, RR_MODEL_9DOF, 0, RR_LOAD_ROLL_AXIS); /* radius from the paper's .tir */
    rr_traj tr;
    rr_traj_init_empty(&tr);
    RR_CHECK(rr_traj_set_model_meta(&tr, &m) == RR_OK);
    int n_checked = 0;
    for (int k = 0; k < RR_TRAJ_NMETA; k++) {
        double def = rr_meta_default_num(k);
        if (rr_meta_type_of(k) != RR_META_NUM || isnan(def))
            continue;
        /* as written (%.9g) */
        char want[64];
        snprintf(want, sizeof want, "%.9g", def);
        const char *got = rr_traj_meta_get(&tr, rr_meta_name(k));
        RR_CHECK_MSG(got && !strcmp(got, want), "%s: table default %s, default vehicle %s",
                     rr_meta_name(k), want, got ? got : "(none)");
        n_checked++;
    }
    RR_CHECK(n_checked >= 15);
    rr_traj_free(&tr);
}

/* ------------------------------------------------------------- the wheel-load solve */
/* rr_solve_loads (frozen 9-DOF and 3-DOF tyre loads, derivation in sim_internal.h) against its
 * own equations, re-evaluated here: Fz_i = max(0, f0_i - J_i) and J = G(S(Fz)) with the tyre
 * forces taken afresh at the returned loads. The residual must be at rounding level (1e-12 of the
 * axle load); the four fixed-point iterations the models used before miss it by far. Cases: the
 * paper's slip formula (the chain-rule Jacobian) and per-wheel atan2 slip (forward differences),
 * loads up to wheel lift, both signs of the lateral forces. */
static double loads_residual(const rr_model *m, const rr_model_cache *c, double h,
                             const double f0[4], const double al[4], const double ga[4],
                             const double cd[4], const double sd[4], const double fz[4],
                             const double J[4]) {
    (void)sd;
    double fy[4], mz[4], fy_sv[4], Jr[4], worst = 0.0;
    rr_tyre_forces4(m, c, al, ga, fz, fy, mz);
    for (int i = 0; i < 4; i++)
        fy_sv[i] = fy[i] * cd[i];
    rr_link_couple(m, c, h, fy_sv, Jr);
    for (int i = 0; i < 4; i++) {
        const double scale = fabs(f0[i & ~1]) + fabs(f0[i | 1]); /* the axle's load */
        const double want = f0[i] - Jr[i] > 0 ? f0[i] - Jr[i] : 0.0;
        worst = fmax(worst, fabs(fz[i] - want) / scale);
        worst = fmax(worst, fabs(J[i] - Jr[i]) / scale);
    }
    return worst;
}

static void test_load_solve_residual(void) {
    double worst_new = 0.0, best_old = INFINITY, worst_old = 0.0, worst_linear = 0.0;
    int n = 0, n_lift = 0, max_iters = 0, n_linear = 0, n_near = 0;
    for (int slip = 0; slip < 2; slip++) {
        rr_model m;
        make_model(&m, RR_MODEL_9DOF, 1, RR_LOAD_ROLL_AXIS);
        m.opts.slip = slip ? RR_SLIP_ATAN2 : RR_SLIP_PAPER;
        rr_model_cache c;
        rr_model_cache_init(&m, &c);
        for (int k = 0; k < 60; k++) {
            /* a spread of operating points: lateral speed, yaw rate, steer, roll (camber) and a
             * load transfer from the springs of up to 1.1 x the static load (wheel lift) */
            const double v = 1.5 * sin(0.7 * k), r = 0.6 * cos(0.37 * k + 0.4);
            const double dsteer = 0.08 * sin(1.3 * k + 0.2), phi = 0.09 * sin(0.23 * k);
            const double tr = 1.1 * sin(0.41 * k + 1.0);
            double delta[4] = {dsteer, dsteer, m.veh.c_delta_phi * phi, m.veh.c_delta_phi * phi};
            double al[4], ga[4], cd[4], sd[4], f0[4];
            for (int i = 0; i < 4; i++) {
                al[i] = rr_slip_angle(&m, v, r, c.xi[i], c.yi[i], delta[i]);
                ga[i] = m.veh.c_gamma * phi;
                cd[i] = cos(delta[i]);
                sd[i] = sin(delta[i]);
                f0[i] = c.fz0[i] * (1.0 + ((i & 1) ? tr : -tr) * (i < 2 ? 0.8 : 1.0));
            }
            const double h = m.veh.hra + 0.01 * sin(0.9 * k);
            rr_wheel_loads w;
            rr_loads_warm cold;
            memset(&cold, 0, sizeof cold);
            RR_CHECK(rr_solve_loads(&m, &c, h, f0, al, ga, cd, sd, &cold, &w) == 1);
            const double *x = rr_loads_newest(&cold);
            const double e = loads_residual(&m, &c, h, f0, al, ga, cd, sd, w.fz, w.J);
            worst_new = fmax(worst_new, e);
            /* the converged couples pushed in front */
            RR_CHECK(cold.n == 1 && fabs(x[0] - w.J[0]) == fabs(w.res[0]) &&
                     fabs(x[1] - w.J[2]) == fabs(w.res[1]));
            /* a warm start (the models' case: the run's previous solve) near the root, from
             * either side: the same tolerance, fewer evaluations */
            for (int side = -1; side <= 1; side += 2) {
                rr_loads_warm wm;
                memset(&wm, 0, sizeof wm);
                const double start[3][2] = {
                    {x[0] * (1.0 + side * 1e-3) + side * 1.0, x[1] * (1.0 - side * 1e-3) - side},
                    {x[0], x[1]},
                    {x[0] + side * 0.5, x[1] - side * 0.5}};
                for (int j = side < 0 ? 0 : 2; j >= 0; j--) /* the newest, or the extrapolation */
                    rr_loads_push(&wm, start[j], NULL);
                rr_wheel_loads ww;
                RR_CHECK(rr_solve_loads(&m, &c, h, f0, al, ga, cd, sd, &wm, &ww) == 1);
                RR_CHECK(wm.n == (side < 0 ? 2 : 4));
                worst_new =
                    fmax(worst_new, loads_residual(&m, &c, h, f0, al, ga, cd, sd, ww.fz, ww.J));
                RR_CHECK(ww.iters <= w.iters);
            }
            /* a start as near as a run's (within 1e-3 N): one Newton step, its end accepted
             * from the linearised forces without an evaluation there where the curvature bound
             * allows (the paper slip: the chain-rule path), the residual still in tolerance */
            for (int side = -1; side <= 1; side += 2) {
                rr_loads_warm wm;
                memset(&wm, 0, sizeof wm);
                const double near[2] = {x[0] + side * 1e-3, x[1] - side * 0.7e-3};
                rr_loads_push(&wm, near, NULL);
                wm.solves = 8; /* a run's: the one-step acceptance applies */
                rr_wheel_loads ww;
                RR_CHECK(rr_solve_loads(&m, &c, h, f0, al, ga, cd, sd, &wm, &ww) == 1);
                const double el = loads_residual(&m, &c, h, f0, al, ga, cd, sd, ww.fz, ww.J);
                worst_new = fmax(worst_new, el);
                worst_linear = wm.linear ? fmax(worst_linear, el) : worst_linear;
                n_linear += (int)wm.linear;
                n_near += slip == 0;
                RR_CHECK(wm.linear == 0 || (ww.iters == 1 && wm.kfy[0] > 0.0));
                RR_CHECK(slip == 0 || wm.linear == 0); /* forward differences: never */
            }
            max_iters = w.iters > max_iters ? w.iters : max_iters;
            for (int i = 0; i < 4; i++)
                n_lift += w.fz[i] == 0.0;
            /* the former scheme: J = 0, then four times Fz <- max(0, f0 - J), J <- G(S(Fz)) */
            double J[4] = {0, 0, 0, 0}, fz[4], fy[4], mz[4], fy_sv[4];
            for (int it = 0; it < 4; it++) {
                for (int i = 0; i < 4; i++)
                    fz[i] = f0[i] - J[i] > 0 ? f0[i] - J[i] : 0.0;
                rr_tyre_forces4(&m, &c, al, ga, fz, fy, mz);
                for (int i = 0; i < 4; i++)
                    fy_sv[i] = fy[i] * cd[i];
                rr_link_couple(&m, &c, h, fy_sv, J);
            }
            const double eo = loads_residual(&m, &c, h, f0, al, ga, cd, sd, fz, J);
            if (fabs(tr) > 0.3) { /* a real load transfer */
                best_old = fmin(best_old, eo);
                worst_old = fmax(worst_old, eo);
            }
            n++;
        }
    }
    fprintf(stderr,
            "  %d load solves (%d lifted wheels): residual <= %.2e of the axle load, at most %d "
            "tyre evaluations; the 4-iteration fixed point: %.2e to %.2e; %d of %d near starts "
            "accepted after one step, residual <= %.2e\n",
            n, n_lift, worst_new, max_iters, best_old, worst_old, n_linear, n_near, worst_linear);
    RR_CHECK(worst_new < 1e-12);
    RR_CHECK(n_linear > n_near / 2); /* the paper slip's near starts: not where a wheel lifts */
    RR_CHECK(n_lift > 0);
    RR_CHECK(worst_old > 1e-6); /* what the solve replaced did not satisfy the equations */
}

/* rr_loads_predict_forces and rr_loads_finish (sim_loads_v4.h), the models' path: a run's solves in
 * RK4's order (period 4; the loads, slips and cambers smooth functions of each stage's time, k2 and
 * k3 at the same time with states apart by a small stage term), up to and across wheel lift. Each
 * result is re-evaluated against its own equations (loads_residual, the tyres taken afresh at the
 * returned loads: within the solve's tolerance, 1e-12 of the axle load) and against a cold Newton
 * solve of the same inputs (the same root, within the tolerance's reach); past the warm-up the
 * prediction takes the solves (one evaluation, no Newton iteration), most of them on earlier
 * slopes. */
static void test_load_solve_fast(void) {
    /* the lean MF 6.1 set (the four-lane kernel, chain-rule slopes) and a full one, which keeps
     * the Newton iteration (its clamps leave no curvature bound: rr_loads_fast_init) */
    rr_tyre_params full;
    rr_diag d;
    RR_CHECK(rr_tir_load(rr_test_src("assets/tyres/Sedan_Pac02Tire.tir"), &full, &d) == RR_OK);
    for (int run = 0; run < 4; run++) {
        const int kind = run & 1, lean = run < 2;
        rr_model m;
        make_model(&m, kind ? RR_MODEL_3DOF : RR_MODEL_9DOF, 1, RR_LOAD_ROLL_AXIS);
        if (!lean) {
            m.veh.tyre[0] = m.veh.tyre[1] = full;
            m.veh.tyre_radius = full.UNLOADED_RADIUS;
        }
        rr_model_cache c;
        rr_model_cache_init(&m, &c);
        c.loads.period = 4;
        const double dt = 1e-3, at[4] = {0.5, 0.5, 1.0, 1.0}, sk[4] = {1.0, 1.2, 0.9, 1.0};
        double worst = 0.0, worst_cold = 0.0;
        int n = 0, n_lift = 0;
        const int N = 8000; /* 2 s */
        for (int k = 0; k < N; k++) {
            const int st = k % 4;
            const double t = (k / 4) * dt + at[st] * dt, wt = 2.0 * RR_PI * 0.46 * t;
            /* a load transfer of up to 1.1 x the static load: the inner wheels lift at its peaks */
            const double tr = 1.1 * sin(wt) * (1.0 + 1e-4 * sk[st]), phi = 0.08 * sin(wt - 0.3);
            const double dsteer = 0.07 * sin(wt + 0.2) * (1.0 + 1e-5 * sk[st]);
            const double delta[4] = {dsteer, dsteer, m.veh.c_delta_phi * phi,
                                     m.veh.c_delta_phi * phi};
            double al[4], ga[4], cd[4], sd[4], f0[4];
            for (int i = 0; i < 4; i++) {
                al[i] = (0.6 * sin(wt + 0.1) + 0.4 * c.xi[i] * cos(wt)) / m.u0 - delta[i];
                ga[i] = m.veh.c_gamma * phi;
                cd[i] = cos(delta[i]);
                sd[i] = sin(delta[i]);
                f0[i] = c.fz0[i] * (1.0 + ((i & 1) ? tr : -tr) * (i < 2 ? 0.85 : 1.0));
            }
            const double h = m.veh.hra + (kind ? 0.0 : 0.004 * sin(wt));
            /* the models' path: the prediction and the tyres there, then the solve */
            double zp[4], fyp[4], mzp[4], fz[4], fy[4], mz[4], fy_sv[4], J[4];
            const int lin = rr_loads_predict_forces(&m, &c, al, ga, zp, fyp, mzp);
            RR_CHECK(
                rr_loads_finish(&m, &c, h, f0, al, ga, cd, sd, lin, zp, fyp, mzp, fz, fy, mz) == 1);
            for (int i = 0; i < 4;
                 i++) /* the couples of the returned forces, as the solve has them */
                fy_sv[i] = fy[i] * cd[i];
            const rr_loads_coef kc = rr_loads_coeffs(&m, &c, h, f0);
            rr_loads_couple((const double(*)[2])kc.g, fy_sv, J);
            worst = fmax(worst, loads_residual(&m, &c, h, f0, al, ga, cd, sd, fz, J));
            rr_wheel_loads wc;
            rr_loads_warm cold;
            memset(&cold, 0, sizeof cold);
            RR_CHECK(rr_solve_loads(&m, &c, h, f0, al, ga, cd, sd, &cold, &wc) == 1);
            for (int i = 0; i < 4; i++) {
                const double scale = fabs(f0[i & ~1]) + fabs(f0[i | 1]);
                worst_cold = fmax(worst_cold, fabs(fz[i] - wc.fz[i]) / scale);
                n_lift += fz[i] == 0.0;
            }
            n++;
        }
        const rr_loads_warm *wm = &c.loads;
        fprintf(stderr,
                "  %s, %s: %d solves (%d lifted wheels), residual <= %.2e of the axle load, %.2e "
                "from a cold Newton solve; %ld by the prediction, %ld of them with new slopes, %ld "
                "tyre evaluations\n",
                kind ? "3-DOF" : "9-DOF frozen", lean ? "lean MF 6.1" : "Sedan_Pac02Tire", n,
                n_lift, worst, worst_cold, wm->linear, wm->slopes, wm->evals);
        RR_CHECK(wm->fast == (lean ? 1 : -1));
        RR_CHECK(worst < 1e-12);
        /* each within the tolerance of the root: |dx| <= 2 tol / (1 - |dG/dS dS/dx|), the
         * contraction at most 0.6 */
        RR_CHECK(worst_cold < 5e-12);
        RR_CHECK(n_lift > 100);
        /* at a lift-off and touch-down the clipped loads are not smooth: the Newton fallback */
        RR_CHECK(wm->solves == N && (lean ? wm->linear > N * 85 / 100 : wm->linear == 0));
        RR_CHECK(lean ? wm->slopes < N / 4 : wm->slopes == 0);
    }
}

int main(void) {
    rr_diag d;
    if (rr_tir_load(rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"), &g_tyre, &d) != RR_OK) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "cannot load the tyre: %s\n", buf);
        return 1;
    }
    RR_RUN(test_segel_parameters);
    RR_RUN(test_meta_defaults_are_the_default_vehicle);
    RR_RUN(test_maneuvers);
    RR_RUN(test_static_equilibrium);
    RR_RUN(test_mirror_symmetry);
    RR_RUN(test_rk4_convergence);
    RR_RUN(test_roll_gradient);
    RR_RUN(test_yaw_gain_bicycle);
    RR_RUN(test_load_solve_residual);
    RR_RUN(test_load_solve_fast);
    RR_RUN(test_frozen_vs_segel);
    RR_RUN(test_paper_roll_gap);
    RR_RUN(test_paper_softer_vehicle_lower_rcf);
    RR_RUN(test_paper_roll_instability_case);
    RR_RUN(test_two_wheel_lift);
    RR_RUN(test_spinout_event);
    RR_RUN(test_nonfinite_stops);
    RR_RUN(test_roll_rate_feedback);
    RR_RUN(test_determinism);
    return RR_TEST_RESULT();
}
