/* cmd_figures.c - "rollreplay figures": report figures (PNG, SVG, PDF) and REPORT.md from a
 * figure-set YAML, or ad-hoc figures from run directories, trajectory CSVs or scenes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_plot.h"
#include "rollreplay/rr_scene.h"

static void figures_usage(FILE *f) {
    fprintf(
        f, "usage: rollreplay figures SPEC.yaml [-o DIR] [options]\n"
           "       rollreplay figures RUN_DIR|TRAJECTORY.csv|SCENE.yaml... [-o DIR] [options]\n"
           "       rollreplay figures SWEEP_DIR [-o DIR] [options]\n\n"
           "A figure-set YAML (a file with a top-level figures: key) names runs, figures and\n"
           "claims (see docs/figures.md); the other arguments are runs overlaid in ad-hoc\n"
           "figures, one per channel. A scene stands for its run directory out/<scene name>.\n"
           "A sweep directory (results.csv + sweep.json, rollreplay sweep) gives every metric\n"
           "against the varied keys and the min RCF map (default DIR: SWEEP_DIR/figures).\n\n"
           "options:\n"
           "  -o, --output DIR      output directory (default: the spec's output:, else\n"
           "                        out/figures)\n"
           "      --force           overwrite figures and the report already in DIR\n"
           "  -c, --channels LIST   ad-hoc: channels, one figure each (default ay,phi,p,r)\n"
           "  -x, --x CHANNEL       ad-hoc: channel on the x axis (default t)\n"
           "      --cycles LIST     ad-hoc: per-cycle statistics, one figure each (min_rcf,\n"
           "                        max_abs_ay, max_cg_rise, max_abs_phi, max_abs_phidd, lag)\n"
           "      --compare         ad-hoc: maximum error of the first run against the second\n"
           "      --report NAME     ad-hoc: also write a report (e.g. REPORT.md)\n"
           "  -f, --format LIST     png,svg,pdf (default: the spec's, else all three)\n"
           "      --dpi N           raster resolution (e.g. 300 for print)\n"
           "      --size WxH        figure size in inches (e.g. 6.4x4)\n"
           "      --font PT         base font size in points\n"
           "      --font-family NAME  font family (fontconfig name, default DejaVu Sans)\n"
           "      --preset single|double  journal column: 3.5 in or 7 in wide, 8 pt, no\n"
           "                        title or caption in the picture (both go to NAME.md)\n"
           "      --no-title        no title in the picture (it goes to NAME.md and the report)\n"
           "      --no-caption      no caption or error summary in the picture (NAME.md, report)\n"
           "      --legend POS      best (default: where it covers the least data), outside,\n"
           "                        ne, nw, se, sw, none\n"
           "      --labels LIST     ad-hoc: legend labels, one per run (default: the run\n"
           "                        directory's or file's name)\n"
           "      --svg-text        SVG keeps its text as <text> elements (editable)\n"
           "      --angles deg|rad  angle units (default: the spec's, else the scene's, else deg)\n"
           "      --grid, --no-grid\n"
           "      --simulate        first simulate every run given as a scene (overwriting\n"
           "                        out/<scene name>/), so one command makes the whole set\n"
           "  -q, --quiet           no summary line\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_PIXELS);
    fprintf(f, "                      (of a PNG figure: its size in inches x dpi)\n"
               "exit status: 0 success, 2 error\n");
}

/* a directory holding results.csv and sweep.json is a sweep (rollreplay sweep) */
static int is_sweep_dir(const char *path) {
    char p[1200];
    struct stat sb;
    snprintf(p, sizeof p, "%.1000s/results.csv", path);
    if (stat(p, &sb) != 0 || !S_ISREG(sb.st_mode))
        return 0;
    snprintf(p, sizeof p, "%.1000s/sweep.json", path);
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* a YAML file with a top-level "figures:" key is a figure set */
static int has_ext(const char *s, const char *ext) {
    size_t a = strlen(s), b = strlen(ext);
    return a > b && !strcmp(s + a - b, ext);
}

static int is_spec(const char *path) {
    size_t l = strlen(path);
    if (!(l > 5 && (!strcmp(path + l - 5, ".yaml") || !strcmp(path + l - 4, ".yml"))))
        return 0;
    FILE *f = rr_fopen_regular(path, NULL, NULL); /* a FIFO never blocks */
    if (!f)
        return 0;
    char line[512];
    int yes = 0;
    while (!yes && fgets(line, sizeof line, f))
        yes = !strncmp(line, "figures:", 8);
    fclose(f);
    return yes;
}

static void stem_of(const char *path, char *out, size_t n) {
    char tmp[512];
    snprintf(tmp, sizeof tmp, "%s", path);
    size_t l = strlen(tmp);
    while (l > 1 && tmp[l - 1] == '/')
        tmp[--l] = '\0';
    const char *base = strrchr(tmp, '/');
    base = base ? base + 1 : tmp;
    if (!strcmp(base, "trajectory.csv") && base != tmp) {
        /* the run directory's name */
        tmp[base - tmp - 1] = '\0';
        const char *b2 = strrchr(tmp, '/');
        base = b2 ? b2 + 1 : tmp;
    }
    /* only a file's own extension goes: a directory keeps its whole name (hs0.45) */
    size_t bl = strlen(base);
    if (has_ext(base, ".csv") || has_ext(base, ".yml"))
        bl -= 4;
    else if (has_ext(base, ".yaml"))
        bl -= 5;
    snprintf(out, n, "%.*s", (int)bl, base);
}

/* splits a comma list into items (each up to 63 chars); returns the count or -1 */
static int split_list(const char *s, char items[][64], int max) {
    int n = 0;
    const char *p = s;
    while (*p) {
        const char *q = strchr(p, ',');
        size_t l = q ? (size_t)(q - p) : strlen(p);
        if (l == 0 || l > 63 || n >= max)
            return -1;
        memcpy(items[n], p, l);
        items[n][l] = '\0';
        n++;
        p += l + (q ? 1 : 0);
    }
    return n;
}

/* --simulate: runs given as scenes are simulated into out/<scene name>/ first */
static int simulate_scenes(const rr_plot_set *s, int quiet) {
    rr_scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        return 2;
    int status = 0;
    for (int i = 0; i < s->n_runs && status == 0; i++) {
        const char *p = s->run[i].path;
        size_t l = strlen(p);
        if (!(l > 5 && (!strcmp(p + l - 5, ".yaml") || !strcmp(p + l - 4, ".yml"))))
            continue;
        rr_diag d;
        rr_diag_clear(&d);
        int rc = rr_scene_load(p, NULL, 0, sc, &d);
        if (rc != RR_OK) {
            rr_cli_error("figures: --simulate", rc, &d);
            status = 2;
            break;
        }
        char dir[1024];
        rr_cli_default_outdir(sc, dir, sizeof dir);
        rr_traj traj;
        rr_traj_init_empty(&traj);
        rr_budget budget;
        rr_budget_default(&budget);
        status = rr_cli_simulate_scene(sc, dir, 1, &budget, &traj, 1);
        rr_traj_free(&traj);
        rr_scene_free(sc);
        if (!quiet && status == 0)
            fprintf(stderr, "rollreplay: figures: simulated %s -> %s\n", p, dir);
    }
    free(sc);
    return status;
}

static int bad_arg(const char *opt, const char *expected, const char *got) {
    fprintf(stderr, "rollreplay: figures: %s: expected %s, got '%s'\n", opt, expected,
            got ? got : "nothing");
    return 2;
}

int cmd_figures(int argc, char **argv) {
    const char *outdir = NULL, *channels = "ay,phi,p,r", *xch = "t", *cycles = NULL,
               *formats = NULL, *report = NULL, *labels = NULL, *family = NULL, *preset = NULL;
    int no_title = 0, no_caption = 0, legend = -1, svg_text = 0;
    int compare = 0, quiet = 0, grid = -1, angles = -2, simulate = 0, force = 0;
    double dpi = NAN, w_in = NAN, h_in = NAN, font = NAN;
    int npos = 0;
    const char **pos = calloc((size_t)argc + 1, sizeof *pos);
    rr_plot_set *s = calloc(1, sizeof *s);
    int status = 2;
    if (!pos || !s) {
        fprintf(stderr, "rollreplay: figures: out of memory\n");
        goto out;
    }
    rr_budget budget;
    rr_budget_default(&budget);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bo = rr_cli_budget_option(argc, argv, &i, RR_CLI_BUDGET_PIXELS, &budget);
        if (bo >= 0) {
            if (bo) {
                status = bo;
                goto out;
            }
            continue;
        }
#define NEEDV()                                                                                    \
    do {                                                                                           \
        if (!v) {                                                                                  \
            status = bad_arg(a, "a value", NULL);                                                  \
            goto out;                                                                              \
        }                                                                                          \
        i++;                                                                                       \
    } while (0)
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            figures_usage(stdout);
            status = 0;
            goto out;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            NEEDV();
            outdir = v;
        } else if (!strcmp(a, "--force")) {
            force = 1;
        } else if (!strcmp(a, "-c") || !strcmp(a, "--channels")) {
            NEEDV();
            channels = v;
        } else if (!strcmp(a, "-x") || !strcmp(a, "--x")) {
            NEEDV();
            xch = v;
        } else if (!strcmp(a, "--cycles")) {
            NEEDV();
            cycles = v;
        } else if (!strcmp(a, "-f") || !strcmp(a, "--format")) {
            NEEDV();
            formats = v;
        } else if (!strcmp(a, "--report")) {
            NEEDV();
            report = v;
        } else if (!strcmp(a, "--dpi")) {
            NEEDV();
            if (rr_parse_double(v, 10, 2400, &dpi) != RR_OK) {
                status = bad_arg(a, "a resolution from 10 to 2400", v);
                goto out;
            }
        } else if (!strcmp(a, "--size")) {
            NEEDV();
            double wh[2];
            if (rr_parse_doubles(v, 'x', 2, 1, 40, wh) != RR_OK) {
                status = bad_arg(a, "WxH in inches, each 1 to 40 (e.g. 6.4x4)", v);
                goto out;
            }
            w_in = wh[0];
            h_in = wh[1];
        } else if (!strcmp(a, "--font")) {
            NEEDV();
            if (rr_parse_double(v, 3, 72, &font) != RR_OK) {
                status = bad_arg(a, "a size from 3 to 72 pt", v);
                goto out;
            }
        } else if (!strcmp(a, "--font-family")) {
            NEEDV();
            if (!v[0] || strlen(v) >= 64) {
                status = bad_arg(a, "a font family name (1 to 63 bytes)", v);
                goto out;
            }
            family = v;
        } else if (!strcmp(a, "--preset")) {
            NEEDV();
            if (strcmp(v, "single") && strcmp(v, "double")) {
                status = bad_arg(a, "single (3.5 in) or double (7 in)", v);
                goto out;
            }
            preset = v;
        } else if (!strcmp(a, "--legend")) {
            NEEDV();
            if ((legend = rr_plot_legend_parse(v)) < 0) {
                status = bad_arg(a, "best, outside, ne, nw, se, sw or none", v);
                goto out;
            }
        } else if (!strcmp(a, "--labels")) {
            NEEDV();
            labels = v;
        } else if (!strcmp(a, "--no-title")) {
            no_title = 1;
        } else if (!strcmp(a, "--no-caption")) {
            no_caption = 1;
        } else if (!strcmp(a, "--svg-text")) {
            svg_text = 1;
        } else if (!strcmp(a, "--angles")) {
            NEEDV();
            if (!strcmp(v, "deg"))
                angles = 1;
            else if (!strcmp(v, "rad"))
                angles = 0;
            else {
                status = bad_arg(a, "deg or rad", v);
                goto out;
            }
        } else if (!strcmp(a, "--simulate")) {
            simulate = 1;
        } else if (!strcmp(a, "--compare")) {
            compare = 1;
        } else if (!strcmp(a, "--grid")) {
            grid = 1;
        } else if (!strcmp(a, "--no-grid")) {
            grid = 0;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rollreplay: figures: unknown option '%s'\n\n", a);
            figures_usage(stderr);
            goto out;
        } else {
            pos[npos++] = a;
        }
#undef NEEDV
    }
    if (npos == 0) {
        figures_usage(stderr);
        goto out;
    }

    rr_diag d;
    rr_diag_clear(&d);
    rr_plot_set_init(s);
    int rc;
    const int sweep = is_sweep_dir(pos[0]);
    if (sweep) {
        if (npos > 1) {
            fprintf(stderr, "rollreplay: figures: give one sweep directory (got %d arguments)\n",
                    npos);
            goto out;
        }
        snprintf(s->output, sizeof s->output, "%.500s/figures", pos[0]);
    } else if (is_spec(pos[0])) {
        if (npos > 1) {
            fprintf(stderr, "rollreplay: figures: give one figure spec, or runs (not both)\n");
            goto out;
        }
        rc = rr_plot_set_load(pos[0], s, &d);
        if (rc != RR_OK) {
            rr_cli_error("figures", rc, &d);
            goto out;
        }
    } else {
        /* ad-hoc: every channel (and statistic) one figure, every run overlaid */
        char chs[RR_PLOT_MAX_FIGS][64], sts[RR_CYC_N][64];
        int nch = split_list(channels, chs, RR_PLOT_MAX_FIGS);
        int nst = cycles ? split_list(cycles, sts, RR_CYC_N) : 0;
        if (nch < 0) {
            status = bad_arg("--channels", "a comma-separated list of channels", channels);
            goto out;
        }
        if (nst < 0) {
            status = bad_arg("--cycles", "a comma-separated list of statistics", cycles);
            goto out;
        }
        if (npos > RR_PLOT_MAX_SERIES) {
            status = bad_arg("RUN", "at most 8 runs", pos[RR_PLOT_MAX_SERIES]);
            goto out;
        }
        int x = rr_channel_find(xch);
        if (x < 0) {
            status = bad_arg("--x", "a trajectory channel, one of:" RR_TRAJ_CHANNEL_LIST, xch);
            goto out;
        }
        if (compare && npos < 2) {
            status = bad_arg("--compare", "two runs", pos[0]);
            goto out;
        }
        char labs[RR_PLOT_MAX_SERIES][64];
        int nlab = labels ? split_list(labels, labs, RR_PLOT_MAX_SERIES) : 0;
        if (labels && nlab != npos) {
            char exp[96];
            snprintf(exp, sizeof exp, "%d comma-separated labels, one per run", npos);
            status = bad_arg("--labels", exp, labels);
            goto out;
        }
        for (int i = 0; i < npos; i++) {
            char id[64], label[128];
            stem_of(pos[i], label, sizeof label);
            if (labels)
                snprintf(label, sizeof label, "%.63s", labs[i]);
            snprintf(id, sizeof id, "run%d", i + 1);
            if ((rc = rr_plot_set_add_run(s, id, pos[i], label, &d)) != RR_OK) {
                rr_cli_error("figures", rc, &d);
                goto out;
            }
        }
        for (int k = 0; k < nch + nst; k++) {
            rr_plot_fig_spec *f = &s->fig[s->n_figs];
            memset(f, 0, sizeof *f);
            f->paper_error_pct = NAN;
            f->n_panels = 1;
            rr_plot_panel_spec *p = &f->panel[0];
            p->ylim[0] = p->ylim[1] = p->xlim[0] = p->xlim[1] = NAN;
            p->weight = 1;
            p->n_runs = npos;
            for (int i = 0; i < npos; i++)
                p->run[i] = i;
            if (k < nch) {
                int ch = rr_channel_find(chs[k]);
                if (ch < 0) {
                    status =
                        bad_arg("--channels",
                                "trajectory channels, each one of:" RR_TRAJ_CHANNEL_LIST, chs[k]);
                    goto out;
                }
                p->kind = x == RR_CH_t ? RR_PANEL_TIME : RR_PANEL_XY;
                p->x_ch = x;
                p->n_y = 1;
                p->y_ch[0] = ch;
                f->compare = compare && p->kind == RR_PANEL_TIME;
                snprintf(f->name, sizeof f->name, "%s%s%s", rr_channel_name(ch),
                         x == RR_CH_t ? "" : "_vs_", x == RR_CH_t ? "" : rr_channel_name(x));
            } else {
                int st = -1;
                static const char *const names[RR_CYC_N] = {
                    "min_rcf", "max_abs_ay", "max_cg_rise", "max_abs_phi", "max_abs_phidd", "lag"};
                for (int j = 0; j < RR_CYC_N; j++)
                    if (!strcmp(sts[k - nch], names[j]))
                        st = j;
                if (st < 0) {
                    status = bad_arg("--cycles",
                                     "min_rcf, max_abs_ay, max_cg_rise, max_abs_phi, "
                                     "max_abs_phidd or lag",
                                     sts[k - nch]);
                    goto out;
                }
                p->kind = RR_PANEL_CYCLES;
                p->stat = (rr_plot_cycle_stat)st;
                snprintf(f->name, sizeof f->name, "cycles_%s", names[st]);
            }
            s->n_figs++;
        }
        if (report)
            snprintf(s->report, sizeof s->report, "%s", report);
        if (s->n_figs == 0) {
            status = bad_arg("--channels", "at least one channel or statistic", channels);
            goto out;
        }
    }
    /* command-line overrides */
    if (formats) {
        char fm[3][64];
        int nf = split_list(formats, fm, 3);
        if (nf < 1) {
            status = bad_arg("--format", "png, svg and/or pdf, comma-separated", formats);
            goto out;
        }
        s->formats = 0;
        for (int k = 0; k < nf; k++) {
            int f = rr_plot_format_parse(fm[k]);
            if (f < 0) {
                status = bad_arg("--format", "png, svg or pdf", fm[k]);
                goto out;
            }
            s->formats |= 1u << f;
        }
    }
    if (isfinite(dpi))
        s->dpi = dpi;
    s->max_pixels = budget.max_pixels;
    if (isfinite(w_in)) {
        s->width_in = w_in;
        s->height_in = h_in;
        for (int k = 0; k < s->n_figs; k++)
            s->fig[k].width_in = s->fig[k].height_in = 0;
    }
    if (labels && is_spec(pos[0])) {
        status = bad_arg("--labels", "runs on the command line (a spec names its labels)", labels);
        goto out;
    }
    if (preset)
        rr_plot_set_preset(s, preset);
    if (isfinite(font))
        s->font_pt = font;
    if (family)
        snprintf(s->font_family, sizeof s->font_family, "%s", family);
    if (legend >= 0)
        s->legend_pos = legend;
    if (no_title)
        s->no_title = 1;
    if (no_caption)
        s->no_caption = 1;
    if (svg_text)
        s->svg_text = 1;
    if (grid >= 0)
        s->grid = grid;
    if (angles >= 0)
        s->angles_deg = angles;
    if (!outdir)
        outdir = s->output;

    if (sweep) {
        rr_plot_stats st;
        if (!force && (rc = rr_plot_sweep_outputs_free(outdir, &d)) != RR_OK) {
            rr_cli_error("figures", rc, &d);
            goto out;
        }
        rc = rr_plot_sweep_make(s, pos[0], outdir, &st, &d);
        if (rc != RR_OK) {
            rr_cli_error("figures", rc, &d);
            goto out;
        }
        if (!quiet)
            printf("rollreplay: figures: sweep %s: %d figure%s, %d file%s in %s (%.2f s)\n", pos[0],
                   st.n_figures, st.n_figures == 1 ? "" : "s", st.n_files,
                   st.n_files == 1 ? "" : "s", outdir, st.seconds);
        status = 0;
        goto out;
    }
    if (!force && (rc = rr_plot_set_outputs_free(s, outdir, &d)) != RR_OK) {
        rr_cli_error("figures", rc, &d);
        goto out;
    }
    if (simulate && (rc = simulate_scenes(s, quiet)) != 0) {
        status = rc;
        goto out;
    }
    rc = rr_plot_set_load_runs(s, &d);
    if (rc != RR_OK) {
        rr_cli_error("figures", rc, &d);
        goto out;
    }
    for (int i = 0; i < s->n_runs; i++)
        if (s->run[i].nan_note[0])
            fprintf(stderr,
                    "rollreplay: figures: run %s (%s): warning: not-a-number values (nan), drawn "
                    "as gaps: %s\n",
                    s->run[i].id, s->run[i].traj_path, s->run[i].nan_note);
    rr_plot_stats st;
    rc = rr_plot_set_make(s, outdir, &st, &d);
    if (rc != RR_OK) {
        rr_cli_error("figures", rc, &d);
        goto out;
    }
    if (!quiet)
        printf("rollreplay: figures: %d figure%s, %d file%s in %s (%.2f s)%s%s\n", st.n_figures,
               st.n_figures == 1 ? "" : "s", st.n_files, st.n_files == 1 ? "" : "s", outdir,
               st.seconds, s->report[0] ? "; report " : "", s->report);
    status = 0;
out:
    if (s)
        rr_plot_set_free(s);
    rr_plot_release_fonts();
    free(s);
    free(pos);
    return status;
}
