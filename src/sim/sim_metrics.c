/* sim_metrics.c - rollover metrics (SPEC.md section 5, paper section 3).
 *
 * RCF (eq. 28, ISO axes): g[(tf+tr)/2 - hs|phi|] - |ay|(hs + hra + dz) - Ixx_s|phidd|/ms with dz
 * the CG rise and ay the sprung CG's lateral acceleration; RCF < 0 means rollover.
 * SSF = T/(2H). LTR = (Fz_right - Fz_left)/(Fz_right + Fz_left). Wheel lift: Fz = 0; the gap is
 * the rise of the contact point. Two-wheel lift (NHTSA): both wheels of one side off the road by
 * at least 50.8 mm at once. Spin-out: |beta| > limit (SPEC 3 validity).
 * Per sine cycle k (t0 + (k-1)/f .. t0 + k/f): min RCF, max |ay|, max CG rise, max |phi|,
 * max |phidd|, and the lag from the steer's mid-cycle zero crossing to the lateral
 * acceleration's next one the same way (paper figures 24-31): rr_cycles_feed (rr_rules.h), the
 * definition the figures recompute from a trajectory too.
 * States (sim_rollover.c, docs/rollover.md): the state at each step and the worst so far, with the
 * first time each was reached; the tip-over (rr_metrics_rolled_over) ends the model's validity.
 * Metrics are fed at every integration step of the model, not only at output samples, and never
 * from the roll-plane continuation.
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"

static int is_sine(const rr_maneuver *man) { return man->kind == RR_MAN_SINE; }

void rr_metrics_init(rr_metrics *mt, const rr_model *m, const rr_maneuver *man) {
    memset(mt, 0, sizeof *mt);
    mt->ssf = rr_ssf(&m->veh);
    mt->rcf_static = rr_rcf_static(&m->veh);
    mt->min_rcf = INFINITY;
    mt->t_min_rcf = NAN;
    mt->t_rcf_negative = NAN;
    mt->t_spinout = NAN;
    mt->t_first_lift = NAN;
    mt->t_two_wheel_lift = NAN;
    mt->t_tipping = NAN;
    mt->t_rolled_over = NAN;
    mt->phi_tip = NAN;
    mt->ay_rolled_over = NAN;
    mt->t_roll_grows = NAN;
    for (int k = 0; k < RR_RS_COUNT; k++)
        mt->t_state[k] = NAN;
    mt->state = mt->worst_state = RR_RS_SAFE;
    mt->t_max_abs_phi = NAN;
    for (int i = 0; i < 4; i++)
        mt->lift_open[i] = -1;
    mt->twl_open[0] = mt->twl_open[1] = -1;
    mt->rcf_open = mt->spin_open = -1;
    if (is_sine(man))
        mt->n_cycles = rr_cycles_init(&mt->cycle_acc, mt->cycles, man->cycles, man->start_s,
                                      1.0 / man->frequency_hz, man->direction >= 0 ? 1 : -1);
}

static int open_event(rr_metrics *mt, rr_event_kind kind, int wheel, double t) {
    if (mt->n_events >= RR_MAX_EVENTS)
        return -1;
    rr_event *e = &mt->events[mt->n_events];
    e->kind = kind;
    e->wheel = wheel;
    e->t_start = t;
    e->t_end = INFINITY;
    e->max_gap = 0.0;
    return mt->n_events++;
}

static void close_event(rr_metrics *mt, int *idx, double t) {
    if (*idx >= 0)
        mt->events[*idx].t_end = t;
    *idx = -1;
}

static void enter_state(rr_metrics *mt, int state, double t) {
    mt->state = state;
    if (isnan(mt->t_state[state]))
        mt->t_state[state] = t;
    if (state > mt->worst_state)
        mt->worst_state = state;
}

void rr_metrics_update(rr_metrics *mt, const rr_model *m, const rr_maneuver *man, double t,
                       const double s[RR_NSTATE], const rr_outputs *out) {
    (void)man; /* the maneuver's cycles were laid out by rr_metrics_init */
    const double phi = s[RR_S_PHI];
    if (!isnan(mt->t_rolled_over))
        return; /* past the tip-over the model is not valid: nothing more is measured */
    enter_state(mt, rr_roll_state_eval(out->rcf, mt->rcf_static, out->lifted, out->gap, 0, 0), t);
    if (s[RR_S_P] * phi > 0.0) {
        if (isnan(mt->t_roll_grows))
            mt->t_roll_grows = t;
    } else {
        mt->t_roll_grows = NAN;
    }
    if (out->rcf < mt->min_rcf) {
        mt->min_rcf = out->rcf;
        mt->t_min_rcf = t;
    }
    if (!(fabs(phi) <= mt->max_abs_phi)) {
        mt->max_abs_phi = fabs(phi);
        mt->t_max_abs_phi = t;
    }
    mt->max_abs_ay = rr_run_max(mt->max_abs_ay, fabs(out->ay));
    mt->max_abs_r = rr_run_max(mt->max_abs_r, fabs(s[RR_S_R]));
    mt->max_abs_beta = rr_run_max(mt->max_abs_beta, fabs(out->beta));
    mt->max_abs_ltr = rr_run_max(mt->max_abs_ltr, fabs(out->ltr));
    mt->max_cg_rise = rr_run_max(mt->max_cg_rise, out->cg_rise);

    /* rollover and spin-out */
    if (out->rcf < 0.0) {
        if (isnan(mt->t_rcf_negative))
            mt->t_rcf_negative = t;
        if (mt->rcf_open < 0)
            mt->rcf_open = open_event(mt, RR_EV_RCF_NEGATIVE, -1, t);
    } else {
        close_event(mt, &mt->rcf_open, t);
    }
    if (fabs(out->beta) > m->opts.spinout_beta) {
        if (isnan(mt->t_spinout))
            mt->t_spinout = t;
        if (mt->spin_open < 0)
            mt->spin_open = open_event(mt, RR_EV_SPINOUT, -1, t);
    } else {
        close_event(mt, &mt->spin_open, t);
    }

    /* wheel lift, per wheel and two-wheel per side */
    for (int i = 0; i < 4; i++) {
        if (out->lifted[i]) {
            if (isnan(mt->t_first_lift))
                mt->t_first_lift = t;
            if (mt->lift_open[i] < 0)
                mt->lift_open[i] = open_event(mt, RR_EV_WHEEL_LIFT, i, t);
            if (mt->lift_open[i] >= 0)
                mt->events[mt->lift_open[i]].max_gap =
                    rr_run_max(mt->events[mt->lift_open[i]].max_gap, out->gap[i]);
            mt->max_gap[i] = rr_run_max(mt->max_gap[i], out->gap[i]);
        } else {
            close_event(mt, &mt->lift_open[i], t);
        }
    }
    const int twl = rr_two_wheel_side(out->gap);
    for (int side = 0; side < 2; side++) {
        int f = side == 0 ? 0 : 1, r = side == 0 ? 2 : 3;
        int on = out->lifted[f] && out->lifted[r] && twl == (side == 0 ? 1 : -1);
        if (on) {
            if (isnan(mt->t_two_wheel_lift))
                mt->t_two_wheel_lift = t;
            if (mt->twl_open[side] < 0)
                mt->twl_open[side] = open_event(mt, RR_EV_TWO_WHEEL_LIFT, side == 0 ? +1 : -1, t);
            if (mt->twl_open[side] >= 0) {
                rr_event *e = &mt->events[mt->twl_open[side]];
                e->max_gap = fmax(e->max_gap, fmin(out->gap[f], out->gap[r]));
            }
        } else {
            close_event(mt, &mt->twl_open[side], t);
        }
    }

    /* per-cycle statistics for sine runs */
    if (mt->n_cycles > 0)
        rr_cycles_feed(&mt->cycle_acc, mt->cycles, t, out->rcf, out->ay, out->cg_rise, phi,
                       out->phidd);
}

void rr_metrics_rolled_over(rr_metrics *mt, double t, const rr_tip_geom *g, const rr_outputs *out) {
    if (!isnan(mt->t_rolled_over))
        return;
    /* tipping: from the later of the two-wheel lift on the pivot's side and the roll's growth */
    int idx = mt->twl_open[g->side > 0 ? 0 : 1];
    if (idx >= 0) {
        double t0 = mt->events[idx].t_start;
        if (!isnan(mt->t_roll_grows) && mt->t_roll_grows > t0)
            t0 = mt->t_roll_grows;
        mt->t_tipping = t0;
        int k = open_event(mt, RR_EV_TIPPING, g->side, t0);
        if (k >= 0)
            mt->events[k].t_end = t;
        if (isnan(mt->t_state[RR_RS_TIPPING]))
            mt->t_state[RR_RS_TIPPING] = t0;
    }
    mt->t_rolled_over = t;
    mt->phi_tip = g->phi_tip;
    mt->ay_rolled_over = out ? out->ay : NAN;
    open_event(mt, RR_EV_ROLLED_OVER, g->side, t);
    enter_state(mt, RR_RS_ROLLED_OVER, t);
}

void rr_metrics_finish(rr_metrics *mt, const rr_model *m, const rr_maneuver *man, double t_end) {
    (void)m;
    (void)man;
    (void)t_end;
    /* open events stay open: t_end = INFINITY says "still on at the end of the run" */
    rr_cycles_finish(&mt->cycle_acc, mt->cycles, mt->t_spinout);
    if (!isfinite(mt->min_rcf))
        mt->min_rcf = NAN;
}
