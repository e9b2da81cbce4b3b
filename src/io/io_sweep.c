/* io_sweep.c - sweep files (YAML via libfyaml's document API, the scene loader's style) into an
 * rr_sweep_spec: top-level keys name, description, base, vary, zip, cases, sample, search,
 * metrics. Every varied key must be one --set accepts (rr_scene_key_check); values keep their
 * text as written so that a case is exactly "simulate BASE --set key=TEXT ...". Errors name the
 * file, the line, the key and what was expected. On failure the spec is freed and zeroed. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libfyaml.h>

#include "io_yaml.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_scene.h"

typedef struct sctx {
    rr_sweep_spec *sp;
    rr_diag *d;
    const char *file;
} sctx;

static int fail(sctx *c, int st, int line, const char *key, const char *expected, const char *found,
                const char *msg) {
    rr_diag_set(c->d, c->file, line, key, expected, found, msg ? "%s" : NULL, msg);
    return st;
}

/* a plain scalar as a finite number (rr_parse_double); RR_EPARSE otherwise */
static int num_of(struct fy_node *n, double *out) {
    char buf[128];
    if (io_yaml_text(n, buf, sizeof buf) != RR_OK || fy_node_get_style(n) != FYNS_PLAIN)
        return RR_EPARSE;
    return rr_parse_double(buf, -DBL_MAX, DBL_MAX, out) == RR_OK ? RR_OK : RR_EPARSE;
}

static int check_key(sctx *c, const char *key, int line) {
    rr_diag kd;
    rr_diag_clear(&kd);
    if (rr_scene_key_check(key, &kd) != RR_OK)
        return fail(c, RR_EPARSE, line, key, "a scene key that --set accepts", key,
                    "unknown key (see docs/scene-format.md)");
    rr_sweep_spec *sp = c->sp;
    for (int i = 0; i < sp->ndims; i++)
        for (int k = 0; k < sp->dims[i].nkeys; k++)
            if (!strcmp(sp->dims[i].keys[k], key)) {
                char msg[96];
                snprintf(msg, sizeof msg, "already varied at line %d", sp->dims[i].key_line[k]);
                return fail(c, RR_EPARSE, line, key, "each key varied once", "a second time", msg);
            }
    if (sp->has_search && !strcmp(sp->search.key, key))
        return fail(c, RR_EPARSE, line, key, "a key not also searched", "the search key", NULL);
    return RR_OK;
}

static rr_sweep_dim *new_dim(sctx *c, rr_sweep_dim_kind kind, int line) {
    rr_sweep_spec *sp = c->sp;
    if (sp->ndims >= RR_SWEEP_MAX_KEYS) {
        fail(c, RR_ERANGE, line, NULL, "at most 32 dimensions", NULL, NULL);
        return NULL;
    }
    rr_sweep_dim *dm = &sp->dims[sp->ndims++];
    memset(dm, 0, sizeof *dm);
    dm->kind = kind;
    dm->line = line;
    return dm;
}

static int total_keys(const rr_sweep_spec *sp) {
    int n = 0;
    for (int i = 0; i < sp->ndims; i++)
        n += sp->dims[i].nkeys;
    return n;
}

/* adds a key to a dimension; its column, or -1 with d filled */
static int add_key(sctx *c, rr_sweep_dim *dm, const char *key, int line) {
    if (check_key(c, key, line) != RR_OK)
        return -1;
    if (total_keys(c->sp) >= RR_SWEEP_MAX_KEYS || strlen(key) >= RR_SWEEP_KEY_LEN) {
        fail(c, RR_ERANGE, line, key, "at most 32 varied keys of < 128 characters", NULL, NULL);
        return -1;
    }
    snprintf(dm->keys[dm->nkeys], RR_SWEEP_KEY_LEN, "%s", key);
    dm->key_line[dm->nkeys] = line;
    return dm->nkeys++;
}

/* allocates nrows * nkeys empty cells */
static int alloc_cells(rr_sweep_dim *dm, int nrows) {
    size_t n = (size_t)nrows * (size_t)(dm->nkeys ? dm->nkeys : 1);
    dm->cell = calloc(n, sizeof *dm->cell);
    dm->cell_line = calloc(n, sizeof *dm->cell_line);
    if (!dm->cell || !dm->cell_line)
        return RR_ENOMEM;
    dm->nrows = nrows;
    return RR_OK;
}

static int set_cell(rr_sweep_dim *dm, int row, int k, const char *text, int line) {
    size_t i = (size_t)row * (size_t)dm->nkeys + (size_t)k;
    dm->cell[i] = strdup(text);
    dm->cell_line[i] = line;
    return dm->cell[i] ? RR_OK : RR_ENOMEM;
}

/* the values of one key: a list of scalars or {from, to, step} / {from, to, n}; returns the
 * count in *n and the texts through set_cell into column k (cells allocated here when
 * dm->cell is NULL, else the count must equal dm->nrows) */
static int value_list(sctx *c, rr_sweep_dim *dm, int k, const char *shown, struct fy_node *v,
                      int line) {
    char text[512];
    if (v && fy_node_is_sequence(v)) {
        int n = fy_node_sequence_item_count(v);
        if (n < 1)
            return fail(c, RR_EPARSE, line, shown, "a list of at least one value", "an empty list",
                        NULL);
        if (!dm->cell) {
            int st = alloc_cells(dm, n);
            if (st)
                return st;
        } else if (n != dm->nrows) {
            char found[64], exp[96];
            snprintf(found, sizeof found, "%d values", n);
            snprintf(exp, sizeof exp, "%d values (as many as the first zip key)", dm->nrows);
            return fail(c, RR_EPARSE, line, shown, exp, found, NULL);
        }
        void *it = NULL;
        struct fy_node *item;
        for (int r = 0; (item = fy_node_sequence_iterate(v, &it)); r++) {
            int il = io_yaml_line(item, line);
            if (!fy_node_is_scalar(item) || io_yaml_is_null(item) ||
                io_yaml_text(item, text, sizeof text))
                return fail(c, RR_EPARSE, il, shown, "a scalar value", io_yaml_kind(item), NULL);
            int st = set_cell(dm, r, k, text, il);
            if (st)
                return st;
        }
        return RR_OK;
    }
    if (!v || !fy_node_is_mapping(v))
        return fail(c, RR_EPARSE, line, shown, "a list or {from, to, step} / {from, to, n}",
                    io_yaml_kind(v), NULL);
    double from = 0, to = 0, step = 0, nn = 0;
    int have_from = 0, have_to = 0, have_step = 0, have_n = 0;
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(v, &it))) {
        char key[64];
        struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
        int kl = io_yaml_line(kn, line);
        char full[256];
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, shown, "from, to, step or n", io_yaml_kind(kn), NULL);
        snprintf(full, sizeof full, "%s.%s", shown, key);
        double x;
        if (num_of(val, &x) != RR_OK)
            return fail(c, RR_EPARSE, io_yaml_line(val, kl), full, "a finite number",
                        io_yaml_text(val, text, sizeof text) == RR_OK ? text : io_yaml_kind(val),
                        NULL);
        if (!strcmp(key, "from"))
            from = x, have_from = 1;
        else if (!strcmp(key, "to"))
            to = x, have_to = 1;
        else if (!strcmp(key, "step"))
            step = x, have_step = 1;
        else if (!strcmp(key, "n"))
            nn = x, have_n = 1;
        else
            return fail(c, RR_EPARSE, kl, full, "from, to, step or n", key, "unknown key");
        if (!strcmp(key, "step") && x == 0)
            return fail(c, RR_ERANGE, kl, full, "a step other than 0", "0", NULL);
        if (!strcmp(key, "n") && (x < 1 || x > 1e6 || x != floor(x)))
            return fail(c, RR_ERANGE, kl, full, "a whole number from 1 to 1000000", text, NULL);
    }
    int vl = io_yaml_line(v, line);
    if (!have_from || !have_to || have_step == have_n)
        return fail(c, RR_EPARSE, vl, shown, "from, to and exactly one of step and n", NULL, NULL);
    long count;
    if (have_step) {
        if ((to - from) * step < 0)
            return fail(c, RR_ERANGE, vl, shown, "a step with the sign of to - from", NULL, NULL);
        double span = (to - from) / step;
        if (span > 1e6)
            return fail(c, RR_ERANGE, vl, shown, "at most 1000000 values", NULL, NULL);
        count = (long)floor(span + 1e-9) + 1;
    } else {
        count = (long)nn;
    }
    if (!dm->cell) {
        int st = alloc_cells(dm, (int)count);
        if (st)
            return st;
    } else if (count != dm->nrows) {
        char found[64], exp[96];
        snprintf(found, sizeof found, "%ld values", count);
        snprintf(exp, sizeof exp, "%d values (as many as the first zip key)", dm->nrows);
        return fail(c, RR_EPARSE, vl, shown, exp, found, NULL);
    }
    for (long i = 0; i < count; i++) {
        /* each value from its index, not by accumulation; {from, to, n} ends exactly at to */
        double x = have_step        ? from + (double)i * step
                   : count == 1     ? from
                   : i == count - 1 ? to
                                    : from + (double)i * (to - from) / (double)(count - 1);
        if (have_step && fabs(x - to) <= 1e-9 * fabs(step))
            x = to; /* 0, 0.1, 0.2, 0.3 rather than 0.30000000000000004 */
        rr_format_double(text, sizeof text, x);
        int st = set_cell(dm, (int)i, k, text, vl);
        if (st)
            return st;
    }
    return RR_OK;
}

static int parse_vary(sctx *c, struct fy_node *v, int line) {
    if (!v || !fy_node_is_mapping(v))
        return fail(c, RR_EPARSE, line, "vary", "a mapping key: values", io_yaml_kind(v), NULL);
    void *it = NULL;
    struct fy_node_pair *p;
    if (!fy_node_mapping_item_count(v))
        return fail(c, RR_EPARSE, line, "vary", "at least one key", "an empty mapping", NULL);
    while ((p = fy_node_mapping_iterate(v, &it))) {
        char key[RR_SWEEP_KEY_LEN], shown[RR_SWEEP_KEY_LEN + 8];
        struct fy_node *kn = fy_node_pair_key(p);
        int kl = io_yaml_line(kn, line);
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, "vary", "a scene key", io_yaml_kind(kn), NULL);
        snprintf(shown, sizeof shown, "vary.%s", key);
        rr_sweep_dim *dm = new_dim(c, RR_SWEEP_VARY, kl);
        if (!dm)
            return RR_ERANGE;
        int k = add_key(c, dm, key, kl);
        if (k < 0)
            return RR_EPARSE;
        int st = value_list(c, dm, k, shown, fy_node_pair_value(p), kl);
        if (st)
            return st;
    }
    return RR_OK;
}

static int parse_zip(sctx *c, struct fy_node *v, int line) {
    if (!v || !fy_node_is_mapping(v) || !fy_node_mapping_item_count(v))
        return fail(c, RR_EPARSE, line, "zip", "a mapping key: values (keys varied together)",
                    io_yaml_kind(v), NULL);
    rr_sweep_dim *dm = new_dim(c, RR_SWEEP_ZIP, line);
    if (!dm)
        return RR_ERANGE;
    /* keys first (cells are sized by the first list) */
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(v, &it))) {
        char key[RR_SWEEP_KEY_LEN];
        struct fy_node *kn = fy_node_pair_key(p);
        int kl = io_yaml_line(kn, line);
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, "zip", "a scene key", io_yaml_kind(kn), NULL);
        if (add_key(c, dm, key, kl) < 0)
            return RR_EPARSE;
    }
    it = NULL;
    for (int k = 0; (p = fy_node_mapping_iterate(v, &it)); k++) {
        char shown[RR_SWEEP_KEY_LEN + 8];
        snprintf(shown, sizeof shown, "zip.%s", dm->keys[k]);
        int st = value_list(c, dm, k, shown, fy_node_pair_value(p), dm->key_line[k]);
        if (st)
            return st;
    }
    return RR_OK;
}

static int parse_cases(sctx *c, struct fy_node *v, int line) {
    if (!v || !fy_node_is_sequence(v) || !fy_node_sequence_item_count(v))
        return fail(c, RR_EPARSE, line, "cases", "a list of override maps (key: value)",
                    v && fy_node_is_sequence(v) ? "an empty list" : io_yaml_kind(v), NULL);
    rr_sweep_dim *dm = new_dim(c, RR_SWEEP_CASES, line);
    if (!dm)
        return RR_ERANGE;
    /* the keys: the union over the cases in order of first appearance */
    void *it = NULL;
    struct fy_node *item;
    while ((item = fy_node_sequence_iterate(v, &it))) {
        int il = io_yaml_line(item, line);
        if (!fy_node_is_mapping(item) || !fy_node_mapping_item_count(item))
            return fail(c, RR_EPARSE, il, "cases", "an override map key: value per case",
                        io_yaml_kind(item), NULL);
        void *it2 = NULL;
        struct fy_node_pair *p;
        while ((p = fy_node_mapping_iterate(item, &it2))) {
            char key[RR_SWEEP_KEY_LEN];
            struct fy_node *kn = fy_node_pair_key(p);
            int kl = io_yaml_line(kn, il);
            if (io_yaml_text(kn, key, sizeof key))
                return fail(c, RR_EPARSE, kl, "cases", "a scene key", io_yaml_kind(kn), NULL);
            int k;
            for (k = 0; k < dm->nkeys; k++)
                if (!strcmp(dm->keys[k], key))
                    break;
            if (k == dm->nkeys && add_key(c, dm, key, kl) < 0)
                return RR_EPARSE;
        }
    }
    int st = alloc_cells(dm, fy_node_sequence_item_count(v));
    if (st)
        return st;
    it = NULL;
    for (int r = 0; (item = fy_node_sequence_iterate(v, &it)); r++) {
        void *it2 = NULL;
        struct fy_node_pair *p;
        while ((p = fy_node_mapping_iterate(item, &it2))) {
            char key[RR_SWEEP_KEY_LEN], text[512], shown[RR_SWEEP_KEY_LEN + 24];
            struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
            if (io_yaml_text(kn, key, sizeof key) != RR_OK)
                continue; /* cannot happen: the first pass over the cases checked every key */
            int k;
            for (k = 0; k < dm->nkeys; k++)
                if (!strcmp(dm->keys[k], key))
                    break;
            int vl = io_yaml_line(val, io_yaml_line(kn, line));
            snprintf(shown, sizeof shown, "cases[%d].%s", r, key);
            if (dm->cell[(size_t)r * (size_t)dm->nkeys + (size_t)k])
                return fail(c, RR_EPARSE, vl, shown, "each key once per case", "a second time",
                            NULL);
            if (!val || !fy_node_is_scalar(val) || io_yaml_is_null(val) ||
                io_yaml_text(val, text, sizeof text))
                return fail(c, RR_EPARSE, vl, shown, "a scalar value", io_yaml_kind(val), NULL);
            if ((st = set_cell(dm, r, k, text, vl)))
                return st;
        }
    }
    return RR_OK;
}

static int parse_sample(sctx *c, struct fy_node *v, int line) {
    if (!v || !fy_node_is_mapping(v))
        return fail(c, RR_EPARSE, line, "sample", "a mapping {n, seed, ranges}", io_yaml_kind(v),
                    NULL);
    rr_sweep_dim *dm = new_dim(c, RR_SWEEP_SAMPLE, line);
    if (!dm)
        return RR_ERANGE;
    double n = -1, seed = -1;
    struct fy_node *ranges = NULL;
    int ranges_line = line;
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(v, &it))) {
        char key[64], text[128];
        struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
        int kl = io_yaml_line(kn, line);
        char full[96];
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, "sample", "n, seed or ranges", io_yaml_kind(kn), NULL);
        snprintf(full, sizeof full, "sample.%s", key);
        if (!strcmp(key, "ranges")) {
            ranges = val;
            ranges_line = kl;
            continue;
        }
        double x;
        if (strcmp(key, "n") && strcmp(key, "seed"))
            return fail(c, RR_EPARSE, kl, full, "n, seed or ranges", key, "unknown key");
        if (num_of(val, &x) != RR_OK || x != floor(x) || x < (key[0] == 'n' ? 1 : 0) ||
            x > (key[0] == 'n' ? 1e6 : 9007199254740992.0))
            return fail(c, RR_ERANGE, io_yaml_line(val, kl), full,
                        key[0] == 'n' ? "a whole number from 1 to 1000000"
                                      : "a whole number from 0 to 2^53",
                        io_yaml_text(val, text, sizeof text) == RR_OK ? text : io_yaml_kind(val),
                        NULL);
        if (key[0] == 'n')
            n = x;
        else
            seed = x;
    }
    if (n < 0 || seed < 0 || !ranges)
        return fail(c, RR_EPARSE, line, "sample", "n, seed and ranges",
                    n < 0      ? "no n"
                    : seed < 0 ? "no seed"
                               : "no ranges",
                    NULL);
    if (!fy_node_is_mapping(ranges) || !fy_node_mapping_item_count(ranges))
        return fail(c, RR_EPARSE, ranges_line, "sample.ranges", "a mapping key: {from, to}",
                    io_yaml_kind(ranges), NULL);
    it = NULL;
    while ((p = fy_node_mapping_iterate(ranges, &it))) {
        char key[RR_SWEEP_KEY_LEN], full[RR_SWEEP_KEY_LEN + 24];
        struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
        int kl = io_yaml_line(kn, ranges_line);
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, "sample.ranges", "a scene key", io_yaml_kind(kn), NULL);
        int k = add_key(c, dm, key, kl);
        if (k < 0)
            return RR_EPARSE;
        snprintf(full, sizeof full, "sample.ranges.%s", key);
        struct fy_node *f = val && fy_node_is_mapping(val)
                                ? fy_node_mapping_lookup_by_string(val, "from", 4)
                                : NULL;
        struct fy_node *t =
            val && fy_node_is_mapping(val) ? fy_node_mapping_lookup_by_string(val, "to", 2) : NULL;
        if (!f || !t || fy_node_mapping_item_count(val) != 2 || num_of(f, &dm->lo[k]) != RR_OK ||
            num_of(t, &dm->hi[k]) != RR_OK)
            return fail(c, RR_EPARSE, io_yaml_line(val, kl), full, "{from: number, to: number}",
                        io_yaml_kind(val), NULL);
        if (!(dm->lo[k] < dm->hi[k]))
            return fail(c, RR_ERANGE, io_yaml_line(val, kl), full, "from < to", NULL, NULL);
    }
    dm->seed = (uint64_t)seed;
    /* rr_sweep fills the cells (Latin hypercube); their line is the range's */
    return alloc_cells(dm, (int)n);
}

static int parse_search(sctx *c, struct fy_node *v, int line) {
    rr_sweep_spec *sp = c->sp;
    if (!v || !fy_node_is_mapping(v))
        return fail(c, RR_EPARSE, line, "search", "a mapping {key, from, to, tol, criterion}",
                    io_yaml_kind(v), NULL);
    sp->search.line = line;
    int have = 0;
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(v, &it))) {
        char key[64], text[256], full[96];
        struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
        int kl = io_yaml_line(kn, line);
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, "search", "key, from, to, tol or criterion",
                        io_yaml_kind(kn), NULL);
        snprintf(full, sizeof full, "search.%s", key);
        int vl = io_yaml_line(val, kl);
        if (!strcmp(key, "key") || !strcmp(key, "criterion")) {
            if (io_yaml_text(val, text, sizeof text) || io_yaml_is_null(val))
                return fail(c, RR_EPARSE, vl, full, "a name", io_yaml_kind(val), NULL);
            if (key[0] == 'k') {
                rr_diag kd;
                rr_diag_clear(&kd);
                if (rr_scene_key_check(text, &kd) != RR_OK || strlen(text) >= RR_SWEEP_KEY_LEN)
                    return fail(c, RR_EPARSE, vl, full, "a scene key that --set accepts", text,
                                "unknown key (see docs/scene-format.md)");
                snprintf(sp->search.key, sizeof sp->search.key, "%s", text);
                sp->search.key_line = vl;
                have |= 1;
            } else {
                snprintf(sp->search.criterion, sizeof sp->search.criterion, "%.47s", text);
                sp->search.criterion_line = vl;
                have |= 2;
            }
            continue;
        }
        double x;
        int bit = !strcmp(key, "from") ? 4 : !strcmp(key, "to") ? 8 : !strcmp(key, "tol") ? 16 : 0;
        if (!bit)
            return fail(c, RR_EPARSE, kl, full, "key, from, to, tol or criterion", key,
                        "unknown key");
        if (num_of(val, &x) != RR_OK)
            return fail(c, RR_EPARSE, vl, full, "a finite number",
                        io_yaml_text(val, text, sizeof text) == RR_OK ? text : io_yaml_kind(val),
                        NULL);
        if (bit == 4)
            sp->search.from = x;
        else if (bit == 8)
            sp->search.to = x;
        else if (!(x > 0))
            return fail(c, RR_ERANGE, vl, full, "a tolerance > 0",
                        io_yaml_text(val, text, 64) == RR_OK ? text : "", NULL);
        else
            sp->search.tol = x;
        have |= bit;
    }
    if (have != 31)
        return fail(c, RR_EPARSE, line, "search", "key, from, to, tol and criterion",
                    !(have & 1)   ? "no key"
                    : !(have & 2) ? "no criterion"
                    : !(have & 4) ? "no from"
                    : !(have & 8) ? "no to"
                                  : "no tol",
                    NULL);
    if (!(sp->search.from < sp->search.to))
        return fail(c, RR_ERANGE, line, "search", "from < to", NULL, NULL);
    for (int i = 0; i < sp->ndims; i++)
        for (int k = 0; k < sp->dims[i].nkeys; k++)
            if (!strcmp(sp->dims[i].keys[k], sp->search.key))
                return fail(c, RR_EPARSE, sp->search.key_line, "search.key",
                            "a key that is not also varied", sp->search.key, NULL);
    sp->has_search = 1;
    return RR_OK;
}

static int parse_metrics(sctx *c, struct fy_node *v, int line) {
    rr_sweep_spec *sp = c->sp;
    if (!v || !fy_node_is_sequence(v) || !fy_node_sequence_item_count(v))
        return fail(c, RR_EPARSE, line, "metrics", "a list of metric names",
                    v && fy_node_is_sequence(v) ? "an empty list" : io_yaml_kind(v), NULL);
    void *it = NULL;
    struct fy_node *item;
    while ((item = fy_node_sequence_iterate(v, &it))) {
        int il = io_yaml_line(item, line);
        if (sp->nmetrics >= RR_SWEEP_MAX_METRICS)
            return fail(c, RR_ERANGE, il, "metrics", "at most 48 metrics", NULL, NULL);
        if (io_yaml_text(item, sp->metrics[sp->nmetrics], sizeof sp->metrics[0]))
            return fail(c, RR_EPARSE, il, "metrics", "a metric name", io_yaml_kind(item), NULL);
        sp->metric_line[sp->nmetrics++] = il;
    }
    return RR_OK;
}

static int load_tree(sctx *c, struct fy_node *root) {
    rr_sweep_spec *sp = c->sp;
    struct fy_node *sample = NULL, *search = NULL;
    int sample_line = 0, search_line = 0, st = RR_OK;
    /* search first: varied keys are checked against it */
    search = fy_node_mapping_lookup_by_string(root, "search", 6);
    if (search) {
        void *it = NULL;
        struct fy_node_pair *p;
        while ((p = fy_node_mapping_iterate(root, &it)))
            if (fy_node_pair_value(p) == search)
                search_line = io_yaml_line(fy_node_pair_key(p), 0);
        if ((st = parse_search(c, search, search_line)))
            return st;
    }
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(root, &it))) {
        char key[64], text[512];
        struct fy_node *kn = fy_node_pair_key(p), *v = fy_node_pair_value(p);
        int kl = io_yaml_line(kn, 0);
        if (io_yaml_text(kn, key, sizeof key))
            return fail(c, RR_EPARSE, kl, NULL, "a top-level key", io_yaml_kind(kn), NULL);
        if (!strcmp(key, "name") || !strcmp(key, "description") || !strcmp(key, "base")) {
            if (io_yaml_text(v, text, sizeof text) || io_yaml_is_null(v))
                return fail(c, RR_EPARSE, io_yaml_line(v, kl), key, "a string", io_yaml_kind(v),
                            NULL);
            if (key[0] == 'n') {
                if (strlen(text) >= sizeof sp->name || !text[0] || strchr(text, '/') ||
                    strstr(text, ".."))
                    return fail(c, RR_EPARSE, io_yaml_line(v, kl), key,
                                "a name without / or .. (under 128 characters)", text, NULL);
                snprintf(sp->name, sizeof sp->name, "%s", text);
            } else if (key[0] == 'd') {
                snprintf(sp->description, sizeof sp->description, "%s", text);
            } else {
                char dir[512];
                rr_path_dirname(c->file, dir, sizeof dir);
                int w = text[0] == '/' || !strcmp(dir, ".")
                            ? snprintf(sp->base, sizeof sp->base, "%s", text)
                            : snprintf(sp->base, sizeof sp->base, "%s/%s", dir, text);
                if (w < 0 || (size_t)w >= sizeof sp->base)
                    return fail(c, RR_ERANGE, io_yaml_line(v, kl), key, "a shorter path", text,
                                NULL);
                sp->base_line = io_yaml_line(v, kl);
            }
        } else if (!strcmp(key, "vary")) {
            st = parse_vary(c, v, kl);
        } else if (!strcmp(key, "zip")) {
            st = parse_zip(c, v, kl);
        } else if (!strcmp(key, "cases")) {
            st = parse_cases(c, v, kl);
        } else if (!strcmp(key, "sample")) {
            sample = v;
            sample_line = kl;
        } else if (!strcmp(key, "metrics")) {
            st = parse_metrics(c, v, kl);
        } else if (strcmp(key, "search") != 0) {
            return fail(c, RR_EPARSE, kl, key,
                        "name, description, base, vary, zip, cases, sample, search or metrics", key,
                        "unknown key");
        }
        if (st)
            return st;
    }
    if (sample && (st = parse_sample(c, sample, sample_line)))
        return st;
    if (!sp->base[0])
        return fail(c, RR_EPARSE, 0, "base", "a base scene file (base: FILE)", "none", NULL);
    struct stat sb;
    if (stat(sp->base, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        rr_diag_set(c->d, c->file, sp->base_line, "base", "an existing scene file", sp->base, "%s",
                    strerror(errno ? errno : EISDIR));
        return RR_ENOTFOUND;
    }
    if (!sp->name[0])
        rr_default_name(c->file, sp->name, sizeof sp->name);
    return RR_OK;
}

int rr_sweep_spec_load(const char *path, rr_sweep_spec *sp, rr_diag *d) {
    RR_ASSERT(path && sp);
    memset(sp, 0, sizeof *sp);
    rr_diag_clear(d);
    snprintf(sp->path, sizeof sp->path, "%s", path);
    sctx c = {sp, d, sp->path};
    /* checked text only (io_yaml_read, rr_yaml_build): libfyaml must never see bad bytes */
    char *text = NULL;
    size_t len = 0;
    int st = io_yaml_read(path, "a sweep file", &text, &len, d);
    if (st == RR_OK)
        st = rr_file_sha256(path, sp->sha256, d);
    struct fy_document *fyd = NULL;
    rr_yaml_error ye;
    if (st == RR_OK && (st = rr_yaml_build(text, len, &fyd, &ye)) == RR_EPARSE)
        st = fail(&c, RR_EPARSE, ye.line, NULL, NULL, NULL,
                  ye.msg[0] ? ye.msg : "YAML syntax error");
    if (st == RR_OK)
        st = io_yaml_root_mapping(fyd, path, d);
    if (st == RR_OK)
        st = load_tree(&c, fy_document_root(fyd));
    if (fyd)
        fy_document_destroy(fyd); /* before the text it points into */
    free(text);
    if (st != RR_OK)
        rr_sweep_spec_free(sp);
    return st;
}

void rr_sweep_spec_free(rr_sweep_spec *sp) {
    if (!sp)
        return;
    for (int i = 0; i < sp->ndims && i < RR_SWEEP_MAX_KEYS; i++) {
        rr_sweep_dim *dm = &sp->dims[i];
        if (dm->cell)
            for (size_t j = 0; j < (size_t)dm->nrows * (size_t)(dm->nkeys ? dm->nkeys : 1); j++)
                free(dm->cell[j]);
        free(dm->cell);
        free(dm->cell_line);
    }
    memset(sp, 0, sizeof *sp);
}
