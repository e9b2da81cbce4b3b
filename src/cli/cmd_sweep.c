/* cmd_sweep.c - "rollreplay sweep": argument parsing for design studies (rr_sweep does the work).
 *   rollreplay sweep SWEEP.yaml [-o DIR] [--jobs N] [--shard I/N] [--resume] [--force]
 *                    [--keep none|trajectories|failed] [--slurm [--submit] ...] [--quiet]
 *                    [--verbose] [--max-samples N] [--max-memory SIZE]
 *   rollreplay sweep merge DIR [SHARD_DIR...]
 *   rollreplay sweep render DIR --cases ... (cmd_sweep_render.c)               */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_sweep.h"

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: rollreplay sweep SWEEP.yaml [-o DIR] [--jobs N] [--shard I/N] [--resume] "
        "[--force]\n"
        "                        [--keep none|trajectories|failed] [--quiet]\n"
        "                        [--slurm [--submit] [--tasks N] [--cpus-per-task C]\n"
        "                                 [--partition P] [--time HH:MM:SS]]\n"
        "       rollreplay sweep merge DIR [SHARD_DIR...]\n"
        "       rollreplay sweep render DIR --cases worst:N|boundary:N|I,J,... [options]\n"
        "\n"
        "Runs every case of a sweep file (the base scene plus --set overrides) and writes\n"
        "DIR/sweep.json, DIR/cases/<input hash>/summary.json and DIR/results.csv\n"
        "(default DIR: out/<sweep name>/). docs/sweep.md describes the file.\n"
        "  -o DIR            output directory\n"
        "  --jobs N          worker threads (default: the number of cores)\n"
        "  --shard I/N       run only the cases with index %% N == I (0 <= I < N); shards of one\n"
        "                    sweep file may fill one DIR at once; then run 'sweep merge DIR'\n"
        "  --resume          keep every case whose summary is complete with the same input hash\n"
        "  --force           recompute into an existing sweep directory\n"
        "  --keep WHAT       trajectory.csv per case: none (default), trajectories, failed\n"
        "  --slurm           write DIR/slurm/sweep.sbatch (a job array of --tasks shards,\n"
        "                    default min(cases, 32)) and DIR/slurm/merge.sbatch; run nothing\n"
        "  --submit          with --slurm: submit both with sbatch (merge after the array)\n"
        "  --quiet           no progress or summary lines\n"
        "  --verbose         also the threads' CPU time inside the simulator and in the cases\n"
        "                    (stderr; results.csv never holds timings)\n"
        "merge: checks that every case of DIR/sweep.json is present once (in DIR or the shard\n"
        "directories, copied into DIR) and writes DIR/results.csv.\n"
        "render: chosen cases as one grid video (rollreplay sweep render --help).\n"
        "budgets, checked for every case before any runs (docs/budgets.md):\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_SAMPLES | RR_CLI_BUDGET_MEMORY);
}

static int bad(const char *opt, const char *val, const char *expected) {
    return rr_cli_bad_value("sweep", opt, val, expected);
}

static void on_progress(void *user, int done, int total) {
    (void)total;
    rr_cli_progress_update((rr_cli_progress *)user, done);
}

static int cmd_merge(int argc, char **argv) {
    if (argc < 2 || !strcmp(argv[1], "-h") || !strcmp(argv[1], "--help")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    for (int i = 1; i < argc; i++)
        if (argv[i][0] == '-') {
            fprintf(stderr, "rollreplay sweep merge: unknown option '%s'\n", argv[i]);
            return 2;
        }
    rr_diag d;
    rr_sweep_stats st;
    int rc = rr_sweep_merge(argv[1], (const char *const *)argv + 2, argc - 2, &st, &d);
    if (rc) {
        rr_cli_error("sweep merge", rc, &d);
        return 2;
    }
    printf("sweep merge: %d cases (ok %d, spun_out %d, non_finite %d, error %d); wrote "
           "%s/results.csv\n",
           st.n_cases, st.n_ok, st.n_spun_out, st.n_non_finite, st.n_error, argv[1]);
    return 0;
}

int cmd_sweep(int argc, char **argv) {
    if (argc >= 2 && !strcmp(argv[1], "merge"))
        return cmd_merge(argc - 1, argv + 1);
    if (argc >= 2 && !strcmp(argv[1], "render")) {
#if defined(RR_HAVE_VIDEO) && defined(RR_HAVE_REPLAY)
        return cmd_sweep_render(argc - 1, argv + 1);
#else
        fprintf(stderr, "rollreplay: sweep render: this build has no renderer\n");
        return 2;
#endif
    }
    const char *path = NULL, *outdir = NULL, *partition = NULL, *time_limit = NULL;
    int jobs = 0, shard_i = 0, shard_n = 0, resume = 0, force = 0, quiet = 0, verbose = 0;
    int slurm = 0, submit = 0, tasks = 0, cpus = 1;
    rr_sweep_keep keep = RR_SWEEP_KEEP_NONE;
    rr_budget budget;
    rr_budget_default(&budget);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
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
            if (!v)
                return bad(a, "", "a directory");
            outdir = argv[++i];
        } else if (!strcmp(a, "--jobs") || !strcmp(a, "-j")) {
            if (!v || rr_parse_int(v, 1, 4096, &jobs) != RR_OK)
                return bad(a, v ? v : "", "an integer from 1 to 4096");
            i++;
        } else if (!strcmp(a, "--shard")) {
            long in[2];
            if (!v || rr_parse_longs(v, '/', 2, 0, INT_MAX, in) != RR_OK || in[1] < 1 ||
                in[0] >= in[1])
                return bad(a, v ? v : "", "I/N with 0 <= I < N");
            shard_i = (int)in[0];
            shard_n = (int)in[1];
            i++;
        } else if (!strcmp(a, "--resume")) {
            resume = 1;
        } else if (!strcmp(a, "--force")) {
            force = 1;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = 1;
        } else if (!strcmp(a, "--verbose") || !strcmp(a, "-v")) {
            verbose = 1;
        } else if (!strcmp(a, "--keep")) {
            if (v && !strcmp(v, "none"))
                keep = RR_SWEEP_KEEP_NONE;
            else if (v && !strcmp(v, "trajectories"))
                keep = RR_SWEEP_KEEP_TRAJECTORIES;
            else if (v && !strcmp(v, "failed"))
                keep = RR_SWEEP_KEEP_FAILED;
            else
                return bad(a, v ? v : "", "none, trajectories or failed");
            i++;
        } else if (!strcmp(a, "--slurm")) {
            slurm = 1;
        } else if (!strcmp(a, "--submit")) {
            submit = 1;
        } else if (!strcmp(a, "--tasks")) {
            if (!v || rr_parse_int(v, 1, 1000000, &tasks) != RR_OK)
                return bad(a, v ? v : "", "an integer from 1 to 1000000");
            i++;
        } else if (!strcmp(a, "--cpus-per-task")) {
            if (!v || rr_parse_int(v, 1, 4096, &cpus) != RR_OK)
                return bad(a, v ? v : "", "an integer from 1 to 4096");
            i++;
        } else if (!strcmp(a, "--partition")) {
            if (!v || !v[0] || strpbrk(v, " \t\n'\"\\$`"))
                return bad(a, v ? v : "", "a partition name");
            partition = argv[++i];
        } else if (!strcmp(a, "--time")) {
            if (!v || !v[0] || strspn(v, "0123456789:-") != strlen(v))
                return bad(a, v ? v : "", "a Slurm time limit such as 01:30:00");
            time_limit = argv[++i];
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rollreplay sweep: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (!path) {
            path = a;
        } else {
            fprintf(stderr, "rollreplay sweep: one sweep file at a time (got '%s' and '%s')\n",
                    path, a);
            return 2;
        }
    }
    if (!path) {
        usage(stderr);
        return 2;
    }
    if ((submit || tasks || partition || time_limit || cpus != 1) && !slurm) {
        fprintf(stderr, "rollreplay sweep: --submit, --tasks, --cpus-per-task, --partition and "
                        "--time go with --slurm\n");
        return 2;
    }
    if (slurm && shard_n) {
        fprintf(stderr, "rollreplay sweep: --slurm makes the shards itself (leave out --shard)\n");
        return 2;
    }
    if (resume && force) {
        fprintf(stderr, "rollreplay sweep: --resume keeps complete cases, --force recomputes "
                        "them: give one\n");
        return 2;
    }
    if (jobs == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = n > 0 ? (int)n : 1;
    }
    rr_diag d;
    rr_sweep *sw = NULL;
    int st = rr_sweep_create(path, &sw, &d);
    if (st == RR_OK)
        st = rr_sweep_hash_cases(sw, jobs, &d);
    /* the budgets of every case, before a directory is made or a case runs (a Slurm task runs
     * with --cpus-per-task threads) */
    if (st == RR_OK)
        st = rr_sweep_check_budget(sw, &budget, keep, slurm ? cpus : jobs, &d);
    if (st) {
        rr_cli_error(NULL, st, &d);
        rr_sweep_destroy(sw);
        return 2;
    }
    char dir[1024];
    if (outdir)
        snprintf(dir, sizeof dir, "%s", outdir);
    else
        snprintf(dir, sizeof dir, "out/%s", sw->spec->name);
    rr_sweep_opts o;
    memset(&o, 0, sizeof o);
    o.dir = dir;
    o.jobs = jobs;
    o.shard_i = shard_i;
    o.shard_n = shard_n;
    o.resume = resume;
    o.force = force;
    o.keep = keep;
    o.write_results = shard_n == 0;
    int rc = 0;
    if (slurm) {
        rr_sweep_slurm_opts so;
        memset(&so, 0, sizeof so);
        char exe[1024];
        ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
        exe[n > 0 ? n : 0] = '\0';
        so.exe = n > 0 ? exe : argv[0];
        so.sweep_path = path;
        so.dir = dir;
        so.ntasks = tasks ? tasks : (sw->ncases < 32 ? sw->ncases : 32);
        so.cpus_per_task = cpus;
        so.partition = partition;
        so.time_limit = time_limit;
        so.keep = keep;
        so.budget = &budget;
        st = rr_sweep_prepare_dir(sw, &o, &d);
        if (st == RR_OK)
            st = rr_sweep_write_slurm(sw, &so, &d);
        if (st == RR_OK && !quiet)
            printf("sweep %s: %d cases in %d array tasks; wrote %s/slurm/sweep.sbatch and "
                   "%s/slurm/merge.sbatch\n",
                   sw->spec->name, sw->ncases, so.ntasks, dir, dir);
        if (st == RR_OK && submit) {
            char aid[64], mid[64];
            st = rr_sweep_submit_slurm(dir, aid, sizeof aid, mid, sizeof mid, &d);
            if (st == RR_OK)
                printf("submitted array job %s and merge job %s (after the array)\n", aid, mid);
        }
        if (st) {
            rr_cli_error("sweep", st, &d);
            rc = 2;
        }
        rr_sweep_destroy(sw);
        return rc;
    }
    rr_cli_progress prog;
    if (!quiet) {
        o.progress = on_progress;
        o.user = &prog;
        rr_cli_progress_start(&prog, "sweep", "cases", sw->ncases);
    }
    rr_sweep_stats s;
    st = rr_sweep_run(sw, &o, &s, &d);
    if (!quiet)
        rr_cli_progress_finish(&prog, s.n_run);
    if (st) {
        rr_cli_error("sweep", st, &d);
        rr_sweep_destroy(sw);
        return 2;
    }
    if (!quiet) {
        char shard[64] = "";
        if (shard_n)
            snprintf(shard, sizeof shard, ", shard %d/%d: %d", shard_i, shard_n, s.n_mine);
        printf("sweep %s: %d cases%s; %d run, %d reused; ok %d, spun_out %d, non_finite %d, "
               "error %d; %.2f s wall (%.1f cases/s, %d threads)\n",
               sw->spec->name, s.n_cases, shard, s.n_run, s.n_reused, s.n_ok, s.n_spun_out,
               s.n_non_finite, s.n_error, s.wall_s, s.wall_s > 0 ? s.n_run / s.wall_s : 0.0, jobs);
        if (s.n_temps_removed)
            printf("  removed %d stale temporaries of killed writers\n", s.n_temps_removed);
        if (shard_n)
            printf("  when every shard is done: rollreplay sweep merge %s\n", dir);
        else
            printf("  wrote %s/results.csv\n", dir);
    }
    if (verbose)
        fprintf(stderr,
                "sweep %s: thread CPU inside rr_simulate %.6f s in %d runs (%.4f ms per run); "
                "in the cases (load, simulate, write) %.6f s in %d cases (%.4f ms per case)\n",
                sw->spec->name, s.sim_cpu_s, s.n_sims,
                s.n_sims ? 1e3 * s.sim_cpu_s / s.n_sims : 0.0, s.case_cpu_s, s.n_run,
                s.n_run ? 1e3 * s.case_cpu_s / s.n_run : 0.0);
    rr_sweep_destroy(sw);
    return 0;
}
