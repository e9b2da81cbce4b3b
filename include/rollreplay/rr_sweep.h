/* rr_sweep.h - design studies: a sweep file expanded into cases (full factorial, zip, explicit
 * cases, Latin hypercube), each case a base scene plus --set overrides, named by its input hash;
 * an in-process runner on worker threads; shards, resume and merge; a per-case threshold search
 * (bisection); the results table (results.csv) and the Slurm job scripts. No GL. docs/sweep.md.
 *
 * Output directory (every file written atomically):
 *   DIR/sweep.json                    spec hash, program version, columns, metrics, the case list
 *                                     (index, input hash, overrides, varied values)
 *   DIR/cases/<hash>/summary.json     the run's summary (as simulate writes it) + a "case" object
 *   DIR/cases/<hash>/trajectory.csv   with keep = trajectories (or failed, for failed cases)
 *   DIR/results.csv                   one row per case in index order, built from the summaries
 *   DIR/slurm/sweep.sbatch, merge.sbatch   (rr_sweep_write_slurm)
 * results.csv is always built from sweep.json and the summaries on disk (one code path for a
 * one-process run, a resumed run and a merge), so its bytes do not depend on threads or shards.
 */
#ifndef RR_SWEEP_H
#define RR_SWEEP_H

#include "rr_common.h"
#include "rr_scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The PRNG of sample: (Latin hypercube): SplitMix64 (Steele, Lea & Flood 2014; Vigna's
 * splitmix64.c): state += 0x9e3779b97f4a7c15, then two xor-shift-multiply rounds. */
uint64_t rr_splitmix64_next(uint64_t *state);
/* A uniform double in [0, 1): the top 53 bits of the next output times 2^-53. */
double rr_splitmix64_unit(uint64_t *state);

typedef struct rr_sweep_case {
    int index;
    int nov;
    char **ov;          /* "key=TEXT" strings, as simulate --set takes them */
    const char **value; /* per column: the TEXT, or NULL where the case keeps the base value */
    char hash[65];      /* input hash (rr_sweep_hash_cases) */
    long long samples;  /* output samples of one run (rr_sim_memory_estimate), after hashing */
    double memory;      /* estimated bytes of one run with its trajectory (the same estimate) */
} rr_sweep_case;

typedef struct rr_sweep {
    rr_sweep_spec *spec; /* owned */
    int ncols;           /* varied keys, in order of the file */
    const char *col[RR_SWEEP_MAX_KEYS];
    int ncases;
    rr_sweep_case *cases;
    int nmetrics; /* resolved metric column ids (the default list when the file names none) */
    int metric[RR_SWEEP_MAX_METRICS];
    int hashed;            /* 1 after rr_sweep_hash_cases */
    rr_scene_files *files; /* owned: every case's scene loads through it (one read, hash and
                              .tir parse per file and sweep) */
} rr_sweep;

/* Loads and expands a sweep file: the product of its dimensions, the first slowest; checks the
 * metric and criterion names. Returns RR_OK or an error with file:line in d; *out is NULL then. */
int rr_sweep_create(const char *path, rr_sweep **out, rr_diag *d);
/* Frees everything. Nullable: sw. */
void rr_sweep_destroy(rr_sweep *sw);
/* Loads every case's scene (rr_scene_load(base, overrides) on jobs threads) and computes its
 * input hash. A case that does not load is RR_EPARSE/RR_ERANGE naming the sweep file's line of
 * the value (or the scene file's), the key and the case; the lowest such case index is reported. */
int rr_sweep_hash_cases(rr_sweep *sw, int jobs, rr_diag *d);

/* Metric columns of results.csv (name = the summary.json key, unit in the name). */
int rr_sweep_metric_count(void);
const char *rr_sweep_metric_name(int id);
const char *rr_sweep_metric_doc(int id);
int rr_sweep_metric_find(const char *name); /* -1 if unknown */

typedef enum rr_sweep_keep {
    RR_SWEEP_KEEP_NONE = 0,
    RR_SWEEP_KEEP_TRAJECTORIES,
    RR_SWEEP_KEEP_FAILED /* trajectories of cases whose status is not ok */
} rr_sweep_keep;

/* Progress: called under a lock after each case with the count done and the count to do. */
typedef void (*rr_sweep_progress_fn)(void *user, int done, int total);

typedef struct rr_sweep_opts {
    const char *dir;      /* output directory */
    int jobs;             /* worker threads (>= 1) */
    int shard_i, shard_n; /* run the cases with index % shard_n == shard_i (shard_n 0 = all) */
    int resume;           /* skip cases whose summary.json is complete with the same hash */
    int force;            /* recompute into an existing sweep directory */
    rr_sweep_keep keep;
    int write_results; /* write results.csv at the end (no for shards) */
    rr_sweep_progress_fn progress;
    void *user;
} rr_sweep_opts;

typedef struct rr_sweep_stats {
    int n_cases;         /* in the sweep */
    int n_mine;          /* in this shard */
    int n_run;           /* simulated now */
    int n_reused;        /* complete already (resume), or the same input hash as an earlier case */
    int n_temps_removed; /* --resume / --force: stale temporaries of dead writers removed */
    int n_ok, n_spun_out, n_non_finite, n_error; /* statuses of the cases of this shard */
    double wall_s;
    int n_sims;        /* rr_simulate calls (a search makes several per case) */
    double sim_cpu_s;  /* CPU time of the threads inside rr_simulate, all calls together */
    double case_cpu_s; /* CPU time of the threads in the whole of each case (load, simulate,
                          write), all cases together */
} rr_sweep_stats;

/* Runs a hashed sweep into o->dir: refuses an existing sweep directory unless resume or force
 * (shards of the same sweep file may share one), writes sweep.json, runs the shard's cases on
 * o->jobs threads (each writes cases/<hash>/summary.json and, as o->keep says, trajectory.csv),
 * then results.csv when o->write_results. A killed run loses at most the cases in flight.
 * Returns RR_OK (a case's non-finite state or error is a row, not a failure), RR_EEXIST for a
 * refused directory, or RR_EIO etc. with d. Nullable: st, d. */
int rr_sweep_run(rr_sweep *sw, const rr_sweep_opts *o, rr_sweep_stats *st, rr_diag *d);

/* The directory part of rr_sweep_run alone: the refusal rules, then DIR/sweep.json (what
 * --slurm writes before submitting). */
int rr_sweep_prepare_dir(const rr_sweep *sw, const rr_sweep_opts *o, rr_diag *d);

/* The budgets (rr_budget.h: --max-samples, --max-memory) of a hashed sweep, before any case
 * runs: the output samples of the largest case (duration_s / output_dt_s + 1), and the memory of
 * the trajectories held at once (rr_sim_memory_estimate of the largest case, times one per worker
 * thread -- min(jobs, cases) of them -- times two with search:; none with keep none, which holds
 * no trajectory). Returns RR_OK or RR_ERANGE with d naming the sweep file, the case index and its
 * overrides, the number, the bound and the option that raises it. Nullable: d. */
struct rr_budget;
int rr_sweep_check_budget(const rr_sweep *sw, const struct rr_budget *b, rr_sweep_keep keep,
                          int jobs, rr_diag *d);

/* Writes DIR/results.csv from DIR/sweep.json and the summaries: checks that every case is present
 * exactly once (in DIR or one of the shard directories, copying those into DIR) with a matching
 * input hash. Missing or conflicting cases are RR_ENOTFOUND / RR_EINVAL naming the first ones.
 * Nullable: shard_dirs when n_shard_dirs = 0, st, d. */
int rr_sweep_merge(const char *dir, const char *const *shard_dirs, int n_shard_dirs,
                   rr_sweep_stats *st, rr_diag *d);

/* Slurm: DIR/slurm/sweep.sbatch (a job array of ntasks, task i runs this sweep with
 * --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --resume) and DIR/slurm/merge.sbatch.
 * exe and sweep_path are made absolute; cwd becomes the jobs' working directory. Nullable:
 * partition, time_limit. */
typedef struct rr_sweep_slurm_opts {
    const char *exe;        /* the rollreplay program */
    const char *sweep_path; /* the sweep file */
    const char *dir;
    int ntasks, cpus_per_task;
    const char *partition, *time_limit;
    rr_sweep_keep keep;
    const struct rr_budget *budget; /* nullable: bounds other than the defaults are passed on */
} rr_sweep_slurm_opts;
int rr_sweep_write_slurm(const rr_sweep *sw, const rr_sweep_slurm_opts *o, rr_diag *d);
/* Submits both scripts with sbatch (the merge with --dependency=afterok:<array job id>); the job
 * ids into array_id / merge_id. RR_EIO with sbatch's message in d when a submission fails. */
int rr_sweep_submit_slurm(const char *dir, char *array_id, size_t na, char *merge_id, size_t nm,
                          rr_diag *d);

/* ---------------------------------------------------------------- cases for a video */
#define RR_SWEEP_PICK_MAX 16

typedef struct rr_sweep_pick_case {
    int index;
    char hash[65];
    char label[200];       /* "#12 amplitude_deg=200 speed_kmh=70" */
    double min_rcf;        /* NAN when the case has none */
    char trajectory[1200]; /* after rr_sweep_pick_trajectories: the file to draw */
    int resimulated;       /* 1: simulated again (the sweep kept no trajectory) */
} rr_sweep_pick_case;

typedef struct rr_sweep_pick {
    char name[128], spec_sha256[65], dir[1024], selection[128];
    int n;
    rr_sweep_pick_case c[RR_SWEEP_PICK_MAX];
} rr_sweep_pick;

/* Chooses cases of the sweep in dir (sweep.json, results.csv): "worst:N" (the N lowest min RCF),
 * "boundary:N" (the N with min RCF closest to 0: the RCF = 0 boundary), or "I,J,..." (case
 * indices, in that order); N and the list at most RR_SWEEP_PICK_MAX; ties go to the lower index.
 * Each case gets a label from its varied values. Returns RR_OK, RR_EINVAL (bad selection, d
 * names "--cases"), RR_ENOTFOUND (no such case or sweep), RR_EPARSE. Nullable: d. */
int rr_sweep_pick_cases(const char *dir, const char *selection, rr_sweep_pick *p, rr_diag *d);
/* A trajectory for every chosen case: the sweep's own (cases/<hash>/trajectory.csv, --keep), or
 * the case simulated again from its overrides in sweep.json (with search: at the searched key's
 * value its summary reports) into work_dir/cases/<hash>/trajectory.csv, after its input hash is
 * computed again and found equal to the recorded one (else RR_EINVAL naming the case: the base
 * scene or a file it reads changed since the sweep ran). Returns RR_OK or the first error. */
int rr_sweep_pick_trajectories(rr_sweep_pick *p, const char *work_dir, rr_diag *d);

#ifdef __cplusplus
}
#endif
#endif
