/* test_render.c - the renderer checked from pixels, not golden files: roll direction of the body's
 * silhouette (ISO 8855: phi > 0 puts the right side down), the gap under a lifted wheel, a frame at
 * t equals the trajectory interpolated at t, byte-identical reruns, partial trajectories, mesh
 * placement and mesh errors. Meshes are written into the build tree by the test itself (a red body,
 * green wheels) so that pixels can be told apart by colour. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_sim.h"
#include "rr_test.h"

#define W 320
#define H 180

static char dir[1024], body_obj[1100], wheel_obj[1100], bad_obj[1100], flat_obj[1100];
static char inward_obj[1100], open_obj[1100];

/* ---------------------------------------------------------------- test meshes (glTF axes) */
/* faces wound outward; inward = 1 reverses them, skip = k leaves face k out (an open box) */
static void box_wound(FILE *f, int *nv, double x0, double x1, double y0, double y1, double z0,
                      double z1, int inward, int skip) {
    for (int i = 0; i < 8; i++)
        fprintf(f, "v %g %g %g\n", (i & 1) ? x1 : x0, (i & 2) ? y1 : y0, (i & 4) ? z1 : z0);
    static const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (int k = 0; k < 6; k++) {
        if (k == skip)
            continue;
        if (inward)
            fprintf(f, "f %d %d %d %d\n", *nv + q[k][3] + 1, *nv + q[k][2] + 1, *nv + q[k][1] + 1,
                    *nv + q[k][0] + 1);
        else
            fprintf(f, "f %d %d %d %d\n", *nv + q[k][0] + 1, *nv + q[k][1] + 1, *nv + q[k][2] + 1,
                    *nv + q[k][3] + 1);
    }
    *nv += 8;
}

static void box(FILE *f, int *nv, double x0, double x1, double y0, double y1, double z0,
                double z1) {
    box_wound(f, nv, x0, x1, y0, y1, z0, z1, 0, -1);
}

static void write_meshes(void) {
    const char *b = getenv("RR_BUILD_DIR");
    snprintf(dir, sizeof dir, "%s/test_render_data", b ? b : ".");
    mkdir(dir, 0755);
    char p[1100];
    snprintf(p, sizeof p, "%s/test.mtl", dir);
    FILE *f = fopen(p, "w");
    fprintf(f, "newmtl red\nKd 0.8 0.02 0.02\nnewmtl green\nKd 0.02 0.7 0.02\n");
    fclose(f);
    /* body: x = left (width 1.7), y = up, z = forward (length 4.5); a lower box and a cabin */
    snprintf(body_obj, sizeof body_obj, "%s/body.obj", dir);
    f = fopen(body_obj, "w");
    int nv = 0;
    fprintf(f, "mtllib test.mtl\nusemtl red\n");
    box(f, &nv, -0.85, 0.85, 0.0, 0.75, -2.25, 2.25);
    box(f, &nv, -0.7, 0.7, 0.75, 1.3, -1.2, 0.9);
    fclose(f);
    /* the same body wound inward (the cabin only), and with the lower box's top left open: the
     * renderer must draw both two-sided (a mesh from elsewhere is not always closed and wound
     * outward, which back-face culling needs) */
    snprintf(inward_obj, sizeof inward_obj, "%s/body_inward.obj", dir);
    f = fopen(inward_obj, "w");
    nv = 0;
    fprintf(f, "mtllib test.mtl\nusemtl red\n");
    box(f, &nv, -0.85, 0.85, 0.0, 0.75, -2.25, 2.25);
    box_wound(f, &nv, -0.7, 0.7, 0.75, 1.3, -1.2, 0.9, 1, -1);
    fclose(f);
    snprintf(open_obj, sizeof open_obj, "%s/body_open.obj", dir);
    f = fopen(open_obj, "w");
    nv = 0;
    fprintf(f, "mtllib test.mtl\nusemtl red\n");
    box_wound(f, &nv, -0.85, 0.85, 0.0, 0.75, -2.25, 2.25, 0, 3);
    box(f, &nv, -0.7, 0.7, 0.75, 1.3, -1.2, 0.9);
    fclose(f);
    /* wheel: a 24-sided cylinder, axle along x (left), diameter 2, width 0.6 */
    snprintf(wheel_obj, sizeof wheel_obj, "%s/wheel.obj", dir);
    f = fopen(wheel_obj, "w");
    fprintf(f, "mtllib test.mtl\nusemtl green\n");
    const int n = 24;
    for (int s = 0; s < 2; s++)
        for (int i = 0; i < n; i++) {
            double a = 2 * RR_PI * i / n;
            fprintf(f, "v %g %g %g\n", s ? 0.3 : -0.3, cos(a), sin(a));
        }
    fprintf(f, "v -0.3 0 0\nv 0.3 0 0\n");
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        fprintf(f, "f %d %d %d %d\n", i + 1, j + 1, n + j + 1, n + i + 1);
        fprintf(f, "f %d %d %d\n", 2 * n + 1, j + 1, i + 1);
        fprintf(f, "f %d %d %d\n", 2 * n + 2, n + i + 1, n + j + 1);
    }
    fclose(f);
    snprintf(bad_obj, sizeof bad_obj, "%s/garbage.gltf", dir);
    f = fopen(bad_obj, "w");
    fprintf(f, "{ this is not glTF");
    fclose(f);
    /* points and lines only: no triangles */
    snprintf(flat_obj, sizeof flat_obj, "%s/lines.obj", dir);
    f = fopen(flat_obj, "w");
    fprintf(f, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n");
    fclose(f);
}

/* ---------------------------------------------------------------- trajectories */
static void meta_paper(rr_traj *tr) {
    rr_traj_meta_set(tr, "a", "1.253");
    rr_traj_meta_set(tr, "b", "1.508");
    rr_traj_meta_set(tr, "tf", "0.75");
    rr_traj_meta_set(tr, "tr", "0.75");
    rr_traj_meta_set(tr, "hra", "0.3");
    rr_traj_meta_set(tr, "hs", "0.3");
    rr_traj_meta_set(tr, "tyre_radius", "0.3135");
    rr_traj_meta_set(tr, "kt", "200000");
    rr_traj_meta_set(tr, "u0", "20");
    rr_traj_meta_set(tr, "scene", "test");
}

/* two rows at t = 0 and 1 with the given values of selected channels (others 0) */
static void traj2(rr_traj *tr, const int *ch, const double *v0, const double *v1, int n) {
    RR_ASSERT(rr_traj_init(tr, 2) == RR_OK);
    meta_paper(tr);
    double row[RR_TRAJ_NCH];
    for (int r = 0; r < 2; r++) {
        memset(row, 0, sizeof row);
        row[RR_CH_t] = r;
        row[RR_CH_rcf] = 7.0;
        rr_model m;
        memset(&m, 0, sizeof m);
        rr_vehicle_default(&m.veh);
        double fz0[4];
        rr_static_loads(&m, fz0);
        for (int w = 0; w < 4; w++)
            row[RR_CH_fz1 + w] = fz0[w];
        for (int k = 0; k < n; k++)
            row[ch[k]] = r ? v1[k] : v0[k];
        RR_ASSERT(rr_traj_append(tr, row) == RR_OK);
    }
}

static void opts_small(rr_render_opts *o) {
    rr_render_opts_default(o);
    o->width = W;
    o->height = H;
    o->inset = 0;
    o->draw_path = 0;
    o->body_mesh = body_obj;
    o->wheel_mesh = wheel_obj;
}

static int render_at(const rr_traj *tr, const rr_render_opts *o, double t, rr_image *img) {
    rr_view v;
    rr_renderer *r = NULL;
    rr_diag d;
    int st = rr_view_init(&v, tr, &d);
    if (st)
        return st;
    st = rr_renderer_create(&r, o, &v, &d);
    if (st) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "renderer: %s\n", buf);
        rr_view_free(&v);
        return st;
    }
    rr_frame f;
    rr_view_frame(&v, t, &f);
    st = rr_render_frame(r, &f, img, NULL);
    rr_renderer_destroy(r);
    rr_view_free(&v);
    return st;
}

/* RR_TEST_DUMP=1 writes the frames as PPM into the build tree for a person to look at */
static void dump(const rr_image *im, const char *name) {
    if (!getenv("RR_TEST_DUMP"))
        return;
    char p[1200];
    snprintf(p, sizeof p, "%s/%s.ppm", dir, name);
    FILE *f = fopen(p, "wb");
    if (!f)
        return;
    fprintf(f, "P6\n%d %d\n255\n", im->w, im->h);
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w; x++)
            fwrite(im->rgba + (size_t)y * (size_t)im->stride + (size_t)x * 4, 1, 3, f);
    fclose(f);
}

static int is_red(const uint8_t *p) { return p[0] > 60 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
/* the test tyre: green, or yellow-orange where the lifted-wheel highlight tints it */
static int is_green(const uint8_t *p) { return p[1] > 40 && 2 * p[2] < p[1] && p[0] < 3 * p[1]; }
static const uint8_t *px(const rr_image *im, int x, int y) {
    return im->rgba + (size_t)y * (size_t)im->stride + (size_t)x * 4;
}

/* mean bottom row of the body's silhouette over the left and right thirds of its width (the
 * lower body's rear edge: the cabin, which shifts toward the low side, does not enter it) */
static void silhouette(const rr_image *im, double *bot_left, double *bot_right, int *count) {
    int x0 = W, x1 = -1, n = 0;
    int bot[W];
    for (int x = 0; x < W; x++) {
        bot[x] = -1;
        for (int y = 0; y < H; y++)
            if (is_red(px(im, x, y))) {
                bot[x] = y;
                n++;
            }
        if (bot[x] >= 0) {
            if (x < x0)
                x0 = x;
            x1 = x;
        }
    }
    *count = n;
    double sl = 0, sr = 0;
    int nl = 0, nr = 0, third = (x1 - x0 + 1) / 3;
    for (int x = x0 + 2; x <= x1 - 2; x++) {
        if (bot[x] < 0)
            continue;
        if (x < x0 + third) {
            sl += bot[x];
            nl++;
        } else if (x > x1 - third) {
            sr += bot[x];
            nr++;
        }
    }
    *bot_left = nl ? sl / nl : NAN;
    *bot_right = nr ? sr / nr : NAN;
}

static void test_roll_silhouette(void) {
    /* rear chase camera: the vehicle's left is the image's left; phi > 0 = right side down */
    rr_render_opts o;
    opts_small(&o);
    double tl[3], trt[3];
    const double phis[3] = {5.0 * RR_DEG, 0.0, -5.0 * RR_DEG};
    for (int k = 0; k < 3; k++) {
        rr_traj tr;
        int ch[1] = {RR_CH_phi};
        traj2(&tr, ch, &phis[k], &phis[k], 1);
        rr_image im;
        rr_image_init(&im, W, H);
        RR_CHECK(render_at(&tr, &o, 0.5, &im) == RR_OK);
        int n;
        silhouette(&im, &tl[k], &trt[k], &n);
        char name[32];
        snprintf(name, sizeof name, "roll_%d", k);
        dump(&im, name);
        RR_CHECK_MSG(n > 500, "body pixels: %d", n);
        rr_image_free(&im);
        rr_traj_free(&tr);
    }
    /* image rows grow downward: a lower right side has a larger bottom row */
    RR_CHECK_MSG(trt[0] - tl[0] > 1.5, "phi=+5: left %.2f, right %.2f", tl[0], trt[0]);
    RR_CHECK_MSG(fabs(trt[1] - tl[1]) < 0.6, "phi=0: left %.2f right %.2f", tl[1], trt[1]);
    RR_CHECK_MSG(tl[2] - trt[2] > 1.5, "phi=-5: left %.2f, right %.2f", tl[2], trt[2]);
}

/* green pixels in a vertical strip between the projections of two world points */
static int green_between(const rr_renderer *r, const rr_image *im, const double a[3],
                         const double b[3], int *greyish, int *total) {
    double pa[2], pb[2];
    rr_render_project(r, a, pa);
    rr_render_project(r, b, pb);
    int x = (int)floor(0.5 * (pa[0] + pb[0]));
    int y0 = (int)ceil(fmin(pa[1], pb[1])) + 1, y1 = (int)floor(fmax(pa[1], pb[1])) - 1;
    int g = 0;
    *greyish = *total = 0;
    for (int y = y0; y <= y1; y++)
        for (int dx = -1; dx <= 1; dx++) {
            const uint8_t *p = px(im, x + dx, y);
            (*total)++;
            if (is_green(p))
                g++;
            else if (abs(p[0] - p[1]) < 30 && abs(p[1] - p[2]) < 40)
                (*greyish)++;
        }
    return g;
}

static void test_wheel_lift_gap(void) {
    /* right front lifted: Fz = 0, 60 mm gap; right rear loaded */
    const double gap = 0.060, d0 = 0.0;
    rr_traj tr;
    rr_model m;
    memset(&m, 0, sizeof m);
    rr_vehicle_default(&m.veh);
    double fz0[4];
    rr_static_loads(&m, fz0);
    double dz = gap + fz0[1] / m.veh.kt; /* zu - d0 = gap */
    int ch[4] = {RR_CH_zu2, RR_CH_fz2, RR_CH_gap2, RR_CH_lift2};
    double v[4] = {dz, 0.0, gap, 1.0};
    traj2(&tr, ch, v, v, 4);
    (void)d0;
    rr_view view;
    RR_CHECK(rr_view_init(&view, &tr, NULL) == RR_OK);
    rr_frame f;
    rr_view_frame(&view, 0.5, &f);
    RR_CHECK(f.wheel[1].lifted && !f.wheel[3].lifted);
    RR_CHECK_NEAR(f.wheel[1].gap, gap, 1e-12, 0);
    rr_render_opts o;
    opts_small(&o);
    rr_camera cam;
    o.fixed_camera = &cam;
    rr_renderer *r = NULL;
    RR_CHECK(rr_renderer_create(&r, &o, &view, NULL) == RR_OK);
    if (!r)
        return;
    double wheel_half_width = 0.5 * 0.6 * (2 * 0.3135 / 2.0);
    for (int w = 1; w < 4; w += 2) {
        /* a camera 1.2 m to the right of the wheel, at 0.25 m, looking across at it */
        const double *c = f.wheel[w].centre;
        memset(&cam, 0, sizeof cam);
        cam.eye[0] = c[0];
        cam.eye[1] = c[1] - 1.2;
        cam.eye[2] = 0.25;
        cam.target[0] = c[0];
        cam.target[1] = c[1];
        cam.target[2] = 0.25;
        cam.up[2] = 1.0;
        cam.fovy = 30.0 * RR_DEG;
        rr_image im;
        rr_image_init(&im, W, H);
        RR_CHECK(rr_render_frame(r, &f, &im, NULL) == RR_OK);
        dump(&im, w == 1 ? "lift_lifted" : "lift_loaded");
        double yo = c[1] - wheel_half_width; /* outer face plane */
        double a[3] = {c[0], yo, 0.008}, b[3] = {c[0], yo, 0.052};
        int grey, total;
        int g = green_between(r, &im, a, b, &grey, &total);
        /* the tyre proper is there just above its bottom (and below the body) */
        double bottom = fmax(c[2] - 0.3135, 0.0);
        double ta[3] = {c[0], yo, bottom + 0.012}, tb[3] = {c[0], yo, bottom + 0.06};
        int tg, tt;
        int tyre = green_between(r, &im, ta, tb, &tg, &tt);
        RR_CHECK_MSG(tt > 0 && tyre == tt, "wheel %d: tyre pixels %d of %d", w + 1, tyre, tt);
        if (w == 1) {
            RR_CHECK_MSG(total >= 9 && g == 0 && grey == total,
                         "lifted wheel: %d green, %d ground of %d pixels in the gap", g, grey,
                         total);
        } else {
            RR_CHECK_MSG(total >= 9 && g == total, "loaded wheel: %d green of %d pixels", g, total);
        }
        rr_image_free(&im);
    }
    rr_renderer_destroy(r);
    rr_view_free(&view);
    rr_traj_free(&tr);
}

static void test_frame_is_interpolated(void) {
    /* rows at t = 0, 1 (phi 0 -> 0.125, x 0 -> 20, zu1 0 -> 0.04) rendered at t = 0.5 equal a
     * constant trajectory holding the midpoint, byte for byte */
    rr_render_opts o;
    opts_small(&o);
    int ch[3] = {RR_CH_phi, RR_CH_x, RR_CH_zu1};
    double a0[3] = {0.0, 0.0, 0.0}, a1[3] = {0.125, 20.0, 0.04};
    double mid[3] = {0.0625, 10.0, 0.02};
    rr_traj ta, tb;
    traj2(&ta, ch, a0, a1, 3);
    traj2(&tb, ch, mid, mid, 3);
    rr_image ia, ib, ic;
    rr_image_init(&ia, W, H);
    rr_image_init(&ib, W, H);
    rr_image_init(&ic, W, H);
    RR_CHECK(render_at(&ta, &o, 0.5, &ia) == RR_OK);
    RR_CHECK(render_at(&tb, &o, 0.5, &ib) == RR_OK);
    RR_CHECK(render_at(&ta, &o, 0.25, &ic) == RR_OK);
    RR_CHECK(memcmp(ia.rgba, ib.rgba, (size_t)H * ia.stride) == 0);
    RR_CHECK(memcmp(ia.rgba, ic.rgba, (size_t)H * ia.stride) != 0);
    rr_image_free(&ia);
    rr_image_free(&ib);
    rr_image_free(&ic);
    rr_traj_free(&ta);
    rr_traj_free(&tb);
}

static void test_deterministic(void) {
    /* full options (MSAA, shadows, inset, path): two renderers, two frames each, same bytes */
    rr_render_opts o;
    opts_small(&o);
    o.inset = 1;
    o.draw_path = 1;
    rr_traj tr;
    int ch[4] = {RR_CH_phi, RR_CH_x, RR_CH_psi, RR_CH_rcf};
    double v0[4] = {0.0, 0.0, 0.0, 7.0}, v1[4] = {0.08, 20.0, 0.3, -0.5};
    traj2(&tr, ch, v0, v1, 4);
    rr_image im[2][2];
    for (int k = 0; k < 2; k++) {
        rr_view v;
        rr_renderer *r = NULL;
        RR_CHECK(rr_view_init(&v, &tr, NULL) == RR_OK);
        RR_CHECK(rr_renderer_create(&r, &o, &v, NULL) == RR_OK);
        if (!r)
            return;
        for (int j = 0; j < 2; j++) {
            rr_frame f;
            rr_view_frame(&v, 0.4 + 0.5 * j, &f);
            rr_image_init(&im[k][j], W, H);
            RR_CHECK(rr_render_frame(r, &f, &im[k][j], NULL) == RR_OK);
        }
        if (k == 0) {
            const rr_render_info *in = rr_renderer_info(r);
            fprintf(stderr, "GL_RENDERER %s | GL_VERSION %s | GLSL %s | Mesa %s | %s, %d samples\n",
                    in->gl_renderer, in->gl_version, in->glsl_version, in->mesa_version,
                    in->profile, in->samples);
            RR_CHECK(strcmp(in->profile, "core") == 0);
            RR_CHECK(in->samples == 4);
            RR_CHECK(strstr(in->gl_renderer, "llvmpipe") != NULL);
        }
        rr_renderer_destroy(r);
        rr_view_free(&v);
    }
    for (int j = 0; j < 2; j++) {
        RR_CHECK(memcmp(im[0][j].rgba, im[1][j].rgba, (size_t)H * im[0][j].stride) == 0);
        rr_image_free(&im[0][j]);
        rr_image_free(&im[1][j]);
    }
    rr_traj_free(&tr);
}

static void test_partial_columns(void) {
    /* only t, r and phi: psi, x, y derived from r and u0; the frame still shows the vehicle */
    rr_traj tr;
    rr_traj_init_empty(&tr);
    RR_CHECK(rr_traj_reserve(&tr, 51) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_t) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_r) == RR_OK);
    RR_CHECK(rr_traj_add_channel(&tr, RR_CH_phi) == RR_OK);
    rr_traj_meta_set(&tr, "u0", "20");
    double row[RR_TRAJ_NCH] = {0};
    for (int i = 0; i <= 50; i++) {
        row[RR_CH_t] = 0.02 * i;
        row[RR_CH_r] = 0.3;
        row[RR_CH_phi] = 0.05;
        RR_CHECK(rr_traj_append(&tr, row) == RR_OK);
    }
    unsigned char derived[RR_TRAJ_NCH];
    RR_CHECK(rr_traj_derive_missing(&tr, 0.0, derived) == RR_OK);
    RR_CHECK(derived[RR_CH_psi] && derived[RR_CH_x] && derived[RR_CH_y]);
    rr_view v;
    RR_CHECK(rr_view_init(&v, &tr, NULL) == RR_OK);
    RR_CHECK(strstr(v.veh.defaulted, "tyre_radius") != NULL);
    rr_frame f;
    rr_view_frame(&v, 1.0, &f);
    RR_CHECK_NEAR(f.psi, 0.3, 1e-9, 0);
    RR_CHECK(isnan(f.rcf) && isnan(f.ay));
    rr_render_opts o;
    opts_small(&o);
    o.draw_path = 1;
    rr_renderer *r = NULL;
    RR_CHECK(rr_renderer_create(&r, &o, &v, NULL) == RR_OK);
    if (r) {
        rr_image im;
        rr_image_init(&im, W, H);
        RR_CHECK(rr_render_frame(r, &f, &im, NULL) == RR_OK);
        int red = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                red += is_red(px(&im, x, y));
        RR_CHECK_MSG(red > 500, "body pixels %d", red);
        rr_image_free(&im);
        rr_renderer_destroy(r);
    }
    rr_view_free(&v);
    rr_traj_free(&tr);
}

static void test_mesh_placement(void) {
    rr_traj tr;
    traj2(&tr, NULL, NULL, NULL, 0);
    rr_view_vehicle vv;
    rr_view_vehicle_from_traj(&tr, &vv);
    rr_mesh m;
    RR_CHECK(rr_mesh_load(&m, body_obj, RR_MESH_BODY, &vv, NULL, NULL, NULL) == RR_OK);
    RR_CHECK(m.ntris == 24);
    RR_CHECK_NEAR(m.hi[0] - m.lo[0], 1.62 * (1.253 + 1.508), 1e-5, 0);
    RR_CHECK_NEAR(0.5 * (m.hi[0] + m.lo[0]), 0.5 * (1.253 - 1.508), 1e-5, 0);
    RR_CHECK_NEAR(0.5 * (m.hi[1] + m.lo[1]), 0.0, 1e-5, 0);
    RR_CHECK_NEAR(m.lo[2], 0.14, 1e-5, 0);
    /* uniform scale: width / length as in the file (1.7 / 4.5), height 1.3 / 4.5 */
    RR_CHECK_NEAR((m.hi[1] - m.lo[1]) / (m.hi[0] - m.lo[0]), 1.7 / 4.5, 1e-5, 0);
    RR_CHECK_NEAR((m.hi[2] - m.lo[2]) / (m.hi[0] - m.lo[0]), 1.3 / 4.5, 1e-5, 0);
    rr_mesh_free(&m);
    RR_CHECK(rr_mesh_load(&m, wheel_obj, RR_MESH_WHEEL, &vv, NULL, NULL, NULL) == RR_OK);
    RR_CHECK_NEAR(m.hi[2] - m.lo[2], 2 * 0.3135, 1e-5, 0);
    RR_CHECK_NEAR(m.hi[1] - m.lo[1], 0.6 * 0.3135, 1e-5, 0); /* the axle is along y */
    RR_CHECK_NEAR(m.hi[0] + m.lo[0], 0.0, 1e-5, 0);
    rr_mesh_free(&m);
    rr_traj_free(&tr);
}

static void test_mesh_errors(void) {
    rr_traj tr;
    traj2(&tr, NULL, NULL, NULL, 0);
    rr_view v;
    RR_CHECK(rr_view_init(&v, &tr, NULL) == RR_OK);
    rr_render_opts o;
    opts_small(&o);
    rr_diag d;
    rr_renderer *r = (rr_renderer *)&o; /* must come back NULL */
    char missing[1200];
    snprintf(missing, sizeof missing, "%s/no_such_mesh.glb", dir);
    o.body_mesh = missing;
    RR_CHECK(rr_renderer_create(&r, &o, &v, &d) == RR_ENOTFOUND);
    RR_CHECK(r == NULL);
    RR_CHECK(strcmp(d.file, missing) == 0 && strcmp(d.key, "body mesh") == 0);
    o.body_mesh = body_obj;
    o.wheel_mesh = bad_obj;
    RR_CHECK(rr_renderer_create(&r, &o, &v, &d) == RR_EPARSE);
    RR_CHECK(strcmp(d.file, bad_obj) == 0 && strcmp(d.key, "wheel mesh") == 0);
    o.wheel_mesh = flat_obj;
    RR_CHECK(rr_renderer_create(&r, &o, &v, &d) == RR_EPARSE);
    RR_CHECK(strcmp(d.found, "no triangles") == 0);
    o.wheel_mesh = wheel_obj;
    o.msaa = 8;
    RR_CHECK(rr_renderer_create(&r, &o, &v, &d) == RR_EINVAL);
    rr_view_free(&v);
    rr_traj_free(&tr);
}

/* Winding: a body wound inward draws the same picture as the outward one (two-sided, not culled
 * away); an open box shows its inside through the hole (back faces drawn), where a culled one
 * would show the road. Compared on the red body pixels seen from above and behind. */
static int count_red(const rr_image *im) {
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            n += is_red(px(im, x, y));
    return n;
}

static void test_winding(void) {
    rr_traj tr;
    traj2(&tr, NULL, NULL, NULL, 0);
    rr_camera cam = {{-7.0, -3.0, 5.0}, {0.0, 0.0, 0.6}, {0.0, 0.0, 1.0}, 40.0 * RR_DEG};
    rr_render_opts o;
    opts_small(&o);
    o.fixed_camera = &cam;
    rr_image ref, in, op;
    RR_ASSERT(rr_image_init(&ref, W, H) == RR_OK && rr_image_init(&in, W, H) == RR_OK &&
              rr_image_init(&op, W, H) == RR_OK);
    RR_CHECK(render_at(&tr, &o, 0.5, &ref) == RR_OK);
    o.body_mesh = inward_obj;
    RR_CHECK(render_at(&tr, &o, 0.5, &in) == RR_OK);
    o.body_mesh = open_obj;
    RR_CHECK(render_at(&tr, &o, 0.5, &op) == RR_OK);
    dump(&ref, "winding_outward");
    dump(&in, "winding_inward");
    dump(&op, "winding_open");
    int nr = count_red(&ref), ni = count_red(&in), no = count_red(&op), differ = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            differ += is_red(px(&ref, x, y)) != is_red(px(&in, x, y));
    RR_CHECK_MSG(nr > 2000, "outward body: %d red pixels", nr);
    RR_CHECK_MSG(differ <= nr / 100, "inward body: %d of %d red pixels differ (%d red)", differ, nr,
                 ni);
    /* through the open top the inner walls and floor are red too (culled, the road would show
     * through the 1.7 x 4.5 m hole): at least as many red pixels as the closed body, less 5 %
     * (the boxes have no normals: flat ones since issue 13, and the wheels show through the
     * hole) */
    RR_CHECK_MSG(no >= nr - nr / 20, "open body: %d red pixels, closed %d", no, nr);
    rr_image_free(&ref);
    rr_image_free(&in);
    rr_image_free(&op);
    rr_traj_free(&tr);
}

/* level of detail (docs/rendering.md) on the default assets: a chain of coarser levels with
 * growing errors; the main view's triangles never grow as the camera backs away, a close-up draws
 * the meshes as loaded, a far camera fewer; the shadow pass takes levels too; off (lod_px 0)
 * draws the full meshes in every view; the same frame twice gives the same bytes */
static void test_lod(void) {
    rr_traj tr;
    traj2(&tr, NULL, NULL, NULL, 0);
    rr_render_opts o;
    opts_small(&o);
    o.body_mesh = o.wheel_mesh = NULL; /* the default sedan and wheel */
    o.msaa = 0;
    RR_CHECK(o.lod_px == RR_RENDER_LOD_PX);
    rr_view v;
    rr_renderer *r = NULL;
    RR_ASSERT(rr_view_init(&v, &tr, NULL) == RR_OK);
    rr_camera cam = {{-3.0, 0.0, 1.5}, {0.0, 0.0, 0.6}, {0.0, 0.0, 1.0}, 40.0 * RR_DEG};
    o.fixed_camera = &cam;
    RR_CHECK(rr_renderer_create(&r, &o, &v, NULL) == RR_OK);
    if (!r) {
        rr_view_free(&v);
        rr_traj_free(&tr);
        return;
    }
    const rr_render_info *in = rr_renderer_info(r);
    RR_CHECK(in->lod_px == RR_RENDER_LOD_PX);
    for (int k = 0; k < 2; k++) {
        /* the body has flat panels to simplify; most of the wheel's points are kept (tread) */
        RR_CHECK_MSG(in->lod_levels[k] >= (k ? 1 : 2), "mesh %d: %d levels", k, in->lod_levels[k]);
        RR_CHECK(in->lod_triangles[k][0] == (k ? in->wheel_triangles : in->body_triangles));
        RR_CHECK(in->lod_error_m[k][0] == 0.0);
        for (int i = 1; i < in->lod_levels[k]; i++) {
            RR_CHECK(in->lod_triangles[k][i] < in->lod_triangles[k][i - 1]);
            RR_CHECK(in->lod_error_m[k][i] >= in->lod_error_m[k][i - 1]);
            RR_CHECK(in->lod_shade_m2[k][i] >= in->lod_shade_m2[k][i - 1]);
        }
    }
    const long full = in->body_triangles + 4L * in->wheel_triangles;
    rr_frame f;
    rr_view_frame(&v, 0.5, &f);
    rr_image im[3];
    for (int k = 0; k < 3; k++)
        RR_ASSERT(rr_image_init(&im[k], W, H) == RR_OK);
    static const double dist[] = {3.0, 6.0, 12.0, 25.0, 50.0, 100.0, 200.0};
    long prev = full + 1, shadow = 0;
    for (size_t k = 0; k < sizeof dist / sizeof dist[0]; k++) {
        cam.eye[0] = -dist[k];
        cam.eye[2] = 0.6 + 0.3 * dist[k];
        rr_render_timing tm;
        RR_CHECK(rr_render_frame(r, &f, &im[0], &tm) == RR_OK);
        fprintf(stderr, "lod: camera %5.0f m back: triangles shadow %ld, main %ld (full %ld)\n",
                dist[k], tm.triangles[0], tm.triangles[1], full);
        RR_CHECK_MSG(tm.triangles[1] <= prev, "%g m: %ld triangles, %ld nearer", dist[k],
                     tm.triangles[1], prev);
        if (k == 0)
            RR_CHECK_MSG(tm.triangles[1] == full, "close-up: %ld of %ld", tm.triangles[1], full);
        prev = tm.triangles[1];
        shadow = tm.triangles[0];
    }
    RR_CHECK_MSG(prev < full, "200 m away: %ld of %ld triangles", prev, full);
    RR_CHECK_MSG(shadow < full, "shadow pass: %ld of %ld triangles", shadow, full);
    /* determinism: the same frame again, and from a second renderer */
    RR_CHECK(rr_render_frame(r, &f, &im[1], NULL) == RR_OK);
    RR_CHECK(memcmp(im[0].rgba, im[1].rgba, (size_t)H * im[0].stride) == 0);
    rr_renderer *r2 = NULL;
    RR_CHECK(rr_renderer_create(&r2, &o, &v, NULL) == RR_OK);
    if (r2) {
        RR_CHECK(rr_render_frame(r2, &f, &im[2], NULL) == RR_OK);
        RR_CHECK(memcmp(im[0].rgba, im[2].rgba, (size_t)H * im[0].stride) == 0);
        rr_renderer_destroy(r2);
    }
    /* off: the meshes as loaded in every view, also 200 m away */
    rr_render_set_lod(r, 0.0);
    RR_CHECK(in->lod_px == 0.0);
    rr_render_timing tm;
    RR_CHECK(rr_render_frame(r, &f, &im[1], &tm) == RR_OK);
    RR_CHECK(tm.triangles[0] == full && tm.triangles[1] == full);
    rr_renderer_destroy(r);
    o.lod_px = -1.0; /* refused */
    RR_CHECK(rr_renderer_create(&r, &o, &v, NULL) == RR_EINVAL);
    for (int k = 0; k < 3; k++)
        rr_image_free(&im[k]);
    rr_view_free(&v);
    rr_traj_free(&tr);
}

/* a mesh whose faces have vertices of their own (an ASCII STL with facet normals: a 300-segment
 * closed cylinder, axle along glTF x) gets levels too, simplified on its points; a far camera
 * draws fewer of its triangles, the same bytes twice */
static void test_lod_faceted(void) {
    char stl[1100];
    snprintf(stl, sizeof stl, "%s/cylinder.stl", dir);
    FILE *fp = fopen(stl, "w");
    RR_ASSERT(fp != NULL);
    const int n = 300;
    const double R = 0.31, hw = 0.1;
    fprintf(fp, "solid cylinder\n");
    for (int i = 0; i < n; i++) {
        double a0 = 2 * RR_PI * i / n, a1 = 2 * RR_PI * (i + 1) / n, am = 0.5 * (a0 + a1);
        double p0[3] = {-hw, R * cos(a0), R * sin(a0)}, p1[3] = {-hw, R * cos(a1), R * sin(a1)};
        double q0[3] = {hw, p0[1], p0[2]}, q1[3] = {hw, p1[1], p1[2]};
        double cl[3] = {-hw, 0, 0}, cr[3] = {hw, 0, 0};
        const double *tri[4][3] = {{p0, p1, q1}, {p0, q1, q0}, {cl, p1, p0}, {cr, q0, q1}};
        double nrm[4][3] = {{0, cos(am), sin(am)}, {0, cos(am), sin(am)}, {-1, 0, 0}, {1, 0, 0}};
        for (int t = 0; t < 4; t++) {
            fprintf(fp, "facet normal %g %g %g\nouter loop\n", nrm[t][0], nrm[t][1], nrm[t][2]);
            for (int c = 0; c < 3; c++)
                fprintf(fp, "vertex %.9g %.9g %.9g\n", tri[t][c][0], tri[t][c][1], tri[t][c][2]);
            fprintf(fp, "endloop\nendfacet\n");
        }
    }
    fprintf(fp, "endsolid cylinder\n");
    fclose(fp);
    rr_traj tr;
    traj2(&tr, NULL, NULL, NULL, 0);
    rr_render_opts o;
    opts_small(&o);
    o.body_mesh = NULL;
    o.wheel_mesh = stl;
    o.msaa = 0;
    rr_camera cam = {{-25.0, 0.0, 8.1}, {0.0, 0.0, 0.6}, {0.0, 0.0, 1.0}, 40.0 * RR_DEG};
    o.fixed_camera = &cam;
    rr_view v;
    rr_renderer *r = NULL;
    RR_ASSERT(rr_view_init(&v, &tr, NULL) == RR_OK);
    RR_CHECK(rr_renderer_create(&r, &o, &v, NULL) == RR_OK);
    if (r) {
        const rr_render_info *in = rr_renderer_info(r);
        RR_CHECK_MSG(in->lod_levels[1] >= 3, "faceted wheel: %d levels", in->lod_levels[1]);
        for (int i = 1; i < in->lod_levels[1]; i++)
            RR_CHECK(in->lod_triangles[1][i] < in->lod_triangles[1][i - 1]);
        RR_CHECK(in->wheel_report.culled); /* its levels are closed and outward too */
        rr_frame f;
        rr_view_frame(&v, 0.5, &f);
        rr_image a, b;
        RR_ASSERT(rr_image_init(&a, W, H) == RR_OK && rr_image_init(&b, W, H) == RR_OK);
        rr_render_timing tm;
        RR_CHECK(rr_render_frame(r, &f, &a, &tm) == RR_OK);
        RR_CHECK(rr_render_frame(r, &f, &b, NULL) == RR_OK);
        RR_CHECK(memcmp(a.rgba, b.rgba, (size_t)H * a.stride) == 0);
        const long full = in->body_triangles + 4L * in->wheel_triangles;
        RR_CHECK_MSG(tm.triangles[1] < full - 4L * in->wheel_triangles / 2,
                     "25 m away: %ld of %ld triangles", tm.triangles[1], full);
        rr_image_free(&a);
        rr_image_free(&b);
        rr_renderer_destroy(r);
    }
    rr_view_free(&v);
    rr_traj_free(&tr);
}

int main(void) {
    write_meshes();
    RR_RUN(test_mesh_placement);
    RR_RUN(test_mesh_errors);
    RR_RUN(test_roll_silhouette);
    RR_RUN(test_wheel_lift_gap);
    RR_RUN(test_frame_is_interpolated);
    RR_RUN(test_deterministic);
    RR_RUN(test_partial_columns);
    RR_RUN(test_winding);
    RR_RUN(test_lod);
    RR_RUN(test_lod_faceted);
    return RR_TEST_RESULT();
}
