/* sweep_internal.h - what the rr_sweep files share (private to src/sweep). */
#ifndef RR_SWEEP_INTERNAL_H
#define RR_SWEEP_INTERNAL_H

#include <json-c/json.h>

#include "rollreplay/rr_sweep.h"

/* 1 for the metrics that are columns when the sweep file names none */
int rr_sweep_metric_default(int id);
/* criterion id of a search criterion name, -1 if unknown */
int rr_sweep_criterion_find(const char *name);
/* does the criterion hold for a run's metrics? */
int rr_sweep_criterion_holds(int id, const rr_metrics *mt);
/* sweep file line of a case's value of key (0 if the case leaves it at the base) */
int rr_sweep_value_line(const rr_sweep *sw, const rr_sweep_case *cs, const char *key);

/* The text a search adds to every case's input hash (one home: the runner and the re-simulation
 * of sweep render both hash with it). */
void rr_sweep_search_extra(const char *key, double from, double to, double tol,
                           const char *criterion, char *buf, size_t n);

/* path helpers: DIR/cases/<hash>/<name>, DIR/<name> (RR_EINVAL with d when too long) */
int rr_sweep_case_path(char *buf, size_t n, const char *dir, const char *hash, const char *name,
                       rr_diag *d);
int rr_sweep_dir_path(char *buf, size_t n, const char *dir, const char *name, rr_diag *d);

/* Reads a summary.json; returns its root when it parses and its case.input_hash is hash, else
 * NULL (a file absent, half-written by a foreign writer or of another case). Caller frees with
 * json_object_put. */
json_object *rr_sweep_summary_read(const char *path, const char *hash);
/* The spec hash ("sweep"."sha256") of DIR/sweep.json into hex; 0 if there is none. */
int rr_sweep_json_spec_hash(const char *dir, char hex[65]);
/* Writes a JSON object to path atomically (pretty, as summaries are). */
int rr_sweep_json_write(const char *path, json_object *root, rr_diag *d);

/* The status name of a run from its summary: ok, spun_out, non_finite, error. */
const char *rr_sweep_status_of(json_object *summary);

#endif
