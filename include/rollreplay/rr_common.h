/* rr_common.h - status codes, diagnostics, images and the conventions every module shares.
 *
 * Conventions (SPEC.md section 1), for every rollreplay header:
 *   - SI units everywhere (m, s, kg, N, rad). Scene keys that take other units say so in the key.
 *   - Vehicle axes ISO 8855: x forward, y left, z up; origin on the ground below the sprung-mass
 *     CG at rest. Roll phi positive about +x (right side goes down), pitch theta positive about +y
 *     (nose goes down), yaw psi positive about +z (left turn). Positive steer turns left.
 *   - Tyre axes: TNO / ISO-W as the .tir files (x forward in the wheel plane, y left, z up).
 *     The one conversion between tyre and vehicle axes is rr_tyre_eval_mounted() (rr_tyre.h).
 *   - Wheels: 1 left-front, 2 right-front, 3 left-rear, 4 right-rear (index 0..3 in arrays).
 *   - Images: RGBA8, top row first, stride in bytes.
 */
#ifndef RR_COMMON_H
#define RR_COMMON_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes: a fallible call returns int, RR_OK = 0 on success (never 1, never a count),
 * errors positive. A query that cannot fail (has, is, find, count) returns its answer instead,
 * and its comment says which: 1 / 0, an index or -1, a count. The one table: X(name,
 * description) in value order; the enum and rr_strerror are both generated from it, so a code
 * cannot be added without its text. */
#define RR_STATUS_CODES(X)                                                                         \
    X(RR_OK, "ok")                                                                                 \
    X(RR_EINVAL, "invalid argument")     /* invalid argument or value */                           \
    X(RR_ENOMEM, "out of memory")        /* allocation failed */                                   \
    X(RR_EIO, "input/output error")      /* file system or stream error */                         \
    X(RR_EPARSE, "parse error")          /* malformed input file */                                \
    X(RR_ERANGE, "value out of range")   /* value outside its valid range */                       \
    X(RR_ENONFINITE, "non-finite state") /* a state or derivative became NaN or infinite */        \
    X(RR_EGL, "OpenGL error")            /* OpenGL / context failure */                            \
    X(RR_EEXIST, "output exists")        /* output exists and overwriting was not asked for */     \
    X(RR_ENOTFOUND, "not found")         /* file, key or channel not found */                      \
    X(RR_EUNSUPPORTED, "unsupported")    /* not supported by this build or this input */           \
    X(RR_EINTERRUPTED, "interrupted") /* stopped on request (SIGINT/TERM): partial results kept */

typedef enum rr_status {
#define RR_STATUS_ENUM_(name, text) name,
    RR_STATUS_CODES(RR_STATUS_ENUM_)
#undef RR_STATUS_ENUM_
        RR_STATUS_COUNT /* number of codes, not a code */
} rr_status;

/* Returns a static English description of a status code from the table; "unknown error" for a
 * value outside it; never NULL. */
const char *rr_strerror(int status);
/* The code's name in the table ("RR_EIO"), NULL for a value outside it. */
const char *rr_status_name(int status);

/* Diagnostic filled by calls that parse or touch files: where and what went wrong. */
typedef struct rr_diag {
    char file[512];     /* file name as given, "" if none */
    int line;           /* 1-based line, 0 if unknown */
    char key[128];      /* key / channel / parameter name, "" if none */
    char expected[256]; /* what was expected, "" if not applicable */
    char found[256];    /* what was found, "" if not applicable */
    char msg[512];      /* free text, "" if none */
} rr_diag;

/* Clears a diagnostic. Nullable: d. */
void rr_diag_clear(rr_diag *d);

/* Fills a diagnostic (any string may be NULL); msg is printf-style. Nullable: d. */
void rr_diag_set(rr_diag *d, const char *file, int line, const char *key, const char *expected,
                 const char *found, const char *msg_fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 7, 8)))
#endif
    ;

/* Formats "file:line: key: expected X, got Y: msg" (parts that are empty are left out).
 * Returns the number of characters written (truncated to n-1). */
int rr_diag_format(const rr_diag *d, char *buf, size_t n);

/* An RGBA8 image, top row first. */
typedef struct rr_image {
    int w, h;
    int stride; /* bytes per row, >= 4*w */
    uint8_t *rgba;
} rr_image;

/* Allocates a zeroed w x h image. Returns RR_OK, RR_EINVAL or RR_ENOMEM; on failure img is empty.
 */
int rr_image_init(rr_image *img, int w, int h);
/* Frees pixels and empties the struct. Nullable: img. */
void rr_image_free(rr_image *img);

/* Seconds (or milliseconds) on the monotonic clock, from an arbitrary origin: for measuring
 * durations and timing lines only, never for anything written into results. */
double rr_clock_s(void);
double rr_clock_ms(void);

/* Writes v as the shortest of %.15g, %.16g, %.17g that reads back (strtod) as exactly v, so a
 * value printed this way and read again is the same double. Returns the length (truncated to n-1).
 */
int rr_format_double(char *buf, size_t n, double v);

/* Program version string, e.g. "0.1.0". */
const char *rr_version(void);

/* Broken contracts (NULL, size mismatch) abort in every build with expression, file and line.
 * Never used for bad input. */
void rr_assert_fail(const char *expr, const char *file, int line);
#define RR_ASSERT(e) ((e) ? (void)0 : rr_assert_fail(#e, __FILE__, __LINE__))

/* The running extremes of a run's statistics (sim_metrics.c, cycles.c): fmax and fmin of a running
 * value acc (never NaN) and x, inline (libm's are calls, ten of them at every step). A NaN x
 * leaves acc, and x wins a tie, as glibc's fmax and fmin on x86-64 do, so the results are theirs.
 */
static inline double rr_run_max(double acc, double x) { return acc > x || isnan(x) ? acc : x; }
static inline double rr_run_min(double acc, double x) { return acc < x || isnan(x) ? acc : x; }

#define RR_PI 3.14159265358979323846
#define RR_G 9.81 /* gravity, m/s^2 (the paper's value) */
#define RR_DEG (RR_PI / 180.0)

/* Angles shown to people (HUD, key frames, figures): radians inside, degrees or radians on
 * screen as render.angles says (deg = 1 degrees, 0 radians). rr_angle_scale is the factor from
 * radians (180/pi or 1), rr_angle_unit the unit's name ("deg" or "rad"). The one rad -> deg. */
double rr_angle_scale(int deg);
const char *rr_angle_unit(int deg);

#ifdef __cplusplus
}
#endif
#endif
