/* view_frame.c - trajectory sample -> rr_frame (poses and HUD values), frame times, cameras.
 *
 * The pose chain is the model's (rr_view.h, SPEC 3 eq. 1 corrected): heave, roll and pitch of the
 * sprung mass act about the roll-axis pivot at height hra; wheels follow the ground frame, not the
 * body roll. What the trajectory lacks takes a value that keeps the picture honest: the path at
 * the origin, no roll, wheels at their static height; the HUD shows those values as unavailable.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_mat4.h"
#include "rollreplay/rr_sim.h"
#include "rollreplay/rr_view.h"

static const double chase_lag_s = 0.3;

static double nz(double x) { return isfinite(x) ? x : 0.0; }

static void add_default(rr_view_vehicle *vv, const char *key) {
    size_t n = strlen(vv->defaulted);
    snprintf(vv->defaulted + n, sizeof vv->defaulted - n, "%s%s", n ? ", " : "", key);
}

/* every geometric value here is positive: zero or negative counts as absent and takes the
 * metadata table's default (RR_TRAJ_META_KEYS: the paper's vehicle, 75 km/h) */
static double meta_or(const rr_traj *tr, rr_view_vehicle *vv, rr_meta_key key) {
    double x;
    if (rr_traj_meta_get_num(tr, key, &x) && x > 0)
        return x;
    add_default(vv, rr_meta_name(key));
    return rr_meta_default_num(key);
}

void rr_view_vehicle_from_traj(const rr_traj *tr, rr_view_vehicle *vv) {
    memset(vv, 0, sizeof *vv);
    vv->a = meta_or(tr, vv, RR_META_a);
    vv->b = meta_or(tr, vv, RR_META_b);
    vv->tf = meta_or(tr, vv, RR_META_tf);
    vv->tr = meta_or(tr, vv, RR_META_tr);
    vv->hs = meta_or(tr, vv, RR_META_hs);
    vv->hra = meta_or(tr, vv, RR_META_hra);
    vv->ms = meta_or(tr, vv, RR_META_ms);
    vv->tyre_radius = meta_or(tr, vv, RR_META_tyre_radius);
    vv->kt = meta_or(tr, vv, RR_META_kt);
    vv->steer_ratio = meta_or(tr, vv, RR_META_steer_ratio);
    double u0;
    vv->speed_assumed = !(rr_traj_meta_get_num(tr, RR_META_u0, &u0) && u0 > 0);
    vv->u0 = meta_or(tr, vv, RR_META_u0);
    /* roll steer may be zero or negative: any finite value counts */
    rr_traj_meta_get_num(tr, RR_META_c_delta_phi, &vv->c_delta_phi);
    /* static loads and the static RCF: from the metadata, else from the (possibly defaulted)
     * geometry through the simulator's own formulas */
    rr_model m;
    memset(&m, 0, sizeof m);
    rr_vehicle_default(&m.veh);
    m.veh.a = vv->a;
    m.veh.b = vv->b;
    m.veh.tf = vv->tf;
    m.veh.tr = vv->tr;
    m.veh.ms = vv->ms;
    m.u0 = vv->u0;
    double fz0[4];
    rr_static_loads(&m, fz0);
    static const rr_meta_key fzk[4] = {RR_META_fz0_1, RR_META_fz0_2, RR_META_fz0_3, RR_META_fz0_4};
    for (int i = 0; i < 4; i++) {
        double x;
        if (rr_traj_meta_get_num(tr, fzk[i], &x) && x > 0) {
            vv->fz0[i] = x;
        } else {
            vv->fz0[i] = fz0[i];
            add_default(vv, rr_meta_name(fzk[i]));
        }
    }
    double rs = 0.0;
    if (rr_traj_meta_get_num(tr, RR_META_rcf_static, &rs) && rs > 0)
        vv->rcf_static = rs;
    else
        vv->rcf_static = rr_rcf_static(&m.veh);
    vv->body_length = 1.62 * (vv->a + vv->b);
    vv->ground_clearance = 0.14;
    snprintf(vv->model, sizeof vv->model, "%s", rr_traj_meta_get_str(tr, RR_META_model));
    snprintf(vv->scene, sizeof vv->scene, "%s", rr_traj_meta_get_str(tr, RR_META_scene));
    vv->angles_deg = rr_traj_angles_deg(tr);
}

static double col_at(const rr_traj *tr, int ch, int i) {
    return (tr->present[ch] && tr->col[ch]) ? tr->col[ch][i] : NAN;
}

int rr_view_init(rr_view *v, const rr_traj *tr, rr_diag *d) {
    memset(v, 0, sizeof *v);
    if (!tr || tr->nrows < 1 || !tr->present[RR_CH_t] || !tr->col[RR_CH_t]) {
        rr_diag_set(d, NULL, 0, "t_s", "a trajectory with a time column and one row or more", NULL,
                    NULL);
        return RR_EINVAL;
    }
    int n = tr->nrows;
    v->traj = tr;
    rr_view_vehicle_from_traj(tr, &v->veh);
    v->t0 = tr->col[RR_CH_t][0];
    v->t1 = tr->col[RR_CH_t][n - 1];
    v->t_rcf_negative = NAN;
    v->t_spinout = NAN;
    v->t_continuation = NAN;
    for (int k = 0; k < RR_RS_COUNT; k++)
        v->t_state[k] = NAN;
    v->state = malloc((size_t)n);
    v->worst_prefix = malloc((size_t)n);
    if (!v->state || !v->worst_prefix) {
        rr_view_free(v);
        return RR_ENOMEM;
    }
    /* the state of each row: the simulator's channel, else the ladder's rule on what the row has
     * (an imported trajectory: no tipping, rolled over only in a continuation row) */
    int worst = 0;
    for (int i = 0; i < n; i++) {
        double st = col_at(tr, RR_CH_state, i), ph = col_at(tr, RR_CH_phase, i);
        int s;
        if (isfinite(st) && st >= 0 && st < RR_RS_COUNT) {
            s = (int)st;
        } else {
            int lifted[4];
            double gap[4];
            for (int w = 0; w < 4; w++) {
                double lf = col_at(tr, RR_CH_lift1 + w, i), fz = col_at(tr, RR_CH_fz1 + w, i);
                lifted[w] = isfinite(lf) ? lf > 0.5 : (isfinite(fz) && fz <= 0.0);
                gap[w] = col_at(tr, RR_CH_gap1 + w, i);
            }
            s = (int)rr_roll_state_eval(col_at(tr, RR_CH_rcf, i), v->veh.rcf_static, lifted, gap, 0,
                                        isfinite(ph) && ph > 0.5);
        }
        if (isfinite(ph) && ph > 0.5 && isnan(v->t_continuation))
            v->t_continuation = tr->col[RR_CH_t][i];
        if (isnan(v->t_state[s]))
            v->t_state[s] = tr->col[RR_CH_t][i];
        if (s > worst)
            worst = s;
        v->state[i] = (unsigned char)s;
        v->worst_prefix[i] = (unsigned char)worst;
    }
    if (tr->present[RR_CH_rcf] && tr->col[RR_CH_rcf]) {
        v->rcf_min_prefix = malloc((size_t)n * sizeof(double));
        if (!v->rcf_min_prefix) {
            rr_view_free(v);
            return RR_ENOMEM;
        }
        double mn = INFINITY;
        for (int i = 0; i < n; i++) {
            double r = tr->col[RR_CH_rcf][i];
            if (isfinite(r) && r < mn)
                mn = r;
            v->rcf_min_prefix[i] = mn;
            if (isfinite(r) && r < 0 && isnan(v->t_rcf_negative))
                v->t_rcf_negative = tr->col[RR_CH_t][i];
        }
    }
    if (tr->present[RR_CH_spun] && tr->col[RR_CH_spun])
        for (int i = 0; i < n; i++)
            if (tr->col[RR_CH_spun][i] > 0.5) {
                v->t_spinout = tr->col[RR_CH_t][i];
                break;
            }
    /* the trackside camera stands 14 m to the right of where the vehicle is at mid-run */
    double row[RR_TRAJ_NCH];
    rr_traj_sample(tr, 0.5 * (v->t0 + v->t1), row);
    double x = nz(row[RR_CH_x]), y = nz(row[RR_CH_y]), psi = nz(row[RR_CH_psi]);
    v->trackside[0] = x + 6.0 * cos(psi) + 14.0 * sin(psi);
    v->trackside[1] = y + 6.0 * sin(psi) - 14.0 * cos(psi);
    v->trackside[2] = 1.7;
    return RR_OK;
}

void rr_view_free(rr_view *v) {
    if (!v)
        return;
    free(v->rcf_min_prefix);
    free(v->state);
    free(v->worst_prefix);
    memset(v, 0, sizeof *v);
}

double rr_view_frame_time(double t_start, double fps, double slowmo, long j) {
    if (!(slowmo > 0))
        slowmo = 1.0;
    return t_start + (double)j / (fps * slowmo);
}

long rr_view_frame_count(double t_start, double t_end, double fps, double slowmo) {
    if (!(slowmo > 0))
        slowmo = 1.0;
    if (!(fps > 0) || !(t_end >= t_start))
        return 0;
    double n = floor((t_end - t_start) * fps * slowmo + 1e-9) + 1;
    return n < 9.2e18 ? (long)n : LONG_MAX; /* a 1e300 s span: counted, not undefined */
}

void rr_view_frame(const rr_view *v, double t, rr_frame *f) {
    const rr_traj *tr = v->traj;
    const rr_view_vehicle *vv = &v->veh;
    double *row = f->row;
    rr_traj_sample(tr, t, row);
    f->t = row[RR_CH_t];
    f->x = nz(row[RR_CH_x]);
    f->y = nz(row[RR_CH_y]);
    f->psi = nz(row[RR_CH_psi]);
    f->zs = nz(row[RR_CH_zs]);
    f->phi = nz(row[RR_CH_phi]);
    f->theta = nz(row[RR_CH_theta]);

    /* ground frame and body pose about the roll-axis pivot; in the continuation the vehicle's
     * frame first turns about the outer contact line by the tilt */
    double m[16], frame[16];
    f->phase = isfinite(row[RR_CH_phase]) && row[RR_CH_phase] > 0.5
                   ? (row[RR_CH_phase] > 1.5 ? RR_PHASE_REST : RR_PHASE_TIP)
                   : RR_PHASE_MODEL;
    f->tilt = f->phase != RR_PHASE_MODEL ? nz(row[RR_CH_tilt]) : 0.0;
    rr_mat4_translate(f->ground, f->x, f->y, 0.0);
    rr_mat4_rot_z(m, f->psi);
    rr_mat4_post(f->ground, m);
    memcpy(frame, f->ground, sizeof frame);
    if (f->tilt != 0.0) {
        const double y_pivot =
            -(f->tilt > 0 ? 1.0 : -1.0) * (vv->tf * vv->b + vv->tr * vv->a) / (vv->a + vv->b);
        rr_mat4_translate(m, 0.0, y_pivot, 0.0);
        rr_mat4_post(frame, m);
        rr_mat4_rot_x(m, f->tilt);
        rr_mat4_post(frame, m);
        rr_mat4_translate(m, 0.0, -y_pivot, 0.0);
        rr_mat4_post(frame, m);
    }
    memcpy(f->body, frame, sizeof f->body);
    rr_mat4_translate(m, 0.0, 0.0, vv->hra + f->zs);
    rr_mat4_post(f->body, m);
    rr_mat4_rot_y(m, f->theta);
    rr_mat4_post(f->body, m);
    rr_mat4_rot_x(m, f->phi - f->tilt);
    rr_mat4_post(f->body, m);
    rr_mat4_translate(m, 0.0, 0.0, -vv->hra);
    rr_mat4_post(f->body, m);

    /* wheels */
    const double c_dphi = vv->c_delta_phi, ratio = vv->steer_ratio;
    double spin = vv->speed_assumed ? 0.0 : vv->u0 * (f->t - v->t0) / vv->tyre_radius;
    for (int i = 0; i < 4; i++) {
        rr_wheel_pose *w = &f->wheel[i];
        double xi = i < 2 ? vv->a : -vv->b;
        double yi = (i % 2 == 0) ? (i < 2 ? vv->tf : vv->tr) : -(i < 2 ? vv->tf : vv->tr);
        double d0 = vv->fz0[i] / vv->kt;
        double zu = row[RR_CH_zu1 + i], gap = row[RR_CH_gap1 + i];
        double fz = row[RR_CH_fz1 + i], lf = row[RR_CH_lift1 + i];
        double steer = row[RR_CH_delta1 + i];
        if (!isfinite(steer)) {
            if (i < 2 && isfinite(row[RR_CH_swa]) && ratio > 0)
                steer = row[RR_CH_swa] / ratio;
            else if (i >= 2)
                steer = c_dphi * f->phi;
            else
                steer = 0.0;
        }
        if (isfinite(lf))
            w->lifted = lf > 0.5;
        else if (isfinite(fz))
            w->lifted = fz <= 0.0;
        else
            w->lifted = isfinite(zu) && zu - d0 > 0.0;
        if (!isfinite(gap))
            gap = isfinite(zu) ? (w->lifted ? fmax(0.0, zu - d0) : 0.0) : (w->lifted ? NAN : 0.0);
        double zc;
        if (isfinite(zu))
            zc = vv->tyre_radius - d0 + zu;
        else
            zc = w->lifted && isfinite(gap) ? vv->tyre_radius + gap : vv->tyre_radius - d0;
        w->zu = isfinite(zu) ? zu : 0.0;
        w->steer = steer;
        w->spin = spin;
        w->gap = w->lifted ? gap : 0.0;
        memcpy(w->m, frame, sizeof w->m);
        rr_mat4_translate(m, xi, yi, zc);
        rr_mat4_post(w->m, m);
        rr_mat4_rot_z(m, steer);
        rr_mat4_post(w->m, m);
        rr_mat4_rot_y(m, spin);
        rr_mat4_post(w->m, m);
        w->centre[0] = w->m[12];
        w->centre[1] = w->m[13];
        w->centre[2] = w->m[14];
    }

    /* HUD values */
    f->speed = vv->u0; /* constant in the model; the continuation holds the path still */
    f->swa = row[RR_CH_swa];
    f->ay = row[RR_CH_ay];
    f->r = row[RR_CH_r];
    f->beta = row[RR_CH_beta];
    f->rcf = row[RR_CH_rcf];
    int last = rr_traj_last_row(tr, f->t);
    f->path_n = last + 1;
    f->rcf_min = f->rcf;
    if (v->rcf_min_prefix && last >= 0 &&
        (isnan(f->rcf_min) || v->rcf_min_prefix[last] < f->rcf_min))
        f->rcf_min = isfinite(v->rcf_min_prefix[last]) ? v->rcf_min_prefix[last] : f->rcf_min;
    if (isfinite(v->t_rcf_negative) && v->t_rcf_negative <= f->t)
        f->t_rcf_below_zero = v->t_rcf_negative;
    else
        f->t_rcf_below_zero = (isfinite(f->rcf) && f->rcf < 0) ? f->t : NAN;
    /* the state: the row's at or before t (a label, held), raised to what the sample itself shows
     * (RCF and lifts interpolated between rows), so the plate never lags the number */
    const int srow = last >= 0 ? last : 0;
    int lifted_now[4];
    double gap_now[4];
    for (int i = 0; i < 4; i++) {
        lifted_now[i] = f->wheel[i].lifted;
        gap_now[i] = f->wheel[i].gap;
    }
    int snow = (int)rr_roll_state_eval(f->rcf, vv->rcf_static, lifted_now, gap_now, 0,
                                       f->phase != RR_PHASE_MODEL);
    f->state = snow > v->state[srow] ? snow : v->state[srow];
    f->worst_state = f->state > v->worst_prefix[srow] ? f->state : v->worst_prefix[srow];
    f->t_worst = v->t_state[f->worst_state];
    if (!(f->t_worst <= f->t))
        f->t_worst = f->t; /* reached between the last row and t */
    f->t_continuation =
        (isfinite(v->t_continuation) && v->t_continuation <= f->t) ? v->t_continuation : NAN;
    f->t_spinout = (isfinite(v->t_spinout) && v->t_spinout <= f->t) ? v->t_spinout : NAN;
    f->spun = isfinite(f->t_spinout) || (isfinite(row[RR_CH_spun]) && row[RR_CH_spun] > 0.5);
    if (f->spun && !isfinite(f->t_spinout))
        f->t_spinout = f->t;

    /* two-wheel lift now, and the start of the latest episode at or before t */
    const double gnow[4] = {f->wheel[0].gap, f->wheel[1].gap, f->wheel[2].gap, f->wheel[3].gap};
    f->two_wheel_side = rr_two_wheel_side(gnow);
    f->two_wheel_lift = f->two_wheel_side != 0;
    f->t_two_wheel_lift = NAN;
    double start = NAN;
    int on = 0;
    for (int i = 0; i <= last; i++) {
        const double gi[4] = {col_at(tr, RR_CH_gap1, i), col_at(tr, RR_CH_gap2, i),
                              col_at(tr, RR_CH_gap3, i), col_at(tr, RR_CH_gap4, i)};
        int s = rr_two_wheel_side(gi);
        if (s && !on)
            start = tr->col[RR_CH_t][i];
        on = s != 0;
    }
    if (f->two_wheel_lift && !on)
        start = f->t; /* began between the last row and t */
    f->t_two_wheel_lift = start;
}

/* ---------------------------------------------------------------- cameras */
static const char *const cam_names[RR_CAM_COUNT] = {"chase", "side", "top", "trackside", "orbit"};

int rr_camera_parse(const char *name, rr_camera_kind *k) {
    for (int i = 0; name && i < RR_CAM_COUNT; i++)
        if (strcmp(name, cam_names[i]) == 0) {
            *k = (rr_camera_kind)i;
            return RR_OK;
        }
    return RR_EINVAL;
}

const char *rr_camera_name(rr_camera_kind k) {
    return (k >= 0 && k < RR_CAM_COUNT) ? cam_names[k] : "?";
}

/* point p in the vehicle's ground frame at (x, y, psi) */
static void ground_point(double x, double y, double psi, double px, double py, double pz,
                         double out[3]) {
    out[0] = x + px * cos(psi) - py * sin(psi);
    out[1] = y + px * sin(psi) + py * cos(psi);
    out[2] = pz;
}

void rr_view_camera(const rr_view *v, const rr_frame *f, rr_camera_kind k, rr_camera *cam) {
    double mid = 0.5 * (v->veh.a - v->veh.b); /* body centre along x */
    memset(cam, 0, sizeof *cam);
    cam->up[2] = 1.0;
    cam->fovy = 40.0 * RR_DEG;
    switch (k) {
    case RR_CAM_SIDE:
        ground_point(f->x, f->y, f->psi, mid, -6.8, 1.1, cam->eye);
        ground_point(f->x, f->y, f->psi, mid, 0.0, 0.55, cam->target);
        break;
    case RR_CAM_TOP:
        ground_point(f->x, f->y, f->psi, mid, 0.0, 20.0, cam->eye);
        ground_point(f->x, f->y, f->psi, mid, 0.0, 0.0, cam->target);
        cam->up[0] = cos(f->psi);
        cam->up[1] = sin(f->psi);
        cam->up[2] = 0.0;
        break;
    case RR_CAM_TRACKSIDE:
        memcpy(cam->eye, v->trackside, sizeof cam->eye);
        ground_point(f->x, f->y, f->psi, mid, 0.0, 0.6, cam->target);
        cam->fovy = 30.0 * RR_DEG;
        break;
    case RR_CAM_ORBIT: {
        double ang = f->psi + RR_PI + 2.0 * RR_PI * (f->t - v->t0) / 12.0;
        double c[3];
        ground_point(f->x, f->y, f->psi, mid, 0.0, 0.6, c);
        cam->eye[0] = c[0] + 8.0 * cos(ang);
        cam->eye[1] = c[1] + 8.0 * sin(ang);
        cam->eye[2] = 2.6;
        memcpy(cam->target, c, sizeof c);
        break;
    }
    case RR_CAM_CHASE:
    default: {
        /* behind along the heading of chase_lag_s ago: the view swings gently in a turn */
        double row[RR_TRAJ_NCH];
        rr_traj_sample(v->traj, f->t - chase_lag_s, row);
        double psi_lag = isfinite(row[RR_CH_psi]) ? row[RR_CH_psi] : f->psi;
        double back = 7.5, up = 2.3;
        cam->eye[0] = f->x - back * cos(psi_lag);
        cam->eye[1] = f->y - back * sin(psi_lag);
        cam->eye[2] = up;
        ground_point(f->x, f->y, f->psi, mid + 0.6, 0.0, 0.75, cam->target);
        break;
    }
    }
}

const char *rr_view_model_label(const char *model) {
    if (!model || !model[0])
        return NULL;
    return !strcmp(model, "9dof") ? "9-DOF" : !strcmp(model, "3dof") ? "3-DOF" : model;
}
