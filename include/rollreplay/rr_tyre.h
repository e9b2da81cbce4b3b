/* rr_tyre.h - Pacejka Magic Formula tyre (pure lateral slip) from TNO/ADAMS .tir property files.
 *
 * Source: H.B. Pacejka, "Tire and Vehicle Dynamics" (3rd ed., 2012), ch. 4, MF 6.1 equations
 * (4.E19-4.E30, 4.E31-4.E49 for Mz); MF 5.2 / PAC2002 as in the TNO MF-Tyre 5.2 documentation.
 * FITTYP 6 or 21 -> MF 5.2; 61 or 62 -> MF 6.1; absent with PROPERTY_FILE_FORMAT='PAC2002' ->
 * MF 5.2. The exact equation forms used (and where they differ from the book) are listed at the
 * top of src/sim/sim_tyre_mf.c.
 *
 * Axes and signs: TNO / ISO-W, as the .tir files are fitted (x forward in the wheel plane, y left,
 * z up; slip angle alpha positive when the contact point slides to +y, i.e. tan(alpha) = Vcy/|Vcx|;
 * inclination gamma positive about +x, top of the wheel toward -y). With PKY1 < 0 a positive alpha
 * gives a negative Fy, and with a positive pneumatic trail a positive Mz (Mz = -t Fy + Mzr).
 * The formula takes alpha* = tan(alpha) sgn(vx) (the book's alpha*), see rr_tyre_mf_eval.
 *
 * The one place where vehicle quantities become tyre inputs (left/right mirroring, road-referenced
 * roll camber) is rr_tyre_eval_mounted().
 */
#ifndef RR_TYRE_H
#define RR_TYRE_H

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every coefficient the lateral force and aligning moment equations use, named after the .tir
 * keys. X(name, default_kind) with default_kind: REQ = required by both equation sets (missing is
 * an error), REQ61 = required by the MF 6.1 equations only (0 and unused for MF 5.2), ZERO = the
 * standard's default of 0 when absent, ONE = scaling factor, 1 when absent.
 * Notes: INFLPRES absent -> INFLPRES = NOMPRES (no pressure effect); NOMPRES absent or 0 -> the
 * pressure terms (PPY*, PPZ*) are off. LONGVL is only used with LMUV (slip-speed friction
 * decay). */
// clang-format off
#define RR_TYRE_PARAMS(X)                                                                          \
    /* model / dimensions / vertical */                                                           \
    X(FNOMIN, REQ) X(UNLOADED_RADIUS, REQ) X(VERTICAL_STIFFNESS, ZERO) X(LONGVL, ZERO)             \
    X(NOMPRES, ZERO) X(INFLPRES, ZERO) X(WIDTH, ZERO)                                              \
    /* scaling */                                                                                 \
    X(LFZO, ONE) X(LCY, ONE) X(LMUY, ONE) X(LEY, ONE) X(LKY, ONE) X(LKYC, ONE) X(LKZC, ONE)        \
    X(LHY, ONE) X(LVY, ONE) X(LGAY, ONE) X(LTR, ONE) X(LRES, ONE) X(LGAZ, ONE) X(LMUV, ZERO)       \
    /* lateral */                                                                                 \
    X(PCY1, REQ) X(PDY1, REQ) X(PDY2, ZERO) X(PDY3, ZERO) X(PEY1, REQ) X(PEY2, ZERO)               \
    X(PEY3, ZERO) X(PEY4, ZERO) X(PEY5, ZERO) X(PKY1, REQ) X(PKY2, REQ) X(PKY3, ZERO)              \
    X(PKY4, REQ61) X(PKY5, ZERO) X(PKY6, ZERO) X(PKY7, ZERO) X(PHY1, ZERO) X(PHY2, ZERO)           \
    X(PHY3, ZERO) X(PVY1, ZERO) X(PVY2, ZERO) X(PVY3, ZERO) X(PVY4, ZERO) X(PPY1, ZERO)            \
    X(PPY2, ZERO) X(PPY3, ZERO) X(PPY4, ZERO) X(PPY5, ZERO)                                        \
    /* aligning */                                                                                \
    X(QBZ1, REQ) X(QBZ2, ZERO) X(QBZ3, ZERO) X(QBZ4, ZERO) X(QBZ5, ZERO) X(QBZ9, ZERO)             \
    X(QBZ10, ZERO) X(QCZ1, REQ) X(QDZ1, REQ) X(QDZ2, ZERO) X(QDZ3, ZERO) X(QDZ4, ZERO)             \
    X(QDZ6, ZERO) X(QDZ7, ZERO) X(QDZ8, ZERO) X(QDZ9, ZERO) X(QDZ10, ZERO) X(QDZ11, ZERO)          \
    X(QEZ1, ZERO) X(QEZ2, ZERO) X(QEZ3, ZERO) X(QEZ4, ZERO) X(QEZ5, ZERO) X(QHZ1, ZERO)            \
    X(QHZ2, ZERO) X(QHZ3, ZERO) X(QHZ4, ZERO) X(PPZ1, ZERO) X(PPZ2, ZERO)
// clang-format on

#define RR_TYRE_PARAM_ENUM_(name, kind) RR_TP_##name,
enum { RR_TYRE_PARAMS(RR_TYRE_PARAM_ENUM_) RR_TYRE_NPARAM };
#undef RR_TYRE_PARAM_ENUM_

/* Tyre property set. Fields are named after the .tir keys; present[] says which ones the file
 * (or an override) gave; absent ones hold the standard default (see RR_TYRE_PARAMS). */
typedef struct rr_tyre_params {
#define RR_TYRE_PARAM_FIELD_(name, kind) double name;
    RR_TYRE_PARAMS(RR_TYRE_PARAM_FIELD_)
#undef RR_TYRE_PARAM_FIELD_
    int fittyp;     /* FITTYP as read (6, 21, 61, 62), or 6 when inferred from PAC2002 */
    int mf_version; /* 52 or 61: which equation set */
    int side;       /* TYRESIDE of the fit: +1 left, -1 right */
    unsigned char present[RR_TYRE_NPARAM];
    char source[512]; /* file it came from */
} rr_tyre_params;

/* Slip state of one tyre in tyre (ISO-W) axes. kappa is accepted but this model is pure lateral. */
typedef struct rr_tyre_slip {
    double kappa; /* longitudinal slip (unused: pure lateral slip, kappa = 0) */
    double alpha; /* slip angle, rad (the formula uses tan(alpha)) */
    double gamma; /* inclination angle, rad */
    double fz;    /* normal load, N (>= 0; 0 gives zero forces) */
    double vx;    /* forward speed of the wheel centre, m/s */
} rr_tyre_slip;

typedef struct rr_tyre_force {
    double fx, fy, mz; /* N, N, N m in tyre axes */
} rr_tyre_force;

/* Fills p with the standard defaults: every coefficient 0, every scaling factor (ONE) 1,
 * present[] all 0, fittyp 0, mf_version 61, side +1 (left), source "". */
void rr_tyre_params_init(rr_tyre_params *p);

/* Sets one coefficient by its .tir key name (e.g. "LFZO", case-insensitive) and marks it present.
 * Returns RR_OK, RR_EINVAL for a non-finite value (p unchanged), or RR_ENOTFOUND for a name this
 * model does not use. */
int rr_tyre_param_set(rr_tyre_params *p, const char *key, double value);
/* Reads one coefficient by key name. Returns RR_OK or RR_ENOTFOUND. */
int rr_tyre_param_get(const rr_tyre_params *p, const char *key, double *value);
/* Name of parameter index i (0..RR_TYRE_NPARAM-1). */
const char *rr_tyre_param_name(int i);

/* Evaluates the Magic Formula in the fitted tyre's own axes (no mirroring), pure lateral slip
 * (s->kappa is ignored; f->fx = 0). Uses alpha* = tan(alpha) sgn(vx) and, for MF 6.1,
 * gamma* = sin(gamma). vx enters only through sgn(vx) and cos'(alpha) = vx / (|Vc| + eps) in Mz;
 * vx = 0 gives finite forces (Mz = 0). Never fails: fz <= 0 (or NaN) gives zero forces.
 * Pure, no allocation, no string work. */
void rr_tyre_mf_eval(const rr_tyre_params *p, const rr_tyre_slip *s, rr_tyre_force *f);

/* Evaluates a tyre mounted on a vehicle side (+1 left wheel, -1 right wheel): alpha in the ISO-W
 * axes of that wheel (x forward along the wheel heading, y left, z up: the vehicle's axes turned
 * by the steer angle), gamma the road-referenced inclination about the vehicle's +x axis (the
 * same sign as ISO-W gamma for a wheel whose axes coincide with the vehicle's, so for roll camber
 * pass gamma = C_gamma * phi for every wheel, left and right alike). When the mounting side
 * differs from the fit's TYRESIDE, the tyre is mirrored about its x-z plane:
 * (fy, mz)(alpha, gamma) = -(fy, mz)_fit(-alpha, -gamma); fx is unchanged. Forces come back in
 * that wheel's ISO-W axes (fy along its y, mz about z). */
void rr_tyre_eval_mounted(const rr_tyre_params *p, int vehicle_side, double alpha, double gamma,
                          double fz, double vx, rr_tyre_force *f);

/* Cornering stiffness dFy/dalpha at alpha = 0, gamma = 0, vx > 0 and load fz, in the fit's axes
 * (negative for PKY1 < 0), from the analytic slope of the Magic Formula at alpha_y = SHy. For a
 * file without shifts it equals Kya = By Cy Dy. fz <= 0 gives 0. */
double rr_tyre_cornering_stiffness(const rr_tyre_params *p, double fz);

/* Per-parameter-set constants of the Magic Formula, filled by rr_tyre_prepare: the products of
 * coefficients that do not depend on load or slip, and the switches for exact shortcuts (which
 * never change a result beyond rounding). It points to the parameter set it was prepared from and
 * is valid while that set is alive and unchanged: prepare again after rr_tyre_param_set,
 * rr_tir_load or any direct write to a field. rr_tyre_mf_eval prepares one on the stack per call;
 * callers that evaluate one tyre many times (the simulator) prepare once. */
typedef struct rr_tyre_prep {
    const rr_tyre_params *p;
    int ok;         /* LFZO FNOMIN > 0 (otherwise every force is 0) */
    int fast;       /* 1: exact identities and the fast atan/sin/cos (see sim_tyre_mf.c); 0: every
                       term as written with libm (the reference path, for tests) */
    int pky4_two;   /* PKY4 == 2 (MF 5.2: always): sin(2 atan x) = 2x / (1 + x^2) */
    int kya_gfree;  /* MF 6.1 PKY5 == 0: the sin(PKY4 atan(...)) part of Kya is gamma-free */
    double fz0p;    /* Fz0' = LFZO FNOMIN */
    double dpi;     /* (INFLPRES - NOMPRES) / NOMPRES, 0 without NOMPRES */
    double pky4;    /* PKY4 (MF 5.2: 2) */
    double kya_c;   /* 6.1: PKY1 Fz0' (1 + PPY1 dpi) LKY; 5.2: PKY1 FNOMIN LFZO LKY */
    double kya_den; /* 6.1: (1 + PPY2 dpi) Fz0'; 5.2: PKY2 Fz0' */
    double kyg0_c;  /* 6.1: (1 + PPY5 dpi) LKYC */
    double cy;      /* PCY1 LCY */
    double mu_p;    /* 6.1: 1 + PPY3 dpi + PPY4 dpi^2; 5.2: 1 */
    double dt_c;    /* 6.1: (1 - PPZ1 dpi) R0 / Fz0' LTR; 5.2: R0 / FNOMIN LTR */
    double dr_p;    /* 6.1: 1 + PPZ2 dpi */
    double v0;      /* LONGVL, or 1 when absent (LMUV slip-speed decay) */
    /* lean = 1 (fast MF 6.1 only): the zero groups of a sparse file are skipped with the same
     * results (sim_tyre_mf.c, axle_lean): no LMUV, PKY3, PKY5, PDY3, PEY1-2, PHY1-2, PVY1-4,
     * QHZ1-4, QBZ2-5, QBZ10, QEZ1-3, QDZ2-4, and PKY4 = 2. Both wheels of an axle then share
     * the trail's cos(QCZ1 atan(Bt alpha*)) and cos'alpha. Tests clear it to compare. */
    int lean;
    double kden0;  /* (PKY2 + PKY5 0) kya_den: Kya's load shape is sin(2 atan(Fz / kden0)) */
    double bt_c;   /* lean: Bt = QBZ1 LKY / (LMUY + eps sgn LMUY) */
    double br_c;   /* lean: Br = QBZ9 LKY / (LMUY + eps sgn LMUY) */
    int dr_lean;   /* QDZ6, QDZ7, QDZ9, QDZ10, QDZ11 all 0: Dr needs only QDZ8 */
    double qdz8_p; /* QDZ8 (1 + PPZ2 dpi) */
    double dr_a0;  /* 0 LRES: the zero QDZ6/QDZ7 term, kept for the sign of a zero Dr */
} rr_tyre_prep;

/* Fills c for p (which must stay alive and unchanged while c is used). */
void rr_tyre_prepare(const rr_tyre_params *p, rr_tyre_prep *c);
/* rr_tyre_mf_eval and rr_tyre_eval_mounted with a prepared parameter set: same results. */
void rr_tyre_mf_eval_prep(const rr_tyre_prep *c, const rr_tyre_slip *s, rr_tyre_force *f);
void rr_tyre_eval_mounted_prep(const rr_tyre_prep *c, int vehicle_side, double alpha, double gamma,
                               double fz, double vx, rr_tyre_force *f);
/* Both wheels of an axle at the same vehicle-axes alpha and gamma (the paper's slip formula):
 * f[0] = rr_tyre_eval_mounted_prep(c, +1, alpha, gamma, fz[0], vx), f[1] the same with side -1,
 * bit for bit, with tan(alpha) and sin(gamma) taken once. */
void rr_tyre_eval_axle_prep(const rr_tyre_prep *c, double alpha, double gamma, const double fz[2],
                            double vx, rr_tyre_force f[2]);
/* Both axles of a vehicle for rr_tyre_eval_axles_prep: the two prepared sets (which must outlive
 * it) and, when both are lean, their constants laid out per wheel (front left, front right, rear
 * left, rear right; private to sim_tyre_mf.c). */
#define RR_TYRE_AXLES_NK 32
typedef struct rr_tyre_axles_prep {
    const rr_tyre_prep *front, *rear;
    int lean;    /* both sets lean and fast: the four wheels side by side */
    int dr_mode; /* 0: both sets dr_lean, 1: not */
    double k[RR_TYRE_AXLES_NK][4];
} rr_tyre_axles_prep;
void rr_tyre_prepare_axles(const rr_tyre_prep *front, const rr_tyre_prep *rear,
                           rr_tyre_axles_prep *a);
/* Both axles (front: wheels 0, 1; rear: 2, 3), each at its own alpha and gamma: the same bits as
 * rr_tyre_eval_axle_prep(front, alpha[0], gamma[0], fz, vx, f) and (rear, alpha[1], gamma[1],
 * fz + 2, vx, f + 2). */
void rr_tyre_eval_axles_prep(const rr_tyre_axles_prep *a, const double alpha[2],
                             const double gamma[2], const double fz[4], double vx,
                             rr_tyre_force f[4]);
/* rr_tyre_eval_axles_prep (the same bits in f) and the derivatives of each wheel's Fy and Mz with
 * respect to its own load, dfy[k] = dFy_k/dFz_k (N/N) and dmz[k] = dMz_k/dFz_k (Nm/N), by the
 * chain rule (0 for an unloaded wheel). Returns 1, or 0 with nothing written where the four-lane
 * path does not apply (sets that are not both lean, or an input outside its fast range): the
 * caller then differentiates otherwise. */
int rr_tyre_eval_axles_dfz(const rr_tyre_axles_prep *a, const double alpha[2],
                           const double gamma[2], const double fz[4], double vx, rr_tyre_force f[4],
                           double dfy[4], double dmz[4]);

#ifdef __cplusplus
}
#endif
#endif
