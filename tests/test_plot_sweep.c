/* test_plot_sweep.c - sweep figures: the filled map with its contour (pixels against the
 * analytic field z = x - y, whose bilinear interpolation is exact and whose zero contour is the
 * diagonal), the results table reader (rr_table_read) and rr_plot_sweep_make on a small table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_plot.h"
#include "rr_test.h"

static const char *build_path(const char *rel) {
    static char buf[4][1024];
    static int k = 0;
    const char *root = getenv("RR_BUILD_DIR");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/test_plot_sweep_out/%s", root ? root : ".", rel);
    return buf[k];
}

static const unsigned char *px_at(const rr_image *im, double x, double y) {
    int ix = (int)floor(x), iy = (int)floor(y);
    if (ix < 0)
        ix = 0;
    if (iy < 0)
        iy = 0;
    if (ix >= im->w)
        ix = im->w - 1;
    if (iy >= im->h)
        iy = im->h - 1;
    return im->rgba + (size_t)iy * (size_t)im->stride + 4 * (size_t)ix;
}

/* the diverging colour of the band holding v (the drawing's rule, written out again) */
static void expected_color(double v, double lo, double hi, double step, double rgb[3]) {
    static const double red[3] = {0.698, 0.094, 0.169}, mid[3] = {0.969, 0.969, 0.969},
                        blue[3] = {0.129, 0.400, 0.675};
    double b = (floor(v / (0.5 * step)) + 0.5) * 0.5 * step;
    double t = b < 0 ? -b / -lo : b / hi;
    const double *end = b < 0 ? red : blue;
    for (int c = 0; c < 3; c++)
        rgb[c] = mid[c] + (end[c] - mid[c]) * (0.15 + 0.85 * t);
}

static void test_field(void) {
    static double gx[4] = {0, 1, 2, 3}, gy[4] = {0, 1, 2, 3}, z[16];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++)
            z[j * 4 + i] = gx[i] - gy[j];
    z[3 * 4 + 0] = NAN; /* node (0, 3): the cell [0,1] x [2,3] has no value */
    rr_plot_field fz;
    memset(&fz, 0, sizeof fz);
    fz.x = gx;
    fz.y = gy;
    fz.z = z;
    fz.nx = fz.ny = 4;
    fz.zmin = -3;
    fz.zmax = 3;
    fz.diverging = 1;
    fz.level = 0;
    snprintf(fz.level_label, sizeof fz.level_label, "RCF = 0");
    snprintf(fz.zlabel, sizeof fz.zlabel, "min RCF");
    static double mx[1] = {3}, my[1] = {0};

    rr_plot_figure f;
    rr_plot_figure_init(&f);
    f.width_in = 4;
    f.height_in = 3;
    f.dpi = 100;
    f.margin_pt[0] = 36;
    f.margin_pt[1] = 72; /* room for the colour bar */
    f.margin_pt[2] = 21.6;
    f.margin_pt[3] = 36;
    f.n_panels = 1;
    rr_plot_panel *p = &f.panel[0];
    p->xmin = 0, p->xmax = 3, p->ymin = 0, p->ymax = 3;
    p->grid = 0;
    p->field = &fz;
    RR_CHECK(rr_plot_panel_add(p, mx, my, 1, "spun out") == RR_OK);
    p->series[0].markers = 2;
    p->series[0].marker_shape = 5;

    rr_plot_layout L;
    rr_diag d;
    RR_CHECK(rr_plot_layout_compute(&f, &L, &d) == RR_OK);
    RR_CHECK_NEAR(L.panel[0].zmin, -3, 0, 0);
    RR_CHECK_NEAR(L.panel[0].zmax, 3, 0, 0);
    RR_CHECK_NEAR(L.panel[0].zstep, 1, 0, 0);
    rr_image im = {0};
    RR_CHECK(rr_plot_render_image(&f, &im, &d) == RR_OK);
    if (!im.rgba)
        return;
    double x, y, rgb[3];
    /* colours of the bands at points away from band edges: z = 2.2 (blue side), -1.3 (red) */
    const double pts[3][2] = {{2.5, 0.3}, {1.5, 2.8}, {2.9, 2.1}};
    for (int k = 0; k < 3; k++) {
        double v = pts[k][0] - pts[k][1];
        rr_plot_map(&f, &L, 0, RR_PLOT_PNG, pts[k][0], pts[k][1], &x, &y);
        const unsigned char *q = px_at(&im, x, y);
        expected_color(v, -3, 3, 1, rgb);
        for (int c = 0; c < 3; c++)
            RR_CHECK_NEAR(q[c], rgb[c] * 255, 2.5, 0);
    }
    /* the cell with a missing corner: blank nearest to it, the nearest node's band elsewhere */
    rr_plot_map(&f, &L, 0, RR_PLOT_PNG, 0.25, 2.75, &x, &y);
    const unsigned char *q = px_at(&im, x, y);
    RR_CHECK(q[0] == 255 && q[1] == 255 && q[2] == 255);
    rr_plot_map(&f, &L, 0, RR_PLOT_PNG, 0.8, 2.2, &x, &y);
    q = px_at(&im, x, y);
    expected_color(-1, -3, 3, 1, rgb); /* node (1, 2) */
    for (int c = 0; c < 3; c++)
        RR_CHECK_NEAR(q[c], rgb[c] * 255, 2.5, 0);
    /* the zero contour is the diagonal: dark on it, not dark a little off it */
    for (double t = 0.2; t < 2.0; t += 0.3) {
        if (t > 0.9 && t < 1.6)
            continue; /* the label sits around the middle */
        rr_plot_map(&f, &L, 0, RR_PLOT_PNG, t, t, &x, &y);
        q = px_at(&im, x, y);
        RR_CHECK_MSG(q[0] < 60 && q[1] < 60 && q[2] < 60, "contour at (%g, %g): %d %d %d", t, t,
                     q[0], q[1], q[2]);
        rr_plot_map(&f, &L, 0, RR_PLOT_PNG, t + 0.15, t - 0.15, &x, &y);
        q = px_at(&im, x, y);
        RR_CHECK(q[0] > 100 || q[1] > 100 || q[2] > 100);
    }
    /* the label on the line, inside the plot area; the colour bar's label beside it */
    rr_plot_text tx[64];
    int n = 0, label = 0, bar = 0;
    RR_CHECK(rr_plot_texts(&f, tx, 64, &n, &d) == RR_OK);
    const double px0 = L.panel[0].x, py0 = L.panel[0].y, pw = L.panel[0].w, ph = L.panel[0].h;
    for (int k = 0; k < n && k < 64; k++) {
        if (!strcmp(tx[k].text, "RCF = 0")) {
            label++;
            RR_CHECK(tx[k].x0 >= px0 && tx[k].x1 <= px0 + pw && tx[k].y0 >= py0 &&
                     tx[k].y1 <= py0 + ph);
        }
        if (!strcmp(tx[k].text, "min RCF")) {
            bar++;
            RR_CHECK(tx[k].x0 > px0 + pw && tx[k].x1 <= L.width_pt);
        }
    }
    RR_CHECK(label == 1 && bar == 1);
    /* the colour bar: the band of z = 2.75 right of the plot area near the top */
    expected_color(2.75, -3, 3, 1, rgb);
    q = px_at(&im, (px0 + pw + 8 + 5) * 100 / 72.0, (py0 + ph * (0.25 / 6)) * 100 / 72.0);
    for (int c = 0; c < 3; c++)
        RR_CHECK_NEAR(q[c], rgb[c] * 255, 2.5, 0);
    rr_image_free(&im);
}

static int write_text(const char *path, const char *text) {
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}

static int file_has(const char *path, const char *needle) {
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char buf[8192];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return strstr(buf, needle) != NULL;
}

static int exists(const char *path) {
    struct stat sb;
    return stat(path, &sb) == 0 && sb.st_size > 0;
}

/* a 3 x 3 study: min_rcf = a/10 - b, one spun-out case */
static const char *const table3x3 =
    "# sweep = tiny\n"
    "# cases = 9\n"
    "index,input_hash,a_kmh,b,status,message,t_end_s,min_rcf,max_abs_phi_rad,t_spinout_s\n"
    "0,h0,10,1,ok,,6,0,0.1,\n"
    "1,h1,10,2,ok,,6,-1,0.1,\n"
    "2,h2,10,3,ok,,6,-2,0.1,\n"
    "3,h3,20,1,ok,,6,1,0.2,\n"
    "4,h4,20,2,ok,,6,0,0.2,\n"
    "5,h5,20,3,ok,,6,-1,0.2,\n"
    "6,h6,30,1,spun_out,,6,2,0.3,2.5\n"
    "7,h7,30,2,ok,,6,1,0.3,\n"
    "8,h8,30,3,ok,,6,0,0.3,\n";

static void test_table(void) {
    rr_diag d;
    const char *p = build_path("t1.csv");
    RR_CHECK(write_text(p, table3x3) == 0);
    rr_table t;
    RR_CHECK(rr_table_read(p, &t, &d) == RR_OK);
    RR_CHECK(t.nrows == 9 && t.ncols == 10);
    RR_CHECK(t.key_col == 2 && t.n_keys == 2);
    RR_CHECK(rr_table_meta(&t, "sweep") && !strcmp(rr_table_meta(&t, "sweep"), "tiny"));
    RR_CHECK(rr_table_find(&t, "min_rcf") == 7);
    RR_CHECK(!strcmp(rr_table_text(&t, 6, 4), "spun_out"));
    RR_CHECK_NEAR(rr_table_num(&t, 6, 9), 2.5, 0, 0);
    RR_CHECK(isnan(rr_table_num(&t, 0, 9))); /* empty */
    RR_CHECK(isnan(rr_table_num(&t, 0, 4))); /* text */
    rr_table_free(&t);
    /* a short row names its line */
    const char *p2 = build_path("t2.csv");
    RR_CHECK(write_text(p2, "# sweep = x\nindex,input_hash,k,status\n0,h,1,ok\n1,h\n") == 0);
    rr_diag_clear(&d);
    RR_CHECK(rr_table_read(p2, &t, &d) == RR_EPARSE);
    RR_CHECK(d.line == 4 && strstr(d.file, "t2.csv"));
    RR_CHECK(t.nrows == 0 && t.cell == NULL);
    /* no header */
    RR_CHECK(write_text(p2, "# only = comments\n") == 0);
    RR_CHECK(rr_table_read(p2, &t, &d) == RR_EPARSE);
}

static void test_sweep_make(void) {
    rr_diag d;
    const char *dir = build_path("sweep");
    RR_CHECK(rr_mkdirs(dir, &d) == RR_OK);
    char path[1400], out[1200];
    snprintf(path, sizeof path, "%s/results.csv", dir);
    RR_CHECK(write_text(path, table3x3) == 0);
    snprintf(out, sizeof out, "%s/figures", dir);
    rr_plot_set *style = calloc(1, sizeof *style);
    rr_plot_set_init(style);
    style->formats = 1u << RR_PLOT_PNG;
    rr_plot_stats st;
    rr_diag_clear(&d);
    RR_CHECK_MSG(rr_plot_sweep_make(style, dir, out, &st, &d) == RR_OK, "%s", d.msg);
    RR_CHECK(st.n_figures == 3 && st.n_files == 4); /* 3 PNGs + FIGURES.md */
    snprintf(path, sizeof path, "%.1200s/FIGURES.md", out);
    RR_CHECK(file_has(path, "`min_rcf_vs_a_kmh`"));
    RR_CHECK(file_has(path, "`max_abs_phi_rad_vs_a_kmh`"));
    RR_CHECK(file_has(path, "`min_rcf_map_a_kmh_b`"));
    RR_CHECK(file_has(path, "Not drawn (the same value in every case, or none): t_end_s, "
                            "t_spinout_s"));
    /* the map: red (RCF < 0) and blue (> 0) regions, the black boundary */
    snprintf(path, sizeof path, "%.1200s/min_rcf_map_a_kmh_b.png", out);
    rr_image im = {0};
    RR_CHECK(rr_png_read(path, &im, &d) == RR_OK);
    long red = 0, blue = 0, black = 0;
    for (int y = 0; y < im.h; y++)
        for (int x = 0; x < im.w; x++) {
            const unsigned char *q = im.rgba + (size_t)y * (size_t)im.stride + 4 * (size_t)x;
            red += q[0] > q[2] + 60;
            blue += q[2] > q[0] + 60;
            black += q[0] < 30 && q[1] < 30 && q[2] < 30;
        }
    RR_CHECK(red > 10000 && blue > 10000 && black > 500);
    rr_image_free(&im);
    snprintf(path, sizeof path, "%.1200s/min_rcf_vs_a_kmh.png", out);
    RR_CHECK(exists(path));
    /* every format from one drawing */
    style->formats = 7;
    snprintf(out, sizeof out, "%s/figures-all", dir);
    RR_CHECK(rr_plot_sweep_make(style, dir, out, &st, &d) == RR_OK);
    RR_CHECK(st.n_files == 10);
    snprintf(path, sizeof path, "%.1200s/min_rcf_map_a_kmh_b.pdf", out);
    RR_CHECK(file_has(path, "%PDF-"));

    /* not a results table; keys without numbers */
    snprintf(path, sizeof path, "%s/results.csv", dir);
    RR_CHECK(write_text(path, "a,b\n1,2\n") == 0);
    RR_CHECK(rr_plot_sweep_make(style, dir, out, &st, &d) == RR_EPARSE);
    RR_CHECK(write_text(path, "index,input_hash,model,status\n0,h,3dof,ok\n1,h,9dof,ok\n") == 0);
    rr_diag_clear(&d);
    RR_CHECK(rr_plot_sweep_make(style, dir, out, &st, &d) == RR_EINVAL);
    RR_CHECK(!strcmp(d.key, "vary"));
    snprintf(path, sizeof path, "%s/nothing-here", dir);
    RR_CHECK(rr_plot_sweep_make(style, path, out, &st, &d) == RR_ENOTFOUND);
    free(style);
}

/* a figure set pointing at sweep columns: lines per value of a key, a map; errors at the line */
static void test_set_columns(void) {
    rr_diag d;
    const char *dir = build_path("setsweep");
    RR_CHECK(rr_mkdirs(dir, &d) == RR_OK);
    char path[1400], spec[1400], text[4096];
    snprintf(path, sizeof path, "%.1200s/results.csv", dir);
    RR_CHECK(write_text(path, table3x3) == 0);
    snprintf(spec, sizeof spec, "%.1200s/set.yaml", dir);
    snprintf(text, sizeof text,
             "title: sweep columns\n"
             "formats: [png]\n"
             "runs:\n"
             "  s: {path: %s, label: tiny}\n"
             "figures:\n"
             "  - name: lines\n"
             "    panels:\n"
             "      - {x: a_kmh, y: min_rcf, by: b, runs: [s]}\n"
             "  - name: map\n"
             "    panels:\n"
             "      - {map: min_rcf, x: a_kmh, y: b, runs: [s]}\n",
             dir);
    RR_CHECK(write_text(spec, text) == 0);
    rr_plot_set *s = calloc(1, sizeof *s);
    rr_plot_set_init(s);
    rr_diag_clear(&d);
    RR_CHECK_MSG(rr_plot_set_load(spec, s, &d) == RR_OK, "%s:%d %s %s", d.file, d.line, d.key,
                 d.msg);
    RR_CHECK(s->n_runs == 1 && s->run[0].is_sweep);
    RR_CHECK(s->fig[0].panel[0].kind == RR_PANEL_SWEEP &&
             s->fig[1].panel[0].kind == RR_PANEL_SWEEP_MAP);
    RR_CHECK_MSG(rr_plot_set_load_runs(s, &d) == RR_OK, "%s", d.msg);
    /* the line figure: one series per value of b, points = the cases with that b, sorted by a */
    rr_plot_figure *f = calloc(1, sizeof *f);
    double *scratch = malloc((rr_plot_fig_scratch_len(s, 0) + 1) * sizeof *scratch);
    RR_CHECK(rr_plot_fig_build(s, 0, f, scratch, &d) == RR_OK);
    RR_CHECK(f->panel[0].n_series == 3);
    const rr_plot_series *se = &f->panel[0].series[1]; /* b = 2: min_rcf = a/10 - 2 */
    RR_CHECK(se->n == 3 && !strcmp(se->label, "b = 2"));
    for (int k = 0; k < se->n && se->n == 3; k++) {
        RR_CHECK_NEAR(se->x[k], 10.0 * (k + 1), 0, 0);
        RR_CHECK_NEAR(se->y[k], (k + 1) - 2.0, 0, 0);
    }
    free(scratch);
    /* the map: the field on the 3 x 3 grid, the spun-out case marked */
    scratch = malloc((rr_plot_fig_scratch_len(s, 1) + 1) * sizeof *scratch);
    RR_CHECK(rr_plot_fig_build(s, 1, f, scratch, &d) == RR_OK);
    const rr_plot_field *fz = f->panel[0].field;
    RR_CHECK(fz && fz->nx == 3 && fz->ny == 3 && fz->level == 0);
    if (fz && fz->nx == 3)
        RR_CHECK_NEAR(fz->z[0 * 3 + 2], 2, 0, 0); /* a = 30, b = 1 */
    RR_CHECK(f->panel[0].n_series == 1 && f->panel[0].series[0].n == 1);
    free(scratch);
    free(f);
    rr_plot_stats st;
    char out[1400];
    snprintf(out, sizeof out, "%.1200s/out", dir);
    RR_CHECK(rr_plot_set_make(s, out, &st, &d) == RR_OK && st.n_figures == 2);
    rr_plot_set_free(s);
    /* a column the table lacks: its spec line and key */
    char *bad = strstr(text, "y: min_rcf, by");
    memcpy(bad, "y: min_rcx", 10);
    RR_CHECK(write_text(spec, text) == 0);
    rr_plot_set_init(s);
    RR_CHECK(rr_plot_set_load(spec, s, &d) == RR_OK);
    rr_diag_clear(&d);
    RR_CHECK(rr_plot_set_load_runs(s, &d) == RR_ENOTFOUND);
    RR_CHECK(d.line == 8 && !strcmp(d.key, "panels.y") && !strcmp(d.found, "min_rcx"));
    rr_plot_set_free(s);
    /* by on a run that is not a sweep */
    snprintf(text, sizeof text,
             "runs:\n"
             "  r: out/somewhere\n"
             "figures:\n"
             "  - name: x\n"
             "    panels:\n"
             "      - {y: phi, by: speed_kmh, runs: [r]}\n");
    RR_CHECK(write_text(spec, text) == 0);
    rr_plot_set_init(s);
    rr_diag_clear(&d);
    RR_CHECK(rr_plot_set_load(spec, s, &d) == RR_EPARSE);
    RR_CHECK(d.line == 6 && !strcmp(d.key, "panels.by"));
    free(s);
}

int main(void) {
    rr_diag d;
    rr_mkdirs(build_path(""), &d);
    RR_RUN(test_field);
    RR_RUN(test_table);
    RR_RUN(test_sweep_make);
    RR_RUN(test_set_columns);
    rr_plot_release_fonts();
    return RR_TEST_RESULT();
}
