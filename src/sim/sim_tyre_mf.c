/* sim_tyre_mf.c - Pacejka Magic Formula, pure lateral slip (Fy, Mz), MF 5.2 (PAC2002) and MF 6.1.
 *
 * Sources (read, not copied):
 *   MF 6.1: H.B. Pacejka, "Tire and Vehicle Dynamics", 3rd ed. (2012), eqs. 4.E1-4.E8 (inputs,
 *           dfz, dpi, alpha*, gamma*, cos'alpha, lambda*), 4.E19-4.E30 (Fy0), 4.E31-4.E49 (Mz0);
 *           for Bt and Dt the forms of I.J.M. Besselink, A.J.C. Schmeitz, H.B. Pacejka (2010),
 *           "An improved Magic Formula/Swift tyre model that can handle inflation pressure
 *           changes", eqs. A58/A60, which the TNO solver follows (the book's 4.E40 needs QBZ6,
 *           which .tir files do not carry).
 *   MF 5.2: TNO MF-Tyre 5.2 / MSC PAC2002 equations (gamma_y = gamma LGAY, gamma_z = gamma LGAZ,
 *           PHY3, PVY3/PVY4, Ky with the fixed factor 2 and PKY3, Dt with R0/FNOMIN).
 *
 * Axes: TNO / ISO-W (x forward in the wheel plane, y left, z up). Slip angle alpha > 0 when the
 * contact point slides to +y (tan(alpha) = Vcy/|Vcx|); the formula takes alpha* = tan(alpha)
 * sgn(Vcx) (4.E3). Inclination gamma > 0 about +x (top of the wheel toward -y); MF 6.1 uses
 * gamma* = sin(gamma) (4.E4), MF 5.2 gamma itself. Fy > 0 along +y, Mz > 0 about +z. With
 * PKY1 < 0 a positive alpha gives Fy < 0 and, with a positive trail, Mz = -t Fy > 0.
 *
 * Equations, pure side slip (kappa = 0, no turn slip: all zeta = 1), MF 6.1:
 *   Fz0' = LFZO FNOMIN, dfz = (Fz - Fz0')/Fz0', dpi = (INFLPRES - NOMPRES)/NOMPRES      (4.E1-2)
 *   LMUY* = LMUY / (1 + LMUV Vs/LONGVL), Vs = |tan(alpha) Vcx|; LMUY' = LMUY* (A_mu = 1, the
 *   value that matches the TNO solver; the book suggests 10)                            (4.E7-8)
 *   Kya = PKY1 Fz0' (1 + PPY1 dpi)(1 - PKY3 |g*|) sin(PKY4 atan(Fz / ((PKY2 + PKY5 g*^2)
 *         (1 + PPY2 dpi) Fz0'))) LKY                                                    (4.E25)
 *   Kyg0 = Fz (PKY6 + PKY7 dfz)(1 + PPY5 dpi) LKYC                                       (4.E30)
 *   SVyg = Fz (PVY3 + PVY4 dfz) g* LKYC LMUY'                                            (4.E28)
 *   SVy = Fz (PVY1 + PVY2 dfz) LVY LMUY' + SVyg                                          (4.E29)
 *   SHy = (PHY1 + PHY2 dfz) LHY + (Kyg0 g* - SVyg) / (Kya + eps sgn Kya)                  (4.E27)
 *   ay = alpha* + SHy, Cy = PCY1 LCY, muy = (PDY1 + PDY2 dfz)(1 + PPY3 dpi + PPY4 dpi^2)
 *        (1 - PDY3 g*^2) LMUY*, Dy = muy Fz                                        (4.E20-23)
 *   Ey = (PEY1 + PEY2 dfz)(1 + PEY5 g*^2 - (PEY3 + PEY4 g*) sgn(ay)) LEY  (<= 1)          (4.E24)
 *   By = Kya / (Cy Dy + eps sgn(Cy Dy)),  Fy0 = Dy sin(Cy atan(By ay - Ey (By ay -
 *        atan(By ay)))) + SVy                                                      (4.E19, 26)
 *   SHt = QHZ1 + QHZ2 dfz + (QHZ3 + QHZ4 dfz) g*, at = alpha* + SHt                  (4.E34-35)
 *   SHf = SHy + SVy / Kya', ar = alpha* + SHf                                        (4.E37-39)
 *   Bt = (QBZ1 + QBZ2 dfz + QBZ3 dfz^2)(1 + QBZ4 g + QBZ5 |g|) LKY / LMUY*                (A58)
 *   Ct = QCZ1, Dt = (QDZ1 + QDZ2 dfz)(1 - PPZ1 dpi)(1 + QDZ3 g + QDZ4 g^2) Fz (R0/Fz0') LTR
 *        sgn(Vcx)                                                                         (A60)
 *   Et = (QEZ1 + QEZ2 dfz + QEZ3 dfz^2)(1 + (QEZ4 + QEZ5 g*)(2/pi) atan(Bt Ct at)) (<= 1) (4.E44)
 *   t0 = Dt cos(Ct atan(Bt at - Et (Bt at - atan(Bt at)))) cos'alpha                      (4.E33)
 *   Mz0' = -t0 Fy0(gamma = 0)                                                             (4.E32)
 *   Br = QBZ9 LKY/LMUY* + QBZ10 By Cy, Cr = 1                                        (4.E45-46)
 *   Dr = Fz R0 [(QDZ6 + QDZ7 dfz) LRES + ((QDZ8 + QDZ9 dfz)(1 + PPZ2 dpi) + (QDZ10 + QDZ11 dfz)
 *        |g*|) g* LKZC] LMUY* sgn(Vcx) cos'alpha                                          (4.E47)
 *   Mzr0 = Dr cos(Cr atan(Br ar)), Mz0 = Mz0' + Mzr0                                 (4.E36, 31)
 *   (g = gamma, g* = sin gamma; cos'alpha = Vcx / (Vc + eps), Vc = |(Vcx, tan(alpha)|Vcx|)|.)
 * MF 5.2 (gy = gamma LGAY, gz = gamma LGAZ):
 *   Ky = PKY1 FNOMIN sin(2 atan(Fz / (PKY2 Fz0'))) (1 - PKY3 |gy|) LFZO LKY
 *   SHy = (PHY1 + PHY2 dfz) LHY + PHY3 gy, SVy = Fz ((PVY1 + PVY2 dfz) LVY + (PVY3 + PVY4 dfz) gy)
 *   LMUY, muy = (PDY1 + PDY2 dfz)(1 - PDY3 gy^2) LMUY, Ey = (PEY1 + PEY2 dfz)(1 - (PEY3 + PEY4 gy)
 *   sgn(ay)) LEY, By = Ky/(Cy Dy), Fy0 as above.
 *   SHt = QHZ1 + QHZ2 dfz + (QHZ3 + QHZ4 dfz) gz, Bt = (QBZ1 + QBZ2 dfz + QBZ3 dfz^2)(1 + QBZ4 gz
 *   + QBZ5 |gz|) LKY/LMUY, Dt = Fz (QDZ1 + QDZ2 dfz)(1 + QDZ3 gz + QDZ4 gz^2)(R0/FNOMIN) LTR
 *   sgn(Vcx), Et as above with gz, t = Dt cos(...) cos'alpha, Br = QBZ9 LKY/LMUY + QBZ10 By Cy,
 *   Dr = Fz ((QDZ6 + QDZ7 dfz) LRES + (QDZ8 + QDZ9 dfz) gz) R0 LMUY, Mzr = Dr cos(atan(Br ar))
 *   cos'alpha, Mz = -t Fy0 + Mzr (pure slip: Fy0 with camber).
 * Divisions are guarded as the standard does: x + eps sgn(x), eps = 1e-6 (4.E6a, 4.E39).
 * Left out: longitudinal slip and combined slip, turn slip, low-speed damping (VXLOW), Mx, My,
 * input limits (FZMIN/FZMAX, ALPMIN/ALPMAX...): the model runs at constant 75 km/h.
 * Validated by tests/test_tyre_mf.c against tools/mf_reference.py, an independent Python
 * implementation written from the same equations (tests/data/mf_reference.csv).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "rollreplay/rr_tyre.h"
#include "sim_internal.h"
#include "sim_tyre_v4.h"

/* ---------------------------------------------------------------- parameter table */

#define KIND_REQ 0
#define KIND_REQ61 0
#define KIND_ZERO 0
#define KIND_ONE 1

typedef struct param_info {
    const char *name;
    size_t offset;
    int one; /* scaling factor: default 1 */
} param_info;

static const param_info params_tab[RR_TYRE_NPARAM] = {
#define PARAM_ROW_(name, kind) {#name, offsetof(rr_tyre_params, name), KIND_##kind},
    RR_TYRE_PARAMS(PARAM_ROW_)
#undef PARAM_ROW_
};

static int name_eq(const char *a, const char *b) {
    for (; *a && *b; a++, b++) {
        char ca = (*a >= 'a' && *a <= 'z') ? (char)(*a - 'a' + 'A') : *a;
        if (ca != *b)
            return 0;
    }
    return *a == *b;
}

static int param_index(const char *key) {
    if (!key)
        return -1;
    for (int i = 0; i < RR_TYRE_NPARAM; i++)
        if (name_eq(key, params_tab[i].name))
            return i;
    return -1;
}

static double *param_ptr(rr_tyre_params *p, int i) {
    return (double *)(void *)((char *)p + params_tab[i].offset);
}

void rr_tyre_params_init(rr_tyre_params *p) {
    RR_ASSERT(p);
    memset(p, 0, sizeof *p);
    for (int i = 0; i < RR_TYRE_NPARAM; i++)
        *param_ptr(p, i) = params_tab[i].one ? 1.0 : 0.0;
    p->mf_version = 61;
    p->side = +1;
}

int rr_tyre_param_set(rr_tyre_params *p, const char *key, double value) {
    RR_ASSERT(p);
    int i = param_index(key);
    if (i < 0)
        return RR_ENOTFOUND;
    if (!isfinite(value))
        return RR_EINVAL;
    *param_ptr(p, i) = value;
    p->present[i] = 1;
    return RR_OK;
}

int rr_tyre_param_get(const rr_tyre_params *p, const char *key, double *value) {
    RR_ASSERT(p && value);
    int i = param_index(key);
    if (i < 0)
        return RR_ENOTFOUND;
    *value = *(const double *)(const void *)((const char *)p + params_tab[i].offset);
    return RR_OK;
}

const char *rr_tyre_param_name(int i) {
    if (i < 0 || i >= RR_TYRE_NPARAM)
        return NULL;
    return params_tab[i].name;
}

/* ---------------------------------------------------------------- fast elementary functions */
/* atan(x) = atan(c) + atan(u) with c = k/8 nearest to t = |x| (t = 1/|x| beyond 1, then
 * atan |x| = pi/2 - atan t) and u = (t - c) / (1 + t c), |u| <= 1/16. */
static inline double atan_i(double x) { /* rr_fast_atan, inlined in the hot paths */
    double a = fabs(x);
    if (!(a < 0x1p60))
        return atan(x);
    int inv = a > 1.0;
    double t = inv ? 1.0 / a : a;
    int k = (int)(8.0 * t + 0.5);
    double c = 0.125 * k;
    /* beyond 1 the tail enters negated: c - t = -(t - c) exactly, and the polynomial is odd */
    double u = (inv ? c - t : t - c) / (1.0 + t * c);
    double s = u * u;
    double tail = u + u * s * (AT0 + s * (AT1 + s * (AT2 + s * (AT3 + s * AT4))));
    double r = atan_t[k][inv][0] + (atan_t[k][inv][1] + tail);
    return copysign(r, x);
}
double rr_fast_atan(double x) { return atan_i(x); }

/* x = n pi/2 + r, |r| <= pi/4 (plus rounding), for |x| < 1e5: n times each part of pi/2 is
 * exact for |n| < 2^20, and x - n RED_P1 is exact (Sterbenz). Returns n mod 4. */
static unsigned reduce_pio2(double x, double *r) {
    double y = x * TWO_OVER_PI;
    int n = (int)(y + (y < 0.0 ? -0.5 : 0.5));
    double dn = (double)n;
    *r = ((x - dn * RED_P1) - dn * RED_P2) - dn * RED_P3;
    return (unsigned)n & 3u;
}
static double ksin(double r) { /* sin r, |r| <= pi/4 */
    double s = r * r;
    return r + r * s * (SN0 + s * (SN1 + s * (SN2 + s * (SN3 + s * (SN4 + s * SN5)))));
}
static double kcos(double r) { /* cos r, |r| <= pi/4 */
    double s = r * r;
    return 1.0 - 0.5 * s + s * s * (CS0 + s * (CS1 + s * (CS2 + s * (CS3 + s * (CS4 + s * CS5)))));
}

/* pi/4 <= |x| with n = 1 for |x| (x 2/pi in [0.5, 1.5)): the reduction with dn = 1 (the products
 * n P1, n P2, n P3 are the parts themselves), taken on |x|: for x < 0 (n = -1) reduce_pio2 gives
 * exactly -r (round to nearest is symmetric), and ksin is odd, kcos even, exactly. Returns 0 when
 * this n = +-1 path does not apply. */
static inline int reduce_pio2_1(double a, double *r) {
    double y = a * TWO_OVER_PI;
    if (!(y < 1.5) || !(y >= 0.5))
        return 0;
    *r = ((a - RED_P1) - RED_P2) - RED_P3;
    return 1;
}

static inline double sin_i(double x) { /* rr_fast_sin, inlined in the hot paths */
    if (fabs(x) < RR_PIO4_)
        return ksin(x);
    double r1;
    if (reduce_pio2_1(fabs(x), &r1)) /* sin(r + pi/2) = cos r; sin(-r - pi/2) = -cos r */
        return copysign(kcos(r1), x);
    if (!(fabs(x) < 1e5))
        return sin(x);
    double r;
    unsigned n = reduce_pio2(x, &r);
    double v = (n & 1u) ? kcos(r) : ksin(r);
    return (n & 2u) ? -v : v;
}
double rr_fast_sin(double x) { return sin_i(x); }

static inline double cos_i(double x) { /* rr_fast_cos, inlined in the hot paths */
    if (fabs(x) < RR_PIO4_)
        return kcos(x);
    double r1;
    if (reduce_pio2_1(fabs(x), &r1)) /* cos(+-(r + pi/2)) = -sin r */
        return -ksin(r1);
    if (!(fabs(x) < 1e5))
        return cos(x);
    double r;
    unsigned n = reduce_pio2(x, &r);
    double v = (n & 1u) ? ksin(r) : kcos(r);
    return ((n + 1u) & 2u) ? -v : v;
}
double rr_fast_cos(double x) { return cos_i(x); }

/* sin and cos of x = n pi/2 + r from s = sin r, c = cos r (n mod 4) */
static inline void sincos_quadrant(unsigned n, double s, double c, double *sn, double *cs) {
    *sn = (n & 1u) ? c : s;
    *cs = (n & 1u) ? s : c;
    if (n & 2u)
        *sn = -*sn;
    if ((n + 1u) & 2u)
        *cs = -*cs;
}
static inline void sincos_i(double x, double *sn, double *cs) { /* rr_fast_sincos, inlined */
    if (fabs(x) < RR_PIO4_) {
        *sn = ksin(x);
        *cs = kcos(x);
        return;
    }
    double r1;
    if (reduce_pio2_1(fabs(x), &r1)) { /* n = +-1, as in sin_i and cos_i */
        *sn = copysign(kcos(r1), x);
        *cs = -ksin(r1);
        return;
    }
    if (!(fabs(x) < 1e5)) {
        *sn = sin(x);
        *cs = cos(x);
        return;
    }
    double r;
    unsigned n = reduce_pio2(x, &r);
    sincos_quadrant(n, ksin(r), kcos(r), sn, cs);
}
void rr_fast_sincos(double x, double *sn, double *cs) { sincos_i(x, sn, cs); }

#if defined(__GNUC__)
/* clang wants the clones named on the first declaration too */
#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
sincos4_small(const double *x, double *sn, double *cs);
#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
sincos4_small_args(double x0, double x1, double x2, double x3, double *sn, double *cs);
#endif
void rr_fast_sincos4(double x0, double x1, double x2, double x3, double sn[4], double cs[4]) {
#if defined(__GNUC__)
    if (sincos4_small_args(x0, x1, x2, x3, sn, cs))
        return;
#endif
    sincos_i(x0, &sn[0], &cs[0]);
    sincos_i(x1, &sn[1], &cs[1]);
    sincos_i(x2, &sn[2], &cs[2]);
    sincos_i(x3, &sn[3], &cs[3]);
}
void rr_fast_sincos3_1(double x0, double x1, double x2, double y, double sn[4], double cs[4]) {
#if defined(__GNUC__)
    /* y's reduction as sincos_i takes it: mode 0 none, 1 the n = +-1 path, 2 reduce_pio2 */
    const double ay = fabs(y);
    double r = y;
    unsigned n = 0;
    int mode = 0;
    if (!(ay < RR_PIO4_)) {
        mode = reduce_pio2_1(ay, &r) ? 1 : ay < 1e5 ? 2 : 3;
        if (mode == 2)
            n = reduce_pio2(y, &r);
    }
    /* the polynomials of r in the fourth lane (where |r| < pi/4, which rounding may miss) */
    if (mode < 3 && sincos4_small_args(x0, x1, x2, r, sn, cs)) {
        const double s = sn[3], c = cs[3];
        if (mode == 1) { /* sincos_i's n = +-1 */
            sn[3] = copysign(c, y);
            cs[3] = -s;
        } else if (mode == 2) {
            sincos_quadrant(n, s, c, &sn[3], &cs[3]);
        }
        return;
    }
#endif
    rr_fast_sincos4(x0, x1, x2, y, sn, cs); /* lane by lane where a lane is not small */
}
void rr_fast_sincos_n(int n, const double *x, double *sn, double *cs) {
    int i = 0;
#if defined(__GNUC__)
    for (; i + 3 < n; i += 4) /* four at a time where all four need no reduction */
        if (!sincos4_small(x + i, sn + i, cs + i))
            break;
#endif
    for (; i < n; i++)
        sincos_i(x[i], &sn[i], &cs[i]);
}

static inline double tan_i(double x) { /* rr_fast_tan, inlined in the hot paths */
    if (fabs(x) < RR_PIO4_)
        return ksin(x) / kcos(x);
    if (!(fabs(x) < 1e5))
        return tan(x);
    double r;
    unsigned n = reduce_pio2(x, &r);
    double s = ksin(r), c = kcos(r);
    return (n & 1u) ? -c / s : s / c; /* tan(r + pi/2) = -cot r */
}
double rr_fast_tan(double x) { return tan_i(x); }

/* ---------------------------------------------------------------- helpers */

static double guard(double x) { return x + MF_EPS * sgn1(x); } /* x + eps sgn(x) */
static double min1(double x) { return x < 1.0 ? x : 1.0; }     /* fmin(x, 1), NaN -> 1 */

/* The reference path (fast = 0) calls libm for every term as written. */
static double f_atan(int fast, double x) { return fast ? rr_fast_atan(x) : atan(x); }
static double f_sin(int fast, double x) { return fast ? rr_fast_sin(x) : sin(x); }
static double f_cos(int fast, double x) { return fast ? rr_fast_cos(x) : cos(x); }

/* The Magic Formula y(x) = D sin(C atan(B x - E (B x - atan(B x)))). With E = 0 the argument is
 * B x exactly, so the inner atan is skipped. */
static double magic(int fast, double B, double C, double D, double E, double x) {
    double bx = B * x;
    double phi = (fast && E == 0.0) ? bx : bx - E * (bx - f_atan(fast, bx));
    return D * f_sin(fast, C * f_atan(fast, phi));
}

/* dy/dx of the Magic Formula (for the cornering stiffness). */
static double magic_slope(double B, double C, double D, double E, double x) {
    double bx = B * x;
    double phi = bx - E * (bx - atan(bx));
    double dphi = B - E * (B - B / (1.0 + bx * bx));
    return D * cos(C * atan(phi)) * C * dphi / (1.0 + phi * phi);
}

/* cos(atan x) = 1 / sqrt(1 + x^2) (the residual torque's Cr = 1, 4.E36) */
static double cos_atan(int fast, double x) { return fast ? 1.0 / sqrt(1.0 + x * x) : cos(atan(x)); }

/* Operating point shared by Fy and Mz. */
typedef struct mf_op {
    double fz, dfz, dpi, fz0p;
    double astar;     /* tan(alpha) sgn(vx) */
    double cosp;      /* cos'(alpha) = vx / (Vc + eps) */
    double sv;        /* sgn(vx) */
    double lmuy_star; /* LMUY* (MF 6.1); LMUY for MF 5.2 */
} mf_op;

/* Lateral force intermediates. */
typedef struct mf_lat {
    double fy, by, cy, dy, ey, kya, shy, svy, ay;
} mf_lat;

void rr_tyre_prepare(const rr_tyre_params *p, rr_tyre_prep *c) {
    RR_ASSERT(p && c);
    memset(c, 0, sizeof *c);
    c->p = p;
    c->fast = 1;
    c->fz0p = p->LFZO * p->FNOMIN; /* 4.E1 */
    c->ok = c->fz0p > 0.0;
    c->dpi = p->NOMPRES > 0.0 ? (p->INFLPRES - p->NOMPRES) / p->NOMPRES : 0.0; /* 4.E2b */
    c->cy = p->PCY1 * p->LCY;
    c->v0 = p->LONGVL > 0.0 ? p->LONGVL : 1.0;
    const double dpi = c->dpi;
    if (p->mf_version == 52) {
        c->pky4 = 2.0; /* the fixed factor 2 of MF 5.2 */
        c->pky4_two = 1;
        c->kya_gfree = 1;
        c->kya_c = p->PKY1 * p->FNOMIN * p->LFZO * p->LKY;
        c->kya_den = p->PKY2 * c->fz0p;
        c->mu_p = 1.0;
        c->dt_c = (p->UNLOADED_RADIUS / p->FNOMIN) * p->LTR;
        c->dr_p = 1.0;
    } else {
        c->pky4 = p->PKY4;
        c->pky4_two = p->PKY4 == 2.0;
        c->kya_gfree = p->PKY5 == 0.0;
        c->kya_c = p->PKY1 * c->fz0p * (1.0 + p->PPY1 * dpi) * p->LKY;
        c->kya_den = (1.0 + p->PPY2 * dpi) * c->fz0p;
        c->kyg0_c = (1.0 + p->PPY5 * dpi) * p->LKYC;
        c->mu_p = 1.0 + p->PPY3 * dpi + p->PPY4 * dpi * dpi;
        c->dt_c = (1.0 - p->PPZ1 * dpi) * (p->UNLOADED_RADIUS / c->fz0p) * p->LTR;
        c->dr_p = 1.0 + p->PPZ2 * dpi;
        c->kden0 = (p->PKY2 + p->PKY5 * 0.0) * c->kya_den; /* kya_shape's divisor at g* = 0 */
        const double lky_mu = p->LKY / guard(p->LMUY);     /* LKY / LMUY* with LMUV = 0 */
        c->bt_c = p->QBZ1 * lky_mu;
        c->br_c = p->QBZ9 * lky_mu;
        c->qdz8_p = p->QDZ8 * c->dr_p;
        c->dr_a0 = (0.0 + 0.0) * p->LRES; /* (QDZ6 + QDZ7 dfz) LRES with both 0: a signed zero */
        c->dr_lean = p->QDZ6 == 0.0 && p->QDZ7 == 0.0 && p->QDZ9 == 0.0 && p->QDZ10 == 0.0 &&
                     p->QDZ11 == 0.0;
        /* the zero groups axle_lean leaves out (each term it drops is +-0 or a factor 1) */
        c->lean = c->ok && p->LMUV == 0.0 && p->PKY5 == 0.0 && p->PKY4 == 2.0 && p->PKY3 == 0.0 &&
                  p->PDY3 == 0.0 && p->PEY1 == 0.0 && p->PEY2 == 0.0 && p->PHY1 == 0.0 &&
                  p->PHY2 == 0.0 && p->PVY1 == 0.0 && p->PVY2 == 0.0 && p->PVY3 == 0.0 &&
                  p->PVY4 == 0.0 && p->QHZ1 == 0.0 && p->QHZ2 == 0.0 && p->QHZ3 == 0.0 &&
                  p->QHZ4 == 0.0 && p->QBZ2 == 0.0 && p->QBZ3 == 0.0 && p->QBZ4 == 0.0 &&
                  p->QBZ5 == 0.0 && p->QBZ10 == 0.0 && p->QEZ1 == 0.0 && p->QEZ2 == 0.0 &&
                  p->QEZ3 == 0.0 && p->QDZ2 == 0.0 && p->QDZ3 == 0.0 && p->QDZ4 == 0.0;
    }
}

/* ta = tan(alpha), taken by the caller (once for both wheels of an axle) */
static void op_init(const rr_tyre_prep *c, double ta, double fz, double vx, mf_op *o) {
    const rr_tyre_params *p = c->p;
    double vsy = ta * fabs(vx); /* lateral slip speed (ISO: no minus sign) */
    o->fz = fz;
    o->fz0p = c->fz0p;                 /* 4.E1 */
    o->dfz = (fz - o->fz0p) / o->fz0p; /* 4.E2a */
    o->dpi = c->dpi;                   /* 4.E2b */
    o->sv = sgn1(vx);
    o->astar = ta * o->sv;                               /* 4.E3 */
    o->cosp = vx / (sqrt(vx * vx + vsy * vsy) + MF_EPS); /* 4.E6, 4.E6a */
    if (p->mf_version == 52 || (c->fast && p->LMUV == 0.0)) {
        o->lmuy_star = p->LMUY;
    } else {
        o->lmuy_star = p->LMUY / (1.0 + p->LMUV * fabs(vsy) / c->v0); /* 4.E7 (Vs = |Vsy|) */
    }
}

/* The load shape of Kya: sin(PKY4 atan(Fz / ((PKY2 + PKY5 g*^2)(1 + PPY2 dpi) Fz0'))) (4.E25),
 * for MF 5.2 sin(2 atan(Fz / (PKY2 Fz0'))); with PKY4 = 2, sin(2 atan x) = 2x / (1 + x^2). */
static double kya_shape(const rr_tyre_prep *c, double fz, double gs2) {
    const rr_tyre_params *p = c->p;
    double x =
        p->mf_version == 52 ? fz / c->kya_den : fz / ((p->PKY2 + p->PKY5 * gs2) * c->kya_den);
    if (c->fast && c->pky4_two && fabs(x) < 1e150)
        return 2.0 * x / (1.0 + x * x);
    return f_sin(c->fast, c->pky4 * f_atan(c->fast, x));
}

/* The load-only parts of the MF 6.1 lateral force, shared by the evaluations at gamma and at
 * gamma = 0. */
typedef struct mf_load61 {
    double shape;  /* kya_shape at gamma = 0 */
    double kyg0;   /* Fz (PKY6 + PKY7 dfz)(1 + PPY5 dpi) LKYC                  (4.E30) */
    double svyg_c; /* SVyg / g* = Fz (PVY3 + PVY4 dfz) LKYC LMUY'             (4.E28) */
    double svy0;   /* SVy at g* = 0: Fz (PVY1 + PVY2 dfz) LVY LMUY'            (4.E29) */
    double shy0;   /* SHy at g* = 0: (PHY1 + PHY2 dfz) LHY                     (4.E27) */
    double dy0;    /* Dy at g* = 0: (PDY1 + PDY2 dfz)(1 + PPY3 dpi + PPY4 dpi^2) LMUY* Fz */
    double ey0;    /* (PEY1 + PEY2 dfz) LEY                                     (4.E24) */
} mf_load61;

static void load61(const rr_tyre_prep *c, const mf_op *o, mf_load61 *ld) {
    const rr_tyre_params *p = c->p;
    double fz = o->fz, dfz = o->dfz, lmuy_p = o->lmuy_star; /* A_mu = 1 */
    ld->shape = kya_shape(c, fz, 0.0);
    ld->kyg0 = fz * (p->PKY6 + p->PKY7 * dfz) * c->kyg0_c;
    ld->svyg_c = fz * (p->PVY3 + p->PVY4 * dfz) * p->LKYC * lmuy_p;
    ld->svy0 = fz * (p->PVY1 + p->PVY2 * dfz) * p->LVY * lmuy_p;
    ld->shy0 = (p->PHY1 + p->PHY2 * dfz) * p->LHY;
    ld->dy0 = (p->PDY1 + p->PDY2 * dfz) * c->mu_p * o->lmuy_star * fz;
    ld->ey0 = (p->PEY1 + p->PEY2 * dfz) * p->LEY;
}

/* MF 6.1 pure lateral force, 4.E19-4.E30, at inclination gs = sin(gamma). */
static void lat61(const rr_tyre_prep *c, const mf_op *o, const mf_load61 *ld, double gs,
                  mf_lat *l) {
    const rr_tyre_params *p = c->p;
    double gs2 = gs * gs;
    double shape = (gs == 0.0 || c->kya_gfree) ? ld->shape : kya_shape(c, o->fz, gs2);
    l->kya = c->kya_c * (1.0 - p->PKY3 * fabs(gs)) * shape;
    double svyg = ld->svyg_c * gs;
    l->svy = ld->svy0 + svyg;
    l->shy = ld->shy0 + (ld->kyg0 * gs - svyg) / guard(l->kya);
    l->ay = o->astar + l->shy;
    l->cy = c->cy;
    l->dy = ld->dy0 * (1.0 - p->PDY3 * gs2);
    l->ey = min1(ld->ey0 * (1.0 + p->PEY5 * gs2 - (p->PEY3 + p->PEY4 * gs) * sgn1(l->ay)));
    l->by = l->kya / guard(l->cy * l->dy);
    l->fy = magic(c->fast, l->by, l->cy, l->dy, l->ey, l->ay) + l->svy;
}

/* MF 5.2 pure lateral force at gy = gamma LGAY. */
static void lat52(const rr_tyre_prep *c, const mf_op *o, double gy, mf_lat *l) {
    const rr_tyre_params *p = c->p;
    double fz = o->fz, dfz = o->dfz;
    l->kya = c->kya_c * kya_shape(c, fz, 0.0) * (1.0 - p->PKY3 * fabs(gy));
    l->shy = (p->PHY1 + p->PHY2 * dfz) * p->LHY + p->PHY3 * gy;
    l->svy = fz * ((p->PVY1 + p->PVY2 * dfz) * p->LVY + (p->PVY3 + p->PVY4 * dfz) * gy) * p->LMUY;
    l->ay = o->astar + l->shy;
    l->cy = c->cy;
    double muy = (p->PDY1 + p->PDY2 * dfz) * (1.0 - p->PDY3 * gy * gy) * p->LMUY;
    l->dy = muy * fz;
    l->ey =
        min1((p->PEY1 + p->PEY2 * dfz) * (1.0 - (p->PEY3 + p->PEY4 * gy) * sgn1(l->ay)) * p->LEY);
    l->by = l->kya / guard(l->cy * l->dy);
    l->fy = magic(c->fast, l->by, l->cy, l->dy, l->ey, l->ay) + l->svy;
}

/* Pneumatic trail part: t = Dt cos(Ct atan(Bt at - Et (Bt at - atan(Bt at)))) cos'alpha. With
 * Et's base or its camber/sign factor zero, Et needs no atan; with Et = 0 the argument is Bt at. */
static double trail(int fast, double bt, double ct, double dt, double et_base, double qez4,
                    double qez5g, double at, double cosp) {
    double et;
    if (fast && (et_base == 0.0 || qez4 + qez5g == 0.0))
        et = min1(et_base);
    else
        et = min1(et_base * (1.0 + (qez4 + qez5g) * (2.0 / RR_PI) * f_atan(fast, bt * ct * at)));
    double bta = bt * at;
    double phi = (fast && et == 0.0) ? bta : bta - et * (bta - f_atan(fast, bta));
    return dt * f_cos(fast, ct * f_atan(fast, phi)) * cosp;
}

/* gs = sin(gamma), taken by the caller */
static void eval61(const rr_tyre_prep *c, const mf_op *o, double gamma, double gs,
                   rr_tyre_force *f) {
    const rr_tyre_params *p = c->p;
    double dfz = o->dfz, fz = o->fz;
    mf_lat l, l0;
    mf_load61 ld;
    load61(c, o, &ld);
    lat61(c, o, &ld, gs, &l);
    if (gs != 0.0) /* Fy0 at gamma = 0 for the trail term (4.E32) */
        lat61(c, o, &ld, 0.0, &l0);
    else
        l0 = l;
    double sht = p->QHZ1 + p->QHZ2 * dfz + (p->QHZ3 + p->QHZ4 * dfz) * gs;
    double at = o->astar + sht;
    double ar = o->astar + l.shy + l.svy / guard(l.kya);
    double lky_mu = p->LKY / guard(o->lmuy_star);
    double bt = (p->QBZ1 + p->QBZ2 * dfz + p->QBZ3 * dfz * dfz) *
                (1.0 + p->QBZ4 * gamma + p->QBZ5 * fabs(gamma)) * lky_mu;
    double dt = (p->QDZ1 + p->QDZ2 * dfz) * (1.0 + p->QDZ3 * gamma + p->QDZ4 * gamma * gamma) * fz *
                c->dt_c * o->sv; /* dt_c = (1 - PPZ1 dpi) (R0 / Fz0') LTR */
    double et_base = p->QEZ1 + p->QEZ2 * dfz + p->QEZ3 * dfz * dfz;
    double t0 = trail(c->fast, bt, p->QCZ1, dt, et_base, p->QEZ4, p->QEZ5 * gs, at, o->cosp);
    double br = p->QBZ9 * lky_mu + p->QBZ10 * l.by * l.cy;
    double dr = fz * p->UNLOADED_RADIUS *
                ((p->QDZ6 + p->QDZ7 * dfz) * p->LRES +
                 ((p->QDZ8 + p->QDZ9 * dfz) * c->dr_p + (p->QDZ10 + p->QDZ11 * dfz) * fabs(gs)) *
                     gs * p->LKZC) *
                o->lmuy_star * o->sv * o->cosp;
    double mzr = dr * cos_atan(c->fast, br * ar);
    f->fx = 0.0;
    f->fy = l.fy;
    f->mz = -t0 * l0.fy + mzr;
}

static void eval52(const rr_tyre_prep *c, const mf_op *o, double gamma, rr_tyre_force *f) {
    const rr_tyre_params *p = c->p;
    double gy = gamma * p->LGAY, gz = gamma * p->LGAZ, dfz = o->dfz, fz = o->fz;
    mf_lat l;
    lat52(c, o, gy, &l);
    double sht = p->QHZ1 + p->QHZ2 * dfz + (p->QHZ3 + p->QHZ4 * dfz) * gz;
    double at = o->astar + sht;
    double ar = o->astar + l.shy + l.svy / guard(l.kya);
    double lky_mu = p->LKY / guard(p->LMUY);
    double bt = (p->QBZ1 + p->QBZ2 * dfz + p->QBZ3 * dfz * dfz) *
                (1.0 + p->QBZ4 * gz + p->QBZ5 * fabs(gz)) * lky_mu;
    double dt = fz * (p->QDZ1 + p->QDZ2 * dfz) * (1.0 + p->QDZ3 * gz + p->QDZ4 * gz * gz) *
                c->dt_c * o->sv; /* dt_c = (R0 / FNOMIN) LTR */
    double et_base = p->QEZ1 + p->QEZ2 * dfz + p->QEZ3 * dfz * dfz;
    double t = trail(c->fast, bt, p->QCZ1, dt, et_base, p->QEZ4, p->QEZ5 * gz, at, o->cosp);
    double br = p->QBZ9 * lky_mu + p->QBZ10 * l.by * l.cy;
    double dr = fz * ((p->QDZ6 + p->QDZ7 * dfz) * p->LRES + (p->QDZ8 + p->QDZ9 * dfz) * gz) *
                p->UNLOADED_RADIUS * p->LMUY;
    double mzr = dr * cos_atan(c->fast, br * ar) * o->cosp;
    f->fx = 0.0;
    f->fy = l.fy;
    f->mz = -t * l.fy + mzr;
}

/* One loaded tyre with tan(alpha) and sin(gamma) (gs, MF 6.1 only) already taken. */
static void eval_core(const rr_tyre_prep *c, double ta, double gamma, double gs, double fz,
                      double vx, rr_tyre_force *f) {
    if (!(fz > 0.0) || !c->ok) { /* no load (or NaN, or no nominal load): no force */
        f->fx = f->fy = f->mz = 0.0;
        return;
    }
    mf_op o;
    op_init(c, ta, fz, vx, &o);
    if (c->p->mf_version == 52)
        eval52(c, &o, gamma, f);
    else
        eval61(c, &o, gamma, gs, f);
}

static double f_tan(int fast, double x) { return fast ? rr_fast_tan(x) : tan(x); }

/* ---------------------------------------------------------------- public */

void rr_tyre_mf_eval_prep(const rr_tyre_prep *c, const rr_tyre_slip *s, rr_tyre_force *f) {
    RR_ASSERT(c && c->p && s && f);
    if (!(s->fz > 0.0) || !c->ok) {
        f->fx = f->fy = f->mz = 0.0;
        return;
    }
    double gs = c->p->mf_version == 52 ? 0.0 : f_sin(c->fast, s->gamma); /* 4.E4 */
    eval_core(c, f_tan(c->fast, s->alpha), s->gamma, gs, s->fz, s->vx, f);
}

void rr_tyre_mf_eval(const rr_tyre_params *p, const rr_tyre_slip *s, rr_tyre_force *f) {
    RR_ASSERT(p && s && f);
    rr_tyre_prep c;
    rr_tyre_prepare(p, &c);
    rr_tyre_mf_eval_prep(&c, s, f);
}

void rr_tyre_eval_mounted_prep(const rr_tyre_prep *c, int vehicle_side, double alpha, double gamma,
                               double fz, double vx, rr_tyre_force *f) {
    RR_ASSERT(c && c->p && f);
    /* mirror when the wheel is on the other side than the fit: (fy, mz)(a, g) = -F_fit(-a, -g) */
    double m = (vehicle_side < 0) == (c->p->side < 0) ? 1.0 : -1.0;
    rr_tyre_slip s = {0.0, m * alpha, m * gamma, fz, vx};
    rr_tyre_mf_eval_prep(c, &s, f);
    f->fy *= m;
    f->mz *= m;
}

/* Both wheels of an axle for a lean MF 6.1 set (rr_tyre_prep.lean): eval61 with the zero groups
 * left out, in the same order of operations, so the results are the same. What remains, per
 * wheel (alpha* = tan(alpha) sgn(vx), g* = sin(gamma), both mirrored for the wheel):
 *   Kya = PKY1 Fz0' LKY sin(2 atan(Fz / (PKY2 Fz0'))) (pressure terms in kya_c, kden0)  (4.E25)
 *   SHy = Kyg0 g* / (Kya + eps sgn Kya), Kyg0 = Fz (PKY6 + PKY7 dfz) kyg0_c        (4.E27, 30)
 *   Dy = (PDY1 + PDY2 dfz) mu_p LMUY Fz, By = Kya / (Cy Dy + eps), Ey = 0, SVy = 0  (4.E20-26)
 *   Fy = Dy sin(Cy atan(By (alpha* + SHy))), Fy0 the same with SHy = 0 (gamma = 0)       (4.E19)
 *   t0 = QDZ1 Fz dt_c sgn(Vcx) cos(QCZ1 atan(Bt alpha*)) cos'alpha, Bt = bt_c (Et = 0, SHt = 0)
 *   Mz = -t0 Fy0 + Dr / sqrt(1 + (Br ar)^2), ar = alpha* + SHy, Br = br_c, Dr as in eval61
 *   (with QDZ6, QDZ7, QDZ9-11 = 0: Dr = Fz R0 QDZ8 dr_p g* LKZC LMUY sgn(Vcx) cos'alpha).
 * cos'alpha and the trail's cos(QCZ1 atan(Bt alpha*)) are even in alpha*, so both wheels share
 * them (atan and tan are odd, cos even, exactly). */
#if defined(__GNUC__)
/* ---------------------------------------------------------------- both wheels at once */
/* The two wheels of an axle in the two lanes of a GCC/Clang vector: every lane takes exactly the
 * scalar operations of atan_i, sin_i and axle_lean, in the same order (IEEE double, no fma), so the
 * results are the same bits; only the branches become lane selects. A lane that would leave the
 * fast ranges (atan beyond 2^60, sin beyond 3 pi/4, Kya's shape beyond 1e150) sends the call back
 * to the scalar code. */
typedef double v2d __attribute__((vector_size(16)));
typedef long long v2l __attribute__((vector_size(16)));

static inline v2d vsplat(double x) { return (v2d){x, x}; }
static inline v2d vsel(v2l m, v2d a, v2d b) { /* m ? a : b, lane by lane */
    return (v2d)(((v2l)a & m) | ((v2l)b & ~m));
}
static inline v2d vabs(v2d x) { return (v2d)((v2l)x & (v2l){~RR_V2_SIGN, ~RR_V2_SIGN}); }
static inline v2d vcopysign(v2d r, v2d x) {
    const v2l sb = {RR_V2_SIGN, RR_V2_SIGN};
    return (v2d)(((v2l)r & ~sb) | ((v2l)x & sb));
}
static inline int vall(v2l m) { return m[0] && m[1]; }

/* atan_i in both lanes; 0 when a lane is outside |x| < 2^60 (or NaN) */
static inline int vatan(v2d x, v2d *out) {
    v2d a = vabs(x);
    if (!vall(a < vsplat(0x1p60)))
        return 0;
    v2l inv = a > vsplat(1.0);
    v2d t = vsel(inv, vsplat(1.0) / a, a);
    v2d k8 = vsplat(8.0) * t + vsplat(0.5);
    int k0 = (int)k8[0], k1 = (int)k8[1];
    v2d c = vsplat(0.125) * (v2d){(double)k0, (double)k1};
    v2d u = vsel(inv, c - t, t - c) / (vsplat(1.0) + t * c);
    v2d s = u * u;
    v2d tail =
        u + u * s *
                (vsplat(AT0) +
                 s * (vsplat(AT1) + s * (vsplat(AT2) + s * (vsplat(AT3) + s * vsplat(AT4)))));
    int i0 = inv[0] ? 1 : 0, i1 = inv[1] ? 1 : 0;
    v2d hi = {atan_t[k0][i0][0], atan_t[k1][i1][0]};
    v2d lo = {atan_t[k0][i0][1], atan_t[k1][i1][1]};
    *out = vcopysign(hi + (lo + tail), x);
    return 1;
}

static inline v2d vksin(v2d r) {
    v2d s = r * r;
    return r +
           r * s *
               (vsplat(SN0) +
                s * (vsplat(SN1) +
                     s * (vsplat(SN2) + s * (vsplat(SN3) + s * (vsplat(SN4) + s * vsplat(SN5))))));
}
static inline v2d vkcos(v2d r) {
    v2d s = r * r;
    return vsplat(1.0) - vsplat(0.5) * s +
           s * s *
               (vsplat(CS0) +
                s * (vsplat(CS1) +
                     s * (vsplat(CS2) + s * (vsplat(CS3) + s * (vsplat(CS4) + s * vsplat(CS5))))));
}

/* sin_i in both lanes for |x| < pi/4 (ksin) or n = +-1 (copysign(kcos(r1), x)); 0 otherwise */
static inline int vsin(v2d x, v2d *out) {
    v2d a = vabs(x);
    v2l small = a < vsplat(RR_PIO4_);
    v2d y = a * vsplat(TWO_OVER_PI);
    v2l one = (y < vsplat(1.5)) & (y >= vsplat(0.5));
    if (!vall(small | one))
        return 0;
    v2d r1 = ((a - vsplat(RED_P1)) - vsplat(RED_P2)) - vsplat(RED_P3);
    *out = vsel(small, vksin(x), vcopysign(vkcos(r1), x));
    return 1;
}

static inline v2d vsgn1(v2d x) { return vsel(x < vsplat(0.0), vsplat(-1.0), vsplat(1.0)); }
static inline v2d vguard(v2d x) { return x + vsplat(MF_EPS) * vsgn1(x); }

/* axle_lean's wheel loop for both wheels; 0 when a lane needs the scalar code */
static int axle_lean_v(const rr_tyre_prep *c, double ta, double gs, const double fz[2], double sv,
                       double cosp, double ctr, double m0, rr_tyre_force f[2]) {
    const rr_tyre_params *p = c->p;
    const v2d m = {m0, -m0};
    const v2d fzk = {fz[0], fz[1]};
    const v2l loaded = fzk > vsplat(0.0);
    const v2d svv = vsplat(sv);
    const v2d astar = (m * vsplat(ta)) * svv, gsk = m * vsplat(gs);
    const v2d fz0p = vsplat(c->fz0p);
    const v2d dfz = (fzk - fz0p) / fz0p;
    const v2d x = fzk / vsplat(c->kden0);
    if (!vall((vabs(x) < vsplat(1e150)) | ~loaded))
        return 0;
    const v2d shape = vsplat(2.0) * x / (vsplat(1.0) + x * x);
    const v2d kya = vsplat(c->kya_c) * shape;
    const v2d kyg0 = fzk * (vsplat(p->PKY6) + vsplat(p->PKY7) * dfz) * vsplat(c->kyg0_c);
    const v2d shy = kyg0 * gsk / vguard(kya);
    const v2d ay = astar + shy;
    const v2d dy =
        (vsplat(p->PDY1) + vsplat(p->PDY2) * dfz) * vsplat(c->mu_p) * vsplat(p->LMUY) * fzk;
    const v2d cy = vsplat(c->cy);
    const v2d by = kya / vguard(cy * dy);
    v2d at1, at0, s1, s0;
    if (!vatan(by * ay, &at1) || !vsin(cy * at1, &s1) || !vatan(by * astar, &at0) ||
        !vsin(cy * at0, &s0))
        return 0;
    const v2d fy = dy * s1 + vsplat(0.0);
    const v2d fy0 = vsel(gsk != vsplat(0.0), dy * s0 + vsplat(0.0), fy);
    const v2d t0 = vsplat(p->QDZ1) * fzk * vsplat(c->dt_c) * svv * vsplat(ctr) * vsplat(cosp);
    const v2d drb = c->dr_lean ? vsplat(c->dr_a0) + vsplat(c->qdz8_p) * gsk * vsplat(p->LKZC)
                               : (vsplat(p->QDZ6) + vsplat(p->QDZ7) * dfz) * vsplat(p->LRES) +
                                     ((vsplat(p->QDZ8) + vsplat(p->QDZ9) * dfz) * vsplat(c->dr_p) +
                                      (vsplat(p->QDZ10) + vsplat(p->QDZ11) * dfz) * vabs(gsk)) *
                                         gsk * vsplat(p->LKZC);
    const v2d dr = fzk * vsplat(p->UNLOADED_RADIUS) * drb * vsplat(p->LMUY) * svv * vsplat(cosp);
    const v2d brar = vsplat(c->br_c) * ay;
    const v2d q = vsplat(1.0) + brar * brar;
    const v2d rs = vsplat(1.0) / (v2d){sqrt(q[0]), sqrt(q[1])};
    const v2d mz = -t0 * fy0 + dr * rs;
    /* no load: zero forces (mirrored zeros, as the scalar loop) */
    const v2d zero = vsplat(0.0) * m;
    const v2d fyo = vsel(loaded, fy * m, zero), mzo = vsel(loaded, mz * m, zero);
    for (int k = 0; k < 2; k++) {
        f[k].fx = 0.0;
        f[k].fy = fyo[k];
        f[k].mz = mzo[k];
    }
    return 1;
}
#endif

/* What axle_lean takes per axle before the wheel loop: tan(alpha) and sin(gamma) (0 when neither
 * wheel is loaded, as rr_tyre_eval_axle_prep), sgn(vx), cos'alpha and the trail's cosine, which
 * both wheels share, and the mirror of the left wheel. */
typedef struct axle_in {
    double ta, gs, sv, cosp, ctr, m0;
} axle_in;

static void axle_in_lean(const rr_tyre_prep *c, double alpha, double gamma, const double fz[2],
                         double vx, axle_in *a) {
    const rr_tyre_params *p = c->p;
    double ta = 0.0, gs = 0.0;
    if (fz[0] > 0.0 || fz[1] > 0.0) {
        ta = tan_i(alpha);
        gs = sin_i(gamma);
    }
    const double sv = sgn1(vx);
    const double vsy = ta * fabs(vx);
    a->ta = ta;
    a->gs = gs;
    a->sv = sv;
    a->cosp = vx / (sqrt(vx * vx + vsy * vsy) + MF_EPS); /* 4.E6, 4.E6a */
    a->ctr = cos_i(p->QCZ1 * atan_i(c->bt_c * (ta * sv)));
    a->m0 = p->side >= 0 ? 1.0 : -1.0; /* mirror of the left wheel, k = 0 */
}

static void axle_lean(const rr_tyre_prep *c, const axle_in *a, const double fz[2],
                      rr_tyre_force f[2]) {
    const rr_tyre_params *p = c->p;
    const double ta = a->ta, gs = a->gs, sv = a->sv, cosp = a->cosp, ctr = a->ctr, m0 = a->m0;
#if defined(__GNUC__)
    if (axle_lean_v(c, ta, gs, fz, sv, cosp, ctr, m0, f))
        return;
#endif
    for (int k = 0; k < 2; k++) {
        const double m = k == 0 ? m0 : -m0;
        const double fzk = fz[k];
        if (!(fzk > 0.0)) { /* no load: zero forces (mirrored zeros, as eval_core and *= m) */
            f[k].fx = 0.0;
            f[k].fy = f[k].mz = 0.0 * m;
            continue;
        }
        const double astar = (m * ta) * sv, gsk = m * gs;
        const double dfz = (fzk - c->fz0p) / c->fz0p;
        const double x = fzk / c->kden0;
        const double shape = fabs(x) < 1e150 ? 2.0 * x / (1.0 + x * x) : sin_i(c->pky4 * atan_i(x));
        const double kya = c->kya_c * shape;
        const double kyg0 = fzk * (p->PKY6 + p->PKY7 * dfz) * c->kyg0_c;
        const double shy = kyg0 * gsk / guard(kya);
        const double ay = astar + shy;
        const double dy = (p->PDY1 + p->PDY2 * dfz) * c->mu_p * p->LMUY * fzk;
        const double by = kya / guard(c->cy * dy);
        const double fy = dy * sin_i(c->cy * atan_i(by * ay)) + 0.0;
        const double fy0 = gsk != 0.0 ? dy * sin_i(c->cy * atan_i(by * astar)) + 0.0 : fy;
        const double t0 = p->QDZ1 * fzk * c->dt_c * sv * ctr * cosp;
        const double drb = c->dr_lean ? c->dr_a0 + c->qdz8_p * gsk * p->LKZC /* QDZ6,7,9-11 = 0 */
                                      : (p->QDZ6 + p->QDZ7 * dfz) * p->LRES +
                                            ((p->QDZ8 + p->QDZ9 * dfz) * c->dr_p +
                                             (p->QDZ10 + p->QDZ11 * dfz) * fabs(gsk)) *
                                                gsk * p->LKZC;
        const double dr = fzk * p->UNLOADED_RADIUS * drb * p->LMUY * sv * cosp;
        const double brar = c->br_c * ay;
        const double mz = -t0 * fy0 + dr * (1.0 / sqrt(1.0 + brar * brar));
        f[k].fx = 0.0;
        f[k].fy = fy * m;
        f[k].mz = mz * m;
    }
}

#if defined(__GNUC__)
/* ---------------------------------------------------------------- both axles at once */
/* The four-lane functions of sim_tyre_v4.h, built here for AVX2 where the CPU has it (clones
 * picked at load time), for SSE2 otherwise; IEEE double either way, no fma. */
/* sincos_i of four values all below pi/4 in magnitude (ksin and kcos, as sincos_i takes them);
 * 0, with nothing written, when one is not */
#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
sincos4_small(const double *x, double *sn, double *cs) {
    v4d v = v4load(x);
    if (!v4all(v4abs(v) < v4splat(RR_PIO4_)))
        return 0;
    const v4d s = v4ksin(v), c = v4kcos(v);
    memcpy(sn, &s, sizeof s);
    memcpy(cs, &c, sizeof c);
    return 1;
}

/* sincos4_small with the four values as arguments: they come in registers, not through a
 * vector load of four scalars just stored (which the processor cannot forward from the stores) */
#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
sincos4_small_args(double x0, double x1, double x2, double x3, double *sn, double *cs) {
    const v4d v = {x0, x1, x2, x3};
    if (!v4all(v4abs(v) < v4splat(RR_PIO4_)))
        return 0;
    const v4d s = v4ksin(v), c = v4kcos(v);
    memcpy(sn, &s, sizeof s);
    memcpy(cs, &c, sizeof c);
    return 1;
}

#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
axles_lean_v4(const rr_tyre_axles_prep *ap, const double alpha[2], const double gamma[2],
              const double fz[4], double vx, rr_tyre_force f[4]) {
    return axles_lean_body(ap, alpha, gamma, fz, vx, f, 0, NULL, NULL, NULL, NULL);
}

#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
axles_lean_v4_fy_mz(const rr_tyre_axles_prep *ap, const double alpha[2], const double gamma[2],
                    const double fz[4], double vx, double fy[4], double mz[4]) {
    return axles_lean_body(ap, alpha, gamma, fz, vx, NULL, 0, NULL, NULL, fy, mz);
}

#if defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static int
axles_lean_v4_dfz(const rr_tyre_axles_prep *ap, const double alpha[2], const double gamma[2],
                  const double fz[4], double vx, rr_tyre_force f[4], double dfy[4], double dmz[4]) {
    return axles_lean_body(ap, alpha, gamma, fz, vx, f, 1, dfy, dmz, NULL, NULL);
}
#endif

void rr_tyre_eval_axle_prep(const rr_tyre_prep *c, double alpha, double gamma, const double fz[2],
                            double vx, rr_tyre_force f[2]) {
    RR_ASSERT(c && c->p && fz && f);
    if (c->lean && c->fast) {
        axle_in a;
        axle_in_lean(c, alpha, gamma, fz, vx, &a);
        axle_lean(c, &a, fz, f);
        return;
    }
    /* tan and sin are odd (exactly, libm's and the fast ones), so the mirrored wheel's
     * tan(-alpha), sin(-gamma) are the negated values: the same bits as two mounted calls */
    double ta = 0.0, gs = 0.0;
    if ((fz[0] > 0.0 || fz[1] > 0.0) && c->ok) {
        ta = f_tan(c->fast, alpha);
        gs = c->p->mf_version == 52 ? 0.0 : f_sin(c->fast, gamma);
    }
    for (int k = 0; k < 2; k++) {
        int side = k == 0 ? +1 : -1; /* left, right */
        double m = (side < 0) == (c->p->side < 0) ? 1.0 : -1.0;
        eval_core(c, m * ta, m * gamma, m * gs, fz[k], vx, &f[k]);
        f[k].fy *= m;
        f[k].mz *= m;
    }
}

void rr_tyre_prepare_axles(const rr_tyre_prep *front, const rr_tyre_prep *rear,
                           rr_tyre_axles_prep *a) {
    RR_ASSERT(front && front->p && rear && rear->p && a);
    memset(a, 0, sizeof *a);
    a->front = front;
    a->rear = rear;
    a->lean = front->lean && front->fast && rear->lean && rear->fast;
    if (!a->lean)
        return;
    a->dr_mode = front->dr_lean && rear->dr_lean ? 0 : 1;
    const rr_tyre_prep *c[2] = {front, rear};
    for (int w = 0; w < 4; w++) {
        const rr_tyre_prep *ck = c[w >> 1];
        const rr_tyre_params *p = ck->p;
        const double m0 = p->side >= 0 ? 1.0 : -1.0; /* mirror of the left wheel */
        const double v[AK_COUNT] = {
            [AK_M] = (w & 1) ? -m0 : m0,  [AK_BT_C] = ck->bt_c,   [AK_QCZ1] = p->QCZ1,
            [AK_FZ0P] = ck->fz0p,         [AK_KDEN0] = ck->kden0, [AK_KYA_C] = ck->kya_c,
            [AK_PKY6] = p->PKY6,          [AK_PKY7] = p->PKY7,    [AK_KYG0_C] = ck->kyg0_c,
            [AK_PDY1] = p->PDY1,          [AK_PDY2] = p->PDY2,    [AK_MU_P] = ck->mu_p,
            [AK_LMUY] = p->LMUY,          [AK_CY] = ck->cy,       [AK_QDZ1] = p->QDZ1,
            [AK_DT_C] = ck->dt_c,         [AK_DR_A0] = ck->dr_a0, [AK_QDZ8_P] = ck->qdz8_p,
            [AK_LKZC] = p->LKZC,          [AK_QDZ6] = p->QDZ6,    [AK_QDZ7] = p->QDZ7,
            [AK_LRES] = p->LRES,          [AK_QDZ8] = p->QDZ8,    [AK_QDZ9] = p->QDZ9,
            [AK_DR_P] = ck->dr_p,         [AK_QDZ10] = p->QDZ10,  [AK_QDZ11] = p->QDZ11,
            [AK_R0] = p->UNLOADED_RADIUS, [AK_BR_C] = ck->br_c,   [AK_DR_LEAN] = 0.0,
        };
        for (int k = 0; k < AK_COUNT; k++)
            a->k[k][w] = v[k];
        const long long all = ck->dr_lean ? -1 : 0; /* a lane mask, all bits or none */
        memcpy(&a->k[AK_DR_LEAN][w], &all, sizeof all);
    }
}

void rr_tyre_eval_axles_prep(const rr_tyre_axles_prep *a, const double alpha[2],
                             const double gamma[2], const double fz[4], double vx,
                             rr_tyre_force f[4]) {
    RR_ASSERT(a && a->front && a->rear && alpha && gamma && fz && f);
    if (a->lean) {
#if defined(__GNUC__)
        if (axles_lean_v4(a, alpha, gamma, fz, vx, f))
            return;
#endif
        axle_in in[2];
        axle_in_lean(a->front, alpha[0], gamma[0], fz, vx, &in[0]);
        axle_in_lean(a->rear, alpha[1], gamma[1], fz + 2, vx, &in[1]);
        axle_lean(a->front, &in[0], fz, f);
        axle_lean(a->rear, &in[1], fz + 2, f + 2);
        return;
    }
    rr_tyre_eval_axle_prep(a->front, alpha[0], gamma[0], fz, vx, f);
    rr_tyre_eval_axle_prep(a->rear, alpha[1], gamma[1], fz + 2, vx, f + 2);
}

int rr_tyre_eval_axles_fy_mz(const rr_tyre_axles_prep *a, const double alpha[2],
                             const double gamma[2], const double fz[4], double vx, double fy[4],
                             double mz[4]) {
#if defined(__GNUC__)
    if (a->lean)
        return axles_lean_v4_fy_mz(a, alpha, gamma, fz, vx, fy, mz);
#endif
    (void)a, (void)alpha, (void)gamma, (void)fz, (void)vx, (void)fy, (void)mz;
    return 0;
}

int rr_tyre_eval_axles_dfz(const rr_tyre_axles_prep *a, const double alpha[2],
                           const double gamma[2], const double fz[4], double vx, rr_tyre_force f[4],
                           double dfy[4], double dmz[4]) {
    RR_ASSERT(a && a->front && a->rear && alpha && gamma && fz && f && dfy && dmz);
#if defined(__GNUC__)
    if (a->lean)
        return axles_lean_v4_dfz(a, alpha, gamma, fz, vx, f, dfy, dmz);
#endif
    return 0;
}

void rr_tyre_eval_mounted(const rr_tyre_params *p, int vehicle_side, double alpha, double gamma,
                          double fz, double vx, rr_tyre_force *f) {
    RR_ASSERT(p && f);
    rr_tyre_prep c;
    rr_tyre_prepare(p, &c);
    rr_tyre_eval_mounted_prep(&c, vehicle_side, alpha, gamma, fz, vx, f);
}

double rr_tyre_cornering_stiffness(const rr_tyre_params *p, double fz) {
    RR_ASSERT(p);
    rr_tyre_prep c;
    rr_tyre_prepare(p, &c);
    if (!(fz > 0.0) || !c.ok)
        return 0.0;
    mf_op o;
    op_init(&c, 0.0, fz, 1.0, &o);
    mf_lat l;
    if (p->mf_version == 52) {
        lat52(&c, &o, 0.0, &l);
    } else {
        mf_load61 ld;
        load61(&c, &o, &ld);
        lat61(&c, &o, &ld, 0.0, &l);
    }
    /* dFy/dalpha = dFy/dalpha_y (SHy does not depend on alpha), d(alpha*)/d(alpha) = 1 at 0 */
    return magic_slope(l.by, l.cy, l.dy, l.ey, l.ay);
}
