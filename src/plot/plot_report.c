/* plot_report.c - drawing a whole figure set and writing its REPORT.md: every figure, the
 * maximum-error table and the paper's claims (SPEC section 7) with this project's numbers.
 *
 * Verdicts are computed, never written by hand: "reproduced" when the number meets the bound the
 * spec states for the claim, "partly" when only the qualitative part holds, "not reproduced"
 * otherwise. Everything after a spin-out is left out of the comparisons (SPEC section 3).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "plot_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_plot.h"

/* ---------------------------------------------------------------- claims */
typedef struct verdict {
    const char *word; /* reproduced | partly | not reproduced | not evaluated */
    char ours[512];   /* this project's number(s) */
    char why[512];    /* a short reason when not reproduced */
} verdict;

static double min_until(const rr_traj *tr, int ch, double t_end) {
    double m = INFINITY;
    for (int i = 0; i < tr->nrows; i++) {
        if (isfinite(t_end) && tr->col[RR_CH_t][i] > t_end)
            break;
        m = fmin(m, tr->col[ch][i]);
    }
    return m;
}

static void eval_claim(const rr_plot_set *s, const rr_plot_claim *c, verdict *v) {
    memset(v, 0, sizeof *v);
    v->word = "not evaluated";
    const rr_plot_run *a = &s->run[c->run[0]];
    double t_cmp = rr_plot_runs_spinout(s, c->run, c->n_runs);
    char until[96] = "";
    if (isfinite(t_cmp))
        snprintf(until, sizeof until, " (compared up to the spin-out at %.2f s)", t_cmp);
    switch (c->kind) {
    case RR_CLAIM_PEAK_ERROR: {
        rr_plot_error e;
        const rr_plot_run *b = &s->run[c->run[1]];
        if (rr_plot_max_error(&a->traj, &b->traj, c->ch, isfinite(t_cmp) ? t_cmp : INFINITY, &e) !=
            RR_OK) {
            snprintf(v->why, sizeof v->why, "max|%s| of %s is zero", rr_channel_name(c->ch), b->id);
            return;
        }
        snprintf(v->ours, sizeof v->ours,
                 "%+.2f %% peak (pointwise %.2f %%), %s vs %s, 0\xe2\x80\x93%.2f s%s", 100 * e.peak,
                 100 * e.pointwise, a->label, b->label, e.t_cmp, until);
        int ok = (isnan(c->lo) || e.peak >= c->lo) && (isnan(c->hi) || e.peak <= c->hi);
        v->word = ok ? "reproduced" : "not reproduced";
        if (!ok)
            snprintf(v->why, sizeof v->why, "outside the bound [%.3g %%, %.3g %%]",
                     isnan(c->lo) ? -INFINITY : 100 * c->lo, isnan(c->hi) ? INFINITY : 100 * c->hi);
        return;
    }
    case RR_CLAIM_MIN_DIFF: {
        double norm = isfinite(a->rcf_static) && a->rcf_static > 0 ? a->rcf_static : 1;
        double ma = min_until(&a->traj, c->ch, t_cmp);
        int ok = 1;
        size_t k = (size_t)snprintf(v->ours, sizeof v->ours, "min %s: %s %.3f",
                                    rr_channel_name(c->ch), a->label, ma);
        for (int r = 1; r < c->n_runs; r++) {
            const rr_plot_run *b = &s->run[c->run[r]];
            double mb = min_until(&b->traj, c->ch, t_cmp), diff = (ma - mb) / norm;
            if (k < sizeof v->ours)
                k += (size_t)snprintf(v->ours + k, sizeof v->ours - k,
                                      ", %s %.3f (%+.1f %% of static)", b->label, mb, 100 * diff);
            if (!(isnan(c->hi) || diff <= c->hi))
                ok = 0;
        }
        if (k < sizeof v->ours)
            snprintf(v->ours + k, sizeof v->ours - k, "%s", until);
        v->word = ok ? "reproduced" : "not reproduced";
        if (!ok)
            snprintf(v->why, sizeof v->why,
                     "the difference is smaller than %.0f %% of the static RCF", -100 * c->hi);
        return;
    }
    case RR_CLAIM_CYCLE_NEGATIVE:
    case RR_CLAIM_CYCLE_POSITIVE: {
        int st = (int)c->stat, n_phys = 0, first_neg = 0, first_neg_spun = 0;
        double mn = INFINITY, first = NAN, last = NAN;
        for (int i = 0; i < a->n_cycles; i++) {
            double x = rr_plot_stat_value(&a->cycles[i], st);
            if (a->cycles[i].after_spinout) {
                if (x < 0 && !first_neg_spun)
                    first_neg_spun = a->cycles[i].index;
                continue;
            }
            n_phys++;
            if (isnan(first))
                first = x;
            last = x;
            mn = fmin(mn, x);
            if (x < 0 && !first_neg)
                first_neg = a->cycles[i].index;
        }
        if (a->n_cycles == 0) {
            snprintf(v->why, sizeof v->why, "run %s has no steering cycles", a->id);
            return;
        }
        char fneg[32] = "none";
        if (first_neg)
            snprintf(fneg, sizeof fneg, "%d", first_neg);
        snprintf(v->ours, sizeof v->ours,
                 "%s %s: %d of %d cycles before spin-out, cycle 1 %.3f, last %.3f, lowest %.3f; "
                 "first negative cycle %s (%s)",
                 a->label, rr_plot_stat_name(st), n_phys, a->n_cycles, first, last, mn, fneg,
                 a->cycles_source == 1 ? "summary.json" : "recomputed");
        char spun[160] = "";
        if (n_phys < a->n_cycles)
            snprintf(spun, sizeof spun,
                     "; %d of %d cycles end after the spin-out at %.2f s "
                     "(not physical, not counted)",
                     a->n_cycles - n_phys, a->n_cycles, a->t_spinout);
        if (c->kind == RR_CLAIM_CYCLE_POSITIVE) {
            if (n_phys == 0) {
                v->word = "not evaluated";
                snprintf(v->why, sizeof v->why, "every cycle ends after the spin-out");
            } else if (mn <= 0) {
                v->word = "not reproduced";
                snprintf(v->why, sizeof v->why, "negative from cycle %d%s", first_neg, spun);
            } else if (n_phys < a->n_cycles) {
                /* positive where physical, but the claim spans cycles we cannot show */
                v->word = "partly";
                snprintf(v->why, sizeof v->why, "positive in the %d physical cycle%s%s", n_phys,
                         n_phys > 1 ? "s" : "", spun);
            } else {
                v->word = "reproduced";
            }
            return;
        }
        if (first_neg == c->cycle) {
            v->word = "reproduced";
        } else if (first_neg) {
            v->word = "partly";
            snprintf(v->why, sizeof v->why, "negative from cycle %d, the paper: cycle %d%s",
                     first_neg, c->cycle, spun);
        } else {
            v->word = "not reproduced";
            if (first_neg_spun)
                snprintf(v->why, sizeof v->why,
                         "negative only from cycle %d, after the spin-out (not physical)%s",
                         first_neg_spun, spun);
            else
                snprintf(v->why, sizeof v->why, "positive in every cycle%s", spun);
        }
        return;
    }
    }
}

/* the bound a claim's verdict tests, in words (the report prints it beside the verdict) */
static void claim_bound(const rr_plot_claim *c, char *out, size_t n) {
    switch (c->kind) {
    case RR_CLAIM_PEAK_ERROR:
        if (!isnan(c->lo) && !isnan(c->hi))
            snprintf(out, n, "%+.3g %% \xe2\x89\xa4 e \xe2\x89\xa4 %+.3g %%", 100 * c->lo,
                     100 * c->hi);
        else if (!isnan(c->lo))
            snprintf(out, n, "e \xe2\x89\xa5 %+.3g %%", 100 * c->lo);
        else if (!isnan(c->hi))
            snprintf(out, n, "e \xe2\x89\xa4 %+.3g %%", 100 * c->hi);
        else
            snprintf(out, n, "none");
        return;
    case RR_CLAIM_MIN_DIFF:
        snprintf(out, n, "min lower by \xe2\x89\xa5 %.3g %% of the static RCF", -100 * c->hi);
        return;
    case RR_CLAIM_CYCLE_NEGATIVE:
        snprintf(out, n, "first negative at cycle %d", c->cycle);
        return;
    case RR_CLAIM_CYCLE_POSITIVE:
        snprintf(out, n, "> 0 in every physical cycle");
        return;
    }
    snprintf(out, n, "?");
}

/* ---------------------------------------------------------------- report */
typedef struct report_job {
    const rr_plot_set *s;
    const double *err_peak, *err_pt, *err_t; /* per figure, NAN if no comparison */
    char (*caption)[1536];                   /* per figure: the caption drawn under it */
} report_job;

static void md_escape_pipes(FILE *f, const char *s) {
    for (; *s; s++) {
        if (*s == '|')
            fputs("\\|", f);
        else if (*s == '\n')
            fputc(' ', f);
        else
            fputc(*s, f);
    }
}

static int write_report(FILE *f, void *user) {
    const report_job *j = user;
    const rr_plot_set *s = j->s;
    fprintf(f, "# %s\n\n", s->title[0] ? s->title : "Figures");
    fprintf(f,
            "Generated by rollreplay %s from `%s`; do not edit, regenerate with "
            "`rollreplay figures %s`. Angles in %s.\n\n",
            rr_version(), s->path[0] ? s->path : "(command line)", s->path[0] ? s->path : "RUN...",
            rr_plot_set_angles(s) ? "degrees" : "radians");

    fprintf(f, "## Runs\n\n| run | trajectory | samples | end (s) | spin-out (s) | min RCF "
               "(m\xc2\xb2/s\xc2\xb2) | cycles |\n|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < s->n_runs; i++) {
        const rr_plot_run *r = &s->run[i];
        if (!r->loaded)
            continue;
        const rr_traj *t = &r->traj;
        char spin[32] = "none", mrcf[32] = "n/a", cyc[64] = "none";
        if (isfinite(r->t_spinout))
            snprintf(spin, sizeof spin, "%.2f", r->t_spinout);
        if (t->present[RR_CH_rcf])
            snprintf(mrcf, sizeof mrcf, "%.3f", min_until(t, RR_CH_rcf, INFINITY));
        if (r->n_cycles)
            snprintf(cyc, sizeof cyc, "%d (%s)", r->n_cycles,
                     r->cycles_source == 1 ? "summary.json" : "recomputed");
        fprintf(f, "| %s (%s) | `%s` | %d | %.2f | %s | %s | %s |\n", r->id, r->label, r->traj_path,
                t->nrows, t->col[RR_CH_t][t->nrows - 1], spin, mrcf, cyc);
    }

    if (s->n_claims) {
        fprintf(f, "\n## The paper's claims (SPEC \xc2\xa7"
                   "7)\n\n"
                   "e = (max|a| \xe2\x88\x92 max|b|)/max|b|. A verdict tests the bound in its "
                   "row and nothing else: \"reproduced\" means the bound holds, not that the "
                   "paper's number is matched.\n\n"
                   "| claim | paper | bound tested | this project | verdict |\n"
                   "|---|---|---|---|---|\n");
        int nrep = 0;
        for (int i = 0; i < s->n_claims; i++) {
            verdict v;
            eval_claim(s, &s->claim[i], &v);
            nrep += !strcmp(v.word, "reproduced");
            fputs("| ", f);
            md_escape_pipes(f, s->claim[i].text);
            fputs(" | ", f);
            md_escape_pipes(f, s->claim[i].paper[0] ? s->claim[i].paper : "\xe2\x80\x94");
            fputs(" | ", f);
            char bound[128];
            claim_bound(&s->claim[i], bound, sizeof bound);
            md_escape_pipes(f, bound);
            fputs(" | ", f);
            md_escape_pipes(f, v.ours[0] ? v.ours : "\xe2\x80\x94");
            fprintf(f, " | **%s**", v.word);
            if (v.why[0]) {
                fputs(": ", f);
                md_escape_pipes(f, v.why);
            }
            fputs(" |\n", f);
        }
        fprintf(f,
                "\n%d of %d claims reproduced by the bounds stated in `%s` (claims:). The "
                "bounds were set from the paper's wording before the runs and are not tuned "
                "to the results.\n",
                nrep, s->n_claims, s->path[0] ? s->path : "the spec");
    }

    if (s->notes[0])
        fprintf(f, "\n## Notes\n\n%s\n", s->notes);

    int any_cmp = 0;
    for (int k = 0; k < s->n_figs; k++)
        any_cmp |= s->fig[k].compare;
    if (any_cmp) {
        fprintf(
            f,
            "\n## Maximum error (figures with a comparison)\n\n%s. Runs past a spin-out "
            "are compared up to it; the roll-plane continuation after a tip-over is not "
            "the model and is not compared.\n\n| figure | channel | a vs b | paper | peak (ours) | "
            "pointwise (ours) | compared until (s) |\n|---|---|---|---|---|---|---|\n",
            RR_PLOT_MAX_ERROR_DEF);
        for (int k = 0; k < s->n_figs; k++) {
            const rr_plot_fig_spec *fs = &s->fig[k];
            if (!fs->compare)
                continue;
            const rr_plot_panel_spec *p = &fs->panel[0];
            char paper[32] = "\xe2\x80\x94";
            if (isfinite(fs->paper_error_pct))
                snprintf(paper, sizeof paper, "%.4g %%", fs->paper_error_pct);
            fprintf(f, "| %s%s%d | %s | %s vs %s | %s | %+.2f %% | %.2f %% | %.2f |\n", fs->name,
                    fs->paper_figure ? " / paper " : "", fs->paper_figure,
                    rr_channel_name(p->y_ch[0]), s->run[p->run[0]].label, s->run[p->run[1]].label,
                    paper, 100 * j->err_peak[k], 100 * j->err_pt[k], j->err_t[k]);
        }
    }

    fprintf(f, "\n## Figures\n");
    for (int k = 0; k < s->n_figs; k++) {
        const rr_plot_fig_spec *fs = &s->fig[k];
        fprintf(f, "\n### %s\n\n", fs->name);
        if (fs->title[0])
            fprintf(f, "**%s**\n\n", fs->title);
        if (fs->paper_figure)
            fprintf(f, "Paper figure %d.\n\n", fs->paper_figure);
        fprintf(f, "![%s](%s.png)\n\n", fs->name, fs->name);
        if (j->caption[k][0])
            fprintf(f, "%s\n\n", j->caption[k]);
        fputs("Files:", f);
        for (int fmt = 0; fmt < 3; fmt++)
            if (s->formats & (1u << fmt))
                fprintf(f, " [%s](%s.%s)", rr_plot_format_ext((rr_plot_format)fmt), fs->name,
                        rr_plot_format_ext((rr_plot_format)fmt));
        fputc('\n', f);
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

typedef struct side_job {
    const rr_plot_fig_spec *fs;
    const char *title, *caption;
} side_job;

static int write_side(FILE *f, void *user) {
    const side_job *j = user;
    fprintf(f, "# %s\n\n", j->title[0] ? j->title : j->fs->name);
    if (j->caption[0])
        fprintf(f, "%s\n", j->caption);
    return ferror(f) ? RR_EIO : RR_OK;
}

int rr_plot_set_make(const rr_plot_set *s, const char *outdir, rr_plot_stats *st, rr_diag *d) {
    double t0 = rr_clock_s();
    rr_plot_stats local = {0};
    int rc = rr_mkdirs(outdir, d);
    if (rc != RR_OK)
        return rc;
    double *ep = calloc((size_t)s->n_figs + 1, sizeof *ep);
    double *ept = calloc((size_t)s->n_figs + 1, sizeof *ept);
    double *et = calloc((size_t)s->n_figs + 1, sizeof *et);
    rr_plot_figure *fig = malloc(sizeof *fig);
    char(*caps)[1536] = calloc((size_t)s->n_figs + 1, sizeof *caps);
    if (!ep || !ept || !et || !fig || !caps) {
        rc = RR_ENOMEM;
        goto done;
    }
    for (int k = 0; k < s->n_figs && rc == RR_OK; k++) {
        const rr_plot_fig_spec *fs = &s->fig[k];
        ep[k] = ept[k] = et[k] = NAN;
        if (fs->compare) {
            const rr_plot_panel_spec *p = &fs->panel[0];
            double tc = rr_plot_runs_spinout(s, p->run, 2);
            rr_plot_error e;
            if (rr_plot_max_error(&s->run[p->run[0]].traj, &s->run[p->run[1]].traj, p->y_ch[0],
                                  isfinite(tc) ? tc : INFINITY, &e) == RR_OK) {
                ep[k] = e.peak;
                ept[k] = e.pointwise;
                et[k] = e.t_cmp;
            }
        }
        size_t n = rr_plot_fig_scratch_len(s, k);
        double *scratch = malloc((n + 1) * sizeof *scratch);
        if (!scratch) {
            rc = RR_ENOMEM;
            break;
        }
        rc = rr_plot_fig_build(s, k, fig, scratch, d);
        if (rc == RR_OK) {
            memcpy(caps[k], fig->caption, sizeof caps[k]);
            if (s->no_title || s->no_caption) {
                /* what the picture leaves out goes beside it, NAME.md */
                char path[1200];
                snprintf(path, sizeof path, "%s/%s.md", outdir, fs->name);
                side_job sj = {fs, fig->title, fig->caption};
                rc = rr_write_atomic(path, write_side, &sj, d);
                local.n_files += rc == RR_OK;
                if (s->no_title)
                    fig->title[0] = '\0';
                if (s->no_caption)
                    fig->caption[0] = '\0';
            }
        }
        for (int fmt = 0; fmt < 3 && rc == RR_OK; fmt++) {
            if (!(s->formats & (1u << fmt)))
                continue;
            char path[1200];
            snprintf(path, sizeof path, "%s/%s.%s", outdir, fs->name,
                     rr_plot_format_ext((rr_plot_format)fmt));
            rc = rr_plot_write(fig, (rr_plot_format)fmt, path, d);
            local.n_files += rc == RR_OK;
        }
        free(scratch);
        local.n_figures += rc == RR_OK;
    }
    if (rc == RR_OK && s->report[0]) {
        char path[1200];
        snprintf(path, sizeof path, "%s/%s", outdir, s->report);
        report_job j = {s, ep, ept, et, caps};
        rc = rr_write_atomic(path, write_report, &j, d);
        local.n_files += rc == RR_OK;
    }
done:
    free(ep);
    free(ept);
    free(et);
    free(fig);
    free(caps);
    local.seconds = rr_clock_s() - t0;
    if (st)
        *st = local;
    return rc;
}

int rr_plot_set_outputs_free(const rr_plot_set *s, const char *outdir, rr_diag *d) {
    RR_ASSERT(s && outdir);
    char path[1200];
    struct stat sb;
    for (int k = 0; k < s->n_figs; k++) {
        const rr_plot_fig_spec *fs = &s->fig[k];
        for (int fmt = -1; fmt < 3; fmt++) {
            if (fmt < 0 && !(s->no_title || s->no_caption))
                continue;
            if (fmt >= 0 && !(s->formats & (1u << fmt)))
                continue;
            snprintf(path, sizeof path, "%.1000s/%s.%s", outdir, fs->name,
                     fmt < 0 ? "md" : rr_plot_format_ext((rr_plot_format)fmt));
            if (lstat(path, &sb) == 0)
                goto taken;
        }
    }
    if (!s->report[0])
        return RR_OK;
    snprintf(path, sizeof path, "%.1000s/%s", outdir, s->report);
    if (lstat(path, &sb) != 0)
        return RR_OK;
taken:
    rr_diag_set(d, path, 0, NULL, NULL, NULL,
                "already exists; use --force to overwrite the figures, or -o another directory");
    return RR_EEXIST;
}
