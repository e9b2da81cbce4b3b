/* cmd_simulate.c - "rollreplay simulate SCENE": load, run, write trajectory.csv + summary.json. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"

#define MAX_SETS 64

static void usage(FILE *f) {
    fprintf(f,
            "usage: rollreplay simulate SCENE [-o DIR] [--set key=value ...] [--force] [--quiet]\n"
            "\n"
            "Runs the scene's model and maneuver and writes DIR/trajectory.csv and\n"
            "DIR/summary.json (default DIR: out/<scene name>/).\n"
            "  -o DIR           output directory\n"
            "  --set key=value  override a scene key, e.g. vehicle.ks_scale=1.4,\n"
            "                   maneuver.frequency_hz=0.46, model.type=3dof (repeatable)\n"
            "  --force          overwrite an existing trajectory in DIR\n"
            "  --quiet          no progress or summary lines\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_SAMPLES | RR_CLI_BUDGET_MEMORY);
}

void rr_cli_default_outdir(const rr_scene *sc, char *buf, size_t n) {
    snprintf(buf, n, "out/%s", sc->name);
}

static void on_progress(void *user, double t, double duration) {
    rr_cli_progress_update((rr_cli_progress *)user, t);
    (void)duration;
}

static int file_exists(const char *path) {
    struct stat st;
    return stat(path, &st) == 0;
}

int rr_cli_simulate_scene(const rr_scene *sc, const char *outdir, int force,
                          const rr_budget *budget, rr_traj *traj, int quiet) {
    char traj_path[1024], summary_path[1024];
    rr_diag d;
    rr_diag_clear(&d);
    rr_traj_init_empty(traj);
    /* the budgets, before anything is created or allocated */
    long long samples = 0;
    double bytes = rr_sim_memory_estimate(&sc->sim, &samples);
    char how[160];
    snprintf(how, sizeof how, "%lld samples of %d channels", samples, (int)RR_TRAJ_NCH);
    if (rr_budget_check_samples(budget, samples, sc->path, &d) ||
        rr_budget_check_memory(budget, bytes, sc->path, how, &d)) {
        rr_cli_error(NULL, RR_ERANGE, &d);
        return 2;
    }
    snprintf(traj_path, sizeof traj_path, "%s/trajectory.csv", outdir);
    snprintf(summary_path, sizeof summary_path, "%s/summary.json", outdir);
    if (!force && (file_exists(traj_path) || file_exists(summary_path))) {
        fprintf(stderr,
                "rollreplay: %s: a run already exists there (trajectory.csv / summary.json); "
                "use --force to overwrite it or -o to choose another directory\n",
                outdir);
        return 2;
    }
    int st = rr_mkdirs(outdir, &d);
    if (st) {
        rr_cli_error("cannot create the output directory", st, &d);
        return 2;
    }
    rr_traj_init_empty(traj);
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        if (rr_traj_add_channel(traj, c) != RR_OK) {
            rr_cli_error("simulate", RR_ENOMEM, NULL);
            return 2;
        }
    if (rr_scene_traj_meta(sc, traj) != RR_OK) {
        rr_cli_error("simulate", RR_ERANGE, NULL);
        return 2;
    }

    rr_run_result *res = calloc(1, sizeof *res);
    if (!res) {
        rr_cli_error("simulate", RR_ENOMEM, NULL);
        return 2;
    }
    rr_cli_progress prog;
    if (!quiet)
        rr_cli_progress_start(&prog, "simulate", "sim-s", sc->sim.duration);
    double t0 = rr_clock_s();
    rr_diag rd; /* why the run stopped early */
    st = rr_simulate(&sc->model, &sc->maneuver, &sc->sim, traj, res, quiet ? NULL : on_progress,
                     &prog, &rd);
    double wall = rr_clock_s() - t0;
    if (!quiet)
        rr_cli_progress_finish(&prog, res->t_end);
    if (st != RR_OK && st != RR_ENONFINITE) {
        rr_cli_error(sc->path, st, &rd);
        free(res);
        return 2;
    }
    int wst = rr_traj_write(traj_path, traj, &d);
    if (wst) {
        rr_cli_error("cannot write the trajectory", wst, &d);
        free(res);
        return 2;
    }
    wst = rr_summary_write(summary_path, sc, res, &d);
    if (wst) {
        rr_cli_error("cannot write the summary", wst, &d);
        free(res);
        return 2;
    }
    if (st == RR_ENONFINITE) {
        fprintf(stderr, "rollreplay: %s: the run stopped: %s (partial trajectory written to %s)\n",
                sc->path, rd.msg, traj_path);
        free(res);
        return 2;
    }
    if (!quiet) {
        const rr_metrics *mt = &res->metrics;
        printf("%s: %s, %s, %.2f s simulated in %.3f s wall (%.0fx real time)\n", sc->name,
               sc->model.opts.kind == RR_MODEL_3DOF ? "3-DOF" : "9-DOF",
               rr_maneuver_kind_name(sc->maneuver.kind), res->t_end, wall,
               wall > 0 ? res->t_end / wall : 0.0);
        printf("  RCF: static %.3f, min %.3f at t = %.3f s\n", mt->rcf_static, mt->min_rcf,
               mt->t_min_rcf);
        printf("  max |roll| %.2f deg, max |ay| %.2f m/s^2, max |beta| %.2f deg\n",
               mt->max_abs_phi / RR_DEG, mt->max_abs_ay, mt->max_abs_beta / RR_DEG);
        /* the ladder of states, each with its first time, then the worst and the state at the end
         */
        for (int k = RR_RS_MARGINAL; k < RR_RS_COUNT; k++)
            if (!isnan(mt->t_state[k]))
                printf("  %-15s first at t = %.3f s  (%s)\n", rr_roll_state_name(k), mt->t_state[k],
                       rr_roll_state_words(k));
        printf("  worst state: %s; at the end: %s\n", rr_roll_state_name(mt->worst_state),
               rr_roll_state_name(mt->state));
        if (!isnan(mt->t_rolled_over)) {
            if (sc->model.opts.after_rollover == RR_AFTER_TIP)
                printf("  ROLLED OVER at t = %.3f s (roll %.1f deg at the tip-over): the 9-DOF "
                       "model ends there; roll-plane continuation to t = %.3f s%s\n",
                       mt->t_rolled_over, mt->phi_tip / RR_DEG, res->t_end,
                       isnan(res->t_rest) ? "" : ", on its side");
            else
                printf("  ROLLED OVER at t = %.3f s (roll %.1f deg at the tip-over): the 9-DOF "
                       "model ends there, the run stops (model.after_rollover: stop)\n",
                       mt->t_rolled_over, mt->phi_tip / RR_DEG);
        }
        if (!isnan(mt->t_spinout))
            printf("  SPIN-OUT (|beta| > %.0f deg) at t = %.3f s: not physical after it\n",
                   sc->model.opts.spinout_beta / RR_DEG, mt->t_spinout);
        printf("  wrote %s and %s\n", traj_path, summary_path);
    }
    free(res);
    return 0;
}

int cmd_simulate(int argc, char **argv) {
    const char *scene_path = NULL, *outdir = NULL;
    const char *sets[MAX_SETS];
    int nsets = 0, force = 0, quiet = 0;
    rr_budget budget;
    rr_budget_default(&budget);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int bo = rr_cli_budget_option(argc, argv, &i, RR_CLI_BUDGET_SAMPLES | RR_CLI_BUDGET_MEMORY,
                                      &budget);
        if (bo >= 0) {
            if (bo)
                return bo;
            continue;
        }
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (++i >= argc) {
                fprintf(stderr, "rollreplay simulate: %s needs a directory\n", a);
                return 2;
            }
            outdir = argv[i];
        } else if (!strcmp(a, "--set")) {
            if (++i >= argc) {
                fprintf(stderr, "rollreplay simulate: --set needs key=value\n");
                return 2;
            }
            if (nsets >= MAX_SETS) {
                fprintf(stderr, "rollreplay simulate: at most %d --set options\n", MAX_SETS);
                return 2;
            }
            sets[nsets++] = argv[i];
        } else if (!strncmp(a, "--set=", 6)) {
            if (nsets >= MAX_SETS) {
                fprintf(stderr, "rollreplay simulate: at most %d --set options\n", MAX_SETS);
                return 2;
            }
            sets[nsets++] = a + 6;
        } else if (!strcmp(a, "--force")) {
            force = 1;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rollreplay simulate: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (!scene_path) {
            scene_path = a;
        } else {
            fprintf(stderr, "rollreplay simulate: one scene at a time (got '%s' and '%s')\n",
                    scene_path, a);
            return 2;
        }
    }
    if (!scene_path) {
        usage(stderr);
        return 2;
    }
    rr_scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        return 2;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_scene_load(scene_path, sets, nsets, sc, &d);
    if (st) {
        rr_cli_error(NULL, st, &d);
        free(sc);
        return 2;
    }
    char dir[1024];
    if (outdir)
        snprintf(dir, sizeof dir, "%s", outdir);
    else
        rr_cli_default_outdir(sc, dir, sizeof dir);
    rr_traj traj;
    rr_traj_init_empty(&traj);
    int rc = rr_cli_simulate_scene(sc, dir, force, &budget, &traj, quiet);
    rr_traj_free(&traj);
    rr_scene_free(sc);
    free(sc);
    return rc;
}
