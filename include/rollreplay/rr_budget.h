/* rr_budget.h - the upper bounds a command checks before it starts any work (issue 14): frames
 * per render, pixels per frame, rows of a trajectory read, output samples of a simulation, and
 * the memory a run is estimated to take. Each bound has a default and a command-line option that
 * raises it (--max-frames, --max-pixels, --max-rows, --max-samples, --max-memory); a value over
 * its bound is refused with the number, the bound and the option (docs/budgets.md). The
 * estimates themselves live with what they estimate (rr_sim_memory_estimate in rr_sim.h,
 * rr_replay_memory_estimate in rr_replay.h); this module only holds, compares and words them.
 * No I/O, no allocation.
 */
#ifndef RR_BUDGET_H
#define RR_BUDGET_H

#include <stdio.h>

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Defaults: 100,000 frames (55 min of 30 fps video), 4096 x 4096 pixels (4K UHD and DCI 4K
 * fit), 10,000,000 trajectory rows read, 5,000,000 simulation samples (an hour at 1 kHz output
 * fits; 2.4 GB of trajectory), 4 GiB of estimated memory. */
#define RR_BUDGET_FRAMES 100000L
#define RR_BUDGET_PIXELS (4096LL * 4096LL)
#define RR_BUDGET_ROWS 10000000L
#define RR_BUDGET_SAMPLES 5000000L
#define RR_BUDGET_MEMORY (4.0 * 1024.0 * 1024.0 * 1024.0)
/* A mesh import (assimp, in a child process: render_mesh_child.c) may add 2048 MiB of address
 * space to the command's own and take 60 CPU seconds (rr_render.h's RR_MESH_IMPORT_MIB and
 * RR_MESH_IMPORT_CPU_S are these). */
#define RR_BUDGET_MESH_MIB 2048
#define RR_BUDGET_MESH_CPU_S 60

typedef struct rr_budget {
    long max_frames;      /* frames of one render (all shards together) */
    long long max_pixels; /* width * height of one frame */
    long max_rows;        /* data rows of one trajectory file read */
    long max_samples;     /* output samples (trajectory rows) of one simulation */
    double max_memory;    /* bytes the estimate of one run may reach */
    long mesh_mib;        /* address space a mesh import may add, MiB */
    long mesh_cpu_s;      /* CPU seconds of a mesh import */
} rr_budget;

void rr_budget_default(rr_budget *b);

/* The one limits table: each bound once, with its option, default, accepted values and the
 * words for a bad value; the command-line options are parsed from it (rr_budget_set), their
 * --help lines and docs/budgets.md are written from it (rr_budget_doc_write; test_parse checks
 * that the file is what the table says). */
typedef enum {
    RR_LIMIT_FRAMES,
    RR_LIMIT_PIXELS,
    RR_LIMIT_ROWS,
    RR_LIMIT_SAMPLES,
    RR_LIMIT_MEMORY,
    RR_LIMIT_MESH_MEMORY,
    RR_LIMIT_MESH_CPU,
    RR_LIMIT_COUNT
} rr_limit_id;

typedef struct rr_limit {
    const char *option;   /* "--max-frames" */
    const char *arg;      /* its value in --help: "N", "SIZE", "MIB", "S" */
    const char *help;     /* --help text after the option ("\n" breaks a line); the default
                           * follows it */
    const char *def_arg;  /* the default as an option value: rr_budget_set of it gives
                           * rr_budget_default's value (test_parse) */
    const char *bound;    /* what is bounded, for docs/budgets.md */
    const char *def;      /* the default as the docs say it */
    const char *commands; /* the commands that take the option */
    const char *checked;  /* when and how it is checked */
    long lo, hi;          /* accepted values of an integer option (memory: bytes, rr_parse) */
    const char *expected; /* words for a bad value: "expected <this>, got '...'" */
} rr_limit;

/* The entry of id (0 <= id < RR_LIMIT_COUNT), or of an option name (NULL: not a limit). */
const rr_limit *rr_limit_get(rr_limit_id id);
const rr_limit *rr_limit_find(const char *option);
/* Parses the whole of s for limit id (rr_parse_long in [lo, hi]; memory: rr_budget_parse_bytes)
 * into b. Returns RR_OK, or RR_EPARSE / RR_ERANGE with b unchanged (the words for the message:
 * rr_limit_get(id)->expected). */
int rr_budget_set(rr_budget *b, rr_limit_id id, const char *s);
/* Writes docs/budgets.md from the table. Returns RR_OK or RR_EIO. */
int rr_budget_doc_write(FILE *f);

/* A byte count with an optional binary suffix: "4G", "512M", "64k", "1.5GiB", "3000000000".
 * Whole string, > 0, finite. Returns RR_OK or RR_EPARSE / RR_ERANGE. */
int rr_budget_parse_bytes(const char *s, double *out);
/* "3.50 GiB", "512 MiB", "800 KiB", "12 B" */
void rr_budget_bytes_text(double bytes, char *buf, size_t n);

/* Each check returns RR_OK or RR_ERANGE with d saying what would be done, the bound and the
 * option that raises it; what (nullable) is put in front ("the render", "fishhook.yaml"). */
int rr_budget_check_frames(const rr_budget *b, long long frames, const char *what, rr_diag *d);
int rr_budget_check_pixels(const rr_budget *b, long long w, long long h, rr_diag *d);
int rr_budget_check_rows(const rr_budget *b, long long rows, const char *file, int line,
                         rr_diag *d);
int rr_budget_check_samples(const rr_budget *b, long long samples, const char *what, rr_diag *d);
/* bytes: the estimate; how (nullable): what it is made of, for the message */
int rr_budget_check_memory(const rr_budget *b, double bytes, const char *what, const char *how,
                           rr_diag *d);

#ifdef __cplusplus
}
#endif

#endif
