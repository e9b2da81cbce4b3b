/* sweep_budget.c - the budgets of a sweep (rr_budget.h, docs/budgets.md), checked for every case
 * before any case runs: the output samples of each case's run, and the memory the runs held at
 * once are estimated to take (rr_sim_memory_estimate per trajectory kept in memory: one per
 * worker thread, two with search:, none with --keep none). The largest case is the one named. */
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_sweep.h"
#include "rollreplay/rr_traj.h"

/* "sweep.yaml: case 12 (--set a=1 --set b=2)" */
static void case_what(const rr_sweep *sw, const rr_sweep_case *cs, char *buf, size_t n) {
    size_t k = (size_t)snprintf(buf, n, "%s: case %d (", sw->spec->path, cs->index);
    for (int i = 0; i < cs->nov && k < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%s--set %s", i ? " " : "", cs->ov[i]);
    if (k < n)
        snprintf(buf + k, n - k, "%s)", cs->nov ? "" : "the base scene");
}

int rr_sweep_check_budget(const rr_sweep *sw, const struct rr_budget *b, rr_sweep_keep keep,
                          int jobs, rr_diag *d) {
    RR_ASSERT(sw && b && sw->hashed && jobs >= 1);
    rr_diag_clear(d);
    if (sw->ncases < 1)
        return RR_OK;
    const rr_sweep_case *big = &sw->cases[0];
    for (int i = 1; i < sw->ncases; i++)
        if (sw->cases[i].samples > big->samples)
            big = &sw->cases[i]; /* the first of the largest */
    char what[700];
    case_what(sw, big, what, sizeof what);
    int st = rr_budget_check_samples(b, big->samples, what, d);
    if (st != RR_OK)
        return st;
    int at_once = jobs < sw->ncases ? jobs : sw->ncases;
    int per_thread = keep == RR_SWEEP_KEEP_NONE ? 0 : sw->spec->has_search ? 2 : 1;
    int held = at_once * per_thread;
    double bytes = held > 0 ? (double)held * big->memory : 0.0;
    char how[200];
    snprintf(how, sizeof how, "%lld samples of %d channels, %d %s held at once: %d thread%s x %d",
             big->samples, (int)RR_TRAJ_NCH, held, held == 1 ? "trajectory" : "trajectories",
             at_once, at_once == 1 ? "" : "s", per_thread);
    return rr_budget_check_memory(b, bytes, what, how, d);
}
