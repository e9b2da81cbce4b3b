/* sim_tyre_v4.h - the four-lane Magic Formula of two lean axles (axles_lean_body) and the
 * constants of the fast elementary functions it shares with sim_tyre_mf.c; internal to src/sim.
 * Inline, in one home for two users: sim_tyre_mf.c builds rr_tyre_eval_axles_* from it, and the
 * 9-DOF derivative (sim_vehicle9.c) takes the kernel into its own body, built for its clone's
 * instruction set: no call between them, so none of the derivative's values is stored and
 * reloaded around one, and the tyre's dependency chains share the processor's window with the
 * derivative's. The same operations either way (IEEE double, no fma): the same bits. */
#ifndef RR_SIM_TYRE_V4_H
#define RR_SIM_TYRE_V4_H

#include <math.h>
#include <string.h>

#include "rollreplay/rr_tyre.h"

#define MF_EPS 1e-6 /* the standard's epsilon for guarded divisions (4.E6a) */

/* atan, sin, cos and tan for the hot path, within a few ulp of libm (tests/test_tyre_mf.c sweeps
 * them against libm and reports the largest relative error); plain IEEE double arithmetic (no
 * fma, no -ffast-math), so results are deterministic. Polynomial coefficients: Chebyshev fits
 * (mpmath, 60 digits) of (atan(sqrt s) - sqrt s) / s^1.5 on [0, 1/256] and of
 * (sin(sqrt s) - sqrt s) / s^1.5, (cos(sqrt s) - 1 + s/2) / s^2 on [0, (pi/4)^2]; their
 * truncation errors are below 1e-17 relative. Outside the fast range (|x| >= 2^60 for atan,
 * |x| >= 1e5 for sin/cos/tan, inf, NaN) they return libm's value. */

#define PIO2_HI 1.5707963267948966 /* pi/2 = PIO2_HI + PIO2_LO */
#define PIO2_LO 6.123233995736766e-17
/* atan(k/8), k = 0..8, as the two sums take it: [k][0] = {hi, lo} with atan(k/8) = hi + lo, for
 * |x| <= 1; [k][1] = {PIO2_HI - hi, PIO2_LO - lo} (each difference rounded to double), so that
 * pi/2 - atan(k/8) = [k][1][0] + [k][1][1], for |x| > 1 */
static const double atan_t[9][2][2] = {
    {{0.0, 0.0}, {1.5707963267948966, 6.123233995736766e-17}},
    {{0.12435499454676144, -3.1253241424539383e-18}, {1.446441332248135, 6.43576640998216e-17}},
    {{0.24497866312686414, 1.0698755618734451e-17}, {1.3258176636680323, 5.053358433863321e-17}},
    {{0.35877067027057225, -2.4623815582638635e-17}, {1.2120256565243244, 8.58561555400063e-17}},
    {{0.4636476090008061, 2.2698777452961687e-17}, {1.1071487177940904, 3.8533562504405973e-17}},
    {{0.5585993153435624, -5.4556305485916264e-18}, {1.0121970114513341, 6.668797050595929e-17}},
    {{0.6435011087932844, 1.5834785051444286e-17}, {0.9272952180016122, 4.5397554905923374e-17}},
    {{0.7188299996216245, -2.1478388444456983e-17}, {0.851966327173272, 8.271072840182464e-17}},
    {{0.7853981633974483, 3.061616997868383e-17}, {0.7853981633974483, 3.061616997868383e-17}},
};
#define AT0 -0.3333333333333332
#define AT1 0.19999999999826557
#define AT2 -0.1428571393037775
#define AT3 0.11110856205699567
#define AT4 -0.090162002481479361

#define RED_P1 1.5707963267341256 /* pi/2 in three parts of 33, 33 and 53 bits */
#define RED_P2 6.077100506303966e-11
#define RED_P3 2.0222662487959506e-21
#define TWO_OVER_PI 0.63661977236758138
#define SN0 -0.16666666666666666
#define SN1 0.008333333333330948
#define SN2 -0.00019841269836758574
#define SN3 2.7557316102552439e-06
#define SN4 -2.5051131845003624e-08
#define SN5 1.5918129294866608e-10
#define CS0 0.041666666666666664
#define CS1 -0.0013888888888887398
#define CS2 2.4801587298765689e-05
#define CS3 -2.7557317271729793e-07
#define CS4 2.0876146268403199e-09
#define CS5 -1.1382632425521717e-11

/* |x| < pi/4 needs no reduction: n = 0, r = x, the same value the reduction would give */
#define RR_PIO4_ 0.78539816339744828

static inline double sgn1(double x) { return x < 0.0 ? -1.0 : 1.0; } /* sgn with sgn(0) = +1 */
/* the sign bit as a long long: INT64_MIN (1ll << 63 overflows, which UBSan rejects) */
#define RR_V2_SIGN (-0x7fffffffffffffffll - 1)

#if defined(__GNUC__)
/* ---------------------------------------------------------------- both axles at once */
/* axle_lean_v (sim_tyre_mf.c) for the four wheels of two lean axles in the four lanes of one
 * vector (front left, front right, rear left, rear right; each lane with its axle's constants):
 * the same operations lane by lane, so the same bits, and the two axles' chains of divisions and
 * polynomials run side by side instead of one after the other. Built for AVX2 where the CPU has it
 * (the caller's clone, picked at load time), for SSE2 otherwise; IEEE double either way, no fma. */
/* the helpers below are always inlined: no call passes a vector across an ABI boundary (GCC gives
 * this warning at the end of the including file, so it stays off from here on) */
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double v4d __attribute__((vector_size(32)));
/* every helper is inlined into the functions that use them: called out of line, a default build
 * of one would take its vectors in memory while the AVX2 clone passes them in registers */
#define RR_V4_INLINE inline __attribute__((always_inline))
typedef long long v4l __attribute__((vector_size(32)));

static RR_V4_INLINE v4d v4splat(double x) { return (v4d){x, x, x, x}; }
static RR_V4_INLINE v4d v4pair(double f, double r) { return (v4d){f, f, r, r}; } /* per axle */
static RR_V4_INLINE v4d v4sel(v4l m, v4d a, v4d b) { return (v4d)(((v4l)a & m) | ((v4l)b & ~m)); }
static RR_V4_INLINE v4d v4abs(v4d x) {
    return (v4d)((v4l)x & (v4l){~RR_V2_SIGN, ~RR_V2_SIGN, ~RR_V2_SIGN, ~RR_V2_SIGN});
}
static RR_V4_INLINE v4d v4copysign(v4d r, v4d x) {
    const v4l sb = {RR_V2_SIGN, RR_V2_SIGN, RR_V2_SIGN, RR_V2_SIGN};
    return (v4d)(((v4l)r & ~sb) | ((v4l)x & sb));
}
/* Lanes are 0 or all ones: one test, no branch per lane. The halves combined first (with AVX2
 * one permute and one vector operation, then two lanes: five instructions against eight for the
 * four lanes one by one). */
static RR_V4_INLINE int v4all(v4l m) {
    typedef long long v2l_ __attribute__((vector_size(16)));
    const v2l_ lo = {m[0], m[1]}, hi = {m[2], m[3]}, a = lo & hi;
    return (a[0] & a[1]) != 0;
}
static RR_V4_INLINE int v4any(v4l m) {
    typedef long long v2l_ __attribute__((vector_size(16)));
    const v2l_ lo = {m[0], m[1]}, hi = {m[2], m[3]}, o = lo | hi;
    return (o[0] | o[1]) != 0;
}
static RR_V4_INLINE v4d v4load(const double k[4]) {
    v4d v;
    memcpy(&v, k, sizeof v);
    return v;
}

static RR_V4_INLINE v4d v4ksin(v4d r) {
    v4d s = r * r;
    return r + r * s *
                   (v4splat(SN0) +
                    s * (v4splat(SN1) +
                         s * (v4splat(SN2) +
                              s * (v4splat(SN3) + s * (v4splat(SN4) + s * v4splat(SN5))))));
}
static RR_V4_INLINE v4d v4kcos(v4d r) {
    v4d s = r * r;
    return v4splat(1.0) - v4splat(0.5) * s +
           s * s *
               (v4splat(CS0) +
                s * (v4splat(CS1) +
                     s * (v4splat(CS2) +
                          s * (v4splat(CS3) + s * (v4splat(CS4) + s * v4splat(CS5))))));
}

/* The four-lane elementary functions below return sin_i, cos_i, tan_i, atan_i's value in every
 * lane their fast range covers, and set the lanes it does not cover in *bad (the caller tests
 * once, at the end, and then takes the scalar path: a value from such a lane is never used). */
/* sin_i in four lanes for |x| < pi/4 or n = +-1 */
static RR_V4_INLINE v4d v4sin(v4d x, v4l *bad) {
    v4d a = v4abs(x);
    v4l small = a < v4splat(RR_PIO4_);
    v4d y = a * v4splat(TWO_OVER_PI);
    v4l one = (y < v4splat(1.5)) & (y >= v4splat(0.5));
    *bad |= ~(small | one);
    if (v4all(small)) /* the usual case: one polynomial */
        return v4ksin(x);
    v4d r1 = ((a - v4splat(RED_P1)) - v4splat(RED_P2)) - v4splat(RED_P3);
    return v4sel(small, v4ksin(x), v4copysign(v4kcos(r1), x));
}

/* cos_i in four lanes for |x| < pi/4 (kcos) or n = +-1 (-ksin(r1)) */
static RR_V4_INLINE v4d v4cos(v4d x, v4l *bad) {
    v4d a = v4abs(x);
    v4l small = a < v4splat(RR_PIO4_);
    v4d y = a * v4splat(TWO_OVER_PI);
    v4l one = (y < v4splat(1.5)) & (y >= v4splat(0.5));
    *bad |= ~(small | one);
    if (v4all(small))
        return v4kcos(x);
    v4d r1 = ((a - v4splat(RED_P1)) - v4splat(RED_P2)) - v4splat(RED_P3);
    if (v4all(one))
        return -v4ksin(r1);
    return v4sel(small, v4kcos(x), -v4ksin(r1));
}

/* tan_i in four lanes for |x| < pi/4 (ksin / kcos) or n = +-1 (-kcos(r) / ksin(r), with the
 * reduction of reduce_pio2_1 on |x|: for x < 0, r is exactly -r1 and (-c) / (-s) is c / s, the
 * negation of x > 0's value, exactly). Slip angles of 45-135 deg (a spun-out vehicle). */
static RR_V4_INLINE v4d v4tan(v4d x, v4l *bad) {
    v4d a = v4abs(x);
    v4l small = a < v4splat(RR_PIO4_);
    if (v4all(small)) /* the usual case */
        return v4ksin(x) / v4kcos(x);
    v4d y = a * v4splat(TWO_OVER_PI);
    v4l one = (y < v4splat(1.5)) & (y >= v4splat(0.5));
    *bad |= ~(small | one);
    v4d r1 = ((a - v4splat(RED_P1)) - v4splat(RED_P2)) - v4splat(RED_P3);
    v4d t1 = -v4kcos(r1) / v4ksin(r1);
    return v4sel(small, v4ksin(x) / v4kcos(x), v4sel(x < v4splat(0.0), -t1, t1));
}

static RR_V4_INLINE v4d v4sgn1(v4d x) {
    return v4sel(x < v4splat(0.0), v4splat(-1.0), v4splat(1.0));
}
static RR_V4_INLINE v4d v4guard(v4d x) { return x + v4splat(MF_EPS) * v4sgn1(x); }

/* the per-wheel constants of rr_tyre_axles_prep.k, in this order */
enum {
    AK_M,
    AK_BT_C,
    AK_QCZ1,
    AK_FZ0P,
    AK_KDEN0,
    AK_KYA_C,
    AK_PKY6,
    AK_PKY7,
    AK_KYG0_C,
    AK_PDY1,
    AK_PDY2,
    AK_MU_P,
    AK_LMUY,
    AK_CY,
    AK_QDZ1,
    AK_DT_C,
    AK_DR_A0,
    AK_QDZ8_P,
    AK_LKZC,
    AK_QDZ6,
    AK_QDZ7,
    AK_LRES,
    AK_QDZ8,
    AK_QDZ9,
    AK_DR_P,
    AK_QDZ10,
    AK_QDZ11,
    AK_R0,
    AK_BR_C,
    AK_DR_LEAN,
    AK_COUNT
};
_Static_assert(AK_COUNT <= RR_TYRE_AXLES_NK, "rr_tyre_axles_prep.k is too small");

/* atan_i's table, flattened: atan_flat[2 k + inv] = atan_t[k][inv] */
static const double (*const atan_flat)[2] = &atan_t[0][0];

/* atan_i in four lanes for |x| < 2^60 (a NaN or larger lane is set in *bad, and its table index
 * held at 0). k = (int)(8 t + 0.5) as atan_i takes it, by the vector's conversion to int (which
 * truncates, as the cast does; 8 t + 0.5 lies in [0.5, 8.5], and a lane out of range converts 0
 * instead), and the table's index 2 k + inv from it in integers. */
static RR_V4_INLINE v4d v4atan_k(v4d x, v4l *bad) {
    v4d a = v4abs(x);
    const v4l ok = a < v4splat(0x1p60);
    *bad |= ~ok;
    v4l inv = a > v4splat(1.0);
    v4d t = v4sel(inv, v4splat(1.0) / a, a);
    typedef int v4i __attribute__((vector_size(16)));
    const v4i k =
        __builtin_convertvector(v4sel(ok, v4splat(8.0) * t + v4splat(0.5), v4splat(0.0)), v4i);
    v4d c = v4splat(0.125) * __builtin_convertvector(k, v4d);
    v4d u = v4sel(inv, c - t, t - c) / (v4splat(1.0) + t * c);
    v4d s = u * u;
    v4d tail =
        u + u * s *
                (v4splat(AT0) +
                 s * (v4splat(AT1) + s * (v4splat(AT2) + s * (v4splat(AT3) + s * v4splat(AT4)))));
    const v4i j = (k + k) - __builtin_convertvector(inv, v4i);
    v4d hi = {atan_flat[j[0]][0], atan_flat[j[1]][0], atan_flat[j[2]][0], atan_flat[j[3]][0]};
    v4d lo = {atan_flat[j[0]][1], atan_flat[j[1]][1], atan_flat[j[2]][1], atan_flat[j[3]][1]};
    return v4copysign(hi + (lo + tail), x);
}

/* The body of axles_lean_v4 and axles_lean_v4_dfz. With want_d, also the derivatives of each
 * wheel's Fy and Mz with respect to its own load (the chain rule through the same expressions;
 * the value path is the same operations either way, so the same bits). With fy_o (and mz_o) the
 * forces go there instead of f. */
static RR_V4_INLINE int axles_lean_body(const rr_tyre_axles_prep *ap, const double alpha[2],
                                        const double gamma[2], const double fz[4], double vx,
                                        rr_tyre_force f[4], int want_d, double dfy_o[4],
                                        double dmz_o[4], double *fy_o, double *mz_o) {
#define K_(name) v4load(ap->k[AK_##name]) /* a constant of each wheel */
    const v4d fzk = {fz[0], fz[1], fz[2], fz[3]};
    const v4l loaded = fzk > v4splat(0.0);
    /* axle_in_lean in every lane (both lanes of an axle take the same values) */
    const int lf = fz[0] > 0.0 || fz[1] > 0.0, lr = fz[2] > 0.0 || fz[3] > 0.0;
    const v4l axle_loaded = {lf ? -1 : 0, lf ? -1 : 0, lr ? -1 : 0, lr ? -1 : 0};
    v4l bad = {0, 0, 0, 0}; /* lanes outside the fast ranges: the scalar path (return 0) */
    /* The order follows the dependency chains (the processor's window holds only part of the
     * kernel, and the compiler keeps this order): first the load's terms, whose chain of
     * divisions (dfz, Kya's shape, By) needs Fz only and runs beside tan(alpha)'s polynomials;
     * then Fy's atan and sine, on the derivative's longest chain, then Fy0's, and the trail's
     * atan and cosine (Mz only) last. */
    const v4d fz0p = K_(FZ0P);
    const v4d dfz = (fzk - fz0p) / fz0p;
    const v4d x = fzk / K_(KDEN0);
    bad |= ~((v4abs(x) < v4splat(1e150)) | ~loaded);
    const v4d shape = v4splat(2.0) * x / (v4splat(1.0) + x * x);
    const v4d kya = K_(KYA_C) * shape;
    const v4d kyg0 = fzk * (K_(PKY6) + K_(PKY7) * dfz) * K_(KYG0_C);
    const v4d dy = (K_(PDY1) + K_(PDY2) * dfz) * K_(MU_P) * K_(LMUY) * fzk;
    const v4d cy = K_(CY);
    const v4d by = kya / v4guard(cy * dy);
    const v4d tan_a = v4tan(v4pair(alpha[0], alpha[1]), &bad);
    const v4d sin_g = v4sin(v4pair(gamma[0], gamma[1]), &bad);
    if (v4any(bad)) /* a slip beyond 135 deg (a spun-out vehicle): scalar, before the atans */
        return 0;
    const v4d ta = v4sel(axle_loaded, tan_a, v4splat(0.0));
    const v4d gs = v4sel(axle_loaded, sin_g, v4splat(0.0));
    const v4d svv = v4splat(sgn1(vx));
    const v4d vsy = ta * v4splat(fabs(vx));
    const v4d vc2 = v4splat(vx * vx) + vsy * vsy;
    const v4d cosp = v4splat(vx) / ((v4d){sqrt(vc2[0]), sqrt(vc2[1]), sqrt(vc2[2]), sqrt(vc2[3])} +
                                    v4splat(MF_EPS)); /* 4.E6, 4.E6a */
    /* axle_lean_v's wheel loop (its load terms above) */
    const v4d m = K_(M);
    const v4d astar = (m * ta) * svv, gsk = m * gs;
    const v4d shy = kyg0 * gsk / v4guard(kya);
    const v4d ay = astar + shy;
    const v4d at1 = v4atan_k(by * ay, &bad);
    const v4d s1 = v4sin(cy * at1, &bad);
    const v4d at0 = v4atan_k(by * astar, &bad);
    const v4d s0 = v4sin(cy * at0, &bad);
    const v4d at_t = v4atan_k(K_(BT_C) * (ta * svv), &bad);
    const v4d ctr = v4cos(K_(QCZ1) * at_t, &bad);
    const v4d fy = dy * s1 + v4splat(0.0);
    const v4d fy0 = v4sel(gsk != v4splat(0.0), dy * s0 + v4splat(0.0), fy);
    const v4d t0 = K_(QDZ1) * fzk * K_(DT_C) * svv * ctr * cosp;
    v4d drb;
    const v4d drl = K_(DR_A0) + K_(QDZ8_P) * gsk * K_(LKZC);
    if (ap->dr_mode == 0) { /* both sets dr_lean */
        drb = drl;
    } else {
        const v4d drg =
            (K_(QDZ6) + K_(QDZ7) * dfz) * K_(LRES) +
            ((K_(QDZ8) + K_(QDZ9) * dfz) * K_(DR_P) + (K_(QDZ10) + K_(QDZ11) * dfz) * v4abs(gsk)) *
                gsk * K_(LKZC);
        drb = v4sel((v4l)K_(DR_LEAN), drl, drg);
    }
    const v4d dr = fzk * K_(R0) * drb * K_(LMUY) * svv * cosp;
    const v4d brar = K_(BR_C) * ay;
    const v4d q = v4splat(1.0) + brar * brar;
    const v4d rs = v4splat(1.0) / (v4d){sqrt(q[0]), sqrt(q[1]), sqrt(q[2]), sqrt(q[3])};
    const v4d mz = -t0 * fy0 + dr * rs;
    /* no load: zero forces (mirrored zeros, as the scalar loop) */
    const v4d zero = v4splat(0.0) * m;
    const v4d fyo = v4sel(loaded, fy * m, zero), mzo = v4sel(loaded, mz * m, zero);
    if (v4any(bad)) /* a lane outside a fast range: nothing written, the caller goes scalar */
        return 0;
    if (want_d) {
        /* d/dFz of every term above, in the same order */
        const v4d one = v4splat(1.0);
        const v4d d_dfz = one / fz0p;
        const v4d x2 = x * x;
        const v4d d_shape = v4splat(2.0) * (one - x2) / ((one + x2) * (one + x2)) / K_(KDEN0);
        const v4d d_kya = K_(KYA_C) * d_shape;
        const v4d d_kyg0 = ((K_(PKY6) + K_(PKY7) * dfz) + fzk * K_(PKY7) * d_dfz) * K_(KYG0_C);
        const v4d gk = v4guard(kya);
        const v4d d_shy = gsk * (d_kyg0 * gk - kyg0 * d_kya) / (gk * gk);
        const v4d d_dy =
            (K_(PDY2) * d_dfz * fzk + (K_(PDY1) + K_(PDY2) * dfz)) * K_(MU_P) * K_(LMUY);
        const v4d gd = v4guard(cy * dy);
        const v4d d_by = (d_kya * gd - kya * cy * d_dy) / (gd * gd);
        const v4d u1 = by * ay, u0 = by * astar;
        const v4d d_at1 = (d_by * ay + by * d_shy) / (one + u1 * u1);
        const v4d d_at0 = (d_by * astar) / (one + u0 * u0);
        v4l badc = {0, 0, 0, 0};
        v4d c1 = v4cos(cy * at1, &badc), c0 = v4cos(cy * at0, &badc);
        if (v4any(badc)) {
            for (int k = 0; k < 4; k++) { /* past the fast range: libm (a derivative only) */
                c1[k] = cos(cy[k] * at1[k]);
                c0[k] = cos(cy[k] * at0[k]);
            }
        }
        const v4d d_fy = d_dy * s1 + dy * c1 * cy * d_at1;
        const v4d d_fy0 = v4sel(gsk != v4splat(0.0), d_dy * s0 + dy * c0 * cy * d_at0, d_fy);
        const v4d d_t0 = K_(QDZ1) * K_(DT_C) * svv * ctr * cosp;
        v4d d_drb = v4splat(0.0);
        if (ap->dr_mode != 0) {
            const v4d d_drg = (K_(QDZ7) * K_(LRES) +
                               (K_(QDZ9) * K_(DR_P) + K_(QDZ11) * v4abs(gsk)) * gsk * K_(LKZC)) *
                              d_dfz;
            d_drb = v4sel((v4l)K_(DR_LEAN), v4splat(0.0), d_drg);
        }
        const v4d d_dr = K_(R0) * K_(LMUY) * svv * cosp * (drb + fzk * d_drb);
        const v4d d_rs = -rs * rs * rs * brar * K_(BR_C) * d_shy;
        const v4d d_mz = -(d_t0 * fy0 + t0 * d_fy0) + d_dr * rs + dr * d_rs;
        const v4d dfyo = v4sel(loaded, d_fy * m, v4splat(0.0));
        const v4d dmzo = v4sel(loaded, d_mz * m, v4splat(0.0));
        for (int k = 0; k < 4; k++) {
            dfy_o[k] = dfyo[k];
            dmz_o[k] = dmzo[k];
        }
    }
#undef K_
    if (fy_o) { /* the simulator's layout: two arrays */
        memcpy(fy_o, &fyo, sizeof fyo);
        memcpy(mz_o, &mzo, sizeof mzo);
    } else if (f) { /* (the test keeps GCC's -Warray-bounds from seeing f = NULL inlined here) */
        for (int k = 0; k < 4; k++) {
            f[k].fx = 0.0;
            f[k].fy = fyo[k];
            f[k].mz = mzo[k];
        }
    }
    return 1;
}

#endif
#endif
