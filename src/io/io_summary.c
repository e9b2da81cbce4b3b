/* io_summary.c - DIR/summary.json (json-c): program, inputs with SHA-256, vehicle numbers, model,
 * maneuver, integrator statistics, metrics, events and per-cycle statistics of one run. NAN is
 * written as null; an event still on at the end (t_end = INFINITY) as "t_end_s": null with
 * "open": true. Wheels are numbered 1..4 as in the paper. Doubles are printed with the shortest of
 * %.15g / %.17g that reads back exactly, so the file is deterministic and lossless. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "io_scene_files.h"
#include "rollreplay/rr_scene.h"

static json_object *num(double v) {
    if (!isfinite(v))
        return NULL; /* json-c: NULL is null */
    char buf[40];
    snprintf(buf, sizeof buf, "%.15g", v);
    if (strtod(buf, NULL) != v)
        snprintf(buf, sizeof buf, "%.17g", v);
    return json_object_new_double_s(v, buf);
}

static void put(json_object *o, const char *k, json_object *v) { json_object_object_add(o, k, v); }
static void put_num(json_object *o, const char *k, double v) { put(o, k, num(v)); }
static void put_int(json_object *o, const char *k, long v) { put(o, k, json_object_new_int64(v)); }
static void put_bool(json_object *o, const char *k, int v) {
    put(o, k, json_object_new_boolean(v));
}
static void put_str(json_object *o, const char *k, const char *s) {
    put(o, k, s ? json_object_new_string(s) : NULL);
}

static json_object *num4(const double v[4]) {
    json_object *a = json_object_new_array();
    for (int i = 0; i < 4; i++)
        json_object_array_add(a, num(v[i]));
    return a;
}

/* path and SHA-256 of an input file ("" = none: both null) */
static void put_file(json_object *o, const char *pkey, const char *skey, const char *path,
                     rr_scene_files *fc) {
    char hex[65];
    if (!path || !path[0]) {
        put(o, pkey, NULL);
        put(o, skey, NULL);
        return;
    }
    put_str(o, pkey, path);
    put_str(o, skey, io_files_sha256(fc, path, hex, NULL) == RR_OK ? hex : NULL);
}

static json_object *build(const rr_scene *sc, const rr_run_result *res) {
    const rr_vehicle *v = &sc->model.veh;
    const rr_metrics *mt = &res->metrics;
    json_object *root = json_object_new_object();

    json_object *prog = json_object_new_object();
    put_str(prog, "name", "rollreplay");
    put_str(prog, "version", rr_version());
    put(root, "program", prog);

    json_object *scene = json_object_new_object();
    put_str(scene, "name", sc->name);
    put_file(scene, "path", "sha256", sc->path, sc->files);
    put_str(scene, "description", sc->description);
    put(root, "scene", scene);

    json_object *veh = json_object_new_object();
    put_str(veh, "name", v->name);
    put_file(veh, "path", "sha256", sc->vehicle_path, sc->files);
    put_num(veh, "ms", v->ms);
    put(veh, "mu", num4(v->mu));
    put_num(veh, "Ixx", v->Ixx);
    put_num(veh, "Iyy", v->Iyy);
    put_num(veh, "Izz", v->Izz);
    put_num(veh, "Ixz", v->Ixz);
    put_num(veh, "Izz_u", v->Izz_u);
    put_num(veh, "a", v->a);
    put_num(veh, "b", v->b);
    put_num(veh, "tf", v->tf);
    put_num(veh, "tr", v->tr);
    put_num(veh, "hs", v->hs);
    put_num(veh, "hra", v->hra);
    put(veh, "ks", num4(v->ks));
    put(veh, "cs", num4(v->cs));
    put_num(veh, "ks_scale", v->ks_scale);
    put_num(veh, "cs_scale", v->cs_scale);
    put_num(veh, "kt", v->kt);
    put_num(veh, "steer_ratio", v->steer_ratio);
    put_num(veh, "c_delta_phi", v->c_delta_phi);
    put_num(veh, "c_gamma", v->c_gamma);
    put_num(veh, "tyre_radius", v->tyre_radius);
    put(root, "vehicle", veh);

    json_object *tyre = json_object_new_object();
    put_file(tyre, "path", "sha256", sc->tyre_path, sc->files);
    if (sc->tyre_path_rear[0] && strcmp(sc->tyre_path_rear, sc->tyre_path) != 0)
        put_file(tyre, "rear_path", "rear_sha256", sc->tyre_path_rear, sc->files);
    put_int(tyre, "fittyp", v->tyre[0].fittyp);
    put_int(tyre, "mf_version", v->tyre[0].mf_version);
    json_object *scal = json_object_new_object();
    for (int i = 0; i < sc->n_tyre_overrides; i++)
        put_num(scal, sc->tyre_overrides[i].key, sc->tyre_overrides[i].value);
    put(tyre, "scaling", scal);
    put(root, "tyre", tyre);

    json_object *model = json_object_new_object();
    const rr_model_opts *o = &sc->model.opts;
    put_str(model, "type", o->kind == RR_MODEL_3DOF ? "3dof" : "9dof");
    put_bool(model, "frozen_unsprung", o->frozen_unsprung);
    put_str(model, "load_path", o->load_path == RR_LOAD_PAPER ? "paper" : "roll_axis");
    put_str(model, "slip", o->slip == RR_SLIP_ATAN2 ? "atan2" : "paper");
    put_bool(model, "aligning_moment", o->aligning_moment);
    put_num(model, "spinout_beta_rad", o->spinout_beta);
    put_bool(model, "stop_at_spinout", o->stop_at_spinout);
    put_str(model, "after_rollover", o->after_rollover == RR_AFTER_TIP ? "tip" : "stop");
    put(root, "model", model);

    json_object *man = json_object_new_object();
    const rr_maneuver *m = &sc->maneuver;
    put_str(man, "type", rr_maneuver_kind_name(m->kind));
    put_num(man, "start_s", m->start_s);
    put_num(man, "amplitude_rad", m->amplitude_rad);
    put_num(man, "rate_radps", m->rate_radps);
    put_num(man, "dwell_s", m->dwell_s);
    put_num(man, "hold_s", m->hold_s);
    put_bool(man, "roll_rate_feedback", m->roll_rate_feedback);
    put_num(man, "feedback_roll_rate_radps", m->feedback_roll_rate_radps);
    put_num(man, "frequency_hz", m->frequency_hz);
    put_int(man, "cycles", m->cycles);
    put_str(man, "direction", m->direction < 0 ? "right" : "left");
    if (m->kind == RR_MAN_TABLE) {
        put_file(man, "table", "table_sha256", sc->table_path, sc->files);
        put_int(man, "table_points", m->n_table);
    }
    put(root, "maneuver", man);
    put_num(root, "speed_mps", sc->model.u0);

    json_object *sim = json_object_new_object();
    put_str(sim, "integrator", sc->sim.integrator == RR_INT_DOPRI5 ? "dopri5" : "rk4");
    put_num(sim, "dt_s", sc->sim.dt);
    put_num(sim, "output_dt_s", sc->sim.output_dt);
    if (sc->sim.integrator == RR_INT_DOPRI5) {
        put_num(sim, "rtol", sc->sim.rtol);
        put_num(sim, "atol", sc->sim.atol);
    }
    put_num(sim, "duration_s", sc->sim.duration);
    put_num(sim, "t_end_s", res->t_end);
    put_num(sim, "t_model_end_s", res->t_model_end);
    put_num(sim, "t_rest_s", res->t_rest);
    put_str(sim, "status", res->status == RR_OK ? "ok" : rr_strerror(res->status));
    char why[512];
    put_str(sim, "error", rr_run_explain(res, why, sizeof why) > 0 ? why : NULL);
    put_int(sim, "steps", res->n_steps);
    put_int(sim, "rejected_steps", res->n_rejected);
    put_int(sim, "derivative_evaluations", res->n_derivs);
    put(root, "simulation", sim);

    json_object *met = json_object_new_object();
    put_num(met, "ssf", mt->ssf);
    put_num(met, "rcf_static", mt->rcf_static);
    put_num(met, "min_rcf", mt->min_rcf);
    put_num(met, "t_min_rcf_s", mt->t_min_rcf);
    put_str(met, "state_at_end", rr_roll_state_name(mt->state));
    put_str(met, "worst_state", rr_roll_state_name(mt->worst_state));
    json_object *sts = json_object_new_object();
    for (int k = 0; k < RR_RS_COUNT; k++)
        put_num(sts, rr_roll_state_name(k), mt->t_state[k]);
    put(met, "t_state_first_s", sts);
    put_num(met, "t_rcf_below_zero_s", mt->t_rcf_negative);
    put_num(met, "t_tipping_s", mt->t_tipping);
    put_num(met, "t_rolled_over_s", mt->t_rolled_over);
    put_num(met, "phi_tip_rad", mt->phi_tip);
    put_num(met, "ay_rolled_over_mps2", mt->ay_rolled_over);
    put_num(met, "t_spinout_s", mt->t_spinout);
    put_num(met, "t_first_lift_s", mt->t_first_lift);
    put_num(met, "t_two_wheel_lift_s", mt->t_two_wheel_lift);
    put_num(met, "max_abs_phi_rad", mt->max_abs_phi);
    put_num(met, "t_max_abs_phi_s", mt->t_max_abs_phi);
    put_num(met, "max_abs_ay_mps2", mt->max_abs_ay);
    put_num(met, "max_abs_r_radps", mt->max_abs_r);
    put_num(met, "max_abs_beta_rad", mt->max_abs_beta);
    put_num(met, "max_abs_ltr", mt->max_abs_ltr);
    put_num(met, "max_cg_rise_m", mt->max_cg_rise);
    put(met, "max_gap_m", num4(mt->max_gap));
    put(root, "metrics", met);

    json_object *evs = json_object_new_array();
    int nev = mt->n_events < RR_MAX_EVENTS ? mt->n_events : RR_MAX_EVENTS;
    for (int i = 0; i < nev; i++) {
        const rr_event *e = &mt->events[i];
        json_object *ev = json_object_new_object();
        put_str(ev, "kind", rr_event_kind_name(e->kind));
        if (e->kind == RR_EV_WHEEL_LIFT && e->wheel >= 0 && e->wheel < 4)
            put_int(ev, "wheel", e->wheel + 1);
        else
            put(ev, "wheel", NULL);
        if (e->kind == RR_EV_TWO_WHEEL_LIFT || e->kind == RR_EV_TIPPING ||
            e->kind == RR_EV_ROLLED_OVER)
            put_str(ev, "side", e->wheel > 0 ? "left" : "right"); /* the lifted side */
        else
            put(ev, "side", NULL);
        put_num(ev, "t_start_s", e->t_start);
        put_num(ev, "t_end_s", e->t_end);
        if (isinf(e->t_end))
            put_bool(ev, "open", 1);
        if (e->kind == RR_EV_WHEEL_LIFT || e->kind == RR_EV_TWO_WHEEL_LIFT)
            put_num(ev, "max_gap_m", e->max_gap);
        else
            put(ev, "max_gap_m", NULL);
        json_object_array_add(evs, ev);
    }
    put(root, "events", evs);

    json_object *cyc = json_object_new_array();
    int nc = mt->n_cycles < RR_MAX_CYCLES ? mt->n_cycles : RR_MAX_CYCLES;
    for (int i = 0; i < nc; i++) {
        const rr_cycle_stats *c = &mt->cycles[i];
        json_object *co = json_object_new_object();
        put_int(co, "index", c->index);
        put_num(co, "t0_s", c->t0);
        put_num(co, "t1_s", c->t1);
        put_num(co, "min_rcf", c->min_rcf);
        put_num(co, "max_abs_ay_mps2", c->max_abs_ay);
        put_num(co, "max_cg_rise_m", c->max_cg_rise);
        put_num(co, "max_abs_phi_rad", c->max_abs_phi);
        put_num(co, "max_abs_phidd_radps2", c->max_abs_phidd);
        put_num(co, "lag_s", c->lag_s);
        put_bool(co, "after_spinout", c->after_spinout);
        json_object_array_add(cyc, co);
    }
    put(root, "cycles", cyc);
    return root;
}

static int write_json(FILE *f, void *user) {
    json_object *root = user;
    const char *s = json_object_to_json_string_ext(
        root, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED | JSON_C_TO_STRING_NOSLASHESCAPE);
    if (!s)
        return RR_ENOMEM;
    if (fputs(s, f) < 0 || fputc('\n', f) == EOF)
        return RR_EIO;
    return RR_OK;
}

int rr_summary_write(const char *path, const rr_scene *sc, const rr_run_result *res, rr_diag *d) {
    return rr_summary_write_extra(path, sc, res, NULL, NULL, 0, d);
}

int rr_summary_write_extra(const char *path, const rr_scene *sc, const rr_run_result *res,
                           const char *extra_key, const char *extra_json, unsigned write_flags,
                           rr_diag *d) {
    RR_ASSERT(path && sc && res);
    json_object *root = build(sc, res);
    if (!root)
        return RR_ENOMEM;
    if (extra_key && extra_json) {
        json_object *extra = json_tokener_parse(extra_json);
        if (!extra) {
            json_object_put(root);
            rr_diag_set(d, path, 0, extra_key, "a JSON value", NULL, "bad extra summary object");
            return RR_EINVAL;
        }
        put(root, extra_key, extra);
    }
    int st = rr_write_atomic_ex(path, (int)write_flags, write_json, root, d);
    json_object_put(root);
    return st;
}
