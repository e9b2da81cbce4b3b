/* plot_runs.c - runs of a figure set: locating and reading them (trajectory CSV via rr_traj_read,
 * summary.json via json-c), per-cycle statistics, the paper's "maximum error", display units,
 * and turning one figure spec into an rr_plot_figure.
 *
 * Per-cycle statistics come from summary.json when it has them (the simulator evaluates them at
 * every integration step); otherwise they are recomputed from the trajectory samples
 * (rr_plot_cycles_from_traj), and the report says which.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <json-c/json.h>
#include <libfyaml.h>

#include "plot_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_plot.h"

void rr_plot_set_init(rr_plot_set *s) {
    memset(s, 0, sizeof *s);
    s->formats = (1u << RR_PLOT_PNG) | (1u << RR_PLOT_SVG) | (1u << RR_PLOT_PDF);
    s->width_in = 6.4;
    s->height_in = 4.0;
    s->dpi = 200;
    s->font_pt = 9;
    s->grid = 1;
    s->angles_deg = -1;
    snprintf(s->output, sizeof s->output, "out/figures");
}

int rr_plot_set_preset(rr_plot_set *s, const char *name) {
    if (!strcmp(name, "single"))
        s->preset_width_in = 3.5;
    else if (!strcmp(name, "double"))
        s->preset_width_in = 7.0;
    else
        return RR_EINVAL;
    s->font_pt = 8;
    s->no_title = s->no_caption = 1;
    return RR_OK;
}

void rr_plot_set_free(rr_plot_set *s) {
    if (!s)
        return;
    for (int i = 0; i < s->n_runs; i++)
        if (s->run[i].loaded) {
            if (s->run[i].is_sweep)
                rr_table_free(&s->run[i].table);
            else
                rr_traj_free(&s->run[i].traj);
            s->run[i].loaded = 0;
        }
}

static int ends_with(const char *s, const char *suf) {
    size_t a = strlen(s), b = strlen(suf);
    return a >= b && !strcmp(s + a - b, suf);
}

static int is_dir(const char *p) {
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* a scene's name: its top-level "name:" key, else the file stem */
static void scene_name(const char *path, char *out, size_t n) {
    const char *slash = strrchr(path, '/'), *stem = slash ? slash + 1 : path;
    const char *dot = strrchr(stem, '.');
    snprintf(out, n, "%.*s", dot ? (int)(dot - stem) : (int)strlen(stem), stem);
    /* checked text only (libfyaml must never see a '%' line with a byte that is not UTF-8) */
    char *text = NULL;
    size_t len = 0;
    if (rr_text_load(path, RR_TEXT_MAX_BYTES, &text, &len, NULL) != RR_OK)
        return;
    struct fy_document *doc = NULL;
    if (rr_yaml_build(text, len, &doc, NULL) != RR_OK) {
        free(text);
        return;
    }
    struct fy_node *nm =
        fy_node_by_path(fy_document_root(doc), "/name", (size_t)-1, FYNWF_DONT_FOLLOW);
    const char *v = nm && fy_node_get_type(nm) == FYNT_SCALAR ? fy_node_get_scalar0(nm) : NULL;
    if (v && v[0])
        snprintf(out, n, "%s", v);
    fy_document_destroy(doc);
    free(text);
}

int rr_plot_set_add_run(rr_plot_set *s, const char *id, const char *path, const char *label,
                        rr_diag *d) {
    if (s->n_runs >= RR_PLOT_MAX_RUNS) {
        rr_diag_set(d, s->path, 0, "runs", "at most 32 runs", NULL, NULL);
        return RR_ERANGE;
    }
    rr_plot_run *r = &s->run[s->n_runs];
    memset(r, 0, sizeof *r);
    snprintf(r->id, sizeof r->id, "%s", id);
    snprintf(r->path, sizeof r->path, "%s", path);
    snprintf(r->label, sizeof r->label, "%s", label ? label : id);
    r->t_spinout = r->rcf_static = r->t_continuation = NAN;
    if (ends_with(path, ".csv")) {
        snprintf(r->traj_path, sizeof r->traj_path, "%s", path);
        const char *slash = strrchr(path, '/');
        snprintf(r->summary_path, sizeof r->summary_path, "%.*ssummary.json",
                 slash ? (int)(slash - path + 1) : 0, path);
    } else if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
        char name[256];
        scene_name(path, name, sizeof name);
        snprintf(r->traj_path, sizeof r->traj_path, "out/%s/trajectory.csv", name);
        snprintf(r->summary_path, sizeof r->summary_path, "out/%s/summary.json", name);
    } else {
        size_t l = strlen(path);
        const char *sep = l && path[l - 1] == '/' ? "" : "/";
        char res[1100];
        struct stat st;
        snprintf(res, sizeof res, "%.1000s%sresults.csv", path, sep);
        /* a sweep directory: its results table stands in for the trajectory */
        r->is_sweep = stat(res, &st) == 0 && S_ISREG(st.st_mode);
        snprintf(r->traj_path, sizeof r->traj_path, "%s%s%s", path, sep,
                 r->is_sweep ? "results.csv" : "trajectory.csv");
        snprintf(r->summary_path, sizeof r->summary_path, "%s%ssummary.json", path, sep);
    }
    s->n_runs++;
    return RR_OK;
}

/* ---------------------------------------------------------------- summary.json */
static double jnum(json_object *o, const char *key) {
    json_object *v;
    if (!o || !json_object_object_get_ex(o, key, &v) || !v)
        return NAN;
    enum json_type t = json_object_get_type(v);
    return (t == json_type_double || t == json_type_int) ? json_object_get_double(v) : NAN;
}

static void read_summary(rr_plot_run *r) {
    json_object *root = json_object_from_file(r->summary_path);
    if (!root)
        return;
    r->has_summary = 1;
    json_object *m = NULL, *cyc = NULL;
    if (json_object_object_get_ex(root, "metrics", &m)) {
        r->t_spinout = jnum(m, "t_spinout_s");
        r->rcf_static = jnum(m, "rcf_static");
    }
    if (json_object_object_get_ex(root, "cycles", &cyc) &&
        json_object_get_type(cyc) == json_type_array) {
        int n = (int)json_object_array_length(cyc);
        if (n > RR_MAX_CYCLES)
            n = RR_MAX_CYCLES;
        for (int i = 0; i < n; i++) {
            json_object *c = json_object_array_get_idx(cyc, (size_t)i);
            rr_cycle_stats *o = &r->cycles[i];
            o->index = (int)jnum(c, "index");
            o->t0 = jnum(c, "t0_s");
            o->t1 = jnum(c, "t1_s");
            o->min_rcf = jnum(c, "min_rcf");
            o->max_abs_ay = jnum(c, "max_abs_ay_mps2");
            o->max_cg_rise = jnum(c, "max_cg_rise_m");
            o->max_abs_phi = jnum(c, "max_abs_phi_rad");
            o->max_abs_phidd = jnum(c, "max_abs_phidd_radps2");
            o->lag_s = jnum(c, "lag_s");
            json_object *a;
            o->after_spinout =
                json_object_object_get_ex(c, "after_spinout", &a) && json_object_get_boolean(a);
        }
        r->n_cycles = n;
        if (n > 0)
            r->cycles_source = 1;
    }
    json_object_put(root);
}

/* ---------------------------------------------------------------- per-cycle statistics */
/* crossing time of channel v through zero between rows i-1 and i (linear) */
static double cross_t(const double *t, const double *v, int i) {
    double a = v[i - 1], b = v[i];
    return b != a ? t[i - 1] + (t[i] - t[i - 1]) * (0 - a) / (b - a) : t[i - 1];
}

int rr_plot_cycles_from_traj(const rr_traj *tr, double t_spinout, rr_cycle_stats *cyc,
                             int max_cycles) {
    if (!tr->present[RR_CH_t] || !tr->present[RR_CH_swa] || tr->nrows < 3)
        return -1;
    const double *t = tr->col[RR_CH_t], *sw = tr->col[RR_CH_swa];
    /* direction of the first steer: cycles start where swa crosses zero that way */
    int dir = 0, last_nz = -1;
    for (int i = 0; i < tr->nrows; i++)
        if (sw[i] != 0) {
            if (!dir)
                dir = sw[i] > 0 ? 1 : -1;
            last_nz = i;
        }
    if (!dir)
        return 0;
    /* the first two crossings give the window origin and the period; the steer's end (where it
     * returns to zero for good) how many cycles there are */
    double cross[2];
    int nc = 0;
    for (int i = 1; i < tr->nrows && nc < 2; i++)
        if (dir * sw[i - 1] <= 0 && dir * sw[i] > 0)
            cross[nc++] = cross_t(t, sw, i);
    if (nc == 0)
        return 0;
    double t_end = last_nz + 1 < tr->nrows ? t[last_nz + 1] : t[tr->nrows - 1];
    if (t_end <= cross[0])
        return 0;
    double period = nc == 2 && cross[1] < t_end ? cross[1] - cross[0] : t_end - cross[0];
    /* whole cycles, and a last one that got at least half way (the run stopped mid-cycle) */
    int n = (int)floor((t_end - cross[0]) / period + 0.5);
    if (n < 1)
        n = 1;
    if (n > max_cycles)
        n = max_cycles;
    rr_cycle_stats all[RR_MAX_CYCLES];
    rr_cycle_acc acc;
    n = rr_cycles_init(&acc, all, n, cross[0], period, dir);
    const double *rcf = tr->present[RR_CH_rcf] ? tr->col[RR_CH_rcf] : NULL;
    const double *ay = tr->present[RR_CH_ay] ? tr->col[RR_CH_ay] : NULL;
    const double *cg = tr->present[RR_CH_cgrise] ? tr->col[RR_CH_cgrise] : NULL;
    const double *phi = tr->present[RR_CH_phi] ? tr->col[RR_CH_phi] : NULL;
    const double *phidd = tr->present[RR_CH_phidd] ? tr->col[RR_CH_phidd] : NULL;
    const int n_model = rr_traj_model_rows(tr); /* the continuation is not the model */
    for (int i = 0; i < n_model; i++)
        rr_cycles_feed(&acc, all, t[i], rcf ? rcf[i] : NAN, ay ? ay[i] : NAN, cg ? cg[i] : NAN,
                       phi ? phi[i] : NAN, phidd ? phidd[i] : NAN);
    rr_cycles_finish(&acc, all, t_spinout);
    memcpy(cyc, all, (size_t)n * sizeof all[0]);
    return n;
}

double rr_plot_stat_value(const rr_cycle_stats *c, int k) {
    switch (k) {
    case RR_CYC_MIN_RCF:
        return c->min_rcf;
    case RR_CYC_MAX_ABS_AY:
        return c->max_abs_ay;
    case RR_CYC_MAX_CG_RISE:
        return c->max_cg_rise;
    case RR_CYC_MAX_ABS_PHI:
        return c->max_abs_phi;
    case RR_CYC_MAX_ABS_PHIDD:
        return c->max_abs_phidd;
    case RR_CYC_LAG:
        return c->lag_s;
    default:
        return NAN;
    }
}

const char *rr_plot_stat_unit(int k) {
    static const char *const u[RR_CYC_N] = {"m2ps2", "mps2", "m", "rad", "radps2", "s"};
    return (k >= 0 && k < RR_CYC_N) ? u[k] : "1";
}

/* ---------------------------------------------------------------- loading */
static int channel_needed(const rr_plot_set *s, int run, int ch, int *line) {
    for (int f = 0; f < s->n_figs; f++)
        for (int p = 0; p < s->fig[f].n_panels; p++) {
            const rr_plot_panel_spec *ps = &s->fig[f].panel[p];
            int uses = 0;
            for (int k = 0; k < ps->n_runs; k++)
                uses |= ps->run[k] == run;
            if (!uses || ps->kind == RR_PANEL_CYCLES || ps->kind >= RR_PANEL_SWEEP)
                continue;
            int hit = ps->kind == RR_PANEL_XY && ps->x_ch == ch;
            for (int k = 0; k < ps->n_y; k++)
                hit |= ps->y_ch[k] == ch;
            if (hit) {
                *line = ps->line;
                return 1;
            }
        }
    for (int c = 0; c < s->n_claims; c++) {
        const rr_plot_claim *cl = &s->claim[c];
        for (int k = 0; k < cl->n_runs; k++)
            if (cl->run[k] == run && cl->ch == ch) {
                *line = cl->line;
                return 1;
            }
    }
    return 0;
}

int rr_plot_set_load_runs(rr_plot_set *s, rr_diag *d) {
    const char *spec = s->path[0] ? s->path : "figures";
    for (int i = 0; i < s->n_runs; i++) {
        rr_plot_run *r = &s->run[i];
        char key[96];
        snprintf(key, sizeof key, "runs.%s", r->id);
        if (r->loaded)
            continue;
        struct stat st;
        if (stat(r->traj_path, &st) != 0) {
            rr_diag_set(d, spec, r->line, key, "an existing run (trajectory.csv)", r->traj_path,
                        "run not found%s",
                        is_dir(r->path) || ends_with(r->path, ".csv")
                            ? ""
                            : "; simulate it first (rollreplay run SCENE)");
            return RR_ENOTFOUND;
        }
        rr_diag sub;
        rr_diag_clear(&sub);
        if (r->is_sweep) {
            int rc = rr_plot_sweep_run_load(s, i, d);
            if (rc != RR_OK)
                return rc;
            continue;
        }
        int rc = rr_traj_read(r->traj_path, &r->traj, NULL, &sub);
        if (rc != RR_OK) {
            if (d)
                *d = sub;
            return rc;
        }
        r->loaded = 1;
        if (r->traj.nrows < 2) {
            rr_diag_set(d, spec, r->line, key, "a trajectory with at least two samples",
                        r->traj.nrows ? "one sample" : "an empty trajectory", "%s", r->traj_path);
            return RR_EPARSE;
        }
        for (int ch = 0; ch < RR_TRAJ_NCH; ch++) {
            int line = 0;
            if (!r->traj.present[ch] && channel_needed(s, i, ch, &line)) {
                char exp[160];
                snprintf(exp, sizeof exp, "channel %s_%s in %.100s", rr_channel_name(ch),
                         rr_channel_unit(ch), r->traj_path);
                rr_diag_set(d, spec, line, rr_channel_name(ch), exp, "a trajectory without it",
                            "run %s", r->id);
                return RR_ENOTFOUND;
            }
        }
        int plotted[RR_TRAJ_NCH], n_plotted = 0;
        for (int ch = 0; ch < RR_TRAJ_NCH; ch++) {
            int line = 0;
            if (r->traj.present[ch] && channel_needed(s, i, ch, &line))
                plotted[n_plotted++] = ch;
        }
        rr_traj_nan_report(&r->traj, plotted, n_plotted, r->nan_note, sizeof r->nan_note);
        read_summary(r);
        if (isnan(r->t_spinout) && r->traj.present[RR_CH_spun]) {
            for (int k = 0; k < r->traj.nrows; k++)
                if (r->traj.col[RR_CH_spun][k] >= 0.5) {
                    r->t_spinout = r->traj.col[RR_CH_t][k];
                    break;
                }
        }
        {
            int nm = rr_traj_model_rows(&r->traj);
            if (nm < r->traj.nrows)
                r->t_continuation = r->traj.col[RR_CH_t][nm];
        }
        if (isnan(r->rcf_static))
            rr_traj_meta_get_num(&r->traj, RR_META_rcf_static, &r->rcf_static);
        const char *man = rr_traj_meta_get_str(&r->traj, RR_META_maneuver);
        if (r->cycles_source == 0 && (!man[0] || !strcmp(man, "sine"))) {
            int n = rr_plot_cycles_from_traj(&r->traj, r->t_spinout, r->cycles, RR_MAX_CYCLES);
            if (n > 0) {
                r->n_cycles = n;
                r->cycles_source = 2;
            }
        }
    }
    /* a cycles panel needs cycles */
    for (int f = 0; f < s->n_figs; f++)
        for (int p = 0; p < s->fig[f].n_panels; p++) {
            const rr_plot_panel_spec *ps = &s->fig[f].panel[p];
            if (ps->kind != RR_PANEL_CYCLES)
                continue;
            for (int k = 0; k < ps->n_runs; k++)
                if (s->run[ps->run[k]].n_cycles == 0) {
                    rr_diag_set(d, spec, ps->line, "panels.cycles",
                                "a sine run with whole steering cycles", "no cycles", "run %s",
                                s->run[ps->run[k]].id);
                    return RR_EPARSE;
                }
        }
    return RR_OK;
}

double rr_plot_runs_spinout(const rr_plot_set *s, const int *runs, int n) {
    double t = NAN;
    for (int k = 0; k < n; k++) {
        double v = s->run[runs[k]].t_spinout;
        if (isfinite(v) && !(v >= t))
            t = v;
    }
    return t;
}

int rr_plot_set_angles(const rr_plot_set *s) {
    if (s->angles_deg >= 0)
        return s->angles_deg;
    for (int i = 0; i < s->n_runs; i++) {
        if (s->run[i].loaded && rr_traj_meta_get(&s->run[i].traj, rr_meta_name(RR_META_angles)))
            return rr_traj_angles_deg(&s->run[i].traj);
    }
    return 1;
}

/* ---------------------------------------------------------------- maximum error */
/* channel ch of tr at time t, linear; *hint walks forward with monotone t */
static double interp(const rr_traj *tr, int ch, double t, int *hint) {
    const double *tt = tr->col[RR_CH_t], *v = tr->col[ch];
    int n = tr->nrows, i = *hint;
    if (t <= tt[0])
        return v[0];
    if (t >= tt[n - 1])
        return v[n - 1];
    while (i + 1 < n && tt[i + 1] < t)
        i++;
    while (i > 0 && tt[i] > t)
        i--;
    *hint = i;
    double f = tt[i + 1] > tt[i] ? (t - tt[i]) / (tt[i + 1] - tt[i]) : 0;
    return v[i] + f * (v[i + 1] - v[i]);
}

int rr_plot_max_error(const rr_traj *a, const rr_traj *b, int ch, double t_end, rr_plot_error *e) {
    memset(e, 0, sizeof *e);
    e->peak = e->pointwise = NAN;
    if (ch < 0 || ch >= RR_TRAJ_NCH || !a->present[ch] || !b->present[ch] || !a->present[RR_CH_t] ||
        !b->present[RR_CH_t])
        return RR_ENOTFOUND;
    if (a->nrows < 1 || b->nrows < 1)
        return RR_ERANGE;
    const double *ta = a->col[RR_CH_t], *tb = b->col[RR_CH_t];
    /* model rows only: the roll-plane continuation is not compared (docs/rollover.md) */
    const int nma = rr_traj_model_rows(a), nmb = rr_traj_model_rows(b);
    if (nma < 1 || nmb < 1)
        return RR_ERANGE;
    double t_last = fmin(ta[nma - 1], tb[nmb - 1]);
    double tc = isfinite(t_end) ? fmin(t_end, t_last) : t_last;
    double ma = 0, mb = 0, md = 0;
    int hint = 0, na = 0;
    for (int i = 0; i < b->nrows && tb[i] <= tc; i++)
        mb = fmax(mb, fabs(b->col[ch][i]));
    for (int i = 0; i < a->nrows && ta[i] <= tc; i++, na++) {
        double va = a->col[ch][i];
        ma = fmax(ma, fabs(va));
        md = fmax(md, fabs(va - interp(b, ch, ta[i], &hint)));
    }
    e->max_a = ma;
    e->max_b = mb;
    e->t_cmp = tc;
    if (na == 0 || !(mb > 0))
        return RR_ERANGE;
    e->peak = (ma - mb) / mb;
    e->pointwise = md / mb;
    return RR_OK;
}

/* ---------------------------------------------------------------- display units */
double rr_plot_display_unit(const char *u, int angles_deg, const char *want, char *out, size_t n) {
    const int deg = angles_deg != 0;
    const char *w = want ? want : "";
    double f = 1;
    const char *name = u;
    if (!strcmp(u, "rad")) {
        name = rr_angle_unit(deg);
        f = rr_angle_scale(deg);
    } else if (!strcmp(u, "radps")) {
        name = deg ? "deg/s" : "rad/s";
        f = rr_angle_scale(deg);
    } else if (!strcmp(u, "radps2")) {
        name = deg ? "deg/s\xc2\xb2" : "rad/s\xc2\xb2";
        f = rr_angle_scale(deg);
    } else if (!strcmp(u, "mps2")) {
        name = "m/s\xc2\xb2";
        if (!strcmp(w, "g")) {
            name = "g";
            f = 1 / RR_G;
        }
    } else if (!strcmp(u, "mps")) {
        name = "m/s";
        if (!strcmp(w, "km/h")) {
            name = "km/h";
            f = 3.6;
        }
    } else if (!strcmp(u, "m")) {
        name = "m";
        if (!strcmp(w, "mm")) {
            name = "mm";
            f = 1000;
        }
    } else if (!strcmp(u, "m2ps2")) {
        name = "m\xc2\xb2/s\xc2\xb2";
    } else if (!strcmp(u, "n")) {
        name = "N";
    } else if (!strcmp(u, "nm")) {
        name = "N\xc2\xb7m";
    } else if (!strcmp(u, "1")) {
        name = "";
    }
    snprintf(out, n, "%s", name);
    return f;
}

/* ---------------------------------------------------------------- building a figure */
static const struct {
    const char *ch, *label, *unit; /* unit: preferred display unit ("" = default) */
} nice[] = {
    {"t", "Time", ""},
    {"swa", "Hand-wheel angle", ""},
    {"delta1", "Steer angle, left front", ""},
    {"ay", "Lateral acceleration a_y", ""},
    {"phi", "Roll angle \xcf\x86", ""},
    {"p", "Roll rate p", ""},
    {"phidd", "Roll acceleration", ""},
    {"r", "Yaw rate r", ""},
    {"beta", "Body slip angle \xce\xb2", ""},
    {"v", "Lateral velocity v", ""},
    {"rcf", "RCF", ""},
    {"cgrise", "CG vertical displacement", "mm"},
    {"zs", "Roll-axis heave z_s", "mm"},
    {"zu1", "Unsprung displacement z_u1", "mm"},
    {"zu2", "Unsprung displacement z_u2", "mm"},
    {"zu3", "Unsprung displacement z_u3", "mm"},
    {"zu4", "Unsprung displacement z_u4", "mm"},
    {"alpha1", "Front tyre slip angle (LF)", ""},
    {"alpha2", "Front tyre slip angle (RF)", ""},
    {"alpha3", "Rear tyre slip angle (LR)", ""},
    {"alpha4", "Rear tyre slip angle (RR)", ""},
    {"ltr", "Load transfer ratio", ""},
};

static const char *chan_label(int ch, const char **unit_pref) {
    const char *name = rr_channel_name(ch);
    for (size_t i = 0; i < sizeof nice / sizeof nice[0]; i++)
        if (!strcmp(nice[i].ch, name)) {
            if (unit_pref)
                *unit_pref = nice[i].unit;
            return nice[i].label;
        }
    if (unit_pref)
        *unit_pref = "";
    return rr_channel_doc(ch);
}

static const char *const stat_label[RR_CYC_N] = {
    "Min RCF per cycle",        "Max |a_y| per cycle",       "Max CG rise per cycle",
    "Max |\xcf\x86| per cycle", "Max |roll acc.| per cycle", "Time lag per cycle"};

size_t rr_plot_fig_scratch_len(const rr_plot_set *s, int k) {
    size_t n = 0;
    const rr_plot_fig_spec *fs = &s->fig[k];
    for (int p = 0; p < fs->n_panels; p++) {
        const rr_plot_panel_spec *ps = &fs->panel[p];
        for (int r = 0; r < ps->n_runs; r++) {
            const rr_plot_run *run = &s->run[ps->run[r]];
            if (ps->kind >= RR_PANEL_SWEEP)
                n += rr_plot_sweep_panel_len(&run->table, ps);
            else if (ps->kind == RR_PANEL_CYCLES)
                n += 2 * RR_MAX_CYCLES;
            else
                n += 2 * (size_t)run->traj.nrows * (size_t)ps->n_y;
        }
    }
    return n;
}

static void label_with_unit(char *out, size_t n, const char *label, const char *unit) {
    if (unit[0])
        snprintf(out, n, "%s (%s)", label, unit);
    else
        snprintf(out, n, "%s", label);
}

/* one shaded span from the earliest spin-out of the panel's runs; its note names each run that
 * spun out and when (time, or the first cycle that ends after it) */
static void add_spinout_spans(const rr_plot_set *s, const rr_plot_panel_spec *ps, rr_plot_panel *p,
                              int cycles) {
    double x0 = INFINITY;
    char note[200] = "";
    size_t k = 0;
    for (int r = 0; r < ps->n_runs; r++) {
        const rr_plot_run *run = &s->run[ps->run[r]];
        double x = NAN;
        if (!cycles) {
            x = run->t_spinout;
        } else {
            for (int c = 0; c < run->n_cycles; c++)
                if (run->cycles[c].after_spinout) {
                    x = run->cycles[c].index - 0.5;
                    break;
                }
        }
        if (!isfinite(x))
            continue;
        x0 = fmin(x0, x);
        if (k < sizeof note) {
            int w = cycles ? snprintf(note + k, sizeof note - k, "%s%s from cycle %d",
                                      k ? ", " : "", run->label, (int)(x + 0.5))
                           : snprintf(note + k, sizeof note - k, "%s%s %.2f s", k ? ", " : "",
                                      run->label, x);
            if (w > 0)
                k += (size_t)w;
        }
    }
    if (!isfinite(x0) || p->n_spans >= RR_PLOT_MAX_SPANS)
        return;
    rr_plot_span *sp = &p->spans[p->n_spans++];
    sp->x0 = x0;
    sp->x1 = INFINITY;
    /* the note names every run (the drawing wraps it; nothing is cut); where it would fill the
     * panel the short form is drawn and the caption names the runs */
    snprintf(sp->label, sizeof sp->label, "after spin-out (%s): not physical", note);
    if (cycles)
        snprintf(sp->short_label, sizeof sp->short_label,
                 "after spin-out (first from cycle %d): not physical", (int)(x0 + 0.5));
    else
        snprintf(sp->short_label, sizeof sp->short_label,
                 "after spin-out (first at %.2f s): not physical", x0);
}

/* one shaded span from the earliest start of a roll-plane continuation among the panel's runs
 * (model.after_rollover: tip): it is drawn for the picture, it is not the 9-DOF model */
static void add_continuation_span(const rr_plot_set *s, const rr_plot_panel_spec *ps,
                                  rr_plot_panel *p) {
    double x0 = INFINITY;
    char note[200] = "";
    size_t k = 0;
    for (int r = 0; r < ps->n_runs; r++) {
        const rr_plot_run *run = &s->run[ps->run[r]];
        double x = run->t_continuation;
        if (!isfinite(x))
            continue;
        x0 = fmin(x0, x);
        if (k < sizeof note) {
            int w =
                snprintf(note + k, sizeof note - k, "%s%s %.2f s", k ? ", " : "", run->label, x);
            if (w > 0)
                k += (size_t)w;
        }
    }
    if (!isfinite(x0) || p->n_spans >= RR_PLOT_MAX_SPANS)
        return;
    rr_plot_span *sp = &p->spans[p->n_spans++];
    sp->x0 = x0;
    sp->x1 = INFINITY;
    snprintf(sp->label, sizeof sp->label,
             "after the tip-over (%s): roll-plane continuation, not the 9-DOF model", note);
    snprintf(sp->short_label, sizeof sp->short_label,
             "roll-plane continuation (from %.2f s): not the 9-DOF model", x0);
}

int rr_plot_fig_build(const rr_plot_set *s, int k, rr_plot_figure *f, double *scratch, rr_diag *d) {
    const rr_plot_fig_spec *fs = &s->fig[k];
    const int deg = rr_plot_set_angles(s);
    rr_plot_figure_init(f);
    f->width_in = fs->width_in > 0 ? fs->width_in : s->width_in;
    f->height_in = fs->height_in > 0 ? fs->height_in : s->height_in;
    if (s->preset_width_in > 0) {
        f->height_in *= s->preset_width_in / f->width_in;
        f->width_in = s->preset_width_in;
    }
    f->dpi = s->dpi;
    f->max_pixels = s->max_pixels;
    f->font_pt = s->font_pt;
    snprintf(f->font_family, sizeof f->font_family, "%s", s->font_family);
    f->legend_pos = s->legend_pos;
    f->svg_text = s->svg_text;
    f->grow_height = s->preset_width_in > 0;
    f->n_panels = fs->n_panels;
    snprintf(f->title, sizeof f->title, "%s", fs->title);
    size_t used = 0;
    int any_spin = 0, any_cont = 0;
    rr_plot_error err = {0};
    int have_err = 0;
    double t_cmp = NAN;
    if (fs->compare) {
        const rr_plot_panel_spec *p0 = &fs->panel[0];
        t_cmp = rr_plot_runs_spinout(s, p0->run, 2);
        have_err =
            rr_plot_max_error(&s->run[p0->run[0]].traj, &s->run[p0->run[1]].traj, p0->y_ch[0],
                              isfinite(t_cmp) ? t_cmp : INFINITY, &err) == RR_OK;
    }
    for (int pi = 0; pi < fs->n_panels; pi++) {
        const rr_plot_panel_spec *ps = &fs->panel[pi];
        rr_plot_panel *p = &f->panel[pi];
        p->grid = s->grid;
        p->weight = ps->weight;
        p->ymin = ps->ylim[0];
        p->ymax = ps->ylim[1];
        p->xmin = ps->xlim[0];
        p->xmax = ps->xlim[1];
        char unit[32];
        const char *pref = "";
        if (ps->kind >= RR_PANEL_SWEEP) {
            int rc = rr_plot_sweep_panel(s, ps, p, &f->field_store[pi], scratch, &used, d);
            if (rc != RR_OK)
                return rc;
            continue;
        }
        if (ps->kind == RR_PANEL_CYCLES) {
            int st = (int)ps->stat;
            const char *u = rr_plot_stat_unit(st);
            double fac = rr_plot_display_unit(
                u, deg, ps->unit[0] ? ps->unit : (st == RR_CYC_MAX_CG_RISE ? "mm" : ""), unit,
                sizeof unit);
            label_with_unit(p->ylabel, sizeof p->ylabel,
                            ps->ylabel[0] ? ps->ylabel : stat_label[st], unit);
            snprintf(p->xlabel, sizeof p->xlabel, "Steering cycle");
            p->integer_x = 1;
            for (int r = 0; r < ps->n_runs; r++) {
                const rr_plot_run *run = &s->run[ps->run[r]];
                double *x = scratch + used, *y = x + run->n_cycles;
                used += 2 * (size_t)run->n_cycles;
                for (int c = 0; c < run->n_cycles; c++) {
                    x[c] = run->cycles[c].index;
                    y[c] = fac * rr_plot_stat_value(&run->cycles[c], st);
                }
                rr_plot_panel_add(p, x, y, run->n_cycles, run->label);
                p->series[p->n_series - 1].markers = 1;
            }
            add_spinout_spans(s, ps, p, 1);
            any_spin |= p->n_spans > 0;
            continue;
        }
        /* time or xy panel */
        const char *lab0 = chan_label(ps->y_ch[0], &pref);
        double fac_y = rr_plot_display_unit(rr_channel_unit(ps->y_ch[0]), deg,
                                            ps->unit[0] ? ps->unit : pref, unit, sizeof unit);
        if (ps->ylabel[0]) {
            label_with_unit(p->ylabel, sizeof p->ylabel, ps->ylabel, unit);
        } else if (ps->n_y == 1) {
            label_with_unit(p->ylabel, sizeof p->ylabel, lab0, unit);
        } else {
            label_with_unit(p->ylabel, sizeof p->ylabel, "Value", unit);
        }
        char xunit[32];
        const char *xpref = "";
        const char *xlab = chan_label(ps->x_ch, &xpref);
        double fac_x =
            ps->kind == RR_PANEL_XY
                ? rr_plot_display_unit(rr_channel_unit(ps->x_ch), deg, xpref, xunit, sizeof xunit)
                : 1;
        if (ps->kind != RR_PANEL_XY)
            snprintf(xunit, sizeof xunit, "s");
        label_with_unit(p->xlabel, sizeof p->xlabel, xlab, xunit);
        for (int r = 0; r < ps->n_runs; r++) {
            const rr_plot_run *run = &s->run[ps->run[r]];
            for (int c = 0; c < ps->n_y; c++) {
                int ch = ps->y_ch[c];
                char u2[32];
                double fy =
                    c == 0 ? fac_y
                           : rr_plot_display_unit(rr_channel_unit(ch), deg,
                                                  ps->unit[0] ? ps->unit : pref, u2, sizeof u2);
                int n = run->traj.nrows;
                double *x = scratch + used, *y = x + n;
                used += 2 * (size_t)n;
                for (int i = 0; i < n; i++) {
                    x[i] = fac_x * run->traj.col[ps->x_ch][i];
                    y[i] = fy * run->traj.col[ch][i];
                }
                char lab[128];
                if (ps->n_y == 1)
                    snprintf(lab, sizeof lab, "%s", run->label);
                else if (ps->n_runs == 1)
                    snprintf(lab, sizeof lab, "%s", chan_label(ch, NULL));
                else
                    snprintf(lab, sizeof lab, "%.60s, %.60s", run->label, chan_label(ch, NULL));
                if (rr_plot_panel_add(p, x, y, n, lab) != RR_OK) {
                    rr_diag_set(d, s->path, ps->line, "panels", "at most 8 series per panel", NULL,
                                NULL);
                    return RR_ERANGE;
                }
            }
        }
        if (ps->kind == RR_PANEL_TIME) {
            add_spinout_spans(s, ps, p, 0);
            any_spin |= p->n_spans > 0;
            int before = p->n_spans;
            add_continuation_span(s, ps, p);
            any_cont |= p->n_spans > before;
        }
        if (ps->n_runs == 1 && ps->n_runs < 2 && fs->n_panels > 1)
            snprintf(p->title, sizeof p->title, "%s", s->run[ps->run[0]].label);
    }
    /* caption: the spec's text, the paper figure, the error definition, spin-out */
    size_t cl = 0;
    char *cap = f->caption;
    const size_t capn = sizeof f->caption;
#define CAP(...)                                                                                   \
    do {                                                                                           \
        if (cl < capn) {                                                                           \
            int w_ = snprintf(cap + cl, capn - cl, __VA_ARGS__);                                   \
            if (w_ > 0)                                                                            \
                cl += (size_t)w_;                                                                  \
        }                                                                                          \
    } while (0)
    if (fs->paper_figure)
        CAP("Paper figure %d. ", fs->paper_figure);
    if (fs->caption[0])
        CAP("%s ", fs->caption);
    if (fs->compare) {
        const rr_plot_panel_spec *p0 = &fs->panel[0];
        CAP("Maximum error of %s (a) vs %s (b): (max|a| \xe2\x88\x92 max|b|)/max|b|, the relative "
            "difference of the peak magnitudes",
            s->run[p0->run[0]].label, s->run[p0->run[1]].label);
        if (have_err)
            CAP(" over 0\xe2\x80\x93%.2f s%s: %+.2f %%; pointwise max|a(t) \xe2\x88\x92 "
                "b(t)|/max|b|: %.2f %%.",
                err.t_cmp, isfinite(t_cmp) ? " (up to the spin-out)" : "", 100 * err.peak,
                100 * err.pointwise);
        else
            CAP(" (not computable: max|b| = 0).");
        if (isfinite(fs->paper_error_pct))
            CAP(" Paper: %.4g %%.", fs->paper_error_pct);
        CAP(" ");
    }
    if (any_spin) {
        CAP("Shaded: after spin-out (body slip beyond the validity limit), not physical");
        /* the runs and times, once, from the first panel with a span */
        for (int pi = 0; pi < f->n_panels; pi++) {
            const char *l =
                f->panel[pi].n_spans && !strncmp(f->panel[pi].spans[0].label, "after spin-out", 14)
                    ? f->panel[pi].spans[0].label
                    : "";
            const char *a = strchr(l, '('), *b = strrchr(l, ')');
            if (a && b && b > a) {
                CAP(" (%.*s)", (int)(b - a - 1), a + 1);
                break;
            }
        }
        CAP(".");
    }
    if (any_cont)
        CAP("%sShaded after the tip-over: the roll-plane continuation (docs/rollover.md), drawn "
            "for the picture; it is not the 9-DOF model and is left out of every comparison.",
            any_spin ? " " : "");
#undef CAP
    (void)used;
    return RR_OK;
}
