/* rr_rules.h - the domain rules every layer applies alike, each in one home: the RCF zones of the
 * gauge, the NHTSA two-wheel lift, the ladder of rollover states with its one table of names,
 * words and colours, and the phases of a trajectory row (docs/rollover.md). No physics state, no
 * drawing: the simulator, the view, the HUD, the key frames and the summaries call these.
 * Conventions: rr_common.h (SI, wheels 1 LF, 2 RF, 3 LR, 4 RR -> index 0..3).
 */
#ifndef RR_RULES_H
#define RR_RULES_H

#include <math.h>

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define RR_TWO_WHEEL_LIFT_GAP 0.0508 /* m, NHTSA 2 in */

/* The one ladder of states, mildest first (docs/rollover.md). At each instant the state is the
 * highest rung that applies; every output (HUD, gauge, key frames, frames.csv, summary.json, CLI)
 * takes its name, words and colour from this table.
 * X(id, name, short words, long words, sRGB colour r, g, b) */
#define RR_ROLL_STATES(X)                                                                          \
    X(SAFE, "safe", "SAFE", "safe", 0.16, 0.74, 0.36)                                              \
    X(MARGINAL, "marginal", "MARGINAL", "marginal: RCF below a quarter of its static value", 0.98, \
      0.68, 0.12)                                                                                  \
    X(RCF_BELOW_ZERO, "rcf_below_zero", "RCF < 0",                                                 \
      "RCF < 0 \xe2\x80\x94 rollover criterion (eq. 28)", 0.90, 0.16, 0.14)                        \
    X(WHEEL_LIFT, "wheel_lift", "WHEEL LIFT", "wheel lift: a wheel off the road (Fz = 0)", 1.00,   \
      0.55, 0.10)                                                                                  \
    X(TWO_WHEEL_LIFT, "two_wheel_lift", "TWO-WHEEL LIFT",                                          \
      "two-wheel lift: both wheels of one side >= 50.8 mm up (NHTSA)", 0.96, 0.42, 0.08)           \
    X(TIPPING, "tipping", "TIPPING", "tipping: on two wheels, roll growing to the tip-over", 0.82, \
      0.10, 0.50)                                                                                  \
    X(ROLLED_OVER, "rolled_over", "ROLLED OVER",                                                   \
      "rolled over: the CG passed over the outer wheels", 0.66, 0.02, 0.10)

#define RR_RS_ENUM_(id, name, word, words, r, g, b) RR_RS_##id,
typedef enum rr_roll_state { RR_ROLL_STATES(RR_RS_ENUM_) RR_RS_COUNT } rr_roll_state;
#undef RR_RS_ENUM_

/* Name ("rcf_below_zero"), short words ("RCF < 0"), long words and colour of a state; "unknown",
 * "NO DATA" and grey for a value outside the ladder. */
const char *rr_roll_state_name(int state);
const char *rr_roll_state_word(int state);
const char *rr_roll_state_words(int state);
void rr_roll_state_rgb(int state, double rgb[3]);
/* The colours that tell two runs apart, sRGB 0..1, for every output (3-D view, HUD, strip chart,
 * legends): run 0 the main run (the default body paint as it appears), run 1 a ghost run
 * (Okabe-Ito yellow: far from the blue paint in lightness and hue for normal vision and for
 * protanopia, deuteranopia and tritanopia alike; test_hud checks the CIELAB distances). */
void rr_run_rgb(int run, double rgb[3]);
/* Parses a state name; returns -1 if unknown. */
int rr_roll_state_find(const char *name);

/* The rollover criterion function, eq. 28 (SPEC.md section 5), the one formula the simulator's
 * rr_rcf and the trajectory reader's derivation for imports both evaluate:
 *   RCF = g [(tf + tr)/2 - hs |phi|] - |ay| (hs + hra + cg_rise) - Ixx |phidd| / ms
 * (m^2/s^2; ms > 0; Ixx = 0 leaves the inertia term out). */
static inline double rr_rcf_eq28(double tf, double tr, double hs, double hra, double Ixx, double ms,
                                 double phi, double ay, double cg_rise, double phidd) {
    return RR_G * (0.5 * (tf + tr) - hs * fabs(phi)) - fabs(ay) * (hs + hra + cg_rise) -
           Ixx * fabs(phidd) / ms;
}

/* RCF zone of the gauge: 0 safe, 1 marginal (RCF < 0.25 rcf_static), 2 below zero; -1 when rcf is
 * NAN. The one home of the marginal threshold. */
int rr_rcf_zone(double rcf, double rcf_static);
/* Two-wheel lift (NHTSA, SPEC 5): +1 when both left wheels (1, 3) are off the road by at least
 * RR_TWO_WHEEL_LIFT_GAP, -1 for both right wheels (2, 4), 0 otherwise (NAN gaps count as 0). */
int rr_two_wheel_side(const double gap[4]);
/* The state at one instant from what a trajectory row holds: RCF and its static value, the lift
 * flags and gaps (nullable: no lift information), and the latched events (tipping: inside the
 * tipping interval; rolled_over: at or after the tip-over). */
rr_roll_state rr_roll_state_eval(double rcf, double rcf_static, const int *lifted,
                                 const double *gap, int tipping, int rolled_over);

/* ---------------------------------------------------------------- per-cycle statistics */
#define RR_MAX_CYCLES 64

/* Statistics of one steering cycle of a sine run (paper figures 24-31), one definition for the
 * simulator (summary.json) and the figures (recomputed from a trajectory). Cycle k (1-based)
 * spans [t0, t1] = [t_start + (k-1) T, t_start + k T], T the steer period, t_start the steer's
 * first zero crossing in its direction; a sample exactly on a boundary belongs to the earlier
 * cycle. min / max over the samples of the cycle. Lag: from the steer's zero crossing at the
 * cycle's mid-point t0 + T/2 (where it turns back through zero) to the lateral acceleration's
 * next zero crossing the same way (linear between samples), within one period; for
 * ay = A sin(w (t - t0) - p) it is p / w. The mid-cycle crossing, not the one at t0: at the first
 * cycle's t0 the vehicle leaves rest and ay has no crossing to lag by. NAN when ay does not cross
 * in that period. */
typedef struct rr_cycle_stats {
    int index; /* 1-based cycle number */
    double t0, t1;
    double min_rcf, max_abs_ay, max_cg_rise, max_abs_phi, max_abs_phidd;
    double lag_s;      /* s, see above; NAN if none */
    int after_spinout; /* the cycle ends after spin-out */
} rr_cycle_stats;

/* Running state of rr_cycles_feed. */
typedef struct rr_cycle_acc {
    double t_start, period, dir; /* window origin and length, s; steer direction +1 / -1 */
    int n;                       /* number of cycles */
    double last_t, last_ay;      /* the previous sample (NAN before the first) */
} rr_cycle_acc;

/* Starts n cycles (at most RR_MAX_CYCLES) of period T from t_start for a steer that first turns
 * the way of direction (+1 left, -1 right): fills c[0..n-1] with their windows. Returns n. */
int rr_cycles_init(rr_cycle_acc *a, rr_cycle_stats *c, int n, double t_start, double period,
                   int direction);
/* Feeds one sample (times increasing); samples outside every cycle are ignored. NAN values leave
 * their statistic alone. */
void rr_cycles_feed(rr_cycle_acc *a, rr_cycle_stats *c, double t, double rcf, double ay,
                    double cg_rise, double phi, double phidd);
/* Closes the cycles: statistics that saw no sample become NAN; after_spinout for cycles ending
 * after t_spinout (NAN: none). */
void rr_cycles_finish(const rr_cycle_acc *a, rr_cycle_stats *c, double t_spinout);

/* Phase of a trajectory row (channel "phase"): the 9-DOF model, the roll-plane continuation while
 * it tips, at rest on its side. */
typedef enum rr_phase { RR_PHASE_MODEL = 0, RR_PHASE_TIP = 1, RR_PHASE_REST = 2 } rr_phase;
const char *rr_phase_name(int phase);

#ifdef __cplusplus
}
#endif
#endif
