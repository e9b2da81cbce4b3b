/* bench_sim.c - simulator speed: the paper's sine run (0.46 Hz, 11 cycles, 25 s, 270 deg,
 * 75 km/h), 9-DOF with Magic Formula tyres (PacejkaBook_Defaults.tir), RK4 at 1 ms, one core.
 * Prints simulated seconds per wall second (best of N runs), the cost per derivative, and a
 * fingerprint of the trajectory (FNV-1a over every recorded channel's bits): a speed change that
 * leaves the results alone leaves the fingerprint alone (for one libm: the body slip angle
 * output comes from it; the hand-wheel sine is rr_fast_sin, libm-independent).
 * usage: bench_sim [runs] [tyre.tir] [free|frozen|3dof|models]   (run from the source root or
 * set RR_SOURCE_DIR). The model variant (default free: the 9-DOF with moving unsprung masses) is
 * the one the speed is measured on; frozen and 3dof solve their tyre loads (sim_loads_v4.h,
 * rr_solve_loads) and print the same lines, to compare the cost per step, and two on the solves:
 * tyre evaluations, and how many solves took the linear path and new slopes. models runs the
 * three in turn, runs rounds in one process, and prints each one's best time per step with its
 * ratio to the free model's. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"

/* FNV-1a 64 over the bits of every recorded channel of the model, rows in order. The labels
 * added for the rollover states (phase, state, tilt: docs/rollover.md) are left out, so the
 * fingerprint stays the one of the model's physics channels. */
static uint64_t traj_fingerprint(const rr_traj *tr) {
    uint64_t h = 1469598103934665603ull;
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (!tr->present[c] || c == RR_CH_phase || c == RR_CH_state || c == RR_CH_tilt)
            continue;
        const unsigned char *b = (const unsigned char *)tr->col[c];
        for (size_t i = 0; i < sizeof(double) * (size_t)tr->nrows; i++) {
            h ^= b[i];
            h *= 1099511628211ull;
        }
    }
    return h;
}

static double thread_cpu_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The bench's model: the default vehicle on tyre (both axles), in variant v (free, frozen, 3dof).
 */
static int make_model(rr_model *m, const char *tyre, const char *v) {
    memset(m, 0, sizeof *m);
    rr_vehicle_default(&m->veh);
    rr_diag d;
    if (rr_tir_load(tyre, &m->veh.tyre[0], &d) != RR_OK) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_sim: %s\n", buf);
        return 2;
    }
    m->veh.tyre[1] = m->veh.tyre[0];
    m->veh.tyre_radius = m->veh.tyre[0].UNLOADED_RADIUS;
    rr_model_opts_default(&m->opts);
    m->opts.frozen_unsprung = !strcmp(v, "frozen");
    if (!strcmp(v, "3dof"))
        m->opts.kind = RR_MODEL_3DOF;
    m->u0 = 75.0 / 3.6;
    return 0;
}

/* One run of the paper's sine: wall and thread CPU seconds, 0 or 2. */
static int one_run(const rr_model *m, rr_traj *tr, rr_run_result *res, double *el, double *cpu) {
    rr_sim_opts o;
    rr_sim_opts_default(&o);
    o.duration = 25.0;
    o.dt = 1e-3;
    o.output_dt = 0.01;
    rr_maneuver man;
    rr_maneuver_default(&man, RR_MAN_SINE);
    man.frequency_hz = 0.46;
    man.cycles = 11;
    tr->nrows = 0;
    double c0 = thread_cpu_s(), t0 = rr_clock_s();
    rr_diag rd;
    int st = rr_simulate(m, &man, &o, tr, res, NULL, NULL, &rd);
    *el = rr_clock_s() - t0;
    *cpu = thread_cpu_s() - c0;
    if (st != RR_OK) {
        fprintf(stderr, "bench_sim: run failed: %s\n", rd.msg);
        return 2;
    }
    return 0;
}

static int cmp_double(const void *a, const void *b) {
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* "models": the three variants in turn, runs rounds, each one's best thread CPU time per step
 * and the ratios to the free model's, all from this one process: the ratio of the bests, and the
 * median of the rounds' own ratios (each round's three runs lie close in time, so the load a
 * shared machine moves between them cancels in its ratio). */
static int bench_models(int runs, const char *tyre) {
    static const char *const vs[3] = {"free", "frozen", "3dof"};
    rr_model m[3];
    for (int k = 0; k < 3; k++)
        if (make_model(&m[k], tyre, vs[k]))
            return 2;
    rr_traj tr;
    if (rr_traj_init(&tr, 2600) != RR_OK)
        return 2;
    rr_run_result *res = calloc(1, sizeof *res);
    double *ratio = calloc(2 * (size_t)runs, sizeof *ratio); /* frozen, 3dof per round */
    double best[3] = {INFINITY, INFINITY, INFINITY};
    long steps[3] = {0, 0, 0};
    uint64_t fp[3] = {0, 0, 0};
    int rc = res && ratio ? 0 : 2;
    for (int r = 0; r < runs && !rc; r++) {
        double t[3];
        for (int k = 0; k < 3 && !rc; k++) {
            double el;
            rc = one_run(&m[k], &tr, res, &el, &t[k]);
            t[k] /= (double)res->n_steps;
            best[k] = fmin(best[k], t[k]);
            steps[k] = res->n_steps;
            fp[k] = traj_fingerprint(&tr);
        }
        ratio[r] = t[1] / t[0];
        ratio[runs + r] = t[2] / t[0];
    }
    if (!rc) {
        qsort(ratio, (size_t)runs, sizeof *ratio, cmp_double);
        qsort(ratio + runs, (size_t)runs, sizeof *ratio, cmp_double);
        printf("bench_sim models: free, frozen and 3-DOF in turn, %d rounds, MF (%s), RK4 1 ms, "
               "the 25 s sine\n",
               runs, strrchr(tyre, '/') ? strrchr(tyre, '/') + 1 : tyre);
        for (int k = 0; k < 3; k++) {
            printf("  %-6s %5.0f ns per step on the thread's CPU time (best), %.0fx real time",
                   vs[k], 1e9 * best[k], 25.0 / (best[k] * (double)steps[k]));
            if (k > 0) {
                const double *rk = ratio + (k - 1) * runs;
                printf("; %.2fx the free model's (bests), %.2fx (median of the rounds)",
                       best[k] / best[0],
                       runs % 2 ? rk[runs / 2] : 0.5 * (rk[runs / 2 - 1] + rk[runs / 2]));
            }
            printf("; fingerprint %016llx\n", (unsigned long long)fp[k]);
        }
    }
    free(ratio);
    free(res);
    rr_traj_free(&tr);
    return rc;
}

int main(int argc, char **argv) {
    int runs = argc > 1 ? atoi(argv[1]) : 10;
    char path[1024];
    const char *root = getenv("RR_SOURCE_DIR");
#ifdef RR_SOURCE_DIR_DEFAULT
    if (!root)
        root = RR_SOURCE_DIR_DEFAULT;
#endif
    snprintf(path, sizeof path, "%s/assets/tyres/PacejkaBook_Defaults.tir", root ? root : ".");
    const char *tyre = argc > 2 && strcmp(argv[2], "-") ? argv[2] : path;
    const char *variant = argc > 3 ? argv[3] : "free";
    if (runs < 1) {
        fprintf(stderr, "bench_sim: runs: expected a count >= 1, got '%s'\n", argv[1]);
        return 2;
    }
    if (!strcmp(variant, "models"))
        return bench_models(runs, tyre);
    if (strcmp(variant, "free") && strcmp(variant, "frozen") && strcmp(variant, "3dof")) {
        fprintf(stderr,
                "bench_sim: model variant: expected free, frozen, 3dof or models, got '%s'\n",
                variant);
        return 2;
    }
    rr_model m;
    if (make_model(&m, tyre, variant))
        return 2;
    rr_traj tr;
    if (rr_traj_init(&tr, 2600) != RR_OK)
        return 2;
    rr_run_result *res = calloc(1, sizeof *res);
    if (!res)
        return 2;
    double best = INFINITY, total = 0, best_cpu = INFINITY;
    for (int k = 0; k < runs; k++) {
        double el, cpu;
        if (one_run(&m, &tr, res, &el, &cpu))
            return 2;
        best = fmin(best, el);
        best_cpu = fmin(best_cpu, cpu);
        total += el;
    }
    printf("bench_sim: %s + MF (%s), RK4 dt = 1 ms, sine 0.46 Hz x 11, 25 s simulated\n",
           !strcmp(variant, "free")     ? "9-DOF"
           : !strcmp(variant, "frozen") ? "9-DOF frozen"
                                        : "3-DOF",
           strrchr(tyre, '/') ? strrchr(tyre, '/') + 1 : tyre);
    printf("  runs %d, best %.2f ms, mean %.2f ms per run\n", runs, 1e3 * best, 1e3 * total / runs);
    printf("  %.0fx real time (best), %.0fx (mean)\n", 25.0 / best, 25.0 * runs / total);
    /* on a shared machine the wall clock counts other processes' turns: CPU time does not */
    printf("  %.0fx real time on the thread's CPU time (best %.2f ms)\n", 25.0 / best_cpu,
           1e3 * best_cpu);
    printf("  %ld steps, %ld derivative evaluations, %.0f ns per evaluation\n", res->n_steps,
           res->n_derivs, 1e9 * best / (double)res->n_derivs);
    printf("  %.0f ns per step on the thread's CPU time\n", 1e9 * best_cpu / (double)res->n_steps);
    if (res->n_load_solves > 0) /* frozen, 3dof: the load solves (rr_solve_loads) */
        printf("  %ld load solves, %ld tyre evaluations (%ld beyond one per solve); %ld accepted "
               "after one Newton step without evaluating its end\n",
               res->n_load_solves, res->n_load_evals, res->n_load_evals - res->n_load_solves,
               res->n_load_linear);
    if (res->n_load_solves > 0)
        printf("  %ld of the evaluations with dFy/dFz (new slopes), the rest on earlier slopes\n",
               res->n_load_slopes);
    printf("  trajectory fingerprint %016llx (%d rows)\n",
           (unsigned long long)traj_fingerprint(&tr), tr.nrows);
    free(res);
    rr_traj_free(&tr);
    return 0;
}
