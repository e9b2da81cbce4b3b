/* cmd_grid.c - "rollreplay grid RUN_DIR... --cols N": argument parsing only. The grid itself
 * (several runs side by side at one time base, DIR/frames/, DIR/frames.csv, DIR/grid.json, the
 * video) is rr_replay_grid (rr_replay.h). */
#if defined(RR_HAVE_VIDEO) && defined(RR_HAVE_REPLAY)
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"

#define MAX_RUNS 16

typedef struct grid_args {
    const char *runs[MAX_RUNS];
    int n;
    int cols;
    const char *outdir;
    rr_replay_opts o; /* width x height: each tile */
    char labels_buf[2048];
    const char *labels[MAX_RUNS];
    int n_labels;
    int quiet;
} grid_args;

static void usage(FILE *f) {
    fprintf(f, "usage: rollreplay grid RUN_DIR|TRAJECTORY.csv... [--cols N] [-o DIR] [options]\n\n"
               "Shows several runs side by side at one time base: DIR/frames/frame_%%06d.png,\n"
               "DIR/frames.csv, DIR/grid.json (default DIR: out/grid). A RUN_DIR holds\n"
               "trajectory.csv (rollreplay simulate or run). Tiles fill rows left to right in the\n"
               "order given.\n"
               "  --cols N            tiles per row (default: all in one row up to 3)\n"
               "  --size WxH          size of each tile (default 640x360)\n"
               "  --labels A,B,...    tile labels (default: each run's scene name, with its model\n"
               "                      where two runs share a scene)\n"
               "  --fps F             frames per second (default 30)\n"
               "  --time a:b          trajectory time span, s (default: all runs' span)\n"
               "  --slowmo F          each trajectory second takes F video seconds\n"
               "  --camera C          chase (default), side, top, trackside, orbit\n"
               "  --msaa 0|2|4        multisampling (default 4)\n"
               "  --no-shadows        no sun shadow map\n"
               "  --lod PX            level of detail (default 0.5 px; 0: every triangle)\n"
               "  --backend B         GL context: osmesa (default) or egl\n"
               "  --no-hud            tiles without the HUD overlay\n"
               "  --video FILE        also encode FILE (.mp4, .webm, .gif) with ffmpeg\n"
               "  --no-frames         with --video: no PNG frames\n"
               "  --crf N             video quality (default 20; lower is better)\n"
               "  --codec NAME        ffmpeg encoder (default libx264 / libvpx-vp9 / gif)\n"
               "  --preset NAME       x264 preset (default veryfast)\n"
               "  --png-level N       PNG level 0..9 (default 1: fastest)\n"
               "  --force             overwrite existing frames\n"
               "  --resume            finish an interrupted grid: keep the frames whose size and\n"
               "                      SHA-256 match the journal, draw the rest (same grid only)\n"
               "  --independent-scales  each tile scales its own strip chart and gauge (default:\n"
               "                      one scale for all, so equal values look equal)\n"
               "  --quiet             no progress lines\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_FRAMES | RR_CLI_BUDGET_PIXELS | RR_CLI_BUDGET_MEMORY);
    fprintf(f, "Ctrl-C (SIGINT) or SIGTERM finishes the frame being written, stops ffmpeg,\n"
               "removes temporary files and exits 130 / 143; --resume continues from there.\n");
}

/* the replay options of a grid (also "sweep render"): 1 = argv[*i] was one (its value taken),
 * 0 = not one of them, 2 = a bad value (printed) */
int rr_cli_grid_option(const char *cmd, int argc, char **argv, int *i, rr_replay_opts *ro) {
    const char *o = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
#define NEED()                                                                                     \
    do {                                                                                           \
        if (!v)                                                                                    \
            return rr_cli_bad_value(cmd, o, NULL, "a value");                                      \
        (*i)++;                                                                                    \
    } while (0)
    if (!strcmp(o, "--size")) {
        NEED();
        if (rr_parse_size(v, 16, 4096, &ro->width, &ro->height) != RR_OK)
            return rr_cli_bad_value(cmd, o, v, "WxH with 16 <= W, H <= 4096");
    } else if (!strcmp(o, "--fps")) {
        NEED();
        if (rr_parse_double(v, -DBL_MAX, DBL_MAX, &ro->fps) != RR_OK || !(ro->fps > 0) ||
            ro->fps > 1000)
            return rr_cli_bad_value(cmd, o, v, "a frame rate in (0, 1000]");
    } else if (!strcmp(o, "--slowmo")) {
        NEED();
        if (rr_parse_double(v, -DBL_MAX, DBL_MAX, &ro->slowmo) != RR_OK || !(ro->slowmo > 0) ||
            ro->slowmo > 1000)
            return rr_cli_bad_value(cmd, o, v, "a factor in (0, 1000]");
    } else if (!strcmp(o, "--time")) {
        NEED();
        if (rr_cli_time_range(v, &ro->t_start, &ro->t_end) != RR_OK)
            return rr_cli_bad_value(cmd, o, v, "a:b in seconds with a <= b");
        ro->time_set = 1;
    } else if (!strcmp(o, "--camera")) {
        NEED();
        if (rr_camera_parse(v, &ro->camera))
            return rr_cli_bad_value(cmd, o, v, "chase, side, top, trackside or orbit");
    } else if (!strcmp(o, "--msaa")) {
        NEED();
        if (rr_parse_int(v, 0, 4, &ro->msaa) != RR_OK || ro->msaa == 1 || ro->msaa == 3)
            return rr_cli_bad_value(cmd, o, v, "0, 2 or 4");
    } else if (!strcmp(o, "--no-shadows")) {
        ro->shadows = 0;
    } else if (!strcmp(o, "--lod")) {
        NEED();
        if (rr_parse_double(v, 0.0, 100.0, &ro->lod_px) != RR_OK)
            return rr_cli_bad_value(cmd, o, v, "pixels 0..100 (0: the meshes as loaded)");
    } else if (!strcmp(o, "--backend")) {
        NEED();
        rr_render_backend b;
        if (rr_render_backend_parse(v, &b))
            return rr_cli_bad_value(cmd, o, v, "osmesa or egl");
        ro->backend = (int)b;
    } else if (!strcmp(o, "--no-hud")) {
        ro->hud = 0;
    } else if (!strcmp(o, "--video")) {
        NEED();
        rr_video_format f;
        if (rr_video_format_from_path(v, &f))
            return rr_cli_bad_value(cmd, o, v, "a file name ending in .mp4, .webm or .gif");
        ro->video = v;
    } else if (!strcmp(o, "--no-frames")) {
        ro->png = 0;
    } else if (!strcmp(o, "--crf")) {
        NEED();
        if (rr_parse_int(v, 0, 63, &ro->video_opts.crf) != RR_OK)
            return rr_cli_bad_value(cmd, o, v, "an integer 0..63");
    } else if (!strcmp(o, "--codec")) {
        NEED();
        ro->video_opts.codec = v;
    } else if (!strcmp(o, "--preset")) {
        NEED();
        ro->video_opts.preset = v;
    } else if (!strcmp(o, "--png-level")) {
        NEED();
        if (rr_parse_int(v, 0, 9, &ro->png_level) != RR_OK)
            return rr_cli_bad_value(cmd, o, v, "an integer 0..9");
    } else if (!strcmp(o, "--force")) {
        ro->force = 1;
    } else if (!strcmp(o, "--resume")) {
        ro->resume = 1;
    } else if (!strcmp(o, "--independent-scales")) {
        ro->independent_scales = 1;
    } else {
        return 0;
    }
#undef NEED
    return 1;
}

void rr_cli_grid_defaults(rr_replay_opts *ro) {
    rr_replay_opts_default(ro);
    ro->width = 640; /* a tile: a third of the replay default's width */
    ro->height = 360;
    ro->inset = 0;
    ro->keyframes = 0;
}

static int parse_args(int argc, char **argv, grid_args *a) {
    memset(a, 0, sizeof *a);
    rr_replay_opts *ro = &a->o;
    rr_cli_grid_defaults(ro);
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bo = rr_cli_budget_option(
            argc, argv, &i, RR_CLI_BUDGET_FRAMES | RR_CLI_BUDGET_PIXELS | RR_CLI_BUDGET_MEMORY,
            &ro->budget);
        if (bo >= 0) {
            if (bo)
                return bo;
            continue;
        }
#define NEED()                                                                                     \
    do {                                                                                           \
        if (!v)                                                                                    \
            return rr_cli_bad_value("grid", o, NULL, "a value");                                   \
        i++;                                                                                       \
    } while (0)
        int g;
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(o, "--cols")) {
            NEED();
            if (rr_parse_int(v, 1, MAX_RUNS, &a->cols) != RR_OK)
                return rr_cli_bad_value("grid", o, v, "an integer 1..16");
        } else if (!strcmp(o, "-o")) {
            NEED();
            a->outdir = v;
        } else if (!strcmp(o, "--labels")) {
            NEED();
            snprintf(a->labels_buf, sizeof a->labels_buf, "%s", v);
            a->n_labels = 0;
            char *s = a->labels_buf;
            for (;;) {
                if (a->n_labels >= MAX_RUNS)
                    return rr_cli_bad_value("grid", o, v, "at most 16 labels");
                a->labels[a->n_labels++] = s;
                char *c = strchr(s, ',');
                if (!c)
                    break;
                *c = '\0';
                s = c + 1;
            }
        } else if ((g = rr_cli_grid_option("grid", argc, argv, &i, ro)) != 0) {
            if (g != 1)
                return g;
        } else if (!strcmp(o, "--quiet")) {
            a->quiet = 1;
        } else if (o[0] == '-' && o[1]) {
            fprintf(stderr, "rollreplay: grid: unknown option '%s'\n", o);
            usage(stderr);
            return 2;
        } else {
            if (a->n >= MAX_RUNS)
                return rr_cli_bad_value("grid", "RUN_DIR", o, "at most 16 runs");
            a->runs[a->n++] = o;
        }
#undef NEED
    }
    if (a->n < 1) {
        usage(stderr);
        return 2;
    }
    if (a->n_labels && a->n_labels != a->n)
        return rr_cli_bad_value("grid", "--labels", a->labels_buf, "one label per run");
    if (!ro->png && !ro->video)
        return rr_cli_bad_value("grid", "--no-frames", "",
                                "--video FILE as well (else nothing is written)");
    if (!a->cols)
        a->cols = a->n <= 3 ? a->n : (int)ceil(sqrt((double)a->n));
    return -1;
}

static void on_progress(const rr_replay_progress *p, void *user) {
    rr_cli_progress *prog = user;
    if (p->stage == RR_REPLAY_START) {
        fprintf(stderr, "rollreplay: grid: %ld frames of %dx%d at %g fps into %s\n", p->total,
                p->width, p->height, p->fps, p->frame_dir[0] ? p->frame_dir : "(no PNGs)");
        rr_cli_progress_start(prog, "grid", "frames", (double)p->total);
    } else if (p->stage == RR_REPLAY_FRAME)
        rr_cli_progress_update(prog, (double)p->done);
    else
        rr_cli_progress_finish(prog, (double)p->done);
}

static void on_notice(const char *msg, void *user) {
    (void)user;
    fprintf(stderr, "rollreplay: %s\n", msg);
}

int cmd_grid(int argc, char **argv) {
    grid_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0)
        return rc;
    rr_cli_progress prog;
    memset(&prog, 0, sizeof prog);
    if (!a.quiet) {
        a.o.progress = on_progress;
        a.o.progress_user = &prog;
        a.o.notice = on_notice;
    }
    rr_cli_catch_signals();
    a.o.stop = &rr_cli_stop;
    rr_replay_grid_result res;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_replay_grid(a.runs, a.n_labels ? a.labels : NULL, a.n, a.cols,
                            a.outdir ? a.outdir : "out/grid", &a.o, &res, &d);
    rr_replay_release_fonts(); /* every cairo object is gone: LeakSanitizer-clean exit */
    if (st == RR_EINTERRUPTED) {
        if (!a.quiet)
            rr_cli_progress_finish(&prog, (double)res.done);
        char hint[4096];
        rr_cli_resume_hint("grid", argc, argv, hint, sizeof hint);
        fprintf(stderr, "rollreplay: interrupted after %ld/%ld frames; resume with: %s\n", res.done,
                res.count, hint);
        return rr_cli_stop_status();
    }
    if (st) {
        rr_cli_error(res.what, st, &d);
        return 2;
    }
    if (!a.quiet && (res.reused || res.redrawn))
        printf("resume: %ld frames kept (size and SHA-256 as recorded), %ld damaged or "
               "unrecorded drawn again\n",
               res.reused, res.redrawn);
    if (!a.quiet)
        printf("%ld grid frames of %dx%d in %s (%.1f frames/s)%s%s\n", res.count, res.width,
               res.height, res.frame_dir, res.wall_s > 0 ? (double)res.count / res.wall_s : 0.0,
               a.o.video ? ", video " : "", a.o.video ? a.o.video : "");
    return 0;
}
#elif defined(RR_HAVE_VIDEO)
#include <stdio.h>

#include "cli.h"

int cmd_grid(int argc, char **argv) {
    (void)argc;
    (void)argv;
    fprintf(stderr, "rollreplay: grid: this build has no renderer (OSMesa and assimp)\n");
    return 2;
}
#else
typedef int rr_cmd_grid_unused; /* ISO C: a translation unit is not empty */
#endif
