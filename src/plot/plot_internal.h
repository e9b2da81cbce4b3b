/* plot_internal.h - helpers shared by the files of rr_plot (not part of the public API). */
#ifndef RR_PLOT_INTERNAL_H
#define RR_PLOT_INTERNAL_H

#include "rollreplay/rr_plot.h"

/* cycle statistic by name ("min_rcf", ...), -1 if unknown; and its name */
int rr_plot_stat_parse(const char *s);
const char *rr_plot_stat_name(int k);
/* value of statistic k of one cycle (SI) and the channel unit it is measured in */
double rr_plot_stat_value(const rr_cycle_stats *c, int k);
const char *rr_plot_stat_unit(int k);
/* earliest spin-out time of the given runs (NAN if none spun out) */
double rr_plot_runs_spinout(const rr_plot_set *s, const int *runs, int n);
/* angle units the set uses after "scene" is resolved (1 degrees, 0 radians) */
int rr_plot_set_angles(const rr_plot_set *s);

/* sweep runs in figure sets (plot_sweep.c): reading run i's results table and checking the
 * columns its panels name (errors at the spec line); the scratch a sweep panel needs; building
 * it (series into scratch from *used on, a map into fz) */
int rr_plot_sweep_run_load(rr_plot_set *s, int i, rr_diag *d);
size_t rr_plot_sweep_panel_len(const rr_table *t, const rr_plot_panel_spec *ps);
int rr_plot_sweep_panel(const rr_plot_set *s, const rr_plot_panel_spec *ps, rr_plot_panel *p,
                        rr_plot_field *fz, double *scratch, size_t *used, rr_diag *d);

#endif
