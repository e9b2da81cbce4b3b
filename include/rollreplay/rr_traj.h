/* rr_traj.h - trajectories: the contract between simulator, renderer, figures and comparer.
 *
 * One list of channels (RR_TRAJ_CHANNELS) feeds the CSV writer and reader (io_traj.c), the
 * renderer's HUD and the tests. A CSV header name is "<name>_<unit>" (e.g. "phi_rad", "fz1_n").
 * Storage is column-major: col[channel][row]. Conventions: rr_common.h (SI, ISO 8855).
 */
#ifndef RR_TRAJ_H
#define RR_TRAJ_H

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, unit, doc). Units as written in the header: s, rad, m, mps, radps, radps2, mps2, n, nm,
 * m2ps2, 1 (dimensionless or flag). */
#define RR_TRAJ_CHANNELS(X)                                                                        \
    X(t, s, "time")                                                                                \
    X(swa, rad, "hand-wheel angle")                                                                \
    X(delta1, rad, "road-wheel steer, left front")                                                 \
    X(delta2, rad, "road-wheel steer, right front")                                                \
    X(delta3, rad, "road-wheel steer, left rear (roll steer)")                                     \
    X(delta4, rad, "road-wheel steer, right rear (roll steer)")                                    \
    X(x, m, "path x of the origin in the world (ground below the CG at rest)")                     \
    X(y, m, "path y of the origin in the world")                                                   \
    X(psi, rad, "yaw angle")                                                                       \
    X(v, mps, "lateral velocity of the origin, vehicle axes")                                      \
    X(r, radps, "yaw rate")                                                                        \
    X(beta, rad, "body slip angle atan(v/u0)")                                                     \
    X(phi, rad, "roll angle of the sprung mass (positive: right side down)")                       \
    X(p, radps, "roll rate")                                                                       \
    X(phidd, radps2, "roll acceleration")                                                          \
    X(theta, rad, "pitch angle (positive: nose down)")                                             \
    X(q, radps, "pitch rate")                                                                      \
    X(zs, m, "heave of the roll-axis pivot from rest (up)")                                        \
    X(cgrise, m, "upward displacement of the sprung CG")                                           \
    X(zu1, m, "unsprung vertical displacement from rest, left front")                              \
    X(zu2, m, "unsprung vertical displacement from rest, right front")                             \
    X(zu3, m, "unsprung vertical displacement from rest, left rear")                               \
    X(zu4, m, "unsprung vertical displacement from rest, right rear")                              \
    X(ay, mps2, "lateral acceleration of the sprung CG, vehicle y axis")                           \
    X(fz1, n, "tyre normal load, left front")                                                      \
    X(fz2, n, "tyre normal load, right front")                                                     \
    X(fz3, n, "tyre normal load, left rear")                                                       \
    X(fz4, n, "tyre normal load, right rear")                                                      \
    X(fy1, n, "tyre lateral force (wheel axes), left front")                                       \
    X(fy2, n, "tyre lateral force (wheel axes), right front")                                      \
    X(fy3, n, "tyre lateral force (wheel axes), left rear")                                        \
    X(fy4, n, "tyre lateral force (wheel axes), right rear")                                       \
    X(mz1, nm, "tyre aligning moment, left front")                                                 \
    X(mz2, nm, "tyre aligning moment, right front")                                                \
    X(mz3, nm, "tyre aligning moment, left rear")                                                  \
    X(mz4, nm, "tyre aligning moment, right rear")                                                 \
    X(alpha1, rad, "slip angle, left front")                                                       \
    X(alpha2, rad, "slip angle, right front")                                                      \
    X(alpha3, rad, "slip angle, left rear")                                                        \
    X(alpha4, rad, "slip angle, right rear")                                                       \
    X(gamma1, rad, "inclination angle (road-referenced, about +x), left front")                    \
    X(gamma2, rad, "inclination angle, right front")                                               \
    X(gamma3, rad, "inclination angle, left rear")                                                 \
    X(gamma4, rad, "inclination angle, right rear")                                                \
    X(gap1, m, "gap between tyre and road while lifted, left front")                               \
    X(gap2, m, "gap between tyre and road while lifted, right front")                              \
    X(gap3, m, "gap between tyre and road while lifted, left rear")                                \
    X(gap4, m, "gap between tyre and road while lifted, right rear")                               \
    X(lift1, 1, "wheel lifted (Fz = 0), left front")                                               \
    X(lift2, 1, "wheel lifted, right front")                                                       \
    X(lift3, 1, "wheel lifted, left rear")                                                         \
    X(lift4, 1, "wheel lifted, right rear")                                                        \
    X(ltrf, 1, "load transfer ratio, front axle (right - left)/(right + left)")                    \
    X(ltrr, 1, "load transfer ratio, rear axle")                                                   \
    X(ltr, 1, "load transfer ratio, whole vehicle")                                                \
    X(rcf, m2ps2, "rollover critical factor, eq. 28")                                              \
    X(spun, 1, "1 after spin-out (|beta| > limit): state no longer physical")                      \
    X(phase, 1, "0 the 9-DOF model, 1 roll-plane continuation tipping, 2 at rest on its side")     \
    X(state, 1, "rollover state, rr_roll_state: 0 safe ... 6 rolled_over (docs/rollover.md)")      \
    X(tilt, rad, "continuation: roll of the whole vehicle about the outer contact line, else 0")

#define RR_TRAJ_ENUM_(name, unit, doc) RR_CH_##name,
typedef enum rr_channel { RR_TRAJ_CHANNELS(RR_TRAJ_ENUM_) RR_TRAJ_NCH } rr_channel;
#undef RR_TRAJ_ENUM_

#define RR_TRAJ_FORMAT_VERSION 1
#define RR_TRAJ_MAX_META 64

/* The trajectory metadata keys ("# key = value" lines of trajectory.csv), listed once.
 * X(name, type, unit, default, doc). type: NUM (a number, written %.9g), INT (an integer), STR
 * (text). unit: as for channels (1: dimensionless or none). default: what a reader assumes when a
 * trajectory lacks the key (NAN or "": nothing can be assumed). The geometry keys default to the
 * paper's Table A1 vehicle (rr_vehicle_default; test_vehicle keeps the two equal). This list
 * drives the typed accessors below and the table in docs/trajectory-format.md. */
#define RR_TRAJ_META_KEYS(X)                                                                       \
    X(format, INT, 1, RR_TRAJ_FORMAT_VERSION, "trajectory file format version")                    \
    X(program, STR, 1, "", "program that wrote the file")                                          \
    X(version, STR, 1, "", "version of that program")                                              \
    X(scene, STR, 1, "", "scene name")                                                             \
    X(maneuver, STR, 1, "", "steering program: fishhook, sine, sine_dwell, step, table or none")   \
    X(integrator, STR, 1, "", "integrator: rk4 or dopri5")                                         \
    X(dt, NUM, s, NAN, "integration step (dopri5: the first step)")                                \
    X(model, STR, 1, "", "vehicle model: 9dof or 3dof")                                            \
    X(frozen_unsprung, INT, 1, 0, "1: the unsprung masses were held at rest")                      \
    X(load_path, STR, 1, "roll_axis", "tyre lateral-force load path: roll_axis or paper")          \
    X(vehicle, STR, 1, "", "vehicle name")                                                         \
    X(tyre, STR, 1, "", "front .tir file name (without its directory)")                            \
    X(u0, NUM, mps, 75.0 / 3.6, "constant forward speed (the paper's 75 km/h)")                    \
    X(a, NUM, m, 1.253, "sprung CG to front axle")                                                 \
    X(b, NUM, m, 1.508, "sprung CG to rear axle")                                                  \
    X(tf, NUM, m, 0.75, "half track, front")                                                       \
    X(tr, NUM, m, 0.75, "half track, rear")                                                        \
    X(hs, NUM, m, 0.3, "sprung CG above the roll axis")                                            \
    X(hra, NUM, m, 0.3, "roll axis above the ground")                                              \
    X(ms, NUM, kg, 1350.0, "sprung mass")                                                          \
    X(Ixx, NUM, kgm2, 380.0, "sprung-mass roll inertia about its CG")                              \
    X(ks_scale, NUM, 1, 1.0, "multiplier on the suspension stiffness")                             \
    X(tyre_radius, NUM, m, 0.3135, "unloaded tyre radius (195/65 R15 when absent)")                \
    X(kt, NUM, npm, 200000.0, "tyre vertical stiffness")                                           \
    X(steer_ratio, NUM, 1, 20.0, "hand-wheel angle / road-wheel angle")                            \
    X(c_delta_phi, NUM, 1, 0.07, "rear roll steer delta_r / phi")                                  \
    X(c_gamma, NUM, 1, 0.8, "roll camber gamma / phi")                                             \
    X(fz0_1, NUM, n, NAN, "static wheel load, left front (absent: from a, b, ms)")                 \
    X(fz0_2, NUM, n, NAN, "static wheel load, right front")                                        \
    X(fz0_3, NUM, n, NAN, "static wheel load, left rear")                                          \
    X(fz0_4, NUM, n, NAN, "static wheel load, right rear")                                         \
    X(rcf_static, NUM, m2ps2, NAN, "RCF at rest, eq. 28 (absent: g (tf + tr) / 2)")                \
    X(ssf, NUM, 1, NAN, "static stability factor (tf + tr) / (2 (hs + hra))")                      \
    X(spinout_beta, NUM, rad, NAN, "body slip beyond which the vehicle has spun out")              \
    X(after_rollover, STR, 1, "stop", "after rolling over the run stops, or tips on: stop or tip") \
    X(angles, STR, 1, "deg", "angle units shown in the HUD, key frames and figures: deg or rad")

#define RR_TRAJ_META_ENUM_(name, type, unit, def, doc) RR_META_##name,
typedef enum rr_meta_key { RR_TRAJ_META_KEYS(RR_TRAJ_META_ENUM_) RR_TRAJ_NMETA } rr_meta_key;
#undef RR_TRAJ_META_ENUM_

typedef enum rr_meta_type { RR_META_NUM, RR_META_INT, RR_META_STR } rr_meta_type;

typedef struct rr_traj_meta {
    char key[64];
    char value[256];
} rr_traj_meta;

typedef struct rr_traj {
    int nrows, cap;
    double *col[RR_TRAJ_NCH];           /* NULL for channels not present */
    unsigned char present[RR_TRAJ_NCH]; /* 1 if the channel has data */
    int nmeta;
    rr_traj_meta meta[RR_TRAJ_MAX_META];
} rr_traj;

/* Every channel name as one string literal, " t swa delta1 ...", for messages that must say
 * what the valid names are. */
#define RR_TRAJ_NAME_X_(name, unit, doc) " " #name
#define RR_TRAJ_CHANNEL_LIST RR_TRAJ_CHANNELS(RR_TRAJ_NAME_X_)

/* Channel name ("phi"), unit ("rad"), description; header name is name_unit. */
const char *rr_channel_name(int ch);
const char *rr_channel_unit(int ch);
const char *rr_channel_doc(int ch);
/* Finds a channel by name ("phi") or header name ("phi_rad"). Returns -1 if unknown. */
int rr_channel_find(const char *name);
/* 1 for flag channels (lift1..4, spun, phase, state): sampled as step functions, not interpolated.
 */
int rr_channel_is_flag(int ch);

/* Allocates room for cap rows of every channel (all marked present). Returns RR_OK/RR_ENOMEM. */
int rr_traj_init(rr_traj *tr, int cap);
/* Empty trajectory with no channels; add channels with rr_traj_add_channel. */
void rr_traj_init_empty(rr_traj *tr);
/* Allocates storage for one more channel (cap rows) and marks it present. */
int rr_traj_add_channel(rr_traj *tr, int ch);
/* Grows capacity (used by readers). */
int rr_traj_reserve(rr_traj *tr, int cap);
/* Appends one row (values for every channel; absent channels are ignored). RR_ERANGE if full. */
int rr_traj_append(rr_traj *tr, const double row[RR_TRAJ_NCH]);
/* Frees storage. Nullable: tr. */
void rr_traj_free(rr_traj *tr);

/* The metadata table: name ("u0"), unit ("mps"), description, type, default (NAN for STR keys
 * and for numbers without one; "" for STR keys without one and NULL for numeric keys). */
const char *rr_meta_name(int key);
const char *rr_meta_unit(int key);
const char *rr_meta_doc(int key);
rr_meta_type rr_meta_type_of(int key);
double rr_meta_default_num(int key);
const char *rr_meta_default_str(int key);
/* Finds a key by name. Returns -1 if it is not in the table. */
int rr_meta_find(const char *name);

/* Typed metadata. put_num writes a NUM key with %.9g and an INT key as an integer; put_str writes
 * a STR key. Return RR_OK, RR_EINVAL (wrong type, or a value that is not finite) or RR_ERANGE
 * (the metadata is full). */
int rr_traj_meta_put_num(rr_traj *tr, rr_meta_key key, double value);
int rr_traj_meta_put_str(rr_traj *tr, rr_meta_key key, const char *value);
/* Reads a NUM or INT key: 1 if the trajectory has it as a finite number (*out = it), else 0 and
 * *out = the table's default. */
int rr_traj_meta_get_num(const rr_traj *tr, rr_meta_key key, double *out);
/* Reads a STR key: the trajectory's value, else the table's default; never NULL. */
const char *rr_traj_meta_get_str(const rr_traj *tr, rr_meta_key key);
/* 1 if the trajectory asks for angles in degrees (key "angles" absent or "deg"), 0 for "rad". */
int rr_traj_angles_deg(const rr_traj *tr);

/* The raw layer under the typed accessors, for readers and for keys outside the table (an
 * imported file's own): sets / gets a metadata entry as text (value copied, truncated to 255
 * chars). set returns RR_OK or RR_ERANGE (full); get returns NULL if absent. */
int rr_traj_meta_set(rr_traj *tr, const char *key, const char *value);
const char *rr_traj_meta_get(const rr_traj *tr, const char *key);

/* Index of the last row with time <= t, or -1 if t is before the first row (binary search;
 * requires the t channel and nrows >= 1). */
int rr_traj_last_row(const rr_traj *tr, double t);

/* Number of leading rows that belong to the 9-DOF (or 3-DOF) model: all rows, unless the phase
 * channel is present and some row is in the roll-plane continuation (phase >= 0.5, written by
 * model.after_rollover: tip; docs/rollover.md). Metrics, comparisons and figure errors use only
 * these rows; figures shade the rest. 0 for an empty trajectory. */
int rr_traj_model_rows(const rr_traj *tr);

/* The not-a-number values ("nan": the trajectory's "not defined here") of the given channels
 * (all present ones when ch is NULL) over the model rows (rr_traj_model_rows: the roll-plane
 * continuation writes nan by design), in words: "phi at t = 1.2 s, ay at t = 0..0.5 s (51 rows)",
 * into out (cap bytes, truncated; "" when none). Returns the number of channels with nan. The one
 * wording of the warnings of render and figures. */
int rr_traj_nan_report(const rr_traj *tr, const int *ch, int nch, char *out, size_t cap);

/* Samples every present channel at time t (linear interpolation, flags held from the earlier
 * sample; t clamped to the first/last row). Absent channels get NAN. Requires nrows >= 1 and the
 * t channel. */
void rr_traj_sample(const rr_traj *tr, double t, double row[RR_TRAJ_NCH]);

/* Derives what a partial trajectory lacks where the physics allows it: x, y, psi from v, r and the
 * forward speed u0 (metadata "u0" or argument), swa from delta1*steer_ratio, etc. Sets
 * derived_mask[ch] = 1 for channels it filled. Returns RR_OK or RR_ENOMEM. Nullable: derived_mask.
 */
int rr_traj_derive_missing(rr_traj *tr, double u0, unsigned char derived_mask[RR_TRAJ_NCH]);

#ifdef __cplusplus
}
#endif
#endif
