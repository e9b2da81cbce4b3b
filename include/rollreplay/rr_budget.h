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

typedef struct rr_budget {
    long max_frames;      /* frames of one render (all shards together) */
    long long max_pixels; /* width * height of one frame */
    long max_rows;        /* data rows of one trajectory file read */
    long max_samples;     /* output samples (trajectory rows) of one simulation */
    double max_memory;    /* bytes the estimate of one run may reach */
} rr_budget;

void rr_budget_default(rr_budget *b);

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
