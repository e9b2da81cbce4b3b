/* test_traj.c - the status table, channel and metadata tables, typed metadata, sampling and
 * derivation of missing channels. */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_rules.h"
#include "rollreplay/rr_traj.h"
#include "rr_test.h"

/* every status code has its own name and text from the one table; outside it, a fixed text */
static void test_status_table(void) {
    RR_CHECK(RR_OK == 0 && RR_STATUS_COUNT > RR_EINTERRUPTED);
    RR_CHECK(strcmp(rr_strerror(RR_OK), "ok") == 0);
    RR_CHECK(strcmp(rr_status_name(RR_EIO), "RR_EIO") == 0);
    RR_CHECK(strcmp(rr_strerror(RR_EINTERRUPTED), "interrupted") == 0);
    for (int a = 0; a < RR_STATUS_COUNT; a++) {
        RR_CHECK_MSG(rr_status_name(a) && rr_status_name(a)[0], "code %d has no name", a);
        RR_CHECK_MSG(strcmp(rr_strerror(a), "unknown error") != 0, "code %d has no text", a);
        for (int b = 0; b < a; b++)
            RR_CHECK_MSG(strcmp(rr_strerror(a), rr_strerror(b)) != 0, "codes %d and %d: %s", a, b,
                         rr_strerror(a));
    }
    RR_CHECK(strcmp(rr_strerror(RR_STATUS_COUNT), "unknown error") == 0);
    RR_CHECK(strcmp(rr_strerror(-1), "unknown error") == 0);
    RR_CHECK(rr_status_name(RR_STATUS_COUNT) == NULL && rr_status_name(-3) == NULL);
}

static void test_channel_names(void) {
    RR_CHECK(rr_channel_find("phi") == RR_CH_phi);
    RR_CHECK(rr_channel_find("phi_rad") == RR_CH_phi);
    RR_CHECK(rr_channel_find("fz3_n") == RR_CH_fz3);
    RR_CHECK(rr_channel_find("phi_deg") == -1);
    RR_CHECK(rr_channel_find("nope") == -1);
    RR_CHECK(strcmp(rr_channel_unit(RR_CH_rcf), "m2ps2") == 0);
    /* every name is unique */
    for (int i = 0; i < RR_TRAJ_NCH; i++)
        RR_CHECK(rr_channel_find(rr_channel_name(i)) == i);
}

static void test_sample_interpolates(void) {
    rr_traj tr;
    RR_CHECK(rr_traj_init(&tr, 3) == RR_OK);
    double row[RR_TRAJ_NCH] = {0};
    for (int i = 0; i < 3; i++) {
        row[RR_CH_t] = 0.1 * i;
        row[RR_CH_phi] = 2.0 * i;
        row[RR_CH_lift1] = i == 1 ? 1.0 : 0.0;
        RR_CHECK(rr_traj_append(&tr, row) == RR_OK);
    }
    RR_CHECK(rr_traj_append(&tr, row) == RR_ERANGE);
    double out[RR_TRAJ_NCH];
    rr_traj_sample(&tr, 0.05, out);
    RR_CHECK_NEAR(out[RR_CH_phi], 1.0, 1e-12, 0);
    RR_CHECK_NEAR(out[RR_CH_lift1], 0.0, 0, 0); /* flags are held, not interpolated */
    rr_traj_sample(&tr, 0.15, out);
    RR_CHECK_NEAR(out[RR_CH_phi], 3.0, 1e-12, 0);
    RR_CHECK_NEAR(out[RR_CH_lift1], 1.0, 0, 0);
    rr_traj_sample(&tr, 9.0, out); /* clamped */
    RR_CHECK_NEAR(out[RR_CH_phi], 4.0, 1e-12, 0);
    rr_traj_free(&tr);
}

static void test_derive_path(void) {
    /* constant yaw rate r at speed u0: a circle of radius u0/r */
    rr_traj tr;
    rr_traj_init_empty(&tr);
    RR_CHECK(rr_traj_reserve(&tr, 1001) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_t) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_r) == RR_OK);
    double row[RR_TRAJ_NCH] = {0};
    for (int i = 0; i <= 1000; i++) {
        row[RR_CH_t] = 0.01 * i;
        row[RR_CH_r] = 0.2;
        RR_CHECK(rr_traj_append(&tr, row) == RR_OK);
    }
    unsigned char mask[RR_TRAJ_NCH];
    RR_CHECK(rr_traj_derive_missing(&tr, 10.0, mask) == RR_OK);
    RR_CHECK(mask[RR_CH_psi] && mask[RR_CH_x] && mask[RR_CH_y]);
    RR_CHECK(!mask[RR_CH_r]);
    /* after 10 s: psi = 2 rad, position on the circle of radius 50 m */
    int n = tr.nrows - 1;
    RR_CHECK_NEAR(tr.col[RR_CH_psi][n], 2.0, 1e-9, 0);
    RR_CHECK_NEAR(tr.col[RR_CH_x][n], 50.0 * sin(2.0), 1e-3, 0);
    RR_CHECK_NEAR(tr.col[RR_CH_y][n], 50.0 * (1 - cos(2.0)), 1e-3, 0);
    rr_traj_free(&tr);
}

static void test_meta_table(void) {
    /* every key is unique and found by name; types and defaults as listed */
    for (int k = 0; k < RR_TRAJ_NMETA; k++)
        RR_CHECK(rr_meta_find(rr_meta_name(k)) == k);
    RR_CHECK(rr_meta_find("angles_deg") == -1 && rr_meta_find(NULL) == -1);
    RR_CHECK(rr_meta_type_of(RR_META_u0) == RR_META_NUM &&
             !strcmp(rr_meta_unit(RR_META_u0), "mps"));
    RR_CHECK(rr_meta_type_of(RR_META_format) == RR_META_INT);
    RR_CHECK(rr_meta_type_of(RR_META_angles) == RR_META_STR);
    RR_CHECK(rr_meta_default_num(RR_META_u0) == 75.0 / 3.6);
    RR_CHECK(isnan(rr_meta_default_num(RR_META_rcf_static)));
    RR_CHECK(!strcmp(rr_meta_default_str(RR_META_angles), "deg"));
    RR_CHECK(rr_meta_default_str(RR_META_a) == NULL);
}

static void test_meta_typed(void) {
    rr_traj tr;
    rr_traj_init_empty(&tr);
    double x = 0;
    /* absent: the table's default, reported as absent */
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_tyre_radius, &x) == 0 && x == 0.3135);
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_fz0_1, &x) == 0 && isnan(x));
    RR_CHECK(!strcmp(rr_traj_meta_get_str(&tr, RR_META_angles), "deg") && rr_traj_angles_deg(&tr));
    RR_CHECK(!strcmp(rr_traj_meta_get_str(&tr, RR_META_scene), ""));
    /* written with %.9g, integers as integers; read back */
    RR_CHECK(rr_traj_meta_put_num(&tr, RR_META_u0, 75.0 / 3.6) == RR_OK);
    RR_CHECK(!strcmp(rr_traj_meta_get(&tr, "u0"), "20.8333333"));
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_u0, &x) == 1 && x == 20.8333333);
    RR_CHECK(rr_traj_meta_put_num(&tr, RR_META_format, 1) == RR_OK);
    RR_CHECK(!strcmp(rr_traj_meta_get(&tr, "format"), "1"));
    RR_CHECK(rr_traj_meta_put_str(&tr, RR_META_angles, "rad") == RR_OK && !rr_traj_angles_deg(&tr));
    /* a wrong type or a non-finite number is refused and changes nothing */
    RR_CHECK(rr_traj_meta_put_str(&tr, RR_META_u0, "fast") == RR_EINVAL);
    RR_CHECK(rr_traj_meta_put_num(&tr, RR_META_angles, 1.0) == RR_EINVAL);
    RR_CHECK(rr_traj_meta_put_num(&tr, RR_META_u0, NAN) == RR_EINVAL);
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_u0, &x) == 1 && x == 20.8333333);
    /* text that is not a number reads as absent */
    rr_traj_meta_set(&tr, "kt", "stiff");
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_kt, &x) == 0 && x == 200000.0);
    rr_traj_free(&tr);
}

/* Per-cycle statistics against an analytic sine: steer s0 sin(w (t - t0)), ay = A sin(w (t - t0) -
 * p): the lag is p / w in every cycle, max |ay| is A, and the windows are t0 + k T. Both steer
 * directions. */
static void test_cycles_analytic_sine(void) {
    const double t0 = 1.0, f = 0.5, w = 2 * RR_PI * f, p = 0.6, A = 5.0, dt = 1e-3;
    for (int dir = -1; dir <= 1; dir += 2) {
        rr_cycle_stats c[RR_MAX_CYCLES];
        rr_cycle_acc acc;
        RR_CHECK(rr_cycles_init(&acc, c, 3, t0, 1.0 / f, dir) == 3);
        for (int i = 0; i <= 8000; i++) {
            double t = i * dt, tau = t - t0;
            double ay = tau > 0 ? dir * A * sin(w * tau - p) : 0.0;
            double phi = 0.01 * ay, rcf = 7.0 - fabs(ay);
            rr_cycles_feed(&acc, c, t, rcf, ay, 0.001 * fabs(ay), phi, 0.3 * ay);
        }
        rr_cycles_finish(&acc, c, 4.5);
        for (int k = 0; k < 3; k++) {
            RR_CHECK(c[k].index == k + 1);
            RR_CHECK_NEAR(c[k].t0, t0 + 2.0 * k, 1e-12, 0);
            RR_CHECK_NEAR(c[k].t1, t0 + 2.0 * (k + 1), 1e-12, 0);
            RR_CHECK_NEAR(c[k].lag_s, p / w, 1e-6, 0);
            RR_CHECK_NEAR(c[k].max_abs_ay, A, 1e-4, 0);
            RR_CHECK_NEAR(c[k].min_rcf, 7.0 - A, 1e-4, 0);
            RR_CHECK_NEAR(c[k].max_abs_phi, 0.01 * A, 1e-6, 0);
        }
        RR_CHECK(!c[0].after_spinout && c[1].after_spinout && c[2].after_spinout);
    }
    /* no crossing the steer's way inside a cycle: no lag; a cycle without samples: NAN */
    rr_cycle_stats c[RR_MAX_CYCLES];
    rr_cycle_acc acc;
    rr_cycles_init(&acc, c, 2, 0.0, 1.0, 1);
    for (int i = 0; i <= 100; i++)
        rr_cycles_feed(&acc, c, 0.01 * i, 1.0, -1.0, 0.0, 0.0, 0.0);
    rr_cycles_finish(&acc, c, NAN);
    RR_CHECK(isnan(c[0].lag_s) && c[0].max_abs_ay == 1.0);
    RR_CHECK(isnan(c[1].max_abs_ay) && isnan(c[1].min_rcf) && !c[1].after_spinout);
}

int main(void) {
    RR_RUN(test_status_table);
    RR_RUN(test_channel_names);
    RR_RUN(test_sample_interpolates);
    RR_RUN(test_derive_path);
    RR_RUN(test_meta_table);
    RR_RUN(test_meta_typed);
    RR_RUN(test_cycles_analytic_sine);
    return RR_TEST_RESULT();
}
