/* sim_budget.c - what a run will write and hold, known before it starts (rr_sim_memory_estimate,
 * rr_sim.h): the same sample count rr_simulate reserves for the trajectory. */
#include <math.h>

#include "rollreplay/rr_sim.h"
#include "rollreplay/rr_traj.h"

double rr_sim_memory_estimate(const rr_sim_opts *o, long long *samples) {
    RR_ASSERT(o);
    double n = 0.0;
    if (o->output_dt > 0 && o->duration > 0)
        n = floor(o->duration / o->output_dt + 1e-9) + 1.0; /* rr_simulate's n_out */
    if (samples)
        *samples = n < 9e18 ? (long long)n : (long long)9e18;
    /* each channel a column of doubles (n_out + 1 reserved); the model, its cache and the
     * metrics are a few KiB */
    return (n + 1.0) * (double)RR_TRAJ_NCH * (double)sizeof(double) + 65536.0;
}
