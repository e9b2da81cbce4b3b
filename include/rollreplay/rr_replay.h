/* rr_replay.h - the replay pipeline: a trajectory (and optionally a ghost run) turned into a
 * frame sequence DIR/frames/frame_%06d.png (ffmpeg image2 numbering from 0), DIR/frames.csv,
 * DIR/frames.json, DIR/keyframes.png and an optional video, with PNG encoding and the ffmpeg pipe
 * on a writer thread while the next frame draws. "render", "run", "grid", the benchmarks and the
 * sweep rendering all go through this module; the command-line files only parse arguments.
 *
 * Layers: rr_replay sits on rr_render (GL), rr_hud, rr_video (ffmpeg, frames.csv, key frames)
 * and rr_io; it never prints and never exits. Messages for the user (derived channels, missing
 * metadata) go to the notice callback, progress to the progress callback; an error comes back as
 * a status, a diagnostic and, in the result, the step that failed.
 *
 * Conventions: rr_common.h (SI units, radians, images RGBA8 top row first). Frame j shows the
 * trajectory at t = t_start + j / (fps * slowmo), held at t_end (rr_view_frame_time).
 */
#ifndef RR_REPLAY_H
#define RR_REPLAY_H

#include <signal.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_common.h"
#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_traj.h"
#include "rollreplay/rr_video.h"
#include "rollreplay/rr_view.h"

#ifdef __cplusplus
extern "C" {
#endif

struct rr_scene;
struct rr_renderer;
struct rr_hud;

/* ---------------------------------------------------------------- frame writer */
/* Writes frames on a separate thread while the next one draws (double buffered). The callback
 * encodes image index j (e.g. rr_png_write_atomic) and returns RR_OK or an error. */
typedef int (*rr_frame_write_fn)(const rr_image *img, long j, void *user);
typedef struct rr_frame_writer rr_frame_writer;

int rr_frame_writer_create(rr_frame_writer **out, int w, int h, rr_frame_write_fn fn, void *user);
/* The image to draw the next frame into (waits until the writer has released it). */
rr_image *rr_frame_writer_acquire(rr_frame_writer *fw);
/* Hands the acquired image over as frame j. Returns the first error the writer met so far. */
int rr_frame_writer_submit(rr_frame_writer *fw, long j);
/* Waits for everything submitted; returns the first error. */
int rr_frame_writer_flush(rr_frame_writer *fw);
/* Milliseconds the writer spent inside the callback so far. */
double rr_frame_writer_busy_ms(const rr_frame_writer *fw);
/* Flushes and frees. Nullable: fw. */
void rr_frame_writer_destroy(rr_frame_writer *fw);

/* ---------------------------------------------------------------- options */
/* Progress of a replay: a start event (total known, GL named), one per frame, a finish event. */
typedef enum rr_replay_stage {
    RR_REPLAY_START = 0,
    RR_REPLAY_FRAME,
    RR_REPLAY_FINISH
} rr_replay_stage;

typedef struct rr_replay_progress {
    rr_replay_stage stage;
    long done, total;        /* frames written (or skipped as already there), frames in all */
    int width, height;       /* frame size */
    double fps;              /* frames per second of video */
    const char *frame_dir;   /* DIR/frames ("" with no PNGs) */
    const char *gl_renderer; /* GL_RENDERER, GL_VERSION ("" where no renderer is involved) */
    const char *gl_version;
} rr_replay_progress;

typedef void (*rr_replay_progress_fn)(const rr_replay_progress *p, void *user);
/* A sentence for the user ("trajectory.csv: derived from other channels: ay"). */
typedef void (*rr_replay_notice_fn)(const char *msg, void *user);

/* Every setting of a replay. rr_replay_opts_default gives the one set of defaults (the scene
 * file's render section, through rr_replay_opts_apply_scene, and the command line override
 * them). Strings are borrowed: they must outlive the call that uses the options. */
typedef struct rr_replay_opts {
    int width, height;              /* frame size, pixels (default 1280 x 720) */
    double fps;                     /* frames per second of video (default 30) */
    int time_set;                   /* 1: render only [t_start, t_end] of the trajectory, s */
    double t_start, t_end;          /*    (clipped to the trajectory's span) */
    double slowmo;                  /* each trajectory second takes slowmo video seconds (1) */
    rr_camera_kind camera;          /* main view (chase) */
    int inset;                      /* 1: an inset view (default 1) ... */
    rr_camera_kind inset_camera;    /* ... from this camera (RR_REPLAY_INSET_AUTO: chosen from
                                     * the main camera, rr_replay_inset_camera_for) */
    int msaa;                       /* 0, 2 or 4 samples (4) */
    int shadows;                    /* sun shadow map (1) */
    double lod_px;                  /* level of detail: each draw of a mesh takes the coarsest
                                     * level within lod_px pixels of the full mesh
                                     * (rr_render_opts.lod_px, default RR_RENDER_LOD_PX = 0.5);
                                     * 0: the meshes as loaded */
    int backend;                    /* GL context: rr_render_backend (RR_BACKEND_OSMESA) */
    int hud;                        /* the HUD overlay, where rr_hud is built (1) */
    int independent_scales;         /* grid: 1 = each tile scales its own chart and gauge (0:
                                       shared, so equal values look equal across tiles) */
    int angles;                     /* HUD and key-frame angle units: 1 degrees, 0 radians,
                                     * -1 (default) the trajectory's (metadata "angles") */
    const char *body_mesh;          /* nullable: the built-in body */
    const char *wheel_mesh;         /* nullable: the built-in wheel */
    const char *mesh_axes;          /* nullable: guessed; gltf, iso, sae, up=+z,forward=+x */
    const char *mesh_units;         /* nullable: m; mm, cm, in (with mesh_placement own) */
    int mesh_placement;             /* 0 fit to the vehicle (default), 1 own (as modelled) */
    int mesh_max_triangles;         /* body triangle budget (default 12000; 0: none) */
    int mesh_import_mib;            /* address space a mesh import may add (0: 2048 MiB) */
    int mesh_import_cpu_s;          /* CPU seconds of a mesh import (0: 60) */
    const char *body_color;         /* nullable: paint of parts without colour ("R,G,B", #hex) */
    int wheels;                     /* 0: no wheels drawn (a body with its own); default 1 */
    int png;                        /* 1: write the PNG sequence (default 1; 0 needs a video) */
    int png_level;                  /* zlib level 0..9 (1) */
    const char *video;              /* nullable: also encode this file (.mp4, .webm, .gif) */
    rr_video_opts video_opts;       /* crf, codec, preset (fps is taken from fps) */
    int keyframes;                  /* 1: DIR/keyframes.png contact sheet (default 1) */
    int force;                      /* 1: overwrite existing frames (default 0: refuse) */
    const char *ghost_path;         /* nullable: another run drawn as a ghost (its trajectory
                                     * file or its run directory holding trajectory.csv) */
    const char *main_label;         /* nullable: legend of this run (default: model or scene) */
    const char *ghost_label;        /* nullable: legend of the ghost */
    rr_replay_progress_fn progress; /* nullable */
    void *progress_user;
    rr_replay_notice_fn notice; /* nullable */
    void *notice_user;
    /* interruption, resume and frame ranges (DIR/journal, rr_replay_seq) */
    int resume; /* 1: keep the frames an earlier, interrupted run of the same render left whose
                 * size and SHA-256 match their records; draw the rest (default 0) */
    long frame_first, frame_last;      /* draw only frames first..last (indices, both included;
                                        * clipped to the render); -1, -1: all (default) */
    int shard_index, shard_count;      /* shard_count > 0: draw shard shard_index of shard_count
                                        * (0-based; frames [i*count/n, (i+1)*count/n)) */
    const volatile sig_atomic_t *stop; /* nullable: once *stop is nonzero the replay finishes
                                        * the frame being written, stops the video and returns
                                        * RR_EINTERRUPTED (rr_replay_render) */
    rr_budget budget; /* frames, pixels and memory checked before anything is drawn (defaults:
                       * rr_budget_default) */
} rr_replay_opts;

void rr_replay_opts_default(rr_replay_opts *o);
/* rr_replay_opts.inset_camera: the inset's camera follows the main one */
#define RR_REPLAY_INSET_AUTO ((rr_camera_kind)-1)
/* The inset camera that shows what main does not: chase under a side main view, else side. */
rr_camera_kind rr_replay_inset_camera_for(rr_camera_kind main);
/* o's inset camera, RR_REPLAY_INSET_AUTO resolved for o's main camera. */
rr_camera_kind rr_replay_inset_camera(const rr_replay_opts *o);

/* Bytes a render of w x h frames with msaa samples is estimated to take (the renderer's colour,
 * depth and multisample buffers, the writer's two images, the GL driver's fixed part): measured
 * as max RSS of 1024^2 and 2048^2 renders with llvmpipe, 128 MiB + (24 + 7 msaa) bytes a pixel. */
double rr_replay_memory_estimate(int w, int h, int msaa);
/* The budget checks of a render of count frames of w x h (rr_budget.h): RR_OK or RR_ERANGE
 * (d says which bound, with the numbers). Nullable: d. */
int rr_replay_budget_check(const rr_replay_opts *o, int w, int h, long long count, rr_diag *d);

/* Which settings the caller gave explicitly (they win over the scene's render section). */
enum {
    RR_REPLAY_GIVEN_SIZE = 1 << 0,
    RR_REPLAY_GIVEN_FPS = 1 << 1,
    RR_REPLAY_GIVEN_SLOWMO = 1 << 2,
    RR_REPLAY_GIVEN_CAMERA = 1 << 3,
    RR_REPLAY_GIVEN_INSET = 1 << 4,
    RR_REPLAY_GIVEN_PNG_LEVEL = 1 << 5,
    RR_REPLAY_GIVEN_MSAA = 1 << 6,
    RR_REPLAY_GIVEN_SHADOWS = 1 << 7,
    RR_REPLAY_GIVEN_BODY_MESH = 1 << 8,
    RR_REPLAY_GIVEN_WHEEL_MESH = 1 << 9,
    RR_REPLAY_GIVEN_ANGLES = 1 << 10,
    RR_REPLAY_GIVEN_MESH_AXES = 1 << 11,
    RR_REPLAY_GIVEN_MESH_UNITS = 1 << 12,
    RR_REPLAY_GIVEN_MESH_PLACEMENT = 1 << 13,
    RR_REPLAY_GIVEN_MESH_BUDGET = 1 << 14,
    RR_REPLAY_GIVEN_BODY_COLOR = 1 << 15,
    RR_REPLAY_GIVEN_WHEELS = 1 << 16
};

/* Fills the settings not in given from the scene's render section (the mesh paths point into
 * sc, which must outlive o's use). Returns RR_OK or RR_EINVAL (a camera name the scene holds is
 * unknown; d names the key). Nullable: d. */
int rr_replay_opts_apply_scene(rr_replay_opts *o, const struct rr_scene *sc, unsigned given,
                               rr_diag *d);

/* Time of frame j, clipped to t_end (rr_view_frame_time). */
double rr_replay_frame_time(double t_start, double t_end, double fps, double slowmo, long j);

/* ---------------------------------------------------------------- frame sequence */
/* A frame sequence on disk: DIR/frames (PNG, unless o->png is 0), the video (o->video), the
 * writer thread and the progress callback. render and grid draw into it. */
typedef struct rr_replay_seq rr_replay_seq;

typedef struct rr_replay_seq_stats {
    double png_ms, video_ms; /* writer thread: PNG encoding, ffmpeg pipe */
    double writer_busy_ms;   /* writer thread inside its callback */
    double video_finish_ms;  /* waiting for ffmpeg to finish the file (after the key frames) */
    double wall_s;           /* open to finish */
} rr_replay_seq_stats;

/* What a sequence holds: count frames in all, of which this process draws first..last. With a
 * render description (frames.json's content, a JSON object) the range is journaled: locked
 * against a second process (flock, DIR/journal/part_A-B.lock), each frame renamed into place
 * and then recorded with its size and SHA-256, resumable (o->resume); without one (grid) the
 * directory is only refused when it holds frames. */
typedef struct rr_replay_seq_spec {
    long count;
    long first, last;        /* 0, count - 1 for the whole render */
    const char *render_json; /* nullable: the render description (journaled sequence) */
} rr_replay_seq_spec;

/* Opens a sequence of frames of w x h into outdir: creates outdir/frames, takes the range's
 * lock, refuses frames already in the range unless o->force (force: they are removed, and with
 * the whole range also frames numbered count or more) or o->resume (frames that match their
 * records are kept: rr_replay_seq_have), removes what dead processes left half-written, writes
 * the journal's description, starts the video and the writer thread. gl_renderer / gl_version
 * (nullable) are passed on to the progress start event. Returns RR_OK, RR_EEXIST (frames there;
 * or another process draws this range: d names its pid), RR_EINVAL (resume of a render with
 * other settings: d says which), RR_EIO, RR_ENOTFOUND (ffmpeg missing) or RR_ENOMEM; on failure
 * *out is NULL and nothing was started. Nullable: d. */
int rr_replay_seq_open(rr_replay_seq **out, const char *outdir, int w, int h,
                       const rr_replay_seq_spec *spec, const rr_replay_opts *o,
                       const char *gl_renderer, const char *gl_version, rr_diag *d);
/* 1 when frame j is already on disk as recorded (resume: not drawn again). */
int rr_replay_seq_have(const rr_replay_seq *s, long j);
/* Frames kept (resume) and found damaged or unrecorded when the sequence was opened. */
long rr_replay_seq_reused(const rr_replay_seq *s);
long rr_replay_seq_redrawn(const rr_replay_seq *s);
/* Frames of the range on disk (kept + written). */
long rr_replay_seq_done(const rr_replay_seq *s);
/* Passes a frame that is already on disk on (to the video, if any) instead of drawing it. */
int rr_replay_seq_keep(rr_replay_seq *s, long j, rr_diag *d);
/* The frames directory ("" with no PNGs). */
const char *rr_replay_seq_frame_dir(const rr_replay_seq *s);
/* The image to draw frame j into; then rr_replay_seq_submit(s, j). Frames go in order. */
rr_image *rr_replay_seq_acquire(rr_replay_seq *s);
/* Hands frame j to the writer. Returns RR_OK or the first write error (d filled). */
int rr_replay_seq_submit(rr_replay_seq *s, long j, rr_diag *d);
/* Waits for every frame to be written and ends the video's input, so that ffmpeg finishes the
 * file while the caller draws what comes after the frames (the key frames). Returns RR_OK or
 * the first write error (d filled). rr_replay_seq_finish does it when it has not been done. */
int rr_replay_seq_end_frames(rr_replay_seq *s, rr_diag *d);
/* Waits for every frame, finishes the video (renamed into place) and reports the progress
 * finish event. Returns RR_OK or the first error (d filled). */
int rr_replay_seq_finish(rr_replay_seq *s, rr_replay_seq_stats *st, rr_diag *d);
/* Stops early: waits for the frame being written (it is committed and recorded), stops ffmpeg
 * and removes the unfinished video. The frames on disk stay, with their records. */
void rr_replay_seq_stop(rr_replay_seq *s);
/* Stops the writer, aborts an unfinished video (its temporary file removed) and frees s.
 * Nullable: s. */
void rr_replay_seq_destroy(rr_replay_seq *s);

/* ---------------------------------------------------------------- painter */
/* The renderer and the HUD for one run (and its ghost), with the inset placed below the gauge:
 * draws the run at time t into an image. */
typedef struct rr_replay_painter rr_replay_painter;

/* Creates the renderer (o: size, cameras, msaa, shadows, meshes) and the HUD (o->hud) for view v
 * and, nullable, a ghost view gv drawn with the legend labels main_label / ghost_label.
 * unavail (nullable) is the HUD's "not in the trajectory" line. Returns RR_OK or the renderer's /
 * HUD's error (d filled). Nullable: gv, main_label, ghost_label, unavail, d. */
int rr_replay_painter_create(rr_replay_painter **out, const rr_replay_opts *o, const rr_view *v,
                             const rr_view *gv, const char *main_label, const char *ghost_label,
                             const char *unavail, rr_diag *d);
/* Samples the run (and ghost) at trajectory time t without drawing (rr_replay_painter_frame). */
void rr_replay_painter_sample(rr_replay_painter *p, double t);
/* Draws the run (and ghost) at trajectory time t into img (w x h as created). */
int rr_replay_painter_draw(rr_replay_painter *p, double t, rr_image *img, rr_diag *d);
/* The frames last drawn (run, ghost: NULL without one). */
const rr_frame *rr_replay_painter_frame(const rr_replay_painter *p);
const rr_frame *rr_replay_painter_ghost_frame(const rr_replay_painter *p);
/* The renderer and HUD (NULL where rr_hud is not built or o->hud was 0), for benchmarks. */
struct rr_renderer *rr_replay_painter_renderer(rr_replay_painter *p);
struct rr_hud *rr_replay_painter_hud(rr_replay_painter *p);
/* Nullable: p. */
void rr_replay_painter_destroy(rr_replay_painter *p);

/* ---------------------------------------------------------------- another tool's data */
/* A trajectory from elsewhere (docs/import.md): what the reader took and where the vehicle and
 * its speed came from. */
typedef struct rr_replay_import {
    rr_import_report rep;
    const rr_import_map *map;
    char vehicle_source[600]; /* "scene NAME (FILE)", "trajectory metadata", "defaults (...)" */
    char speed_source[300];   /* "scene NAME: 75.0 km/h", "column NAME: ...", "assumed", ... */
} rr_replay_import;

/* Reads path through the import map (nullable: none) and takes the vehicle from veh (a vehicle
 * file, rr_replay_vehicle_load) or the scene when given, and the speed from the scene (their
 * vehicle and speed_kmh replace the file's metadata), else both from the file (metadata, a
 * speed column), else the defaults: imp says which. Returns rr_traj_import's status; on failure
 * tr is empty. Nullable: map, sc, veh, d. */
int rr_replay_import_read(const char *path, const rr_import_map *map, const struct rr_scene *sc,
                          const struct rr_scene *veh, rr_traj *tr, rr_replay_import *imp,
                          rr_diag *d);
/* Loads a vehicle file for render --vehicle (rr_scene_load_vehicle) with the scene's tyre when
 * sc is given, else the default tyre asset (a vehicle file's tyre_radius 0 takes its radius).
 * Nullable: sc, d. */
int rr_replay_vehicle_load(const char *path, const struct rr_scene *sc, struct rr_scene *out,
                           rr_diag *d);

/* ---------------------------------------------------------------- one run */
typedef struct rr_replay_source {
    const char *traj_label;         /* the trajectory as named in messages and frames.json */
    const char *traj_sha256;        /* its SHA-256 (hex), recorded in frames.json */
    const char *scene_name;         /* nullable: the scene name (else the trajectory's metadata) */
    const char *outdir;             /* DIR */
    const rr_replay_import *import; /* nullable: read from another tool (frames.json "import") */
    const char *scene_sha256;       /* nullable: SHA-256 of the scene file */
    const char *const *scene_overrides; /* nullable: the scene's --set key=value overrides */
    int n_scene_overrides;
    /* nullable: rr_scene_input_hash of the scene as run, which also covers the bytes of the files
     * it reads (vehicle, .tir, steering table): a changed tyre file under an unchanged scene file
     * is a changed input for --resume */
    const char *scene_inputs_sha256;
} rr_replay_source;

typedef struct rr_replay_result {
    const char *what;        /* on failure: the step that failed ("cannot write frames.csv") */
    long count;              /* frames of the whole render */
    long first, last;        /* the frames this call drew or kept */
    long done;               /* frames first..last on disk when it returned */
    long reused;             /* frames kept from an earlier run (resume) */
    long redrawn;            /* frames found damaged or without a record, drawn again */
    int partial;             /* 1: first..last is not the whole render (frames --check) */
    int interrupted;         /* 1: stopped by o->stop (returned RR_EINTERRUPTED) */
    int width, height;       /* frame size */
    char frame_dir[1100];    /* DIR/frames ("" with no PNGs) */
    char json_path[1100];    /* DIR/frames.json */
    char keyframes[1100];    /* DIR/keyframes.png ("" when none was written) */
    int n_keys;              /* key frames on the sheet */
    double draw_ms;          /* drawing (render + HUD) on the calling thread */
    double keys_ms;          /* the key-frame sheet */
    double children_cpu_s;   /* CPU time of the children this render waited for (ffmpeg, the
                              * mesh import), counted from its start */
    rr_replay_seq_stats seq; /* writer thread and video */
} rr_replay_result;

/* Replays trajectory tr (channels that can be derived are derived in tr) into src->outdir:
 * frames, frames.csv, key frames, video and frames.json (what was rendered, from what, by which
 * GL; no timestamps: reproducible). Outputs are written atomically (temporary name, rename);
 * frames.json is written last. Returns RR_OK, or an error with d and res->what filled (RR_EEXIST:
 * frames already there without o->force). Nullable: d. */
int rr_replay_render(rr_traj *tr, const rr_replay_source *src, const rr_replay_opts *o,
                     rr_replay_result *res, rr_diag *d);

/* ---------------------------------------------------------------- grid */
typedef struct rr_replay_grid_result {
    const char *what;     /* on failure: the step that failed */
    long count;           /* frames */
    int width, height;    /* the whole picture */
    char frame_dir[1100]; /* DIR/frames (DIR with no PNGs) */
    char json_path[1100]; /* DIR/grid.json */
    double wall_s;        /* the frame loop */
    long done;            /* frames on disk when it returned */
    long reused;          /* frames kept from an earlier run (o->resume) */
    long redrawn;         /* frames found damaged or without a record, drawn again */
    int interrupted;      /* 1: stopped by o->stop (returned RR_EINTERRUPTED) */
} rr_replay_grid_result;

/* Several runs side by side at one time base (the union of their spans, or o's time range
 * within it): n runs (a run directory holding trajectory.csv, or a trajectory file), labels[k]
 * above tile k (NULL: scene and model of each run), cols tiles per row (< 1: all in one row up
 * to 3, else a square). o->width x o->height is the size of each tile; the inset and key frames
 * are not drawn. Writes outdir/frames/, outdir/frames.csv, outdir/grid.json and the video.
 * The frames are journaled like a render's (DIR/journal/, locked, each frame recorded with its
 * SHA-256 after its rename): o->stop stops after the frame being written (grid.json then says
 * "complete": false; RR_EINTERRUPTED) and o->resume keeps the recorded frames of the same grid
 * (same runs' trajectories, labels and settings; else RR_EINVAL naming what changed).
 * Returns RR_OK or an error with d and res->what filled. Nullable: labels, d. */
int rr_replay_grid(const char *const *runs, const char *const *labels, int n, int cols,
                   const char *outdir, const rr_replay_opts *o, rr_replay_grid_result *res,
                   rr_diag *d);

/* ---------------------------------------------------------------- cases of a sweep */
#define RR_REPLAY_SWEEP_MAX 16

typedef struct rr_replay_sweep_case {
    int index;              /* the case's index in the sweep */
    const char *hash;       /* its input hash */
    const char *label;      /* above its tile */
    const char *trajectory; /* the trajectory file to draw */
    int resimulated;        /* 1: simulated again for this video, 0: kept by the sweep */
} rr_replay_sweep_case;

typedef struct rr_replay_sweep {
    const char *name, *dir, *spec_sha256; /* the sweep: name, directory, sweep file's SHA-256 */
    const char *selection;                /* how the cases were chosen ("boundary:4") */
    int n;                                /* 1 .. RR_REPLAY_SWEEP_MAX */
    const rr_replay_sweep_case *cases;
} rr_replay_sweep;

/* Chosen cases of a sweep as one grid (rr_replay_grid: one time base, shared scales unless
 * o->independent_scales, the labels above the tiles) into outdir, then outdir/frames.json:
 * grid.json's content plus "sweep" (name, dir, spec_sha256, cases) and a "case" (index,
 * input_hash, trajectory kept or simulated again) in each entry of "runs". res->json_path names
 * frames.json. Returns RR_OK or an error with d and res->what. Nullable: d. */
int rr_replay_sweep_grid(const rr_replay_sweep *sw, int cols, const char *outdir,
                         const rr_replay_opts *o, rr_replay_grid_result *res, rr_diag *d);

/* ---------------------------------------------------------------- frames directories */
typedef struct rr_replay_check_result {
    long count;           /* frames of the render */
    int parts;            /* journal parts (1 for one process, N for N shards) */
    char json_path[1100]; /* DIR/frames.json */
    char csv_path[1100];  /* DIR/frames.csv */
    double verify_s;      /* hashing the frames */
    double video_s;       /* encoding the video */
} rr_replay_check_result;

/* Checks that frames directory dir holds a complete render (every index 0..count-1 once, in
 * exactly one finished part of the journal, none being drawn, every frame's size and SHA-256
 * as recorded) and writes dir/frames.csv and dir/frames.json ("complete": true): shards merged
 * give the same bytes as one process. With video (nullable), first encodes the frames into it
 * with ffmpeg (vo: crf, codec, preset; fps from the render). An existing video file is refused
 * before anything is checked unless force. Returns RR_OK; RR_EINVAL (incomplete, duplicated or
 * damaged: d names the frame or part), RR_EEXIST (a part is still being drawn, or the video
 * exists without force), RR_ENOTFOUND (no journal), RR_EINTERRUPTED (stop), RR_EIO. Nullable:
 * video, vo, stop, d. */
int rr_replay_frames_check(const char *dir, const char *video, const rr_video_opts *vo, int force,
                           const volatile sig_atomic_t *stop, rr_replay_check_result *res,
                           rr_diag *d);

/* ---------------------------------------------------------------- Slurm */
/* A render spread over a Slurm cluster: an sbatch array of n frame shards, each task running
 * argv (the render command, without --video) with --shard $SLURM_ARRAY_TASK_ID/n --resume, and
 * an assemble job (rollreplay frames DIR --check, with --video when video is given) that runs
 * after every shard succeeded. */
typedef struct rr_replay_slurm {
    const char *outdir;      /* DIR: scripts and logs go to DIR/slurm/ */
    int n;                   /* shards */
    const char *const *argv; /* the shard command (argv[0]: the rollreplay program) */
    int argc;
    const char *video;             /* nullable: the video the assemble job makes */
    const char *const *video_args; /* nullable: --crf N, --codec C ... for it */
    int n_video_args;
    const char *partition;  /* nullable: #SBATCH --partition of both jobs */
    const char *time_limit; /* nullable: #SBATCH --time of each task / the assemble job */
    int force;              /* 1: the assemble job replaces an existing video (--force); 0: an
                             * existing video is refused here, before any script is written */
} rr_replay_slurm;

typedef struct rr_replay_slurm_result {
    char array_script[1100], assemble_script[1100]; /* DIR/slurm/frames.sbatch, assemble.sbatch */
    char array_job[64], assemble_job[64];           /* job ids after rr_replay_slurm_submit */
} rr_replay_slurm_result;

/* Writes the two sbatch scripts (atomically). Returns RR_OK, RR_EINVAL, RR_EEXIST (the video
 * exists and not force) or RR_EIO. Nullable: d. */
int rr_replay_slurm_write(const rr_replay_slurm *s, rr_replay_slurm_result *res, rr_diag *d);
/* Submits them: the array, then the assemble job with --dependency=afterok on it. Returns
 * RR_OK, RR_ENOTFOUND (no sbatch) or RR_EIO (d holds sbatch's exit status). Nullable: d. */
int rr_replay_slurm_submit(rr_replay_slurm_result *res, rr_diag *d);

/* Releases the process-wide font caches of cairo and fontconfig (call once at exit, after every
 * replay is done: LeakSanitizer-clean runs). */
void rr_replay_release_fonts(void);

#ifdef __cplusplus
}
#endif
#endif
