/* rr_view.h - from a trajectory sample to what one frame shows: body and wheel poses, HUD values,
 * cameras. No GL here (STYLE 2.2): the renderer draws only from rr_frame.
 *
 * Conventions: rr_common.h (SI, radians, ISO 8855 world and vehicle axes, wheels 0..3 = LF, RF,
 * LR, RR). Matrices are 4x4 column-major doubles (m[col*4 + row]), points are column vectors.
 * Body pose, as the model defines it (SPEC 3, eq. 1 corrected): a body point b (vehicle axes, at
 * rest) goes to
 *     world = T(x, y, 0) Rz(psi) T(0, 0, hra + zs) Ry(theta) Rx(phi) T(0, 0, -hra) b
 * so heave, roll and pitch act about the roll-axis pivot at height hra. Wheel i's centre, in the
 * vehicle's ground frame T(x, y, 0) Rz(psi), is (x_i, y_i, R0 - d0_i + zu_i) with x = +a front,
 * -b rear, y = +t left, -t right, R0 the unloaded tyre radius and d0_i = fz0_i / kt the static
 * tyre deflection, so the tyre bottom is zu_i - d0_i above the road (= gap_i while lifted).
 * Wheels yaw with the vehicle, steer by delta_i about their vertical axis, do not roll with the
 * body and spin by u0 t / R0 about their axle (+y).
 */
#ifndef RR_VIEW_H
#define RR_VIEW_H

#include "rr_common.h"
#include "rr_rules.h"
#include "rr_traj.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Vehicle geometry the renderer needs, from the trajectory's metadata. */
typedef struct rr_view_vehicle {
    double a, b;        /* CG to front / rear axle, m */
    double tf, tr;      /* half tracks, m */
    double hs, hra;     /* CG above roll axis, roll axis above ground, m */
    double ms;          /* sprung mass, kg */
    double tyre_radius; /* unloaded, m */
    double kt;          /* tyre vertical stiffness, N/m */
    double steer_ratio;
    double c_delta_phi; /* rear roll steer delta_r / phi (when the trajectory lacks delta3/4) */
    double u0;          /* forward speed, m/s */
    int speed_assumed;  /* 1: u0 is not in the metadata, the default is assumed (the HUD
                         * says so, the wheels do not spin) */
    double fz0[4];      /* static wheel loads, N */
    double rcf_static;  /* g (tf + tr) / 2 unless the metadata says otherwise, m^2/s^2 */
    double body_length; /* mesh length: 1.62 (a + b) unless overridden, m */
    double ground_clearance; /* body bbox bottom above the road at rest: 0.14 m */
    char model[32];          /* "9-DOF" / "3-DOF" / "" */
    char scene[128];         /* scene name or "" */
    int angles_deg;          /* angle units to show: 1 degrees, 0 radians (metadata "angles") */
    char defaulted[512]; /* metadata keys that took the paper vehicle's value, comma-separated */
} rr_view_vehicle;

/* Reads the geometry from metadata (keys a, b, tf, tr, hs, hra, ms, tyre_radius, kt, steer_ratio,
 * c_delta_phi, u0, fz0_1..fz0_4, rcf_static, model, scene, angles); what is absent takes the
 * metadata table's default (RR_TRAJ_META_KEYS: the paper's vehicle, 75 km/h; static loads and
 * rcf_static from the geometry) and is named in vv->defaulted. Never fails. */
void rr_view_vehicle_from_traj(const rr_traj *tr, rr_view_vehicle *vv);

/* One wheel in one frame. */
typedef struct rr_wheel_pose {
    double centre[3]; /* world, m */
    double m[16];     /* wheel frame (origin at the centre, axle along +y, vehicle's left) ->
                       * world; includes steer and spin, not the right side's mirror */
    double zu, steer, spin, gap; /* m, rad, rad, m (gap 0 when loaded; NAN if unknown) */
    int lifted;
} rr_wheel_pose;

/* Everything one frame shows, sampled from the trajectory at time t. Values that the trajectory
 * does not give (and that could not be derived) are NAN. */
typedef struct rr_frame {
    double t;
    double x, y, psi, zs, phi, theta;
    double ground[16]; /* T(x, y, 0) Rz(psi): the vehicle's ground frame -> world */
    double body[16];   /* body (vehicle axes at rest) -> world */
    rr_wheel_pose wheel[4];
    double speed, swa, ay, r, beta;
    double rcf, rcf_min; /* now and minimum so far (over samples at or before t) */
    int state;           /* rr_roll_state now (the trajectory's state channel, else classified) */
    int worst_state;     /* the worst state at or before t ("worst so far") */
    double t_worst;      /* first time the worst state was reached */
    double t_rcf_below_zero; /* first time RCF < 0 at or before t (NAN if not yet) */
    int phase;               /* rr_phase of the sample: the 9-DOF model or the continuation */
    double t_continuation;   /* first time of the roll-plane continuation at or before t, NAN */
    double tilt;             /* continuation: the whole vehicle's roll about the outer wheels */
    int two_wheel_lift;      /* both wheels of one side >= 50.8 mm off the road at t */
    int two_wheel_side;      /* +1 left, -1 right, 0 none */
    double t_two_wheel_lift; /* start of the latest two-wheel lift at or before t, NAN if none */
    int spun;                /* spin-out at or before t */
    double t_spinout;        /* NAN if none so far */
    int path_n;              /* trajectory rows with time <= t (the path driven so far) */
    double row[RR_TRAJ_NCH]; /* the interpolated sample itself */
} rr_frame;

/* A trajectory prepared for replay: prefix minima and event times computed once. The view keeps
 * a pointer to the trajectory, which must outlive it and not change. */
typedef struct rr_view {
    const rr_traj *traj;
    rr_view_vehicle veh;
    double t0, t1;               /* time span */
    double *rcf_min_prefix;      /* per row: min RCF over rows 0..i (NULL if no rcf channel) */
    unsigned char *state;        /* per row: rr_roll_state (the state channel, else classified) */
    unsigned char *worst_prefix; /* per row: the worst state over rows 0..i */
    double t_state[RR_RS_COUNT]; /* first row time of each state, NAN if never */
    double t_rcf_negative;       /* first row time with RCF < 0, NAN if never */
    double t_continuation;       /* first row time of the continuation (phase != model), NAN */
    double t_spinout;            /* first row time with spun = 1, NAN if never */
    double trackside[3];         /* fixed trackside camera position, world */
} rr_view;

/* Prepares a view of tr (which needs a t channel and at least one row; derive missing channels
 * first with rr_traj_derive_missing). Returns RR_OK, RR_EINVAL (no rows / no t) or RR_ENOMEM; on
 * failure v is empty. Nullable: d. */
int rr_view_init(rr_view *v, const rr_traj *tr, rr_diag *d);
/* Frees what rr_view_init allocated. Nullable: v. */
void rr_view_free(rr_view *v);

/* The model as every picture names it: "9-DOF" for "9dof", "3-DOF" for "3dof", any other name
 * as it is, NULL for NULL or "". */
const char *rr_view_model_label(const char *model);

/* Fills f with the trajectory interpolated at time t (clamped to the span). No allocation. */
void rr_view_frame(const rr_view *v, double t, rr_frame *f);

/* Time of frame j for a replay starting at t_start at fps frames per second, slowed by slowmo
 * (slowmo 2: each trajectory second takes two seconds of video). */
double rr_view_frame_time(double t_start, double fps, double slowmo, long j);
/* Number of frames covering [t_start, t_end] (both ends included when they fall on a frame). */
long rr_view_frame_count(double t_start, double t_end, double fps, double slowmo);

/* ---------------------------------------------------------------- cameras */
typedef enum rr_camera_kind {
    RR_CAM_CHASE = 0, /* behind and above, following position and (lagged) yaw: roll readable */
    RR_CAM_SIDE,      /* the vehicle's right side, following it */
    RR_CAM_TOP,       /* straight down, heading up */
    RR_CAM_TRACKSIDE, /* fixed beside the path at mid-run, panning */
    RR_CAM_ORBIT,     /* circling the vehicle once every 12 s */
    RR_CAM_COUNT
} rr_camera_kind;

typedef struct rr_camera {
    double eye[3], target[3], up[3]; /* world */
    double fovy;                     /* vertical field of view, rad */
} rr_camera;

/* Parses "chase", "side", "top", "trackside", "orbit". Returns RR_OK or RR_EINVAL. */
int rr_camera_parse(const char *name, rr_camera_kind *k);
const char *rr_camera_name(rr_camera_kind k);
/* Places camera k for frame f. */
void rr_view_camera(const rr_view *v, const rr_frame *f, rr_camera_kind k, rr_camera *cam);

#ifdef __cplusplus
}
#endif
#endif
