/* sweep_run.c - the in-process runner: input hashes of every case (scene loaded through the one
 * --set code path), the output directory rules, sweep.json, the shard's cases on worker threads,
 * resume, and the per-case threshold search.
 *
 * Each worker owns its scene, maneuver copy, result and trajectory: the simulator keeps no
 * globals, so the bytes a case writes do not depend on the thread that ran it. A case writes its
 * trajectory (if kept) and then its summary.json, each atomically; the summary is the mark of a
 * complete case (resume checks its input hash), so a killed sweep loses at most the cases in
 * flight. Cases with equal input hashes are one computation.
 *
 * Threshold search (search:): for each case, the criterion is evaluated at from and at to; if it
 * already holds at from the threshold is from ("holds_at_from"); if it does not hold at to it is
 * "not_reached" (reported, not an error); else bisection keeps [lo, hi] with the criterion false
 * at lo and true at hi until hi - lo <= tol, and the threshold is hi, the lowest value seen where
 * it holds ("found"). The criterion is assumed monotonic in the key over the range. The case's
 * summary is the run at the threshold (at to when not reached). */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "rollreplay/rr_sweep.h"
#include "sweep_internal.h"

/* ---------------------------------------------------------------- a pool of workers */
typedef struct pool pool;
typedef int (*job_fn)(pool *p, int worker, int item);

struct pool {
    pthread_mutex_t lock;
    int next, nitems, done;
    int failed_item; /* lowest failing item, -1 none */
    int fail_status;
    rr_diag fail_diag;
    job_fn fn;
    void *ctx;
    void **wstate; /* per worker */
    rr_sweep_progress_fn progress;
    void *user;
};

typedef struct warg {
    pool *p;
    int id;
} warg;

static void *worker_main(void *arg) {
    warg *w = arg;
    pool *p = w->p;
    for (;;) {
        pthread_mutex_lock(&p->lock);
        int item = p->failed_item >= 0 ? -1 : p->next < p->nitems ? p->next++ : -1;
        pthread_mutex_unlock(&p->lock);
        if (item < 0)
            break;
        int st = p->fn(p, w->id, item);
        pthread_mutex_lock(&p->lock);
        p->done++;
        if (st == RR_OK && p->progress)
            p->progress(p->user, p->done, p->nitems);
        pthread_mutex_unlock(&p->lock);
        if (st != RR_OK)
            break;
    }
    return NULL;
}

/* records a failure (the lowest item wins, so the message does not depend on timing) */
static int pool_fail(pool *p, int item, int st, const rr_diag *d) {
    pthread_mutex_lock(&p->lock);
    if (p->failed_item < 0 || item < p->failed_item) {
        p->failed_item = item;
        p->fail_status = st;
        if (d)
            p->fail_diag = *d;
    }
    pthread_mutex_unlock(&p->lock);
    return st;
}

static int pool_run(pool *p, int jobs, int nitems, rr_diag *d) {
    p->next = p->done = 0;
    p->nitems = nitems;
    p->failed_item = -1;
    p->fail_status = RR_OK;
    rr_diag_clear(&p->fail_diag);
    if (jobs > nitems)
        jobs = nitems > 0 ? nitems : 1;
    pthread_t *th = calloc((size_t)jobs, sizeof *th);
    warg *args = calloc((size_t)jobs, sizeof *args);
    if (!th || !args) {
        free(th);
        free(args);
        return RR_ENOMEM;
    }
    int started = 0;
    for (int i = 0; i < jobs; i++) {
        args[i].p = p;
        args[i].id = i;
        if (i > 0 && pthread_create(&th[i], NULL, worker_main, &args[i]) != 0)
            break;
        started = i + 1;
    }
    worker_main(&args[0]); /* the calling thread is worker 0 */
    for (int i = 1; i < started; i++)
        pthread_join(th[i], NULL);
    free(th);
    free(args);
    if (p->failed_item >= 0 && d)
        *d = p->fail_diag;
    return p->failed_item >= 0 ? p->fail_status : RR_OK;
}

/* ---------------------------------------------------------------- hashing the cases */
typedef struct hash_ctx {
    rr_sweep *sw;
    rr_scene **scene; /* per worker */
    char extra[512];
} hash_ctx;

/* a scene load failure of case cs, told where the sweep file set the value */
static void case_error(const rr_sweep *sw, const rr_sweep_case *cs, const rr_diag *ld,
                       rr_diag *out) {
    char msg[600], ovs[300] = "";
    size_t k = 0;
    for (int i = 0; i < cs->nov && k < sizeof ovs; i++)
        k += (size_t)snprintf(ovs + k, sizeof ovs - k, " --set %s", cs->ov[i]);
    snprintf(msg, sizeof msg, "%.200s%.2scase %d:%.290s", ld->msg, ld->msg[0] ? "; " : "",
             cs->index, cs->nov ? ovs : " the base scene");
    int line = !strcmp(ld->file, "--set") ? rr_sweep_value_line(sw, cs, ld->key) : -1;
    if (line >= 0)
        rr_diag_set(out, sw->spec->path, line, ld->key, ld->expected, ld->found, "%s", msg);
    else
        rr_diag_set(out, ld->file, ld->line, ld->key, ld->expected, ld->found, "%s", msg);
}

void rr_sweep_search_extra(const char *key, double from, double to, double tol,
                           const char *criterion, char *buf, size_t n) {
    snprintf(buf, n, "search key=%s from=%a to=%a tol=%a criterion=%s\n", key ? key : "", from, to,
             tol, criterion ? criterion : "");
}

static void search_extra(const rr_sweep_spec *sp, char *buf, size_t n) {
    buf[0] = '\0';
    if (sp->has_search)
        rr_sweep_search_extra(sp->search.key, sp->search.from, sp->search.to, sp->search.tol,
                              sp->search.criterion, buf, n);
}

static int hash_one(pool *p, int worker, int item) {
    hash_ctx *hc = p->ctx;
    rr_sweep *sw = hc->sw;
    rr_sweep_case *cs = &sw->cases[item];
    rr_scene *sc = hc->scene[worker];
    rr_diag ld, out;
    rr_diag_clear(&ld);
    rr_diag_clear(&out);
    int st = rr_scene_load_cached(sw->files, sw->spec->base, (const char *const *)cs->ov, cs->nov,
                                  sc, &ld);
    if (st == RR_OK && sw->spec->has_search) {
        /* the search key must take a number: try its lower end */
        char ov[RR_SWEEP_KEY_LEN + 48], num[40];
        rr_format_double(num, sizeof num, sw->spec->search.from);
        snprintf(ov, sizeof ov, "%s=%s", sw->spec->search.key, num);
        const char *ovs[RR_SWEEP_MAX_KEYS + 1];
        for (int i = 0; i < cs->nov; i++)
            ovs[i] = cs->ov[i];
        ovs[cs->nov] = ov;
        rr_scene_free(sc);
        st = rr_scene_load_cached(sw->files, sw->spec->base, ovs, cs->nov + 1, sc, &ld);
        if (st != RR_OK && !strcmp(ld.file, "--set") && !strcmp(ld.key, sw->spec->search.key)) {
            rr_diag_set(&out, sw->spec->path, sw->spec->search.line, "search", ld.expected,
                        ld.found, "%s", ld.msg);
            return pool_fail(p, item, st, &out);
        }
        rr_scene_free(sc);
        if (st == RR_OK)
            st = rr_scene_load_cached(sw->files, sw->spec->base, (const char *const *)cs->ov,
                                      cs->nov, sc, &ld);
    }
    if (st != RR_OK) {
        case_error(sw, cs, &ld, &out);
        return pool_fail(p, item, st, &out);
    }
    st = rr_scene_input_hash(sc, hc->extra, cs->hash, &ld);
    cs->memory = rr_sim_memory_estimate(&sc->sim, &cs->samples);
    rr_scene_free(sc);
    if (st != RR_OK) {
        case_error(sw, cs, &ld, &out);
        return pool_fail(p, item, st, &out);
    }
    return RR_OK;
}

int rr_sweep_hash_cases(rr_sweep *sw, int jobs, rr_diag *d) {
    RR_ASSERT(sw && jobs >= 1);
    rr_diag_clear(d);
    hash_ctx hc;
    memset(&hc, 0, sizeof hc);
    hc.sw = sw;
    search_extra(sw->spec, hc.extra, sizeof hc.extra);
    hc.scene = calloc((size_t)jobs, sizeof *hc.scene);
    int st = hc.scene ? RR_OK : RR_ENOMEM;
    for (int i = 0; st == RR_OK && i < jobs; i++)
        if (!(hc.scene[i] = calloc(1, sizeof **hc.scene)))
            st = RR_ENOMEM;
    pool p;
    memset(&p, 0, sizeof p);
    pthread_mutex_init(&p.lock, NULL);
    p.fn = hash_one;
    p.ctx = &hc;
    if (st == RR_OK)
        st = pool_run(&p, jobs, sw->ncases, d);
    pthread_mutex_destroy(&p.lock);
    for (int i = 0; hc.scene && i < jobs; i++)
        free(hc.scene[i]);
    free(hc.scene);
    sw->hashed = st == RR_OK;
    return st;
}

/* ---------------------------------------------------------------- sweep.json */
static json_object *jstr(const char *s) { return s ? json_object_new_string(s) : NULL; }

static json_object *jnum(double v) {
    char buf[40];
    rr_format_double(buf, sizeof buf, v);
    return json_object_new_double_s(v, buf);
}

static json_object *sweep_json(const rr_sweep *sw) {
    const rr_sweep_spec *sp = sw->spec;
    json_object *root = json_object_new_object();
    json_object *prog = json_object_new_object();
    json_object_object_add(prog, "name", jstr("rollreplay"));
    json_object_object_add(prog, "version", jstr(rr_version()));
    json_object_object_add(root, "program", prog);
    json_object *s = json_object_new_object();
    json_object_object_add(s, "name", jstr(sp->name));
    json_object_object_add(s, "description", jstr(sp->description));
    json_object_object_add(s, "file", jstr(sp->path));
    json_object_object_add(s, "sha256", jstr(sp->sha256));
    json_object_object_add(s, "base", jstr(sp->base));
    json_object_object_add(root, "sweep", s);
    json_object *cols = json_object_new_array();
    for (int k = 0; k < sw->ncols; k++)
        json_object_array_add(cols, jstr(sw->col[k]));
    json_object_object_add(root, "columns", cols);
    json_object *mets = json_object_new_array();
    for (int i = 0; i < sw->nmetrics; i++)
        json_object_array_add(mets, jstr(rr_sweep_metric_name(sw->metric[i])));
    json_object_object_add(root, "metrics", mets);
    json_object *search = NULL;
    if (sp->has_search) {
        search = json_object_new_object();
        json_object_object_add(search, "key", jstr(sp->search.key));
        json_object_object_add(search, "from", jnum(sp->search.from));
        json_object_object_add(search, "to", jnum(sp->search.to));
        json_object_object_add(search, "tol", jnum(sp->search.tol));
        json_object_object_add(search, "criterion", jstr(sp->search.criterion));
    }
    json_object_object_add(root, "search", search);
    json_object *cases = json_object_new_array_ext(sw->ncases);
    for (int i = 0; i < sw->ncases; i++) {
        const rr_sweep_case *cs = &sw->cases[i];
        json_object *c = json_object_new_object();
        json_object_object_add(c, "index", json_object_new_int(cs->index));
        json_object_object_add(c, "input_hash", jstr(cs->hash));
        json_object *ov = json_object_new_array();
        for (int k = 0; k < cs->nov; k++)
            json_object_array_add(ov, jstr(cs->ov[k]));
        json_object_object_add(c, "overrides", ov);
        json_object *vals = json_object_new_array();
        for (int k = 0; k < sw->ncols; k++)
            json_object_array_add(vals, jstr(cs->value[k]));
        json_object_object_add(c, "values", vals);
        json_object_array_add(cases, c);
    }
    json_object_object_add(root, "cases", cases);
    return root;
}

/* ---------------------------------------------------------------- running one case */
typedef struct wstate {
    rr_scene *sc[2]; /* [0] the current run, [1] the best so far (search) */
    rr_run_result *res[2];
    rr_traj traj[2];
    int n_sims;
    double sim_cpu_s, case_cpu_s; /* this thread's CPU time inside rr_simulate / in its cases */
} wstate;

/* CPU time of the calling thread (the simulation cost of a case, whatever else the machine runs) */
static double thread_cpu_s(void) {
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct run_ctx {
    rr_sweep *sw;
    const rr_sweep_opts *o;
    int *todo; /* case indices */
    wstate *ws;
    int criterion;
    int n_ok, n_spun, n_nonfinite, n_error;
} run_ctx;

static int prepare_traj(rr_traj *tr, int keep) {
    rr_traj_free(tr);
    rr_traj_init_empty(tr);
    for (int c = 0; keep && c < RR_TRAJ_NCH; c++)
        if (rr_traj_add_channel(tr, c) != RR_OK)
            return RR_ENOMEM;
    return RR_OK;
}

/* loads the case's scene with extra overrides and runs it into slot 0 */
static int simulate_into(run_ctx *rc, wstate *w, const rr_sweep_case *cs, const char *extra_ov,
                         int keep_traj, rr_diag *d) {
    const char *ovs[RR_SWEEP_MAX_KEYS + 1];
    int n = 0;
    for (int i = 0; i < cs->nov; i++)
        ovs[n++] = cs->ov[i];
    if (extra_ov)
        ovs[n++] = extra_ov;
    rr_scene_free(w->sc[0]);
    rr_diag ld;
    rr_diag_clear(&ld);
    int st = rr_scene_load_cached(rc->sw->files, rc->sw->spec->base, ovs, n, w->sc[0], &ld);
    if (st != RR_OK) {
        case_error(rc->sw, cs, &ld, d);
        return st;
    }
    if ((st = prepare_traj(&w->traj[0], keep_traj)) != RR_OK)
        return st;
    if (keep_traj && (st = rr_scene_traj_meta(w->sc[0], &w->traj[0])) != RR_OK)
        return st;
    rr_diag sd; /* a non-finite state or a rejected setting is in the run's result */
    double c0 = thread_cpu_s();
    st = rr_simulate(&w->sc[0]->model, &w->sc[0]->maneuver, &w->sc[0]->sim, &w->traj[0], w->res[0],
                     NULL, NULL, &sd);
    w->sim_cpu_s += thread_cpu_s() - c0;
    w->n_sims++;
    if (st == RR_ENOMEM) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "out of memory in case %d", cs->index);
        return st;
    }
    return RR_OK; /* a non-finite state or a rejected setting is the case's result */
}

static void swap_best(wstate *w) {
    rr_scene *s = w->sc[0];
    w->sc[0] = w->sc[1];
    w->sc[1] = s;
    rr_run_result *r = w->res[0];
    w->res[0] = w->res[1];
    w->res[1] = r;
    rr_traj t = w->traj[0];
    w->traj[0] = w->traj[1];
    w->traj[1] = t;
}

static int holds(const run_ctx *rc, const rr_run_result *res) {
    return rr_sweep_criterion_holds(rc->criterion, &res->metrics);
}

/* the threshold search of one case; leaves the run to report in slot 0 */
static int search_case(run_ctx *rc, wstate *w, const rr_sweep_case *cs, int keep_traj,
                       json_object *sj, rr_diag *d) {
    const rr_sweep_spec *sp = rc->sw->spec;
    json_object *evals = json_object_new_array();
    json_object_object_add(sj, "evaluations", evals);
    char ov[RR_SWEEP_KEY_LEN + 48], num[40];
    double lo = sp->search.from, hi = sp->search.to;
    const char *result = NULL;
    double threshold = NAN;
    int have_best = 0;
    for (int step = 0;; step++) {
        double x = step == 0 ? lo : step == 1 ? hi : lo + 0.5 * (hi - lo);
        rr_format_double(num, sizeof num, x);
        snprintf(ov, sizeof ov, "%s=%s", sp->search.key, num);
        int st = simulate_into(rc, w, cs, ov, keep_traj, d);
        if (st != RR_OK)
            return st;
        int h = w->res[0]->status == RR_OK && holds(rc, w->res[0]);
        json_object *e = json_object_new_object();
        json_object_object_add(e, "value", jnum(x));
        json_object_object_add(e, "status", jstr(w->res[0]->status == RR_OK ? "ok" : "failed"));
        json_object_object_add(e, "holds", json_object_new_boolean(h));
        json_object_array_add(evals, e);
        if (w->res[0]->status != RR_OK) {
            result = "failed";
            break;
        }
        if (step == 0 && h) {
            threshold = lo;
            result = "holds_at_from";
            break;
        }
        if (step == 1 && !h) {
            result = "not_reached";
            break;
        }
        if (h) {
            hi = x;
            swap_best(w); /* the best run so far moves to slot 1 */
            have_best = 1;
        } else if (step >= 2) {
            lo = x;
        }
        if (step >= 1 && hi - lo <= sp->search.tol) {
            threshold = hi;
            result = "found";
            break;
        }
    }
    if (!strcmp(result, "found") && have_best)
        swap_best(w); /* report the run at the threshold */
    json_object_object_add(sj, "result", jstr(result));
    json_object_object_add(sj, "threshold", isnan(threshold) ? NULL : jnum(threshold));
    return RR_OK;
}

static int run_one(pool *p, int worker, int item) {
    run_ctx *rc = p->ctx;
    const rr_sweep_opts *o = rc->o;
    const rr_sweep_spec *sp = rc->sw->spec;
    const rr_sweep_case *cs = &rc->sw->cases[rc->todo[item]];
    wstate *w = &rc->ws[worker];
    double c0 = thread_cpu_s();
    rr_diag d;
    rr_diag_clear(&d);
    int keep_all = o->keep == RR_SWEEP_KEEP_TRAJECTORIES;
    int record = o->keep != RR_SWEEP_KEEP_NONE;
    json_object *cj = json_object_new_object();
    json_object_object_add(cj, "input_hash", jstr(cs->hash));
    json_object *ov = json_object_new_array();
    for (int k = 0; k < cs->nov; k++)
        json_object_array_add(ov, jstr(cs->ov[k]));
    json_object_object_add(cj, "overrides", ov);
    int st;
    if (sp->has_search) {
        json_object *sj = json_object_new_object();
        json_object_object_add(sj, "key", jstr(sp->search.key));
        json_object_object_add(sj, "criterion", jstr(sp->search.criterion));
        json_object_object_add(cj, "search", sj);
        st = search_case(rc, w, cs, record, sj, &d);
    } else {
        st = simulate_into(rc, w, cs, NULL, record, &d);
    }
    char dir[1100], path[1100];
    if (st == RR_OK)
        st = rr_sweep_case_path(dir, sizeof dir, o->dir, cs->hash, NULL, &d);
    if (st == RR_OK && mkdir(dir, 0777) != 0) /* DIR/cases exists: one call, mostly */
        st = rr_mkdirs(dir, &d);
    const rr_run_result *res = w->res[0];
    int failed = res->status != RR_OK || !isnan(res->metrics.t_spinout);
    if (st == RR_OK && (keep_all || (record && failed))) {
        if (!(st = rr_sweep_case_path(path, sizeof path, o->dir, cs->hash, "trajectory.csv", &d)))
            st = rr_traj_write(path, &w->traj[0], &d);
    }
    if (st == RR_OK) {
        const char *text = json_object_to_json_string_ext(cj, JSON_C_TO_STRING_PLAIN);
        if (!(st = rr_sweep_case_path(path, sizeof path, o->dir, cs->hash, "summary.json", &d)))
            st = rr_summary_write_extra(path, w->sc[0], res, "case", text, RR_WRITE_NOSYNC, &d);
    }
    json_object_put(cj);
    w->case_cpu_s += thread_cpu_s() - c0;
    if (st != RR_OK)
        return pool_fail(p, item, st, &d);
    pthread_mutex_lock(&p->lock);
    if (res->status == RR_ENONFINITE)
        rc->n_nonfinite++;
    else if (res->status != RR_OK)
        rc->n_error++;
    else if (!isnan(res->metrics.t_spinout))
        rc->n_spun++;
    else
        rc->n_ok++;
    pthread_mutex_unlock(&p->lock);
    return RR_OK;
}

/* ---------------------------------------------------------------- the directory */
static int exists(const char *p) {
    struct stat sb;
    return stat(p, &sb) == 0;
}

static int check_dir(const rr_sweep *sw, const rr_sweep_opts *o, rr_diag *d) {
    char path[1100];
    int st = rr_sweep_dir_path(path, sizeof path, o->dir, "sweep.json", d);
    if (st)
        return st;
    char results[1100];
    if ((st = rr_sweep_dir_path(results, sizeof results, o->dir, "results.csv", d)))
        return st;
    if (!exists(path) && !exists(results))
        return RR_OK;
    if (o->resume || o->force)
        return RR_OK;
    char h[65];
    if (o->shard_n > 0 && rr_sweep_json_spec_hash(o->dir, h) && !strcmp(h, sw->spec->sha256))
        return RR_OK; /* another shard of the same sweep file */
    rr_diag_set(d, o->dir, 0, NULL, NULL, NULL,
                "a sweep already exists there (sweep.json%s); use --resume to go on with it, "
                "--force to recompute it, or -o to choose another directory",
                o->shard_n > 0 ? " of another sweep file" : "");
    return RR_EEXIST;
}

/* is case cs complete in dir (summary with its hash, and the trajectory when one is kept)? */
static int complete(const rr_sweep_case *cs, const rr_sweep_opts *o) {
    char path[1100];
    if (rr_sweep_case_path(path, sizeof path, o->dir, cs->hash, "summary.json", NULL))
        return 0;
    json_object *j = rr_sweep_summary_read(path, cs->hash);
    if (!j)
        return 0;
    int ok = 1;
    const char *status = rr_sweep_status_of(j);
    int need_traj = o->keep == RR_SWEEP_KEEP_TRAJECTORIES ||
                    (o->keep == RR_SWEEP_KEEP_FAILED && strcmp(status, "ok") != 0);
    if (need_traj &&
        (rr_sweep_case_path(path, sizeof path, o->dir, cs->hash, "trajectory.csv", NULL) ||
         !exists(path)))
        ok = 0;
    json_object_put(j);
    return ok;
}

int rr_sweep_prepare_dir(const rr_sweep *sw, const rr_sweep_opts *o, rr_diag *d) {
    RR_ASSERT(sw && o && o->dir && sw->hashed);
    int st = check_dir(sw, o, d);
    if (st)
        return st;
    char path[1100];
    if ((st = rr_mkdirs(o->dir, d)) ||
        (st = rr_sweep_dir_path(path, sizeof path, o->dir, "sweep.json", d)))
        return st;
    json_object *sj = sweep_json(sw);
    st = sj ? rr_sweep_json_write(path, sj, d) : RR_ENOMEM;
    json_object_put(sj);
    return st;
}

/* Removes the temporaries (rr_wfile_temp_parse: ".NAME.PID.HEX.tmp") that a killed writer left
 * in DIR/cases/<hash>/ (hash NULL: in DIR) of the targets in names ("a\0b\0\0"): those whose
 * writer's pid is no process of this machine any more, never this process's own or a live one
 * (a concurrent shard may be writing it). Only the directories of this shard's cases are looked
 * at, so a shard on another machine (whose pid means nothing here) is never disturbed in its own
 * cases. Returns how many were removed. */
static int remove_stale_temps(const char *dir, const char *hash, const char *names) {
    char path[1100];
    if (hash ? rr_sweep_case_path(path, sizeof path, dir, hash, NULL, NULL)
             : rr_sweep_dir_path(path, sizeof path, dir, "", NULL))
        return 0;
    DIR *dd = opendir(path);
    if (!dd)
        return 0;
    int removed = 0;
    struct dirent *e;
    while ((e = readdir(dd))) {
        char name[256], p[1400];
        long pid = 0;
        if (!rr_wfile_temp_parse(e->d_name, name, sizeof name, &pid))
            continue;
        int wanted = 0;
        for (const char *n = names; *n && !wanted; n += strlen(n) + 1)
            wanted = !strcmp(n, name);
        if (!wanted || pid <= 0 || pid == (long)getpid())
            continue;
        if (!(kill((pid_t)pid, 0) != 0 && errno == ESRCH))
            continue; /* its writer lives (or is not ours to ask): it may still rename it */
        if ((size_t)snprintf(p, sizeof p, "%s/%s", path, e->d_name) < sizeof p && unlink(p) == 0)
            removed++;
    }
    closedir(dd);
    return removed;
}

static int by_hash(const void *a, const void *b) {
    const rr_sweep_case *x = *(const rr_sweep_case *const *)a,
                        *y = *(const rr_sweep_case *const *)b;
    int c = strcmp(x->hash, y->hash);
    return c ? c : (x->index > y->index) - (x->index < y->index);
}

/* (*dup)[i] = 1 for each case of this shard whose input hash an earlier case of the shard has
 * (one computation per hash): sorted by (hash, index), every case after the first of its hash */
static int mark_duplicates(const rr_sweep *sw, const rr_sweep_opts *o, unsigned char **dup) {
    size_t n = (size_t)(sw->ncases > 0 ? sw->ncases : 1);
    *dup = calloc(n, 1);
    const rr_sweep_case **ix = calloc(n, sizeof *ix);
    if (!*dup || !ix) {
        free(*dup);
        *dup = NULL;
        free(ix);
        return RR_ENOMEM;
    }
    int m = 0;
    for (int i = 0; i < sw->ncases; i++)
        if (o->shard_n <= 0 || i % o->shard_n == o->shard_i)
            ix[m++] = &sw->cases[i];
    qsort(ix, (size_t)m, sizeof *ix, by_hash);
    for (int k = 1; k < m; k++)
        if (!strcmp(ix[k]->hash, ix[k - 1]->hash))
            (*dup)[ix[k] - sw->cases] = 1;
    free(ix);
    return RR_OK;
}

int rr_sweep_run(rr_sweep *sw, const rr_sweep_opts *o, rr_sweep_stats *stats, rr_diag *d) {
    RR_ASSERT(sw && o && o->dir && o->jobs >= 1);
    RR_ASSERT(sw->hashed);
    rr_diag_clear(d);
    double t0 = rr_clock_s();
    rr_sweep_stats local;
    rr_sweep_stats *s = stats ? stats : &local;
    memset(s, 0, sizeof *s);
    s->n_cases = sw->ncases;
    int st = rr_sweep_prepare_dir(sw, o, d);
    if (st)
        return st;

    /* this shard's cases: index % n == i; one computation per input hash */
    int *todo = calloc((size_t)(sw->ncases ? sw->ncases : 1), sizeof *todo);
    if (!todo)
        return RR_ENOMEM;
    unsigned char *dup = NULL;
    if ((st = mark_duplicates(sw, o, &dup)) != RR_OK) {
        free(todo);
        return st;
    }
    int ntodo = 0;
    for (int i = 0; i < sw->ncases; i++) {
        const rr_sweep_case *cs = &sw->cases[i];
        if (o->shard_n > 0 && i % o->shard_n != o->shard_i)
            continue;
        s->n_mine++;
        if (dup[i]) {
            s->n_reused++; /* the same input hash as an earlier case: one computation */
            continue;
        }
        if (o->resume || o->force)
            s->n_temps_removed +=
                remove_stale_temps(o->dir, cs->hash, "summary.json\0trajectory.csv\0");
        if (o->resume && !o->force && complete(cs, o)) {
            s->n_reused++;
            continue;
        }
        todo[ntodo++] = i;
    }
    free(dup);
    if (o->resume || o->force) /* sweep.json is every shard's: only a run of all cases cleans it */
        s->n_temps_removed += remove_stale_temps(
            o->dir, NULL, o->shard_n > 0 ? "results.csv\0" : "results.csv\0sweep.json\0");
    run_ctx rc;
    memset(&rc, 0, sizeof rc);
    rc.sw = sw;
    rc.o = o;
    rc.todo = todo;
    rc.criterion = sw->spec->has_search ? rr_sweep_criterion_find(sw->spec->search.criterion) : 0;
    int jobs = o->jobs < ntodo ? o->jobs : (ntodo > 0 ? ntodo : 1);
    rc.ws = calloc((size_t)jobs, sizeof *rc.ws);
    st = rc.ws ? RR_OK : RR_ENOMEM;
    for (int i = 0; st == RR_OK && i < jobs; i++) {
        for (int k = 0; k < 2; k++) {
            rc.ws[i].sc[k] = calloc(1, sizeof *rc.ws[i].sc[k]);
            rc.ws[i].res[k] = calloc(1, sizeof *rc.ws[i].res[k]);
            rr_traj_init_empty(&rc.ws[i].traj[k]);
            if (!rc.ws[i].sc[k] || !rc.ws[i].res[k])
                st = RR_ENOMEM;
        }
    }
    pool p;
    memset(&p, 0, sizeof p);
    pthread_mutex_init(&p.lock, NULL);
    p.fn = run_one;
    p.ctx = &rc;
    p.progress = o->progress;
    p.user = o->user;
    if (st == RR_OK && ntodo > 0)
        st = pool_run(&p, jobs, ntodo, d);
    s->n_run = p.done;
    pthread_mutex_destroy(&p.lock);
    for (int i = 0; rc.ws && i < jobs; i++) {
        s->n_sims += rc.ws[i].n_sims;
        s->sim_cpu_s += rc.ws[i].sim_cpu_s;
        s->case_cpu_s += rc.ws[i].case_cpu_s;
    }
    for (int i = 0; rc.ws && i < jobs; i++)
        for (int k = 0; k < 2; k++) {
            rr_scene_free(rc.ws[i].sc[k]);
            free(rc.ws[i].sc[k]);
            free(rc.ws[i].res[k]);
            rr_traj_free(&rc.ws[i].traj[k]);
        }
    free(rc.ws);
    free(todo);
    if (st == RR_OK && o->write_results) {
        rr_sweep_stats ms;
        st = rr_sweep_merge(o->dir, NULL, 0, &ms, d);
        s->n_ok = ms.n_ok;
        s->n_spun_out = ms.n_spun_out;
        s->n_non_finite = ms.n_non_finite;
        s->n_error = ms.n_error;
    } else {
        s->n_ok = rc.n_ok;
        s->n_spun_out = rc.n_spun;
        s->n_non_finite = rc.n_nonfinite;
        s->n_error = rc.n_error;
    }
    s->wall_s = rr_clock_s() - t0;
    return st;
}
