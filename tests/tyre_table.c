/* tyre_table.c - prints, for each shipped tyre, the peak |Fy| and peak |Mz| over alpha at
 * Fz = 4000 N (gamma = 0, 75 km/h), the cornering stiffness at 4000 N and the cost of one
 * evaluation; checks that the numbers are physical (finite, 0.5 < mu < 1.5, ISO-W signs).
 * Run: build/tests/tyre_table (from the source root, or with RR_SOURCE_DIR set). */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "rollreplay/rr_scene.h"
#include "rr_test.h"

static const char *const files[] = {"PacejkaBook_Defaults.tir",
                                    "ExternData_sample_MF61_205_60R15.tir", "mf_185_80R14.tir",
                                    "Sedan_Pac02Tire.tir"};

int main(void) {
    const double fz = 4000.0, vx = 75.0 / 3.6;
    printf("| tyre | MF | peak |Fy| [N] (alpha) | mu = peak/Fz | Kya(4000 N) [N/rad] | peak |Mz| "
           "[N m] (alpha) |\n");
    printf("|---|---|---|---|---|---|\n");
    for (int k = 0; k < 4; k++) {
        char rel[256], msg[1024];
        rr_tyre_params p;
        rr_diag d;
        snprintf(rel, sizeof rel, "tests/data/tyres/%s", files[k]);
        int st = rr_tir_load(rr_test_src(rel), &p, &d);
        rr_diag_format(&d, msg, sizeof msg);
        RR_CHECK_MSG(st == RR_OK, "%s", msg);
        if (st)
            continue;
        double fy_pk = 0.0, a_fy = 0.0, mz_pk = 0.0, a_mz = 0.0;
        for (int i = 0; i <= 40000; i++) { /* alpha 0..0.4 rad, step 1e-5 */
            double a = i * 1e-5;
            rr_tyre_slip s = {0.0, a, 0.0, fz, vx};
            rr_tyre_force f;
            rr_tyre_mf_eval(&p, &s, &f);
            if (fabs(f.fy) > fy_pk) {
                fy_pk = fabs(f.fy);
                a_fy = a;
            }
            if (fabs(f.mz) > mz_pk) {
                mz_pk = fabs(f.mz);
                a_mz = a;
            }
        }
        double k_ya = rr_tyre_cornering_stiffness(&p, fz);
        printf("| %s | %d | %.1f (%.2f deg) | %.3f | %.0f | %.1f (%.2f deg) |\n", files[k],
               p.mf_version, fy_pk, a_fy / RR_DEG, fy_pk / fz, k_ya, mz_pk, a_mz / RR_DEG);
        RR_CHECK(fy_pk / fz > 0.5 && fy_pk / fz < 1.5);
        RR_CHECK(k_ya < 0.0 && isfinite(k_ya));
        RR_CHECK(mz_pk > 10.0 && mz_pk < 500.0 && a_mz < a_fy);
    }

    /* cost of one evaluation (both sides, camber on), as the vehicle model calls it */
    rr_tyre_params p;
    if (rr_tir_load(rr_test_src("tests/data/tyres/PacejkaBook_Defaults.tir"), &p, NULL) == RR_OK) {
        const int n = 400000;
        double sum = 0.0;
        clock_t c0 = clock();
        for (int i = 0; i < n; i++) {
            rr_tyre_force f;
            double a = 1e-6 * (i % 200000) - 0.1;
            rr_tyre_eval_mounted(&p, (i & 1) ? 1 : -1, a, 0.01, 3000.0 + (i % 97), vx, &f);
            sum += f.fy + f.mz;
        }
        double us = 1e6 * (double)(clock() - c0) / CLOCKS_PER_SEC / n;
        printf("\nrr_tyre_eval_mounted (MF 6.1, gamma != 0): %.3f us per call (checksum %.6g)\n",
               us, sum);
        RR_CHECK(isfinite(sum));
    }
    return RR_TEST_RESULT();
}
