/* sim_internal.h - integrator entry points shared inside src/sim (not public API). */
#ifndef RR_SIM_INTERNAL_H
#define RR_SIM_INTERNAL_H

#include "rollreplay/rr_sim.h"

/* Model constants the derivative needs at every call, computed once per run by
 * rr_model_cache_init (rr_simulate, rr_step_rk4) and valid while the model is unchanged. */
typedef struct rr_model_cache {
    double xi[4], yi[4];       /* wheel positions in vehicle axes */
    double fz0[4];             /* static wheel loads (rr_static_loads) */
    double fs0[4];             /* spring preloads fz0 - mu g */
    double ks[4], cs[4];       /* ks * ks_scale, cs * cs_scale */
    double fz0_kt[4];          /* static tyre deflections fz0 / kt */
    double mtot;               /* ms + sum mu */
    double mu_sum, mu_x, mu_y; /* sum mu, sum mu x, sum mu y over the unsprung masses */
    double mu_izz;             /* sum mu (x^2 + y^2) + Izz_u: their yaw inertia about the origin */
    rr_tyre_prep tyre[2];      /* prepared front and rear tyres (point into the model) */
    rr_tyre_axles_prep axles;  /* both, for the four wheels at once (points to tyre[]) */
    rr_segel_params segel;     /* the 3-DOF model's parameters (rr_segel_from_vehicle) */
} rr_model_cache;
void rr_model_cache_init(const rr_model *m, rr_model_cache *c);

/* rr_derivs with the model's cache (same results). */
int rr_derivs_cached(const rr_model *m, const rr_model_cache *c, const double s[RR_NSTATE],
                     double swa, double ds[RR_NSTATE], rr_outputs *out);

/* Shared by the 9-DOF and 3-DOF models (sim_wheel.c). */
/* Solves the n x n SPD system A x = b in place by Cholesky: RR_OK, or RR_ENONFINITE if A is not
 * SPD. */
int rr_chol_solve(int n, double A[5][5], double b[5]);
/* Slip angle of a wheel at (xi, yi) steered by delta: eqs. 26-27 or atan2 (model option). */
double rr_slip_angle(const rr_model *m, double v, double r, double xi, double yi, double delta);
/* Tyre lateral forces and aligning moments of the four wheels from loads fz (>= 0). */
void rr_tyre_forces4(const rr_model *m, const rr_model_cache *c, const double alpha[4],
                     const double gamma[4], const double fz[4], double fy[4], double mz[4]);
/* Roll-axis load path: vertical link couple per wheel (upward on unsprung mass i), 0 for the
 * paper load path. */
void rr_link_couple(const rr_model *m, const rr_model_cache *c, double h_rc, const double fy_sv[4],
                    double J[4]);
/* Copies the per-wheel steer, loads, forces, slip and camber into out and computes the LTR per
 * axle and whole from the loads (gap and lift flags are the model's to set). */
void rr_wheel_outputs(rr_outputs *out, const double delta[4], const double fz[4],
                      const double fy[4], const double mz[4], const double alpha[4],
                      const double gamma[4]);
/* 1 if all n values are finite: x * 0 is 0 for a finite x and NaN for inf or NaN, so the sums
 * stay 0 (in any order) unless one value is not finite. Inline: it runs twice per derivative. */
static inline int rr_all_finite(const double *x, int n) {
    double z0 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
    int i = 0;
    for (; i + 3 < n; i += 4) {
        z0 += x[i] * 0.0;
        z1 += x[i + 1] * 0.0;
        z2 += x[i + 2] * 0.0;
        z3 += x[i + 3] * 0.0;
    }
    for (; i < n; i++)
        z0 += x[i] * 0.0;
    return (z0 + z1) + (z2 + z3) == 0.0;
}
/* The 3-DOF Segel model's derivative (sim_segel3.c). */
int rr_segel_derivs(const rr_model *m, const rr_model_cache *c, const double s[RR_NSTATE],
                    double swa, double ds[RR_NSTATE], rr_outputs *out);

/* RK4 step of size h from st, with k1 = f(t, s) already evaluated. All or nothing. */
int rr_rk4_step_k1(const rr_model *m, const rr_model_cache *c, const rr_steer *sr, rr_state *st,
                   double h, const double k1[RR_NSTATE]);

/* One Dormand-Prince 5(4) trial step: y_out = 5th-order solution, k7_out = f(t+h, y_out) (the
 * next step's k1: FSAL), err_norm = RMS of the error estimate scaled by atol + rtol |y|. */
int rr_dopri5_try(const rr_model *m, const rr_model_cache *c, const rr_steer *sr,
                  const rr_state *st, double h, const double k1[RR_NSTATE], double rtol,
                  double atol, double y_out[RR_NSTATE], double k7_out[RR_NSTATE], double *err_norm);

/* Fast atan, sin, cos, sin and cos together, tan (sim_tyre_mf.c): within a few ulp of libm,
 * deterministic; libm's value outside their fast range (|x| >= 2^60 for atan, >= 1e5 for the
 * others) and for inf and NaN. */
double rr_fast_atan(double x);
double rr_fast_sin(double x);
double rr_fast_cos(double x);
void rr_fast_sincos(double x, double *sn, double *cs);
/* rr_fast_sincos of x[0..n-1] in one call (the same values) */
void rr_fast_sincos_n(int n, const double *x, double *sn, double *cs);
double rr_fast_tan(double x);

#endif
