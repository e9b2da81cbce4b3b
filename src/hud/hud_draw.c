/* hud_draw.c - the widgets: values panel, RCF gauge, strip chart, wheel-lift labels, banners,
 * inset frame. Static parts (gauge face, chart axes and history curves) are drawn once per run
 * into the static layer; the rest is drawn each frame. Colours and lengths: hud_style.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hud_internal.h"

#define DEG_SIGN "\xc2\xb0"
#define M2PS2 "m\xc2\xb2/s\xc2\xb2"
#define EM_DASH "\xe2\x80\x94"

void hud_set_rgba(cairo_t *cr, hud_rgba c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void hud_round_rect(cairo_t *cr, hud_box b, double r) {
    r = fmin(r, 0.5 * fmin(b.w, b.h));
    cairo_new_sub_path(cr);
    cairo_arc(cr, b.x + b.w - r, b.y + r, r, -0.5 * RR_PI, 0.0);
    cairo_arc(cr, b.x + b.w - r, b.y + b.h - r, r, 0.0, 0.5 * RR_PI);
    cairo_arc(cr, b.x + r, b.y + b.h - r, r, 0.5 * RR_PI, RR_PI);
    cairo_arc(cr, b.x + r, b.y + r, r, RR_PI, 1.5 * RR_PI);
    cairo_close_path(cr);
}

/* a panel background: translucent fill and a hairline edge on whole pixels */
static void panel_bg(cairo_t *cr, const rr_hud *hud, hud_box b) {
    hud_box e = {floor(b.x) + 0.5, floor(b.y) + 0.5, floor(b.w), floor(b.h)};
    hud_round_rect(cr, e, hud->st->radius * hud->s);
    hud_set_rgba(cr, hud->st->panel_bg);
    cairo_fill_preserve(cr);
    hud_set_rgba(cr, hud->st->panel_edge);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
}

/* number or "n/a"; a value that rounds to zero prints without a minus sign */
static const char *fmt_num(char *buf, size_t n, double v, int prec, int sign) {
    if (!isfinite(v)) {
        snprintf(buf, n, "n/a");
        return buf;
    }
    if (fabs(v) < 0.5 * pow(10.0, -prec))
        v = 0.0;
    snprintf(buf, n, sign ? "%+.*f" : "%.*f", prec, v);
    return buf;
}

/* RCF as shown on the gauge and in the legend: two decimals, but a negative value that would
 * round to "0.00" keeps its sign and shows its size ("-0.0013" under BELOW ZERO, never "0.00") */
static const char *fmt_rcf(char *buf, size_t n, double v) {
    if (isfinite(v) && v < 0 && v > -0.005) {
        snprintf(buf, n, "%.2g", v);
        return buf;
    }
    return fmt_num(buf, n, v, 2, 0);
}

/* a state's colour from the one table of states (rr_rules.h), opaque */
static hud_rgba state_colour(const hud_style *st, int state) {
    if (state < 0 || state >= RR_RS_COUNT)
        return st->unknown;
    double c[3];
    rr_roll_state_rgb(state, c);
    return (hud_rgba){c[0], c[1], c[2], 1.0};
}

/* the RCF zones are the first three states of the ladder */
static hud_rgba zone_colour(const hud_style *st, int zone) {
    static const int zone_state[3] = {RR_RS_SAFE, RR_RS_MARGINAL, RR_RS_RCF_BELOW_ZERO};
    return zone >= 0 && zone < 3 ? state_colour(st, zone_state[zone]) : st->unknown;
}

static double marginal_rcf(const rr_hud *hud, const rr_hud_input *in) {
    double s = (isfinite(in->rcf_static) && in->rcf_static > 0.0) ? in->rcf_static : hud->rg.rcf_hi;
    return 0.25 * s;
}

/* text baseline that centres a text style vertically on y */
static double mid_baseline(const rr_hud *hud, int ts, double y) {
    return y + 0.36 * hud->st->text_style[ts].size * hud->s;
}

/* ---------------------------------------------------------------- gauge */

static double gauge_angle(const rr_hud *hud, double v) {
    const double sweep = hud->st->dial_sweep_deg;
    double f = (v - hud->rg.rcf_lo) / (hud->rg.rcf_hi - hud->rg.rcf_lo);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    return (90.0 + 0.5 * (360.0 - sweep) + f * sweep) * RR_DEG;
}

static void gauge_arc(cairo_t *cr, const rr_hud *hud, const hud_layout *L, double v0, double v1,
                      double width, hud_rgba c) {
    if (!(v1 > v0))
        return;
    cairo_new_path(cr);
    cairo_arc(cr, L->gauge_cx, L->gauge_cy, L->gauge_r, gauge_angle(hud, v0), gauge_angle(hud, v1));
    cairo_set_line_width(cr, width);
    hud_set_rgba(cr, c);
    cairo_stroke(cr);
}

/* compact bar: x of an RCF value */
static double bar_x(const rr_hud *hud, const hud_layout *L, double v) {
    double f = (v - hud->rg.rcf_lo) / (hud->rg.rcf_hi - hud->rg.rcf_lo);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    return L->bar.x + f * L->bar.w;
}

/* compact bar: a needle (a tick across the bar) at v */
static void bar_needle(cairo_t *cr, const rr_hud *hud, const hud_layout *L, double v, double wf,
                       hud_rgba fill) {
    const double s = hud->s, x = bar_x(hud, L, v), hw = 0.5 * hud->st->needle_w * s * wf;
    const hud_box b = L->bar;
    cairo_new_path(cr);
    cairo_rectangle(cr, x - hw, b.y - 2.0 * s, 2.0 * hw, b.h + 4.0 * s);
    hud_set_rgba(cr, fill);
    cairo_fill_preserve(cr);
    hud_set_rgba(cr, hud->st->needle_edge);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
}

/* 1 when the multiples of step in [lo, hi] are a few ticks to draw: finite, step > 0, at most
 * 1000 of them. A trajectory may hold any finite value (1e308 rad of roll): its scales then span
 * ranges whose tick loops would run for ever (or from LONG_MIN); those ticks are left out. */
static int ticks_ok(double lo, double hi, double step) {
    return isfinite(lo) && isfinite(hi) && isfinite(step) && step > 0 && fabs(lo / step) < 1e15 &&
           fabs(hi / step) < 1e15 && (hi - lo) / step <= 1000.0;
}
static void gauge_static(cairo_t *cr, const rr_hud *hud, const hud_layout *L,
                         const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const double s = hud->s, lo = hud->rg.rcf_lo, hi = hud->rg.rcf_hi;
    const double band = st->dial_band * s, marg = marginal_rcf(hud, in);
    const hud_box g = L->gauge;
    double step, minor, head_y = g.y + (st->gauge_head_h - 8.0) * s;

    panel_bg(cr, hud, g);
    if (L->compact) {
        /* "RCF" (the number is drawn each frame at the right), the bar's zones */
        const hud_box b = L->bar;
        const double y = g.y + (st->pad * 0.6 + st->gauge_head_h - 4.0) * s;
        hud_text(cr, hud, TXT_HEAD, g.x + st->pad * s, y, -1, st->text, "RCF");
        hud_set_rgba(cr, st->dial_track);
        cairo_rectangle(cr, b.x - 1.0, b.y - 1.0, b.w + 2.0, b.h + 2.0);
        cairo_fill(cr);
        const double v[4] = {lo, fmin(0.0, hi), fmin(marg, hi), hi};
        const hud_rgba c[3] = {st->danger, st->marginal, st->safe};
        for (int k = 0; k < 3; k++) {
            double x0 = bar_x(hud, L, fmax(lo, v[k])), x1 = bar_x(hud, L, v[k + 1]);
            if (x1 > x0) {
                hud_set_rgba(cr, c[k]);
                cairo_rectangle(cr, x0, b.y, x1 - x0, b.h);
                cairo_fill(cr);
            }
        }
        return;
    }
    {
        /* "RCF  rollover critical factor        m^2/s^2", the middle part only where it fits */
        static const char SUB[] = "rollover critical factor";
        double x = g.x + st->pad * s + hud_text_width(cr, hud, TXT_HEAD, "RCF") + 7.0 * s;
        double room = g.x + g.w - st->pad * s - hud_text_width(cr, hud, TXT_NOTE, M2PS2) - x;
        hud_text(cr, hud, TXT_HEAD, g.x + st->pad * s, head_y, -1, st->text, "RCF");
        if (hud_text_width(cr, hud, TXT_NOTE, SUB) + 6.0 * s < room)
            hud_text(cr, hud, TXT_NOTE, x, head_y, -1, st->text_dim, SUB);
        hud_text(cr, hud, TXT_NOTE, g.x + g.w - st->pad * s, head_y, 1, st->text_dim, M2PS2);
    }

    /* track, then the three zones */
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    gauge_arc(cr, hud, L, lo, hi, band + 4.0 * s, st->dial_track);
    gauge_arc(cr, hud, L, lo, fmin(0.0, hi), band, st->danger);
    gauge_arc(cr, hud, L, fmax(lo, 0.0), fmin(marg, hi), band, st->marginal);
    gauge_arc(cr, hud, L, fmax(lo, marg), hi, band, st->safe);

    /* ticks inside the band: majors labelled */
    step = hud_nice_step(hi - lo, 5.0);
    minor = 0.5 * step;
    hud_set_rgba(cr, st->tick);
    const int tick_ok = ticks_ok(lo, hi, minor);
    for (long k = tick_ok ? (long)ceil(lo / minor - 1e-9) : 0; tick_ok && k * minor <= hi + 1e-9;
         k++) {
        double v = k * minor, a = gauge_angle(hud, v), c = cos(a), sn = sin(a);
        int major = (k % 2) == 0;
        double r1 = L->gauge_r - 0.5 * band - 2.0 * s, r2 = r1 - (major ? 8.0 : 4.0) * s;
        cairo_move_to(cr, L->gauge_cx + r1 * c, L->gauge_cy + r1 * sn);
        cairo_line_to(cr, L->gauge_cx + r2 * c, L->gauge_cy + r2 * sn);
        cairo_set_line_width(cr, (major ? 1.6 : 1.0) * s);
        cairo_stroke(cr);
        if (major) {
            char buf[32];
            double rl = r2 - 10.0 * s;
            snprintf(buf, sizeof buf, "%g", fabs(v) < 1e-9 ? 0.0 : v);
            hud_text(cr, hud, TXT_TICK, L->gauge_cx + rl * c,
                     mid_baseline(hud, TXT_TICK, L->gauge_cy + rl * sn), 0, st->text_dim, buf);
            hud_set_rgba(cr, st->tick);
        }
    }
}

static void gauge_needle(cairo_t *cr, const rr_hud *hud, const hud_layout *L, double v, double wf,
                         hud_rgba fill) {
    const double s = hud->s, a = gauge_angle(hud, v), c = cos(a), sn = sin(a);
    const double tip = L->gauge_r - 0.5 * hud->st->dial_band * s - 1.0 * s, tail = 12.0 * s;
    const double hw = 0.5 * hud->st->needle_w * s * wf;
    const double cx = L->gauge_cx, cy = L->gauge_cy;
    cairo_new_path(cr);
    cairo_move_to(cr, cx + tip * c, cy + tip * sn);
    cairo_line_to(cr, cx - tail * c - hw * sn, cy - tail * sn + hw * c);
    cairo_line_to(cr, cx - tail * c + hw * sn, cy - tail * sn - hw * c);
    cairo_close_path(cr);
    hud_set_rgba(cr, fill);
    cairo_fill_preserve(cr);
    hud_set_rgba(cr, hud->st->needle_edge);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
}

/* a run's swatch: a short thick line in its colour, its baseline-relative middle at y */
static void swatch(cairo_t *cr, const rr_hud *hud, double x, double y, double len, hud_rgba c) {
    const double s = hud->s;
    cairo_new_path(cr);
    cairo_move_to(cr, x, y - 4.0 * s);
    cairo_line_to(cr, x + len, y - 4.0 * s);
    cairo_set_line_width(cr, 3.0 * s);
    hud_set_rgba(cr, c);
    cairo_stroke(cr);
}

/* the ghost's state: its spin-out when it spun out, else its rung of the ladder */
static int ghost_state(const rr_hud_input *in) {
    if (in->ghost_state >= 0 && in->ghost_state < RR_RS_COUNT)
        return in->ghost_state;
    if (!isfinite(in->ghost_rcf))
        return -1;
    return (int)rr_roll_state_eval(
        in->ghost_rcf, isfinite(in->rcf_static) ? in->rcf_static : -INFINITY, NULL, NULL, 0, 0);
}

static int ghost_spun_now(const rr_hud_input *in) {
    return in->ghost_spun_out &&
           !(isfinite(in->ghost_t_spinout) && isfinite(in->t) && in->t < in->ghost_t_spinout);
}

/* the gauge's two ghost lines from y: "[swatch] label   RCF", then its state (or spin-out) */
static void ghost_rows(cairo_t *cr, const rr_hud *hud, const hud_layout *L, double y,
                       const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const double s = hud->s, x = L->zone.x;
    char buf[96], num[32];
    const int gs = ghost_state(in);
    swatch(cr, hud, x, y, 14.0 * s, hud->run[1]);
    hud_text_fit(cr, hud, TXT_NOTE, in->ghost_label ? in->ghost_label : "ghost",
                 L->zone.w - 70.0 * s, buf, sizeof buf);
    hud_text(cr, hud, TXT_NOTE, x + 19.0 * s, y, -1, st->text, buf);
    hud_text(cr, hud, TXT_CHART_VALUE, x + L->zone.w, y, 1, hud->run[1],
             fmt_rcf(num, sizeof num, in->ghost_rcf));
    y += st->line_h * s;
    if (ghost_spun_now(in)) {
        if (isfinite(in->ghost_t_spinout))
            snprintf(num, sizeof num, "SPUN OUT  %.2f s", in->ghost_t_spinout);
        else
            snprintf(num, sizeof num, "SPUN OUT");
        hud_text_fit(cr, hud, TXT_CHART_VALUE, num, L->zone.w - 19.0 * s, buf, sizeof buf);
        hud_text(cr, hud, TXT_CHART_VALUE, x + L->zone.w, y, 1, st->banner_spin, buf);
    } else {
        hud_text_fit(cr, hud, TXT_CHART_VALUE, rr_roll_state_word(gs), L->zone.w - 19.0 * s, buf,
                     sizeof buf);
        hud_text(cr, hud, TXT_CHART_VALUE, x + L->zone.w, y, 1, state_colour(st, gs), buf);
    }
    hud_text(cr, hud, TXT_NOTE, x + 19.0 * s, y, -1, st->text_dim, "state");
}

void hud_draw_gauge(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const double s = hud->s, band = st->dial_band * s;
    const int zone = rr_hud_rcf_zone(in->rcf, in->rcf_static);
    const hud_rgba zc = zone_colour(st, zone);
    /* the state now: the caller's, else what RCF alone says */
    const int state =
        in->state >= 0 && in->state < RR_RS_COUNT ? in->state
        : zone >= 0                               ? (int)rr_roll_state_eval(in->rcf,
                                              isfinite(in->rcf_static) ? in->rcf_static : -INFINITY,
                                                                            NULL, NULL, 0, 0)
                                                  : -1;
    const int worst = in->worst_state >= 0 && in->worst_state < RR_RS_COUNT ? in->worst_state : -1;
    const hud_rgba sc = state_colour(st, state);
    char num[32], buf[160];
    double y;

    if (state >= RR_RS_RCF_BELOW_ZERO) {
        hud_box e = {floor(L->gauge.x) + 1.0, floor(L->gauge.y) + 1.0, floor(L->gauge.w) - 1.0,
                     floor(L->gauge.h) - 1.0};
        hud_round_rect(cr, e, st->radius * s);
        hud_set_rgba(cr, sc);
        cairo_set_line_width(cr, 2.0);
        cairo_stroke(cr);
    }
    if (L->compact) {
        /* the number at the heading's right, needles and the minimum mark on the bar, the state
         * plate, the ghost's lines, the worst so far on one line */
        hud_text(cr, hud, TXT_GAUGE_VALUE, L->gauge.x + L->gauge.w - st->pad * s,
                 L->gauge.y + (st->pad * 0.6 + st->gauge_head_h - 3.0) * s, 1,
                 zone >= 0 ? zc : st->text_dim, fmt_rcf(num, sizeof num, in->rcf));
        if (isfinite(in->rcf_min)) {
            double x = bar_x(hud, L, in->rcf_min), yb = L->bar.y + L->bar.h + 1.0 * s;
            cairo_new_path(cr);
            cairo_move_to(cr, x, yb);
            cairo_line_to(cr, x - 3.0 * s, yb + 3.5 * s);
            cairo_line_to(cr, x + 3.0 * s, yb + 3.5 * s);
            cairo_close_path(cr);
            hud_set_rgba(cr, st->min_mark);
            cairo_fill(cr);
        }
        if (in->has_ghost && isfinite(in->ghost_rcf))
            bar_needle(cr, hud, L, in->ghost_rcf, 0.8, hud->run[1]);
        if (isfinite(in->rcf))
            bar_needle(cr, hud, L, in->rcf, 1.0, st->needle);
    } else {
        /* minimum-so-far mark: a triangle outside the band, pointing in */
        if (isfinite(in->rcf_min)) {
            double a = gauge_angle(hud, in->rcf_min), c = cos(a), sn = sin(a);
            double r0 = L->gauge_r + 0.5 * band + 2.5 * s, r1 = r0 + 8.0 * s, hw = 4.5 * s;
            cairo_new_path(cr);
            cairo_move_to(cr, L->gauge_cx + r0 * c, L->gauge_cy + r0 * sn);
            cairo_line_to(cr, L->gauge_cx + r1 * c - hw * sn, L->gauge_cy + r1 * sn + hw * c);
            cairo_line_to(cr, L->gauge_cx + r1 * c + hw * sn, L->gauge_cy + r1 * sn - hw * c);
            cairo_close_path(cr);
            hud_set_rgba(cr, st->min_mark);
            cairo_fill(cr);
        }
        if (in->has_ghost && isfinite(in->ghost_rcf))
            gauge_needle(cr, hud, L, in->ghost_rcf, 0.8, hud->run[1]);
        if (isfinite(in->rcf))
            gauge_needle(cr, hud, L, in->rcf, 1.0, st->needle);
        cairo_new_path(cr);
        cairo_arc(cr, L->gauge_cx, L->gauge_cy, 6.0 * s, 0.0, 2.0 * RR_PI);
        hud_set_rgba(cr, st->text_dark);
        cairo_fill_preserve(cr);
        hud_set_rgba(cr, st->needle);
        cairo_set_line_width(cr, 1.5 * s);
        cairo_stroke(cr);

        /* the number, in its RCF zone's colour */
        hud_text(cr, hud, TXT_GAUGE_VALUE, L->gauge_cx, L->gauge_cy + 0.5 * L->gauge_r + 25.0 * s,
                 0, zone >= 0 ? zc : st->text_dim, fmt_rcf(num, sizeof num, in->rcf));
    }

    /* state plate: the present state in its colour */
    hud_round_rect(cr, L->zone, 5.0 * s);
    hud_set_rgba(cr, (hud_rgba){sc.r, sc.g, sc.b, 0.92});
    cairo_fill(cr);
    hud_text_fit(cr, hud, TXT_STATE, rr_roll_state_word(state), L->zone.w - 8.0 * s, buf,
                 sizeof buf);
    hud_text(cr, hud, TXT_STATE, L->zone.x + 0.5 * L->zone.w,
             mid_baseline(hud, TXT_STATE, L->zone.y + 0.5 * L->zone.h), 0,
             state >= RR_RS_TIPPING ? st->text : st->text_dark, buf);

    /* minimum so far (the full layout), then the ghost's lines */
    if (L->compact) {
        y = L->zone.y + L->zone.h + 2.0 * s + st->line_h * s - 3.0 * s;
    } else {
        y = L->zone.y + L->zone.h + 4.0 * s + st->line_h * s - 5.0 * s;
        hud_text(cr, hud, TXT_NOTE, L->zone.x, y, -1, st->text_dim, "minimum so far");
        hud_text(cr, hud, TXT_CHART_VALUE, L->zone.x + L->zone.w, y, 1, st->text,
                 fmt_rcf(num, sizeof num, in->rcf_min));
        y += st->line_h * s;
    }
    if (in->has_ghost)
        ghost_rows(cr, hud, L, y, in);

    /* worst so far, apart from the present state: a recovered vehicle reads as recovered. Only
     * a vehicle that rolled over gets the plate that says so. */
    const hud_box row = L->rollover_row;
    if (worst == RR_RS_ROLLED_OVER) {
        hud_round_rect(cr, row, 5.0 * s);
        hud_set_rgba(cr, state_colour(st, worst));
        cairo_fill(cr);
        /* the words big, the time of the tip-over beside them where it fits */
        const char *word = rr_roll_state_word(worst);
        char fit[160];
        double ww = hud_text_width(cr, hud, TXT_ROLLOVER, word);
        if (isfinite(in->t_worst))
            snprintf(num, sizeof num, "%.2f s", in->t_worst);
        else
            num[0] = '\0';
        double nw = num[0] ? hud_text_width(cr, hud, TXT_HEAD, num) + 10.0 * s : 0.0;
        if (ww + nw > row.w - 8.0 * s)
            nw = 0.0, num[0] = '\0';
        hud_text_fit(cr, hud, TXT_ROLLOVER, word, row.w - 8.0 * s - nw, fit, sizeof fit);
        ww = hud_text_width(cr, hud, TXT_ROLLOVER, fit);
        const double x0 = row.x + 0.5 * (row.w - ww - nw);
        hud_text(cr, hud, TXT_ROLLOVER, x0, mid_baseline(hud, TXT_ROLLOVER, row.y + 0.5 * row.h),
                 -1, st->text, fit);
        if (num[0])
            hud_text(cr, hud, TXT_HEAD, x0 + ww + 10.0 * s,
                     mid_baseline(hud, TXT_HEAD, row.y + 0.5 * row.h), -1, st->text, num);
    } else if (worst >= 0 && L->compact) {
        /* "worst  RCF < 0  2.17 s" */
        const double yb = mid_baseline(hud, TXT_NOTE, row.y + 0.5 * row.h);
        hud_text(cr, hud, TXT_NOTE, row.x, yb, -1, st->text_dim, "worst");
        if (isfinite(in->t_worst) && worst > RR_RS_SAFE)
            snprintf(buf, sizeof buf, "%s %.2f s", rr_roll_state_word(worst), in->t_worst);
        else
            snprintf(buf, sizeof buf, "%s", rr_roll_state_word(worst));
        char fit[160];
        const double room = row.w - hud_text_width(cr, hud, TXT_NOTE, "worst") - 4.0 * s;
        if (hud_text_width(cr, hud, TXT_NOTE, buf) > room)
            snprintf(buf, sizeof buf, "%s", rr_roll_state_word(worst));
        hud_text_fit(cr, hud, TXT_NOTE, buf, room, fit, sizeof fit);
        hud_text(cr, hud, TXT_NOTE, row.x + row.w, yb, 1, state_colour(st, worst), fit);
    } else if (worst >= 0) {
        /* "worst so far  RCF < 0  2.17 s", then the state's words, dim */
        const double y1 = row.y + 0.42 * row.h, y2 = row.y + 0.92 * row.h;
        hud_text(cr, hud, TXT_NOTE, row.x, y1, -1, st->text_dim, "worst so far");
        if (isfinite(in->t_worst) && worst > RR_RS_SAFE)
            snprintf(buf, sizeof buf, "%s  %.2f s", rr_roll_state_word(worst), in->t_worst);
        else
            snprintf(buf, sizeof buf, "%s", rr_roll_state_word(worst));
        char fit[160];
        {
            /* beside the heading: the time goes first where both do not fit */
            double room = row.w - hud_text_width(cr, hud, TXT_NOTE, "worst so far") - 8.0 * s;
            if (hud_text_width(cr, hud, TXT_CHART_VALUE, buf) > room)
                snprintf(buf, sizeof buf, "%s", rr_roll_state_word(worst));
            hud_text_fit(cr, hud, TXT_CHART_VALUE, buf, room, fit, sizeof fit);
        }
        hud_text(cr, hud, TXT_CHART_VALUE, row.x + row.w, y1, 1, state_colour(st, worst), fit);
        hud_text_fit(cr, hud, TXT_NOTE, rr_roll_state_words(worst), row.w, fit, sizeof fit);
        hud_text(cr, hud, TXT_NOTE, row.x + 0.5 * row.w, y2, 0, st->text_dim, fit);
    } else {
        hud_text(cr, hud, TXT_NOTE, row.x + 0.5 * row.w,
                 mid_baseline(hud, TXT_NOTE, row.y + 0.5 * row.h), 0, st->text_dim,
                 "worst so far: n/a");
    }
}

/* ---------------------------------------------------------------- values panel */

void hud_draw_panel(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const double s = hud->s, x = L->panel.x + st->pad * s;
    const double inner_w = L->panel.w - 2.0 * st->pad * s;
    const int ghost = in->has_ghost != 0;
    /* value columns: the run's, then the ghost's (each right-aligned, its unit after it) */
    const double vx = L->panel.x + (st->panel_w - st->value_col) * s;
    const double gx = vx + st->ghost_col * s;
    const int deg = in->angles_deg != 0;
    const double au = rr_angle_scale(deg);
    const struct {
        const char *label;
        double v, g;
        int prec, sign;
        const char *unit;
    } all[7] = {
        {"time", in->t, NAN, 2, 0, "s"},
        {in->speed_assumed ? "assumed speed" : "speed", in->speed_mps * 3.6,
         in->ghost_speed_mps * 3.6, 1, 0, "km/h"},
        {"hand wheel", in->swa_rad * au, in->ghost_swa_rad * au, deg ? 1 : 3, 1,
         deg ? DEG_SIGN : "rad"},
        {"lateral acc.", in->ay_mps2 / RR_G, in->ghost_ay_mps2 / RR_G, 2, 1, "g"},
        {"roll", in->phi_rad * au, in->ghost_phi_rad * au, deg ? 2 : 4, 1, deg ? DEG_SIGN : "rad"},
        {"yaw rate", in->r_radps * au, in->ghost_r_radps * au, deg ? 1 : 3, 1,
         deg ? DEG_SIGN "/s" : "rad/s"},
        {"body slip", in->beta_rad * au, in->ghost_beta_rad * au, deg ? 2 : 4, 1,
         deg ? DEG_SIGN : "rad"},
    };
    /* the compact layout's rows: time, roll, lateral acceleration */
    static const int full_rows[7] = {0, 1, 2, 3, 4, 5, 6}, compact_rows[3] = {0, 4, 3};
    const int *order = L->compact ? compact_rows : full_rows;
    char buf[256];
    double y = L->panel.y + st->pad * 0.8 * s;

    panel_bg(cr, hud, L->panel);
    hud_text_fit(cr, hud, TXT_TITLE, in->scene_name ? in->scene_name : "rollreplay", inner_w, buf,
                 sizeof buf);
    hud_text(cr, hud, TXT_TITLE, x, y + (st->title_h - (L->compact ? 4.0 : 6.0)) * s, -1, st->text,
             buf);
    if (L->compact && in->model_name && in->model_name[0]) {
        /* the model after the scene name, where it fits */
        double tw = hud_text_width(cr, hud, TXT_TITLE, buf) + 5.0 * s;
        if (tw + hud_text_width(cr, hud, TXT_SUBTITLE, in->model_name) <= inner_w)
            hud_text(cr, hud, TXT_SUBTITLE, x + tw, y + (st->title_h - 4.0) * s, -1, st->text_dim,
                     in->model_name);
    }
    y += st->title_h * s;
    if (!L->compact && in->model_name && in->model_name[0]) {
        char m[200];
        snprintf(m, sizeof m, "model %s", in->model_name);
        hud_text_fit(cr, hud, TXT_SUBTITLE, m, inner_w, buf, sizeof buf);
        hud_text(cr, hud, TXT_SUBTITLE, x, y + (st->subtitle_h - 5.0) * s, -1, st->text_dim, buf);
    }
    y += st->subtitle_h * s + 0.5 * st->sep_h * s;
    cairo_new_path(cr);
    cairo_move_to(cr, x, floor(y) + 0.5);
    cairo_line_to(cr, x + inner_w, floor(y) + 0.5);
    hud_set_rgba(cr, st->separator);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    y += 0.5 * st->sep_h * s;

    if (ghost) {
        /* the legend heads the two columns: each run's label over its values, with its swatch */
        const double base = y + (st->row_h - (L->compact ? 4.0 : 7.0)) * s;
        const double sw = 12.0 * s, col = st->ghost_col * s - 4.0 * s;
        const char *lab[2] = {in->main_label ? in->main_label : "this run",
                              in->ghost_label ? in->ghost_label : "ghost"};
        const double right[2] = {vx, gx};
        for (int k = 0; k < 2; k++) {
            hud_text_fit(cr, hud, TXT_NOTE, lab[k], col - sw - 4.0 * s, buf, sizeof buf);
            double tw = hud_text_width(cr, hud, TXT_NOTE, buf);
            /* right-aligned over the column; the first may reach into the label column */
            swatch(cr, hud, right[k] - tw - sw - 4.0 * s, base, sw, hud->run[k]);
            hud_text(cr, hud, TXT_NOTE, right[k], base, 1, st->text, buf);
        }
        y += st->row_h * s;
    }
    for (int r = 0; r < L->n_rows; r++) {
        const int i = order[r];
        double base = y + (st->row_h - (L->compact ? 4.0 : 7.0)) * s;
        int ok = isfinite(all[i].v);
        hud_text(cr, hud, TXT_LABEL, x, base, -1, st->text_dim, all[i].label);
        hud_text(cr, hud, TXT_VALUE, vx, base, 1, ok ? st->text : st->text_dim,
                 fmt_num(buf, sizeof buf, all[i].v, all[i].prec, all[i].sign));
        if (ok)
            hud_text(cr, hud, TXT_UNIT, vx + st->unit_gap * s, base, -1, st->text_dim, all[i].unit);
        if (ghost && i != 0) {
            int gok = isfinite(all[i].g);
            hud_text(cr, hud, TXT_VALUE, gx, base, 1, gok ? hud->run[1] : st->text_dim,
                     fmt_num(buf, sizeof buf, all[i].g, all[i].prec, all[i].sign));
            if (gok)
                hud_text(cr, hud, TXT_UNIT, gx + st->unit_gap * s, base, -1, st->text_dim,
                         all[i].unit);
        }
        y += st->row_h * s;
    }

    /* notes: missing channels, a two-wheel lift that is over */
    if (in->unavailable && in->unavailable[0]) {
        hud_text_fit(cr, hud, TXT_NOTE, in->unavailable, inner_w, buf, sizeof buf);
        hud_text(cr, hud, TXT_NOTE, x, y + (st->note_h - 4.0) * s, -1, st->marginal, buf);
        y += st->note_h * s;
    }
    if (L->n_notes > ((in->unavailable && in->unavailable[0]) ? 1 : 0)) {
        snprintf(buf, sizeof buf, "two-wheel lift at t = %.2f s", in->two_wheel_lift_t);
        hud_text_fit(cr, hud, TXT_NOTE, buf, inner_w, buf + 128, 128);
        hud_text(cr, hud, TXT_NOTE, x, y + (st->note_h - 4.0) * s, -1, st->lift, buf + 128);
    }
}

/* ---------------------------------------------------------------- strip chart */

static double chart_x(const rr_hud *hud, const hud_layout *L, double t) {
    double f = (t - hud->rg.t0) / (hud->rg.t1 - hud->rg.t0);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    return L->plot_rcf.x + f * L->plot_rcf.w;
}

static double plot_y(hud_box p, double v, double lo, double hi) {
    double f = (v - lo) / (hi - lo);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    return p.y + (1.0 - f) * p.h;
}

static void hline(cairo_t *cr, hud_box p, double y, double width, hud_rgba c) {
    double yy = floor(y) + 0.5;
    cairo_new_path(cr);
    cairo_move_to(cr, p.x, yy);
    cairo_line_to(cr, p.x + p.w, yy);
    cairo_set_line_width(cr, width);
    hud_set_rgba(cr, c);
    cairo_stroke(cr);
}

/* a history curve, broken at non-finite samples */
static void curve(cairo_t *cr, const rr_hud *hud, const hud_layout *L, int n, const double *ht,
                  hud_box p, const double *v, double scale, double lo, double hi, hud_rgba c,
                  int dashed) {
    int pen = 0;
    if (!v || !ht || n < 2)
        return;
    cairo_save(cr);
    cairo_rectangle(cr, p.x, p.y - 1.0, p.w, p.h + 2.0);
    cairo_clip(cr);
    cairo_new_path(cr);
    for (int i = 0; i < n; i++) {
        double t = ht[i], y = v[i] * scale;
        if (!isfinite(t) || !isfinite(y)) {
            pen = 0;
            continue;
        }
        if (pen)
            cairo_line_to(cr, chart_x(hud, L, t), plot_y(p, y, lo, hi));
        else
            cairo_move_to(cr, chart_x(hud, L, t), plot_y(p, y, lo, hi));
        pen = 1;
    }
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(cr, hud->st->curve_w * hud->s);
    if (dashed) {
        const double d[2] = {6.0 * hud->s, 3.0 * hud->s};
        cairo_set_dash(cr, d, 2, 0.0);
    }
    hud_set_rgba(cr, c);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
    cairo_restore(cr);
}

/* horizontal grid with labels in the gutter */
static void y_grid(cairo_t *cr, const rr_hud *hud, hud_box p, double lo, double hi, double step,
                   double zero_w) {
    const hud_style *st = hud->st;
    const int ok = ticks_ok(lo, hi, step);
    for (long k = ok ? (long)ceil(lo / step - 1e-9) : 0; ok && k * step <= hi + 1e-9; k++) {
        double v = k * step, y = plot_y(p, v, lo, hi);
        char buf[32];
        if (k == 0)
            hline(cr, p, y, zero_w, st->zero_line);
        else
            hline(cr, p, y, 1.0, st->grid);
        if (!hud->compact) {
            snprintf(buf, sizeof buf, "%g", k == 0 ? 0.0 : v);
            hud_text(cr, hud, TXT_TICK, p.x - 6.0 * hud->s, mid_baseline(hud, TXT_TICK, y), 1,
                     st->text_dim, buf);
        }
    }
}

static void chart_static(cairo_t *cr, const rr_hud *hud, const hud_layout *L,
                         const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const hud_ranges *rg = &hud->rg;
    const double s = hud->s, gx = L->chart.x + st->pad * s;
    const hud_box pr = L->plot_rcf, pp = L->plot_phi;
    const double marg = marginal_rcf(hud, in);
    double tstep;

    panel_bg(cr, hud, L->chart);
    hud_set_rgba(cr, st->plot_bg);
    cairo_rectangle(cr, pr.x, pr.y, pr.w, pr.h);
    cairo_rectangle(cr, pp.x, pp.y, pp.w, pp.h);
    cairo_fill(cr);

    /* RCF zones as bands, then the grids */
    {
        double y0 = plot_y(pr, 0.0, rg->rcf_lo, rg->rcf_hi);
        double ym = plot_y(pr, marg, rg->rcf_lo, rg->rcf_hi);
        hud_set_rgba(cr, st->band_danger);
        cairo_rectangle(cr, pr.x, y0, pr.w, pr.y + pr.h - y0);
        cairo_fill(cr);
        hud_set_rgba(cr, st->band_marginal);
        cairo_rectangle(cr, pr.x, ym, pr.w, y0 - ym);
        cairo_fill(cr);
    }
    y_grid(cr, hud, pr, rg->rcf_lo, rg->rcf_hi, hud_nice_step(rg->rcf_hi - rg->rcf_lo, 3.0),
           1.2 * s);
    y_grid(cr, hud, pp, -rg->phi_lim, rg->phi_lim, rg->phi_lim, 1.0 * s);

    /* time grid across both plots, labels under the roll plot */
    tstep = hud_nice_step(rg->t1 - rg->t0, 10.0);
    const int tok = ticks_ok(rg->t0, rg->t1, tstep);
    for (long k = tok ? (long)ceil(rg->t0 / tstep - 1e-9) : 0; tok && k * tstep <= rg->t1 + 1e-9;
         k++) {
        double t = k * tstep, x = floor(chart_x(hud, L, t)) + 0.5;
        char buf[32];
        cairo_new_path(cr);
        cairo_move_to(cr, x, pr.y);
        cairo_line_to(cr, x, pr.y + pr.h);
        cairo_move_to(cr, x, pp.y);
        cairo_line_to(cr, x, pp.y + pp.h);
        hud_set_rgba(cr, st->grid);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "%g", k == 0 ? 0.0 : t);
        if (L->axis)
            hud_text(cr, hud, TXT_TICK, x, pp.y + pp.h + (L->compact ? 11.0 : 14.0) * s, 0,
                     st->text_dim, buf);
    }
    if (L->compact) {
        /* headings on the rows' middle lines, the roll row's span beside its name; the current
         * values are drawn each frame at the gutter's right */
        char span[48];
        hud_text(cr, hud, TXT_HEAD, gx, mid_baseline(hud, TXT_HEAD, pr.y + 0.5 * pr.h), -1,
                 st->text, "RCF");
        snprintf(span, sizeof span, "\xc2\xb1%g%s", rg->phi_lim,
                 in->angles_deg != 0 ? DEG_SIGN : "");
        hud_text(cr, hud, TXT_HEAD, gx, mid_baseline(hud, TXT_HEAD, pp.y + 0.5 * pp.h), -1,
                 st->phi_curve, "roll");
        hud_text(cr, hud, TXT_TICK, pp.x + 3.0 * s, pp.y + st->text_style[TXT_TICK].size * s, -1,
                 st->text_dim, span);
    } else {
        hud_text(cr, hud, TXT_NOTE, gx, pp.y + pp.h + 14.0 * s, -1, st->text_dim, "time, s");
        /* gutter headings; the current values are drawn each frame below them */
        hud_text(cr, hud, TXT_HEAD, gx, pr.y + 13.0 * s, -1, st->text, "RCF");
        hud_text(cr, hud, TXT_NOTE, gx + hud_text_width(cr, hud, TXT_HEAD, "RCF") + 5.0 * s,
                 pr.y + 13.0 * s, -1, st->text_dim, M2PS2);
        hud_text(cr, hud, TXT_HEAD, gx, pp.y + 13.0 * s, -1, st->phi_curve, "roll");
        hud_text(cr, hud, TXT_NOTE, gx + hud_text_width(cr, hud, TXT_HEAD, "roll") + 5.0 * s,
                 pp.y + 13.0 * s, -1, st->text_dim, rr_angle_unit(in->angles_deg != 0));
    }

    /* the ghost's traces (dashed, in its colour) under the run's */
    if (in->has_ghost) {
        curve(cr, hud, L, in->ghost_n_hist, in->ghost_hist_t, pp, in->ghost_hist_phi, rg->phi_unit,
              -rg->phi_lim, rg->phi_lim, hud->run[1], 1);
        curve(cr, hud, L, in->ghost_n_hist, in->ghost_hist_t, pr, in->ghost_hist_rcf, 1.0,
              rg->rcf_lo, rg->rcf_hi, hud->run[1], 1);
    }
    curve(cr, hud, L, in->n_hist, in->hist_t, pp, in->hist_phi, rg->phi_unit, -rg->phi_lim,
          rg->phi_lim, st->phi_curve, 0);
    curve(cr, hud, L, in->n_hist, in->hist_t, pr, in->hist_rcf, 1.0, rg->rcf_lo, rg->rcf_hi,
          st->rcf_curve, 0);
}

void hud_draw_static(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in) {
    gauge_static(cr, hud, L, in);
    chart_static(cr, hud, L, in);
}

static void dot(cairo_t *cr, double x, double y, double r, hud_rgba fill, hud_rgba edge) {
    cairo_new_path(cr);
    cairo_arc(cr, x, y, r, 0.0, 2.0 * RR_PI);
    hud_set_rgba(cr, fill);
    cairo_fill_preserve(cr);
    hud_set_rgba(cr, edge);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
}

void hud_draw_chart(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in) {
    const hud_style *st = hud->st;
    const hud_ranges *rg = &hud->rg;
    const double s = hud->s, gx = L->chart.x + st->pad * s;
    const hud_box pr = L->plot_rcf, pp = L->plot_phi;
    const double right = pr.x + pr.w, top = pr.y, bottom = pp.y + pp.h;
    const int zone = rr_hud_rcf_zone(in->rcf, in->rcf_static);
    char buf[32];

    /* not physical after the spin-out */
    if (in->spun_out && isfinite(in->t_spinout)) {
        double x = chart_x(hud, L, in->t_spinout);
        hud_set_rgba(cr, st->spin_shade);
        cairo_rectangle(cr, x, pr.y, right - x, pr.h);
        cairo_rectangle(cr, x, pp.y, right - x, pp.h);
        cairo_fill(cr);
    }
    /* not the 9-DOF model after the tip-over: the roll-plane continuation */
    if (in->continuation && isfinite(in->t_continuation)) {
        double x = chart_x(hud, L, in->t_continuation);
        hud_set_rgba(cr, st->tip_shade);
        cairo_rectangle(cr, x, pr.y, right - x, pr.h);
        cairo_rectangle(cr, x, pp.y, right - x, pp.h);
        cairo_fill(cr);
    }
    /* the future, dimmed */
    if (isfinite(in->t)) {
        double x = chart_x(hud, L, in->t);
        hud_set_rgba(cr, st->future_veil);
        cairo_rectangle(cr, x, pr.y, right - x, pr.h);
        cairo_rectangle(cr, x, pp.y, right - x, pp.h);
        cairo_fill(cr);
    }
    if (in->spun_out && isfinite(in->t_spinout) &&
        right - chart_x(hud, L, in->t_spinout) > 80.0 * s)
        hud_text(cr, hud, TXT_TICK, chart_x(hud, L, in->t_spinout) + 4.0 * s, pr.y + 11.0 * s, -1,
                 st->text, "not physical");
    /* the ghost's spin-out: a dashed line in its colour from its time on */
    if (in->has_ghost && in->ghost_spun_out && isfinite(in->ghost_t_spinout) &&
        in->ghost_t_spinout >= rg->t0 && in->ghost_t_spinout <= rg->t1) {
        static const double dash[] = {2.0, 2.0};
        double x = floor(chart_x(hud, L, in->ghost_t_spinout)) + 0.5;
        cairo_new_path(cr);
        cairo_move_to(cr, x, top);
        cairo_line_to(cr, x, bottom);
        cairo_set_dash(cr, dash, 2, 0.0);
        cairo_set_line_width(cr, 1.0);
        hud_set_rgba(cr, hud->run[1]);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0.0);
        if (right - x > 80.0 * s)
            hud_text(cr, hud, TXT_TICK, x + 3.0 * s, pp.y + pp.h - 3.0 * s, -1, hud->run[1],
                     "ghost spun out");
    }
    /* start of the two-wheel lift */
    if (isfinite(in->two_wheel_lift_t) && in->two_wheel_lift_t >= rg->t0 &&
        in->two_wheel_lift_t <= rg->t1) {
        static const double dash[] = {3.0, 3.0};
        double x = floor(chart_x(hud, L, in->two_wheel_lift_t)) + 0.5;
        cairo_new_path(cr);
        cairo_move_to(cr, x, top);
        cairo_line_to(cr, x, bottom);
        cairo_set_dash(cr, dash, 2, 0.0);
        cairo_set_line_width(cr, 1.0);
        hud_set_rgba(cr, st->lift);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0.0);
        hud_text(cr, hud, TXT_TICK, x - 3.0 * s, pr.y + 11.0 * s, 1, st->lift, "2-wheel lift");
    }
    /* cursor and the current points */
    if (isfinite(in->t)) {
        /* whole-pixel width, centred on the cursor's column, inside the plot */
        double lw = fmax(1.0, floor(st->cursor_w * s + 0.5));
        double col = fmin(floor(chart_x(hud, L, in->t)), ceil(right) - 1.0);
        double x = ((long)lw % 2) ? col + 0.5 : col;
        cairo_new_path(cr);
        cairo_move_to(cr, x, top - 3.0 * s);
        cairo_line_to(cr, x, bottom + 3.0 * s);
        cairo_set_line_width(cr, lw);
        hud_set_rgba(cr, st->cursor);
        cairo_stroke(cr);
        if (in->has_ghost && isfinite(in->ghost_rcf))
            dot(cr, x, plot_y(pr, in->ghost_rcf, rg->rcf_lo, rg->rcf_hi), 3.0 * s, hud->run[1],
                st->text_dark);
        if (in->has_ghost && isfinite(in->ghost_phi_rad))
            dot(cr, x, plot_y(pp, in->ghost_phi_rad * rg->phi_unit, -rg->phi_lim, rg->phi_lim),
                3.0 * s, hud->run[1], st->text_dark);
        if (isfinite(in->rcf))
            dot(cr, x, plot_y(pr, in->rcf, rg->rcf_lo, rg->rcf_hi), 3.5 * s, zone_colour(st, zone),
                st->text_dark);
        if (isfinite(in->phi_rad))
            dot(cr, x, plot_y(pp, in->phi_rad * rg->phi_unit, -rg->phi_lim, rg->phi_lim), 3.5 * s,
                st->phi_curve, st->text_dark);
    }
    /* current values in the gutter (the ghost's are in the panel and the gauge) */
    if (L->compact) {
        const double xr = pr.x - 4.0 * s;
        hud_text(cr, hud, TXT_CHART_VALUE, xr,
                 mid_baseline(hud, TXT_CHART_VALUE, pr.y + 0.5 * pr.h), 1, zone_colour(st, zone),
                 fmt_rcf(buf, sizeof buf, in->rcf));
        hud_text(cr, hud, TXT_CHART_VALUE, xr,
                 mid_baseline(hud, TXT_CHART_VALUE, pp.y + 0.5 * pp.h), 1, st->phi_curve,
                 fmt_num(buf, sizeof buf, in->phi_rad * rg->phi_unit, in->angles_deg ? 1 : 3, 1));
        return;
    }
    hud_text(cr, hud, TXT_CHART_VALUE, gx, pr.y + 31.0 * s, -1, zone_colour(st, zone),
             fmt_rcf(buf, sizeof buf, in->rcf));
    hud_text(cr, hud, TXT_CHART_VALUE, gx, pp.y + 31.0 * s, -1, st->phi_curve,
             fmt_num(buf, sizeof buf, in->phi_rad * rg->phi_unit, in->angles_deg ? 1 : 3, 1));
}

/* ---------------------------------------------------------------- labels, banners, inset */

int hud_lift_label(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in,
                   int i, hud_box *box, hud_box *plate_out) {
    static const char *const WHEEL[4] = {"LF", "RF", "LR", "RR"};
    const hud_style *st = hud->st;
    const double s = hud->s, px = in->wheel_px[i][0], py = in->wheel_px[i][1];
    const double rr = st->lift_ring_r * s;
    cairo_t *m = cr ? cr : hud->cr;
    char text[48];
    hud_box plate;
    double tw, x0, y0, x1, y1;

    if (!in->lifted[i] || !in->wheel_visible[i] || !isfinite(px) || !isfinite(py))
        return 0;
    if (isfinite(in->gap_m[i]) && fabs(in->gap_m[i]) < 0.5e-3)
        snprintf(text, sizeof text, "%s lift-off", WHEEL[i]); /* never "+0 mm" */
    else if (isfinite(in->gap_m[i]))
        snprintf(text, sizeof text, "%s %+.0f mm", WHEEL[i], in->gap_m[i] * 1000.0);
    else
        snprintf(text, sizeof text, "%s lifted", WHEEL[i]);
    tw = hud_text_width(m, hud, TXT_LIFT, text);
    plate.w = ceil(tw + (L->compact ? 8.0 : 16.0) * s);
    plate.h = ceil((L->compact ? 15.0 : 22.0) * s);
    {
        /* above the wheel on the side away from the frame's centre; else the first of
         * above-inner, below-outer, below-inner that clears every widget and the inset */
        hud_box keep[5] = {L->panel, L->gauge, L->chart, {0, 0, 0, 0}, {0, 0, 0, 0}};
        int nk = 3;
        if (in->inset_w > 0 && in->inset_h > 0)
            keep[nk++] = (hud_box){in->inset_x - 4.0, in->inset_y - 4.0, in->inset_w + 8.0,
                                   in->inset_h + 8.0};
        const int outer = px < 0.5 * hud->w ? -1 : 1;
        hud_box first = {0, 0, 0, 0};
        for (int c = 0; c < 4; c++) {
            const int side = (c & 1) ? -outer : outer, below = c >= 2;
            hud_box b = plate;
            b.x = side < 0 ? px - st->lift_dx * s - b.w : px + st->lift_dx * s;
            b.y = below ? py + st->lift_dy * s : py - st->lift_dy * s - b.h;
            b.x = floor(fmax(2.0, fmin(b.x, hud->w - 2.0 - b.w)));
            b.y = floor(fmax(2.0, fmin(b.y, hud->h - 2.0 - b.h)));
            if (c == 0)
                first = b;
            int clear = 1;
            for (int k = 0; k < nk && clear; k++)
                clear = !(b.x < keep[k].x + keep[k].w && keep[k].x < b.x + b.w &&
                          b.y < keep[k].y + keep[k].h && keep[k].y < b.y + b.h);
            if (clear) {
                first = b;
                break;
            }
        }
        plate = first;
    }
    x0 = fmin(plate.x, px - rr - 3.0 * s);
    y0 = fmin(plate.y, py - rr - 3.0 * s);
    x1 = fmax(plate.x + plate.w, px + rr + 3.0 * s);
    y1 = fmax(plate.y + plate.h, py + rr + 3.0 * s);
    *box = (hud_box){x0, y0, x1 - x0, y1 - y0};
    if (plate_out)
        *plate_out = plate;
    if (!cr)
        return 1;

    /* ring with a dark halo, leader, plate */
    cairo_new_path(cr);
    cairo_arc(cr, px, py, rr, 0.0, 2.0 * RR_PI);
    cairo_set_line_width(cr, st->lift_ring_w * s + 2.0);
    hud_set_rgba(cr, st->inset_shadow);
    cairo_stroke_preserve(cr);
    cairo_set_line_width(cr, st->lift_ring_w * s);
    hud_set_rgba(cr, st->lift);
    cairo_stroke(cr);
    {
        double tx = plate.x + (plate.x > px ? 0.0 : plate.w);
        double ty = plate.y > py ? plate.y : plate.y + plate.h;
        double dx = tx - px, dy = ty - py, dl = sqrt(dx * dx + dy * dy);
        if (dl > rr + 1.0) {
            cairo_move_to(cr, px + dx / dl * rr, py + dy / dl * rr);
            cairo_line_to(cr, tx, ty);
            cairo_set_line_width(cr, 1.5 * s);
            cairo_stroke(cr);
        }
    }
    hud_round_rect(cr, plate, 4.0 * s);
    hud_set_rgba(cr, st->lift);
    cairo_fill(cr);
    hud_text(cr, hud, TXT_LIFT, plate.x + 0.5 * plate.w,
             mid_baseline(hud, TXT_LIFT, plate.y + 0.5 * plate.h), 0, st->lift_text, text);
    return 1;
}

int hud_banner(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in, int k,
               hud_box *box) {
    const hud_style *st = hud->st;
    const double s = hud->s;
    cairo_t *m = cr ? cr : hud->cr;
    char text[128];
    hud_rgba bg, fg;
    hud_box b;
    (void)L;

    /* the compact layout leaves the two-wheel lift to its state plate and chart mark */
    if (L->compact && k == 0)
        return 0;
    if (k == 3) {
        /* the ghost's spin-out, from its time on */
        if (!in->has_ghost || !ghost_spun_now(in))
            return 0;
        if (isfinite(in->ghost_t_spinout))
            snprintf(text, sizeof text, "GHOST SPUN OUT " EM_DASH " not physical after t = %.2f s",
                     in->ghost_t_spinout);
        else
            snprintf(text, sizeof text, "GHOST SPUN OUT " EM_DASH " not physical");
        bg = hud->run[1];
        bg.a = 0.94;
        fg = st->banner_text;
    } else if (k == 0) {
        if (!in->two_wheel_lift)
            return 0;
        if (isfinite(in->two_wheel_lift_t))
            snprintf(text, sizeof text, "TWO-WHEEL LIFT   t = %.2f s", in->two_wheel_lift_t);
        else
            snprintf(text, sizeof text, "TWO-WHEEL LIFT");
        bg = st->banner_lift;
        fg = st->banner_text;
    } else if (k == 2) {
        /* from the start of the continuation on */
        if (!in->continuation)
            return 0;
        if (isfinite(in->t_continuation))
            snprintf(text, sizeof text,
                     "roll-plane continuation " EM_DASH " not the 9-DOF model (t > %.2f s)",
                     in->t_continuation);
        else
            snprintf(text, sizeof text, "roll-plane continuation " EM_DASH " not the 9-DOF model");
        bg = st->banner_spin;
        bg.r = 0.20, bg.g = 0.22, bg.b = 0.26;
        fg = st->text;
    } else {
        /* from the spin-out on (the chart shades the whole span after it at any t) */
        if (!in->spun_out || (isfinite(in->t_spinout) && isfinite(in->t) && in->t < in->t_spinout))
            return 0;
        if (isfinite(in->t_spinout))
            snprintf(text, sizeof text, "SPUN OUT " EM_DASH " not physical after t = %.2f s",
                     in->t_spinout);
        else
            snprintf(text, sizeof text, "SPUN OUT " EM_DASH " not physical");
        bg = st->banner_spin;
        fg = st->text;
    }
    {
        /* cut to the frame's width with an ellipsis where it must be */
        char fit[128];
        hud_text_fit(m, hud, TXT_BANNER, text,
                     hud->w - 2.0 * st->margin * s - 2.0 * 1.6 * st->pad * s, fit, sizeof fit);
        memcpy(text, fit, sizeof text);
    }
    b.w = ceil(hud_text_width(m, hud, TXT_BANNER, text) + 2.0 * 1.6 * st->pad * s);
    b.h = ceil(st->banner_h * s);
    b.x = floor(0.5 * (hud->w - b.w));
    /* top centre, stacked below the banners before it that show; the compact layout has no room
     * between its panel and gauge: there they stack down over the strip chart's top */
    int before = 0;
    for (int j = 0; j < k; j++) {
        hud_box o;
        before += hud_banner(NULL, hud, L, in, j, &o);
    }
    if (L->compact)
        b.y = floor(L->chart.y + 2.0 * s) + before * (b.h + floor(st->banner_gap * s));
    else
        b.y = floor(st->margin * s) + before * (b.h + floor(st->banner_gap * s));
    *box = b;
    if (!cr)
        return 1;
    hud_round_rect(cr, b, st->radius * s);
    hud_set_rgba(cr, bg);
    cairo_fill(cr);
    hud_text(cr, hud, TXT_BANNER, b.x + 0.5 * b.w, mid_baseline(hud, TXT_BANNER, b.y + 0.5 * b.h),
             0, fg, text);
    return 1;
}

int hud_inset(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in,
              hud_box *box) {
    const hud_style *st = hud->st;
    const double s = hud->s, bw = fmax(1.0, floor(st->inset_border * s + 0.5));
    const double x = in->inset_x, y = in->inset_y, w = in->inset_w, h = in->inset_h;
    (void)L;

    if (in->inset_w <= 0 || in->inset_h <= 0)
        return 0;
    *box = (hud_box){x - bw - 3.0, y - bw - 3.0, w + 2.0 * bw + 6.0, h + 2.0 * bw + 6.0};
    if (!cr)
        return 1;
    /* a dark shadow line, then the light edge, both outside the inset's pixels */
    cairo_new_path(cr);
    cairo_rectangle(cr, x - bw - 1.0, y - bw - 1.0, w + 2.0 * bw + 2.0, h + 2.0 * bw + 2.0);
    cairo_set_line_width(cr, 2.0);
    hud_set_rgba(cr, st->inset_shadow);
    cairo_stroke(cr);
    cairo_rectangle(cr, x - 0.5 * bw, y - 0.5 * bw, w + bw, h + bw);
    cairo_set_line_width(cr, bw);
    hud_set_rgba(cr, st->inset_edge);
    cairo_stroke(cr);
    if (in->inset_label && in->inset_label[0]) {
        char buf[96];
        hud_box tab;
        hud_text_fit(cr, hud, TXT_NOTE, in->inset_label, w - 16.0 * s, buf, sizeof buf);
        tab.x = x;
        tab.y = y;
        tab.w = ceil(hud_text_width(cr, hud, TXT_NOTE, buf) + 14.0 * s);
        tab.h = ceil(20.0 * s);
        hud_set_rgba(cr, st->panel_bg);
        cairo_rectangle(cr, tab.x, tab.y, fmin(tab.w, w), fmin(tab.h, h));
        cairo_fill(cr);
        hud_text(cr, hud, TXT_NOTE, tab.x + 7.0 * s,
                 mid_baseline(hud, TXT_NOTE, tab.y + 0.5 * tab.h), -1, st->text, buf);
    }
    return 1;
}
