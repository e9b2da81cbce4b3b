/* bench_mujoco.c - rollreplay against MuJoCo on the same geometry, interleaved in one process.
 *
 * The meshes (written by this program into OUT as binary STL): a body of 20,480 triangles (an
 * icosphere subdivided five times, stretched to 4.4 x 1.75 x 1.3 m) and a wheel of 4,800 (a
 * 1,200-segment cylinder, R 0.31 m, 0.2 m wide), used four times: 39,680 triangles a frame.
 * Both draw 1280x720 with 4x multisampling and a 1024-texel sun shadow map, read the frame back
 * and write a PNG with libpng at zlib level 1, unfiltered:
 *   rollreplay: the replay painter (renderer + HUD, no inset), PNGs on the frame sequence's writer
 *               thread, as "rollreplay render" does; OSMesa (llvmpipe), GL 4.5 core;
 *   MuJoCo:     mjr_render into its offscreen buffer (offsamples 4, shadowsize 1024) on an OSMesa
 *               context of its own, mjr_readPixels, a PNG through libpng, as a robotics user
 *               renders; no HUD.
 * The vehicle follows the same 6 s trajectory in both (mocap bodies for MuJoCo), the camera
 * follows it from behind. Blocks of F frames alternate (rollreplay, MuJoCo, rollreplay, ...) for
 * R rounds; the totals give the frames/s of each and their ratio, wall clock and process CPU time.
 *
 * usage: bench_mujoco [--frames F] [--rounds R] [--out DIR] [--lod PX]   (built only with
 * libmujoco-dev; --lod: rollreplay's level-of-detail bound in pixels, 0 off, default
 * RR_RENDER_LOD_PX) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>
#include <png.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_sim.h"

#define W 1280
#define H 720

static double cpu_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

/* ---------------------------------------------------------------- meshes */
typedef struct tri_list {
    float (*v)[3][3];
    int n, cap;
} tri_list;

static void tri_add(tri_list *t, const double a[3], const double b[3], const double c[3]) {
    if (t->n == t->cap) {
        t->cap = t->cap ? 2 * t->cap : 1024;
        t->v = realloc(t->v, sizeof *t->v * (size_t)t->cap);
        if (!t->v)
            abort();
    }
    for (int k = 0; k < 3; k++) {
        t->v[t->n][0][k] = (float)a[k];
        t->v[t->n][1][k] = (float)b[k];
        t->v[t->n][2][k] = (float)c[k];
    }
    t->n++;
}

static void unit(double p[3]) {
    double l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int k = 0; k < 3; k++)
        p[k] /= l;
}

static void subdivide(tri_list *out, const double a[3], const double b[3], const double c[3],
                      int level) {
    if (level == 0) {
        tri_add(out, a, b, c);
        return;
    }
    double ab[3], bc[3], ca[3];
    for (int k = 0; k < 3; k++) {
        ab[k] = 0.5 * (a[k] + b[k]);
        bc[k] = 0.5 * (b[k] + c[k]);
        ca[k] = 0.5 * (c[k] + a[k]);
    }
    unit(ab);
    unit(bc);
    unit(ca);
    subdivide(out, a, ab, ca, level - 1);
    subdivide(out, ab, b, bc, level - 1);
    subdivide(out, ca, bc, c, level - 1);
    subdivide(out, ab, bc, ca, level - 1);
}

/* unit icosphere, 20 4^level triangles, wound outward */
static void icosphere(tri_list *t, int level) {
    const double g = (1.0 + sqrt(5.0)) / 2.0;
    double v[12][3] = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                       {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    static const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int i = 0; i < 12; i++)
        unit(v[i]);
    for (int i = 0; i < 20; i++)
        subdivide(t, v[f[i][0]], v[f[i][1]], v[f[i][2]], level);
}

/* closed cylinder about the y axis (the axle), n segments: 4 n triangles, wound outward */
static void cylinder(tri_list *t, int n, double r, double w) {
    for (int i = 0; i < n; i++) {
        double a0 = 2 * RR_PI * i / n, a1 = 2 * RR_PI * (i + 1) / n;
        double p0[3] = {r * cos(a0), -w / 2, r * sin(a0)},
               p1[3] = {r * cos(a1), -w / 2, r * sin(a1)};
        double q0[3] = {p0[0], w / 2, p0[2]}, q1[3] = {p1[0], w / 2, p1[2]};
        double cl[3] = {0, -w / 2, 0}, cr[3] = {0, w / 2, 0};
        tri_add(t, p0, p1, q1);
        tri_add(t, p0, q1, q0);
        tri_add(t, cl, p1, p0);
        tri_add(t, cr, q0, q1);
    }
}

/* binary STL with the axes mapped: out = (s0 v[a0], s1 v[a1], s2 v[a2]) */
static int write_stl(const char *path, const tri_list *t, const int ax[3], const double sc[3]) {
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    char hdr[80] = "rollreplay bench_mujoco";
    fwrite(hdr, 1, 80, f);
    uint32_t n = (uint32_t)t->n;
    fwrite(&n, 4, 1, f);
    for (int i = 0; i < t->n; i++) {
        float p[3][3];
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                p[j][k] = (float)(sc[k] * t->v[i][j][ax[k]]);
        float e1[3], e2[3], nn[3];
        for (int k = 0; k < 3; k++) {
            e1[k] = p[1][k] - p[0][k];
            e2[k] = p[2][k] - p[0][k];
        }
        nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
        nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
        nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
        float l = sqrtf(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (int k = 0; k < 3; k++)
            nn[k] = l > 0 ? nn[k] / l : 0;
        uint16_t attr = 0;
        fwrite(nn, 4, 3, f);
        fwrite(p, 4, 9, f);
        fwrite(&attr, 2, 1, f);
    }
    return fclose(f) == 0;
}

/* ---------------------------------------------------------------- trajectory */
static int make_traj(rr_traj *tr, rr_model *m) {
    int n = 601;
    if (rr_traj_init(tr, n))
        return RR_ENOMEM;
    memset(m, 0, sizeof *m);
    rr_vehicle_default(&m->veh);
    m->u0 = 75.0 / 3.6;
    m->veh.tyre_radius = 0.31;
    rr_traj_set_model_meta(tr, m);
    rr_traj_meta_set(tr, "scene", "bench_mujoco");
    double fz0[4];
    rr_static_loads(m, fz0);
    double row[RR_TRAJ_NCH], x = 0, y = 0, psi = 0;
    for (int i = 0; i < n; i++) {
        double t = 0.01 * i;
        memset(row, 0, sizeof row);
        double s =
            t < 1 ? 0 : (t < 2.5 ? sin(RR_PI * (t - 1) / 1.5) : -sin(RR_PI * (t - 2.5) / 3.5));
        double r = 0.35 * s, phi = -0.1 * s;
        row[RR_CH_t] = t;
        row[RR_CH_swa] = 4.7 * s;
        row[RR_CH_delta1] = row[RR_CH_delta2] = 4.7 * s / 20;
        row[RR_CH_r] = r;
        row[RR_CH_phi] = phi;
        row[RR_CH_ay] = m->u0 * r;
        row[RR_CH_rcf] = 7.36 - 9.0 * fabs(s);
        psi += r * 0.01;
        x += m->u0 * cos(psi) * 0.01;
        y += m->u0 * sin(psi) * 0.01;
        row[RR_CH_x] = x;
        row[RR_CH_y] = y;
        row[RR_CH_psi] = psi;
        for (int w = 0; w < 4; w++)
            row[RR_CH_fz1 + w] = fz0[w];
        rr_traj_append(tr, row);
    }
    return RR_OK;
}

/* ---------------------------------------------------------------- MuJoCo side */
typedef struct mj_side {
    mjModel *m;
    mjData *d;
    mjvScene scn;
    mjvCamera cam;
    mjvOption opt;
    mjrContext con;
    OSMesaContext ctx;
    unsigned char *ctxbuf, *rgb, *flip;
    int body_mocap, wheel_mocap[4];
    char dir[1100];
} mj_side;

static int mj_png(const mj_side *s, long j) {
    char p[1200];
    snprintf(p, sizeof p, "%s/mujoco_%02ld.png", s->dir, j % 4);
    FILE *f = fopen(p, "wb");
    if (!f)
        return 0;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        return 0;
    }
    png_init_io(png, f);
    png_set_compression_level(png, 1);
    png_set_filter(png, 0, PNG_FILTER_NONE);
    png_set_IHDR(png, info, W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < H; y++) /* GL's bottom row first */
        png_write_row(png, s->rgb + (size_t)(H - 1 - y) * W * 3);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return fclose(f) == 0;
}

static int mj_open(mj_side *s, const char *out) {
    memset(s, 0, sizeof *s);
    snprintf(s->dir, sizeof s->dir, "%.1000s", out);
    char xml[1200], err[1000] = "";
    snprintf(xml, sizeof xml, "%s/ab_scene.xml", out);
    FILE *f = fopen(xml, "w");
    if (!f)
        return 0;
    fprintf(f,
            "<mujoco model=\"rollreplay_ab\">\n"
            "  <visual><global offwidth=\"%d\" offheight=\"%d\"/>\n"
            "    <quality offsamples=\"4\" shadowsize=\"1024\"/></visual>\n"
            "  <asset>\n"
            "    <mesh name=\"body\" file=\"ab_body_mj.stl\"/>\n"
            "    <mesh name=\"wheel\" file=\"ab_wheel_mj.stl\"/>\n"
            "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".32 .32 .33\"\n"
            "      rgb2=\".36 .36 .37\" width=\"512\" height=\"512\"/>\n"
            "    <material name=\"road\" texture=\"grid\" texrepeat=\"200 200\"/>\n"
            "  </asset>\n"
            "  <worldbody>\n"
            "    <light directional=\"true\" castshadow=\"true\" pos=\"0 0 20\"\n"
            "      dir=\"0.44 0.31 -0.85\"/>\n"
            "    <geom type=\"plane\" size=\"400 400 0.1\" material=\"road\"/>\n"
            "    <body name=\"car\" mocap=\"true\"><geom type=\"mesh\" mesh=\"body\"\n"
            "      rgba=\".62 .08 .07 1\" contype=\"0\" conaffinity=\"0\"/></body>\n",
            W, H);
    for (int i = 0; i < 4; i++)
        fprintf(f,
                "    <body name=\"w%d\" mocap=\"true\"><geom type=\"mesh\" mesh=\"wheel\"\n"
                "      rgba=\".08 .08 .08 1\" contype=\"0\" conaffinity=\"0\"/></body>\n",
                i);
    fprintf(f, "  </worldbody>\n</mujoco>\n");
    fclose(f);
    s->m = mj_loadXML(xml, NULL, err, sizeof err);
    if (!s->m) {
        fprintf(stderr, "bench_mujoco: MuJoCo: %s\n", err);
        return 0;
    }
    s->d = mj_makeData(s->m);
    s->body_mocap = s->m->body_mocapid[mj_name2id(s->m, mjOBJ_BODY, "car")];
    for (int i = 0; i < 4; i++) {
        char nm[8];
        snprintf(nm, sizeof nm, "w%d", i);
        s->wheel_mocap[i] = s->m->body_mocapid[mj_name2id(s->m, mjOBJ_BODY, nm)];
    }
    /* MuJoCo 2.2 draws with the fixed-function pipeline: a compatibility context */
    s->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    s->ctxbuf = malloc((size_t)W * H * 4);
    s->rgb = malloc((size_t)W * H * 3);
    if (!s->ctx || !s->ctxbuf || !s->rgb ||
        !OSMesaMakeCurrent(s->ctx, s->ctxbuf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bench_mujoco: no OSMesa context for MuJoCo\n");
        return 0;
    }
    mjv_defaultCamera(&s->cam);
    mjv_defaultOption(&s->opt);
    mjv_defaultScene(&s->scn);
    mjr_defaultContext(&s->con);
    mjv_makeScene(s->m, &s->scn, 100);
    mjr_makeContext(s->m, &s->con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &s->con);
    if (s->con.currentBuffer != mjFB_OFFSCREEN) {
        fprintf(stderr, "bench_mujoco: MuJoCo has no offscreen buffer\n");
        return 0;
    }
    s->cam.type = mjCAMERA_FREE;
    s->cam.distance = 9.0;
    s->cam.elevation = -14.0;
    return 1;
}

static void quat_zx(double psi, double phi, double q[4]) { /* rotation z(psi) then x(phi) */
    double cz = cos(psi / 2), sz = sin(psi / 2), cx = cos(phi / 2), sx = sin(phi / 2);
    q[0] = cz * cx;
    q[1] = cz * sx;
    q[2] = sz * sx;
    q[3] = sz * cx;
}

static int mj_frame(mj_side *s, const rr_frame *f, const rr_model *md, long j) {
    OSMesaMakeCurrent(s->ctx, s->ctxbuf, GL_UNSIGNED_BYTE, W, H);
    double psi = f->psi, phi = f->phi;
    double *bp = s->d->mocap_pos + 3 * s->body_mocap, *bq = s->d->mocap_quat + 4 * s->body_mocap;
    bp[0] = f->x + 0.1 * cos(psi);
    bp[1] = f->y + 0.1 * sin(psi);
    bp[2] = 0.82;
    quat_zx(psi, phi, bq);
    const double xa[4] = {md->veh.a, md->veh.a, -md->veh.b, -md->veh.b};
    const double ya[4] = {md->veh.tf, -md->veh.tf, md->veh.tr, -md->veh.tr};
    for (int i = 0; i < 4; i++) {
        double *p = s->d->mocap_pos + 3 * s->wheel_mocap[i];
        p[0] = f->x + xa[i] * cos(psi) - ya[i] * sin(psi);
        p[1] = f->y + xa[i] * sin(psi) + ya[i] * cos(psi);
        p[2] = 0.31;
        quat_zx(psi, 0.0, s->d->mocap_quat + 4 * s->wheel_mocap[i]);
    }
    mj_kinematics(s->m, s->d);
    s->cam.lookat[0] = f->x;
    s->cam.lookat[1] = f->y;
    s->cam.lookat[2] = 0.8;
    s->cam.azimuth = psi * 180.0 / RR_PI;
    mjv_updateScene(s->m, s->d, &s->opt, NULL, &s->cam, mjCAT_ALL, &s->scn);
    mjrRect vp = {0, 0, W, H};
    mjr_render(vp, &s->scn, &s->con);
    mjr_readPixels(s->rgb, NULL, vp, &s->con);
    return mj_png(s, j);
}

static void mj_close(mj_side *s) {
    if (s->ctx)
        OSMesaMakeCurrent(s->ctx, s->ctxbuf, GL_UNSIGNED_BYTE, W, H);
    mjr_freeContext(&s->con);
    mjv_freeScene(&s->scn);
    if (s->d)
        mj_deleteData(s->d);
    if (s->m)
        mj_deleteModel(s->m);
    if (s->ctx)
        OSMesaDestroyContext(s->ctx);
    free(s->ctxbuf);
    free(s->rgb);
}

/* ---------------------------------------------------------------- main */
int main(int argc, char **argv) {
    int frames = 20, rounds = 3;
    double lod_px = -1.0;
    const char *out = "build-bench-out/mujoco_ab";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--rounds") && i + 1 < argc)
            rounds = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--lod") && i + 1 < argc)
            lod_px = atof(argv[++i]);
        else {
            fprintf(stderr,
                    "usage: bench_mujoco [--frames F] [--rounds R] [--out DIR] [--lod PX]\n");
            return 2;
        }
    }
    if (frames < 1 || rounds < 1)
        return 2;
    char parent[1100];
    snprintf(parent, sizeof parent, "%.1000s", out);
    char *sl = strrchr(parent, '/');
    if (sl) {
        *sl = '\0';
        mkdir(parent, 0755);
    }
    mkdir(out, 0755);
    /* the meshes: rollreplay takes glTF axes (x left, y up, z forward), MuJoCo ISO (x forward,
     * y left, z up); a unit sphere stretched to the body's half-lengths */
    tri_list body = {0}, wheel = {0};
    icosphere(&body, 5);
    cylinder(&wheel, 1200, 0.31, 0.2);
    char bp[1200], wp[1200], bm[1200], wm[1200];
    snprintf(bp, sizeof bp, "%s/ab_body.stl", out);
    snprintf(wp, sizeof wp, "%s/ab_wheel.stl", out);
    snprintf(bm, sizeof bm, "%s/ab_body_mj.stl", out);
    snprintf(wm, sizeof wm, "%s/ab_wheel_mj.stl", out);
    /* unit sphere v = (fwd, left, up) */
    const int gl_ax[3] = {1, 2, 0}, iso_ax[3] = {0, 1, 2};
    const double body_gl[3] = {0.875, 0.65, 2.2}, body_iso[3] = {2.2, 0.875, 0.65};
    const double one[3] = {1, 1, 1};
    /* the wheel's axle is y (left) in ISO: glTF x = y_iso, y = z_iso, z = x_iso */
    if (!write_stl(bp, &body, gl_ax, body_gl) || !write_stl(bm, &body, iso_ax, body_iso) ||
        !write_stl(wp, &wheel, gl_ax, one) || !write_stl(wm, &wheel, iso_ax, one)) {
        fprintf(stderr, "bench_mujoco: cannot write the meshes into %s\n", out);
        return 2;
    }
    printf("bench_mujoco: body %d + 4 x wheel %d = %d triangles, %dx%d, 4x MSAA, shadows, PNG\n",
           body.n, wheel.n, body.n + 4 * wheel.n, W, H);
    free(body.v);
    free(wheel.v);

    rr_traj tr;
    rr_model md;
    rr_view v;
    if (make_traj(&tr, &md) || rr_view_init(&v, &tr, NULL))
        return 2;
    /* rollreplay: the painter as "rollreplay render" makes it, HUD on, no inset */
    rr_replay_opts o;
    rr_replay_opts_default(&o);
    o.width = W;
    o.height = H;
    o.inset = 0;
    o.body_mesh = bp;
    o.wheel_mesh = wp;
    o.force = 1;
    o.keyframes = 0;
    rr_diag d;
    rr_diag_clear(&d);
    rr_replay_painter *p = NULL;
    if (rr_replay_painter_create(&p, &o, &v, NULL, NULL, NULL, NULL, &d)) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_mujoco: rollreplay: %s\n", buf);
        return 2;
    }
    if (lod_px >= 0.0)
        rr_render_set_lod(rr_replay_painter_renderer(p), lod_px);
    const rr_render_info *ri = rr_renderer_info(rr_replay_painter_renderer(p));
    printf("  rollreplay: %s, %d + %d triangles, lod %g px, %s\n", ri->device, ri->body_triangles,
           ri->wheel_triangles, ri->lod_px, ri->gl_renderer);
    for (int k = 0; k < 2; k++) {
        printf("    %s levels of detail:", k ? "wheel" : "body");
        for (int i = 0; i < ri->lod_levels[k]; i++)
            printf(" %d (%.2g mm, %.2g cm2)", ri->lod_triangles[k][i], 1e3 * ri->lod_error_m[k][i],
                   1e4 * ri->lod_shade_m2[k][i]);
        printf("\n");
    }
    mj_side mj;
    if (!mj_open(&mj, out)) {
        mj_close(&mj);
        rr_replay_painter_destroy(p);
        return 2;
    }
    printf("  MuJoCo %s: offsamples %d, shadowsize %d, %s\n", mj_versionString(),
           mj.m->vis.quality.offsamples, mj.m->vis.quality.shadowsize,
           (const char *)"OSMesa compatibility context");
    /* warm-up: shaders, first touch */
    rr_image warm;
    rr_image_init(&warm, W, H);
    rr_replay_painter_draw(p, 0.0, &warm, NULL);
    rr_image_free(&warm);
    mj_frame(&mj, rr_replay_painter_frame(p), &md, 0);

    double rr_wall = 0, rr_cpu = 0, mj_wall = 0, mj_cpu = 0;
    char rdir[1200];
    snprintf(rdir, sizeof rdir, "%s/rollreplay", out);
    int st = RR_OK;
    long n = 0;
    for (int k = 0; k < rounds && !st; k++) {
        /* rollreplay: a frame sequence of F frames (writer thread), flushed at the end */
        rr_replay_seq *seq = NULL;
        double w0 = rr_clock_ms(), c0 = cpu_ms();
        rr_replay_seq_spec spec = {frames, 0, frames - 1, NULL};
        if ((st = rr_replay_seq_open(&seq, rdir, W, H, &spec, &o, NULL, NULL, &d)))
            break;
        for (int j = 0; j < frames && !st; j++) {
            double t = v.t0 + (v.t1 - v.t0) * (k * frames + j) / (rounds * frames);
            rr_image *im = rr_replay_seq_acquire(seq);
            st = rr_replay_painter_draw(p, t, im, &d);
            if (!st)
                st = rr_replay_seq_submit(seq, j, &d);
        }
        if (!st)
            st = rr_replay_seq_finish(seq, NULL, &d);
        rr_replay_seq_destroy(seq);
        double w1 = rr_clock_ms(), c1 = cpu_ms();
        /* MuJoCo: the same frame times */
        rr_frame f;
        for (int j = 0; j < frames && !st; j++) {
            double t = v.t0 + (v.t1 - v.t0) * (k * frames + j) / (rounds * frames);
            rr_view_frame(&v, t, &f);
            if (!mj_frame(&mj, &f, &md, j))
                st = RR_EIO;
        }
        double w2 = rr_clock_ms(), c2 = cpu_ms();
        rr_wall += w1 - w0;
        rr_cpu += c1 - c0;
        mj_wall += w2 - w1;
        mj_cpu += c2 - c1;
        n += frames;
        printf("  round %d: rollreplay %.1f frames/s, MuJoCo %.1f frames/s\n", k + 1,
               frames / ((w1 - w0) / 1e3), frames / ((w2 - w1) / 1e3));
    }
    if (st) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_mujoco: %s (%s)\n", rr_strerror(st), buf);
    } else {
        printf("  rollreplay: %.1f frames/s (%.1f ms CPU a frame, all threads)\n",
               n / (rr_wall / 1e3), rr_cpu / n);
        printf("  MuJoCo:     %.1f frames/s (%.1f ms CPU a frame)\n", n / (mj_wall / 1e3),
               mj_cpu / n);
        printf("  ratio rollreplay / MuJoCo: %.2fx wall clock, %.2fx CPU time\n", mj_wall / rr_wall,
               mj_cpu / rr_cpu);
        printf("  frames: %s/frames, %s/mujoco_*.png\n", rdir, out);
    }
    mj_close(&mj);
    rr_replay_painter_destroy(p);
    rr_view_free(&v);
    rr_traj_free(&tr);
    return st ? 1 : 0;
}
