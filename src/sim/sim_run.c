/* sim_run.c - a whole run as a recipe: inputs, step, metrics, record (STYLE 2.11).
 *
 * RK4 advances on the fixed grid t_k = k dt; a step that contains a maneuver breakpoint is split
 * there, so every kink of the hand-wheel program lies on a step boundary and the accuracy does
 * not depend on where the kink falls. DOPRI5 adapts its step and clips it to breakpoints and
 * output times. The derivative at each step end is evaluated once: it gives the outputs for the
 * metrics and the record, and it is the next step's first stage. Samples are recorded every
 * output_dt; the trajectory is sized before the loop (no allocation inside).
 * Validity (docs/rollover.md): the 9-DOF model ends at the tip-over (rr_tip_geometry's margin at
 * zero on two lifted wheels, or |phi| >= 90 deg). A row is recorded at that instant; then the run
 * stops (after_rollover: stop) or the roll-plane rigid body continues on the output grid until the
 * body's side meets the road and rests there (after_rollover: tip, rows with phase tip / rest).
 * A non-finite state stops the run with the time and the state named; the metrics then end at the
 * last finite step.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"

static const char *const state_names[RR_NSTATE] = {
    "x", "y",   "psi", "v",   "r",   "zs",  "w",   "phi", "p",  "theta",
    "q", "zu1", "zu2", "zu3", "zu4", "wu1", "wu2", "wu3", "wu4"};

static void record(rr_traj *traj, const rr_model *m, const rr_model_cache *mc, double t,
                   const double s[RR_NSTATE], const rr_outputs *o, int spun, int state) {
    double row[RR_TRAJ_NCH];
    double x = s[RR_S_X], y = s[RR_S_Y], psi = s[RR_S_PSI], v = s[RR_S_V], r = s[RR_S_R];
    if (m->opts.kind == RR_MODEL_3DOF) {
        /* the 3-DOF state lives at the whole-vehicle CG: report the sprung CG's ground point */
        const double c = mc->segel.c;
        x += c * cos(psi);
        y += c * sin(psi);
        v += c * r;
    }
    row[RR_CH_t] = t;
    row[RR_CH_swa] = o->swa;
    for (int i = 0; i < 4; i++) {
        row[RR_CH_delta1 + i] = o->delta[i];
        row[RR_CH_zu1 + i] = s[RR_S_ZU + i];
        row[RR_CH_fz1 + i] = o->fz[i];
        row[RR_CH_fy1 + i] = o->fy[i];
        row[RR_CH_mz1 + i] = o->mz[i];
        row[RR_CH_alpha1 + i] = o->alpha[i];
        row[RR_CH_gamma1 + i] = o->gamma[i];
        row[RR_CH_gap1 + i] = o->gap[i];
        row[RR_CH_lift1 + i] = o->lifted[i] ? 1.0 : 0.0;
    }
    row[RR_CH_x] = x;
    row[RR_CH_y] = y;
    row[RR_CH_psi] = psi;
    row[RR_CH_v] = v;
    row[RR_CH_r] = r;
    row[RR_CH_beta] = o->beta;
    row[RR_CH_phi] = s[RR_S_PHI];
    row[RR_CH_p] = s[RR_S_P];
    row[RR_CH_phidd] = o->phidd;
    row[RR_CH_theta] = s[RR_S_THETA];
    row[RR_CH_q] = s[RR_S_Q];
    row[RR_CH_zs] = s[RR_S_ZS];
    row[RR_CH_cgrise] = o->cg_rise;
    row[RR_CH_ay] = o->ay;
    row[RR_CH_ltrf] = o->ltr_f;
    row[RR_CH_ltrr] = o->ltr_r;
    row[RR_CH_ltr] = o->ltr;
    row[RR_CH_rcf] = o->rcf;
    row[RR_CH_spun] = spun ? 1.0 : 0.0;
    row[RR_CH_phase] = RR_PHASE_MODEL;
    row[RR_CH_state] = state;
    row[RR_CH_tilt] = 0.0;
    const int st = rr_traj_append(traj, row);
    RR_ASSERT(st == RR_OK); /* rr_simulate reserved a row for every sample before the loop */
}

/* the tip-over test at a step end (docs/rollover.md R6): both wheels of one side off the road
 * and the total CG over the outer contact line, or the body rolled to 90 deg; fills g */
static int tipped_over(const rr_model *m, const double s[RR_NSTATE], const rr_outputs *o,
                       rr_tip_geom *g) {
    if (m->opts.kind != RR_MODEL_9DOF)
        return 0; /* the 3-DOF model has no wheels to lift: its validity is not this one's */
    int side = (o->lifted[0] && o->lifted[2]) ? 1 : (o->lifted[1] && o->lifted[3]) ? -1 : 0;
    if (side == 0 && fabs(s[RR_S_PHI]) < 0.5 * RR_PI)
        return 0;
    if (side != 0 && side * s[RR_S_PHI] <= 0.0)
        return 0; /* the body must roll toward the wheels it pivots on */
    rr_tip_geometry(m, s, o, side, g);
    return g->margin <= 0.0 || fabs(s[RR_S_PHI]) >= 0.5 * RR_PI;
}

/* rows since the tipping began carry the tipping state (known only once the vehicle tipped) */
static void mark_tipping(rr_traj *traj, double t0, double t1) {
    if (isnan(t0) || !traj->col[RR_CH_t] || !traj->col[RR_CH_state])
        return; /* nothing recorded (a metrics-only run) */
    for (int i = traj->nrows - 1; i >= 0; i--) {
        double t = traj->col[RR_CH_t][i];
        if (t < t0)
            break;
        if (t < t1 && traj->col[RR_CH_state][i] < RR_RS_TIPPING)
            traj->col[RR_CH_state][i] = RR_RS_TIPPING;
    }
}

/* the roll-plane continuation (after_rollover: tip): the rigid vehicle rotates about the outer
 * contact line from the tip-over state until the body's roof edge meets the road, then rests.
 * Rows on the output grid after t_r up to the duration; the path and the model's channels that do
 * not belong to a rigid body (tyre forces, slip, RCF, ay) are frozen or NAN. */
static void continue_tip(rr_traj *traj, const rr_model *m, const rr_sim_opts *o, double t_r,
                         const double s[RR_NSTATE], const rr_outputs *out, const rr_tip_geom *g,
                         long next_out, long n_out, rr_run_result *res) {
    rr_rollplane rp;
    rr_rollplane_from_geom(m, g, out, &rp);
    const double sig = (double)g->side;
    double tilt = g->tilt, rate = sig * s[RR_S_P]; /* the shape is frozen: the body's roll rate */
    if (rate < 0.0)
        rate = 0.0;
    double t = t_r, base[RR_TRAJ_NCH];
    const int last = traj->nrows - 1;
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        base[c] = traj->present[c] && traj->col[c] ? traj->col[c][last] : NAN;
    /* frozen shape in the wheels' frame: heave relative to the wheels, wheels at their loaded
     * radius (zu = d0 - fz/kt gives that centre in the view), lifted ones hanging free */
    base[RR_CH_zs] = g->heave;
    double fz0[4];
    rr_static_loads(m, fz0);
    for (int i = 0; i < 4; i++) {
        base[RR_CH_zu1 + i] = m->veh.kt > 0 ? (fz0[i] - out->fz[i]) / m->veh.kt : 0.0;
        base[RR_CH_fy1 + i] = base[RR_CH_mz1 + i] = base[RR_CH_alpha1 + i] = NAN;
    }
    base[RR_CH_ay] = base[RR_CH_phidd] = base[RR_CH_rcf] = NAN;
    base[RR_CH_ltrf] = base[RR_CH_ltrr] = base[RR_CH_ltr] = NAN;
    base[RR_CH_state] = RR_RS_ROLLED_OVER;
    const double dt = o->dt;
    int phase = RR_PHASE_TIP;
    for (; next_out < n_out; next_out++) {
        const double t_out = (double)next_out * o->output_dt;
        if (t_out <= t_r + 1e-12)
            continue;
        while (phase == RR_PHASE_TIP && t < t_out - 1e-12) {
            double h = fmin(dt, t_out - t);
            double tn = tilt, rn = rate;
            rr_rollplane_step(&rp, h, &tn, &rn);
            if (tn >= rp.tilt_rest) {
                /* the side meets the road inside this step: stop there (linear in the step) */
                double f = (rp.tilt_rest - tilt) / (tn - tilt);
                t += f * h;
                tilt = rp.tilt_rest;
                rate = 0.0;
                phase = RR_PHASE_REST;
                res->t_rest = t;
                break;
            }
            tilt = tn;
            rate = rn;
            t += h;
        }
        double row[RR_TRAJ_NCH];
        memcpy(row, base, sizeof row);
        row[RR_CH_t] = t_out;
        row[RR_CH_phase] = phase;
        row[RR_CH_tilt] = sig * tilt;
        row[RR_CH_phi] = g->phi_rel + sig * tilt;
        row[RR_CH_p] = sig * rate;
        for (int i = 0; i < 4; i++) {
            const int inner = (g->side > 0) == (i % 2 == 0);
            const double ti = i < 2 ? m->veh.tf : m->veh.tr;
            row[RR_CH_gap1 + i] = inner ? 2.0 * ti * sin(tilt) : 0.0;
            row[RR_CH_lift1 + i] = inner ? 1.0 : 0.0;
            row[RR_CH_fz1 + i] = NAN;
        }
        const int st = rr_traj_append(traj, row);
        RR_ASSERT(st == RR_OK); /* reserved with the model's rows */
        res->t_end = t_out;
    }
}

int rr_run_explain(const rr_run_result *res, char *buf, size_t n) {
    if (!buf || n == 0)
        return 0;
    buf[0] = '\0';
    switch (res->status) {
    case RR_OK:
        return 0;
    case RR_ENONFINITE: {
        int k = snprintf(buf, n, "non-finite state at t = %.6f s:", res->t_fail);
        for (int i = 0; i < RR_NSTATE && k > 0 && k < (int)n; i++)
            k += snprintf(buf + k, n - (size_t)k, " %s=%.6g", state_names[i], res->s_fail[i]);
        return k < (int)n ? k : (int)n - 1;
    }
    case RR_EINVAL:
        return snprintf(buf, n, "dt, duration, output_dt and speed must be > 0");
    case RR_ERANGE:
        return snprintf(buf, n, "the trajectory metadata is full");
    default:
        return snprintf(buf, n, "%s", rr_strerror(res->status));
    }
}

/* ends the run with status st, d saying why (rr_run_explain's words) */
static int fail(rr_run_result *res, int st, rr_diag *d) {
    char why[512];
    res->status = st;
    rr_run_explain(res, why, sizeof why);
    rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "%s", why);
    return st;
}

/* a non-finite state ends the run: named, and the metrics closed at the last finite step */
static int stop_nonfinite(rr_run_result *res, const rr_model *m, const rr_maneuver *man, int rc,
                          double t, const double s[RR_NSTATE], double t_last_finite, rr_diag *d) {
    res->t_fail = t;
    memcpy(res->s_fail, s, sizeof res->s_fail);
    res->t_end = res->t_model_end = t_last_finite;
    rr_metrics_finish(&res->metrics, m, man, t_last_finite);
    return fail(res, rc, d);
}

/* the derivative at a step end (outputs for the metrics and the record, and the next step's
 * first stage) */
static int step_end(const rr_model *m, rr_model_cache *mc, const rr_steer *sr, const rr_state *st,
                    double k1[RR_NSTATE], rr_outputs *out) {
    return rr_derivs_cached(m, mc, st->s, rr_steer_eval(sr, st->t), k1, out);
}

int rr_simulate(const rr_model *m, const rr_maneuver *man, const rr_sim_opts *o, rr_traj *traj,
                rr_run_result *res, rr_progress_fn progress, void *user, rr_diag *d) {
    memset(res, 0, sizeof *res);
    res->t_rest = res->t_countersteer = res->t_fail = NAN;
    rr_diag_clear(d);
    rr_steer sr; /* the run's steering state: man stays as given */
    rr_steer_start(&sr, man);
    rr_metrics_init(&res->metrics, m, man);
    const char *bad = NULL;
    double val = 0.0;
    if (!(o->dt > 0))
        bad = "dt", val = o->dt;
    else if (!(o->duration > 0))
        bad = "duration", val = o->duration;
    else if (!(o->output_dt > 0))
        bad = "output_dt", val = o->output_dt;
    else if (!(m->u0 > 0))
        bad = "speed", val = m->u0;
    if (bad) {
        char found[64];
        snprintf(found, sizeof found, "%g", val);
        fail(res, RR_EINVAL, d);
        rr_diag_set(d, NULL, 0, bad, "a value > 0", found, NULL);
        return RR_EINVAL;
    }
    const long n_out = (long)floor(o->duration / o->output_dt + 1e-9) + 1;
    if (rr_traj_reserve(traj, traj->nrows + (int)n_out + 1) != RR_OK)
        return fail(res, RR_ENOMEM, d);
    if (rr_traj_set_model_meta(traj, m) != RR_OK)
        return fail(res, RR_ERANGE, d);

    rr_model_cache mc; /* the model's constants, once per run */
    rr_model_cache_init(m, &mc);
    mc.loads.period = o->integrator == RR_INT_RK4 ? 4 : 0; /* solves per step (rr_loads_warm) */
    rr_state st;
    rr_state_init_static(m, &st);
    rr_outputs out;
    double k1[RR_NSTATE];
    int rc = step_end(m, &mc, &sr, &st, k1, &out);
    if (rc)
        return stop_nonfinite(res, m, man, rc, st.t, st.s, st.t, d);
    res->n_derivs = 1;
    rr_metrics_update(&res->metrics, m, man, st.t, st.s, &out);
    record(traj, m, &mc, st.t, st.s, &out, 0, res->metrics.state);
    long next_out = 1;
    double last_progress = 0.0;
    rr_tip_geom tip;
    int rolled = 0;

    if (o->integrator == RR_INT_RK4) {
        const long steps_per_out = lround(o->output_dt / o->dt);
        const long n_steps = lround(o->duration / o->dt);
        for (long k = 0; k < n_steps; k++) {
            /* inputs and step: split at breakpoints inside (t_k, t_k+1] */
            const double t1 = (double)(k + 1) * o->dt;
            while (st.t < t1 - 1e-12) {
                double bp = rr_steer_next_breakpoint(&sr, st.t);
                double tn = bp < t1 - 1e-12 ? bp : t1;
                rr_state prev = st;
                double swa_end; /* the steer at st.t, which the step's last stage used */
                if ((rc = rr_rk4_step_k1(m, &mc, &sr, &st, tn - st.t, k1, &swa_end)))
                    return stop_nonfinite(res, m, man, rc, prev.t, prev.s, prev.t, d);
                if (st.t != tn) { /* t + (tn - t) rounded elsewhere than tn */
                    st.t = tn;
                    swa_end = rr_steer_eval(&sr, st.t);
                }
                res->n_steps++;
                rc = rr_derivs_cached(m, &mc, st.s, swa_end, k1, &out);
                res->n_derivs += 4;
                if (rc)
                    return stop_nonfinite(res, m, man, rc, st.t, st.s, prev.t, d);
            }
            /* metrics, feedback, validity, record */
            rr_metrics_update(&res->metrics, m, man, st.t, st.s, &out);
            if (rr_steer_observe(&sr, st.t, st.s[RR_S_P])) {
                /* the countersteer starts here: the next step's first stage sees it */
                res->t_countersteer = st.t;
                if ((rc = step_end(m, &mc, &sr, &st, k1, &out)))
                    return stop_nonfinite(res, m, man, rc, st.t, st.s, st.t, d);
            }
            int spun = !isnan(res->metrics.t_spinout);
            if ((rolled = tipped_over(m, st.s, &out, &tip)))
                rr_metrics_rolled_over(&res->metrics, st.t, &tip, &out);
            if (((k + 1) % steps_per_out == 0 && next_out < n_out) || rolled) {
                record(traj, m, &mc, st.t, st.s, &out, spun, res->metrics.state);
                if ((k + 1) % steps_per_out == 0)
                    next_out++;
            }
            if (rolled || (spun && m->opts.stop_at_spinout))
                break;
            if (progress && st.t - last_progress >= 0.01 * o->duration) {
                progress(user, st.t, o->duration);
                last_progress = st.t;
            }
        }
    } else {
        double h = o->dt;
        const double hmax = o->output_dt;
        double y[RR_NSTATE], k7[RR_NSTATE], err;
        while (next_out < n_out) {
            const double t_out = (double)next_out * o->output_dt;
            double bp = rr_steer_next_breakpoint(&sr, st.t);
            double limit = bp < t_out ? bp : t_out;
            if (h > hmax)
                h = hmax;
            int hits = 0;
            double hh = h;
            if (st.t + hh >= limit - 1e-12) {
                hh = limit - st.t;
                hits = 1;
            }
            rc = rr_dopri5_try(m, &mc, &sr, &st, hh, k1, o->rtol, o->atol, y, k7, &err);
            res->n_derivs += 6;
            if (rc == RR_OK && err <= 1.0) {
                const double t_prev = st.t;
                memcpy(st.s, y, sizeof y);
                st.t = hits ? limit : st.t + hh;
                res->n_steps++;
                if ((rc = step_end(m, &mc, &sr, &st, k1, &out)))
                    return stop_nonfinite(res, m, man, rc, st.t, st.s, t_prev, d);
                rr_metrics_update(&res->metrics, m, man, st.t, st.s, &out);
                if (rr_steer_observe(&sr, st.t, st.s[RR_S_P])) {
                    res->t_countersteer = st.t;
                    if ((rc = step_end(m, &mc, &sr, &st, k1, &out)))
                        return stop_nonfinite(res, m, man, rc, st.t, st.s, st.t, d);
                }
                int spun = !isnan(res->metrics.t_spinout);
                if ((rolled = tipped_over(m, st.s, &out, &tip)))
                    rr_metrics_rolled_over(&res->metrics, st.t, &tip, &out);
                int on_grid = hits && limit == t_out;
                if (on_grid || rolled)
                    record(traj, m, &mc, st.t, st.s, &out, spun, res->metrics.state);
                if (on_grid)
                    next_out++;
                if (rolled || (spun && m->opts.stop_at_spinout))
                    break;
                double fac = err > 0 ? 0.9 * pow(err, -0.2) : 5.0;
                h = hh * fmin(5.0, fmax(0.2, fac));
                if (hits && hh < h)
                    h = fmax(h, hh);
            } else {
                res->n_rejected++;
                if (rc == RR_OK) {
                    h = hh * fmax(0.1, 0.9 * pow(err, -0.25));
                } else {
                    h = 0.25 * hh;
                }
                if (h < 1e-10)
                    return stop_nonfinite(res, m, man, RR_ENONFINITE, st.t, st.s, st.t, d);
            }
            if (progress && st.t - last_progress >= 0.01 * o->duration) {
                progress(user, st.t, o->duration);
                last_progress = st.t;
            }
        }
    }
    res->t_end = res->t_model_end = st.t;
    res->n_load_solves = mc.loads.solves;
    res->n_load_evals = mc.loads.evals;
    res->n_load_linear = mc.loads.linear;
    res->n_load_slopes = mc.loads.slopes;
    if (rolled) {
        mark_tipping(traj, res->metrics.t_tipping, res->metrics.t_rolled_over);
        if (m->opts.after_rollover == RR_AFTER_TIP)
            continue_tip(traj, m, o, st.t, st.s, &out, &tip, next_out, n_out, res);
    }
    rr_metrics_finish(&res->metrics, m, man, res->t_model_end);
    if (progress)
        progress(user, res->t_end, o->duration);
    return res->status = RR_OK;
}

#define PUT_S(key, val)                                                                            \
    if (!st)                                                                                       \
    st = rr_traj_meta_put_str(tr, RR_META_##key, val)
#define PUT_N(key, val)                                                                            \
    if (!st)                                                                                       \
    st = rr_traj_meta_put_num(tr, RR_META_##key, val)

int rr_traj_set_model_meta(rr_traj *tr, const rr_model *m) {
    const rr_vehicle *v = &m->veh;
    /* the tyre is named by its file name only, not its directory */
    const char *tyre = strrchr(v->tyre[0].source, '/');
    tyre = tyre ? tyre + 1 : v->tyre[0].source;
    int st = RR_OK;
    PUT_N(format, RR_TRAJ_FORMAT_VERSION);
    PUT_S(program, "rollreplay");
    PUT_S(version, rr_version());
    PUT_S(model, m->opts.kind == RR_MODEL_3DOF ? "3dof" : "9dof");
    PUT_N(frozen_unsprung, m->opts.frozen_unsprung);
    PUT_S(load_path, m->opts.load_path == RR_LOAD_PAPER ? "paper" : "roll_axis");
    if (!st)
        st = rr_traj_set_vehicle_meta(tr, m);
    PUT_N(spinout_beta, m->opts.spinout_beta);
    PUT_S(after_rollover, m->opts.after_rollover == RR_AFTER_TIP ? "tip" : "stop");
    if (tyre[0])
        PUT_S(tyre, tyre);
    return st;
}

int rr_traj_set_vehicle_meta(rr_traj *tr, const rr_model *m) {
    const rr_vehicle *v = &m->veh;
    double fz0[4];
    rr_static_loads(m, fz0);
    int st = RR_OK;
    PUT_S(vehicle, v->name);
    PUT_N(u0, m->u0);
    PUT_N(a, v->a);
    PUT_N(b, v->b);
    PUT_N(tf, v->tf);
    PUT_N(tr, v->tr);
    PUT_N(hs, v->hs);
    PUT_N(hra, v->hra);
    PUT_N(ms, v->ms);
    PUT_N(Ixx, v->Ixx);
    PUT_N(ks_scale, v->ks_scale);
    PUT_N(tyre_radius, v->tyre_radius);
    PUT_N(kt, v->kt);
    PUT_N(steer_ratio, v->steer_ratio);
    PUT_N(c_delta_phi, v->c_delta_phi);
    PUT_N(c_gamma, v->c_gamma);
    PUT_N(fz0_1, fz0[0]);
    PUT_N(fz0_2, fz0[1]);
    PUT_N(fz0_3, fz0[2]);
    PUT_N(fz0_4, fz0[3]);
    PUT_N(rcf_static, rr_rcf_static(v));
    PUT_N(ssf, rr_ssf(v));
    return st;
}
#undef PUT_S
#undef PUT_N
