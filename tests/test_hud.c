/* test_hud.c - the overlay on plain synthetic frames (grey, 320x180 and 1280x720): gauge zone
 * colours either side of 0 and 0.25 * rcf_static (sampled pixels), "ROLLOVER" only when set,
 * the chart cursor at t, lift labels only for lifted visible wheels, banners, untouched pixels
 * outside the widgets, exact alpha blending, identical bytes twice, NAN inputs, bad arguments. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_rules.h"
#include "rr_test.h"

#define RCF_STATIC 7.36
#define NH 201

static double hist_t[NH], hist_rcf[NH], hist_phi[NH];

static void make_history(void) {
    for (int i = 0; i < NH; i++) {
        double t = 0.025 * i; /* 0 .. 5 s */
        hist_t[i] = t;
        hist_phi[i] = 0.1 * sin(1.3 * t);
        hist_rcf[i] = RCF_STATIC - 8.0 * fabs(sin(0.6 * t));
    }
}

static void grey(rr_image *img, uint8_t v) {
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++) {
            uint8_t *p = img->rgba + (size_t)y * (size_t)img->stride + (size_t)x * 4;
            p[0] = p[1] = p[2] = v;
            p[3] = 255;
        }
}

/* a plausible input: values, history, no lift, no banners, no inset */
static void base_input(rr_hud_input *in) {
    rr_hud_input_init(in);
    in->scene_name = "test scene";
    in->model_name = "9-DOF";
    in->t = 2.0;
    in->t_start = 0.0;
    in->t_end = 5.0;
    in->speed_mps = 20.0;
    in->swa_rad = 1.2;
    in->ay_mps2 = 6.0;
    in->phi_rad = 0.05;
    in->r_radps = 0.3;
    in->beta_rad = -0.02;
    in->rcf = 3.0;
    in->rcf_min = 2.5;
    in->rcf_static = RCF_STATIC;
    in->n_hist = NH;
    in->hist_t = hist_t;
    in->hist_rcf = hist_rcf;
    in->hist_phi = hist_phi;
}

typedef struct fixture {
    rr_hud *hud;
    rr_image frame, bg;
} fixture;

static int fx_open(fixture *f, int w, int h) {
    memset(f, 0, sizeof *f);
    RR_CHECK(rr_hud_create(&f->hud, w, h, NULL) == RR_OK);
    RR_CHECK(rr_image_init(&f->frame, w, h) == RR_OK);
    RR_CHECK(rr_image_init(&f->bg, w, h) == RR_OK);
    if (!f->hud || !f->frame.rgba || !f->bg.rgba)
        return 0;
    grey(&f->bg, 128);
    return 1;
}

static void fx_close(fixture *f) {
    rr_hud_destroy(f->hud);
    rr_image_free(&f->frame);
    rr_image_free(&f->bg);
}

/* fresh grey frame, then the overlay */
static int fx_draw(fixture *f, const rr_hud_input *in) {
    memcpy(f->frame.rgba, f->bg.rgba, (size_t)f->bg.h * (size_t)f->bg.stride);
    return rr_hud_draw(f->hud, in, &f->frame);
}

static const uint8_t *px(const rr_image *img, int x, int y) {
    return img->rgba + (size_t)y * (size_t)img->stride + (size_t)x * 4;
}

enum { C_GREEN, C_AMBER, C_RED, C_YELLOW, C_CYAN, C_MAGENTA, C_GHOST, C_WHITE, C_NCLASS };

static int is_class(const uint8_t *p, int c) {
    int r = p[0], g = p[1], b = p[2];
    switch (c) {
    case C_GREEN:
        return g > r + 50 && g > b + 30;
    case C_AMBER:
        return r > 180 && g > 110 && g < 200 && b < 100 && r - g > 30;
    case C_RED:
        return r > 150 && g < 100 && b < 100;
    case C_YELLOW:
        return r > 200 && g > 170 && b < 120;
    case C_CYAN:
        return b > 180 && g > 130 && r < 140;
    case C_GHOST: /* the ghost's yellow (240, 227, 66), not the amber zone (250, 173, 31) */
        return r > 200 && g > 200 && b < 120;
    case C_WHITE:
        return r > 215 && g > 215 && b > 215;
    default:
        return r > 110 && b > 130 && g < 90;
    }
}

static int count_class(const rr_image *img, const int box[4], int c) {
    int n = 0;
    for (int y = box[1]; y < box[1] + box[3]; y++)
        for (int x = box[0]; x < box[0] + box[2]; x++)
            if (x >= 0 && y >= 0 && x < img->w && y < img->h)
                n += is_class(px(img, x, y), c);
    return n;
}

/* the colour class covering most of the box among green, amber, red; -1 if none */
static int dominant_zone(const rr_image *img, const int box[4]) {
    int best = -1, nbest = 0;
    for (int c = C_GREEN; c <= C_RED; c++) {
        int n = count_class(img, box, c);
        if (n > nbest) {
            nbest = n;
            best = c;
        }
    }
    return nbest > box[2] * box[3] / 3 ? best : -1;
}

static void test_zone_function(void) {
    RR_CHECK(rr_hud_rcf_zone(5.0, RCF_STATIC) == 0);
    RR_CHECK(rr_hud_rcf_zone(0.25 * RCF_STATIC, RCF_STATIC) == 0);
    RR_CHECK(rr_hud_rcf_zone(0.25 * RCF_STATIC - 1e-9, RCF_STATIC) == 1);
    RR_CHECK(rr_hud_rcf_zone(0.0, RCF_STATIC) == 1);
    RR_CHECK(rr_hud_rcf_zone(-1e-9, RCF_STATIC) == 2);
    RR_CHECK(rr_hud_rcf_zone(-3.0, RCF_STATIC) == 2);
    RR_CHECK(rr_hud_rcf_zone(NAN, RCF_STATIC) == -1);
    RR_CHECK(rr_hud_rcf_zone(1.0, NAN) == 0); /* no static value: only the zero line counts */
}

/* the zone plate's colour either side of both thresholds, at one frame size */
static void gauge_zones_at(int w, int h) {
    static const struct {
        double rcf;
        int zone, cls;
    } cases[] = {
        {5.0, 0, C_GREEN},
        {0.25 * RCF_STATIC + 0.01, 0, C_GREEN},
        {0.25 * RCF_STATIC - 0.01, 1, C_AMBER},
        {0.01, 1, C_AMBER},
        {-0.01, 2, C_RED},
        {-1.5, 2, C_RED},
    };
    fixture f;
    rr_hud_input in;
    int zone_box[4];
    if (!fx_open(&f, w, h))
        goto done;
    base_input(&in);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_ZONE, zone_box) == RR_OK);
    RR_CHECK(zone_box[2] > 20 && zone_box[3] > 6);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        in.rcf = cases[i].rcf;
        in.rcf_min = fmin(cases[i].rcf, 2.5);
        in.worst_state = cases[i].rcf < 0.0 ? RR_RS_RCF_BELOW_ZERO : RR_RS_SAFE;
        RR_CHECK(rr_hud_rcf_zone(in.rcf, in.rcf_static) == cases[i].zone);
        RR_CHECK(fx_draw(&f, &in) == RR_OK);
        RR_CHECK_MSG(dominant_zone(&f.frame, zone_box) == cases[i].cls,
                     "%dx%d rcf %.3f: zone plate class %d, expected %d", w, h, cases[i].rcf,
                     dominant_zone(&f.frame, zone_box), cases[i].cls);
    }
done:
    fx_close(&f);
}

static void test_gauge_zone_pixels(void) {
    gauge_zones_at(320, 180);
    gauge_zones_at(1280, 720);
}

static void rollover_at(int w, int h, int min_red) {
    fixture f;
    rr_hud_input in;
    int box[4], off, on;
    if (!fx_open(&f, w, h))
        goto done;
    base_input(&in);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_ROLLOVER, box) == RR_OK);
    in.rcf = 3.0; /* safe now, RCF was below zero: words in the row, no plate */
    in.worst_state = RR_RS_RCF_BELOW_ZERO;
    in.t_worst = 2.2;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    off = count_class(&f.frame, box, C_RED);
    in.worst_state = RR_RS_ROLLED_OVER;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    on = count_class(&f.frame, box, C_RED);
    RR_CHECK_MSG(off * 4 < min_red, "%dx%d: %d red pixels without rollover (a plate?)", w, h, off);
    RR_CHECK_MSG(on >= min_red, "%dx%d: %d red pixels with rollover, expected >= %d", w, h, on,
                 min_red);
done:
    fx_close(&f);
}

static void test_rollover_text(void) {
    rollover_at(320, 180, 400);
    rollover_at(1280, 720, 4000);
}

static void test_ghost(void) {
    fixture f;
    rr_hud_input in;
    int box[4], off, on;
    if (!fx_open(&f, 1280, 720))
        goto done;
    base_input(&in);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_GAUGE, box) == RR_OK);
    off = count_class(&f.frame, box, C_GHOST);
    in.has_ghost = 1;
    in.ghost_rcf = 6.0;
    in.ghost_label = "baseline";
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_GAUGE, box) == RR_OK);
    on = count_class(&f.frame, box, C_GHOST);
    RR_CHECK_MSG(off == 0 && on > 40, "ghost-yellow pixels in the gauge: %d without, %d with", off,
                 on);
done:
    fx_close(&f);
}

/* the column of the plot box with most cursor-white pixels */
static int cursor_column(const rr_image *img, const int box[4]) {
    int best = -1, nbest = 0;
    for (int x = box[0]; x < box[0] + box[2]; x++) {
        int n = 0;
        for (int y = box[1]; y < box[1] + box[3]; y++)
            n += is_class(px(img, x, y), C_WHITE);
        if (n > nbest) {
            nbest = n;
            best = x;
        }
    }
    return nbest > box[3] / 3 ? best : -1; /* the current points cover part of it */
}

static void cursor_at(int w, int h) {
    static const double ts[] = {0.0, 1.0, 2.5, 4.0, 5.0};
    fixture f;
    rr_hud_input in;
    int plot[4], prev = -1;
    if (!fx_open(&f, w, h))
        goto done;
    base_input(&in);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_PLOT_RCF, plot) == RR_OK);
    for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) {
        double expect;
        int got;
        in.t = ts[i];
        RR_CHECK(fx_draw(&f, &in) == RR_OK);
        got = cursor_column(&f.frame, plot);
        expect = plot[0] + (ts[i] - in.t_start) / (in.t_end - in.t_start) * plot[2];
        RR_CHECK_NEAR(got, expect, 2.0, 0.0);
        RR_CHECK(got > prev);
        prev = got;
    }
    /* the roll plot carries the same cursor */
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_PLOT_PHI, plot) == RR_OK);
    RR_CHECK_NEAR(cursor_column(&f.frame, plot), prev, 1.0, 0.0);
done:
    fx_close(&f);
}

/* shared scales (grid): the same roll value lands on the same pixel rows whatever the rest of
 * the run does; without them each run fills its own chart */
static void test_shared_scales(void) {
    static double ha[NH], hb[NH];
    for (int i = 0; i < NH; i++) {
        ha[i] = 5.0 * RR_DEG;                       /* 5 deg throughout */
        hb[i] = (i < NH / 2 ? 5.0 : 10.0) * RR_DEG; /* 5 deg, then 10 deg */
    }
    fixture f;
    if (!fx_open(&f, 1280, 720))
        return;
    rr_hud_input a, b;
    base_input(&a);
    base_input(&b);
    a.t = b.t = 5.0; /* cursor at the right edge */
    a.hist_phi = ha;
    b.hist_phi = hb;
    int box[4];
    RR_CHECK(rr_hud_box(f.hud, &a, RR_HUD_BOX_PLOT_PHI, box) == RR_OK);
    /* the first third of the plot: both curves at 5 deg */
    const int x0 = box[0] + 2, x1 = box[0] + box[2] / 3, y0 = box[1] - 2, y1 = box[1] + box[3] + 2;
    rr_image ia, ib;
    RR_CHECK(rr_image_init(&ia, 1280, 720) == RR_OK && rr_image_init(&ib, 1280, 720) == RR_OK);
    int same_shared = 1, same_own = 1;
    for (int pass = 0; pass < 2; pass++) {
        double sc = pass == 0 ? 10.0 * RR_DEG : NAN;
        a.scale_phi_max = b.scale_phi_max = sc;
        RR_CHECK(fx_draw(&f, &a) == RR_OK);
        memcpy(ia.rgba, f.frame.rgba, (size_t)ia.h * (size_t)ia.stride);
        RR_CHECK(fx_draw(&f, &b) == RR_OK);
        memcpy(ib.rgba, f.frame.rgba, (size_t)ib.h * (size_t)ib.stride);
        int same = 1;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++)
                same &= !memcmp(px(&ia, x, y), px(&ib, x, y), 4);
        if (pass == 0)
            same_shared = same;
        else
            same_own = same;
    }
    RR_CHECK_MSG(same_shared, "shared scale: 5 deg drawn at different heights");
    RR_CHECK_MSG(!same_own, "own scales: the 5 deg runs should fill different spans");
    rr_image_free(&ia);
    rr_image_free(&ib);
    fx_close(&f);
}

/* ---------------------------------------------------------------- run colours */
static double lin(double c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

/* CIELAB (D65) of a linear RGB colour */
static void lab(const double l[3], double out[3]) {
    double X = 0.4124 * l[0] + 0.3576 * l[1] + 0.1805 * l[2];
    double Y = 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2];
    double Z = 0.0193 * l[0] + 0.1192 * l[1] + 0.9505 * l[2];
    double v[3] = {X / 0.95047, Y, Z / 1.08883};
    for (int k = 0; k < 3; k++)
        v[k] = v[k] > 216.0 / 24389.0 ? cbrt(v[k]) : (24389.0 / 27.0 * v[k] + 16.0) / 116.0;
    out[0] = 116.0 * v[1] - 16.0;
    out[1] = 500.0 * (v[0] - v[1]);
    out[2] = 200.0 * (v[1] - v[2]);
}

/* The ghost's colour against the body paint: CIE76 distance for normal vision and under the
 * three dichromacies (Machado, Oliveira & Fernandes 2009, severity 1, in linear RGB). 2.3 is a
 * just-noticeable difference; the two runs' colours must stay 40 apart under every one. */
static void test_run_colours(void) {
    static const double M[4][9] = {
        {1, 0, 0, 0, 1, 0, 0, 0, 1},
        {0.152286, 1.052583, -0.204868, 0.114503, 0.786281, 0.099216, -0.003882, -0.048116,
         1.051998},
        {0.367322, 0.860646, -0.227968, 0.280085, 0.672501, 0.047413, -0.011820, 0.042940,
         0.968881},
        {1.255528, -0.076749, -0.178779, -0.078411, 0.930809, 0.147602, 0.004733, 0.691367,
         0.303900},
    };
    static const char *const name[4] = {"normal", "protanopia", "deuteranopia", "tritanopia"};
    double run[2][3];
    rr_run_rgb(0, run[0]);
    rr_run_rgb(1, run[1]);
    /* the main run's colour is the renderer's default paint, linear (0.05, 0.20, 0.62) */
    RR_CHECK_NEAR(lin(run[0][0]), 0.05, 1e-3, 0);
    RR_CHECK_NEAR(lin(run[0][1]), 0.20, 1e-3, 0);
    RR_CHECK_NEAR(lin(run[0][2]), 0.62, 1e-3, 0);
    for (int v = 0; v < 4; v++) {
        double L[2][3];
        for (int k = 0; k < 2; k++) {
            double l[3] = {lin(run[k][0]), lin(run[k][1]), lin(run[k][2])}, m[3];
            for (int i = 0; i < 3; i++) {
                m[i] = M[v][3 * i] * l[0] + M[v][3 * i + 1] * l[1] + M[v][3 * i + 2] * l[2];
                m[i] = m[i] < 0 ? 0 : m[i] > 1 ? 1 : m[i];
            }
            lab(m, L[k]);
        }
        double de = sqrt((L[0][0] - L[1][0]) * (L[0][0] - L[1][0]) +
                         (L[0][1] - L[1][1]) * (L[0][1] - L[1][1]) +
                         (L[0][2] - L[1][2]) * (L[0][2] - L[1][2]));
        fprintf(stderr, "  body paint vs ghost, %s: dE76 %.1f (L* %.0f vs %.0f)\n", name[v], de,
                L[0][0], L[1][0]);
        RR_CHECK_MSG(de >= 40.0, "%s: dE %.1f", name[v], de);
    }
}

static void test_chart_cursor(void) {
    make_history();
    cursor_at(320, 180);
    cursor_at(1280, 720);
}

static int region_changed(const fixture *f, int cx, int cy, int r) {
    int n = 0;
    for (int y = cy - r; y <= cy + r; y++)
        for (int x = cx - r; x <= cx + r; x++)
            n += memcmp(px(&f->frame, x, y), px(&f->bg, x, y), 4) != 0;
    return n;
}

static void test_lift_labels(void) {
    static const double pos[4][2] = {{500, 380}, {800, 380}, {500, 470}, {800, 470}};
    fixture f;
    rr_hud_input in;
    if (!fx_open(&f, 1280, 720))
        goto done;
    base_input(&in);
    for (int i = 0; i < 4; i++) {
        in.wheel_px[i][0] = pos[i][0];
        in.wheel_px[i][1] = pos[i][1];
        in.gap_m[i] = 0.062;
    }
    /* lifted and visible: 0; visible only: 1; lifted but hidden: 2; neither: 3 */
    in.lifted[0] = in.lifted[2] = 1;
    in.wheel_visible[0] = in.wheel_visible[1] = 1;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(region_changed(&f, 500, 380, 24) > 100); /* the ring */
    for (int i = 1; i < 4; i++)
        RR_CHECK_MSG(region_changed(&f, (int)pos[i][0], (int)pos[i][1], 24) == 0,
                     "wheel %d has a label", i);
    {
        /* the label plate: amber, above and left of the wheel (it sits left of centre) */
        int plate[4] = {380, 300, 120, 60};
        RR_CHECK(count_class(&f.frame, plate, C_AMBER) > 300);
    }
    /* nothing lifted: the wheel's surroundings stay as they were */
    in.lifted[0] = 0;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(region_changed(&f, 500, 380, 24) == 0);
    RR_CHECK(region_changed(&f, 440, 320, 40) == 0);
done:
    fx_close(&f);
}

static void test_banners(void) {
    fixture f;
    rr_hud_input in;
    int top[4] = {420, 10, 440, 100};
    if (!fx_open(&f, 1280, 720))
        goto done;
    base_input(&in);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(region_changed(&f, 640, 60, 50) == 0);
    in.two_wheel_lift = 1;
    in.two_wheel_lift_t = 2.41;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(count_class(&f.frame, top, C_AMBER) > 2000);
    RR_CHECK(count_class(&f.frame, top, C_MAGENTA) == 0);
    in.spun_out = 1;
    in.t_spinout = 3.1; /* not yet at t = 2 */
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(count_class(&f.frame, top, C_MAGENTA) == 0);
    in.t_spinout = 1.9;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(count_class(&f.frame, top, C_AMBER) > 2000);
    RR_CHECK(count_class(&f.frame, top, C_MAGENTA) > 2000);
    /* after the lift: no banner, a note in the panel instead */
    in.two_wheel_lift = 0;
    in.spun_out = 0;
    in.t = 4.0;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(region_changed(&f, 640, 60, 50) == 0);
    {
        rr_hud_input before = in;
        int a[4], b[4];
        before.t = 2.0; /* before the lift started: no note */
        RR_CHECK(rr_hud_box(f.hud, &before, RR_HUD_BOX_PANEL, a) == RR_OK);
        RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_PANEL, b) == RR_OK);
        RR_CHECK(b[3] > a[3]);
    }
done:
    fx_close(&f);
}

/* a pixel that differs from the background lies in some box (grown by the antialiasing slack) */
static int inside(const int boxes[][4], int n, int x, int y) {
    for (int i = 0; i < n; i++)
        if (x >= boxes[i][0] - 3 && x < boxes[i][0] + boxes[i][2] + 3 && y >= boxes[i][1] - 3 &&
            y < boxes[i][1] + boxes[i][3] + 3)
            return 1;
    return 0;
}

static void test_outside_untouched(void) {
    fixture f;
    rr_hud_input in;
    int boxes[4][4], changed_in = 0, changed_out = 0;
    if (!fx_open(&f, 1280, 720))
        goto done;
    make_history();
    base_input(&in);
    in.has_ghost = 1;
    in.ghost_rcf = 4.0;
    in.unavailable = "channels not in the trajectory: beta";
    in.inset_x = 900;
    in.inset_y = 380;
    in.inset_w = 320;
    in.inset_h = 150;
    in.inset_label = "rear";
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_PANEL, boxes[0]) == RR_OK);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_GAUGE, boxes[1]) == RR_OK);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_CHART, boxes[2]) == RR_OK);
    boxes[3][0] = in.inset_x - 6;
    boxes[3][1] = in.inset_y - 6;
    boxes[3][2] = in.inset_w + 12;
    boxes[3][3] = in.inset_h + 12;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    for (int y = 0; y < 720; y++)
        for (int x = 0; x < 1280; x++) {
            int d = memcmp(px(&f.frame, x, y), px(&f.bg, x, y), 4) != 0;
            if (inside((const int(*)[4])boxes, 4, x, y))
                changed_in += d;
            else
                changed_out += d;
        }
    RR_CHECK(changed_out == 0);
    RR_CHECK(changed_in > 100000);
    /* the inset's own pixels stay the renderer's, below the label tab */
    {
        int n = 0;
        for (int y = in.inset_y + 30; y < in.inset_y + in.inset_h; y++)
            for (int x = in.inset_x; x < in.inset_x + in.inset_w; x++)
                n += memcmp(px(&f.frame, x, y), px(&f.bg, x, y), 4) != 0;
        RR_CHECK(n == 0);
        /* and its edge is drawn just outside */
        RR_CHECK(memcmp(px(&f.frame, in.inset_x - 1, in.inset_y + 80),
                        px(&f.bg, in.inset_x - 1, in.inset_y + 80), 4) != 0);
    }
done:
    fx_close(&f);
}

/* over black and white, a bare stretch of the panel gives colour * alpha + bg * (1 - alpha) for
 * the style's panel colour (0.055, 0.065, 0.085, alpha 0.78) */
static void test_alpha_blend(void) {
    static const double col[3] = {0.055, 0.065, 0.085}, alpha = 0.78;
    fixture f;
    rr_hud_input in;
    int box[4], x, y;
    if (!fx_open(&f, 1280, 720))
        goto done;
    base_input(&in);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_PANEL, box) == RR_OK);
    x = box[0] + box[2] - 6;
    y = box[1] + box[3] / 2;
    for (int k = 0; k < 2; k++) {
        uint8_t v = k ? 255 : 0;
        grey(&f.bg, v);
        RR_CHECK(fx_draw(&f, &in) == RR_OK);
        for (int c = 0; c < 3; c++)
            RR_CHECK_NEAR(px(&f.frame, x, y)[c], 255.0 * col[c] * alpha + v * (1.0 - alpha), 1.5,
                          0.0);
        RR_CHECK(px(&f.frame, x, y)[3] == 255);
    }
    /* a transparent frame gets the overlay's own alpha */
    memset(f.bg.rgba, 0, (size_t)f.bg.h * (size_t)f.bg.stride);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK_NEAR(px(&f.frame, x, y)[3], 255.0 * alpha, 1.0, 0.0);
done:
    fx_close(&f);
}

static void test_deterministic(void) {
    fixture f, g;
    rr_hud_input in, other;
    uint8_t *first = NULL;
    size_t n = (size_t)720 * 1280 * 4;
    if (!fx_open(&f, 1280, 720) || !fx_open(&g, 1280, 720))
        goto done;
    make_history();
    base_input(&in);
    in.worst_state = RR_RS_RCF_BELOW_ZERO;
    in.t_worst = 1.2;
    in.has_ghost = 1;
    in.ghost_rcf = 1.0;
    in.two_wheel_lift = 1;
    in.two_wheel_lift_t = 1.5;
    in.lifted[1] = in.wheel_visible[1] = 1;
    in.wheel_px[1][0] = 700;
    in.wheel_px[1][1] = 400;
    in.gap_m[1] = 0.05;
    first = malloc(n);
    RR_CHECK(first != NULL);
    if (!first)
        goto done;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    memcpy(first, f.frame.rgba, n);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(memcmp(first, f.frame.rgba, n) == 0);
    /* another run in between (static layer redrawn twice) */
    other = in;
    other.hist_rcf = hist_phi;
    other.angles_deg = 0;
    RR_CHECK(fx_draw(&f, &other) == RR_OK);
    RR_CHECK(memcmp(first, f.frame.rgba, n) != 0);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(memcmp(first, f.frame.rgba, n) == 0);
    /* a second handle gives the same bytes */
    RR_CHECK(fx_draw(&g, &in) == RR_OK);
    RR_CHECK(memcmp(first, g.frame.rgba, n) == 0);
done:
    free(first);
    fx_close(&f);
    fx_close(&g);
}

static void test_nan_inputs(void) {
    static double t_nan[5] = {0.0, NAN, 1.0, 2.0, 3.0}, v_nan[5] = {1.0, 2.0, NAN, INFINITY, 0.5};
    fixture f;
    rr_hud_input in;
    int zone_box[4];
    if (!fx_open(&f, 320, 180))
        goto done;
    /* nothing at all */
    rr_hud_input_init(&in);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    RR_CHECK(rr_hud_box(f.hud, &in, RR_HUD_BOX_ZONE, zone_box) == RR_OK);
    RR_CHECK(dominant_zone(&f.frame, zone_box) == -1); /* grey plate: unknown */
    /* zeroed struct, as a caller that forgot rr_hud_input_init would pass */
    memset(&in, 0, sizeof in);
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    /* broken history and values, lifted wheels without positions, inverted time span */
    rr_hud_input_init(&in);
    in.t = INFINITY;
    in.t_start = 5.0;
    in.t_end = 1.0;
    in.rcf = -INFINITY;
    in.rcf_static = -1.0;
    in.n_hist = 5;
    in.hist_t = t_nan;
    in.hist_rcf = v_nan;
    in.hist_phi = v_nan;
    in.lifted[0] = in.wheel_visible[0] = 1;
    in.lifted[1] = in.wheel_visible[1] = 1;
    in.wheel_px[1][0] = -1e9; /* far off screen: clamped, no crash */
    in.wheel_px[1][1] = 1e9;
    in.two_wheel_lift = 1;
    in.spun_out = 1;
    in.has_ghost = 1;
    in.inset_x = -50;
    in.inset_y = 150;
    in.inset_w = 500;
    in.inset_h = 500;
    in.inset_label = "a label much longer than the inset is wide, to be cut with an ellipsis";
    in.scene_name = "a scene name much longer than the panel, to be cut with an ellipsis as well";
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
    /* arrays claimed but absent */
    rr_hud_input_init(&in);
    in.n_hist = 1000;
    RR_CHECK(fx_draw(&f, &in) == RR_OK);
done:
    fx_close(&f);
}

static void test_bad_arguments(void) {
    rr_hud *hud = (rr_hud *)&hud;
    rr_diag d;
    rr_image small, img;
    rr_hud_input in;
    int box[4] = {7, 7, 7, 7};
    RR_CHECK(rr_hud_create(&hud, 0, 720, &d) == RR_EINVAL);
    RR_CHECK(hud == NULL);
    RR_CHECK(strcmp(d.key, "size") == 0);
    RR_CHECK(rr_hud_create(NULL, 320, 180, NULL) == RR_EINVAL);
    RR_CHECK(rr_hud_create(&hud, 320, 180, &d) == RR_OK);
    RR_CHECK(rr_image_init(&small, 160, 90) == RR_OK);
    RR_CHECK(rr_image_init(&img, 320, 180) == RR_OK);
    rr_hud_input_init(&in);
    grey(&small, 99);
    RR_CHECK(rr_hud_draw(hud, &in, &small) == RR_EINVAL);
    RR_CHECK(small.rgba[0] == 99 && small.rgba[4 * 160 * 90 - 2] == 99);
    RR_CHECK(rr_hud_draw(NULL, &in, &img) == RR_EINVAL);
    RR_CHECK(rr_hud_draw(hud, NULL, &img) == RR_EINVAL);
    RR_CHECK(rr_hud_draw(hud, &in, NULL) == RR_EINVAL);
    RR_CHECK(rr_hud_box(hud, &in, RR_HUD_BOX_COUNT, box) == RR_EINVAL);
    RR_CHECK(rr_hud_box(hud, &in, -1, box) == RR_EINVAL);
    RR_CHECK(box[0] == 7);
    RR_CHECK(rr_hud_box(hud, NULL, RR_HUD_BOX_GAUGE, box) == RR_OK);
    RR_CHECK(box[0] + box[2] <= 320 && box[0] > 160);
    rr_image_free(&small);
    rr_image_free(&img);
    rr_hud_destroy(hud);
    rr_hud_destroy(NULL);
}

/* a frame with padded rows: the padding is never written */
static void test_padded_stride(void) {
    rr_hud *hud = NULL;
    rr_image img;
    rr_hud_input in;
    const int w = 320, h = 180, stride = 4 * w + 64;
    int bad = 0;
    img.w = w;
    img.h = h;
    img.stride = stride;
    img.rgba = malloc((size_t)stride * h);
    RR_CHECK(img.rgba != NULL);
    RR_CHECK(rr_hud_create(&hud, w, h, NULL) == RR_OK);
    if (!img.rgba || !hud)
        goto done;
    memset(img.rgba, 0xA5, (size_t)stride * h);
    make_history();
    base_input(&in);
    RR_CHECK(rr_hud_draw(hud, &in, &img) == RR_OK);
    for (int y = 0; y < h; y++)
        for (int x = 4 * w; x < stride; x++)
            bad += img.rgba[(size_t)y * stride + x] != 0xA5;
    RR_CHECK(bad == 0);
done:
    free(img.rgba);
    rr_hud_destroy(hud);
}

int main(void) {
    make_history();
    RR_RUN(test_zone_function);
    RR_RUN(test_gauge_zone_pixels);
    RR_RUN(test_rollover_text);
    RR_RUN(test_ghost);
    RR_RUN(test_run_colours);
    RR_RUN(test_chart_cursor);
    RR_RUN(test_shared_scales);
    RR_RUN(test_lift_labels);
    RR_RUN(test_banners);
    RR_RUN(test_outside_untouched);
    RR_RUN(test_alpha_blend);
    RR_RUN(test_deterministic);
    RR_RUN(test_nan_inputs);
    RR_RUN(test_bad_arguments);
    RR_RUN(test_padded_stride);
    return RR_TEST_RESULT();
}
