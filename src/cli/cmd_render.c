/* cmd_render.c - "rollreplay render TRAJECTORY.csv" and "rollreplay run SCENE" (simulate, then
 * render): argument parsing only. The replay itself (frames, frames.csv, frames.json, key frames,
 * video, ghost) is rr_replay_render (rr_replay.h, docs/video.md). */
#ifdef RR_HAVE_REPLAY
#include <float.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_scene.h"

#define MAX_SETS 64

/* options shared by render and run; given marks what the command line set (it wins over the
 * scene's render section, which wins over the defaults of rr_replay_opts_default) */
typedef struct render_args {
    const char *traj_path, *scene_path, *vehicle_path, *outdir;
    const char *sets[MAX_SETS];
    int n_sets;
    rr_replay_opts o;
    unsigned given;
    int quiet;
    /* another tool's trajectory (render only): --map entries or files and reader options (key,
     * value pairs for rr_import_map_option), applied after the scene's import: section */
    const char *maps[MAX_SETS];
    int n_maps;
    const char *import_opts[16];
    int n_import_opts;
    int argc; /* the command line, for the resume hint */
    char **argv;
    int is_run;
    int slurm, submit;                  /* --slurm N, --submit */
    const char *partition, *time_limit; /* --partition P, --time-limit T (with --slurm) */
} render_args;

static void usage_options(FILE *f) {
    fprintf(f,
            "  -o DIR              output directory\n"
            "  --size WxH          frame size (default 1280x720)\n"
            "  --fps F             frames per second of video (default 30)\n"
            "  --time a:b          trajectory time span to render, s (default: all)\n"
            "  --slowmo F          slow motion: each trajectory second takes F video seconds\n"
            "  --camera C          main view: chase (default), side, top, trackside, orbit\n"
            "  --inset C|none      inset view (default auto: chase under --camera side, else\n"
            "                      side; none below 800 px wide)\n"
            "  --png-level N       PNG level 0..9 (default 1: fastest; 2..9 zlib's, smaller)\n"
            "  --msaa 0|2|4        multisampling (default 4)\n"
            "  --no-shadows        no sun shadow map\n"
            "  --lod PX            level of detail: each mesh drawn at its coarsest level\n"
            "                      within PX pixels of the full mesh (default 0.5; 0: every\n"
            "                      triangle as loaded)\n"
            "  --angles deg|rad    HUD and key-frame angle units (default: the scene's\n"
            "                      render.angles, as recorded in the trajectory)\n"
            "  --backend B         GL context: osmesa (default) or egl (a GPU's EGL device\n"
            "                      when there is one, else surfaceless llvmpipe: same frames)\n"
            "  --body-mesh FILE    body mesh (any format assimp reads; glTF axes: Y up, +Z\n"
            "                      forward, +X left), scaled to the vehicle (docs/rendering.md)\n"
            "  --wheel-mesh FILE   wheel mesh, used four times\n"
            "  --mesh-axes A       axes of the mesh files: gltf, iso (X fwd, Z up), sae (X fwd,\n"
            "                      Z down) or up=+z,forward=+x (default: guessed, and said)\n"
            "  --mesh-placement P  fit (scaled to the vehicle, default) or own (as modelled)\n"
            "  --mesh-units U      m (default), mm, cm or in, with --mesh-placement own\n"
            "  --mesh-budget N     simplify the body to at most N triangles (default 12000;\n"
            "                      0: never)\n"
            "  --body-color C      paint of body parts without a colour: R,G,B or #rrggbb\n"
            "  --no-wheels         draw no wheels (a body mesh with its own)\n"
            "  --video FILE        also encode FILE (.mp4, .webm, .gif) with ffmpeg\n"
            "  --no-frames         with --video: no PNG frames\n"
            "  --crf N             video quality (default 20; lower is better)\n"
            "  --codec NAME        ffmpeg encoder (default libx264 / libvpx-vp9 / gif)\n"
            "  --preset NAME       x264 preset (default veryfast)\n"
            "  --ghost RUN         draw another run's vehicle (trajectory.csv or its run\n"
            "                      directory) as a ghost\n"
            "  --main-label S      legend for this run (default: its model / scene)\n"
            "  --ghost-label S     legend for the ghost (default: its model / scene)\n"
            "  --no-keyframes      no DIR/keyframes.png contact sheet\n"
            "  --force             overwrite existing frames\n"
            "  --resume            finish an interrupted render: keep the frames whose size and\n"
            "                      SHA-256 match the journal, draw the rest (same settings only)\n"
            "  --frames A:B        draw only frames A..B (indices, both included) into DIR\n"
            "  --shard I/N         draw shard I of N (0 <= I < N) of the frames into DIR; when\n"
            "                      every part is done: rollreplay frames DIR --check\n"
            "  --slurm N           write a Slurm job array of N shards and a dependent assemble\n"
            "                      job (frames --check, the video) into DIR/slurm/\n"
            "  --submit            with --slurm: submit them (sbatch)\n"
            "  --partition P       with --slurm: the Slurm partition of both jobs\n"
            "  --time-limit T      with --slurm: each job's Slurm time limit (e.g. 00:30:00)\n"
            "  --quiet             no progress lines\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_FRAMES | RR_CLI_BUDGET_PIXELS | RR_CLI_BUDGET_ROWS |
                               RR_CLI_BUDGET_SAMPLES | RR_CLI_BUDGET_MEMORY |
                               RR_CLI_BUDGET_MESH_MEMORY | RR_CLI_BUDGET_MESH_CPU);
    fprintf(f, "Ctrl-C (SIGINT) or SIGTERM finishes the frame being written, stops ffmpeg,\n"
               "removes temporary files and exits 130 / 143; --resume continues from there.\n");
}

static void usage_render(FILE *f) {
    fprintf(f, "usage: rollreplay render TRAJECTORY.csv [--scene SCENE] [-o DIR] [options]\n\n"
               "Replays a trajectory into DIR/frames/frame_000000.png... and DIR/frames.json\n"
               "(default DIR: the trajectory's directory). Frames are the trajectory\n"
               "interpolated at each frame's time. A trajectory with only some columns renders:\n"
               "what can be derived is, the rest is shown as unavailable.\n"
               "  --scene SCENE       take render settings, the scene name, the vehicle and its\n"
               "                      speed and the import: section from a scene file\n"
               "  --vehicle FILE      take the vehicle (geometry, mass, tyre radius) from a\n"
               "                      vehicle file (scenes/vehicles/); it wins over --scene's\n"
               "                      vehicle; the speed stays the scene's or the file's\n"
               "  --map SRC=CH[:UNIT][:neg]  map a source column to a channel (repeatable), or\n"
               "  --map FILE.yaml     an import map (scenes/import/); see docs/import.md\n"
               "  --delimiter C       ',', ';' or tab (default: sniffed from the header)\n"
               "  --units-row yes|no  a row of units under the header (default: sniffed)\n"
               "  --decimal C         decimal point '.' (default) or ','\n"
               "  --comment C         comment-line character (default '#')\n"
               "  --sae               the source uses SAE J670 axes (x fwd, y right, z down)\n");
    usage_options(f);
}

static void usage_run(FILE *f) {
    fprintf(f, "usage: rollreplay run SCENE [-o DIR] [--set key=value ...] [render options]\n\n"
               "Simulates the scene (DIR/trajectory.csv, DIR/summary.json), then renders it\n"
               "(DIR/frames/, DIR/frames.json). Default DIR: out/<scene name>/.\n"
               "  --set key=value     override a scene key (repeatable)\n");
    usage_options(f);
}

/* parses argv[1..]; the first positional argument is the trajectory (render) or scene (run).
 * Returns -1 to go on, else an exit status. */
static int parse_args(int argc, char **argv, int is_run, render_args *a) {
    memset(a, 0, sizeof *a);
    rr_replay_opts *ro = &a->o;
    rr_replay_opts_default(ro);
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bo = rr_cli_budget_option(argc, argv, &i,
                                      RR_CLI_BUDGET_FRAMES | RR_CLI_BUDGET_PIXELS |
                                          RR_CLI_BUDGET_MEMORY | RR_CLI_BUDGET_MESH_MEMORY |
                                          RR_CLI_BUDGET_MESH_CPU |
                                          (is_run ? RR_CLI_BUDGET_SAMPLES : RR_CLI_BUDGET_ROWS),
                                      &ro->budget);
        if (bo >= 0) {
            if (bo)
                return bo;
            continue;
        }
#define NEED_VALUE()                                                                               \
    do {                                                                                           \
        if (!v)                                                                                    \
            return rr_cli_bad_value(NULL, o, NULL, "a value");                                     \
        i++;                                                                                       \
    } while (0)
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            (is_run ? usage_run : usage_render)(stdout);
            return 0;
        } else if (!strcmp(o, "-o")) {
            NEED_VALUE();
            a->outdir = v;
        } else if (!strcmp(o, "--scene") && !is_run) {
            NEED_VALUE();
            a->scene_path = v;
        } else if (!strcmp(o, "--vehicle") && !is_run) {
            NEED_VALUE();
            a->vehicle_path = v;
        } else if (!strcmp(o, "--map") && !is_run) {
            NEED_VALUE();
            if (a->n_maps >= MAX_SETS)
                return rr_cli_bad_value(NULL, o, v, "at most 64 --map options");
            a->maps[a->n_maps++] = v;
        } else if (!is_run &&
                   (!strcmp(o, "--delimiter") || !strcmp(o, "--units-row") ||
                    !strcmp(o, "--decimal") || !strcmp(o, "--comment") || !strcmp(o, "--sae"))) {
            static const char *const keys[][2] = {{"--delimiter", "delimiter"},
                                                  {"--units-row", "units_row"},
                                                  {"--decimal", "decimal"},
                                                  {"--comment", "comment"},
                                                  {"--sae", "axes"}};
            if (strcmp(o, "--sae") != 0)
                NEED_VALUE();
            if (a->n_import_opts >= 16)
                return rr_cli_bad_value(NULL, o, v, "at most 8 reader options");
            int k = 0;
            while (strcmp(keys[k][0], o) != 0)
                k++;
            a->import_opts[a->n_import_opts++] = keys[k][1];
            a->import_opts[a->n_import_opts++] = strcmp(o, "--sae") ? v : "sae";
        } else if (!strcmp(o, "--set") && is_run) {
            NEED_VALUE();
            if (a->n_sets >= MAX_SETS)
                return rr_cli_bad_value(NULL, o, v, "at most 64 overrides");
            a->sets[a->n_sets++] = v;
        } else if (!strcmp(o, "--size")) {
            NEED_VALUE();
            if (rr_parse_size(v, 16, 8192, &ro->width, &ro->height) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "WxH with 16 <= W, H <= 8192");
            a->given |= RR_REPLAY_GIVEN_SIZE;
        } else if (!strcmp(o, "--fps")) {
            NEED_VALUE();
            if (rr_parse_double(v, -DBL_MAX, DBL_MAX, &ro->fps) != RR_OK || !(ro->fps > 0) ||
                ro->fps > 1000)
                return rr_cli_bad_value(NULL, o, v, "a frame rate in (0, 1000]");
            a->given |= RR_REPLAY_GIVEN_FPS;
        } else if (!strcmp(o, "--time")) {
            NEED_VALUE();
            if (rr_cli_time_range(v, &ro->t_start, &ro->t_end) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "a:b in seconds with a <= b");
            ro->time_set = 1;
        } else if (!strcmp(o, "--slowmo")) {
            NEED_VALUE();
            if (rr_parse_double(v, -DBL_MAX, DBL_MAX, &ro->slowmo) != RR_OK || !(ro->slowmo > 0) ||
                ro->slowmo > 1000)
                return rr_cli_bad_value(NULL, o, v, "a factor in (0, 1000]");
            a->given |= RR_REPLAY_GIVEN_SLOWMO;
        } else if (!strcmp(o, "--camera")) {
            NEED_VALUE();
            if (rr_camera_parse(v, &ro->camera))
                return rr_cli_bad_value(NULL, o, v, "chase, side, top, trackside or orbit");
            a->given |= RR_REPLAY_GIVEN_CAMERA;
        } else if (!strcmp(o, "--inset")) {
            NEED_VALUE();
            if (!strcmp(v, "none")) {
                ro->inset = 0;
            } else if (!strcmp(v, "auto")) {
                ro->inset = 1;
                ro->inset_camera = RR_REPLAY_INSET_AUTO;
            } else if (rr_camera_parse(v, &ro->inset_camera)) {
                return rr_cli_bad_value(NULL, o, v,
                                        "auto, chase, side, top, trackside, orbit or none");
            } else {
                ro->inset = 1;
            }
            a->given |= RR_REPLAY_GIVEN_INSET;
        } else if (!strcmp(o, "--png-level")) {
            NEED_VALUE();
            if (rr_parse_int(v, 0, 9, &ro->png_level) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "an integer 0..9");
            a->given |= RR_REPLAY_GIVEN_PNG_LEVEL;
        } else if (!strcmp(o, "--msaa")) {
            NEED_VALUE();
            if (rr_parse_int(v, 0, 4, &ro->msaa) != RR_OK || ro->msaa == 1 || ro->msaa == 3)
                return rr_cli_bad_value(NULL, o, v, "0, 2 or 4");
            a->given |= RR_REPLAY_GIVEN_MSAA;
        } else if (!strcmp(o, "--lod")) {
            NEED_VALUE();
            if (rr_parse_double(v, 0.0, 100.0, &ro->lod_px) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "pixels 0..100 (0: the meshes as loaded)");
        } else if (!strcmp(o, "--angles")) {
            NEED_VALUE();
            if (!strcmp(v, "deg"))
                ro->angles = 1;
            else if (!strcmp(v, "rad"))
                ro->angles = 0;
            else
                return rr_cli_bad_value(NULL, o, v, "deg or rad");
            a->given |= RR_REPLAY_GIVEN_ANGLES;
        } else if (!strcmp(o, "--no-shadows")) {
            ro->shadows = 0;
            a->given |= RR_REPLAY_GIVEN_SHADOWS;
        } else if (!strcmp(o, "--backend")) {
            NEED_VALUE();
            rr_render_backend b;
            if (rr_render_backend_parse(v, &b))
                return rr_cli_bad_value(NULL, o, v, "osmesa or egl");
            ro->backend = (int)b;
        } else if (!strcmp(o, "--body-mesh")) {
            NEED_VALUE();
            ro->body_mesh = v;
            a->given |= RR_REPLAY_GIVEN_BODY_MESH;
        } else if (!strcmp(o, "--mesh-axes")) {
            NEED_VALUE();
            int code[3];
            if (rr_mesh_axes_parse(v, code))
                return rr_cli_bad_value(NULL, o, v, "gltf, iso, sae or up=+z,forward=+x");
            ro->mesh_axes = v;
            a->given |= RR_REPLAY_GIVEN_MESH_AXES;
        } else if (!strcmp(o, "--mesh-placement")) {
            NEED_VALUE();
            if (strcmp(v, "fit") && strcmp(v, "own"))
                return rr_cli_bad_value(NULL, o, v, "fit or own");
            ro->mesh_placement = !strcmp(v, "own");
            a->given |= RR_REPLAY_GIVEN_MESH_PLACEMENT;
        } else if (!strcmp(o, "--mesh-units")) {
            NEED_VALUE();
            if (strcmp(v, "m") && strcmp(v, "mm") && strcmp(v, "cm") && strcmp(v, "in"))
                return rr_cli_bad_value(NULL, o, v, "m, mm, cm or in");
            ro->mesh_units = v;
            a->given |= RR_REPLAY_GIVEN_MESH_UNITS;
        } else if (!strcmp(o, "--mesh-budget")) {
            NEED_VALUE();
            if (rr_parse_int(v, 0, 100000000, &ro->mesh_max_triangles) != RR_OK ||
                (ro->mesh_max_triangles > 0 && ro->mesh_max_triangles < 100))
                return rr_cli_bad_value(NULL, o, v, "0 or a triangle count >= 100");
            a->given |= RR_REPLAY_GIVEN_MESH_BUDGET;
        } else if (!strcmp(o, "--body-color")) {
            NEED_VALUE();
            float rgb[3];
            if (rr_mesh_color_parse(v, rgb))
                return rr_cli_bad_value(NULL, o, v, "R,G,B in 0..1 or #rrggbb");
            ro->body_color = v;
            a->given |= RR_REPLAY_GIVEN_BODY_COLOR;
        } else if (!strcmp(o, "--no-wheels")) {
            ro->wheels = 0;
            a->given |= RR_REPLAY_GIVEN_WHEELS;
        } else if (!strcmp(o, "--wheel-mesh")) {
            NEED_VALUE();
            ro->wheel_mesh = v;
            a->given |= RR_REPLAY_GIVEN_WHEEL_MESH;
        } else if (!strcmp(o, "--video")) {
            NEED_VALUE();
            rr_video_format vf;
            if (rr_video_format_from_path(v, &vf))
                return rr_cli_bad_value(NULL, o, v, "a file name ending in .mp4, .webm or .gif");
            ro->video = v; /* its directory: video_dir_check, once the output directory is known */
        } else if (!strcmp(o, "--no-frames")) {
            ro->png = 0;
        } else if (!strcmp(o, "--no-keyframes")) {
            ro->keyframes = 0;
        } else if (!strcmp(o, "--crf")) {
            NEED_VALUE();
            if (rr_parse_int(v, 0, 63, &ro->video_opts.crf) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "an integer 0..63");
        } else if (!strcmp(o, "--codec")) {
            NEED_VALUE();
            ro->video_opts.codec = v;
        } else if (!strcmp(o, "--preset")) {
            NEED_VALUE();
            ro->video_opts.preset = v;
        } else if (!strcmp(o, "--ghost")) {
            NEED_VALUE();
            ro->ghost_path = v;
        } else if (!strcmp(o, "--main-label")) {
            NEED_VALUE();
            ro->main_label = v;
        } else if (!strcmp(o, "--ghost-label")) {
            NEED_VALUE();
            ro->ghost_label = v;
        } else if (!strcmp(o, "--force")) {
            ro->force = 1;
        } else if (!strcmp(o, "--resume")) {
            ro->resume = 1;
        } else if (!strcmp(o, "--slurm")) {
            NEED_VALUE();
            if (rr_parse_int(v, 1, 10000, &a->slurm) != RR_OK)
                return rr_cli_bad_value(NULL, o, v, "a number of shards 1..10000");
        } else if (!strcmp(o, "--submit")) {
            a->submit = 1;
        } else if (!strcmp(o, "--partition")) {
            NEED_VALUE();
            a->partition = v;
        } else if (!strcmp(o, "--time-limit")) {
            NEED_VALUE();
            a->time_limit = v;
        } else if (!strcmp(o, "--frames")) {
            NEED_VALUE();
            long ab[2];
            if (rr_parse_longs(v, ':', 2, 0, LONG_MAX, ab) != RR_OK || ab[1] < ab[0])
                return rr_cli_bad_value(NULL, o, v, "A:B, frame indices with 0 <= A <= B");
            ro->frame_first = ab[0];
            ro->frame_last = ab[1];
        } else if (!strcmp(o, "--shard")) {
            NEED_VALUE();
            long in[2];
            if (rr_parse_longs(v, '/', 2, 0, 10000, in) != RR_OK || in[1] < 1 || in[0] >= in[1])
                return rr_cli_bad_value(NULL, o, v, "I/N with 0 <= I < N <= 10000");
            ro->shard_index = (int)in[0];
            ro->shard_count = (int)in[1];
        } else if (!strcmp(o, "--quiet")) {
            a->quiet = 1;
        } else if (o[0] == '-' && o[1]) {
            fprintf(stderr, "rollreplay: %s: unknown option '%s'\n", is_run ? "run" : "render", o);
            (is_run ? usage_run : usage_render)(stderr);
            return 2;
        } else if (!a->traj_path) {
            a->traj_path = o; /* the scene for run */
        } else {
            fprintf(stderr, "rollreplay: unexpected argument '%s'\n", o);
            return 2;
        }
#undef NEED_VALUE
    }
    if (!a->traj_path) {
        (is_run ? usage_run : usage_render)(stderr);
        return 2;
    }
    if (ro->shard_count && ro->frame_first >= 0)
        return rr_cli_bad_value(NULL, "--shard", "", "either --shard or --frames, not both");
    if (ro->resume && ro->force)
        return rr_cli_bad_value(NULL, "--resume", "",
                                "no --force with it (one keeps frames, "
                                "the other redraws them)");
    if (a->submit && !a->slurm)
        return rr_cli_bad_value(NULL, "--submit", "", "--slurm N as well");
    if ((a->partition || a->time_limit) && !a->slurm)
        return rr_cli_bad_value(NULL, a->partition ? "--partition" : "--time-limit", "",
                                "--slurm N as well");
    if (a->slurm && (ro->shard_count || ro->frame_first >= 0))
        return rr_cli_bad_value(NULL, "--slurm", "", "no --shard or --frames with it");
    ro->mesh_import_mib = (int)ro->budget.mesh_mib; /* the limits table's range: fits an int */
    ro->mesh_import_cpu_s = (int)ro->budget.mesh_cpu_s;
    a->argc = argc;
    a->argv = argv;
    a->is_run = is_run;
    if (!ro->png && !ro->video)
        return rr_cli_bad_value(NULL, "--no-frames", "", "--video FILE as well");
    return -1;
}

/* ---------------------------------------------------------------- console */
static void on_notice(const char *msg, void *user) {
    (void)user;
    fprintf(stderr, "rollreplay: %s\n", msg);
}

static void on_progress(const rr_replay_progress *p, void *user) {
    rr_cli_progress *prog = user;
    if (p->stage == RR_REPLAY_START) {
        fprintf(stderr, "rollreplay: rendering %ld frame%s of %dx%d at %g fps into %s (%s, %s)\n",
                p->total, p->total == 1 ? "" : "s", p->width, p->height, p->fps, p->frame_dir,
                p->gl_renderer, p->gl_version);
        rr_cli_progress_start(prog, "render", "frames", (double)p->total);
    } else if (p->stage == RR_REPLAY_FRAME) {
        rr_cli_progress_update(prog, (double)p->done);
    } else {
        rr_cli_progress_finish(prog, (double)p->done);
    }
}

/* --slurm N: the shard command is this command line without --slurm/--submit/--video (and its
 * options)/--resume/--force; the array adds --shard and --resume, the assemble job the video */
static int write_slurm(const render_args *a, const char *outdir) {
    static char self[4096];
    ssize_t k = readlink("/proc/self/exe", self, sizeof self - 1);
    if (k <= 0)
        snprintf(self, sizeof self, "rollreplay");
    else
        self[k] = '\0';
    const char **av = calloc((size_t)a->argc + 4, sizeof *av);
    const char **va = calloc((size_t)a->argc + 1, sizeof *va);
    if (!av || !va) {
        free(av);
        free(va);
        return 2;
    }
    int n = 0, nv = 0;
    av[n++] = self;
    av[n++] = a->is_run ? "run" : "render";
    for (int i = 1; i < a->argc; i++) {
        const char *w = a->argv[i];
        if (!strcmp(w, "--slurm") || !strcmp(w, "--video") || !strcmp(w, "--partition") ||
            !strcmp(w, "--time-limit")) {
            i++;
            continue;
        }
        if (!strcmp(w, "--crf") || !strcmp(w, "--codec") || !strcmp(w, "--preset")) {
            va[nv++] = w;
            if (i + 1 < a->argc)
                va[nv++] = a->argv[++i];
            continue;
        }
        if (!strcmp(w, "--submit") || !strcmp(w, "--resume") || !strcmp(w, "--force") ||
            !strcmp(w, "--quiet"))
            continue;
        av[n++] = w;
    }
    if (!a->outdir) { /* the shards must agree on DIR */
        av[n++] = "-o";
        av[n++] = outdir;
    }
    rr_replay_slurm sl = {outdir,       a->slurm,      av,        n, a->o.video, va, nv,
                          a->partition, a->time_limit, a->o.force};
    rr_replay_slurm_result res;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_replay_slurm_write(&sl, &res, &d);
    if (!st && a->submit)
        st = rr_replay_slurm_submit(&res, &d);
    free(av);
    free(va);
    if (st) {
        rr_cli_error("--slurm", st, &d);
        return 2;
    }
    printf("slurm: %d shards in %s, assemble in %s\n", a->slurm, res.array_script,
           res.assemble_script);
    if (a->submit)
        printf("slurm: submitted array job %s, assemble job %s (after the array succeeds)\n",
               res.array_job, res.assemble_job);
    else
        printf("slurm: submit with: jid=$(sbatch --parsable %s) && sbatch "
               "--dependency=afterok:$jid %s\n",
               res.array_script, res.assemble_script);
    return 0;
}

/* p without trailing slashes and a leading "./", for comparing two spellings of a directory */
static const char *path_plain(char *p) {
    size_t n = strlen(p);
    while (n > 1 && p[n - 1] == '/')
        p[--n] = '\0';
    return strncmp(p, "./", 2) ? p : p + 2;
}

/* --video's directory must exist, or be the output directory (which the command creates, so
 * `run SCENE --video out/NAME/NAME.mp4` works from a clean clone): checked before simulating or
 * drawing. Returns -1 to go on, else the exit status. */
static int video_dir_check(const render_args *a, const char *outdir) {
    if (!a->o.video)
        return -1;
    char dir[1024], out[1024];
    rr_path_dirname(a->o.video, dir, sizeof dir);
    snprintf(out, sizeof out, "%s", outdir);
    struct stat sb;
    if (!strcmp(path_plain(dir), path_plain(out)) || (stat(dir, &sb) == 0 && S_ISDIR(sb.st_mode)))
        return -1;
    char exp[2400];
    snprintf(exp, sizeof exp,
             "a file in an existing directory or in the output directory %.1000s (%.1000s is "
             "neither)",
             outdir, dir);
    return rr_cli_bad_value(NULL, "--video", a->o.video, exp);
}

/* replays tr into outdir and prints what was written and where the time went */
static int render_traj(rr_traj *tr, const char *traj_label, const char *traj_sha,
                       const char *scene_name, const char *scene_sha, const char *scene_inputs,
                       render_args *a, const char *outdir, const rr_replay_import *imp) {
    if (a->slurm)
        return write_slurm(a, outdir);
    rr_cli_progress prog;
    memset(&prog, 0, sizeof prog);
    if (!a->quiet) {
        a->o.notice = on_notice;
        a->o.progress = on_progress;
        a->o.progress_user = &prog;
    }
    a->o.stop = &rr_cli_stop;
    rr_replay_source src = {traj_label, traj_sha, scene_name, outdir,      imp,
                            scene_sha,  a->sets,  a->n_sets,  scene_inputs};
    rr_replay_result res;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_replay_render(tr, &src, &a->o, &res, &d);
    rr_replay_release_fonts(); /* every cairo object is gone: LeakSanitizer-clean exit */
    if (st == RR_EINTERRUPTED) {
        if (!a->quiet)
            rr_cli_progress_finish(&prog, (double)res.done);
        char hint[4096];
        rr_cli_resume_hint(a->is_run ? "run" : "render", a->argc, a->argv, hint, sizeof hint);
        fprintf(stderr, "rollreplay: interrupted after %ld/%ld frames; resume with: %s\n", res.done,
                res.last - res.first + 1, hint);
        return rr_cli_stop_status();
    }
    if (st) {
        rr_cli_error(res.what, st, &d);
        return 2;
    }
    if (!a->quiet) {
        double wall = res.seq.wall_s;
        long drawn = res.last - res.first + 1 - res.reused;
        if (res.reused || res.redrawn)
            printf("resume: %ld frames kept (size and SHA-256 as recorded), %ld damaged or "
                   "unrecorded drawn again, %ld drawn in all\n",
                   res.reused, res.redrawn, drawn);
        if (res.partial)
            printf("frames %ld..%ld of %ld in %s (%.1f frames/s); when every part is done: "
                   "rollreplay frames %s --check\n",
                   res.first, res.last, res.count, res.frame_dir,
                   wall > 0 ? (double)drawn / wall : 0.0, outdir);
        else
            printf("%ld frames in %s (%.1f frames/s; encode busy %.0f%% of the time), %s\n",
                   res.count, a->o.png ? res.frame_dir : "(no PNGs)",
                   wall > 0 ? (double)drawn / wall : 0.0,
                   wall > 0 ? 100.0 * res.seq.writer_busy_ms / (1e3 * wall) : 0.0, res.json_path);
        if (a->o.video)
            printf("video %s\n", a->o.video);
        if (res.keyframes[0])
            printf("%d key frames in %s\n", res.n_keys, res.keyframes);
        /* where the time went: drawing on this thread; PNG and the ffmpeg pipe on the writer's
         * thread, overlapped with drawing; ffmpeg's own CPU time in its process */
        printf("timing: %.2f s wall for %ld frames: draw %.2f s; writer thread: PNG %.2f s, "
               "ffmpeg pipe %.2f s; ffmpeg finish %.2f s, ffmpeg CPU %.2f s; key frames %.2f s\n",
               wall, drawn, 1e-3 * res.draw_ms, 1e-3 * res.seq.png_ms, 1e-3 * res.seq.video_ms,
               1e-3 * res.seq.video_finish_ms, res.children_cpu_s, 1e-3 * res.keys_ms);
    }
    return 0;
}

/* the import map: the scene's import: section, then --map entries and files, then the reader
 * options. Returns -1 to go on, else an exit status. */
static int build_map(const render_args *a, rr_import_map *map) {
    rr_diag d;
    rr_diag_clear(&d);
    for (int i = 0; i < a->n_maps; i++) {
        int entry = strchr(a->maps[i], '=') != NULL;
        int st = entry ? rr_import_map_add(map, a->maps[i], "--map", 0, &d)
                       : rr_import_map_load(a->maps[i], map, &d);
        if (st) {
            rr_cli_error("--map", st, &d);
            return 2;
        }
        if (!entry || !map->origin[0])
            snprintf(map->origin, sizeof map->origin, "%s", entry ? "--map" : a->maps[i]);
    }
    for (int i = 0; i + 1 < a->n_import_opts; i += 2) {
        int st = rr_import_map_option(map, a->import_opts[i], a->import_opts[i + 1], "command line",
                                      0, &d);
        if (st) {
            rr_cli_error("reader option", st, &d);
            return 2;
        }
    }
    return -1;
}

/* what the reader took from another tool's file, for the user */
static void say_import(const char *path, const rr_replay_import *imp, int quiet) {
    const rr_import_report *rep = &imp->rep;
    if (quiet)
        return;
    if (imp->map->ncols || rep->units_row || imp->map->sae)
        fprintf(stderr, "rollreplay: %s: columns: %s%s\n", path, rep->columns,
                imp->map->sae ? " (SAE J670 axes turned into ISO 8855)" : "");
    if (rep->ignored[0])
        fprintf(stderr,
                "rollreplay: %s: warning: columns neither known nor mapped, ignored: %s (map one "
                "with --map NAME=channel:unit)\n",
                path, rep->ignored);
    if (rep->unmatched[0])
        fprintf(stderr, "rollreplay: %s: map entries with no column in the file: %s\n", path,
                rep->unmatched);
    fprintf(stderr, "rollreplay: %s: vehicle from %s; speed from %s\n", path, imp->vehicle_source,
            imp->speed_source);
}

int cmd_render(int argc, char **argv) {
    render_args a;
    int rc = parse_args(argc, argv, 0, &a);
    if (rc >= 0)
        return rc;
    rr_diag d;
    rr_diag_clear(&d);
    rr_cli_catch_signals();
    rr_scene *sc = NULL;
    const char *scene_name = "";
    char scene_sha[65] = "", scene_inputs[65] = "";
    rr_import_map *map = calloc(1, sizeof *map);
    rr_replay_import *imp = calloc(1, sizeof *imp);
    rc = 2;
    if (!map || !imp)
        goto done;
    rr_import_map_init(map);
    if (a.scene_path) {
        sc = calloc(1, sizeof *sc);
        if (!sc)
            goto done;
        int st = rr_scene_load(a.scene_path, NULL, 0, sc, &d);
        if (!st)
            st = rr_replay_opts_apply_scene(&a.o, sc, a.given, &d);
        if (!st)
            st = rr_file_sha256(a.scene_path, scene_sha, &d);
        if (!st)
            st = rr_scene_input_hash(sc, NULL, scene_inputs, &d);
        if (st) {
            rr_cli_error("cannot load the scene", st, &d);
            goto done;
        }
        scene_name = sc->name;
        *map = sc->import;
    }
    if ((rc = build_map(&a, map)) >= 0)
        goto done;
    map->max_rows = a.o.budget.max_rows;
    rc = 2;
    rr_traj tr;
    char sha[65];
    rr_scene *veh = NULL;
    if (a.vehicle_path) {
        veh = calloc(1, sizeof *veh);
        int vst = veh ? rr_replay_vehicle_load(a.vehicle_path, sc, veh, &d) : RR_ENOMEM;
        if (vst) {
            rr_cli_error("cannot load the vehicle file", vst, &d);
            free(veh);
            goto done;
        }
    }
    int st = rr_replay_import_read(a.traj_path, map, sc, veh, &tr, imp, &d);
    if (veh) {
        rr_scene_free(veh);
        free(veh);
    }
    if (st) {
        rr_cli_error("cannot read the trajectory", st, &d);
    } else if ((st = rr_file_sha256(a.traj_path, sha, &d))) {
        rr_cli_error("cannot hash the trajectory", st, &d);
        rr_traj_free(&tr);
    } else {
        say_import(a.traj_path, imp, a.quiet);
        char outdir[1024];
        if (a.outdir)
            snprintf(outdir, sizeof outdir, "%s", a.outdir);
        else
            rr_path_dirname(a.traj_path, outdir, sizeof outdir);
        rc = video_dir_check(&a, outdir);
        if (rc < 0)
            rc = render_traj(&tr, a.traj_path, sha, scene_name, scene_sha, scene_inputs, &a, outdir,
                             imp);
        rr_traj_free(&tr);
    }
done:
    if (sc) { /* the scene (mesh paths in a.o point into it) outlives the replay */
        rr_scene_free(sc);
        free(sc);
    }
    free(map);
    free(imp);
    return rc;
}

/* The trajectory file holds each value as %.9g (rr_io.h); rounding the in-memory copy the same
 * way makes "run" draw exactly what "render" of the written file draws. */
static void round_like_csv(rr_traj *tr) {
    char buf[64];
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (!tr->present[c] || !tr->col[c])
            continue;
        for (int i = 0; i < tr->nrows; i++) {
            double x = tr->col[c][i];
            if (!isfinite(x))
                continue;
            snprintf(buf, sizeof buf, "%.9g", x);
            tr->col[c][i] = strtod(buf, NULL);
        }
    }
}

int cmd_run(int argc, char **argv) {
    render_args a;
    int rc = parse_args(argc, argv, 1, &a);
    if (rc >= 0)
        return rc;
    rr_cli_catch_signals();
    rr_diag d;
    rr_diag_clear(&d);
    rr_scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        return 2;
    char scene_sha[65], scene_inputs[65];
    int st = rr_scene_load(a.traj_path, a.sets, a.n_sets, sc, &d);
    if (!st)
        st = rr_replay_opts_apply_scene(&a.o, sc, a.given, &d);
    if (!st)
        st = rr_file_sha256(a.traj_path, scene_sha, &d);
    if (!st) /* the scene as run, with its vehicle and tyre files' bytes */
        st = rr_scene_input_hash(sc, NULL, scene_inputs, &d);
    if (st) {
        rr_cli_error("cannot load the scene", st, &d);
        rr_scene_free(sc);
        free(sc);
        return 2;
    }
    char outdir[1024];
    if (a.outdir)
        snprintf(outdir, sizeof outdir, "%s", a.outdir);
    else
        rr_cli_default_outdir(sc, outdir, sizeof outdir);
    if ((rc = video_dir_check(&a, outdir)) >= 0) {
        rr_scene_free(sc);
        free(sc);
        return rc;
    }
    char tpath[1100], sha[65];
    snprintf(tpath, sizeof tpath, "%s/trajectory.csv", outdir);
    /* resuming, or one part of a split render: the trajectory already simulated is the one the
     * frames were and are drawn from (the scene's hashes in the journal catch a changed scene,
     * --set or vehicle / tyre file) */
    int partial = a.o.resume || a.o.shard_count > 0 || a.o.frame_first >= 0;
    struct stat sb;
    rr_traj tr;
    if (partial && stat(tpath, &sb) == 0) {
        if ((st = rr_traj_read(tpath, &tr, NULL, &d))) {
            rr_cli_error("cannot read the trajectory", st, &d);
            rr_scene_free(sc);
            free(sc);
            return 2;
        }
    } else {
        rc = rr_cli_simulate_scene(sc, outdir, a.o.force || partial, &a.o.budget, &tr, a.quiet);
        if (rc != 0) {
            rr_traj_free(&tr);
            rr_scene_free(sc);
            free(sc);
            return rc;
        }
        round_like_csv(&tr);
    }
    if ((st = rr_file_sha256(tpath, sha, &d))) {
        rr_cli_error("cannot hash the trajectory", st, &d);
        rc = 2;
    } else {
        rc = render_traj(&tr, tpath, sha, sc->name, scene_sha, scene_inputs, &a, outdir, NULL);
    }
    rr_traj_free(&tr);
    rr_scene_free(sc);
    free(sc);
    return rc;
}
#else
typedef int rr_cmd_render_unused; /* ISO C: a translation unit is not empty */
#endif
