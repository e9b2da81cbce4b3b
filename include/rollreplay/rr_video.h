/* rr_video.h - videos and multi-run pictures on top of the renderer's frames: an ffmpeg child
 * process fed raw RGB frames on a pipe, the per-frame data file (frames.csv), key-frame contact
 * sheets and side-by-side grids. No GL here: everything takes rr_image frames (RGBA8, top row
 * first) and rr_view / rr_frame values, so the module builds and tests without a GL context.
 *
 * Conventions: rr_common.h and rr_view.h (SI units, radians; images RGBA8, top row first).
 * Outputs are atomic: a video is written by ffmpeg into a temp file that we create (rr_wfile_open,
 * rr_io.h) and renamed only after ffmpeg exited with status 0; frames.csv and the PNGs go through
 * the same helper (temp that cannot be hijacked + fsync + rename).
 */
#ifndef RR_VIDEO_H
#define RR_VIDEO_H

#include "rollreplay/rr_common.h"
#include "rollreplay/rr_view.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- ffmpeg video */
/* the x264 preset used when none is given (ffmpeg's own default is medium) */
#define RR_VIDEO_X264_PRESET "veryfast"

typedef enum rr_video_format { RR_VIDEO_MP4 = 0, RR_VIDEO_WEBM, RR_VIDEO_GIF } rr_video_format;

typedef struct rr_video_opts {
    double fps;         /* frames per second (default 30) */
    int crf;            /* quality, lower is better: default 20 (H.264 0..51, VP9 0..63);
                         * unused for GIF */
    const char *codec;  /* ffmpeg encoder name; NULL: by format (libx264, libvpx-vp9, gif) */
    const char *preset; /* encoder preset ("medium" ...); NULL: RR_VIDEO_X264_PRESET for libx264,
                           the encoder's own default for the others */
    const char *ffmpeg; /* program to run; NULL: $RR_FFMPEG, else "ffmpeg" on PATH */
} rr_video_opts;

void rr_video_opts_default(rr_video_opts *o);

/* The format a file name asks for (.mp4, .m4v, .mov: MP4; .webm; .gif; case-insensitive).
 * Returns RR_OK or RR_EUNSUPPORTED (f unchanged). */
int rr_video_format_from_path(const char *path, rr_video_format *f);

typedef struct rr_video rr_video; /* opaque: the child process, its pipe, the RGB staging row */

/* Starts ffmpeg writing path (format from its extension) from w x h frames (odd sizes are padded
 * to even by repeating the last column / row: yuv420p needs even dimensions). The video goes to
 * a temp file created by rr_wfile_open (rr_io.h) until rr_video_close succeeds. Returns RR_OK;
 * RR_EUNSUPPORTED (extension), RR_EINVAL (size, fps, crf), RR_ENOTFOUND (ffmpeg is not installed: d
 * says to install the Debian package "ffmpeg"), RR_EIO (pipe, spawn); on failure *out is NULL and
 * nothing is left on disk. Nullable: o (defaults), d. */
int rr_video_open(rr_video **out, const char *path, int w, int h, const rr_video_opts *o,
                  rr_diag *d);
/* Sends one frame (w x h as opened; RGBA, top row first; alpha is ignored). Returns RR_OK, or
 * RR_EIO when ffmpeg has gone (its exit status and the end of its stderr are in d). No
 * allocation. Nullable: d. */
int rr_video_write(rr_video *v, const rr_image *img, rr_diag *d);
/* Closes the pipe, waits for ffmpeg and, if it exited with status 0 after every frame was sent,
 * fsyncs the file and renames it to the final path. On any failure the temp file is removed, the
 * final path is untouched and d holds ffmpeg's exit status and the end of its stderr. Frees v
 * either way. Returns RR_OK or RR_EIO. Nullable: v (RR_OK), d. */
int rr_video_close(rr_video *v, rr_diag *d);
/* Ends the input: ffmpeg sees the end of the frames and finishes the file (encoder delay, the
 * index) while the caller does other work; rr_video_close then waits for it, or rr_video_abort
 * stops it. No frame may be sent afterwards. Idempotent. Nullable: v. */
void rr_video_end_input(rr_video *v);
/* Stops ffmpeg (SIGTERM), removes the temp file and frees v. Nullable: v. */
void rr_video_abort(rr_video *v);

/* Frames sent so far; milliseconds spent converting and writing them (blocked on ffmpeg). */
long rr_video_frames(const rr_video *v);
double rr_video_busy_ms(const rr_video *v);
/* The command line as run (arguments separated by spaces), for logs and manifests. */
const char *rr_video_command(const rr_video *v);
/* The temporary file the video is written to until close. */
const char *rr_video_temp_path(const rr_video *v);

/* ---------------------------------------------------------------- frame sink */
/* Where each finished frame goes: DIR/frame_%06d.png (unless png is 0) and the video (if any),
 * in that order. rr_video_sink_write has the renderer's frame-writer callback signature
 * (rr_frame_write_fn), so PNG encoding and the ffmpeg pipe run on the writer's thread. */
typedef struct rr_video_sink {
    char frame_dir[1024];    /* "" with png = 0 */
    int png;                 /* 1: write the PNG sequence */
    int png_level;           /* zlib level 0..9 */
    rr_video *video;         /* nullable: also send each frame to ffmpeg */
    double png_ms, video_ms; /* time spent in each, milliseconds */
    rr_diag d;               /* the first failure */
} rr_video_sink;

/* Writes frame j of img to the sink's outputs. Returns RR_OK or the first error (d filled). */
int rr_video_sink_write(const rr_image *img, long j, void *user);

/* ---------------------------------------------------------------- frames.csv */
/* One row per written frame: index, video time, trajectory time and the values the HUD draws,
 * so that a video and figures share one time base. Columns (header row, units in the names):
 *   frame, t_video_s, t_s, speed_mps, swa_rad, ay_mps2, phi_rad, r_radps, beta_rad, rcf_m2ps2,
 *   rcf_min_m2ps2, state, worst_state, phase, two_wheel_lift, spun, lift1..lift4, gap1_m..gap4_m
 * (state and worst_state by name from the ladder of rr_sim.h, phase model / tip / rest)
 * and with a ghost: ghost_t_s, ghost_phi_rad, ghost_ay_mps2, ghost_rcf_m2ps2, ghost_state.
 * Values are %.9g; NAN is written as "nan". */
typedef struct rr_frames_csv rr_frames_csv;

/* Opens a temp for path (rr_wfile_open) and writes the header. Returns RR_OK or RR_EIO (d names the
 * file); on failure *out is NULL. Nullable: d. */
int rr_frames_csv_open(rr_frames_csv **out, const char *path, int with_ghost, rr_diag *d);
/* Appends frame j shown at video time t_video. ghost is read only when opened with_ghost (NULL
 * writes nan there). Returns RR_OK or RR_EIO. */
int rr_frames_csv_row(rr_frames_csv *c, long j, double t_video, const rr_frame *f,
                      const rr_frame *ghost);
/* Flushes, fsyncs and renames to the final path; on failure removes the temp file. Frees c.
 * Returns RR_OK or RR_EIO. Nullable: c (RR_OK), d. */
int rr_frames_csv_close(rr_frames_csv *c, rr_diag *d);
/* Removes the temp file and frees c. Nullable: c. */
void rr_frames_csv_abort(rr_frames_csv *c);

/* ---------------------------------------------------------------- key frames */
typedef enum rr_keyframe_kind {
    RR_KEY_PEAK_ROLL = 0,  /* largest |phi| */
    RR_KEY_FIRST_LIFT,     /* first sample with any wheel lifted */
    RR_KEY_TWO_WHEEL_LIFT, /* first sample with both wheels of a side >= 50.8 mm up (NHTSA) */
    RR_KEY_MIN_RCF,        /* smallest RCF */
    RR_KEY_RCF_NEGATIVE,   /* first sample with RCF < 0 */
    RR_KEY_TIPPING,        /* first sample in the tipping state */
    RR_KEY_ROLLED_OVER,    /* first sample in the rolled_over state (the tip-over) */
    RR_KEY_COUNT
} rr_keyframe_kind;

typedef struct rr_keyframe {
    rr_keyframe_kind kind;
    double t;            /* trajectory time of the sample, s */
    double phi, rcf, ay; /* values there (NAN if the channel is absent) */
    int wheel;           /* first lift: wheel 1..4; two-wheel lift: +1 left, -1 right; else 0 */
    double gap;          /* largest wheel gap there, m (NAN if unknown) */
    int angles_deg;      /* caption angle units: 1 degrees, 0 radians (the view's) */
} rr_keyframe;

/* "peak roll", "first wheel lift", ... */
const char *rr_keyframe_name(rr_keyframe_kind k);
/* Finds the events that occur in v's trajectory (over its rows; peak roll and minimum RCF over
 * the 9-DOF model's rows only, not the roll-plane continuation), in time order (ties in kind
 * order), at most RR_KEY_COUNT. Returns the number found. No allocation. */
int rr_keyframes_find(const rr_view *v, rr_keyframe out[RR_KEY_COUNT]);
/* Caption of one key frame: "peak roll  t = 2.430 s" and a second line of values. */
void rr_keyframe_caption(const rr_keyframe *k, char *line1, size_t n1, char *line2, size_t n2);

typedef struct rr_sheet_opts {
    int tile_w;        /* width of each thumbnail (default 480; height keeps the aspect) */
    int cols;          /* thumbnails per row (default 3, or fewer when there are fewer) */
    const char *title; /* nullable: a line above the thumbnails */
    double t0, t1;     /* rr_keysheet_make: only events in [t0, t1] (default: -inf, +inf) */
} rr_sheet_opts;
void rr_sheet_opts_default(rr_sheet_opts *o);

/* Geometry of a sheet of n frames of src_w x src_h: thumbnail size, caption height, where
 * thumbnail i's top-left corner lies, and the sheet size. Returns RR_OK or RR_EINVAL. */
typedef struct rr_sheet_layout {
    int sheet_w, sheet_h, tile_w, tile_h, caption_h, title_h, cols, rows, pad;
    int x[RR_KEY_COUNT], y[RR_KEY_COUNT];
} rr_sheet_layout;
int rr_sheet_layout_compute(int n, int src_w, int src_h, const rr_sheet_opts *o,
                            rr_sheet_layout *l);

/* Writes a contact sheet PNG: the n frames (all the same size), downscaled, each captioned with
 * rr_keyframe_caption. Atomic. Returns RR_OK, RR_EINVAL (n < 1 or sizes differ), RR_ENOMEM or
 * RR_EIO. Nullable: o (defaults), d. */
int rr_sheet_write(const char *path, const rr_keyframe *k, const rr_image *frames, int n,
                   const rr_sheet_opts *o, rr_diag *d);

/* Draws frame t into img (the caller's renderer and HUD). Returns RR_OK or an error. */
typedef int (*rr_keyframe_render_fn)(double t, rr_image *img, void *user);
/* Finds v's key frames, renders each through fn into w x h images and writes the sheet (no file
 * when there is no event: *n_out = 0). Returns RR_OK or the first error. Nullable: o, n_out,
 * keys (RR_KEY_COUNT entries, filled), d. */
int rr_keysheet_make(const char *path, const rr_view *v, int w, int h, rr_keyframe_render_fn fn,
                     void *user, const rr_sheet_opts *o, rr_keyframe *keys, int *n_out, rr_diag *d);

/* ---------------------------------------------------------------- grids */
/* Layout of several runs side by side: n tiles of tile_w x tile_h in cols columns, each with a
 * label band on top, and one time bar under them all. */
typedef struct rr_grid_layout {
    int n, cols, rows;
    int tile_w, tile_h, label_h, bar_h;
    int width, height; /* the whole picture, both even */
} rr_grid_layout;

/* Returns RR_OK or RR_EINVAL (n < 1, cols < 1, tile smaller than 16 x 16). */
int rr_grid_layout_compute(int n, int cols, int tile_w, int tile_h, rr_grid_layout *l);
/* Top-left corner of tile i's picture (below its label band) in the grid. */
void rr_grid_tile_origin(const rr_grid_layout *l, int i, int *x, int *y);

typedef struct rr_grid rr_grid; /* opaque: cairo surface and fonts for labels and the time bar */
int rr_grid_create(rr_grid **out, const rr_grid_layout *l);
void rr_grid_destroy(rr_grid *g);
/* Composes out (l->width x l->height) from n tiles (tile_w x tile_h each), labels[i] (nullable)
 * above tile i, and a time bar for t in [t0, t1]. Deterministic. Returns RR_OK or RR_EINVAL. */
int rr_grid_compose(rr_grid *g, const rr_image *tiles, const char *const *labels, double t,
                    double t0, double t1, rr_image *out);

/* ---------------------------------------------------------------- process exit */
/* Releases cairo's and fontconfig's process-wide caches (the sheet and grid text goes through
 * cairo's toy font API, i.e. fontconfig's default configuration). Call once at exit, after
 * every cairo object of every module is destroyed (LeakSanitizer-clean runs). */
void rr_video_release_fonts(void);

#ifdef __cplusplus
}
#endif
#endif
