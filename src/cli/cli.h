/* cli.h - commands of the rollreplay program and the helpers they share.
 * Exit status of every command: 0 success, 1 "different" (compare only), 2 error. */
#ifndef RR_CLI_H
#define RR_CLI_H

#include <signal.h>
#include <stdio.h>

#include "rollreplay/rr_common.h"
#include "rollreplay/rr_parse.h"

int cmd_simulate(int argc, char **argv);
#ifdef RR_HAVE_SWEEP
int cmd_sweep(int argc, char **argv);
#endif
#ifdef RR_HAVE_REPLAY
int cmd_render(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_frames(int argc, char **argv);
#endif
#ifdef RR_HAVE_PLOT
int cmd_figures(int argc, char **argv);
#endif
#ifdef RR_HAVE_COMPARE
int cmd_compare(int argc, char **argv);
#endif
#ifdef RR_HAVE_VIDEO
int cmd_grid(int argc, char **argv);
#endif
#if defined(RR_HAVE_VIDEO) && defined(RR_HAVE_REPLAY)
/* The replay options of a grid, shared by "grid" and "sweep render" (cmd_grid.c): the defaults
 * (640x360 tiles, no inset, no key frames), and one option at argv[*i]: 1 = taken (with its
 * value), 0 = not a grid option, 2 = a bad value (printed). */
struct rr_replay_opts;
void rr_cli_grid_defaults(struct rr_replay_opts *ro);
int rr_cli_grid_option(const char *cmd, int argc, char **argv, int *i, struct rr_replay_opts *ro);
int cmd_sweep_render(int argc, char **argv);
#endif

/* The simulate step shared by "simulate" and "run" (cmd_simulate.c): runs the scene, writes
 * DIR/trajectory.csv and DIR/summary.json atomically (refusing to overwrite unless force) and
 * returns the trajectory in traj (caller frees with rr_traj_free). Prints errors itself.
 * Returns an exit status (0 or 2). */
struct rr_scene;
struct rr_traj;
struct rr_budget;
int rr_cli_simulate_scene(const struct rr_scene *sc, const char *outdir, int force,
                          const struct rr_budget *budget, struct rr_traj *traj, int quiet);
/* Default output directory for a scene: out/<scene name>. */
void rr_cli_default_outdir(const struct rr_scene *sc, char *buf, size_t n);

/* Prints "rollreplay: <formatted diag>" (or the status string) to stderr. */
void rr_cli_error(const char *what, int status, const rr_diag *d);

/* Progress on stderr: a bar with rate and ETA on a terminal, plain lines (every 10 %) otherwise. */
typedef struct rr_cli_progress {
    char label[64];
    char unit[16];
    double total;
    double t_start, t_last_print;
    int is_tty, last_decile, active;
} rr_cli_progress;
void rr_cli_progress_start(rr_cli_progress *p, const char *label, const char *unit, double total);
void rr_cli_progress_update(rr_cli_progress *p, double done);
void rr_cli_progress_finish(rr_cli_progress *p, double done);

/* Option values go through rr_parse.h (rr_parse_double, rr_parse_int: RR_OK or the reason).
 * A time range "a:b" with a <= b: RR_OK (*ta, *tb set), RR_EPARSE or RR_ERANGE (b < a).
 * rr_cli_bad_value prints "rollreplay: [cmd: ]opt: expected X, got 'val'" and returns the exit
 * status 2. Nullable: cmd. */
int rr_cli_time_range(const char *s, double *ta, double *tb);
int rr_cli_bad_value(const char *cmd, const char *opt, const char *val, const char *expected);

/* The budget options (rr_budget.h's one limits table) a command takes: --max-frames,
 * --max-pixels, --max-rows, --max-samples, --max-memory, --mesh-memory, --mesh-cpu, each allowed
 * where its bit (1 << its rr_limit_id) is in which. argv[*i] is the option; its value is
 * argv[*i + 1] (then *i is advanced). Returns -1 when argv[*i] is none of them, 0 when it was
 * taken, else the exit status 2 (message printed, in the table's words). */
enum {
    RR_CLI_BUDGET_FRAMES = 1,
    RR_CLI_BUDGET_PIXELS = 2,
    RR_CLI_BUDGET_ROWS = 4,
    RR_CLI_BUDGET_SAMPLES = 8,
    RR_CLI_BUDGET_MEMORY = 16,
    RR_CLI_BUDGET_MESH_MEMORY = 32,
    RR_CLI_BUDGET_MESH_CPU = 64
};
int rr_cli_budget_option(int argc, char **argv, int *i, unsigned which, struct rr_budget *b);
/* The --help lines of those options, from the table. */
void rr_cli_budget_usage(FILE *f, unsigned which);

/* SIGINT / SIGTERM ask a long command to stop after the frame (or case) in hand: the handler
 * sets rr_cli_stop to the signal, the library looks at it (rr_replay_opts.stop) and cleans up. */
extern volatile sig_atomic_t rr_cli_stop;
void rr_cli_catch_signals(void);
/* exit status of a command stopped by rr_cli_stop: 143 for SIGTERM, else 130 */
int rr_cli_stop_status(void);
/* "rollreplay CMD ARGS... --resume": argv again (argv[0] the command's name, as the commands
 * receive it) with --force and --resume dropped, words quoted for sh where needed */
void rr_cli_resume_hint(const char *cmd, int argc, char **argv, char *buf, size_t n);

#endif
