/* rr_compare.h - visual regression: images, frame sets, trajectories and their reports.
 *
 * Image comparison follows the pixelmatch semantics (YIQ delta, anti-aliasing detection):
 *   - colour distance: the YIQ metric of Kotsarenko & Ramos ("Measuring perceived color
 *     difference using YIQ NTSC transmission color space in mobile applications"), squared,
 *     compared against 35215 * threshold^2 (35215 = the largest possible value); semi-transparent
 *     pixels are blended over white first;
 *   - anti-aliasing: a differing pixel is ignored (and drawn yellow) when, in either image, it
 *     has at most 2 equal neighbours of its 8, both a darker and a brighter neighbour, and the
 *     darkest or the brightest neighbour has 3+ equal neighbours in both images (Vysniauskas
 *     2009, "Anti-aliased pixel and intensity slope detector");
 *   - masks: pixels inside a mask rectangle or under a mask image's non-zero alpha are skipped.
 * PSNR is over R, G, B of the unmasked overlap; SSIM (Wang et al. 2004, K1 = 0.01, K2 = 0.03,
 * L = 255) is on BT.601 luma with uniform non-overlapping 8x8 windows (partial windows at the
 * right and bottom edges), averaged by pixel count.
 * Conventions for images: rr_common.h (RGBA8, top row first). A is the reference ("golden"),
 * B the candidate; the diff image draws differences over a faded grey copy of A.
 */
#ifndef RR_COMPARE_H
#define RR_COMPARE_H

#include "rr_budget.h"
#include "rr_common.h"
#include "rr_traj.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- images */
typedef struct rr_rect {
    int x, y, w, h;
} rr_rect;

#define RR_COMPARE_MAX_MASKS 32

typedef struct rr_image_compare_opts {
    double threshold;          /* YIQ threshold 0..1, smaller is stricter; default 0.1 */
    int include_aa;            /* 1: anti-aliased pixels count as differences; default 0 */
    int allow_size_mismatch;   /* 1: pixels outside the common area count as different; else
                                  differing sizes are RR_EINVAL; default 0 */
    long long max_diff_pixels; /* gate: pass if n_diff <= this; -1 = unset */
    double max_diff_ratio;     /* gate: pass if diff_ratio <= this; < 0 = unset. With both unset
                                  the gate is "no differing pixel" */
    int n_masks;
    rr_rect masks[RR_COMPARE_MAX_MASKS]; /* regions to ignore (clipped to the image) */
    const rr_image *mask_image;          /* nullable: pixels where its alpha > 0 are ignored */
    double alpha;              /* opacity of A's grey copy in the diff image; default 0.1 */
    uint8_t diff_color[3];     /* counted differences, B brighter or equal; default red */
    uint8_t diff_color_alt[3]; /* counted differences where B is darker; default red */
    uint8_t aa_color[3];       /* anti-aliasing, not counted; default yellow */
    uint8_t mask_color[3];     /* masked pixels (tint); default blue */
    long long max_pixels;      /* a PNG whose header says more pixels is not decoded (an error
                                  frame naming --max-pixels); default RR_BUDGET_PIXELS */
} rr_image_compare_opts;

/* Fills the defaults above. */
void rr_image_compare_opts_default(rr_image_compare_opts *o);

/* The pixel budget of a PNG file from its header, before it is decoded (a 1 MB file may say
 * 16384 x 16384: 1 GiB of RGBA): RR_ERANGE with d naming the file, the size, the bound and
 * --max-pixels when width x height > max_pixels; RR_OK otherwise, also for a file that is not
 * a PNG or cannot be read (rr_png_read says why). Nullable: d. */
int rr_png_check_pixels(const char *path, long long max_pixels, rr_diag *d);

typedef struct rr_image_stats {
    int w, h;             /* compared area: the larger of both sizes */
    long long n_pixels;   /* w * h */
    long long n_masked;   /* pixels ignored by masks */
    long long n_changed;  /* unmasked pixels whose RGBA differ at all */
    long long n_diff;     /* counted differences: over threshold and not anti-aliasing (plus
                             every pixel outside the common area) */
    long long n_aa;       /* over threshold but taken as anti-aliasing (not counted) */
    double diff_ratio;    /* n_diff / (n_pixels - n_masked), 0 when all masked */
    double max_delta;     /* largest YIQ distance, sqrt(delta / 35215), 0..1 */
    int max_channel_diff; /* largest |A - B| of any R, G, B, A byte, 0..255 */
    double mse;           /* mean squared error per R, G, B sample (over white) */
    double psnr;          /* dB; INFINITY when mse == 0 */
    double ssim;          /* 1 when identical */
    rr_rect bbox;         /* bounding box of counted differences; w = h = 0 if none */
    int pass;             /* 1 when the gate in the options holds */
} rr_image_stats;

/* Compares A with B. When diff is non-NULL it receives the diff image (w x h of stats): it is
 * reused when it already has that size, else freed and allocated (pass a zeroed rr_image the
 * first time; the caller frees it with rr_image_free). Returns RR_OK, RR_EINVAL (sizes differ
 * and not allowed, bad mask image size, threshold outside 0..1; d says which) or RR_ENOMEM.
 * On failure st is zeroed and diff unchanged. Nullable: diff, d. */
int rr_image_compare(const rr_image *a, const rr_image *b, const rr_image_compare_opts *opts,
                     rr_image_stats *st, rr_image *diff, rr_diag *d);

/* Applies the gate of opts to st (sets and returns st->pass). */
int rr_image_gate(const rr_image_compare_opts *opts, rr_image_stats *st);

/* Parses "x,y,w,h" into a rectangle. Returns RR_OK or RR_EINVAL. */
int rr_rect_parse(const char *s, rr_rect *r);

/* ---------------------------------------------------------------- frame sets */
typedef enum rr_frame_status {
    RR_FRAME_SAME = 0,  /* within the gate */
    RR_FRAME_DIFFERENT, /* over the gate */
    RR_FRAME_ONLY_A,    /* frame missing in B */
    RR_FRAME_ONLY_B,    /* frame missing in A */
    RR_FRAME_ERROR      /* unreadable or mismatched size: error holds the status */
} rr_frame_status;

typedef struct rr_frame_result {
    char name[256]; /* file name inside the frame directory */
    int status;     /* rr_frame_status */
    int error;      /* rr_status when status == RR_FRAME_ERROR */
    char error_msg[512];
    rr_image_stats st;
    int has_images;   /* 1 when DIFFDIR/img/<stem>.{a,b,diff}.png were written */
    double t;         /* trajectory time the frame shows, s (NAN: unknown; from frames.csv) */
    char name_b[256]; /* B's file name when it differs from A's (frames paired by time) */
} rr_frame_result;

typedef struct rr_frameset_diff {
    int n; /* frames, sorted by name (the union of both sides) */
    rr_frame_result *frames;
    int n_same, n_different, n_only_a, n_only_b, n_error;
    long long total_diff_pixels;
    double min_ssim, min_psnr;
} rr_frameset_diff;

/* Lists the *.png files of a directory, sorted by name (strcmp). names is an array of n
 * malloc'ed strings (free with rr_names_free). Returns RR_OK, RR_ENOTFOUND (no such directory)
 * or RR_ENOMEM. */
int rr_png_list(const char *dir, char ***names, int *n, rr_diag *d);
void rr_names_free(char **names, int n);

/* Compares one PNG pair into a one-frame set (name = B's file name). A file that is missing or
 * unreadable is an RR_FRAME_ERROR frame, not a failed call. When diffdir is non-NULL the A, B and
 * diff images of a frame over its gate (or with any counted difference) are written into
 * diffdir/img/ atomically. Returns RR_OK, RR_ENOMEM or RR_EIO (writing into diffdir).
 * Nullable: diffdir, d. */
int rr_compare_png_files(const char *path_a, const char *path_b, const rr_image_compare_opts *opts,
                         const char *diffdir, rr_frameset_diff *out, rr_diag *d);

/* Compares two frame directories, matching frames by file name. Returns RR_OK, RR_ENOTFOUND
 * (a directory is missing), RR_ENOMEM or RR_EIO. Nullable: diffdir, d. */
int rr_compare_frame_dirs(const char *dir_a, const char *dir_b, const rr_image_compare_opts *opts,
                          const char *diffdir, rr_frameset_diff *out, rr_diag *d);
/* Compares n given pairs: names_a[k] in dir_a against names_b[k] in dir_b (frames paired by
 * trajectory time), each frame result named after A's frame and carrying t[k] (nullable: NAN).
 * Returns as rr_compare_frame_dirs. Nullable: t, diffdir, d. */
int rr_compare_frame_pairs(const char *dir_a, const char *dir_b, const char *const *names_a,
                           const char *const *names_b, const double *t, int n,
                           const rr_image_compare_opts *opts, const char *diffdir,
                           rr_frameset_diff *out, rr_diag *d);

/* ---------------------------------------------------------------- what a render was */
/* A render's settings (frames.json) and the trajectory time of each frame (frames.csv, t_s):
 * what comparisons pair frames by and refuse to mix. */
typedef struct rr_frames_info {
    int have_json;              /* frames.json was found and read */
    char json_path[1100];       /* where */
    long count;                 /* frames */
    int width, height;          /* frame size */
    double fps, slowmo;         /* frames per second of video; slow-motion factor */
    double t_start, t_end;      /* trajectory time span, s */
    char camera[32], inset[32]; /* views */
    char renderer[640];         /* "GL_RENDERER | GL_VERSION | backend": the renderer fingerprint */
    long n_t;                   /* frames with a time (frames.csv rows) */
    double *t;                  /* t_s of frame j, j < n_t (NULL: no frames.csv) */
} rr_frames_info;

/* Reads the settings and frame times of the render whose frames are in dir: dir itself holds
 * frames.json (a run or render directory), or dir is its frames/ folder. A render without
 * frames.json gives have_json = 0 and RR_OK. Returns RR_OK, RR_EPARSE (a frames.json or
 * frames.csv that cannot be read: d names it) or RR_ENOMEM. Nullable: d. */
int rr_frames_info_load(const char *dir, rr_frames_info *fi, rr_diag *d);
void rr_frames_info_free(rr_frames_info *fi);
/* Names the settings that differ between two renders ("fps 10 (A) vs 5 (B); size ..."), for
 * both with frames.json. Returns the number of differences (0: same settings). */
int rr_frames_info_diff(const rr_frames_info *a, const rr_frames_info *b, char *buf, size_t n);

/* ---------------------------------------------------------------- report directory */
/* A report directory is replaced as a whole: rr_compare_diffdir_begin checks that diffdir is
 * absent, empty or, with force, an earlier report (it holds report.json or index.html; without
 * force that is RR_EEXIST naming the file and --force) and creates a fresh temporary
 * directory beside it for this report (rr_tempdir_make: a hidden name with a random part that
 * nothing planted can take over; tmp, n bytes); rr_compare_diffdir_commit puts it in place of
 * the old one in one step (rr_tempdir_commit; the old one is removed: no stale image survives);
 * rr_compare_diffdir_abort removes the temporary directory. Return RR_OK, RR_EEXIST (diffdir
 * holds other files, or a report appeared meanwhile without force: d says so) or RR_EIO.
 * Nullable: d. */
int rr_compare_diffdir_begin(const char *diffdir, int force, char *tmp, size_t n, rr_diag *d);
int rr_compare_diffdir_commit(const char *diffdir, const char *tmp, int force, rr_diag *d);
void rr_compare_diffdir_abort(const char *tmp);

/* A trajectory channel's unit (rr_channel_unit: "mps2", "nm", ...) as printed for people:
 * "m/s²", "N·m", "m²/s²", "rad/s", "N"; "" for dimensionless. Never NULL. */
const char *rr_compare_unit_label(const char *unit);

/* Copies a file byte for byte to dst atomically (temp + fsync + rename). Returns RR_OK or
 * RR_EIO; dst is untouched on failure. Nullable: d. */
int rr_compare_copy_file(const char *src, const char *dst, rr_diag *d);
/* Frees the frame table. Nullable: fs. */
void rr_frameset_diff_free(rr_frameset_diff *fs);
/* Sorts frame indices worst first (error/missing, then n_diff, then lower SSIM); idx has fs->n
 * entries. */
void rr_frameset_order_worst_first(const rr_frameset_diff *fs, int *idx);

/* ---------------------------------------------------------------- trajectories */
typedef struct rr_traj_tol {
    double abs; /* absolute tolerance, channel units */
    double rel; /* relative to the channel's peak |B| */
} rr_traj_tol;

typedef struct rr_traj_compare_opts {
    rr_traj_tol tol[RR_TRAJ_NCH];    /* a channel passes if max|A-B| <= abs + rel * peak|B| */
    unsigned char skip[RR_TRAJ_NCH]; /* 1: channel not compared */
    double t_tol;                    /* end times may differ by this much (s); default 1e-9 */
} rr_traj_compare_opts;

/* Defaults: abs 1e-9, rel 1e-6 for every channel (CSV values carry 9 significant digits). */
void rr_traj_compare_opts_default(rr_traj_compare_opts *o);
/* Parses a tolerance override "CH=ABS[:REL]" (CH a channel name, header name or "*" for all)
 * into o. Returns RR_OK or RR_EINVAL with the reason in d. Nullable: d. */
int rr_traj_tol_parse(rr_traj_compare_opts *o, const char *spec, rr_diag *d);

typedef struct rr_traj_channel_diff {
    int state;      /* 0 not compared (absent in both or skipped), 1 compared, 2 only in A,
                       3 only in B */
    double max_abs; /* max |A - B| over the common time span */
    double t_max;   /* time of max_abs */
    double peak_b;  /* max |B| */
    double max_rel; /* max_abs / peak_b (0 if both are 0, INFINITY if only peak_b is 0) */
    double limit;   /* abs + rel * peak_b */
    int n_nan;      /* samples where exactly one side is NaN */
    int over;       /* 1 when out of tolerance (or NaN mismatch, or present on one side) */
} rr_traj_channel_diff;

typedef struct rr_traj_diff {
    int rows_a, rows_b;
    /* rows of the model compared: the roll-plane continuation (phase channel, model.after_rollover:
     * tip) is left out; t_cont_a/b is its first time, NAN when a run has none */
    int model_rows_a, model_rows_b;
    double t_cont_a, t_cont_b;
    double t0, t1; /* common time span compared */
    double t_end_a, t_end_b;
    int resampled;    /* 1 when B was interpolated at A's times (different time grids) */
    int span_differs; /* 1 when the end times differ by more than t_tol */
    int n_compared, n_over;
    int worst;   /* channel with the largest max_abs / limit, -1 if none */
    int differs; /* n_over > 0 or span_differs */
    rr_traj_channel_diff ch[RR_TRAJ_NCH];
} rr_traj_diff;

/* Compares two trajectories channel by channel over their common time span, model rows only
 * (rr_traj_model_rows: the roll-plane continuation is not the model and is not compared). Both need
 * the t channel and at least one row (else RR_EINVAL). Returns RR_OK or RR_EINVAL / RR_ENOMEM; out
 * is zeroed on failure. Nullable: d. */
int rr_traj_compare(const rr_traj *a, const rr_traj *b, const rr_traj_compare_opts *opts,
                    rr_traj_diff *out, rr_diag *d);

/* ---------------------------------------------------------------- reports */
typedef enum rr_compare_kind {
    RR_COMPARE_IMAGES,
    RR_COMPARE_FRAMES,
    RR_COMPARE_RUNS
} rr_compare_kind;

typedef struct rr_compare_report {
    int kind;          /* rr_compare_kind */
    const char *a, *b; /* the inputs as given */
    const rr_image_compare_opts *opts;
    const rr_traj_diff *traj;       /* nullable: runs only */
    const rr_frameset_diff *frames; /* nullable: a run without frames */
    int exit_status;                /* 0 within tolerance, 1 different, 2 error */
    const char *verdict;            /* e.g. "identical", "physics changed", "drawing changed" */
} rr_compare_report;

/* The verdict of a comparison: "error", "physics changed", "physics changed (frames within
 * tolerance)", "drawing changed", "images differ", "frames differ" or "within tolerance". Never
 * NULL. */
const char *rr_compare_verdict(int kind, const rr_traj_diff *traj, const rr_frameset_diff *fs,
                               int exit_status);
/* Writes diffdir/report.json (json-c) and diffdir/index.html (per-frame table, worst first,
 * A / B / diff side by side), each atomically; creates diffdir. Returns RR_OK or RR_EIO.
 * Nullable: d. */
int rr_compare_report_write(const char *diffdir, const rr_compare_report *r, rr_diag *d);

#ifdef __cplusplus
}
#endif
#endif
