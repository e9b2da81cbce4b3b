/* bench_render.c - frames per second of the renderer, split into shadow pass, main pass (views +
 * MSAA resolve), readback, overlay (HUD) and PNG encode, then the pipelined figure through the
 * replay library's frame sequence (PNG encoded on the writer thread while the next frame draws,
 * as "rollreplay render" does; frames in OUT/pipelined/frames).
 *
 * usage: bench_render [--frames N] [--repeat R] [--out DIR] [--body-mesh F --wheel-mesh F]
 *                     [--png-level N] [--quick] [--config WxH,MSAA,SHADOWS]... [--lod PX]
 * (--config, up to 8 times, replaces the default configurations, e.g. --config 1280x720,4,0 for
 * MSAA without shadows; --lod PX: the level of detail's bound in pixels, 0 off, default
 * RR_RENDER_LOD_PX; the vehicle triangles drawn per frame in each view are printed)
 * Configurations: 1280x720 and 1920x1080 with 4x MSAA, shadows and HUD; 1280x720 with MSAA and
 * shadows off. Each is repeated R times and the best run is reported (the machine is shared).
 * The scene: a fishhook-like trajectory of the default vehicle, chase camera and side inset. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_sim.h"

typedef struct bench_cfg {
    const char *name;
    int w, h, msaa, shadows;
} bench_cfg;

typedef struct bench_res {
    double shadow, main_, readback, overlay, encode, serial_fps, pipelined_fps, draw_ms;
    double draw_cpu_ms, pipe_cpu_ms; /* process CPU time (all threads) per frame */
    double tris[3];                  /* vehicle triangles a frame: shadow pass, main view, inset */
} bench_res;

/* CPU time of the whole process (llvmpipe's rasteriser threads and the encoder included): on a
 * shared machine it says what a frame costs even when the wall clock is stretched by others */
static double cpu_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

/* a 6 s trajectory: steer left, then right, with roll up to 6 deg and a lifted right front
 * wheel near the end, sampled at 100 Hz */
static int make_traj(rr_traj *tr) {
    int n = 601;
    if (rr_traj_init(tr, n))
        return RR_ENOMEM;
    rr_model m;
    memset(&m, 0, sizeof m);
    rr_vehicle_default(&m.veh);
    m.u0 = 75.0 / 3.6;
    m.veh.tyre_radius = 0.3135; /* 195/65 R15 (the scene loader would take the .tir's) */
    rr_traj_set_model_meta(tr, &m);
    rr_traj_meta_set(tr, "scene", "bench");
    double fz0[4];
    rr_static_loads(&m, fz0);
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
        row[RR_CH_ay] = m.u0 * r;
        row[RR_CH_rcf] = 7.36 - 9.0 * fabs(s);
        psi += r * 0.01;
        x += m.u0 * cos(psi) * 0.01;
        y += m.u0 * sin(psi) * 0.01;
        row[RR_CH_x] = x;
        row[RR_CH_y] = y;
        row[RR_CH_psi] = psi;
        for (int w = 0; w < 4; w++)
            row[RR_CH_fz1 + w] = fz0[w];
        if (phi > 0.08) { /* left side up */
            row[RR_CH_gap1] = 0.5 * (phi - 0.08);
            row[RR_CH_lift1] = 1;
            row[RR_CH_fz1] = 0;
            row[RR_CH_zu1] = row[RR_CH_gap1] + fz0[0] / m.veh.kt;
        }
        rr_traj_append(tr, row);
    }
    return RR_OK;
}

typedef struct enc_job {
    char dir[1024];
    int level;
} enc_job;

static int encode(const rr_image *img, long j, void *user) {
    enc_job *e = user;
    char p[1100];
    snprintf(p, sizeof p, "%s/bench_%02ld.png", e->dir, j % 4);
    return rr_png_write_atomic(p, img, e->level, 1, NULL);
}

static int run_cfg(const bench_cfg *c, const rr_view *v, const char *body, const char *wheel,
                   int frames, double lod_px, enc_job *ej, bench_res *res,
                   rr_render_info *info_out) {
    /* the renderer and HUD as "rollreplay render" makes them (rr_replay painter) */
    rr_replay_opts o;
    rr_replay_opts_default(&o);
    o.width = c->w;
    o.height = c->h;
    o.msaa = c->msaa;
    o.shadows = c->shadows;
    o.body_mesh = body;
    o.wheel_mesh = wheel;
    o.png_level = ej->level;
    o.force = 1;
    o.keyframes = 0;
    rr_diag d;
    rr_diag_clear(&d);
    int st;
    rr_replay_painter *p = NULL;
    if ((st = rr_replay_painter_create(&p, &o, v, NULL, NULL, NULL, NULL, &d))) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_render: %s\n", buf);
        return st;
    }
    rr_renderer *r = rr_replay_painter_renderer(p);
    rr_hud *hud = rr_replay_painter_hud(p);
    if (lod_px >= 0.0)
        rr_render_set_lod(r, lod_px);
    *info_out = *rr_renderer_info(r);
    rr_image img;
    rr_image_init(&img, c->w, c->h);
    rr_frame f;
    rr_hud_input in;
    memset(res, 0, sizeof *res);
    /* serial, stage by stage (glFinish between stages) */
    rr_view_frame(v, 0.0, &f);
    rr_render_frame(r, &f, &img, NULL); /* warm-up: shader compile, first-touch */
    double t_all = rr_clock_ms();
    for (int j = 0; j < frames; j++) {
        double t = v->t0 + (v->t1 - v->t0) * j / frames;
        rr_view_frame(v, t, &f);
        rr_render_timing tm;
        rr_render_frame(r, &f, &img, &tm);
        double t0 = rr_clock_ms();
        rr_render_hud_input(r, v, &f, NULL, &in);
        rr_hud_draw(hud, &in, &img);
        double t1 = rr_clock_ms();
        encode(&img, j, ej);
        double t2 = rr_clock_ms();
        res->shadow += tm.shadow_ms;
        res->main_ += tm.main_ms;
        res->readback += tm.readback_ms;
        res->overlay += t1 - t0;
        res->encode += t2 - t1;
        for (int k = 0; k < 3; k++)
            res->tris[k] += (double)tm.triangles[k] / frames;
    }
    res->serial_fps = frames / ((rr_clock_ms() - t_all) / 1e3);
    res->shadow /= frames;
    res->main_ /= frames;
    res->readback /= frames;
    res->overlay /= frames;
    res->encode /= frames;
    /* drawing alone (no timing fences), then the pipelined product path */
    double t_draw = rr_clock_ms(), c_draw = cpu_ms();
    for (int j = 0; j < frames; j++) {
        double t = v->t0 + (v->t1 - v->t0) * j / frames;
        rr_replay_painter_draw(p, t, &img, NULL);
    }
    res->draw_ms = (rr_clock_ms() - t_draw) / frames;
    res->draw_cpu_ms = (cpu_ms() - c_draw) / frames;
    /* the product loop: rr_replay's frame sequence (PNG files on the writer thread) */
    char pdir[1100];
    snprintf(pdir, sizeof pdir, "%.1000s/pipelined", ej->dir);
    rr_replay_seq *seq = NULL;
    rr_replay_seq_spec spec = {frames, 0, frames - 1, NULL};
    if ((st = rr_replay_seq_open(&seq, pdir, c->w, c->h, &spec, &o, NULL, NULL, &d))) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_render: %s\n", buf);
        rr_image_free(&img);
        rr_replay_painter_destroy(p);
        return st;
    }
    double t_pipe = rr_clock_ms(), c_pipe = cpu_ms();
    for (int j = 0; j < frames && !st; j++) {
        double t = v->t0 + (v->t1 - v->t0) * j / frames;
        rr_image *im = rr_replay_seq_acquire(seq);
        st = rr_replay_painter_draw(p, t, im, &d);
        if (!st)
            st = rr_replay_seq_submit(seq, j, &d);
    }
    if (!st)
        st = rr_replay_seq_finish(seq, NULL, &d);
    res->pipelined_fps = frames / ((rr_clock_ms() - t_pipe) / 1e3);
    res->pipe_cpu_ms = (cpu_ms() - c_pipe) / frames;
    rr_replay_seq_destroy(seq);
    rr_image_free(&img);
    rr_replay_painter_destroy(p);
    return st;
}

int main(int argc, char **argv) {
    int frames = 60, repeat = 3, level = 1, quick = 0, nuser = 0;
    double lod_px = -1.0; /* < 0: the renderer's default */
    bench_cfg user[8];
    char user_name[8][64];
    const char *out = "build-bench-out", *body = NULL, *wheel = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--repeat") && i + 1 < argc)
            repeat = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--body-mesh") && i + 1 < argc)
            body = argv[++i];
        else if (!strcmp(argv[i], "--wheel-mesh") && i + 1 < argc)
            wheel = argv[++i];
        else if (!strcmp(argv[i], "--png-level") && i + 1 < argc)
            level = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--quick"))
            quick = 1;
        else if (!strcmp(argv[i], "--lod") && i + 1 < argc)
            lod_px = atof(argv[++i]);
        else if (!strcmp(argv[i], "--config") && i + 1 < argc && nuser < 8) {
            bench_cfg *c = &user[nuser];
            if (sscanf(argv[++i], "%dx%d,%d,%d", &c->w, &c->h, &c->msaa, &c->shadows) != 4 ||
                c->w < 16 || c->h < 16) {
                fprintf(stderr, "bench_render: --config WxH,MSAA,SHADOWS (e.g. 1280x720,4,0)\n");
                return 2;
            }
            snprintf(user_name[nuser], sizeof user_name[nuser], "%dx%d msaa%d%s hud", c->w, c->h,
                     c->msaa, c->shadows ? " shadows" : " no-shadows");
            c->name = user_name[nuser++];
        } else {
            fprintf(stderr, "usage: bench_render [--frames N] [--repeat R] [--out DIR] "
                            "[--body-mesh F] [--wheel-mesh F] [--png-level N] [--quick] "
                            "[--config WxH,MSAA,SHADOWS]... [--lod PX]\n");
            return 2;
        }
    }
    if (frames < 1 || repeat < 1)
        return 2;
    mkdir(out, 0755);
    rr_traj tr;
    if (make_traj(&tr))
        return 2;
    rr_view v;
    if (rr_view_init(&v, &tr, NULL))
        return 2;
    enc_job ej;
    snprintf(ej.dir, sizeof ej.dir, "%s", out);
    ej.level = level;
    static const bench_cfg cfgs[] = {{"1280x720 msaa4 shadows hud", 1280, 720, 4, 1},
                                     {"1920x1080 msaa4 shadows hud", 1920, 1080, 4, 1},
                                     {"1280x720 no-msaa no-shadows hud", 1280, 720, 0, 0}};
    int ncfg = quick ? 1 : 3;
    const bench_cfg *cfg = cfgs;
    if (nuser) {
        cfg = user;
        ncfg = nuser;
    }
    rr_render_info info;
    memset(&info, 0, sizeof info);
    printf("%-33s %7s %7s %7s %7s %7s | %7s %7s %9s %9s %7s %6s\n", "configuration", "shadow",
           "main", "readbk", "overlay", "encode", "draw", "drawcpu", "serial", "pipelined",
           "pipecpu", "ratio");
    printf("%-33s %7s %7s %7s %7s %7s | %7s %7s %9s %9s %7s %6s\n", "", "ms", "ms", "ms", "ms",
           "ms", "ms", "ms", "frames/s", "frames/s", "ms", "");
    for (int k = 0; k < ncfg; k++) {
        bench_res best;
        for (int rep = 0; rep < repeat; rep++) {
            bench_res res;
            int st = run_cfg(&cfg[k], &v, body, wheel, frames, lod_px, &ej, &res, &info);
            if (st) {
                fprintf(stderr, "bench_render: %s: %s\n", cfg[k].name, rr_strerror(st));
                return 2;
            }
            /* best of the repeats, figure by figure (other processes only ever slow a run) */
            if (rep == 0) {
                best = res;
                continue;
            }
            best.shadow = fmin(best.shadow, res.shadow);
            best.main_ = fmin(best.main_, res.main_);
            best.readback = fmin(best.readback, res.readback);
            best.overlay = fmin(best.overlay, res.overlay);
            best.encode = fmin(best.encode, res.encode);
            best.draw_ms = fmin(best.draw_ms, res.draw_ms);
            best.draw_cpu_ms = fmin(best.draw_cpu_ms, res.draw_cpu_ms);
            best.pipe_cpu_ms = fmin(best.pipe_cpu_ms, res.pipe_cpu_ms);
            best.serial_fps = fmax(best.serial_fps, res.serial_fps);
            best.pipelined_fps = fmax(best.pipelined_fps, res.pipelined_fps);
        }
        /* ratio: pipelined frame time over drawing time (drawing = render + overlay) */
        double ratio = (1e3 / best.pipelined_fps) / best.draw_ms;
        printf("%-33s %7.1f %7.1f %7.1f %7.1f %7.1f | %7.1f %7.1f %9.1f %9.1f %7.1f %6.2f\n",
               cfg[k].name, best.shadow, best.main_, best.readback, best.overlay, best.encode,
               best.draw_ms, best.draw_cpu_ms, best.serial_fps, best.pipelined_fps,
               best.pipe_cpu_ms, ratio);
        printf("%-33s vehicle triangles a frame: shadow %.0f, main %.0f, inset %.0f (lod %g px)\n",
               "", best.tris[0], best.tris[1], best.tris[2], info.lod_px);
        fflush(stdout);
    }
    printf("\nGL_RENDERER %s\nGL_VERSION %s\nGL_SHADING_LANGUAGE_VERSION %s\nMesa %s, %s profile, "
           "%s\nbody %s (%d triangles), wheel %s (%d triangles); %d frames, best of %d, png "
           "level %d\n",
           info.gl_renderer, info.gl_version, info.glsl_version, info.mesa_version, info.profile,
           info.backend, info.body_mesh, info.body_triangles, info.wheel_mesh, info.wheel_triangles,
           frames, repeat, level);
    for (int k = 0; k < 2; k++) {
        printf("%s levels of detail:", k ? "wheel" : "body");
        for (int i = 0; i < info.lod_levels[k]; i++)
            printf(" %d (%.2g mm, %.2g cm2)", info.lod_triangles[k][i],
                   1e3 * info.lod_error_m[k][i], 1e4 * info.lod_shade_m2[k][i]);
        printf("\n");
    }
    rr_view_free(&v);
    rr_traj_free(&tr);
    return 0;
}
