/* test_rollover.c - the ladder of rollover states, the tip-over event and the roll-plane
 * continuation (docs/rollover.md), against analytic values:
 *   - the state table and the ladder's rule;
 *   - quasi-static steer ramp: the first wheel lift and the tip-over onset (second axle's inner
 *     wheel off) at the lateral accelerations of eqs. R10-R13 (rigid vehicle corrected for the
 *     suspension and tyre compliance), and how far the rigid-vehicle value is;
 *   - roll-plane body: from the balance tilt - eps at rest it settles back onto its wheels, from
 *     + eps it falls; without damping its energy (R9) is constant to integration tolerance;
 *   - scenes: the default fishhook reports rcf_below_zero with its time and recovers (no
 *     rolled_over anywhere), fishhook_suv lifts two wheels and lands, rollover_suv tips over at a
 *     stated time, stops there with finite metrics, and with after_rollover: tip lies on its side;
 *   - the blow-up case of issue 12 (hs 3 m, tf 0.3 m, 200 km/h): an event, a clean stop, finite
 *     metrics.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_rules.h"
#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"
#include "rr_test.h"

typedef struct run_out {
    rr_traj traj;
    rr_run_result res;
    int status;
} run_out;

static int run_scene(const char *scene, const char *const *sets, int nsets, run_out *ro,
                     rr_scene *sc_out) {
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_scene_load(rr_test_src(scene), sets, nsets, sc, &d);
    RR_CHECK_MSG(st == RR_OK, "%s: %s", scene, d.msg);
    if (st) {
        free(sc);
        return st;
    }
    RR_CHECK(rr_traj_init(&ro->traj, 8) == RR_OK);
    ro->status =
        rr_simulate(&sc->model, &sc->maneuver, &sc->sim, &ro->traj, &ro->res, NULL, NULL, NULL);
    if (sc_out)
        *sc_out = *sc;
    else
        rr_scene_free(sc);
    free(sc);
    return ro->status;
}

static int metrics_finite(const rr_metrics *mt) {
    return isfinite(mt->min_rcf) && isfinite(mt->max_abs_ay) && isfinite(mt->max_abs_phi) &&
           isfinite(mt->max_abs_r) && isfinite(mt->max_abs_beta) && isfinite(mt->max_abs_ltr) &&
           isfinite(mt->max_cg_rise) && fabs(mt->min_rcf) < 1e3 && mt->max_abs_ay < 1e3;
}

/* ---------------------------------------------------------------- the ladder */
static void test_state_table(void) {
    for (int s = 0; s < RR_RS_COUNT; s++) {
        RR_CHECK(rr_roll_state_find(rr_roll_state_name(s)) == s);
        RR_CHECK(strlen(rr_roll_state_word(s)) > 0 && strlen(rr_roll_state_words(s)) > 0);
    }
    RR_CHECK(!strcmp(rr_roll_state_name(RR_RS_RCF_BELOW_ZERO), "rcf_below_zero"));
    RR_CHECK(strstr(rr_roll_state_words(RR_RS_RCF_BELOW_ZERO), "rollover criterion (eq. 28)"));
    RR_CHECK(rr_roll_state_find("rollover") < 0);
    const double rs = 7.36, none[4] = {0, 0, 0, 0}, twl[4] = {0.06, 0, 0.06, 0};
    const int off[4] = {0, 0, 0, 0}, one[4] = {0, 0, 1, 0}, two[4] = {1, 0, 1, 0};
    RR_CHECK(rr_roll_state_eval(5.0, rs, off, none, 0, 0) == RR_RS_SAFE);
    RR_CHECK(rr_roll_state_eval(1.0, rs, off, none, 0, 0) == RR_RS_MARGINAL);
    RR_CHECK(rr_roll_state_eval(-0.1, rs, off, none, 0, 0) == RR_RS_RCF_BELOW_ZERO);
    RR_CHECK(rr_roll_state_eval(5.0, rs, one, none, 0, 0) == RR_RS_WHEEL_LIFT);
    RR_CHECK(rr_roll_state_eval(-3.0, rs, two, twl, 0, 0) == RR_RS_TWO_WHEEL_LIFT);
    RR_CHECK(rr_roll_state_eval(-3.0, rs, two, twl, 1, 0) == RR_RS_TIPPING);
    RR_CHECK(rr_roll_state_eval(NAN, rs, NULL, NULL, 0, 1) == RR_RS_ROLLED_OVER);
    RR_CHECK(rr_two_wheel_side(twl) == 1);
    const double right[4] = {0, 0.0508, NAN, 0.0508};
    RR_CHECK(rr_two_wheel_side(right) == -1);
    RR_CHECK(rr_rcf_zone(NAN, rs) == -1);
}

/* ---------------------------------------------------------------- quasi-static ramp */
/* Eqs. R10-R13: per axle j the link moment M_j = h_rc Fy_j - (h_rc - R0) mu_j a_y with the steady
 * axle forces Fy_f = a_y (ms b / L + mu_f), Fy_r = a_y (ms a / L + mu_r); spring and tyre roll
 * stiffnesses K_j = 2 ks t^2, kT_j = 2 kt t^2. Stage 1 (all wheels down): phi solves
 * sum K_j (kT_j phi - M_j) / (K_j + kT_j) = ms hs (a_y + g phi); the tyre-load moment of axle j is
 * dM_j = K_j phi_r,j + M_j with phi_r,j = (kT_j phi - M_j) / (K_j + kT_j); its inner wheel lifts
 * at dM_j = 2 t_j Fz0_j. Stage 2 (axle f's inner wheel off): axle f carries dM_f = 2 t_f Fz0_f
 * through its springs, K_f phi_r,f = 2 t_f Fz0_f - M_f, and the same roll balance gives the a_y
 * at which the other axle's inner wheel lifts: the quasi-static tip-over. */
typedef struct axle_q {
    double t, K, kT, fz0, mu, fy_per_ay;
} axle_q;

static void axles(const rr_model *m, axle_q ax[2]) {
    const rr_vehicle *v = &m->veh;
    double fz0[4];
    rr_static_loads(m, fz0);
    const double L = v->a + v->b;
    for (int j = 0; j < 2; j++) {
        axle_q *q = &ax[j];
        q->t = j == 0 ? v->tf : v->tr;
        q->K = 2.0 * v->ks[2 * j] * v->ks_scale * q->t * q->t;
        q->kT = 2.0 * v->kt * q->t * q->t;
        q->fz0 = fz0[2 * j];
        q->mu = v->mu[2 * j] + v->mu[2 * j + 1];
        q->fy_per_ay = v->ms * (j == 0 ? v->b : v->a) / L + q->mu;
    }
}

/* dM_j(a_y) = c0 + c1 a_y in stage 1 (lifted < 0) or stage 2 (axle `lifted` off) */
static double lift_ay(const rr_model *m, const axle_q ax[2], int j, int lifted) {
    const rr_vehicle *v = &m->veh;
    const double g = RR_G, h_rc = v->hra, R0 = v->tyre_radius, mshs = v->ms * v->hs;
    /* everything is affine in a_y: evaluate at a_y = 0 and 1 */
    double dM[2];
    for (int k = 0; k < 2; k++) {
        const double ay = (double)k;
        double M[2], num = mshs * ay, den = -mshs * g;
        for (int i = 0; i < 2; i++) {
            M[i] = h_rc * ax[i].fy_per_ay * ay - (h_rc - R0) * ax[i].mu * ay;
            if (i == lifted) {
                num -= 2.0 * ax[i].t * ax[i].fz0 - M[i]; /* its springs' moment is fixed */
            } else {
                den += ax[i].K * ax[i].kT / (ax[i].K + ax[i].kT);
                num += ax[i].K * M[i] / (ax[i].K + ax[i].kT);
            }
        }
        const double phi = num / den;
        const double phir = (ax[j].kT * phi - M[j]) / (ax[j].kT + ax[j].K);
        dM[k] = ax[j].K * phir + M[j];
    }
    return (2.0 * ax[j].t * ax[j].fz0 - dM[0]) / (dM[1] - dM[0]);
}

static void test_quasi_static_ramp(void) {
    rr_model m;
    memset(&m, 0, sizeof m);
    rr_vehicle_default(&m.veh);
    rr_diag d;
    RR_CHECK(rr_tir_load(rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"), &m.veh.tyre[0],
                         &d) == RR_OK);
    m.veh.tyre[1] = m.veh.tyre[0];
    m.veh.tyre_radius = m.veh.tyre[0].UNLOADED_RADIUS;
    /* a tall test body (SSF 0.68): it lifts and tips well below the tyres' friction limit */
    m.veh.hs = 0.9;
    m.veh.hra = 0.2;
    rr_model_opts_default(&m.opts);
    m.opts.aligning_moment = 0; /* the axle forces then follow from the moment balance alone */
    m.u0 = 60.0 / 3.6;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_STEP);
    man.start_s = 0.5;
    man.rate_radps = 4.0 * RR_DEG; /* hand wheel: a_y grows by about 0.02 g/s */
    man.amplitude_rad = 160.0 * RR_DEG;
    rr_sim_opts o;
    rr_sim_opts_default(&o);
    o.duration = 40.5;
    o.output_dt = 0.01;
    rr_traj tr;
    RR_CHECK(rr_traj_init(&tr, 8) == RR_OK);
    rr_run_result *res = calloc(1, sizeof *res);
    RR_CHECK(rr_simulate(&m, &man, &o, &tr, res, NULL, NULL, NULL) == RR_OK);
    const rr_metrics *mt = &res->metrics;
    RR_CHECK_MSG(!isnan(mt->t_first_lift) && !isnan(mt->t_rolled_over),
                 "first lift %.3f, rolled over %.3f", mt->t_first_lift, mt->t_rolled_over);
    /* the measured a_y at the first lift and at the second axle's lift (both inner wheels off) */
    double ay_first = NAN, ay_both = NAN, t_both = NAN;
    int first_axle = -1;
    for (int i = 0; i < tr.nrows; i++) {
        const double l1 = tr.col[RR_CH_lift1][i], l3 = tr.col[RR_CH_lift3][i];
        if (isnan(ay_first) && (l1 > 0.5 || l3 > 0.5)) {
            ay_first = tr.col[RR_CH_ay][i];
            first_axle = l1 > 0.5 ? 0 : 1;
        }
        if (isnan(ay_both) && l1 > 0.5 && l3 > 0.5) {
            ay_both = tr.col[RR_CH_ay][i];
            t_both = tr.col[RR_CH_t][i];
        }
    }
    axle_q ax[2];
    axles(&m, ax);
    const double a1f = lift_ay(&m, ax, 0, -1), a1r = lift_ay(&m, ax, 1, -1);
    const int first = a1f < a1r ? 0 : 1;
    const double a1 = fmin(a1f, a1r), a2 = lift_ay(&m, ax, 1 - first, first);
    /* the rigid vehicle: total CG over the track, a_y / g = t / H_total */
    rr_tip_geom g0;
    double s0[RR_NSTATE] = {0};
    rr_outputs out0;
    memset(&out0, 0, sizeof out0);
    rr_static_loads(&m, out0.fz);
    rr_tip_geometry(&m, s0, &out0, 1, &g0);
    const double rigid = RR_G * g0.d / g0.h;
    fprintf(stderr,
            "  quasi-static ramp: first lift (%s axle) a_y %.3f m/s^2, analytic %.3f (%+.2f %%); "
            "both inner wheels off %.3f at t = %.2f s, analytic %.3f (%+.2f %%); tip-over at "
            "t = %.2f s; rigid vehicle %.3f (the compliance lowers the first lift by %.1f %%)\n",
            first_axle == 0 ? "front" : "rear", ay_first, a1, 100.0 * (ay_first / a1 - 1.0),
            ay_both, t_both, a2, 100.0 * (ay_both / a2 - 1.0), mt->t_rolled_over, rigid,
            100.0 * (1.0 - a1 / rigid));
    RR_CHECK(first_axle == first);
    RR_CHECK_NEAR(ay_first, a1, 0, 0.02);
    RR_CHECK_NEAR(ay_both, a2, 0, 0.02);
    /* once on two wheels it falls over at that lateral acceleration without more of it: the
     * ramp adds about 0.02 g/s, and the fall from near the balance takes under two seconds */
    RR_CHECK_MSG(mt->t_rolled_over > t_both && mt->t_rolled_over < t_both + 2.0,
                 "two wheels off at %.3f s, tip-over at %.3f s", t_both, mt->t_rolled_over);
    RR_CHECK(a1 < rigid);
    RR_CHECK(res->t_end == mt->t_rolled_over); /* after_rollover: stop */
    RR_CHECK(metrics_finite(mt));
    free(res);
    rr_traj_free(&tr);
}

/* ---------------------------------------------------------------- roll-plane energy */
static void test_rollplane_energy(void) {
    /* the paper's vehicle at rest, read as one rigid body on its right wheels */
    rr_model m;
    memset(&m, 0, sizeof m);
    rr_vehicle_default(&m.veh);
    m.veh.tyre_radius = 0.3135;
    rr_model_opts_default(&m.opts);
    double s[RR_NSTATE] = {0};
    rr_outputs out;
    memset(&out, 0, sizeof out);
    rr_static_loads(&m, out.fz);
    rr_tip_geom g;
    rr_tip_geometry(&m, s, &out, 1, &g);
    RR_CHECK_NEAR(g.margin, g.d, 1e-12, 0); /* upright: the CG is d inside the line */
    RR_CHECK(g.d > 0.7 && g.d < 0.8 && g.h > 0.4 && g.h < 0.6);
    rr_rollplane rp;
    rr_rollplane_from_geom(&m, &g, &out, &rp); /* no tyre force: a_l = 0 */
    RR_CHECK(rp.a_l == 0.0);
    const double tip = rr_rollplane_balance(&rp);
    RR_CHECK_NEAR(tip, atan2(g.d, g.h), 1e-12, 0);
    const double eps = 0.5 * RR_DEG, h = 1e-3;
    /* below the balance tilt it settles back onto its wheels ... */
    double x = tip - eps, v = 0.0;
    int steps = 0;
    while (x > 0.0 && steps < 20000) {
        rr_rollplane_step(&rp, h, &x, &v);
        steps++;
    }
    RR_CHECK_MSG(x <= 0.0 && v < 0.0, "from tip - eps: tilt %.4f rate %.4f after %d steps", x, v,
                 steps);
    /* ... above it, it falls; the energy stays constant without damping */
    x = tip + eps;
    v = 0.0;
    const double e0 = rr_rollplane_energy(&rp, x, v);
    double worst = 0.0;
    steps = 0;
    while (x < rp.tilt_rest && steps < 20000) {
        rr_rollplane_step(&rp, h, &x, &v);
        worst = fmax(worst, fabs(rr_rollplane_energy(&rp, x, v) - e0));
        steps++;
    }
    const double drop = rp.m * RR_G * g.h; /* scale: the potential energy of the CG height */
    fprintf(stderr,
            "  roll-plane: balance tilt %.2f deg (atan(d/h), d %.3f m, h %.3f m), side on the "
            "road at %.2f deg after %.3f s from +%.1f deg; energy drift %.2e J (%.1e of m g h)\n",
            tip / RR_DEG, g.d, g.h, rp.tilt_rest / RR_DEG, steps * h, eps / RR_DEG, worst,
            worst / drop);
    RR_CHECK(x >= rp.tilt_rest && v > 0.0);
    RR_CHECK(worst < 1e-9 * drop);
    /* with the lateral load, the balance tilt is smaller and energy still holds (R8, R9) */
    rp.a_l = 3.0;
    RR_CHECK(rr_rollplane_balance(&rp) < tip);
    x = 0.2;
    v = 0.5;
    const double e1 = rr_rollplane_energy(&rp, x, v);
    for (int k = 0; k < 500; k++)
        rr_rollplane_step(&rp, h, &x, &v);
    RR_CHECK_NEAR(rr_rollplane_energy(&rp, x, v), e1, 1e-9 * drop, 0);
    /* damping takes energy out */
    rp.c = 2000.0;
    x = 0.2;
    v = 0.5;
    for (int k = 0; k < 500; k++)
        rr_rollplane_step(&rp, h, &x, &v);
    RR_CHECK(rr_rollplane_energy(&rp, x, v) < e1);
}

/* ---------------------------------------------------------------- scenes */
static void test_default_scene_recovers(void) {
    run_out ro;
    RR_CHECK(run_scene("scenes/fishhook.yaml", NULL, 0, &ro, NULL) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    RR_CHECK(isnan(mt->t_rolled_over) && isnan(mt->t_tipping));
    RR_CHECK(mt->worst_state == RR_RS_RCF_BELOW_ZERO);
    RR_CHECK(mt->state == RR_RS_SAFE); /* recovered */
    RR_CHECK_NEAR(mt->t_state[RR_RS_RCF_BELOW_ZERO], 2.167, 1e-9, 0);
    RR_CHECK(isnan(mt->t_first_lift));
    for (int i = 0; i < mt->n_events; i++)
        RR_CHECK(mt->events[i].kind != RR_EV_ROLLED_OVER && mt->events[i].kind != RR_EV_TIPPING);
    for (int i = 0; i < ro.traj.nrows; i++) {
        RR_CHECK(ro.traj.col[RR_CH_state][i] < RR_RS_WHEEL_LIFT);
        RR_CHECK(ro.traj.col[RR_CH_phase][i] == RR_PHASE_MODEL);
    }
    RR_CHECK(ro.res.t_end == 6.0);
    rr_traj_free(&ro.traj);
}

static void test_fishhook_suv_lands(void) {
    run_out ro;
    RR_CHECK(run_scene("scenes/fishhook_suv.yaml", NULL, 0, &ro, NULL) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    RR_CHECK(!isnan(mt->t_two_wheel_lift));
    RR_CHECK(mt->worst_state == RR_RS_TWO_WHEEL_LIFT);
    RR_CHECK(isnan(mt->t_rolled_over) && isnan(mt->t_tipping));
    RR_CHECK(mt->state < RR_RS_WHEEL_LIFT); /* landed */
    RR_CHECK(ro.res.t_end == 6.0);
    rr_traj_free(&ro.traj);
}

static void test_rollover_suv_stops(void) {
    run_out ro;
    rr_scene sc;
    RR_CHECK(run_scene("scenes/rollover_suv.yaml", NULL, 0, &ro, &sc) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    RR_CHECK_NEAR(mt->ssf, 1.0, 0.005, 0);             /* the scene file's stated SSF */
    RR_CHECK_NEAR(mt->t_rolled_over, 3.122, 0.002, 0); /* the time the scene file states */
    RR_CHECK(!isnan(mt->t_tipping) && mt->t_tipping < mt->t_rolled_over);
    RR_CHECK(mt->t_tipping >= mt->t_two_wheel_lift);
    RR_CHECK(mt->worst_state == RR_RS_ROLLED_OVER && mt->state == RR_RS_ROLLED_OVER);
    RR_CHECK(ro.res.t_end == mt->t_rolled_over); /* the run stops there */
    RR_CHECK(metrics_finite(mt));
    /* the last row is the tip-over instant; rows since the tipping began say so */
    const int n = ro.traj.nrows;
    RR_CHECK(ro.traj.col[RR_CH_t][n - 1] == mt->t_rolled_over);
    RR_CHECK(ro.traj.col[RR_CH_state][n - 1] == RR_RS_ROLLED_OVER);
    for (int i = 0; i < n - 1; i++) {
        double t = ro.traj.col[RR_CH_t][i], s = ro.traj.col[RR_CH_state][i];
        if (t >= mt->t_tipping)
            RR_CHECK(s == RR_RS_TIPPING);
        else
            RR_CHECK(s <= RR_RS_TWO_WHEEL_LIFT);
    }
    /* the rigid vehicle's total-CG SSF, for the record */
    rr_tip_geom g0;
    double s0[RR_NSTATE] = {0};
    rr_outputs out0;
    memset(&out0, 0, sizeof out0);
    rr_static_loads(&sc.model, out0.fz);
    rr_tip_geometry(&sc.model, s0, &out0, 1, &g0);
    fprintf(stderr,
            "  rollover_suv: SSF %.3f (sprung CG), %.3f (total CG); two-wheel lift %.3f s, "
            "tipping %.3f s, rolled over %.3f s at roll %.1f deg\n",
            mt->ssf, g0.d / g0.h, mt->t_two_wheel_lift, mt->t_tipping, mt->t_rolled_over,
            mt->phi_tip / RR_DEG);
    rr_scene_free(&sc);
    rr_traj_free(&ro.traj);
}

static void test_rollover_suv_tip(void) {
    static const char *const sets[] = {"model.after_rollover=tip"};
    run_out ro;
    RR_CHECK(run_scene("scenes/rollover_suv.yaml", sets, 1, &ro, NULL) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    const rr_traj *tr = &ro.traj;
    const int n = tr->nrows;
    RR_CHECK(ro.res.t_model_end == mt->t_rolled_over);
    RR_CHECK(ro.res.t_end == 6.0 && !isnan(ro.res.t_rest));
    RR_CHECK(tr->col[RR_CH_phase][n - 1] == RR_PHASE_REST);
    /* on its side: |roll| > 80 deg at rest, tilt growing monotonically through the tip phase */
    RR_CHECK_MSG(fabs(tr->col[RR_CH_phi][n - 1]) > 80.0 * RR_DEG, "roll at rest %.1f deg",
                 tr->col[RR_CH_phi][n - 1] / RR_DEG);
    double last = 0.0;
    int n_tip = 0;
    for (int i = 0; i < n; i++) {
        const double ph = tr->col[RR_CH_phase][i];
        if (ph == RR_PHASE_MODEL)
            continue;
        RR_CHECK(tr->col[RR_CH_state][i] == RR_RS_ROLLED_OVER);
        RR_CHECK(isnan(tr->col[RR_CH_rcf][i])); /* not the model: no RCF */
        const double a = fabs(tr->col[RR_CH_tilt][i]);
        RR_CHECK(a >= last - 1e-12);
        last = a;
        n_tip += ph == RR_PHASE_TIP;
    }
    RR_CHECK(n_tip > 5);
    /* the metrics are those of the model's run: the same as with after_rollover: stop */
    run_out rs;
    RR_CHECK(run_scene("scenes/rollover_suv.yaml", NULL, 0, &rs, NULL) == RR_OK);
    RR_CHECK(rs.res.metrics.min_rcf == mt->min_rcf);
    RR_CHECK(rs.res.metrics.max_abs_phi == mt->max_abs_phi);
    RR_CHECK(rs.res.metrics.max_abs_ay == mt->max_abs_ay);
    rr_traj_free(&rs.traj);
    rr_traj_free(&ro.traj);
}

static void test_blow_up_case(void) {
    /* issue 12: without the tip-over this run integrated a body past 90 deg until r = -1.6e101 */
    static const char *const sets[] = {"vehicle.hs=3.0", "vehicle.tf=0.3", "speed_kmh=200"};
    run_out ro;
    RR_CHECK(run_scene("scenes/fishhook.yaml", sets, 3, &ro, NULL) == RR_OK);
    const rr_metrics *mt = &ro.res.metrics;
    RR_CHECK(!isnan(mt->t_rolled_over));
    RR_CHECK(ro.res.t_end == mt->t_rolled_over && ro.res.t_end < 1.5);
    RR_CHECK(metrics_finite(mt));
    int found = 0;
    for (int i = 0; i < mt->n_events; i++)
        found += mt->events[i].kind == RR_EV_ROLLED_OVER;
    RR_CHECK(found == 1);
    fprintf(stderr, "  blow-up case: rolled over at %.3f s (roll %.1f deg), min RCF %.3f\n",
            mt->t_rolled_over, mt->phi_tip / RR_DEG, mt->min_rcf);
    rr_traj_free(&ro.traj);
}

int main(void) {
    RR_RUN(test_state_table);
    RR_RUN(test_quasi_static_ramp);
    RR_RUN(test_rollplane_energy);
    RR_RUN(test_default_scene_recovers);
    RR_RUN(test_fishhook_suv_lands);
    RR_RUN(test_rollover_suv_stops);
    RR_RUN(test_rollover_suv_tip);
    RR_RUN(test_blow_up_case);
    return RR_TEST_RESULT();
}
