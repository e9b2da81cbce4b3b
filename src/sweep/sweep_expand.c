/* sweep_expand.c - a sweep file into its case list: the product of the dimensions (vary keys,
 * zip, cases, sample) with the first dimension slowest, as nested loops in the order written;
 * the Latin hypercube rows of sample: from a seeded SplitMix64; the metric and criterion names.
 *
 * Latin hypercube (McKay, Beckman & Conover 1979), made deterministic on every machine: one
 * SplitMix64 stream seeded with `seed`; for each key in the order written, a Fisher-Yates shuffle
 * (i = n-1 down to 1, j uniform in [0, i] by rejection of the top remainder) gives the stratum
 * perm[r] of each row r, then row by row u = rr_splitmix64_unit and the value is
 * from + (perm[r] + u) / n * (to - from), written as its shortest exact decimal. Every stratum
 * [from + k (to-from)/n, from + (k+1)(to-from)/n) of every key holds exactly one row. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_sweep.h"
#include "sweep_internal.h"

uint64_t rr_splitmix64_next(uint64_t *state) {
    uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double rr_splitmix64_unit(uint64_t *state) {
    return (double)(rr_splitmix64_next(state) >> 11) * 0x1.0p-53;
}

/* uniform integer in [0, m): rejection keeps it unbiased and the same on every machine */
static uint64_t below(uint64_t *state, uint64_t m) {
    uint64_t limit = UINT64_MAX - UINT64_MAX % m;
    uint64_t r;
    do
        r = rr_splitmix64_next(state);
    while (r >= limit);
    return r % m;
}

static int fill_sample(rr_sweep_dim *dm) {
    int n = dm->nrows;
    int *perm = malloc((size_t)n * sizeof *perm);
    if (!perm)
        return RR_ENOMEM;
    uint64_t s = dm->seed;
    char text[64];
    for (int k = 0; k < dm->nkeys; k++) {
        for (int r = 0; r < n; r++)
            perm[r] = r;
        for (int i = n - 1; i > 0; i--) {
            int j = (int)below(&s, (uint64_t)i + 1);
            int t = perm[i];
            perm[i] = perm[j];
            perm[j] = t;
        }
        for (int r = 0; r < n; r++) {
            double u = rr_splitmix64_unit(&s);
            double x = dm->lo[k] + ((double)perm[r] + u) / (double)n * (dm->hi[k] - dm->lo[k]);
            rr_format_double(text, sizeof text, x);
            size_t i = (size_t)r * (size_t)dm->nkeys + (size_t)k;
            dm->cell[i] = strdup(text);
            if (!dm->cell[i]) {
                free(perm);
                return RR_ENOMEM;
            }
            dm->cell_line[i] = dm->key_line[k];
        }
    }
    free(perm);
    return RR_OK;
}

void rr_sweep_destroy(rr_sweep *sw) {
    if (!sw)
        return;
    for (int i = 0; sw->cases && i < sw->ncases; i++) {
        for (int k = 0; k < sw->cases[i].nov; k++)
            free(sw->cases[i].ov[k]);
        free(sw->cases[i].ov);
        free(sw->cases[i].value);
    }
    free(sw->cases);
    rr_scene_files_destroy(sw->files);
    rr_sweep_spec_free(sw->spec);
    free(sw->spec);
    free(sw);
}

static int check_names(rr_sweep *sw, rr_diag *d) {
    const rr_sweep_spec *sp = sw->spec;
    if (sp->nmetrics == 0) {
        for (int i = 0; i < rr_sweep_metric_count(); i++)
            if (rr_sweep_metric_default(i))
                sw->metric[sw->nmetrics++] = i;
    }
    for (int i = 0; i < sp->nmetrics; i++) {
        int id = rr_sweep_metric_find(sp->metrics[i]);
        if (id < 0) {
            char exp[1024];
            size_t k = (size_t)snprintf(exp, sizeof exp, "one of");
            for (int j = 0; j < rr_sweep_metric_count() && k < sizeof exp; j++)
                k += (size_t)snprintf(exp + k, sizeof exp - k, " %s", rr_sweep_metric_name(j));
            rr_diag_set(d, sp->path, sp->metric_line[i], "metrics", exp, sp->metrics[i],
                        "unknown metric");
            return RR_EPARSE;
        }
        for (int j = 0; j < sw->nmetrics; j++)
            if (sw->metric[j] == id) {
                rr_diag_set(d, sp->path, sp->metric_line[i], "metrics", "each metric once",
                            sp->metrics[i], "given twice");
                return RR_EPARSE;
            }
        sw->metric[sw->nmetrics++] = id;
    }
    if (sp->has_search && rr_sweep_criterion_find(sp->search.criterion) < 0) {
        rr_diag_set(d, sp->path, sp->search.criterion_line, "search.criterion",
                    "rcf_below_zero, two_wheel_lift, spinout or wheel_lift", sp->search.criterion,
                    "unknown criterion");
        return RR_EPARSE;
    }
    return RR_OK;
}

#define RR_SWEEP_MAX_CASES 10000000L

int rr_sweep_create(const char *path, rr_sweep **out, rr_diag *d) {
    RR_ASSERT(path && out);
    *out = NULL;
    rr_sweep *sw = calloc(1, sizeof *sw);
    if (!sw || !(sw->spec = calloc(1, sizeof *sw->spec)) ||
        !(sw->files = rr_scene_files_create())) {
        if (sw)
            free(sw->spec);
        free(sw);
        return RR_ENOMEM;
    }
    int st = rr_sweep_spec_load(path, sw->spec, d);
    if (st == RR_OK)
        st = check_names(sw, d);
    rr_sweep_spec *sp = sw->spec;
    long total = 1;
    for (int i = 0; st == RR_OK && i < sp->ndims; i++) {
        if (sp->dims[i].kind == RR_SWEEP_SAMPLE)
            st = fill_sample(&sp->dims[i]);
        total *= sp->dims[i].nrows;
        if (total > RR_SWEEP_MAX_CASES) {
            rr_diag_set(d, sp->path, sp->dims[i].line, NULL, "at most 10000000 cases", NULL,
                        "the product of the dimensions is larger");
            st = RR_ERANGE;
        }
        for (int k = 0; k < sp->dims[i].nkeys; k++)
            sw->col[sw->ncols++] = sp->dims[i].keys[k];
    }
    if (st == RR_OK) {
        sw->ncases = (int)total;
        sw->cases = calloc((size_t)total, sizeof *sw->cases);
        if (!sw->cases)
            st = RR_ENOMEM;
    }
    /* case c: digits of c in the mixed radix of the dimensions, the last fastest */
    for (long c = 0; st == RR_OK && c < total; c++) {
        rr_sweep_case *cs = &sw->cases[c];
        cs->index = (int)c;
        cs->ov = calloc((size_t)(sw->ncols ? sw->ncols : 1), sizeof *cs->ov);
        cs->value = calloc((size_t)(sw->ncols ? sw->ncols : 1), sizeof *cs->value);
        if (!cs->ov || !cs->value) {
            st = RR_ENOMEM;
            break;
        }
        long rest = c;
        int row[RR_SWEEP_MAX_KEYS];
        for (int i = sp->ndims - 1; i >= 0; i--) {
            row[i] = (int)(rest % sp->dims[i].nrows);
            rest /= sp->dims[i].nrows;
        }
        int col = 0;
        for (int i = 0; i < sp->ndims && st == RR_OK; i++) {
            const rr_sweep_dim *dm = &sp->dims[i];
            for (int k = 0; k < dm->nkeys; k++, col++) {
                const char *text = dm->cell[(size_t)row[i] * (size_t)dm->nkeys + (size_t)k];
                cs->value[col] = text;
                if (!text)
                    continue;
                size_t len = strlen(dm->keys[k]) + strlen(text) + 2;
                char *ov = malloc(len);
                if (!ov) {
                    st = RR_ENOMEM;
                    break;
                }
                snprintf(ov, len, "%s=%s", dm->keys[k], text);
                cs->ov[cs->nov++] = ov;
            }
        }
    }
    if (st != RR_OK) {
        rr_sweep_destroy(sw);
        return st;
    }
    *out = sw;
    return RR_OK;
}

/* where a case's value of key was written (sweep file line), 0 if the case does not set it */
int rr_sweep_value_line(const rr_sweep *sw, const rr_sweep_case *cs, const char *key) {
    const rr_sweep_spec *sp = sw->spec;
    long rest = cs->index;
    int row[RR_SWEEP_MAX_KEYS];
    for (int i = sp->ndims - 1; i >= 0; i--) {
        row[i] = (int)(rest % sp->dims[i].nrows);
        rest /= sp->dims[i].nrows;
    }
    for (int i = 0; i < sp->ndims; i++) {
        const rr_sweep_dim *dm = &sp->dims[i];
        for (int k = 0; k < dm->nkeys; k++)
            if (!strcmp(dm->keys[k], key)) {
                size_t j = (size_t)row[i] * (size_t)dm->nkeys + (size_t)k;
                return dm->cell[j] ? dm->cell_line[j] : 0;
            }
    }
    return 0;
}
