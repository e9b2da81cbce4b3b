/* hud_layout.c - where each widget goes for a frame (pixels), the run's ranges, and the key that
 * says when the static layer (drawn from those ranges and the history) must be redrawn. */
#include <math.h>
#include <string.h>

#include "hud_internal.h"

static int panel_notes(const rr_hud_input *in) {
    int n = 0;
    if (in->unavailable && in->unavailable[0])
        n++;
    if (!in->two_wheel_lift && isfinite(in->two_wheel_lift_t) &&
        !(isfinite(in->t) && in->t < in->two_wheel_lift_t))
        n++;
    return n;
}

void hud_layout_compute(const rr_hud *hud, const rr_hud_input *in, hud_layout *L) {
    const hud_style *st = hud->st;
    const double s = hud->s, M = st->margin * s;
    const int ghost = in->has_ghost != 0;
    double y;

    memset(L, 0, sizeof *L);
    L->s = s;
    L->compact = hud->compact;
    L->n_rows = hud->compact ? 3 : 7;
    /* values panel, top left; its height follows the notes shown, a ghost adds its column and
     * the legend row that heads the two columns */
    L->n_notes = panel_notes(in);
    L->panel.x = M;
    L->panel.y = M;
    L->panel.w = (st->panel_w + (ghost ? st->ghost_col : 0.0)) * s;
    L->panel.h = (st->pad * 0.8 + st->title_h + st->subtitle_h + st->sep_h +
                  (L->n_rows + ghost) * st->row_h + L->n_notes * st->note_h + st->pad * 0.6) *
                 s;

    /* gauge, top right: heading, dial (compact: a bar), state plate, minimum line (full layout
     * only), the ghost's two lines, worst-so-far row */
    L->gauge.w = st->gauge_w * s;
    L->gauge.x = hud->w - M - L->gauge.w;
    L->gauge.y = M;
    L->zone.x = L->gauge.x + st->pad * s;
    L->zone.w = L->gauge.w - 2.0 * st->pad * s;
    if (hud->compact) {
        y = L->gauge.y + (st->pad * 0.6 + st->gauge_head_h + 2.0) * s;
        L->bar = (hud_box){L->zone.x, y, L->zone.w, st->dial_band * s};
        y += L->bar.h + 4.0 * s;
        L->zone.y = y;
        L->zone.h = st->zone_h * s;
        y += L->zone.h + 2.0 * s + st->line_h * s * (ghost ? 2.0 : 0.0);
        L->rollover_row.y = y + 1.0 * s;
    } else {
        L->gauge_r = st->dial_r * s;
        L->gauge_cx = L->gauge.x + 0.5 * L->gauge.w;
        L->gauge_cy = L->gauge.y + (st->gauge_head_h + 12.0 + st->dial_r) * s;
        y = L->gauge_cy + 0.5 * L->gauge_r + 34.0 * s;
        L->zone.y = y;
        L->zone.h = st->zone_h * s;
        y += L->zone.h + 4.0 * s + st->line_h * s * (ghost ? 3.0 : 1.0);
        L->rollover_row.y = y + 6.0 * s;
    }
    L->rollover_row.x = L->zone.x;
    L->rollover_row.w = L->zone.w;
    L->rollover_row.h = st->rollover_h * s;
    L->gauge.h = L->rollover_row.y + L->rollover_row.h + st->pad * (hud->compact ? 0.6 : 1.0) * s -
                 L->gauge.y;

    /* strip chart, bottom: RCF plot above the roll plot, time axis below */
    L->chart.x = M;
    L->chart.w = hud->w - 2.0 * M;
    if (hud->compact) {
        /* rows of 6.5 % of the frame, at least a line of the gutter's text; the time axis only
         * where a row of tick labels leaves the rows that height */
        const double line = 1.3 * st->text_style[TXT_HEAD].size * s;
        const double ph = fmax(0.065 * hud->h, line);
        L->axis = hud->h >= 300;
        L->chart.h = (4.0 + st->plot_gap + 3.0 + (L->axis ? st->axis_h : 0.0)) * s + 2.0 * ph;
    } else {
        L->axis = 1;
        L->chart.h = st->chart_h * s;
    }
    L->chart.y = hud->h - M - L->chart.h;
    {
        double top = (hud->compact ? 4.0 : 10.0) * s;
        double bottom =
            hud->compact ? (3.0 + (L->axis ? st->axis_h : 0.0)) * s : (st->axis_h + 4.0) * s;
        double gap = st->plot_gap * s;
        double avail = L->chart.h - top - bottom - gap;
        double x0 = L->chart.x + st->gutter_w * s, x1 = L->chart.x + L->chart.w - st->pad * s;
        double hr = hud->compact ? floor(0.5 * avail) : floor(avail * 0.58);
        L->plot_rcf = (hud_box){x0, L->chart.y + top, x1 - x0, hr};
        L->plot_phi = (hud_box){x0, L->plot_rcf.y + L->plot_rcf.h + gap, x1 - x0, avail - hr};
    }
}

double hud_nice_step(double span, double n) {
    double raw, mag, f;
    if (!(span > 0.0) || !isfinite(span))
        return 1.0;
    raw = span / n;
    mag = pow(10.0, floor(log10(raw)));
    f = raw / mag;
    return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

void hud_ranges_compute(const rr_hud_input *in, hud_ranges *rg) {
    double hmin = INFINITY, hmax = -INFINITY, tmin = INFINITY, tmax = -INFINITY, pmax = 0.0;
    const int n = (in->hist_t && in->n_hist > 0) ? in->n_hist : 0;

    for (int i = 0; i < n; i++) {
        double t = in->hist_t[i];
        if (isfinite(t)) {
            tmin = fmin(tmin, t);
            tmax = fmax(tmax, t);
        }
        if (in->hist_rcf && isfinite(in->hist_rcf[i])) {
            hmin = fmin(hmin, in->hist_rcf[i]);
            hmax = fmax(hmax, in->hist_rcf[i]);
        }
        if (in->hist_phi && isfinite(in->hist_phi[i]))
            pmax = fmax(pmax, fabs(in->hist_phi[i]));
    }
    /* the ghost's history shares the chart */
    if (in->has_ghost && in->ghost_hist_t)
        for (int i = 0; i < in->ghost_n_hist; i++) {
            if (in->ghost_hist_rcf && isfinite(in->ghost_hist_rcf[i])) {
                hmin = fmin(hmin, in->ghost_hist_rcf[i]);
                hmax = fmax(hmax, in->ghost_hist_rcf[i]);
            }
            if (in->ghost_hist_phi && isfinite(in->ghost_hist_phi[i]))
                pmax = fmax(pmax, fabs(in->ghost_hist_phi[i]));
        }
    /* shared scales replace the runs' own extremes */
    if (isfinite(in->scale_phi_max))
        pmax = in->scale_phi_max;
    if (isfinite(in->scale_rcf_lo))
        hmin = in->scale_rcf_lo;
    if (isfinite(in->scale_rcf_hi))
        hmax = in->scale_rcf_hi;
    /* RCF span: [min(-2, -hi/4, history), rcf_static]; the static value is the full scale */
    rg->rcf_hi = (isfinite(in->rcf_static) && in->rcf_static > 0.0) ? in->rcf_static : RR_G * 0.75;
    if (isfinite(in->scale_rcf_hi))
        rg->rcf_hi = in->scale_rcf_hi;
    if (hmax > rg->rcf_hi && isfinite(hmax))
        rg->rcf_hi = hmax;
    rg->rcf_lo = fmin(-2.0, -0.25 * rg->rcf_hi);
    if (hmin < rg->rcf_lo)
        rg->rcf_lo = fmax(floor(hmin), -rg->rcf_hi);
    /* time span: the trajectory's, else the history's, else one second */
    if (isfinite(in->t_start) && isfinite(in->t_end) && in->t_end > in->t_start) {
        rg->t0 = in->t_start;
        rg->t1 = in->t_end;
    } else if (tmax > tmin) {
        rg->t0 = tmin;
        rg->t1 = tmax;
    } else {
        rg->t0 = 0.0;
        rg->t1 = 1.0;
    }
    /* roll span: symmetric, rounded up to a tick step, at least 2 deg */
    rg->phi_unit = rr_angle_scale(in->angles_deg != 0);
    {
        double lim = fmax(pmax * rg->phi_unit, 2.0 * RR_DEG * rg->phi_unit);
        double step = hud_nice_step(lim, 2.0);
        rg->phi_lim = ceil(lim / step - 1e-9) * step;
    }
}

/* FNV-1a over 64-bit words */
static uint64_t mix(uint64_t h, uint64_t v) {
    h ^= v;
    return h * 1099511628211ULL;
}

static uint64_t mix_double(uint64_t h, double v) {
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return mix(h, u);
}

uint64_t hud_static_key(const rr_hud_input *in) {
    uint64_t h = 14695981039346656037ULL;
    const int n = in->n_hist > 0 ? in->n_hist : 0;
    h = mix_double(h, in->rcf_static);
    h = mix_double(h, in->t_start);
    h = mix_double(h, in->t_end);
    h = mix(h, (uint64_t)(in->angles_deg != 0));
    h = mix(h, (uint64_t)(in->has_ghost != 0));
    h = mix_double(h, in->scale_phi_max);
    h = mix_double(h, in->scale_rcf_lo);
    h = mix_double(h, in->scale_rcf_hi);
    h = mix(h, (uint64_t)n);
    h = mix(h, (uint64_t)((in->hist_t != NULL) | (in->hist_rcf != NULL) << 1 |
                          (in->hist_phi != NULL) << 2));
    if (in->has_ghost) {
        const int gn = in->ghost_n_hist > 0 ? in->ghost_n_hist : 0;
        h = mix(h, (uint64_t)gn);
        h = mix(h, (uint64_t)((in->ghost_hist_t != NULL) | (in->ghost_hist_rcf != NULL) << 1 |
                              (in->ghost_hist_phi != NULL) << 2));
        for (int i = 0; i < gn; i++) {
            if (in->ghost_hist_t)
                h = mix_double(h, in->ghost_hist_t[i]);
            if (in->ghost_hist_rcf)
                h = mix_double(h, in->ghost_hist_rcf[i]);
            if (in->ghost_hist_phi)
                h = mix_double(h, in->ghost_hist_phi[i]);
        }
    }
    for (int i = 0; i < n; i++) {
        if (in->hist_t)
            h = mix_double(h, in->hist_t[i]);
        if (in->hist_rcf)
            h = mix_double(h, in->hist_rcf[i]);
        if (in->hist_phi)
            h = mix_double(h, in->hist_phi[i]);
    }
    return h;
}
