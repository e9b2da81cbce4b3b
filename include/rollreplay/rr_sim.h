/* rr_sim.h - the rollover simulator: vehicle, models, maneuvers, integration and metrics.
 *
 * Conventions: see rr_common.h (SI, ISO 8855, wheels 1 LF, 2 RF, 3 LR, 4 RR -> index 0..3).
 * Models (SPEC.md section 3, Zhang, Dong & Du 2008 section 2):
 *   9-DOF: lateral v, heave zs, roll phi, pitch theta, yaw r, unsprung vertical zu1..zu4, constant
 *          forward speed u0; equations by Kane's method (sim_vehicle9.c documents the derivation).
 *   3-DOF: Segel roll-yaw model (lateral, yaw, roll), parameters derived from the same vehicle as
 *          the paper's Table A2 (sim_segel3.c).
 * Like MuJoCo's mjModel/mjData: rr_model holds constants, rr_state the evolving state.
 */
#ifndef RR_SIM_H
#define RR_SIM_H

#include "rr_common.h"
#include "rr_rules.h"
#include "rr_traj.h"
#include "rr_tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- vehicle (paper Table A1) */
typedef struct rr_vehicle {
    char name[128];
    double ms;                 /* sprung mass, kg */
    double mu[4];              /* unsprung masses, kg */
    double Ixx, Iyy, Izz, Ixz; /* sprung-mass inertia about its CG, kg m^2 (ISO axes) */
    double Izz_u;              /* yaw inertia of one unsprung mass about its own CG, kg m^2 */
    double a, b;               /* sprung CG to front / rear axle, m */
    double tf, tr;             /* half track front / rear, m */
    double hs;                 /* sprung CG above the roll axis, m */
    double hra;                /* roll axis above ground, m */
    double ks[4], cs[4];       /* suspension stiffness N/m and damping N s/m at each wheel */
    double ks_scale, cs_scale; /* multipliers on ks[] and cs[] (paper section 4: 0.6, 1.0, 1.4) */
    double kt;          /* tyre vertical stiffness, N/m (the scene's value wins over the file's) */
    double steer_ratio; /* hand wheel / road wheel */
    double c_delta_phi; /* rear roll steer, rad/rad: delta_r = c_delta_phi * phi (SPEC 3) */
    double c_gamma;     /* roll camber, rad/rad: gamma = c_gamma * phi, road-referenced */
    double tyre_radius; /* unloaded tyre radius, m; 0 = UNLOADED_RADIUS of the front .tir */
    double body_width;  /* body width (side to side), m; 0 = the shipped body's proportions */
    double body_height; /* body top above the road at rest, m; 0 = the shipped body's */
    rr_tyre_params tyre[2]; /* [0] front axle, [1] rear axle */
} rr_vehicle;

/* Fills the paper's Table A1 vehicle (SPEC 2), tyres left empty (tyre[].FNOMIN = 0) and
 * tyre_radius 0 (to be taken from the tyre file). */
void rr_vehicle_default(rr_vehicle *veh);
/* The one table of vehicle limits (sim_vehicle.c): each double field (n of them: 1, or 4 per
 * wheel) must be finite and, by kind, > 0 or >= 0. rr_vehicle_check applies it; the scene
 * loader's vehicle.* ranges and docs/scene-format.md come from it. */
typedef enum rr_vlim_kind { RR_VLIM_POS = 0, RR_VLIM_NONNEG = 1, RR_VLIM_FINITE = 2 } rr_vlim_kind;
typedef struct rr_vehicle_limit {
    const char *name; /* field name = scene key without "vehicle." */
    size_t off;       /* offsetof(rr_vehicle, field) */
    int n;            /* doubles */
    rr_vlim_kind kind;
} rr_vehicle_limit;
const rr_vehicle_limit *rr_vehicle_limits(int *n);
/* The limit of a field by name, NULL if the table has none. */
const rr_vehicle_limit *rr_vehicle_limit_find(const char *name);
/* Checks physical validity by that table, then |Ixz| < sqrt(Ixx Izz). Returns RR_OK or
 * RR_ERANGE with d->key naming the field ("mu[2]" for one wheel). Nullable: d. */
int rr_vehicle_check(const rr_vehicle *veh, rr_diag *d);

/* 3-DOF Segel parameters derived from a 9-DOF vehicle (paper Table A2). */
typedef struct rr_segel_params {
    double m, ms, mu;                  /* total, rolling (sprung) and non-rolling masses */
    double a, b;                       /* vehicle CG to front / rear axle */
    double c;                          /* sprung CG ahead of the vehicle CG */
    double e;                          /* unsprung CG behind the vehicle CG */
    double Ixx_s, Ixz_s, Izz_s, Izz_u; /* Izz_u: non-rolling mass about its own CG */
    double tw;                         /* average track width */
    double hs, hra;
    double k_roll, c_roll; /* roll stiffness N m/rad and damping N m s/rad, sum Ks t^2, Cs t^2 */
    double k_roll_front_share; /* share of roll stiffness on the front axle */
} rr_segel_params;
void rr_segel_from_vehicle(const rr_vehicle *veh, rr_segel_params *sp);

/* ---------------------------------------------------------------- model options */
typedef enum rr_model_kind { RR_MODEL_9DOF = 0, RR_MODEL_3DOF = 1 } rr_model_kind;
/* How tyre lateral forces load the wheels (SPEC 3): ROLL_AXIS (default) reacts the moment of each
 * axle's lateral force about its roll centre as a vertical couple on that axle's wheels; PAPER
 * follows the paper's eqs. 20-21 literally: tyre loads change only through the springs. */
typedef enum rr_load_path { RR_LOAD_ROLL_AXIS = 0, RR_LOAD_PAPER = 1 } rr_load_path;
/* Slip angle formula: PAPER = eqs. 26-27 (small angle), ATAN2 = per-wheel contact velocity. */
typedef enum rr_slip_formula { RR_SLIP_PAPER = 0, RR_SLIP_ATAN2 = 1 } rr_slip_formula;

/* What follows the tip-over event (docs/rollover.md): the 9-DOF model is not valid past it. STOP
 * ends the run there; TIP continues for the picture with the roll-plane rigid body about the outer
 * contact line (rr_rollplane) until the body's side meets the road, then at rest. */
typedef enum rr_after_rollover { RR_AFTER_STOP = 0, RR_AFTER_TIP = 1 } rr_after_rollover;

typedef struct rr_model_opts {
    rr_model_kind kind;
    int frozen_unsprung; /* 9-DOF: hold zu1..4 at rest (paper figs. 10-11, 16-17) */
    rr_load_path load_path;
    rr_slip_formula slip;
    int aligning_moment; /* include tyre Mz in the yaw equation (default 1) */
    double spinout_beta; /* |atan(v/u0)| beyond this is spin-out, rad (default 15 deg) */
    int stop_at_spinout; /* end the run at spin-out (default 0: keep integrating, mark it) */
    rr_after_rollover after_rollover; /* what follows the tip-over (default RR_AFTER_STOP) */
} rr_model_opts;
void rr_model_opts_default(rr_model_opts *o);

/* ---------------------------------------------------------------- maneuvers (SPEC 4) */
typedef enum rr_maneuver_kind {
    RR_MAN_FISHHOOK = 0,
    RR_MAN_SINE = 1,
    RR_MAN_SINE_DWELL = 2,
    RR_MAN_STEP = 3,
    RR_MAN_TABLE = 4,
    RR_MAN_NONE = 5 /* straight ahead, zero steer */
} rr_maneuver_kind;

typedef struct rr_maneuver {
    rr_maneuver_kind kind;
    double start_s;                  /* time the steering begins */
    double amplitude_rad;            /* hand-wheel amplitude A */
    double rate_radps;               /* ramp rate for fishhook and step (720 deg/s) */
    double dwell_s;                  /* fishhook T1 (0.25 s) or sine-with-dwell dwell (0.5 s) */
    double hold_s;                   /* fishhook: hold after the countersteer (3 s) */
    int roll_rate_feedback;          /* fishhook: countersteer when the roll rate falls to ... */
    double feedback_roll_rate_radps; /* ... this (1.5 deg/s) */
    double frequency_hz;             /* sine, sine with dwell */
    int cycles;                      /* sine: whole cycles */
    int direction;                   /* +1 first steer to the left, -1 to the right */
    /* table (hand-wheel angle vs time, linear between points, held after the last) */
    int n_table;
    double *table_t, *table_swa; /* owned by whoever filled them (rr_scene) */
} rr_maneuver;

/* A maneuver's parameters are inputs only (const everywhere): what changes during a run, the
 * feedback fishhook's countersteer, lives in an rr_steer beside it. */
void rr_maneuver_default(rr_maneuver *m, rr_maneuver_kind kind);
/* Hand-wheel angle at time t, rad: the open-loop program (a feedback fishhook that has not been
 * triggered holds +A; rr_steer_eval follows the trigger). */
double rr_maneuver_eval(const rr_maneuver *m, double t);
/* Next kink (ramp start or end) strictly after t, or INFINITY, of the open-loop program. */
double rr_maneuver_next_breakpoint(const rr_maneuver *m, double t);
/* Time the steering program ends (back to its final value), or the table's last time. */
double rr_maneuver_end_time(const rr_maneuver *m);
const char *rr_maneuver_kind_name(rr_maneuver_kind k);
/* Checks parameters. Returns RR_OK or RR_ERANGE with d->key set. Nullable: d. */
int rr_maneuver_check(const rr_maneuver *m, rr_diag *d);

/* One run's steering: the maneuver (not owned, unchanged) and its run-time state. */
typedef struct rr_steer {
    const rr_maneuver *man;
    double t_counter; /* feedback fishhook: countersteer start, INFINITY until triggered */
    int fb_armed;     /* feedback fishhook: the roll rate has risen above the threshold */
} rr_steer;
/* Starts a run of man (nothing triggered yet). */
void rr_steer_start(rr_steer *s, const rr_maneuver *man);
/* Hand-wheel angle at time t, rad, with the countersteer where the feedback put it. */
double rr_steer_eval(const rr_steer *s, double t);
/* Next kink strictly after t, or INFINITY. Steps land exactly on these. */
double rr_steer_next_breakpoint(const rr_steer *s, double t);
/* Feeds the roll rate at the end of each step; the feedback fishhook triggers from it.
 * Returns 1 when the countersteer was triggered by this call, else 0 (an event, not a status). */
int rr_steer_observe(rr_steer *s, double t, double roll_rate);

/* ---------------------------------------------------------------- state */
/* Integrated state vector layout (both models use the same layout; the 3-DOF leaves heave, pitch
 * and unsprung entries at zero). */
enum {
    RR_S_X = 0,
    RR_S_Y,
    RR_S_PSI, /* path of the origin (ground below the CG at rest), yaw */
    RR_S_V,
    RR_S_R, /* lateral velocity of the origin in vehicle axes, yaw rate */
    RR_S_ZS,
    RR_S_W, /* heave of the roll-axis pivot and its rate */
    RR_S_PHI,
    RR_S_P, /* roll and roll rate (p = dphi/dt) */
    RR_S_THETA,
    RR_S_Q,                /* pitch and pitch rate (q = dtheta/dt) */
    RR_S_ZU,               /* zu1..4: unsprung vertical displacement from rest */
    RR_S_WU = RR_S_ZU + 4, /* their rates */
    RR_NSTATE = RR_S_WU + 4
};

typedef struct rr_state {
    double t;
    double s[RR_NSTATE];
} rr_state;

/* Everything derived from a state and input (what the trajectory records beyond the state). */
typedef struct rr_outputs {
    double swa;      /* hand-wheel angle */
    double delta[4]; /* road-wheel steer per wheel */
    double ay;       /* sprung CG lateral acceleration (vehicle y axis) */
    double phidd;    /* roll acceleration */
    double beta;     /* body slip angle atan(v/u0) */
    double cg_rise;  /* upward displacement of the sprung CG */
    double fz[4], fy[4], mz[4], alpha[4], gamma[4];
    double gap[4]; /* rise of the contact point above the road while lifted (else 0) */
    int lifted[4];
    double ltr_f, ltr_r, ltr;
    double rcf;
} rr_outputs;

/* The full simulation model: vehicle, options and speed. */
typedef struct rr_model {
    rr_vehicle veh;
    rr_model_opts opts;
    double u0; /* forward speed, m/s */
} rr_model;

/* Static equilibrium at rest (all zero except the path), t = 0. */
void rr_state_init_static(const rr_model *m, rr_state *st);

/* Static per-wheel loads at rest, N. */
void rr_static_loads(const rr_model *m, double fz0[4]);

/* Time derivative of the state for hand-wheel angle swa. Fills out (nullable) with the derived
 * quantities. Returns RR_OK or RR_ENONFINITE (ds then undefined). No allocation. A function of
 * its arguments: the frozen 9-DOF and 3-DOF tyre loads are solved from a cold start, whereas
 * rr_simulate starts each solve from the run's previous ones, so the two agree within the
 * solve's tolerance (1e-12 of the axle load), not bit for bit. */
int rr_derivs(const rr_model *m, double t, const double s[RR_NSTATE], double swa,
              double ds[RR_NSTATE], rr_outputs *out);

/* ---------------------------------------------------------------- integration */
typedef enum rr_integrator { RR_INT_RK4 = 0, RR_INT_DOPRI5 = 1 } rr_integrator;

typedef struct rr_sim_opts {
    double dt;        /* RK4 step (default 1e-3 s); DOPRI5 initial / maximum step */
    double duration;  /* s */
    double output_dt; /* trajectory sample interval (default 0.01 s); a multiple of dt for RK4 */
    rr_integrator integrator;
    double rtol, atol; /* DOPRI5 tolerances */
} rr_sim_opts;
void rr_sim_opts_default(rr_sim_opts *o);

/* What a run of o will write and hold, known before it starts (the budget check of rr_budget.h):
 * the output samples (trajectory rows: duration / output_dt + 1, the count rr_simulate reserves)
 * and the estimated bytes of the trajectory it fills (every channel, one double each, plus the
 * integrator's fixed part). Nullable: samples. */
double rr_sim_memory_estimate(const rr_sim_opts *o, long long *samples);

/* The step a fixed-step (RK4) run needs before it starts: each wheel's vertical mode (unsprung
 * mass mu on spring ks * ks_scale + kt and damper cs * cs_scale) has an eigenvalue |lambda| that
 * RK4 follows only while |lambda| dt <= 2.5 (its stability bound is 2.78); a lighter wheel or a
 * larger dt diverges in the first steps (mu = 1e-9 kg "rolled over" at t = 0.001 s). 9-DOF with
 * free unsprung masses and RK4 only. Returns RR_OK or RR_ERANGE with d->key "mu" (or "dt"),
 * the smallest mass / largest step that would do and the mode's numbers. Nullable: d. */
int rr_sim_check_step(const rr_model *m, const rr_sim_opts *o, rr_diag *d);

/* Advances st by h with classic RK4 at constant input over each stage's own time (the maneuver is
 * evaluated at every stage time). All or nothing: on RR_ENONFINITE st is unchanged. Each call
 * starts the frozen 9-DOF / 3-DOF load solve cold (see rr_derivs). */
int rr_step_rk4(const rr_model *m, const rr_maneuver *man, rr_state *st, double h);

/* ---------------------------------------------------------------- rollover states
 * The ladder of states, the RCF zones, the two-wheel-lift rule and the phases: rr_rules.h. */

/* The vehicle read as one rigid body pivoting on the outer contact line (docs/rollover.md, eqs.
 * R1-R6), from the current state. Lateral coordinates eta run inward from the outer contact line,
 * heights z up from the road, both in the frame of the wheels (tilted by tilt). */
typedef struct rr_tip_geom {
    int side;        /* +1: the left wheels are the lifted (inner) ones, pivot on the right; -1 */
    double tilt;     /* rotation of the wheels' frame about the outer contact line, rad (R1) */
    double phi_rel;  /* body roll relative to the wheels, rad (R2) */
    double heave;    /* pivot heave relative to the wheels, m (R2) */
    double m;        /* total mass */
    double d, h;     /* total CG in the wheels' frame: inward from the contact line, up (R3) */
    double i_pivot;  /* roll inertia about the contact line, kg m^2 (R5) */
    double margin;   /* inward distance of the CG from the contact line in the world (R4), m */
    double tilt_tip; /* tilt at which margin = 0: atan(d / h) (R4) */
    double phi_tip;  /* body roll at the tip-over with this shape: phi_rel + side * tilt_tip */
    double eta_roof, z_roof; /* the outer roof edge of the body in the wheels' frame (R7) */
} rr_tip_geom;

/* Fills g from state s and its outputs (loads, gaps), on the side given (+1, -1; 0: the side the
 * body rolls toward). No allocation. */
void rr_tip_geometry(const rr_model *m, const double s[RR_NSTATE], const rr_outputs *out, int side,
                     rr_tip_geom *g);

/* The roll-plane rigid body (the paper's section 1 category (2)) about the outer contact line:
 * I_c tilt'' = m a_l z_G(tilt) - m g eta_G(tilt) - c tilt' (docs/rollover.md, eq. R8). */
typedef struct rr_rollplane {
    double m, i_pivot, d, h; /* as in rr_tip_geom */
    double a_l;       /* lateral load toward the outer side, m/s^2 (frozen at the tip-over) */
    double c;         /* roll damping about the pivot, N m s/rad (0: none) */
    double tilt_rest; /* tilt at which the body's side meets the road (R7) */
} rr_rollplane;
/* Tilt acceleration at (tilt, rate). */
double rr_rollplane_accel(const rr_rollplane *rp, double tilt, double rate);
/* Mechanical energy (kinetic + gravity + the lateral load's potential), J: constant when c = 0. */
double rr_rollplane_energy(const rr_rollplane *rp, double tilt, double rate);
/* Tilt at which the moment vanishes: atan2(g d - a_l h, g h + a_l d). */
double rr_rollplane_balance(const rr_rollplane *rp);
/* One RK4 step of h for (tilt, rate). */
void rr_rollplane_step(const rr_rollplane *rp, double h, double *tilt, double *rate);
/* The roll-plane body at the tip-over of state s (geometry g, lateral load from out). */
void rr_rollplane_from_geom(const rr_model *m, const rr_tip_geom *g, const rr_outputs *out,
                            rr_rollplane *rp);

/* ---------------------------------------------------------------- metrics (SPEC 5) */
typedef enum rr_event_kind {
    RR_EV_WHEEL_LIFT = 0, /* one wheel: normal load zero */
    RR_EV_TWO_WHEEL_LIFT, /* both wheels of one side >= 50.8 mm off the road */
    RR_EV_RCF_NEGATIVE,   /* RCF < 0: the paper's rollover criterion (eq. 28), not an event */
    RR_EV_SPINOUT,        /* |beta| > spinout_beta */
    RR_EV_TIPPING,        /* two-wheel lift with the roll growing, up to the tip-over */
    RR_EV_ROLLED_OVER     /* tip-over: the total CG passed over the outer contact line */
} rr_event_kind;
/* Name of an event kind as in summary.json ("wheel_lift", "rcf_below_zero", ...). */
const char *rr_event_kind_name(rr_event_kind k);

typedef struct rr_event {
    rr_event_kind kind;
    int wheel; /* 0..3 for wheel lift; side +1 left / -1 right for two-wheel lift; else -1 */
    double t_start, t_end; /* t_end = INFINITY while still on at the end of the run */
    double max_gap;        /* largest gap during the event, m (lift events) */
} rr_event;

#define RR_MAX_EVENTS 256

typedef struct rr_metrics {
    double ssf, rcf_static;
    double min_rcf, t_min_rcf;
    double t_rcf_negative;   /* first time RCF < 0, NAN if never */
    double t_spinout;        /* first time |beta| > limit, NAN if never */
    double t_first_lift;     /* NAN if never */
    double t_two_wheel_lift; /* NAN if never */
    double t_tipping;        /* start of the tipping interval, NAN if none */
    double t_rolled_over;    /* the tip-over event (the end of the 9-DOF model's validity), NAN */
    double phi_tip;          /* body roll at the tip-over (current geometry), rad; NAN */
    double ay_rolled_over;   /* sprung CG lateral acceleration at the tip-over, m/s^2; NAN */
    int state, worst_state;  /* rr_roll_state now and the worst so far */
    double t_state[RR_RS_COUNT]; /* first time each state was reached, NAN if never */
    double max_abs_phi, t_max_abs_phi;
    double max_abs_ay, max_abs_r, max_abs_beta, max_abs_ltr, max_cg_rise;
    double max_gap[4];
    int n_events;
    rr_event events[RR_MAX_EVENTS];
    /* per-cycle statistics of a sine run: rr_cycles_feed at every step (rr_rules.h says what
     * each statistic is; the lag runs from the steer's zero crossing at mid-cycle to the lateral
     * acceleration's next crossing the same way: for ay = A sin(w (t - t0) - p) it is p / w) */
    int n_cycles;
    rr_cycle_stats cycles[RR_MAX_CYCLES];
    /* internal running state */
    int lift_open[4], twl_open[2], rcf_open, spin_open;
    rr_cycle_acc cycle_acc;
    double t_roll_grows; /* since when |phi| has been growing (p phi > 0), NAN if it is not */
} rr_metrics;

/* RCF, eq. 28 in ISO axes: g[(tf+tr)/2 - hs|phi|] - |ay|(hs + hra + dz) - Ixx|phidd|/ms. */
double rr_rcf(const rr_vehicle *veh, double phi, double ay, double cg_rise, double phidd);
/* RCF at rest, rr_rcf(veh, 0, 0, 0, 0) = g (tf + tr) / 2: the one formula every reader takes. */
double rr_rcf_static(const rr_vehicle *veh);
/* Static stability factor T/(2H) with T = tf + tr and H = hs + hra. */
double rr_ssf(const rr_vehicle *veh);

void rr_metrics_init(rr_metrics *mt, const rr_model *m, const rr_maneuver *man);
/* Feeds one evaluated instant (called at every integration step end). */
void rr_metrics_update(rr_metrics *mt, const rr_model *m, const rr_maneuver *man, double t,
                       const double s[RR_NSTATE], const rr_outputs *out);
/* Marks the tip-over at time t (the run's recipe calls it when rr_tip_geometry's margin falls to
 * zero on two lifted wheels): opens the rolled_over event, closes the two-wheel lift and records
 * the tipping interval from the latest of its start and the start of the roll's growth. */
void rr_metrics_rolled_over(rr_metrics *mt, double t, const rr_tip_geom *g, const rr_outputs *out);
/* Closes open events at the end of the run and finishes per-cycle statistics. */
void rr_metrics_finish(rr_metrics *mt, const rr_model *m, const rr_maneuver *man, double t_end);

/* ---------------------------------------------------------------- a whole run */
typedef void (*rr_progress_fn)(void *user, double t, double duration);

typedef struct rr_run_result {
    rr_metrics metrics;
    int status;               /* what rr_simulate returned: RR_OK, RR_ENONFINITE, RR_EINVAL, ... */
    double t_end;             /* last time reached */
    double t_model_end;       /* last time of the 9-DOF model (t_end unless the continuation ran) */
    double t_rest;            /* the continuation's body side met the road, NAN if not */
    double t_countersteer;    /* feedback fishhook: when the countersteer began, NAN if never */
    double t_fail;            /* RR_ENONFINITE: the time of the failing state, else NAN */
    double s_fail[RR_NSTATE]; /* RR_ENONFINITE: that state */
    long n_steps, n_rejected, n_derivs;
    /* the model's load solves without wheel dynamics (frozen 9-DOF, 3-DOF; 0 for the free
     * 9-DOF): solves, the tyre evaluations they took, and those accepted after one Newton step
     * without evaluating its end (sim_internal.h) */
    long n_load_solves, n_load_evals, n_load_linear;
    long n_load_slopes; /* of the evaluations, those with dFy/dFz: the rest reuse earlier slopes */
} rr_run_result;

/* Runs a simulation: inputs, step, metrics, record (sim_run.c). traj must be initialised; it is
 * filled with samples every output_dt (sized up front: no allocation inside the loop). man is
 * only read (its run-time state is an rr_steer inside the run). Returns res->status: RR_OK;
 * RR_ENONFINITE (the run stopped: traj and metrics hold the run up to the last finite step);
 * RR_EINVAL (dt, duration, output_dt or speed not > 0: d->key names it); RR_ENOMEM; RR_ERANGE
 * (the trajectory's metadata is full). On failure d says what (rr_run_explain's text).
 * Nullable: progress, d. */
int rr_simulate(const rr_model *m, const rr_maneuver *man, const rr_sim_opts *o, rr_traj *traj,
                rr_run_result *res, rr_progress_fn progress, void *user, rr_diag *d);
/* Why a run did not end well, in words, from res alone ("non-finite state at t = 1.234000 s:
 * x=... zu1=..." for RR_ENONFINITE); "" for RR_OK. What rr_simulate puts in d->msg and the
 * summary's simulation.error. Returns the length (truncated to n-1). */
int rr_run_explain(const rr_run_result *res, char *buf, size_t n);

/* Fills the trajectory metadata the model knows (format, program, model, the vehicle part below,
 * spinout_beta, tyre file name; RR_TRAJ_META_KEYS). Returns RR_OK or RR_ERANGE (the metadata is
 * full). */
int rr_traj_set_model_meta(rr_traj *traj, const rr_model *m);
/* Fills only the vehicle part of that metadata (vehicle name, u0, geometry, static loads, RCF at
 * rest, SSF), replacing what traj holds: a replay of another tool's data with a scene's vehicle.
 * Returns RR_OK or RR_ERANGE (too many metadata entries). */
int rr_traj_set_vehicle_meta(rr_traj *traj, const rr_model *m);

#ifdef __cplusplus
}
#endif
#endif
