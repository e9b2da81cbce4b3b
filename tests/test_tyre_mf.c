/* test_tyre_mf.c - the Magic Formula evaluator against the independent Python reference
 * (tools/mf_reference.py -> tests/data/mf_reference.csv) and against published behaviour:
 * symmetry, ISO-W signs, peak ~ mu Fz, Kya(FNOMIN) = PKY1 FNOMIN sin(PKY4 atan(1/PKY2)), LFZO
 * (paper figure 5), left/right mirroring, camber thrust, guards; the fast elementary functions
 * against libm and the fast evaluation path (exact identities, fast atan/sin/cos) against the
 * reference path that evaluates every term with libm. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_tyre.h"
#include "rr_test.h"
#include "sim/sim_internal.h"

#define VX (75.0 / 3.6)

static const char *const tyre_files[] = {"PacejkaBook_Defaults.tir", "mf_185_80R14.tir",
                                         "Sedan_Pac02Tire.tir",
                                         "ExternData_sample_MF61_205_60R15.tir"};
#define NTYRES 4

static rr_tyre_params tyres[NTYRES];

static void load_all(void) {
    for (int i = 0; i < NTYRES; i++) {
        char rel[256], msg[1024];
        rr_diag d;
        snprintf(rel, sizeof rel, "tests/data/tyres/%s", tyre_files[i]);
        int st = rr_tir_load(rr_test_src(rel), &tyres[i], &d);
        rr_diag_format(&d, msg, sizeof msg);
        RR_CHECK_MSG(st == RR_OK, "%s", msg);
    }
}

static rr_tyre_force fit(const rr_tyre_params *p, double alpha, double gamma, double fz) {
    rr_tyre_slip s = {0.0, alpha, gamma, fz, VX};
    rr_tyre_force f;
    rr_tyre_mf_eval(p, &s, &f);
    return f;
}

static void test_reference_csv(void) {
    FILE *f = fopen(rr_test_src("tests/data/mf_reference.csv"), "r");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    char line[512];
    int rows = 0, per_file[NTYRES] = {0};
    double max_rel_fy = 0.0, max_rel_mz = 0.0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || strncmp(line, "file,", 5) == 0)
            continue;
        char name[128];
        double fz, alpha, gamma, vx, fy, mz;
        if (sscanf(line, "%127[^,],%lf,%lf,%lf,%lf,%lf,%lf", name, &fz, &alpha, &gamma, &vx, &fy,
                   &mz) != 7) {
            RR_CHECK_MSG(0, "bad reference row: %s", line);
            continue;
        }
        int k = -1;
        for (int i = 0; i < NTYRES; i++)
            if (strcmp(name, tyre_files[i]) == 0)
                k = i;
        RR_CHECK_MSG(k >= 0, "unknown file %s", name);
        if (k < 0)
            continue;
        rr_tyre_slip s = {0.0, alpha, gamma, fz, vx};
        rr_tyre_force out;
        rr_tyre_mf_eval(&tyres[k], &s, &out);
        /* relative 1e-9, with an absolute floor of 1e-9 of the load scale for values near 0 */
        RR_CHECK_NEAR(out.fy, fy, 1e-9 * fz, 1e-9);
        RR_CHECK_NEAR(out.mz, mz, 1e-9 * fz * 0.01, 1e-9);
        if (fabs(fy) > 1e-3)
            max_rel_fy = fmax(max_rel_fy, fabs(out.fy - fy) / fabs(fy));
        if (fabs(mz) > 1e-3)
            max_rel_mz = fmax(max_rel_mz, fabs(out.mz - mz) / fabs(mz));
        rows++;
        per_file[k]++;
    }
    fclose(f);
    fprintf(stderr, "  %d reference rows, max rel diff Fy %.3g, Mz %.3g\n", rows, max_rel_fy,
            max_rel_mz);
    RR_CHECK(rows >= 400);
    for (int i = 0; i < NTYRES; i++)
        RR_CHECK_MSG(per_file[i] > 0, "no rows for %s", tyre_files[i]);
}

/* PacejkaBook_Defaults is symmetric and shift-free. */
static void test_symmetry_and_signs(void) {
    const rr_tyre_params *p = &tyres[0];
    const double loads[] = {1000.0, 4000.0, 7000.0};
    for (int i = 0; i < 3; i++) {
        double fz = loads[i];
        rr_tyre_force f0 = fit(p, 0.0, 0.0, fz);
        RR_CHECK_NEAR(f0.fy, 0.0, 1e-12, 0);
        RR_CHECK_NEAR(f0.mz, 0.0, 1e-12, 0);
        for (double a = 0.005; a < 0.6; a += 0.05) {
            rr_tyre_force fp = fit(p, a, 0.0, fz), fm = fit(p, -a, 0.0, fz);
            RR_CHECK_NEAR(fm.fy, -fp.fy, 1e-9, 1e-12);
            RR_CHECK_NEAR(fm.mz, -fp.mz, 1e-9, 1e-12);
            RR_CHECK_MSG(fp.fy < 0.0, "ISO-W: alpha %g > 0 must give Fy < 0 (got %g)", a, fp.fy);
            RR_CHECK(fp.fx == 0.0);
        }
        /* self-aligning in the linear range: Mz > 0 for alpha > 0 */
        RR_CHECK(fit(p, 0.02, 0.0, fz).mz > 0.0);
    }
    /* same signs for every shipped tyre at a moderate slip angle */
    for (int k = 0; k < NTYRES; k++) {
        rr_tyre_force f = fit(&tyres[k], 0.05, 0.0, 4000.0);
        RR_CHECK_MSG(f.fy < -1000.0 && f.mz > 0.0, "%s: fy %g mz %g", tyre_files[k], f.fy, f.mz);
    }
}

/* Golden-section search of max |Fy| over alpha in [0, 1]. */
static double peak_fy(const rr_tyre_params *p, double fz) {
    double a = 0.0, b = 1.0, g = (sqrt(5.0) - 1.0) / 2.0;
    double c = b - g * (b - a), d = a + g * (b - a);
    for (int it = 0; it < 200; it++) {
        if (fabs(fit(p, c, 0.0, fz).fy) > fabs(fit(p, d, 0.0, fz).fy))
            b = d;
        else
            a = c;
        c = b - g * (b - a);
        d = a + g * (b - a);
    }
    return fabs(fit(p, 0.5 * (a + b), 0.0, fz).fy);
}

static void test_peak_and_stiffness(void) {
    const rr_tyre_params *p = &tyres[0];
    /* no shifts, Ey = 0: the peak is exactly Dy = (PDY1 + PDY2 dfz) Fz */
    const double loads[] = {2000.0, 4000.0, 6000.0};
    for (int i = 0; i < 3; i++) {
        double fz = loads[i], dfz = (fz - 4000.0) / 4000.0;
        RR_CHECK_NEAR(peak_fy(p, fz), (1.0 - 0.05 * dfz) * fz, 0, 1e-9);
    }
    /* Kya(FNOMIN) = PKY1 FNOMIN sin(PKY4 atan(1/PKY2)) = -15 * 4000 * sin(2 atan(0.5)) = -48000 */
    double k = rr_tyre_cornering_stiffness(p, 4000.0);
    RR_CHECK_NEAR(k, -15.0 * 4000.0 * sin(2.0 * atan(0.5)), 0, 1e-9);
    RR_CHECK_NEAR(k, -48000.0, 0, 1e-9);
    RR_CHECK(rr_tyre_cornering_stiffness(p, 0.0) == 0.0);
    /* the analytic slope agrees with a central difference for every tyre (with shifts) */
    for (int t = 0; t < NTYRES; t++) {
        double h = 1e-6, fz = 4000.0;
        double fd = (fit(&tyres[t], h, 0.0, fz).fy - fit(&tyres[t], -h, 0.0, fz).fy) / (2.0 * h);
        double ka = rr_tyre_cornering_stiffness(&tyres[t], fz);
        RR_CHECK_NEAR(ka, fd, 0, 1e-5);
        RR_CHECK_MSG(ka < -30000.0 && ka > -150000.0, "%s: Kya %g", tyre_files[t], ka);
    }
}

/* The paper's figure 5: a larger LFZO raises stiffness and peak at the same load. */
static void test_lfzo(void) {
    rr_tyre_params p = tyres[0];
    double prev_k = 0.0, prev_peak = 0.0;
    const double lfzo[] = {0.6, 0.8, 1.0, 1.2, 1.4};
    for (int i = 0; i < 5; i++) {
        RR_CHECK(rr_tyre_param_set(&p, "LFZO", lfzo[i]) == RR_OK);
        double k = fabs(rr_tyre_cornering_stiffness(&p, 4000.0));
        double pk = peak_fy(&p, 4000.0);
        fprintf(stderr, "  LFZO %.1f: |Kya(4000 N)| = %.1f N/rad, peak |Fy| = %.1f N\n", lfzo[i], k,
                pk);
        if (i > 0) {
            RR_CHECK_MSG(k > prev_k, "stiffness must rise with LFZO (%g <= %g)", k, prev_k);
            RR_CHECK_MSG(pk > prev_peak, "peak must rise with LFZO (%g <= %g)", pk, prev_peak);
        }
        prev_k = k;
        prev_peak = pk;
    }
    /* LFZO = 1.2 at Fz = 4800 N is the unscaled tyre at 4000 N scaled by 1.2 in load */
    RR_CHECK(rr_tyre_param_set(&p, "LFZO", 1.2) == RR_OK);
    RR_CHECK_NEAR(rr_tyre_cornering_stiffness(&p, 4800.0),
                  1.2 * rr_tyre_cornering_stiffness(&tyres[0], 4000.0), 0, 1e-9);
    /* the Sedan file's LFZO 0.81 is honoured: overriding it to 1 changes the forces */
    rr_tyre_params s = tyres[2];
    double fy081 = fit(&s, 0.05, 0.0, 4000.0).fy;
    RR_CHECK(rr_tyre_param_set(&s, "lfzo", 1.0) == RR_OK);
    RR_CHECK(fabs(fit(&s, 0.05, 0.0, 4000.0).fy - fy081) > 10.0);
}

static void test_scaling_factors(void) {
    const rr_tyre_params *base = &tyres[0];
    rr_tyre_params p = *base;
    /* LMUY scales the peak, LKY the stiffness, LTR the trail (Mz), LCY the shape */
    rr_tyre_param_set(&p, "LMUY", 0.8);
    RR_CHECK_NEAR(peak_fy(&p, 4000.0), 0.8 * peak_fy(base, 4000.0), 0, 1e-8);
    p = *base;
    rr_tyre_param_set(&p, "LKY", 1.3);
    RR_CHECK_NEAR(rr_tyre_cornering_stiffness(&p, 4000.0),
                  1.3 * rr_tyre_cornering_stiffness(base, 4000.0), 0, 1e-9);
    p = *base;
    rr_tyre_param_set(&p, "LTR", 2.0);
    RR_CHECK_NEAR(fit(&p, 0.03, 0.0, 4000.0).mz, 2.0 * fit(base, 0.03, 0.0, 4000.0).mz, 0, 1e-9);
    p = *base;
    rr_tyre_param_set(&p, "LCY", 1.1);
    RR_CHECK(fabs(fit(&p, 0.2, 0.0, 4000.0).fy - fit(base, 0.2, 0.0, 4000.0).fy) > 1.0);
    RR_CHECK_NEAR(rr_tyre_cornering_stiffness(&p, 4000.0),
                  rr_tyre_cornering_stiffness(base, 4000.0), 0,
                  1e-9); /* By Cy Dy = Kya whatever Cy */
    /* LHY / LVY scale the shifts of an asymmetric tyre: zero them and Fy(0) vanishes */
    p = tyres[1];
    RR_CHECK(fabs(fit(&p, 0.0, 0.0, 3800.0).fy) > 1.0);
    rr_tyre_param_set(&p, "LHY", 0.0);
    rr_tyre_param_set(&p, "LVY", 0.0);
    RR_CHECK_NEAR(fit(&p, 0.0, 0.0, 3800.0).fy, 0.0, 1e-9, 0);
    /* LGAY = 0 removes camber from an MF 5.2 lateral force */
    p = tyres[1];
    rr_tyre_param_set(&p, "LGAY", 0.0);
    RR_CHECK_NEAR(fit(&p, 0.03, 0.05, 3800.0).fy, fit(&p, 0.03, 0.0, 3800.0).fy, 1e-9, 0);
    /* LKYC = 0 removes the MF 6.1 camber stiffness */
    p = tyres[0];
    rr_tyre_param_set(&p, "LKYC", 0.0);
    RR_CHECK_NEAR(fit(&p, 0.0, 0.05, 4000.0).fy, 0.0, 1e-9, 0);
}

/* A right wheel with a left-fitted tyre: (fy, mz)(a, g) = -(fy, mz)_fit(-a, -g). */
static void test_mirroring(void) {
    for (int k = 0; k < NTYRES; k++) {
        const rr_tyre_params *p = &tyres[k];
        RR_CHECK(p->side == +1);
        for (double a = -0.2; a <= 0.2001; a += 0.05) {
            for (double g = -0.04; g <= 0.0401; g += 0.04) {
                rr_tyre_force l, r, ref = fit(p, -a, -g, 3500.0), same = fit(p, a, g, 3500.0);
                rr_tyre_eval_mounted(p, +1, a, g, 3500.0, VX, &l);
                rr_tyre_eval_mounted(p, -1, a, g, 3500.0, VX, &r);
                RR_CHECK_NEAR(l.fy, same.fy, 0, 0);
                RR_CHECK_NEAR(l.mz, same.mz, 0, 0);
                RR_CHECK_NEAR(r.fy, -ref.fy, 0, 0);
                RR_CHECK_NEAR(r.mz, -ref.mz, 0, 0);
            }
        }
    }
    /* the asymmetric PAC2002 tyre: ply-steer/conicity force at zero slip flips with the side */
    const rr_tyre_params *p = &tyres[1];
    rr_tyre_force l, r;
    rr_tyre_eval_mounted(p, +1, 0.0, 0.0, 3800.0, VX, &l);
    rr_tyre_eval_mounted(p, -1, 0.0, 0.0, 3800.0, VX, &r);
    fprintf(stderr,
            "  mf_185_80R14 at alpha = gamma = 0: left fy %.3f mz %.4f, right fy %.3f mz %.4f\n",
            l.fy, l.mz, r.fy, r.mz);
    RR_CHECK(fabs(l.fy) > 1.0 && fabs(l.mz) > 1.0);
    RR_CHECK_NEAR(r.fy, -l.fy, 0, 1e-15);
    RR_CHECK_NEAR(r.mz, -l.mz, 0, 1e-15);
    /* and it is not odd in alpha, so mirroring is not a no-op */
    rr_tyre_eval_mounted(p, +1, 0.05, 0.0, 3800.0, VX, &l);
    rr_tyre_eval_mounted(p, -1, 0.05, 0.0, 3800.0, VX, &r);
    RR_CHECK(fabs(r.fy - l.fy) > 10.0);
    /* a right-fitted tyre mounted on the right is evaluated as is */
    rr_tyre_params rp = *p;
    rp.side = -1;
    rr_tyre_eval_mounted(&rp, -1, 0.05, 0.01, 3800.0, VX, &r);
    RR_CHECK_NEAR(r.fy, fit(p, 0.05, 0.01, 3800.0).fy, 0, 0);
}

/* Camber thrust: gamma > 0 (top toward -y) pushes toward -y. */
static void test_camber(void) {
    const rr_tyre_params *p = &tyres[0];
    double g = 0.05;
    rr_tyre_force f = fit(p, 0.0, g, 4000.0);
    /* linear range: Fy ~ Kyg0 sin(g) with Kyg0 = PKY6 Fz = -4000 N/rad */
    RR_CHECK_NEAR(f.fy, -4000.0 * sin(g), 0, 0.02);
    RR_CHECK(fit(p, 0.0, -g, 4000.0).fy > 0.0);
    /* roll camber gamma = Cg phi, phi > 0 (right side down): both wheels lean right and both
     * thrusts point to -y in vehicle axes */
    for (int k = 0; k < NTYRES; k++) {
        rr_tyre_force l, r, l0, r0;
        rr_tyre_eval_mounted(&tyres[k], +1, 0.0, 0.04, 4000.0, VX, &l);
        rr_tyre_eval_mounted(&tyres[k], -1, 0.0, 0.04, 4000.0, VX, &r);
        rr_tyre_eval_mounted(&tyres[k], +1, 0.0, 0.0, 4000.0, VX, &l0);
        rr_tyre_eval_mounted(&tyres[k], -1, 0.0, 0.0, 4000.0, VX, &r0);
        RR_CHECK_MSG(l.fy - l0.fy < 0.0 && r.fy - r0.fy < 0.0, "%s: camber thrust left %g right %g",
                     tyre_files[k], l.fy - l0.fy, r.fy - r0.fy);
    }
}

static void test_guards(void) {
    for (int k = 0; k < NTYRES; k++) {
        const rr_tyre_params *p = &tyres[k];
        rr_tyre_force f = fit(p, 0.1, 0.02, 0.0);
        RR_CHECK(f.fx == 0.0 && f.fy == 0.0 && f.mz == 0.0);
        f = fit(p, 0.1, 0.02, -100.0);
        RR_CHECK(f.fy == 0.0 && f.mz == 0.0);
        f = fit(p, 0.1, 0.02, NAN);
        RR_CHECK(f.fy == 0.0 && f.mz == 0.0);
        /* vx = 0: finite, same Fy, no trail */
        rr_tyre_slip s = {0.0, 0.1, 0.02, 4000.0, 0.0};
        rr_tyre_mf_eval(p, &s, &f);
        RR_CHECK(isfinite(f.fy) && isfinite(f.mz));
        RR_CHECK_NEAR(f.fy, fit(p, 0.1, 0.02, 4000.0).fy, 1e-9, 1e-12);
        /* tiny and huge loads, extreme slip */
        const double fzs[] = {1e-9, 1.0, 50000.0};
        const double as[] = {-1.5, -1e-12, 1e-12, 1.5};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 4; j++) {
                f = fit(p, as[j], 0.1, fzs[i]);
                RR_CHECK_MSG(isfinite(f.fy) && isfinite(f.mz), "%s fz %g alpha %g", tyre_files[k],
                             fzs[i], as[j]);
            }
    }
}

static void test_param_table(void) {
    rr_tyre_params p;
    rr_tyre_params_init(&p);
    RR_CHECK(p.LFZO == 1.0 && p.LMUY == 1.0 && p.PCY1 == 0.0 && p.side == 1);
    RR_CHECK(strcmp(rr_tyre_param_name(0), "FNOMIN") == 0);
    RR_CHECK(rr_tyre_param_name(-1) == NULL && rr_tyre_param_name(RR_TYRE_NPARAM) == NULL);
    for (int i = 0; i < RR_TYRE_NPARAM; i++) {
        const char *n = rr_tyre_param_name(i);
        double v = 0.0;
        RR_CHECK(n != NULL);
        RR_CHECK(rr_tyre_param_set(&p, n, 0.5 + i) == RR_OK);
        RR_CHECK(rr_tyre_param_get(&p, n, &v) == RR_OK && v == 0.5 + i);
        RR_CHECK(p.present[i] == 1);
    }
    RR_CHECK_NEAR(p.PKY4, 0.5 + RR_TP_PKY4, 0, 0);
    double v = 7.0;
    RR_CHECK(rr_tyre_param_set(&p, "NOT_A_KEY", 1.0) == RR_ENOTFOUND);
    RR_CHECK(rr_tyre_param_get(&p, "PCY", &v) == RR_ENOTFOUND && v == 7.0);
    RR_CHECK(rr_tyre_param_set(&p, "PCY1", NAN) == RR_EINVAL);
    RR_CHECK(rr_tyre_param_set(&p, "PCY1", INFINITY) == RR_EINVAL);
    RR_CHECK_NEAR(p.PCY1, 0.5 + RR_TP_PCY1, 0, 0);
}

/* |got - ref| in units of the spacing of doubles at ref (an ulp of the libm value) */
static double ulps(double got, double ref) {
    double ulp = nextafter(fabs(ref), INFINITY) - fabs(ref);
    if (ref == 0.0)
        return got == 0.0 ? 0.0 : INFINITY;
    return fabs(got - ref) / ulp;
}

static void test_fast_elementary(void) {
    double e_atan = 0.0, e_sin = 0.0, e_cos = 0.0, e_tan = 0.0, e_sc = 0.0;
    long n = 0;
    /* atan: dense linear sweep of [-20, 20] and a log sweep 1e-300 .. 1e18 (both signs) */
    for (long i = -2000000; i <= 2000000; i++) {
        double x = 1e-5 * (double)i + 1.2345e-7;
        e_atan = fmax(e_atan, ulps(rr_fast_atan(x), atan(x)));
        n++;
    }
    for (double x = 1e-300; x < 1e18; x *= 1.0007) {
        e_atan = fmax(e_atan, ulps(rr_fast_atan(x), atan(x)));
        e_atan = fmax(e_atan, ulps(rr_fast_atan(-x), atan(-x)));
        n += 2;
    }
    /* sin, cos, tan, sincos: dense on [-8, 8] (the Magic Formula's C atan(.) lies within
     * +-pi/2 C), then sparser out to 1e4 */
    for (long i = -1600000; i <= 1600000; i++) {
        double x = 5e-6 * (double)i + 3.21e-8;
        double sn, cs;
        rr_fast_sincos(x, &sn, &cs);
        e_sin = fmax(e_sin, ulps(rr_fast_sin(x), sin(x)));
        e_cos = fmax(e_cos, ulps(rr_fast_cos(x), cos(x)));
        e_tan = fmax(e_tan, ulps(rr_fast_tan(x), tan(x)));
        e_sc = fmax(e_sc, fmax(ulps(sn, sin(x)), ulps(cs, cos(x))));
        n++;
    }
    for (double x = 8.0; x < 1e4; x += 0.0137) {
        e_sin = fmax(e_sin, fmax(ulps(rr_fast_sin(x), sin(x)), ulps(rr_fast_sin(-x), sin(-x))));
        e_cos = fmax(e_cos, ulps(rr_fast_cos(x), cos(x)));
        e_tan = fmax(e_tan, ulps(rr_fast_tan(x), tan(x)));
        n++;
    }
    fprintf(stderr,
            "  %ld arguments, max error vs libm in ulp: atan %.2f, sin %.2f, cos %.2f, tan %.2f, "
            "sincos %.2f\n",
            n, e_atan, e_sin, e_cos, e_tan, e_sc);
    RR_CHECK(e_atan <= 2.0);
    RR_CHECK(e_sin <= 2.0 && e_cos <= 2.0 && e_sc <= 2.0);
    RR_CHECK(e_tan <= 4.0);
    /* odd symmetry is exact (the mirrored tyre relies on it), and special values */
    for (double x = 1e-3; x < 50.0; x *= 1.37) {
        RR_CHECK(rr_fast_atan(-x) == -rr_fast_atan(x));
        RR_CHECK(rr_fast_sin(-x) == -rr_fast_sin(x));
        RR_CHECK(rr_fast_tan(-x) == -rr_fast_tan(x));
        RR_CHECK(rr_fast_cos(-x) == rr_fast_cos(x));
    }
    RR_CHECK(rr_fast_atan(0.0) == 0.0 && signbit(rr_fast_atan(-0.0)));
    RR_CHECK(rr_fast_atan(INFINITY) == atan(INFINITY) && rr_fast_atan(-1e300) == atan(-1e300));
    RR_CHECK(isnan(rr_fast_atan(NAN)) && isnan(rr_fast_sin(NAN)) && isnan(rr_fast_cos(INFINITY)));
    RR_CHECK(rr_fast_sin(1e6) == sin(1e6) && rr_fast_tan(-3e5) == tan(-3e5));
    RR_CHECK(rr_fast_sin(0.0) == 0.0 && rr_fast_cos(0.0) == 1.0);
}

/* rr_fast_sincos4 and rr_fast_sincos3_1 (the 3-DOF model's sines: roll, steer, heading) give
 * rr_fast_sincos' bits lane by lane: small angles in the first lanes (and one past pi/4, the
 * scalar fallback), a heading of any size in the fourth, across every reduction (none, n = +-1,
 * reduce_pio2 near the pi/4 multiples, libm past 1e5), signed zeros and non-finite values. */
static void test_fast_sincos_lanes(void) {
    const double small[4] = {0.03, -0.2, 0.7853, 1e-9};
    long n = 0, same = 0;
    for (int k = 0; k < 4; k++) {
        for (long i = -200000; i <= 200000; i++) {
            double ys[3] = {1e-4 * (double)i + 1.7e-9,
                            0.25 * RR_PI * (double)(i / 1000) + 1e-16 * (double)(i % 1000 - 500),
                            3e-1 * (double)i};
            for (int j = 0; j < 3; j++) {
                const double y = ys[j], x0 = small[k], x1 = small[(k + 1) & 3] * 0.5,
                             x2 = k == 3 ? 0.9 : -small[k];
                double sn[4], cs[4], s4[4], c4[4], sr[4], cr[4];
                rr_fast_sincos3_1(x0, x1, x2, y, sn, cs);
                rr_fast_sincos4(x0, x1, x2, y, s4, c4);
                rr_fast_sincos(x0, &sr[0], &cr[0]);
                rr_fast_sincos(x1, &sr[1], &cr[1]);
                rr_fast_sincos(x2, &sr[2], &cr[2]);
                rr_fast_sincos(y, &sr[3], &cr[3]);
                same += !memcmp(sn, sr, sizeof sn) && !memcmp(cs, cr, sizeof cs) &&
                        !memcmp(s4, sr, sizeof s4) && !memcmp(c4, cr, sizeof c4);
                n++;
            }
        }
    }
    const double odd[] = {0.0, -0.0, 1e300, -2e5, INFINITY, -INFINITY, NAN};
    for (int j = 0; j < (int)(sizeof odd / sizeof odd[0]); j++) {
        double sn[4], cs[4], sr, cr;
        rr_fast_sincos3_1(0.1, 0.2, 0.3, odd[j], sn, cs);
        rr_fast_sincos(odd[j], &sr, &cr);
        same += (isnan(sr) ? isnan(sn[3]) && isnan(cs[3])
                           : !memcmp(&sn[3], &sr, sizeof sr) && !memcmp(&cs[3], &cr, sizeof cr));
        n++;
    }
    fprintf(stderr, "  %ld argument sets, %ld with rr_fast_sincos' bits in every lane\n", n, same);
    RR_CHECK(same == n);
}

/* The fast path (rr_tyre_prepare: exact identities, skipped zero terms, fast atan/sin/cos)
 * against the reference path (fast = 0: every term as written, libm), for every shipped tyre
 * and for variants that take the general branches (PKY4 != 2, PKY5 != 0, Ey, Et != 0). */
static void test_fast_vs_reference(void) {
    rr_tyre_params var[NTYRES + 2];
    for (int k = 0; k < NTYRES; k++)
        var[k] = tyres[k];
    var[NTYRES] = tyres[0];
    rr_tyre_param_set(&var[NTYRES], "PKY4", 1.9);
    rr_tyre_param_set(&var[NTYRES], "PKY5", 0.3);
    rr_tyre_param_set(&var[NTYRES], "PEY1", -0.4);
    rr_tyre_param_set(&var[NTYRES], "QEZ1", -1.2);
    rr_tyre_param_set(&var[NTYRES], "QEZ4", 0.3);
    rr_tyre_param_set(&var[NTYRES], "LMUV", 0.2);
    var[NTYRES + 1] = tyres[0];
    rr_tyre_param_set(&var[NTYRES + 1], "QEZ1", -0.5); /* Et != 0 without its atan factor */
    double max_rel = 0.0;
    long n = 0;
    for (int k = 0; k < NTYRES + 2; k++) {
        rr_tyre_prep fast, ref;
        rr_tyre_prepare(&var[k], &fast);
        ref = fast;
        ref.fast = 0;
        RR_CHECK(fast.fast == 1 && fast.ok == 1 && fast.p == &var[k]);
        for (double fz = 300.0; fz < 12000.0; fz *= 1.31)
            for (double a = -0.6; a <= 0.6; a += 0.0123)
                for (double g = -0.08; g <= 0.081; g += 0.04) {
                    rr_tyre_slip s = {0.0, a, g, fz, VX};
                    rr_tyre_force ff, fr, fe;
                    rr_tyre_mf_eval_prep(&fast, &s, &ff);
                    rr_tyre_mf_eval_prep(&ref, &s, &fr);
                    rr_tyre_mf_eval(&var[k], &s, &fe);
                    RR_CHECK(fe.fy == ff.fy && fe.mz == ff.mz); /* one code path */
                    RR_CHECK_NEAR(ff.fy, fr.fy, 1e-12 * fz, 1e-12);
                    RR_CHECK_NEAR(ff.mz, fr.mz, 1e-14 * fz, 1e-12);
                    if (fabs(fr.fy) > 1e-3 * fz)
                        max_rel = fmax(max_rel, fabs(ff.fy - fr.fy) / fabs(fr.fy));
                    if (fabs(fr.mz) > 1e-5 * fz)
                        max_rel = fmax(max_rel, fabs(ff.mz - fr.mz) / fabs(fr.mz));
                    n++;
                }
    }
    fprintf(stderr, "  fast vs reference path: %ld points, max rel diff %.3g\n", n, max_rel);
    RR_CHECK(n > 10000);
    /* a prepared set gives the same mounted forces as the unprepared call */
    rr_tyre_prep c;
    rr_tyre_prepare(&tyres[1], &c);
    rr_tyre_force a, b;
    rr_tyre_eval_mounted_prep(&c, -1, 0.05, 0.02, 3800.0, VX, &a);
    rr_tyre_eval_mounted(&tyres[1], -1, 0.05, 0.02, 3800.0, VX, &b);
    RR_CHECK(a.fy == b.fy && a.mz == b.mz && a.fx == 0.0);
    /* an axle pair is two mounted calls, bit for bit (left- and right-fitted, one wheel off) */
    for (int k = 0; k < NTYRES; k++) {
        rr_tyre_params pk = tyres[k];
        for (int fs = 0; fs < 2; fs++) {
            pk.side = fs ? -1 : +1;
            rr_tyre_prepare(&pk, &c);
            const double fzs[3][2] = {{3800.0, 4400.0}, {0.0, 5000.0}, {2500.0, -1.0}};
            for (int j = 0; j < 3; j++)
                for (double al = -0.3; al <= 0.3; al += 0.07) {
                    rr_tyre_force pair[2], lft, rgt;
                    rr_tyre_eval_axle_prep(&c, al, 0.8 * al, fzs[j], VX, pair);
                    rr_tyre_eval_mounted_prep(&c, +1, al, 0.8 * al, fzs[j][0], VX, &lft);
                    rr_tyre_eval_mounted_prep(&c, -1, al, 0.8 * al, fzs[j][1], VX, &rgt);
                    RR_CHECK(pair[0].fy == lft.fy && pair[0].mz == lft.mz);
                    RR_CHECK(pair[1].fy == rgt.fy && pair[1].mz == rgt.mz);
                }
        }
    }
    /* no nominal load: zero forces, as unprepared */
    rr_tyre_params z = tyres[0];
    z.FNOMIN = 0.0;
    rr_tyre_prepare(&z, &c);
    rr_tyre_slip s = {0.0, 0.1, 0.0, 4000.0, VX};
    rr_tyre_mf_eval_prep(&c, &s, &a);
    RR_CHECK(c.ok == 0 && a.fy == 0.0 && a.mz == 0.0);
}

/* The lean axle path (rr_tyre_prep.lean: zero groups left out, trail shared by the axle) against
 * the general fast path (lean cleared): the same bits, signed zeros included, for the sparse
 * PacejkaBook file and for variants that stay lean with the kept terms nonzero (PKY6-7, PDY2,
 * QDZ6-11, pressure, scaling), both fits, alpha and gamma 0, one wheel off. */
static void test_lean_axle(void) {
    rr_tyre_params var[3];
    var[0] = tyres[0];
    var[1] = tyres[0];
    rr_tyre_param_set(&var[1], "PKY7", 0.4);
    rr_tyre_param_set(&var[1], "PDY2", -0.12);
    rr_tyre_param_set(&var[1], "QDZ6", 0.002);
    rr_tyre_param_set(&var[1], "QDZ7", -0.001);
    rr_tyre_param_set(&var[1], "QDZ9", 0.01);
    rr_tyre_param_set(&var[1], "QDZ10", 0.3);
    rr_tyre_param_set(&var[1], "QDZ11", -0.2);
    rr_tyre_param_set(&var[1], "QBZ9", 0.0);
    rr_tyre_param_set(&var[1], "LMUY", 0.9);
    rr_tyre_param_set(&var[1], "LKY", 1.1);
    var[2] = var[1];
    rr_tyre_param_set(&var[2], "INFLPRES", 250000.0); /* dpi != 0: PPY*, PPZ* terms */
    rr_tyre_param_set(&var[2], "PPY1", -0.6);
    rr_tyre_param_set(&var[2], "PPY2", -0.07);
    rr_tyre_param_set(&var[2], "PPY3", -0.17);
    rr_tyre_param_set(&var[2], "PPY4", -0.28);
    rr_tyre_param_set(&var[2], "PPY5", 0.1);
    rr_tyre_param_set(&var[2], "PPZ1", -0.3);
    rr_tyre_param_set(&var[2], "PPZ2", 0.2);
    long n = 0, same = 0;
    for (int k = 0; k < 3; k++)
        for (int fs = 0; fs < 2; fs++) {
            var[k].side = fs ? -1 : +1;
            rr_tyre_prep lean, gen;
            rr_tyre_prepare(&var[k], &lean);
            gen = lean;
            gen.lean = 0;
            RR_CHECK(lean.lean == 1);
            const double fzs[4][2] = {
                {3800.0, 4400.0}, {0.0, 5000.0}, {2500.0, -1.0}, {150.0, 11e3}};
            for (int j = 0; j < 4; j++)
                for (double al = -0.5; al <= 0.5; al += 0.0371)
                    for (int gi = -2; gi <= 2; gi++) {
                        const double a = fabs(al) < 0.01 ? 0.0 : al, g = 0.03 * gi;
                        rr_tyre_force fl[2], fg[2];
                        rr_tyre_eval_axle_prep(&lean, a, g, fzs[j], VX, fl);
                        rr_tyre_eval_axle_prep(&gen, a, g, fzs[j], VX, fg);
                        same += memcmp(fl, fg, sizeof fl) == 0;
                        n++;
                    }
        }
    /* signed zeros and underflowing slips (a zero Dr or Fy keeps its sign, as in eval61) */
    const double tiny[] = {0.0, -0.0, 1e-300, -1e-300, 1e-17, -1e-17};
    for (int k = 0; k < 3; k++)
        for (int fs = 0; fs < 2; fs++) {
            var[k].side = fs ? -1 : +1;
            rr_tyre_prep lean, gen;
            rr_tyre_prepare(&var[k], &lean);
            gen = lean;
            gen.lean = 0;
            const double fz2[2] = {3100.0, 4700.0};
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 6; j++) {
                    rr_tyre_force fl[2], fg[2];
                    rr_tyre_eval_axle_prep(&lean, tiny[i], tiny[j], fz2, VX, fl);
                    rr_tyre_eval_axle_prep(&gen, tiny[i], tiny[j], fz2, VX, fg);
                    same += memcmp(fl, fg, sizeof fl) == 0;
                    n++;
                }
        }
    fprintf(stderr, "  lean vs general axle path: %ld of %ld bit-identical\n", same, n);
    RR_CHECK(n > 1000 && same == n);
    /* a nonzero coefficient of a skipped group turns the lean path off */
    const char *keys[] = {"PHY1", "PVY3", "QHZ2", "QBZ4", "QEZ1", "QDZ3", "PKY3", "PDY3", "LMUV"};
    for (int i = 0; i < (int)(sizeof keys / sizeof keys[0]); i++) {
        rr_tyre_params q = tyres[0];
        rr_tyre_param_set(&q, keys[i], 0.01);
        rr_tyre_prep c;
        rr_tyre_prepare(&q, &c);
        RR_CHECK_MSG(c.lean == 0, "%s", keys[i]);
    }
    for (int k = 1; k < NTYRES; k++) { /* the fitted real tyres use every group */
        rr_tyre_prep c;
        rr_tyre_prepare(&tyres[k], &c);
        RR_CHECK(c.lean == 0);
    }
}

/* Both axles at once (rr_tyre_eval_axles_prep: the four wheels side by side for two lean sets)
 * against two axle calls: the same bits, for lean and general sets, different front and rear
 * tyres and fits, wheels off, signed zeros, and slips beyond the vector code's fast ranges (the
 * scalar fallback). */
static void test_axles(void) {
    rr_tyre_params var[3];
    var[0] = tyres[0];
    var[1] = tyres[0];
    rr_tyre_param_set(&var[1], "PKY7", 0.4);
    rr_tyre_param_set(&var[1], "QDZ6", 0.002);
    rr_tyre_param_set(&var[1], "QDZ10", 0.3);
    rr_tyre_param_set(&var[1], "LMUY", 0.9);
    var[1].side = -1;
    var[2] = tyres[1 % NTYRES]; /* a fitted tyre: not lean */
    const double slips[] = {0.0, -0.0, 1e-300, 0.013, -0.07, 0.21, -0.5, 0.9, 1.3, -2.0};
    const double fzs[5][2] = {
        {3800.0, 4400.0}, {0.0, 5000.0}, {2500.0, -1.0}, {0.0, 0.0}, {150.0, 11e3}};
    long n = 0, same = 0, lean = 0, n_lanes = 0, n_wide = 0, same_lanes = 0;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            rr_tyre_prep cf, cr;
            rr_tyre_prepare(&var[a], &cf);
            rr_tyre_prepare(&var[b], &cr);
            rr_tyre_axles_prep ap;
            rr_tyre_prepare_axles(&cf, &cr, &ap);
            RR_CHECK(ap.lean == (cf.lean && cr.lean));
            lean += ap.lean;
            const int ns = (int)(sizeof slips / sizeof slips[0]);
            for (int i = 0; i < ns; i++)
                for (int j = 0; j < ns; j++)
                    for (int l = 0; l < 5; l++) {
                        const double al[2] = {slips[i], -0.6 * slips[j]};
                        const double ga[2] = {0.1 * slips[j], 0.1 * slips[j]};
                        double fz[4] = {fzs[l][0], fzs[l][1], fzs[(l + 2) % 5][1],
                                        fzs[(l + 2) % 5][0]};
                        rr_tyre_force f4[4], f2[4];
                        rr_tyre_eval_axles_prep(&ap, al, ga, fz, VX, f4);
                        rr_tyre_eval_axle_prep(&cf, al[0], ga[0], fz, VX, f2);
                        rr_tyre_eval_axle_prep(&cr, al[1], ga[1], fz + 2, VX, f2 + 2);
                        same += memcmp(f4, f2, sizeof f4) == 0;
                        n++;
                        /* the four-lane path itself (fy, mz out), where it applies: slips of
                         * 45-135 deg (tan with n = +-1) included */
                        double fy4[4], mz4[4];
                        if (rr_tyre_eval_axles_fy_mz(&ap, al, ga, fz, VX, fy4, mz4)) {
                            int eq = 1;
                            for (int k = 0; k < 4; k++)
                                eq &= memcmp(&fy4[k], &f2[k].fy, sizeof fy4[k]) == 0 &&
                                      memcmp(&mz4[k], &f2[k].mz, sizeof mz4[k]) == 0;
                            n_lanes++;
                            n_wide += fabs(al[0]) > 0.7854 || fabs(al[1]) > 0.7854;
                            same_lanes += eq;
                        }
                    }
        }
    fprintf(stderr,
            "  four wheels vs two axle calls: %ld of %ld bit-identical (%ld lean pairs); the "
            "four-lane path %ld of %ld (%ld with a slip beyond 45 deg)\n",
            same, n, lean, same_lanes, n_lanes, n_wide);
    RR_CHECK(lean == 4 && n > 1000 && same == n);
    RR_CHECK(n_lanes > 500 && n_wide > 200 && same_lanes == n_lanes);
}

/* rr_tyre_eval_axles_dfz: the forces are rr_tyre_eval_axles_prep's bits, and the chain-rule
 * derivatives dFy/dFz, dMz/dFz agree with central differences of the forces (step 0.05 N,
 * whose truncation and rounding errors are far below the tolerance). Lean sets (the two used by
 * test_axles, including the dr_mode = 1 one) over slips, cambers and loads. */
static void test_axles_dfz(void) {
    rr_tyre_params var[2];
    var[0] = tyres[0];
    var[1] = tyres[0];
    rr_tyre_param_set(&var[1], "PKY7", 0.4);
    rr_tyre_param_set(&var[1], "QDZ6", 0.002);
    rr_tyre_param_set(&var[1], "QDZ10", 0.3);
    rr_tyre_param_set(&var[1], "LMUY", 0.9);
    var[1].side = -1;
    const double slips[] = {0.0, 0.013, -0.07, 0.21, -0.5, 1.1, -2.2}; /* to 126 deg */
    const double loads[] = {600.0, 2500.0, 4000.0, 7000.0};
    long n = 0, same = 0;
    double worst = 0.0;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            rr_tyre_prep cf, cr;
            rr_tyre_prepare(&var[a], &cf);
            rr_tyre_prepare(&var[b], &cr);
            rr_tyre_axles_prep ap;
            rr_tyre_prepare_axles(&cf, &cr, &ap);
            for (int i = 0; i < 7; i++)
                for (int j = 0; j < 7; j++)
                    for (int l = 0; l < 4; l++) {
                        const double al[2] = {slips[i], -0.6 * slips[j]};
                        const double ga[2] = {0.1 * slips[j], -0.2 * slips[i]};
                        const double fz[4] = {loads[l], loads[(l + 1) % 4], loads[(l + 2) % 4],
                                              loads[(l + 3) % 4]};
                        rr_tyre_force f[4], g[4], fp[4], fm[4];
                        double dfy[4], dmz[4];
                        if (!rr_tyre_eval_axles_dfz(&ap, al, ga, fz, VX, f, dfy, dmz))
                            continue;
                        rr_tyre_eval_axles_prep(&ap, al, ga, fz, VX, g);
                        same += memcmp(f, g, sizeof f) == 0;
                        const double h = 0.05;
                        double zp[4], zm[4];
                        for (int k = 0; k < 4; k++) {
                            zp[k] = fz[k] + h;
                            zm[k] = fz[k] - h;
                        }
                        rr_tyre_eval_axles_prep(&ap, al, ga, zp, VX, fp);
                        rr_tyre_eval_axles_prep(&ap, al, ga, zm, VX, fm);
                        for (int k = 0; k < 4; k++) {
                            double ny = (fp[k].fy - fm[k].fy) / (2 * h);
                            double nm = (fp[k].mz - fm[k].mz) / (2 * h);
                            worst = fmax(worst, fabs(dfy[k] - ny) / (fabs(ny) + 1e-3));
                            worst = fmax(worst, fabs(dmz[k] - nm) / (fabs(nm) + 1e-5));
                        }
                        n++;
                    }
        }
    fprintf(stderr,
            "  dF/dFz: %ld cases, forces bit-identical in %ld, largest relative gap to central "
            "differences %.2e\n",
            n, same, worst);
    RR_CHECK(n > 700 && same == n);
    RR_CHECK(worst < 1e-6);
}

int main(void) {
    RR_RUN(load_all);
    RR_RUN(test_reference_csv);
    RR_RUN(test_symmetry_and_signs);
    RR_RUN(test_peak_and_stiffness);
    RR_RUN(test_lfzo);
    RR_RUN(test_scaling_factors);
    RR_RUN(test_mirroring);
    RR_RUN(test_camber);
    RR_RUN(test_guards);
    RR_RUN(test_param_table);
    RR_RUN(test_fast_elementary);
    RR_RUN(test_fast_sincos_lanes);
    RR_RUN(test_fast_vs_reference);
    RR_RUN(test_lean_axle);
    RR_RUN(test_axles);
    RR_RUN(test_axles_dfz);
    return RR_TEST_RESULT();
}
