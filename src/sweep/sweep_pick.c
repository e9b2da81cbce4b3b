/* sweep_pick.c - cases of a finished sweep chosen for a video (rollreplay sweep render): the
 * selection (worst:N = lowest min RCF, boundary:N = min RCF closest to 0, or explicit indices)
 * read from results.csv and sweep.json, a label per case from its varied values, and a trajectory
 * per case: the one the sweep kept (--keep), or the case simulated again from its overrides
 * after its input hash is computed anew and found equal to the recorded one (so a video never
 * shows a case whose base scene or tyre file changed since the sweep ran). No GL: the drawing is
 * rr_replay's. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <json-c/json.h>

#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_sweep.h"
#include "sweep_internal.h"

static json_object *get(json_object *o, const char *key) {
    json_object *v = NULL;
    return o && json_object_object_get_ex(o, key, &v) ? v : NULL;
}

static const char *get_str(json_object *o, const char *key) {
    json_object *v = get(o, key);
    return v && json_object_is_type(v, json_type_string) ? json_object_get_string(v) : NULL;
}

static int is_file(const char *p) {
    struct stat sb;
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* the selection text: worst:N, boundary:N or I,J,... (at most max) */
static int parse_selection(const char *sel, int max, int *kind, int *n, int *idx, rr_diag *d) {
    const char *colon = strchr(sel, ':');
    char expect[160];
    snprintf(expect, sizeof expect, "worst:N, boundary:N (N from 1 to %d) or case indices I,J,...",
             max);
    if (colon) {
        size_t l = (size_t)(colon - sel);
        *kind = l == 5 && !strncmp(sel, "worst", 5)      ? 1
                : l == 8 && !strncmp(sel, "boundary", 8) ? 2
                                                         : 0;
        if (!*kind || rr_parse_int(colon + 1, 1, max, n) != RR_OK) {
            rr_diag_set(d, "--cases", 0, NULL, expect, sel, NULL);
            return RR_EINVAL;
        }
        return RR_OK;
    }
    *kind = 0;
    *n = 0;
    char buf[512];
    snprintf(buf, sizeof buf, "%s", sel);
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        int v;
        if (*n >= max || rr_parse_int(tok, 0, 1 << 30, &v) != RR_OK) {
            rr_diag_set(d, "--cases", 0, NULL, expect, sel, NULL);
            return RR_EINVAL;
        }
        for (int k = 0; k < *n; k++)
            if (idx[k] == v) {
                rr_diag_set(d, "--cases", 0, NULL, "each case once", sel, "case %d twice", v);
                return RR_EINVAL;
            }
        idx[(*n)++] = v;
    }
    if (*n == 0) {
        rr_diag_set(d, "--cases", 0, NULL, expect, sel, NULL);
        return RR_EINVAL;
    }
    return RR_OK;
}

typedef struct ranked {
    int row;
    double key;
} ranked;

static int cmp_ranked(const void *a, const void *b) {
    const ranked *x = a, *y = b;
    if (x->key != y->key)
        return x->key < y->key ? -1 : 1;
    return x->row - y->row;
}

/* the tile label: "#12 amplitude_deg=200 speed_kmh=70" (the last part of each key, so that
 * labels fit a tile; the HUD shows the RCF) */
static void make_label(const rr_table *t, int row, char *out, size_t n) {
    size_t k = (size_t)snprintf(out, n, "#%s", rr_table_text(t, row, rr_table_find(t, "index")));
    for (int c = t->key_col; c < t->key_col + t->n_keys && k < n; c++) {
        const char *name = t->col[c], *dot = strrchr(name, '.');
        k += (size_t)snprintf(out + k, n - k, " %s=%s", dot ? dot + 1 : name,
                              rr_table_text(t, row, c));
    }
}

int rr_sweep_pick_cases(const char *dir, const char *selection, rr_sweep_pick *p, rr_diag *d) {
    RR_ASSERT(dir && selection && p);
    memset(p, 0, sizeof *p);
    snprintf(p->dir, sizeof p->dir, "%s", dir);
    snprintf(p->selection, sizeof p->selection, "%s", selection);
    int kind, n, idx[RR_SWEEP_PICK_MAX];
    int st = parse_selection(selection, RR_SWEEP_PICK_MAX, &kind, &n, idx, d);
    if (st != RR_OK)
        return st;
    char path[1200];
    if ((st = rr_sweep_dir_path(path, sizeof path, dir, "sweep.json", d)))
        return st;
    if (!is_file(path)) {
        rr_diag_set(d, path, 0, NULL, "a sweep directory (sweep.json, results.csv)", "no such file",
                    NULL);
        return RR_ENOTFOUND;
    }
    json_object *root = json_object_from_file(path);
    json_object *cases = get(root, "cases");
    const char *name = get_str(get(root, "sweep"), "name"),
               *sha = get_str(get(root, "sweep"), "sha256");
    if (!root || !cases || !json_object_is_type(cases, json_type_array) || !name || !sha) {
        rr_diag_set(d, path, 0, NULL, "sweep.json as rollreplay sweep writes it", "another file",
                    NULL);
        json_object_put(root);
        return RR_EPARSE;
    }
    snprintf(p->name, sizeof p->name, "%s", name);
    snprintf(p->spec_sha256, sizeof p->spec_sha256, "%s", sha);
    json_object_put(root);

    rr_table t;
    if ((st = rr_sweep_dir_path(path, sizeof path, dir, "results.csv", d)) ||
        (st = rr_table_read(path, &t, d)))
        return st;
    const int ci = rr_table_find(&t, "index"), ch = rr_table_find(&t, "input_hash"),
              cr = rr_table_find(&t, "min_rcf");
    int rows[RR_SWEEP_PICK_MAX], nrows = 0;
    if (ci < 0 || ch < 0 || (kind && cr < 0)) {
        rr_diag_set(d, path, 0, kind && cr < 0 ? "min_rcf" : "input_hash",
                    "a results table with index, input_hash and min_rcf", "no such column", NULL);
        st = RR_EPARSE;
        goto done;
    }
    if (kind) {
        ranked *rk = malloc((size_t)t.nrows * sizeof *rk + 1);
        if (!rk) {
            st = RR_ENOMEM;
            goto done;
        }
        int m = 0;
        for (int r = 0; r < t.nrows; r++) {
            double v = rr_table_num(&t, r, cr);
            if (isfinite(v))
                rk[m++] = (ranked){r, kind == 1 ? v : fabs(v)};
        }
        qsort(rk, (size_t)m, sizeof *rk, cmp_ranked);
        for (int k = 0; k < m && k < n; k++)
            rows[nrows++] = rk[k].row;
        free(rk);
        if (nrows == 0) {
            rr_diag_set(d, path, 0, "min_rcf", "cases with a min RCF", "none", NULL);
            st = RR_EINVAL;
            goto done;
        }
    } else {
        for (int k = 0; k < n; k++) {
            int found = -1;
            for (int r = 0; r < t.nrows && found < 0; r++)
                if (rr_table_num(&t, r, ci) == idx[k])
                    found = r;
            if (found < 0) {
                char what[64];
                snprintf(what, sizeof what, "case %d", idx[k]);
                char exp[64];
                snprintf(exp, sizeof exp, "a case index from 0 to %d", t.nrows - 1);
                rr_diag_set(d, "--cases", 0, NULL, exp, what, NULL);
                st = RR_ENOTFOUND;
                goto done;
            }
            rows[nrows++] = found;
        }
    }
    for (int k = 0; k < nrows; k++) {
        rr_sweep_pick_case *c = &p->c[p->n++];
        c->index = (int)rr_table_num(&t, rows[k], ci);
        snprintf(c->hash, sizeof c->hash, "%s", rr_table_text(&t, rows[k], ch));
        c->min_rcf = cr >= 0 ? rr_table_num(&t, rows[k], cr) : NAN;
        make_label(&t, rows[k], c->label, sizeof c->label);
    }
done:
    rr_table_free(&t);
    return st;
}

/* the value the searched key had in the run a case's summary reports: the threshold, else the
 * last evaluation (not_reached: the range's end) */
static int search_value(json_object *summary, double *v) {
    json_object *s = get(get(summary, "case"), "search");
    json_object *th = get(s, "threshold");
    if (th &&
        (json_object_is_type(th, json_type_double) || json_object_is_type(th, json_type_int))) {
        *v = json_object_get_double(th);
        return 1;
    }
    json_object *ev = get(s, "evaluations");
    size_t n = ev && json_object_is_type(ev, json_type_array) ? json_object_array_length(ev) : 0;
    if (n == 0)
        return 0;
    json_object *last = get(json_object_array_get_idx(ev, n - 1), "value");
    if (!last)
        return 0;
    *v = json_object_get_double(last);
    return 1;
}

int rr_sweep_pick_trajectories(rr_sweep_pick *p, const char *work_dir, rr_diag *d) {
    RR_ASSERT(p && work_dir);
    char path[1200];
    int st;
    if ((st = rr_sweep_dir_path(path, sizeof path, p->dir, "sweep.json", d)))
        return st;
    json_object *root = json_object_from_file(path);
    json_object *cases = get(root, "cases"), *search = get(root, "search");
    const char *base = get_str(get(root, "sweep"), "base");
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_run_result *res = calloc(1, sizeof *res);
    rr_traj tr;
    rr_traj_init_empty(&tr);
    st = RR_ENOMEM;
    if (!sc || !res)
        goto done;
    if (!cases || !base) {
        rr_diag_set(d, path, 0, NULL, "sweep.json as rollreplay sweep writes it", "another file",
                    NULL);
        st = RR_EPARSE;
        goto done;
    }
    char extra[512] = "";
    if (search && json_object_is_type(search, json_type_object))
        rr_sweep_search_extra(get_str(search, "key"), json_object_get_double(get(search, "from")),
                              json_object_get_double(get(search, "to")),
                              json_object_get_double(get(search, "tol")),
                              get_str(search, "criterion"), extra, sizeof extra);
    st = RR_OK;
    for (int k = 0; k < p->n && st == RR_OK; k++) {
        rr_sweep_pick_case *c = &p->c[k];
        char kept[1200];
        if ((st = rr_sweep_case_path(kept, sizeof kept, p->dir, c->hash, "trajectory.csv", d)))
            break;
        if (is_file(kept)) {
            snprintf(c->trajectory, sizeof c->trajectory, "%s", kept);
            c->resimulated = 0;
            continue;
        }
        /* simulated again: the case's overrides from sweep.json, its hash checked first */
        json_object *cj = json_object_array_get_idx(cases, (size_t)c->index);
        json_object *ov = get(cj, "overrides");
        const char *h = get_str(cj, "input_hash");
        if (!cj || !ov || !h || strcmp(h, c->hash)) {
            rr_diag_set(d, path, 0, "cases", "the case list results.csv was made from", NULL,
                        "case %d: sweep.json and results.csv disagree (run sweep merge or the "
                        "sweep again)",
                        c->index);
            st = RR_EINVAL;
            break;
        }
        const char *ovs[RR_SWEEP_MAX_KEYS + 1];
        char sov[RR_SWEEP_KEY_LEN + 48];
        int nov = 0;
        for (size_t i = 0; i < json_object_array_length(ov) && nov < RR_SWEEP_MAX_KEYS; i++)
            ovs[nov++] = json_object_get_string(json_object_array_get_idx(ov, i));
        rr_diag ld;
        rr_diag_clear(&ld);
        rr_scene_free(sc);
        if ((st = rr_scene_load(base, ovs, nov, sc, &ld)) != RR_OK) {
            rr_diag_set(d, ld.file, ld.line, ld.key, ld.expected, ld.found,
                        "case %d: %s (the base scene no longer loads with its overrides)", c->index,
                        ld.msg);
            break;
        }
        char now[65];
        if ((st = rr_scene_input_hash(sc, extra, now, d)) != RR_OK)
            break;
        if (strcmp(now, c->hash)) {
            rr_diag_set(d, base, 0, NULL, NULL, NULL,
                        "case %d: the inputs changed since the sweep ran (input hash now %.12s, "
                        "recorded %.12s): the base scene or a file it reads differs; run the sweep "
                        "again (--resume recomputes the changed cases) or keep trajectories",
                        c->index, now, c->hash);
            st = RR_EINVAL;
            break;
        }
        if (extra[0]) {
            /* the run the case reports is at the searched key's value in its summary */
            char sp[1200];
            double v;
            json_object *sj = NULL;
            if (!(st = rr_sweep_case_path(sp, sizeof sp, p->dir, c->hash, "summary.json", d)))
                sj = rr_sweep_summary_read(sp, c->hash);
            if (st == RR_OK && (!sj || !search_value(sj, &v))) {
                rr_diag_set(d, sp, 0, "case", "the case's summary with its search", "none", NULL);
                st = RR_ENOTFOUND;
            }
            json_object_put(sj);
            if (st != RR_OK)
                break;
            char num[40];
            rr_format_double(num, sizeof num, v);
            snprintf(sov, sizeof sov, "%s=%s", get_str(search, "key"), num);
            ovs[nov++] = sov;
            rr_scene_free(sc);
            if ((st = rr_scene_load(base, ovs, nov, sc, &ld)) != RR_OK) {
                rr_diag_set(d, ld.file, ld.line, ld.key, ld.expected, ld.found, "case %d: %s",
                            c->index, ld.msg);
                break;
            }
        }
        rr_traj_free(&tr);
        rr_traj_init_empty(&tr);
        for (int ch = 0; ch < RR_TRAJ_NCH && st == RR_OK; ch++)
            st = rr_traj_add_channel(&tr, ch);
        if (st == RR_OK)
            st = rr_scene_traj_meta(sc, &tr);
        if (st != RR_OK)
            break;
        rr_diag sd;
        st = rr_simulate(&sc->model, &sc->maneuver, &sc->sim, &tr, res, NULL, NULL, &sd);
        if (st != RR_OK && st != RR_ENONFINITE) {
            rr_diag_set(d, base, 0, NULL, NULL, NULL, "case %d: %s", c->index, sd.msg);
            break;
        }
        char cdir[1200];
        if ((st = rr_sweep_case_path(cdir, sizeof cdir, work_dir, c->hash, NULL, d)) ||
            (st = rr_mkdirs(cdir, d)) ||
            (st = rr_sweep_case_path(c->trajectory, sizeof c->trajectory, work_dir, c->hash,
                                     "trajectory.csv", d)) ||
            (st = rr_traj_write(c->trajectory, &tr, d)))
            break;
        c->resimulated = 1;
    }
done:
    rr_traj_free(&tr);
    if (sc)
        rr_scene_free(sc);
    free(sc);
    free(res);
    json_object_put(root);
    return st;
}
