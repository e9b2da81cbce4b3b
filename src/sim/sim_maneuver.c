/* sim_maneuver.c - hand-wheel programs (SPEC.md section 4, paper figures 1 and 2).
 *
 * fishhook:   NHTSA type 1a as the paper's figure 1: ramp at rate to +A, dwell T1, ramp at rate
 *             to -A, hold, return to 0 at the same rate. Variant: the countersteer starts when the
 *             roll rate first falls to the feedback threshold after the first ramp (NHTSA roll-rate
 *             feedback) instead of after the fixed dwell.
 * sine:       A sin(2 pi f (t - t0)) for N whole cycles, then 0.
 * sine_dwell: FMVSS 126: 3/4 cycle of A sin(2 pi f t) (to -A), dwell at -A, last 1/4 cycle to 0.
 * step:       ramp at rate to A, hold.
 * table:      linear between (t, swa) points, held after the last.
 * The sign of every program is multiplied by `direction` (+1: first steer to the left).
 * Breakpoints (where the angle's slope jumps) are published so steps land on them exactly.
 * The sines are rr_fast_sin (sim_internal.h: within a few ulp of libm, the same on every libm).
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_sim.h"
#include "sim_internal.h"

void rr_maneuver_default(rr_maneuver *m, rr_maneuver_kind kind) {
    memset(m, 0, sizeof *m);
    m->kind = kind;
    m->start_s = 0.0;
    m->amplitude_rad = 270.0 * RR_DEG;
    m->rate_radps = 720.0 * RR_DEG;
    m->dwell_s = kind == RR_MAN_SINE_DWELL ? 0.5 : 0.25;
    m->hold_s = 3.0;
    m->roll_rate_feedback = 0;
    m->feedback_roll_rate_radps = 1.5 * RR_DEG;
    m->frequency_hz = kind == RR_MAN_SINE_DWELL ? 0.7 : 0.3;
    m->cycles = 3;
    m->direction = 1;
}

const char *rr_maneuver_kind_name(rr_maneuver_kind k) {
    switch (k) {
    case RR_MAN_FISHHOOK:
        return "fishhook";
    case RR_MAN_SINE:
        return "sine";
    case RR_MAN_SINE_DWELL:
        return "sine_dwell";
    case RR_MAN_STEP:
        return "step";
    case RR_MAN_TABLE:
        return "table";
    case RR_MAN_NONE:
        return "none";
    }
    return "?";
}

/* fishhook breakpoints: t[0] start, t[1] at +A, t[2] countersteer start (t_counter for the
 * feedback variant), t[3] at -A, t[4] hold end, t[5] back at 0 */
static void fishhook_times(const rr_maneuver *m, double t_counter, double t[6]) {
    double ramp = m->amplitude_rad / m->rate_radps;
    t[0] = m->start_s;
    t[1] = t[0] + ramp;
    t[2] = m->roll_rate_feedback ? t_counter : t[1] + m->dwell_s;
    t[3] = t[2] + 2.0 * ramp;
    t[4] = t[3] + m->hold_s;
    t[5] = t[4] + ramp;
}

static int sine_dwell_times(const rr_maneuver *m, double t[4]) {
    double per = 1.0 / m->frequency_hz;
    t[0] = m->start_s;
    t[1] = t[0] + 0.75 * per;
    t[2] = t[1] + m->dwell_s;
    t[3] = t[2] + 0.25 * per;
    return 4;
}

static double eval_at(const rr_maneuver *m, double t_counter, double t) {
    const double A = m->amplitude_rad, d = m->direction >= 0 ? 1.0 : -1.0;
    switch (m->kind) {
    case RR_MAN_FISHHOOK: {
        double k[6];
        fishhook_times(m, t_counter, k);
        double R = m->rate_radps;
        if (t <= k[0])
            return 0.0;
        if (t < k[1])
            return d * R * (t - k[0]);
        if (t <= k[2])
            return d * A;
        if (t < k[3])
            return d * (A - R * (t - k[2]));
        if (t <= k[4])
            return -d * A;
        if (t < k[5])
            return -d * (A - R * (t - k[4]));
        return 0.0;
    }
    case RR_MAN_SINE: {
        double tend = m->start_s + m->cycles / m->frequency_hz;
        if (t <= m->start_s || t >= tend)
            return 0.0;
        return d * A * rr_fast_sin(2.0 * RR_PI * m->frequency_hz * (t - m->start_s));
    }
    case RR_MAN_SINE_DWELL: {
        double k[4];
        sine_dwell_times(m, k);
        double w = 2.0 * RR_PI * m->frequency_hz;
        if (t <= k[0] || t >= k[3])
            return 0.0;
        if (t < k[1])
            return d * A * rr_fast_sin(w * (t - k[0]));
        if (t <= k[2])
            return -d * A;
        return d * A * rr_fast_sin(w * (t - k[2]) + 1.5 * RR_PI);
    }
    case RR_MAN_STEP: {
        double t1 = m->start_s + A / m->rate_radps;
        if (t <= m->start_s)
            return 0.0;
        if (t < t1)
            return d * m->rate_radps * (t - m->start_s);
        return d * A;
    }
    case RR_MAN_TABLE: {
        int n = m->n_table;
        if (n <= 0)
            return 0.0;
        const double *tt = m->table_t, *sw = m->table_swa;
        if (t <= tt[0])
            return d * sw[0];
        if (t >= tt[n - 1])
            return d * sw[n - 1];
        int lo = 0, hi = n - 1;
        while (hi - lo > 1) {
            int mid = lo + (hi - lo) / 2;
            if (tt[mid] <= t)
                lo = mid;
            else
                hi = mid;
        }
        double w = (t - tt[lo]) / (tt[hi] - tt[lo]);
        return d * (sw[lo] + w * (sw[hi] - sw[lo]));
    }
    case RR_MAN_NONE:
        return 0.0;
    }
    return 0.0;
}

static double first_after(const double *k, int n, double t) {
    const double eps = 1e-12;
    for (int i = 0; i < n; i++)
        if (k[i] > t + eps && isfinite(k[i]))
            return k[i];
    return INFINITY;
}

static double next_breakpoint(const rr_maneuver *m, double t_counter, double t) {
    switch (m->kind) {
    case RR_MAN_FISHHOOK: {
        double k[6];
        fishhook_times(m, t_counter, k);
        return first_after(k, 6, t);
    }
    case RR_MAN_SINE: {
        double k[2] = {m->start_s, m->start_s + m->cycles / m->frequency_hz};
        return first_after(k, 2, t);
    }
    case RR_MAN_SINE_DWELL: {
        double k[4];
        sine_dwell_times(m, k);
        return first_after(k, 4, t);
    }
    case RR_MAN_STEP: {
        double k[2] = {m->start_s, m->start_s + m->amplitude_rad / m->rate_radps};
        return first_after(k, 2, t);
    }
    case RR_MAN_TABLE: {
        /* tables are short: a linear scan is fine and allocation-free */
        return m->n_table > 0 ? first_after(m->table_t, m->n_table, t) : INFINITY;
    }
    case RR_MAN_NONE:
        return INFINITY;
    }
    return INFINITY;
}

double rr_maneuver_eval(const rr_maneuver *m, double t) { return eval_at(m, INFINITY, t); }

double rr_maneuver_next_breakpoint(const rr_maneuver *m, double t) {
    return next_breakpoint(m, INFINITY, t);
}

void rr_steer_start(rr_steer *s, const rr_maneuver *man) {
    s->man = man;
    s->t_counter = INFINITY;
    s->fb_armed = 0;
}

double rr_steer_eval(const rr_steer *s, double t) { return eval_at(s->man, s->t_counter, t); }

double rr_steer_next_breakpoint(const rr_steer *s, double t) {
    return next_breakpoint(s->man, s->t_counter, t);
}

int rr_steer_observe(rr_steer *s, double t, double roll_rate) {
    const rr_maneuver *m = s->man;
    if (m->kind != RR_MAN_FISHHOOK || !m->roll_rate_feedback || isfinite(s->t_counter))
        return 0;
    double t1 = m->start_s + m->amplitude_rad / m->rate_radps;
    if (t < t1 - 1e-12)
        return 0;
    double rate = fabs(roll_rate);
    if (!s->fb_armed) {
        /* arm once the roll rate has risen above the threshold (the body is rolling) */
        if (rate > m->feedback_roll_rate_radps)
            s->fb_armed = 1;
        return 0;
    }
    if (rate <= m->feedback_roll_rate_radps) {
        s->t_counter = t;
        return 1;
    }
    return 0;
}

double rr_maneuver_end_time(const rr_maneuver *m) {
    switch (m->kind) {
    case RR_MAN_FISHHOOK: {
        double k[6];
        fishhook_times(m, INFINITY, k);
        return k[5];
    }
    case RR_MAN_SINE:
        return m->start_s + m->cycles / m->frequency_hz;
    case RR_MAN_SINE_DWELL: {
        double k[4];
        sine_dwell_times(m, k);
        return k[3];
    }
    case RR_MAN_STEP:
        return m->start_s + m->amplitude_rad / m->rate_radps;
    case RR_MAN_TABLE:
        return m->n_table > 0 ? m->table_t[m->n_table - 1] : 0.0;
    case RR_MAN_NONE:
        return 0.0;
    }
    return 0.0;
}

#define BAD(key, what)                                                                             \
    do {                                                                                           \
        rr_diag_set(d, NULL, 0, key, what, NULL, NULL);                                            \
        return RR_ERANGE;                                                                          \
    } while (0)

int rr_maneuver_check(const rr_maneuver *m, rr_diag *d) {
    if (!isfinite(m->start_s) || m->start_s < 0)
        BAD("start_s", "a finite time >= 0");
    if (!isfinite(m->amplitude_rad))
        BAD("amplitude_deg", "a finite angle");
    switch (m->kind) {
    case RR_MAN_FISHHOOK:
        if (!(m->rate_radps > 0) || !isfinite(m->rate_radps))
            BAD("rate_degps", "a positive rate");
        if (!(m->dwell_s >= 0) || !isfinite(m->dwell_s))
            BAD("dwell_s", "a duration >= 0");
        if (!(m->hold_s >= 0) || !isfinite(m->hold_s))
            BAD("hold_s", "a duration >= 0");
        if (m->roll_rate_feedback && !(m->feedback_roll_rate_radps > 0))
            BAD("feedback_roll_rate_degps", "a positive roll rate");
        break;
    case RR_MAN_SINE:
        if (!(m->frequency_hz > 0) || !isfinite(m->frequency_hz))
            BAD("frequency_hz", "a positive frequency");
        if (m->cycles < 1 || m->cycles > RR_MAX_CYCLES)
            BAD("cycles", "a whole number 1..64");
        break;
    case RR_MAN_SINE_DWELL:
        if (!(m->frequency_hz > 0) || !isfinite(m->frequency_hz))
            BAD("frequency_hz", "a positive frequency");
        if (!(m->dwell_s >= 0) || !isfinite(m->dwell_s))
            BAD("dwell_s", "a duration >= 0");
        break;
    case RR_MAN_STEP:
        if (!(m->rate_radps > 0) || !isfinite(m->rate_radps))
            BAD("rate_degps", "a positive rate");
        break;
    case RR_MAN_TABLE:
        if (m->n_table < 1 || !m->table_t || !m->table_swa)
            BAD("table", "at least one row");
        for (int i = 0; i < m->n_table; i++) {
            if (!isfinite(m->table_t[i]) || !isfinite(m->table_swa[i]))
                BAD("table", "finite numbers");
            if (i > 0 && !(m->table_t[i] > m->table_t[i - 1]))
                BAD("table", "strictly increasing times");
        }
        break;
    case RR_MAN_NONE:
        break;
    }
    return RR_OK;
}
