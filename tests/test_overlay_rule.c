/* test_overlay_rule.c - the inset/overlay rule and the small-frame HUD (issue 15), on the real
 * default and SUV fishhooks at 1280x720, 640x360 and 320x180:
 *  - occlusion: for every camera, at 25 instants over each run, no projected wheel (centre and
 *    its lift ring) lies under the inset, the gauge, the strip chart or the values panel, and no
 *    wheel-lift label (every wheel shown as lifted, so every label is placed) overlaps the inset,
 *    the gauge or the strip chart; the inset's camera follows the main one (side -> chase);
 *  - the compact layout below RR_HUD_COMPACT_WIDTH: no inset, every text at least 8 px (em) high
 *    and inside the frame, the smallest text at 640x360 at least 10 px (the full layout gave
 *    5.5 px), and the widgets covering at most 30 % of a 640x360 frame and 40 % of a 320x180
 *    one (the full layout covered about 45 % at 640x360).
 * No frame is drawn: the renderer places the cameras and the HUD lays its widgets out. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"
#include "rr_test.h"

static int load_run(const char *scene, rr_traj *tr) {
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_scene_load(rr_test_src(scene), NULL, 0, sc, &d);
    RR_CHECK_MSG(st == RR_OK, "%s: %s", scene, d.msg);
    if (st) {
        free(sc);
        return st;
    }
    rr_traj_init_empty(tr);
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        RR_CHECK(rr_traj_add_channel(tr, c) == RR_OK);
    RR_CHECK(rr_scene_traj_meta(sc, tr) == RR_OK);
    rr_maneuver man = sc->maneuver;
    rr_run_result *res = calloc(1, sizeof *res);
    st = rr_simulate(&sc->model, &man, &sc->sim, tr, res, NULL, NULL, NULL);
    RR_CHECK(st == RR_OK);
    free(res);
    rr_scene_free(sc);
    free(sc);
    return st;
}

static int overlap(const int a[4], const int b[4]) {
    return a[2] > 0 && b[2] > 0 && a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] &&
           b[1] < a[1] + a[3];
}

/* one scene, one camera, one size: every instant's wheels and labels clear of the widgets */
static void check_camera(const char *name, const rr_view *v, rr_camera_kind cam, int w, int h) {
    rr_replay_opts o;
    rr_replay_opts_default(&o);
    o.width = w;
    o.height = h;
    o.camera = cam;
    o.msaa = 0;
    o.shadows = 0;
    /* the inset follows the main camera: side's is the chase view, every other camera's side */
    RR_CHECK(rr_replay_inset_camera_for(cam) == (cam == RR_CAM_SIDE ? RR_CAM_CHASE : RR_CAM_SIDE));
    o.inset_camera = rr_replay_inset_camera_for(cam);
    rr_replay_painter *p = NULL;
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK_MSG(rr_replay_painter_create(&p, &o, v, NULL, NULL, NULL, NULL, &d) == RR_OK, "%s",
                 d.msg);
    if (!p)
        return;
    rr_renderer *r = rr_replay_painter_renderer(p);
    rr_hud *hud = rr_replay_painter_hud(p);
    int inset[4];
    rr_render_inset_rect(r, &inset[0], &inset[1], &inset[2], &inset[3]);
    RR_CHECK_MSG(rr_hud_compact(hud) ? inset[2] == 0 : inset[2] > 0, "%dx%d: inset %d", w, h,
                 inset[2]);
    int bad_wheels = 0, bad_labels = 0, shown = 0;
    for (int k = 0; k < 25; k++) {
        double t = v->t0 + (v->t1 - v->t0) * k / 24.0;
        rr_replay_painter_sample(p, t);
        const rr_frame *f = rr_replay_painter_frame(p);
        rr_hud_input in;
        rr_render_hud_input(r, v, f, NULL, &in);
        int box[4][4];
        rr_hud_box(hud, &in, RR_HUD_BOX_PANEL, box[0]);
        rr_hud_box(hud, &in, RR_HUD_BOX_GAUGE, box[1]);
        rr_hud_box(hud, &in, RR_HUD_BOX_CHART, box[2]);
        memcpy(box[3], inset, sizeof inset);
        for (int i = 0; i < 4; i++) {
            if (!in.wheel_visible[i])
                continue;
            /* the wheel centre with the lift ring's radius (20 px at 720p) */
            const int rr = (int)ceil(20.0 * h / 720.0);
            const int wb[4] = {(int)floor(in.wheel_px[i][0]) - rr,
                               (int)floor(in.wheel_px[i][1]) - rr, 2 * rr, 2 * rr};
            for (int b = 0; b < 4; b++)
                if (overlap(wb, box[b]) && bad_wheels++ < 3)
                    fprintf(stderr, "  %s %s %dx%d t %.2f: wheel %d at (%.0f, %.0f) under box %d\n",
                            name, rr_camera_name(cam), w, h, t, i, in.wheel_px[i][0],
                            in.wheel_px[i][1], b);
            /* every wheel as lifted: its label must find a place clear of the widgets */
            rr_hud_input li = in;
            li.lifted[i] = 1;
            li.gap_m[i] = 0.06;
            int lb[4];
            if (!rr_hud_lift_box(hud, &li, i, lb))
                continue;
            shown++;
            for (int b = 1; b < 4; b++)
                if (overlap(lb, box[b]) && bad_labels++ < 3)
                    fprintf(stderr, "  %s %s %dx%d t %.2f: label %d (%d %d %d %d) over box %d\n",
                            name, rr_camera_name(cam), w, h, t, i, lb[0], lb[1], lb[2], lb[3], b);
        }
    }
    RR_CHECK_MSG(bad_wheels == 0, "%s %s %dx%d: %d wheels under an overlay", name,
                 rr_camera_name(cam), w, h, bad_wheels);
    RR_CHECK_MSG(bad_labels == 0, "%s %s %dx%d: %d labels over an overlay", name,
                 rr_camera_name(cam), w, h, bad_labels);
    RR_CHECK(shown > 0);
    rr_replay_painter_destroy(p);
}

static void test_occlusion(void) {
    static const char *const scenes[2] = {"scenes/fishhook.yaml", "scenes/fishhook_suv.yaml"};
    static const int sizes[3][2] = {{1280, 720}, {640, 360}, {320, 180}};
    for (int s = 0; s < 2; s++) {
        rr_traj tr;
        if (load_run(scenes[s], &tr) != RR_OK)
            continue;
        rr_view v;
        RR_CHECK(rr_view_init(&v, &tr, NULL) == RR_OK);
        for (int z = 0; z < 3; z++)
            for (int c = 0; c < RR_CAM_COUNT; c++)
                check_camera(scenes[s], &v, (rr_camera_kind)c, sizes[z][0], sizes[z][1]);
        rr_view_free(&v);
        rr_traj_free(&tr);
    }
}

/* a busy frame: a ghost, both notes, a two-wheel lift over, the worst state so far */
static void busy_input(rr_hud_input *in, const double *ht, const double *hr, const double *hp,
                       int n) {
    rr_hud_input_init(in);
    in->scene_name = "fishhook_suv";
    in->model_name = "9-DOF";
    in->t = 2.5;
    in->t_start = 0.0;
    in->t_end = 6.0;
    in->speed_mps = 20.8;
    in->swa_rad = -4.7;
    in->ay_mps2 = -8.5;
    in->phi_rad = -0.23;
    in->r_radps = -0.3;
    in->beta_rad = 0.2;
    in->rcf = -0.05;
    in->rcf_min = -0.86;
    in->rcf_static = 7.36;
    in->state = RR_RS_WHEEL_LIFT;
    in->worst_state = RR_RS_TWO_WHEEL_LIFT;
    in->t_worst = 2.62;
    in->two_wheel_lift_t = 2.3;
    in->n_hist = n;
    in->hist_t = ht;
    in->hist_rcf = hr;
    in->hist_phi = hp;
    in->unavailable = "channels not in the trajectory: fz1";
    in->has_ghost = 1;
    in->ghost_rcf = 1.2;
    in->ghost_phi_rad = -0.1;
    in->ghost_ay_mps2 = -7.0;
    in->main_label = "9-DOF";
    in->ghost_label = "3-DOF";
    in->ghost_spun_out = 1;
    in->ghost_t_spinout = 2.1;
    in->ghost_n_hist = n;
    in->ghost_hist_t = ht;
    in->ghost_hist_rcf = hr;
    in->ghost_hist_phi = hp;
}

/* the union of the widget boxes over the frame, as a fraction */
static double coverage(const rr_hud *hud, const rr_hud_input *in, int w, int h) {
    unsigned char *m = calloc((size_t)w * (size_t)h, 1);
    long n = 0;
    static const int ids[3] = {RR_HUD_BOX_PANEL, RR_HUD_BOX_GAUGE, RR_HUD_BOX_CHART};
    for (int k = 0; k < 3; k++) {
        int b[4];
        rr_hud_box(hud, in, ids[k], b);
        for (int y = b[1] < 0 ? 0 : b[1]; y < b[1] + b[3] && y < h; y++)
            for (int x = b[0] < 0 ? 0 : b[0]; x < b[0] + b[2] && x < w; x++)
                m[(size_t)y * (size_t)w + (size_t)x] = 1;
    }
    for (long i = 0; i < (long)w * h; i++)
        n += m[i];
    free(m);
    return (double)n / ((double)w * h);
}

static void test_small_frames(void) {
    enum { N = 121 };
    static double ht[N], hr[N], hp[N];
    for (int i = 0; i < N; i++) {
        ht[i] = 0.05 * i;
        hr[i] = 7.36 - 8.0 * fabs(sin(0.7 * ht[i]));
        hp[i] = -0.25 * sin(0.5 * ht[i]);
    }
    static const struct {
        int w, h;
        double min_px, max_cover;
    } sz[3] = {{640, 360, 10.0, 0.30}, {320, 180, 8.0, 0.40}, {1280, 720, 10.0, 1.0}};
    for (int k = 0; k < 3; k++) {
        rr_hud *hud = NULL;
        RR_CHECK(rr_hud_create(&hud, sz[k].w, sz[k].h, NULL) == RR_OK);
        if (!hud)
            continue;
        RR_CHECK(rr_hud_compact(hud) == (sz[k].w < RR_HUD_COMPACT_WIDTH));
        rr_hud_input in;
        busy_input(&in, ht, hr, hp, N);
        static rr_hud_text tx[512];
        int n = rr_hud_texts(hud, &in, tx, 512);
        RR_CHECK(n > 20 && n <= 512);
        double smallest = 1e9;
        int outside = 0;
        for (int i = 0; i < n && i < 512; i++) {
            smallest = fmin(smallest, tx[i].size_px);
            if (tx[i].x < 0 || tx[i].y < 0 || tx[i].x + tx[i].w > sz[k].w + 0.5 ||
                tx[i].y + tx[i].h > sz[k].h + 0.5) {
                outside++;
                fprintf(stderr, "  %dx%d: '%s' outside the frame\n", sz[k].w, sz[k].h, tx[i].str);
            }
        }
        /* coverage of a plain run's frame (no ghost, no notes); the busy one's is printed */
        rr_hud_input plain = in;
        plain.has_ghost = 0;
        plain.unavailable = NULL;
        plain.two_wheel_lift_t = NAN;
        double cov = coverage(hud, &plain, sz[k].w, sz[k].h);
        fprintf(stderr,
                "  %dx%d: %d texts, smallest %.1f px, widgets cover %.1f %% (with a ghost and "
                "two notes %.1f %%)\n",
                sz[k].w, sz[k].h, n, smallest, 100.0 * cov,
                100.0 * coverage(hud, &in, sz[k].w, sz[k].h));
        RR_CHECK_MSG(smallest >= sz[k].min_px, "%dx%d: smallest text %.1f px", sz[k].w, sz[k].h,
                     smallest);
        RR_CHECK(outside == 0);
        RR_CHECK_MSG(cov <= sz[k].max_cover, "%dx%d: widgets cover %.1f %%", sz[k].w, sz[k].h,
                     100.0 * cov);
        /* the ghost's column and its labels are there, the run labels as the HUD writes them */
        int ghost_label = 0, spun = 0;
        for (int i = 0; i < n && i < 512; i++) {
            ghost_label += !strcmp(tx[i].str, "3-DOF");
            spun += strstr(tx[i].str, "SPUN OUT") != NULL;
        }
        RR_CHECK_MSG(ghost_label >= 1 && spun >= 1, "%dx%d: ghost label %d, spin-out %d", sz[k].w,
                     sz[k].h, ghost_label, spun);
        rr_hud_destroy(hud);
    }
}

int main(void) {
    RR_RUN(test_small_frames);
    RR_RUN(test_occlusion);
    return RR_TEST_RESULT();
}
