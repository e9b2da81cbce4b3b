/* test_plot.c - report figures: data-to-pixel mapping on the PNG, SVG structure (one path per
 * series), PDF page size (pdfinfo), maximum error and per-cycle statistics on synthetic runs,
 * figure-spec errors (file, line, key) and a whole figure set with its report. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_plot.h"
#include "rollreplay/rr_scene.h"
#include "rr_test.h"
#include "rr_test_cli.h"

static const char *build_path(const char *rel) {
    static char buf[4][1024];
    static int k = 0;
    const char *root = getenv("RR_BUILD_DIR");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/test_plot_out/%s", root ? root : ".", rel);
    return buf[k];
}

/* ---------------------------------------------------------------- pixel mapping */
/* centroid of the pixels matching a colour class along a row (horizontal scan) or a column */
typedef int (*px_class)(const uint8_t *p);
static int is_black(const uint8_t *p) { return p[0] < 110 && p[1] < 110 && p[2] < 110; }
static int is_dark(const uint8_t *p) { return p[0] < 200 && p[1] < 200 && p[2] < 200; }
static int is_vermillion(const uint8_t *p) { return p[0] > 150 && p[1] < 170 && p[2] < 110; }

static double centroid_col(const rr_image *im, int x, int y0, int y1, px_class cls) {
    double s = 0, n = 0;
    for (int y = y0; y <= y1; y++)
        if (cls(im->rgba + (size_t)y * (size_t)im->stride + 4 * (size_t)x)) {
            s += y + 0.5;
            n++;
        }
    return n ? s / n : NAN;
}

static double centroid_row(const rr_image *im, int y, int x0, int x1, px_class cls) {
    double s = 0, n = 0;
    for (int x = x0; x <= x1; x++)
        if (cls(im->rgba + (size_t)y * (size_t)im->stride + 4 * (size_t)x)) {
            s += x + 0.5;
            n++;
        }
    return n ? s / n : NAN;
}

static void test_pixel_mapping(void) {
    enum { N = 1001 };
    static double t[N], line[N], step[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.01 * i;
        line[i] = 2.0;                       /* horizontal line y = 2 */
        step[i] = t[i] < 6.0 - 1e-9 ? 1 : 4; /* step 1 -> 4 at t = 6 */
    }
    rr_plot_figure f;
    rr_plot_figure_init(&f);
    /* 4 x 3 in at 100 dpi = 400 x 300 px; margins in pt: 36, 14.4, 21.6, 36 = 50, 20, 30, 50 px
     * -> plot area x 50..380 (330 px), y 30..250 (220 px) */
    f.width_in = 4;
    f.height_in = 3;
    f.dpi = 100;
    f.margin_pt[0] = 36;
    f.margin_pt[1] = 14.4;
    f.margin_pt[2] = 21.6;
    f.margin_pt[3] = 36;
    f.n_panels = 1;
    rr_plot_panel *p = &f.panel[0];
    p->xmin = 0, p->xmax = 10, p->ymin = 0, p->ymax = 5;
    p->grid = 0;
    p->legend = 0;
    RR_CHECK(rr_plot_panel_add(p, t, line, N, "line") == RR_OK);
    RR_CHECK(rr_plot_panel_add(p, t, step, N, "step") == RR_OK);
    p->series[0].dash = p->series[1].dash = RR_DASH_SOLID;

    rr_plot_layout L;
    rr_diag d;
    RR_CHECK(rr_plot_layout_compute(&f, &L, &d) == RR_OK);
    RR_CHECK_NEAR(L.panel[0].xmin, 0, 0, 0);
    RR_CHECK_NEAR(L.panel[0].ymax, 5, 0, 0);
    double px, py;
    RR_CHECK(rr_plot_map(&f, &L, 0, RR_PLOT_PNG, 6.0, 2.0, &px, &py) == RR_OK);
    RR_CHECK_NEAR(px, 50 + 0.6 * 330, 1e-6, 0);
    RR_CHECK_NEAR(py, 30 + (1 - 2.0 / 5) * 220, 1e-6, 0);
    RR_CHECK(rr_plot_map(&f, &L, 0, RR_PLOT_SVG, 10.0, 0.0, &px, &py) == RR_OK);
    RR_CHECK_NEAR(px, 380 * 0.72, 1e-6, 0); /* points in vector output */
    RR_CHECK_NEAR(py, 250 * 0.72, 1e-6, 0);

    /* the PNG itself: written, read back, scanned */
    const char *png = build_path("mapping.png");
    RR_CHECK(rr_plot_write(&f, RR_PLOT_PNG, png, &d) == RR_OK);
    rr_image im = {0};
    RR_CHECK(rr_png_read(png, &im, &d) == RR_OK);
    RR_CHECK(im.w == 400 && im.h == 300);
    if (im.w != 400 || im.h != 300)
        return;
    /* the line y = 2 -> row 162 (centre 162.0 between pixel rows) */
    for (int x = 70; x <= 360; x += 29) {
        if (x > 240 && x < 256)
            continue; /* the step's vertical edge */
        RR_CHECK_NEAR(centroid_col(&im, x, 33, 247, is_black), 162.0, 1.0, 0);
    }
    /* the step: low part at row 206, high part at row 74, edge at column 248 */
    RR_CHECK_NEAR(centroid_col(&im, 120, 33, 247, is_vermillion), 206.0, 1.0, 0);
    RR_CHECK_NEAR(centroid_col(&im, 330, 33, 247, is_vermillion), 74.0, 1.0, 0);
    RR_CHECK_NEAR(centroid_row(&im, 110, 53, 377, is_vermillion), 248.0, 1.0, 0);
    RR_CHECK_NEAR(centroid_row(&im, 180, 53, 377, is_vermillion), 248.0, 1.0, 0);
    /* the frame lies on the plot-area border */
    RR_CHECK_NEAR(centroid_row(&im, 140, 45, 55, is_dark), 50.0, 1.0, 0);
    RR_CHECK_NEAR(centroid_col(&im, 300, 245, 255, is_dark), 250.0, 1.0, 0);

    /* at 200 dpi everything scales by 2 */
    f.dpi = 200;
    rr_image im2 = {0};
    RR_CHECK(rr_plot_render_image(&f, &im2, &d) == RR_OK);
    RR_CHECK(im2.w == 800 && im2.h == 600);
    if (im2.w == 800)
        RR_CHECK_NEAR(centroid_col(&im2, 200, 66, 494, is_black), 324.0, 1.0, 0);
    /* deterministic raster */
    rr_image im3 = {0};
    RR_CHECK(rr_plot_render_image(&f, &im3, &d) == RR_OK);
    RR_CHECK(im3.w == im2.w && !memcmp(im2.rgba, im3.rgba, (size_t)im2.stride * (size_t)im2.h));
    rr_image_free(&im);
    rr_image_free(&im2);
    rr_image_free(&im3);
}

/* ---------------------------------------------------------------- SVG and PDF */
static int count_char(const char *s, const char *end, char c) {
    int n = 0;
    for (; s < end; s++)
        n += *s == c;
    return n;
}

static void test_svg_pdf(void) {
    enum { N = 60 };
    static double t[N], y[3][N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.1 * i;
        for (int k = 0; k < 3; k++)
            y[k][i] = (1 + k) * sin(0.9 * t[i] + k) + 0.05 * i * i * 0.01;
    }
    rr_plot_figure f;
    rr_plot_figure_init(&f);
    snprintf(f.title, sizeof f.title, "Three series & <escapes>");
    snprintf(f.caption, sizeof f.caption,
             "A caption long enough to wrap onto a second line of "
             "text below the panels of this figure, to test it.");
    f.width_in = 5;
    f.height_in = 3.5;
    f.n_panels = 1;
    rr_plot_panel *p = &f.panel[0];
    snprintf(p->xlabel, sizeof p->xlabel, "Time (s)");
    snprintf(p->ylabel, sizeof p->ylabel, "Roll angle \xcf\x86 (deg)");
    const char *names[3] = {"9-DOF", "3-DOF", "frozen"};
    for (int k = 0; k < 3; k++)
        RR_CHECK(rr_plot_panel_add(p, t, y[k], N, names[k]) == RR_OK);
    p->n_spans = 1;
    p->spans[0].x0 = 4.5;
    p->spans[0].x1 = INFINITY;
    snprintf(p->spans[0].label, sizeof p->spans[0].label, "after spin-out, not physical");
    rr_diag d;
    const char *svg = build_path("three.svg"), *pdf = build_path("three.pdf");
    RR_CHECK(rr_plot_write(&f, RR_PLOT_SVG, svg, &d) == RR_OK);
    RR_CHECK(rr_plot_write(&f, RR_PLOT_PDF, pdf, &d) == RR_OK);

    size_t len = 0;
    char *s = rr_test_slurp(svg, &len);
    RR_CHECK(s != NULL);
    if (!s)
        return;
    RR_CHECK(!strncmp(s, "<?xml", 5));
    RR_CHECK(strstr(s, "</svg>") != NULL);
    RR_CHECK(strstr(s, "width=\"360pt\"") && strstr(s, "height=\"252pt\""));
    /* well-formed XML, by xmllint where installed */
    char cmd[1200];
    snprintf(cmd, sizeof cmd,
             "command -v xmllint >/dev/null 2>&1 && { xmllint --noout '%s' || "
             "exit 1; } || true",
             svg);
    RR_CHECK(rr_test_sh(cmd) == 0);
    /* one data path per series: the stroke colours of palette 0..2 (black, vermillion, blue) */
    const char *cols[3] = {"stroke:rgb(0%,0%,0%)", "stroke:rgb(83.5%,36.9%,0%)",
                           "stroke:rgb(0%,44.7%,69.8%)"};
    for (int k = 0; k < 3; k++) {
        int long_paths = 0, short_paths = 0, verts = 0;
        for (const char *q = strstr(s, "<path"); q; q = strstr(q + 5, "<path")) {
            const char *e = strstr(q, "/>");
            const char *c = strstr(q, cols[k]);
            if (!e || !c || c > e)
                continue;
            const char *dd = strstr(q, " d=\"");
            if (!dd || dd > e)
                continue;
            int v = count_char(dd, e, 'L') + count_char(dd, e, 'M');
            if (v >= 10) {
                long_paths++;
                verts = v;
            } else {
                short_paths++;
            }
        }
        RR_CHECK_MSG(long_paths == 1, "series %d: %d data paths", k, long_paths);
        RR_CHECK_MSG(short_paths >= 1, "series %d: no legend sample", k); /* legend sample */
        RR_CHECK_MSG(verts >= N / 2 && verts <= N, "series %d: %d vertices", k, verts);
    }
    RR_CHECK(strstr(s, "stroke-dasharray") != NULL); /* series 2 and 3 are dashed / dotted */
    free(s);

    char *pb = rr_test_slurp(pdf, &len);
    RR_CHECK(pb && len > 100 && !strncmp(pb, "%PDF-", 5));
    free(pb);
    snprintf(cmd, sizeof cmd, "pdfinfo '%s' 2>/dev/null", pdf);
    FILE *pi = popen(cmd, "r");
    int seen = 0;
    char line[512];
    while (pi && fgets(line, sizeof line, pi)) {
        double w, h;
        if (sscanf(line, "Page size: %lf x %lf pts", &w, &h) == 2) {
            seen = 1;
            RR_CHECK_NEAR(w, 360, 0.01, 0);
            RR_CHECK_NEAR(h, 252, 0.01, 0);
        }
        int pages;
        if (sscanf(line, "Pages: %d", &pages) == 1)
            RR_CHECK(pages == 1);
    }
    int prc = pi ? pclose(pi) : -1;
    if (rr_test_sh("command -v pdfinfo >/dev/null 2>&1") == 0) {
        RR_CHECK(prc == 0);
        RR_CHECK(seen);
    } else {
        fprintf(stderr, "note: pdfinfo not installed, page size not checked\n");
    }
}

/* ---------------------------------------------------------------- statistics */
static void synth_run(rr_traj *tr, double amp_a, double freq, int cycles, double lag,
                      double t_end) {
    rr_traj_init_empty(tr);
    const int chans[] = {RR_CH_t, RR_CH_swa, RR_CH_ay,    RR_CH_phi,    RR_CH_p,
                         RR_CH_r, RR_CH_rcf, RR_CH_phidd, RR_CH_cgrise, RR_CH_spun};
    int n = (int)(t_end / 0.01) + 1;
    for (size_t k = 0; k < sizeof chans / sizeof chans[0]; k++) {
        int rc = rr_traj_add_channel(tr, chans[k]);
        RR_ASSERT(rc == RR_OK);
    }
    int rc = rr_traj_reserve(tr, n);
    RR_ASSERT(rc == RR_OK);
    for (int i = 0; i < n; i++) {
        double row[RR_TRAJ_NCH], t = 0.01 * i, tau = t - 1.0;
        for (int c = 0; c < RR_TRAJ_NCH; c++)
            row[c] = NAN;
        int on = tau > 0 && tau < cycles / freq;
        row[RR_CH_t] = t;
        row[RR_CH_swa] = on ? 4.7 * sin(2 * RR_PI * freq * tau) : 0;
        double tl = tau - lag;
        row[RR_CH_ay] = tl > 0 ? amp_a * (1 + 0.1 * tl) * sin(2 * RR_PI * freq * tl) : 0;
        row[RR_CH_phi] = 0.01 * row[RR_CH_ay];
        row[RR_CH_p] = 0.02 * row[RR_CH_ay];
        row[RR_CH_r] = 0.05 * row[RR_CH_ay];
        row[RR_CH_rcf] = 7.3575 - 0.8 * fabs(row[RR_CH_ay]);
        row[RR_CH_phidd] = 0.3 * row[RR_CH_ay];
        row[RR_CH_cgrise] = 0.0001 * fabs(row[RR_CH_ay]);
        row[RR_CH_spun] = 0;
        rc = rr_traj_append(tr, row);
        RR_ASSERT(rc == RR_OK);
    }
}

static void test_max_error(void) {
    rr_traj a, b;
    synth_run(&a, 5.5, 0.5, 3, 0.2, 8.0);
    synth_run(&b, 5.0, 0.5, 3, 0.2, 8.0);
    rr_plot_error e;
    RR_CHECK(rr_plot_max_error(&a, &b, RR_CH_ay, INFINITY, &e) == RR_OK);
    /* both scale the same shape: peaks 5.5 k and 5 k -> +10 %, pointwise also 10 % */
    RR_CHECK_NEAR(e.peak, 0.10, 1e-9, 0);
    RR_CHECK_NEAR(e.pointwise, 0.10, 1e-9, 0);
    RR_CHECK_NEAR(e.t_cmp, 8.0, 1e-9, 0);
    /* compared only up to t = 2.3 s (first peak at 1.2 + 0.5 = 1.7 s): same ratio, smaller peaks */
    RR_CHECK(rr_plot_max_error(&a, &b, RR_CH_ay, 2.3, &e) == RR_OK);
    RR_CHECK_NEAR(e.t_cmp, 2.3, 1e-12, 0);
    RR_CHECK_NEAR(e.max_b, 5.0 * (1 + 0.1 * 0.5), 5e-3, 0);
    RR_CHECK_NEAR(e.peak, 0.10, 1e-9, 0);
    /* a missing channel */
    RR_CHECK(rr_plot_max_error(&a, &b, RR_CH_fz1, INFINITY, &e) == RR_ENOTFOUND);

    /* per-cycle statistics: 3 cycles of 2 s from t = 1 s, lag 0.2 s */
    rr_cycle_stats cyc[8];
    int n = rr_plot_cycles_from_traj(&a, 4.5, cyc, 8);
    RR_CHECK(n == 3);
    if (n == 3) {
        for (int k = 0; k < 3; k++) {
            RR_CHECK(cyc[k].index == k + 1);
            RR_CHECK_NEAR(cyc[k].t0, 1.0 + 2 * k, 0.011, 0);
            RR_CHECK_NEAR(cyc[k].t1, 3.0 + 2 * k, 0.011, 0);
            RR_CHECK_NEAR(cyc[k].lag_s, 0.2, 0.011, 0);
        }
        /* cycle 2 spans 3..5 s: ay peak near tl = 2.5 -> 5.5 * 1.25 (sampled at 10 ms) */
        RR_CHECK_NEAR(cyc[1].max_abs_ay, 5.5 * (1 + 0.1 * 3.5), 0.02, 0);
        RR_CHECK_NEAR(cyc[1].min_rcf, 7.3575 - 0.8 * cyc[1].max_abs_ay, 1e-9, 0);
        RR_CHECK_NEAR(cyc[1].max_abs_phi, 0.01 * cyc[1].max_abs_ay, 1e-12, 0);
        RR_CHECK(!cyc[0].after_spinout && cyc[1].after_spinout && cyc[2].after_spinout);
    }
    rr_traj_free(&a);
    rr_traj_free(&b);
}

/* ---------------------------------------------------------------- specs */
typedef struct bad_case {
    const char *file;
    int status;
    int line; /* 0: not checked */
    const char *key;
    int at_load_runs; /* the error shows when the runs are read */
} bad_case;

/* The figures recompute a sine run's cycles from its trajectory with the simulator's definition:
 * the same windows, lags and extremes as summary.json's (10 ms rows against 1 ms steps). */
static void test_cycles_match_simulator(void) {
    rr_scene sc;
    rr_diag d;
    RR_CHECK(rr_scene_load(rr_test_src("scenes/paper/sine03_9dof.yaml"), NULL, 0, &sc, &d) ==
             RR_OK);
    rr_traj tr;
    RR_CHECK(rr_traj_init(&tr, 16) == RR_OK);
    rr_run_result *res = calloc(1, sizeof *res);
    RR_CHECK(rr_simulate(&sc.model, &sc.maneuver, &sc.sim, &tr, res, NULL, NULL, &d) == RR_OK);
    const rr_metrics *mt = &res->metrics;
    rr_cycle_stats cyc[RR_MAX_CYCLES];
    int n = rr_plot_cycles_from_traj(&tr, mt->t_spinout, cyc, RR_MAX_CYCLES);
    RR_CHECK(mt->n_cycles == 3 && n == 3);
    for (int k = 0; k < n && k < mt->n_cycles; k++) {
        const rr_cycle_stats *a = &mt->cycles[k], *b = &cyc[k];
        RR_CHECK(a->index == b->index);
        RR_CHECK_NEAR(b->t0, a->t0, 1e-6, 0);
        RR_CHECK_NEAR(b->t1, a->t1, 1e-5, 0);
        RR_CHECK_MSG(isfinite(a->lag_s) && a->lag_s > 0, "cycle %d lag %g", k + 1, a->lag_s);
        RR_CHECK_NEAR(b->lag_s, a->lag_s, 1e-3, 0);
        RR_CHECK_NEAR(b->max_abs_ay, a->max_abs_ay, 0, 2e-3);
        RR_CHECK_NEAR(b->max_abs_phi, a->max_abs_phi, 0, 2e-3);
        RR_CHECK(a->after_spinout == b->after_spinout);
    }
    free(res);
    rr_traj_free(&tr);
    rr_scene_free(&sc);
}

static void test_bad_specs(void) {
    const bad_case cases[] = {
        {"unknown_channel.yaml", RR_EPARSE, 9, "panels.y", 0},
        {"undefined_run.yaml", RR_EPARSE, 9, "panels.runs", 0},
        {"unknown_key.yaml", RR_EPARSE, 3, "colour", 0},
        {"wrong_type.yaml", RR_EPARSE, 2, "dpi", 0},
        {"bad_stat.yaml", RR_EPARSE, 8, "panels.cycles", 0},
        {"syntax.yaml", RR_EPARSE, 3, "yaml", 0}, /* libfyaml's own line (was one past it) */
        {"explicit_key.yaml", RR_EPARSE, 4, "yaml", 0},
        {"missing_run.yaml", RR_ENOTFOUND, 3, "runs.ghost", 1},
        {"empty_trajectory.yaml", RR_EPARSE, 3, "runs.empty", 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const bad_case *c = &cases[i];
        char rel[256];
        snprintf(rel, sizeof rel, "tests/data/bad/figures/%s", c->file);
        rr_plot_set *s = calloc(1, sizeof *s);
        rr_plot_set_init(s);
        rr_diag d;
        rr_diag_clear(&d);
        int rc = rr_plot_set_load(rr_test_src(rel), s, &d);
        if (c->at_load_runs) {
            RR_CHECK_MSG(rc == RR_OK, "%s: load %d", c->file, rc);
            rc = rr_plot_set_load_runs(s, &d);
        }
        char msg[2048];
        rr_diag_format(&d, msg, sizeof msg);
        fprintf(stderr, "  %s -> %s\n", c->file, msg);
        RR_CHECK_MSG(rc == c->status, "%s: status %d, expected %d", c->file, rc, c->status);
        if (c->line)
            RR_CHECK_MSG(d.line == c->line, "%s: line %d, expected %d", c->file, d.line, c->line);
        RR_CHECK_MSG(!strcmp(d.key, c->key), "%s: key '%s', expected '%s'", c->file, d.key, c->key);
        RR_CHECK_MSG(strstr(d.file, c->file) != NULL, "%s: file '%s'", c->file, d.file);
        RR_CHECK_MSG(d.expected[0] != '\0', "%s: no 'expected'", c->file);
        rr_plot_set_free(s);
        free(s);
    }
}

/* a whole set: two synthetic runs on disk, a spec naming them, figures and report out */
static void test_set(void) {
    rr_traj a, b;
    synth_run(&a, 5.5, 0.5, 3, 0.2, 8.0);
    synth_run(&b, 5.0, 0.5, 3, 0.2, 8.0);
    rr_diag d;
    rr_mkdirs(build_path("runs/a"), &d);
    rr_mkdirs(build_path("runs/b"), &d);
    RR_CHECK(rr_traj_write(build_path("runs/a/trajectory.csv"), &a, &d) == RR_OK);
    RR_CHECK(rr_traj_write(build_path("runs/b/trajectory.csv"), &b, &d) == RR_OK);
    rr_traj_free(&a);
    rr_traj_free(&b);
    const char *spec = build_path("set.yaml");
    FILE *f = fopen(spec, "w");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "title: Synthetic set\nreport: REPORT.md\nformats: [png, svg]\ndpi: 80\n"
            "runs:\n  a: {path: %s, label: \"9-DOF\"}\n  b: {path: %s, label: \"3-DOF\"}\n"
            "figures:\n"
            "  - name: ay\n    compare: true\n    paper_error_pct: 10.0\n"
            "    panels:\n      - {y: ay, runs: [a, b]}\n"
            "  - name: rcf_cycles\n    size_in: [6, 5]\n    panels:\n"
            "      - {y: rcf, runs: [a, b]}\n      - {cycles: min_rcf, runs: [a, b]}\n"
            "  - name: xy\n    panels:\n      - {x: ay, y: phi, runs: [a]}\n"
            "claims:\n"
            "  - {id: c1, text: \"a peaks about 10 %% above b\", kind: peak_error, runs: [a, b], "
            "channel: ay, min: 0.05, max: 0.2}\n"
            "  - {id: c2, text: \"a peaks below b\", kind: peak_error, runs: [a, b], channel: ay, "
            "max: 0.0}\n"
            "  - {id: c3, text: \"min RCF positive\", kind: cycle_positive, runs: [b], "
            "stat: min_rcf}\n",
            build_path("runs/a"), build_path("runs/b"));
    fclose(f);
    rr_plot_set *s = calloc(1, sizeof *s);
    rr_plot_set_init(s);
    int rc = rr_plot_set_load(spec, s, &d);
    char msg[2048];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(rc == RR_OK, "%s", msg);
    RR_CHECK(s->n_runs == 2 && s->n_figs == 3 && s->n_claims == 3);
    RR_CHECK(rr_plot_set_load_runs(s, &d) == RR_OK);
    RR_CHECK(s->run[0].cycles_source == 2 && s->run[0].n_cycles == 3);
    rr_plot_stats st;
    rc = rr_plot_set_make(s, build_path("set_out"), &st, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(rc == RR_OK, "%s", msg);
    RR_CHECK(st.n_figures == 3 && st.n_files == 3 * 2 + 1);
    struct stat sb;
    RR_CHECK(stat(build_path("set_out/rcf_cycles.png"), &sb) == 0 && sb.st_size > 1000);
    RR_CHECK(stat(build_path("set_out/xy.svg"), &sb) == 0);
    RR_CHECK(stat(build_path("set_out/ay.pdf"), &sb) != 0); /* not asked for */
    char *rep = rr_test_slurp(build_path("set_out/REPORT.md"), NULL);
    RR_CHECK(rep != NULL);
    if (rep) {
        RR_CHECK(strstr(rep, "+10.00 % peak (pointwise 10.00 %)") != NULL);
        RR_CHECK(strstr(rep, "| a peaks about 10 % above b |") != NULL);
        /* c1 reproduced, c2 not, c3 reproduced */
        const char *c1 = strstr(rep, "above b |"), *c2 = strstr(rep, "peaks below b |");
        RR_CHECK(c1 && strstr(c1, "**reproduced**") && strstr(c1, "**reproduced**") < c2);
        RR_CHECK(c2 && strstr(c2, "**not reproduced**"));
        RR_CHECK(strstr(rep, "2 of 3 claims reproduced") != NULL);
        RR_CHECK(strstr(rep, "![ay](ay.png)") != NULL);
        free(rep);
    }
    rr_plot_set_free(s);
    free(s);
}

/* ---------------------------------------------------------------- publication options */
static int inside(const rr_plot_text *t, double x0, double y0, double x1, double y1) {
    const double e = 0.01;
    return t->x0 >= x0 - e && t->y0 >= y0 - e && t->x1 <= x1 + e && t->y1 <= y1 + e;
}

/* every text of every figure of a set with long labels, spin-out notes naming three runs and
 * two-panel figures lies inside the canvas at both journal presets (with and without captions);
 * span notes and inside legends lie inside their panel; the y label reads whole */
static void test_journal_extents(void) {
    rr_traj tr[3];
    rr_diag d;
    const char *ids[3] = {"a", "b", "c"};
    for (int k = 0; k < 3; k++) {
        synth_run(&tr[k], 5.0 + 0.5 * k, 0.5, 3, 0.2, 8.0);
        for (int i = 0; i < tr[k].nrows; i++)
            tr[k].col[RR_CH_spun][i] = tr[k].col[RR_CH_t][i] >= 2.0 + 0.3 * k;
        char dir[64], path[96];
        snprintf(dir, sizeof dir, "jruns/%s", ids[k]);
        rr_mkdirs(build_path(dir), &d);
        snprintf(path, sizeof path, "%s/trajectory.csv", dir);
        RR_CHECK(rr_traj_write(build_path(path), &tr[k], &d) == RR_OK);
        rr_traj_free(&tr[k]);
    }
    const char *spec = build_path("jset.yaml");
    FILE *f = fopen(spec, "w");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "title: Journal set\nformats: [png]\ndpi: 60\n"
            "runs:\n  a: {path: %s, label: \"9-DOF, zu = 0, hs 0.45 m\"}\n"
            "  b: {path: %s, label: \"3-DOF Segel, hs 0.45 m\"}\n"
            "  c: {path: %s, label: \"9-DOF, 1.4 Ks, paper load path\"}\n"
            "figures:\n"
            "  - name: ay\n    title: \"Lateral acceleration, fishhook 270 deg at 75 km/h: "
            "three models compared\"\n    compare: true\n    caption: \"A long caption that "
            "has to wrap several times at a single column width without running off.\"\n"
            "    panels:\n      - {y: ay, runs: [a, b, c]}\n"
            "  - name: two\n    size_in: [6.4, 5.6]\n    panels:\n"
            "      - {y: cgrise, runs: [a, b, c], weight: 1.2}\n"
            "      - {cycles: max_abs_ay, runs: [a, b, c]}\n"
            "  - name: same\n    size_in: [6.4, 5.6]\n    panels:\n"
            "      - {y: phi, runs: [a]}\n      - {y: phi, runs: [b]}\n",
            build_path("jruns/a"), build_path("jruns/b"), build_path("jruns/c"));
    fclose(f);
    static const char *presets[2] = {"single", "double"};
    for (int pr = 0; pr < 2; pr++)
        for (int cap = 0; cap < 2; cap++) {
            rr_plot_set *s = calloc(1, sizeof *s);
            rr_plot_set_init(s);
            RR_CHECK(rr_plot_set_load(spec, s, &d) == RR_OK);
            RR_CHECK(rr_plot_set_preset(s, presets[pr]) == RR_OK);
            RR_CHECK(s->preset_width_in == (pr ? 7.0 : 3.5));
            RR_CHECK(rr_plot_set_load_runs(s, &d) == RR_OK);
            for (int k = 0; k < s->n_figs; k++) {
                rr_plot_figure *fig = malloc(sizeof *fig);
                double *scratch = malloc((rr_plot_fig_scratch_len(s, k) + 1) * sizeof(double));
                RR_CHECK(rr_plot_fig_build(s, k, fig, scratch, &d) == RR_OK);
                if (!cap) /* as the preset draws it: no title, no caption */
                    fig->title[0] = fig->caption[0] = '\0';
                RR_CHECK(fig->width_in == (pr ? 7.0 : 3.5));
                rr_plot_layout L;
                char msg[1024];
                int rc = rr_plot_layout_compute(fig, &L, &d);
                rr_diag_format(&d, msg, sizeof msg);
                RR_CHECK_MSG(rc == RR_OK, "%s %s: %s", presets[pr], s->fig[k].name, msg);
                rr_plot_text texts[256];
                int n = 0;
                RR_CHECK(rr_plot_texts(fig, texts, 256, &n, &d) == RR_OK);
                RR_CHECK(n > 10 && n <= 256);
                int spans = 0, ylabels = 0;
                for (int t = 0; t < n && t < 256; t++) {
                    const rr_plot_text *x = &texts[t];
                    RR_CHECK_MSG(inside(x, 0, 0, L.width_pt, L.height_pt),
                                 "%s/%s: '%s' (role %d) at [%.1f %.1f %.1f %.1f] leaves the "
                                 "%.0f x %.0f pt canvas",
                                 presets[pr], s->fig[k].name, x->text, x->role, x->x0, x->y0, x->x1,
                                 x->y1, L.width_pt, L.height_pt);
                    if (x->panel >= 0 &&
                        (x->role == RR_TEXT_SPAN ||
                         (x->role == RR_TEXT_LEGEND && !L.panel[x->panel].legend_above))) {
                        const int i = x->panel;
                        RR_CHECK_MSG(
                            inside(x, L.panel[i].x, L.panel[i].y, L.panel[i].x + L.panel[i].w,
                                   L.panel[i].y + L.panel[i].h),
                            "%s/%s: '%s' leaves panel %d", presets[pr], s->fig[k].name, x->text, i);
                    }
                    if (x->role == RR_TEXT_SPAN) {
                        spans++;
                        /* the note never loses a run ("", )" left behind by a cut) */
                        RR_CHECK(!strstr(x->text, ", )"));
                    }
                    ylabels += x->role == RR_TEXT_YLABEL;
                    /* no error summary in an axis label */
                    if (x->role == RR_TEXT_XLABEL)
                        RR_CHECK(!strstr(x->text, "error"));
                }
                RR_CHECK(spans >= 1);
                RR_CHECK(ylabels >= fig->n_panels);
                /* the span note names all three runs, wrapped over lines */
                char all[1024] = "";
                for (int t = 0; t < n && t < 256; t++)
                    if (texts[t].role == RR_TEXT_SPAN && texts[t].panel == 0) {
                        strncat(all, texts[t].text, sizeof all - strlen(all) - 2);
                        strcat(all, " ");
                    }
                if (strcmp(s->fig[k].name, "same"))
                    RR_CHECK_MSG((strstr(all, "3-DOF Segel") && strstr(all, "paper load path") &&
                                  strstr(all, "zu = 0")) ||
                                     strstr(all, "first at 2.00 s"),
                                 "%s/%s: %s", presets[pr], s->fig[k].name, all);
                if (!strcmp(s->fig[k].name, "same")) {
                    /* two panels of one quantity share their y limits */
                    RR_CHECK(L.panel[0].ymin == L.panel[1].ymin &&
                             L.panel[0].ymax == L.panel[1].ymax);
                }
                if (!strcmp(s->fig[k].name, "two")) /* every cycle labelled: 1, 2, 3 */
                    RR_CHECK(L.panel[1].xstep == 1);
                free(scratch);
                free(fig);
            }
            rr_plot_set_free(s);
            free(s);
        }
    rr_plot_set *s = calloc(1, sizeof *s);
    rr_plot_set_init(s);
    RR_CHECK(rr_plot_set_preset(s, "triple") == RR_EINVAL);
    free(s);
}

/* PDF bytes are the same twice (no CreationDate); --svg-text keeps <text> elements; the legend
 * places and the subscript markup */
static void test_publication_output(void) {
    static double t[200], y[200];
    for (int i = 0; i < 200; i++) {
        t[i] = 0.05 * i;
        y[i] = sin(t[i]);
    }
    rr_plot_figure *f = malloc(sizeof *f);
    rr_plot_figure_init(f);
    f->n_panels = 1;
    snprintf(f->title, sizeof f->title, "Fig <1> & \"two\"");
    snprintf(f->panel[0].ylabel, sizeof f->panel[0].ylabel,
             "Lateral acceleration a_y (m/s\xc2\xb2)");
    snprintf(f->panel[0].xlabel, sizeof f->panel[0].xlabel, "Time (s)");
    rr_plot_panel_add(&f->panel[0], t, y, 200, "hs0.45");
    rr_diag d;
    size_t la = 0, lb = 0;
    RR_CHECK(rr_plot_write(f, RR_PLOT_PDF, build_path("det_a.pdf"), &d) == RR_OK);
    RR_CHECK(rr_plot_write(f, RR_PLOT_PDF, build_path("det_b.pdf"), &d) == RR_OK);
    char *a = rr_test_slurp(build_path("det_a.pdf"), &la),
         *b = rr_test_slurp(build_path("det_b.pdf"), &lb);
    RR_CHECK(a && b && la == lb && la > 500 && !memcmp(a, b, la));
    int has_date = 0;
    for (size_t k = 0; a && k + 12 <= la; k++)
        has_date |= !memcmp(a + k, "CreationDate", 12);
    RR_CHECK(!has_date);
    free(a);
    free(b);
    RR_CHECK(rr_plot_write(f, RR_PLOT_SVG, build_path("glyphs.svg"), &d) == RR_OK);
    f->svg_text = 1;
    RR_CHECK(rr_plot_write(f, RR_PLOT_SVG, build_path("text.svg"), &d) == RR_OK);
    char *g = rr_test_slurp(build_path("glyphs.svg"), NULL),
         *x = rr_test_slurp(build_path("text.svg"), NULL);
    RR_CHECK(g && !strstr(g, "<text"));
    RR_CHECK(x && strstr(x, "<text") && strstr(x, ">hs0.45</text>") &&
             strstr(x, "Fig &lt;1&gt; &amp; &quot;two&quot;</text>") &&
             strstr(x, "font-family=\"DejaVu Sans\""));
    /* the subscript is its own smaller text piece: "Lateral acceleration a" then "y" */
    RR_CHECK(x && strstr(x, ">Lateral acceleration a</text>") && strstr(x, ">y</text>"));
    RR_CHECK(x && strstr(x, "</g>\n</svg>"));
    free(g);
    free(x);
    /* legend names and places: a corner puts it there; none draws none */
    RR_CHECK(rr_plot_legend_parse("upper left") == RR_LEGEND_NW);
    RR_CHECK(rr_plot_legend_parse("outside") == RR_LEGEND_OUTSIDE);
    RR_CHECK(rr_plot_legend_parse("middle") == -1);
    rr_plot_layout L;
    rr_plot_text texts[64];
    int n;
    for (int pos = 0; pos < RR_LEGEND_N_POS; pos++) {
        f->legend_pos = pos;
        RR_CHECK(rr_plot_layout_compute(f, &L, &d) == RR_OK);
        RR_CHECK(rr_plot_texts(f, texts, 64, &n, &d) == RR_OK);
        const rr_plot_text *lg = NULL;
        for (int k = 0; k < n && k < 64; k++)
            if (texts[k].role == RR_TEXT_LEGEND)
                lg = &texts[k];
        const double cx = L.panel[0].x + L.panel[0].w / 2, cy = L.panel[0].y + L.panel[0].h / 2;
        switch (pos) {
        case RR_LEGEND_NONE:
            RR_CHECK(lg == NULL);
            break;
        case RR_LEGEND_OUTSIDE:
            RR_CHECK(lg && L.panel[0].legend_above && lg->y1 < L.panel[0].y);
            break;
        case RR_LEGEND_NE:
            RR_CHECK(lg && lg->x0 > cx && lg->y1 < cy);
            break;
        case RR_LEGEND_NW:
            RR_CHECK(lg && lg->x1 < cx && lg->y1 < cy);
            break;
        case RR_LEGEND_SE:
            RR_CHECK(lg && lg->x0 > cx && lg->y0 > cy);
            break;
        case RR_LEGEND_SW:
            RR_CHECK(lg && lg->x1 < cx && lg->y0 > cy);
            break;
        default: /* best: a sine over the whole width leaves room in the middle band */
            RR_CHECK(lg && !L.panel[0].legend_above);
            break;
        }
    }
    rr_plot_legend_name(RR_LEGEND_BEST);
    RR_CHECK(!strcmp(rr_plot_legend_name(RR_LEGEND_SW), "sw"));
    free(f);
}

int main(void) {
    rr_diag d;
    rr_mkdirs(build_path(""), &d);
    RR_RUN(test_journal_extents);
    RR_RUN(test_publication_output);
    RR_RUN(test_pixel_mapping);
    RR_RUN(test_svg_pdf);
    RR_RUN(test_max_error);
    RR_RUN(test_cycles_match_simulator);
    RR_RUN(test_bad_specs);
    RR_RUN(test_set);
    rr_plot_release_fonts();
    return RR_TEST_RESULT();
}
