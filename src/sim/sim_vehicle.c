/* sim_vehicle.c - the default vehicle (paper Table A1 + SPEC.md section 2), validity checks,
 * static loads, the 3-DOF parameters derived from it (paper Table A2), option defaults.
 *
 * Static equilibrium: the sprung weight is carried by the springs in proportion to the axle
 * distances (front axle ms*g*b/(a+b)), split equally left/right; each tyre carries its spring
 * preload plus its unsprung weight. These preloads are carried explicitly (SPEC 3: eqs. 14 and 20
 * are increments; the loads must be clipped at zero).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_rules.h"
#include "rollreplay/rr_sim.h"

void rr_vehicle_default(rr_vehicle *veh) {
    memset(veh, 0, sizeof *veh);
    strcpy(veh->name, "paper-table-a1");
    veh->ms = 1350.0;
    for (int i = 0; i < 4; i++) {
        veh->mu[i] = 42.0;
        veh->ks[i] = 20000.0;
        veh->cs[i] = 1500.0;
    }
    veh->Ixx = 380.0;
    veh->Iyy = 1000.0; /* "Iyy-m" is the sprung pitch inertia (SPEC 2) */
    veh->Izz = 2240.0;
    veh->Ixz = 0.0;
    veh->Izz_u = 1.0;
    veh->a = 1.253;
    veh->b = 1.508;
    veh->tf = 0.75;
    veh->tr = 0.75;
    veh->hs = 0.3;
    veh->hra = 0.30; /* SPEC 2: hs + hra = 0.6 m, SSF 1.25 */
    veh->ks_scale = 1.0;
    veh->cs_scale = 1.0;
    veh->kt = 200000.0;
    veh->steer_ratio = 20.0;
    veh->c_delta_phi = 0.07; /* "Pdr-Pfai" (SPEC 2, 3) */
    veh->c_gamma = 0.8;      /* "Pdf-Pfai" */
    veh->tyre_radius = 0.0;  /* 0: the scene loader takes UNLOADED_RADIUS from the .tir */
}

/* The one table of vehicle limits: rr_vehicle_check applies it, the scene loader takes each
 * vehicle key's range from it (rr_vehicle_limit_find) and docs/scene-format.md is generated from
 * that (issue 14: the docs said cs_scale >= 0 and hs >= 0 while this check said > 0). */
#define VL(name, n, kind)                                                                          \
    { #name, offsetof(rr_vehicle, name), n, kind }
static const rr_vehicle_limit limits[] = {
    VL(ms, 1, RR_VLIM_POS),          VL(mu, 4, RR_VLIM_POS),
    VL(Ixx, 1, RR_VLIM_POS),         VL(Iyy, 1, RR_VLIM_POS),
    VL(Izz, 1, RR_VLIM_POS),         VL(Ixz, 1, RR_VLIM_FINITE),
    VL(Izz_u, 1, RR_VLIM_NONNEG),    VL(a, 1, RR_VLIM_POS),
    VL(b, 1, RR_VLIM_POS),           VL(tf, 1, RR_VLIM_POS),
    VL(tr, 1, RR_VLIM_POS),          VL(hs, 1, RR_VLIM_POS),
    VL(hra, 1, RR_VLIM_NONNEG),      VL(ks, 4, RR_VLIM_POS),
    VL(cs, 4, RR_VLIM_NONNEG),       VL(ks_scale, 1, RR_VLIM_POS),
    VL(cs_scale, 1, RR_VLIM_POS),    VL(kt, 1, RR_VLIM_POS),
    VL(steer_ratio, 1, RR_VLIM_POS), VL(c_delta_phi, 1, RR_VLIM_FINITE),
    VL(c_gamma, 1, RR_VLIM_FINITE),  VL(tyre_radius, 1, RR_VLIM_POS),
};
#undef VL

const rr_vehicle_limit *rr_vehicle_limits(int *n) {
    *n = (int)(sizeof limits / sizeof limits[0]);
    return limits;
}

const rr_vehicle_limit *rr_vehicle_limit_find(const char *name) {
    for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++)
        if (!strcmp(limits[i].name, name))
            return &limits[i];
    return NULL;
}

int rr_vehicle_check(const rr_vehicle *veh, rr_diag *d) {
    static const char *const words[] = {"a positive finite number", "a non-negative finite number",
                                        "a finite number"};
    for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
        const rr_vehicle_limit *l = &limits[i];
        const double *x = (const double *)(const void *)((const char *)veh + l->off);
        for (int k = 0; k < l->n; k++) {
            int ok = isfinite(x[k]) && (l->kind == RR_VLIM_FINITE ||
                                        (l->kind == RR_VLIM_POS ? x[k] > 0.0 : x[k] >= 0.0));
            if (!ok) {
                char key[32];
                if (l->n > 1)
                    snprintf(key, sizeof key, "%s[%d]", l->name, k);
                else
                    snprintf(key, sizeof key, "%s", l->name);
                rr_diag_set(d, NULL, 0, key, words[l->kind], NULL, NULL);
                return RR_ERANGE;
            }
        }
    }
    if (veh->Ixx * veh->Izz - veh->Ixz * veh->Ixz <= 0.0) {
        rr_diag_set(d, NULL, 0, "Ixz", "|Ixz| < sqrt(Ixx*Izz)", NULL, NULL);
        return RR_ERANGE;
    }
    return RR_OK;
}

void rr_static_loads(const rr_model *m, double fz0[4]) {
    const rr_vehicle *v = &m->veh;
    double L = v->a + v->b;
    double front = v->ms * RR_G * v->b / L, rear = v->ms * RR_G * v->a / L;
    fz0[0] = 0.5 * front + v->mu[0] * RR_G;
    fz0[1] = 0.5 * front + v->mu[1] * RR_G;
    fz0[2] = 0.5 * rear + v->mu[2] * RR_G;
    fz0[3] = 0.5 * rear + v->mu[3] * RR_G;
}

/* Table A2 from Table A1: the non-rolling mass is the four unsprung masses, lumped at their
 * common CG; distances are measured from the whole-vehicle CG; the roll stiffness and damping are
 * the springs' and dampers' at the track width (SPEC 2 consistency check: 45000 and 3375). */
void rr_segel_from_vehicle(const rr_vehicle *veh, rr_segel_params *sp) {
    memset(sp, 0, sizeof *sp);
    const double mu_f = veh->mu[0] + veh->mu[1], mu_r = veh->mu[2] + veh->mu[3];
    const double xs[4] = {veh->a, veh->a, -veh->b, -veh->b};
    const double ys[4] = {veh->tf, -veh->tf, veh->tr, -veh->tr};
    sp->ms = veh->ms;
    sp->mu = mu_f + mu_r;
    sp->m = sp->ms + sp->mu;
    /* unsprung CG x relative to the sprung CG, then the vehicle CG */
    double xu = (mu_f * veh->a - mu_r * veh->b) / sp->mu;
    double xcg = sp->mu * xu / sp->m;
    sp->c = -xcg;     /* sprung CG ahead of the vehicle CG */
    sp->e = xcg - xu; /* unsprung CG behind the vehicle CG */
    sp->a = veh->a - xcg;
    sp->b = veh->b + xcg;
    sp->Ixx_s = veh->Ixx;
    sp->Ixz_s = veh->Ixz;
    sp->Izz_s = veh->Izz;
    double izu = 0.0;
    for (int i = 0; i < 4; i++)
        izu += veh->mu[i] * ((xs[i] - xu) * (xs[i] - xu) + ys[i] * ys[i]) + veh->Izz_u;
    sp->Izz_u = izu;
    sp->tw = veh->tf + veh->tr;
    sp->hs = veh->hs;
    sp->hra = veh->hra;
    double kf = (veh->ks[0] + veh->ks[1]) * veh->tf * veh->tf * veh->ks_scale;
    double kr = (veh->ks[2] + veh->ks[3]) * veh->tr * veh->tr * veh->ks_scale;
    sp->k_roll = kf + kr;
    sp->k_roll_front_share = kf / (kf + kr);
    sp->c_roll = ((veh->cs[0] + veh->cs[1]) * veh->tf * veh->tf +
                  (veh->cs[2] + veh->cs[3]) * veh->tr * veh->tr) *
                 veh->cs_scale;
}

void rr_model_opts_default(rr_model_opts *o) {
    memset(o, 0, sizeof *o);
    o->kind = RR_MODEL_9DOF;
    o->frozen_unsprung = 0;
    o->load_path = RR_LOAD_ROLL_AXIS;
    o->slip = RR_SLIP_PAPER;
    o->aligning_moment = 1;
    o->spinout_beta = 15.0 * RR_DEG;
    o->stop_at_spinout = 0;
    o->after_rollover = RR_AFTER_STOP;
}

void rr_sim_opts_default(rr_sim_opts *o) {
    memset(o, 0, sizeof *o);
    o->dt = 1e-3;
    o->duration = 8.0;
    o->output_dt = 0.01;
    o->integrator = RR_INT_RK4;
    o->rtol = 1e-8;
    o->atol = 1e-10;
}

void rr_state_init_static(const rr_model *m, rr_state *st) {
    (void)m;
    memset(st, 0, sizeof *st);
}

double rr_rcf_static(const rr_vehicle *veh) { return rr_rcf(veh, 0.0, 0.0, 0.0, 0.0); }

double rr_ssf(const rr_vehicle *veh) { return (veh->tf + veh->tr) / (2.0 * (veh->hs + veh->hra)); }

double rr_rcf(const rr_vehicle *veh, double phi, double ay, double cg_rise, double phidd) {
    return rr_rcf_eq28(veh->tf, veh->tr, veh->hs, veh->hra, veh->Ixx, veh->ms, phi, ay, cg_rise,
                       phidd);
}
