/* hud.c - the overlay's life cycle and one frame's recipe: layout, static layer (redrawn only
 * when the run changes), tiles under the widgets restored from it, dynamic parts drawn clipped
 * to their boxes, tiles blended over the frame. Nothing depends on time or call history except
 * the static layer, which is a pure function of its key, so output is deterministic. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hud_internal.h"

void rr_hud_input_init(rr_hud_input *in) {
    memset(in, 0, sizeof *in);
    in->t = in->t_start = in->t_end = NAN;
    in->speed_mps = in->swa_rad = in->ay_mps2 = in->phi_rad = in->r_radps = in->beta_rad = NAN;
    in->rcf = in->rcf_min = in->rcf_static = NAN;
    in->scale_phi_max = in->scale_rcf_lo = in->scale_rcf_hi = NAN;
    in->angles_deg = 1;
    for (int i = 0; i < 4; i++) {
        in->gap_m[i] = NAN;
        in->wheel_px[i][0] = in->wheel_px[i][1] = NAN;
    }
    in->two_wheel_lift_t = NAN;
    in->t_spinout = NAN;
    in->t_continuation = NAN;
    in->t_worst = NAN;
    in->state = in->worst_state = -1;
    in->ghost_rcf = NAN;
    in->ghost_speed_mps = in->ghost_swa_rad = in->ghost_ay_mps2 = NAN;
    in->ghost_phi_rad = in->ghost_r_radps = in->ghost_beta_rad = NAN;
    in->ghost_state = -1;
    in->ghost_t_spinout = NAN;
}

int rr_hud_rcf_zone(double rcf, double rcf_static) {
    return rr_rcf_zone(rcf, isfinite(rcf_static) ? rcf_static : -INFINITY);
}

/* h / 720 (compact: h / 360), but never below HUD_MIN_SCALE (HUD_COMPACT_MIN_SCALE), and small
 * enough that the tallest gauge or panel still clears the strip chart and the panel clears the
 * gauge */
static double fit_scale(rr_hud *hud) {
    rr_hud_input worst;
    hud_layout L;
    double need_h, need_w, m = hud->st->margin;
    double want = hud->compact ? fmax(hud->h / HUD_COMPACT_REF_HEIGHT, HUD_COMPACT_MIN_SCALE)
                               : fmax(hud->h / HUD_REF_HEIGHT, HUD_MIN_SCALE);
    rr_hud_input_init(&worst);
    worst.has_ghost = 1;
    worst.unavailable = "-";
    worst.two_wheel_lift_t = 0.0;
    hud->s = 1.0;
    hud_layout_compute(hud, &worst, &L);
    need_h = fmax(L.gauge.y + L.gauge.h, L.panel.y + L.panel.h) + m + L.chart.h + m;
    need_w = L.panel.w + L.gauge.w + 3.0 * m;
    if (hud->compact) {
        /* the chart's height follows the frame more than the scale: shrink the scale until the
         * tallest panel or gauge clears it */
        double sc = fmin(want, hud->w / need_w);
        for (int k = 0; k < 8; k++) {
            hud->s = sc;
            hud_layout_compute(hud, &worst, &L);
            double top = fmax(L.gauge.y + L.gauge.h, L.panel.y + L.panel.h) + m * sc;
            if (top <= L.chart.y)
                break;
            sc *= 0.95;
        }
        return sc;
    }
    return fmin(want, fmin(hud->h / need_h, hud->w / need_w));
}

int rr_hud_create(rr_hud **out, int w, int h, rr_diag *d) {
    rr_hud *hud;
    int rc = RR_ENOMEM;

    if (!out)
        return RR_EINVAL;
    *out = NULL;
    if (w < 16 || h < 16 || w > 16384 || h > 16384) {
        rr_diag_set(d, NULL, 0, "size", "16..16384 x 16..16384", NULL, "bad overlay size %dx%d", w,
                    h);
        return RR_EINVAL;
    }
    hud = calloc(1, sizeof *hud);
    if (!hud)
        return RR_ENOMEM;
    hud->w = w;
    hud->h = h;
    hud->compact = w < RR_HUD_COMPACT_WIDTH;
    hud->st = hud->compact ? &hud_style_compact : &hud_style_default;
    for (int k = 0; k < 2; k++) {
        double c[3];
        rr_run_rgb(k, c);
        hud->run[k] = (hud_rgba){c[0], c[1], c[2], 1.0};
    }
    hud->s = fit_scale(hud);
    hud->tiles_x = (w + HUD_TILE - 1) / HUD_TILE;
    hud->tiles_y = (h + HUD_TILE - 1) / HUD_TILE;
    hud->tiles = calloc((size_t)hud->tiles_x * (size_t)hud->tiles_y, 1);
    if (!hud->tiles)
        goto fail;
    hud->surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    hud->stat = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    if (cairo_surface_status(hud->surf) != CAIRO_STATUS_SUCCESS ||
        cairo_surface_status(hud->stat) != CAIRO_STATUS_SUCCESS)
        goto fail;
    hud->cr = cairo_create(hud->surf);
    if (cairo_status(hud->cr) != CAIRO_STATUS_SUCCESS)
        goto fail;
    rc = hud_fonts_create(hud, d);
    if (rc != RR_OK)
        goto fail;
    *out = hud;
    return RR_OK;
fail:
    if (rc == RR_ENOMEM)
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "out of memory creating a %dx%d overlay", w, h);
    rr_hud_destroy(hud);
    return rc;
}

void rr_hud_destroy(rr_hud *hud) {
    if (!hud)
        return;
    hud_fonts_destroy(hud);
    if (hud->cr)
        cairo_destroy(hud->cr);
    if (hud->surf)
        cairo_surface_destroy(hud->surf);
    if (hud->stat)
        cairo_surface_destroy(hud->stat);
    free(hud->tiles);
    free(hud);
}

/* redraws the static layer from scratch when the run it shows changed */
static int refresh_static(rr_hud *hud, const rr_hud_input *in, const hud_layout *L) {
    uint64_t key = hud_static_key(in);
    cairo_t *cr;
    int ok;
    if (hud->static_valid && key == hud->static_key)
        return RR_OK;
    hud_ranges_compute(in, &hud->rg);
    cr = cairo_create(hud->stat);
    cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
    cairo_paint(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    hud_draw_static(cr, hud, L, in);
    ok = cairo_status(cr) == CAIRO_STATUS_SUCCESS;
    cairo_destroy(cr);
    cairo_surface_flush(hud->stat);
    hud->static_valid = ok;
    hud->static_key = key;
    return ok ? RR_OK : RR_ENOMEM;
}

static void clip_to(cairo_t *cr, hud_box b) {
    cairo_reset_clip(cr);
    cairo_rectangle(cr, b.x - 2.0, b.y - 2.0, b.w + 4.0, b.h + 4.0);
    cairo_clip(cr);
}

int rr_hud_compact(const rr_hud *hud) { return hud && hud->compact; }

static int draw_overlay(rr_hud *hud, const rr_hud_input *in);

int rr_hud_draw(rr_hud *hud, const rr_hud_input *in, rr_image *frame) {
    int rc;
    if (!hud || !in || !frame || !frame->rgba || frame->w != hud->w || frame->h != hud->h ||
        frame->stride < 4 * frame->w)
        return RR_EINVAL;
    if ((rc = draw_overlay(hud, in)) != RR_OK)
        return rc;
    hud_tiles_composite(hud, frame);
    return RR_OK;
}

int rr_hud_texts(rr_hud *hud, const rr_hud_input *in, rr_hud_text *out, int max) {
    hud_rec rec = {out, 0, out ? (max > 0 ? max : 0) : 0};
    if (!hud || !in)
        return -1;
    hud->rec = &rec;
    hud->static_valid = 0;
    int rc = draw_overlay(hud, in);
    hud->rec = NULL;
    hud->static_valid = 0;
    return rc == RR_OK ? rec.n : -1;
}

int rr_hud_lift_box(const rr_hud *hud, const rr_hud_input *in, int i, int box[4]) {
    hud_layout L;
    hud_box all, b;
    if (!hud || !in || !box || i < 0 || i > 3)
        return 0;
    hud_layout_compute(hud, in, &L);
    if (!hud_lift_label(NULL, hud, &L, in, i, &all, &b))
        return 0;
    box[0] = (int)floor(b.x);
    box[1] = (int)floor(b.y);
    box[2] = (int)ceil(b.x + b.w) - box[0];
    box[3] = (int)ceil(b.y + b.h) - box[1];
    return 1;
}

/* lays out and draws the overlay into hud->surf, marking the tiles it touches */
static int draw_overlay(rr_hud *hud, const rr_hud_input *in) {
    hud_layout L;
    hud_box b;
    cairo_t *cr;
    int rc;

    hud_layout_compute(hud, in, &L);
    rc = refresh_static(hud, in, &L);
    if (rc != RR_OK)
        return rc;

    /* tiles under every widget shown this frame */
    hud_tiles_clear(hud);
    hud_tiles_mark(hud, L.panel);
    hud_tiles_mark(hud, L.gauge);
    hud_tiles_mark(hud, L.chart);
    for (int i = 0; i < 4; i++)
        if (hud_lift_label(NULL, hud, &L, in, i, &b, NULL))
            hud_tiles_mark(hud, b);
    for (int k = 0; k < HUD_N_BANNERS; k++)
        if (hud_banner(NULL, hud, &L, in, k, &b))
            hud_tiles_mark(hud, b);
    if (hud_inset(NULL, hud, &L, in, &b)) {
        /* the frame only: its four edges, not the view inside */
        double e = 2.0 * (in->inset_x - b.x), tab = 22.0 * hud->s;
        hud_tiles_mark(hud, (hud_box){b.x, b.y, b.w, e + tab});
        hud_tiles_mark(hud, (hud_box){b.x, b.y + b.h - e, b.w, e});
        hud_tiles_mark(hud, (hud_box){b.x, b.y, e, b.h});
        hud_tiles_mark(hud, (hud_box){b.x + b.w - e, b.y, e, b.h});
    }
    hud_tiles_restore(hud);

    /* dynamic parts, each clipped to its own box: nothing lands outside the marked tiles */
    cr = hud->cr;
    cairo_save(cr);
    clip_to(cr, L.panel);
    hud_draw_panel(cr, hud, &L, in);
    clip_to(cr, L.gauge);
    hud_draw_gauge(cr, hud, &L, in);
    clip_to(cr, L.chart);
    hud_draw_chart(cr, hud, &L, in);
    if (hud_inset(NULL, hud, &L, in, &b)) {
        clip_to(cr, b);
        hud_inset(cr, hud, &L, in, &b);
    }
    for (int i = 0; i < 4; i++)
        if (hud_lift_label(NULL, hud, &L, in, i, &b, NULL)) {
            clip_to(cr, b);
            hud_lift_label(cr, hud, &L, in, i, &b, NULL);
        }
    for (int k = 0; k < HUD_N_BANNERS; k++)
        if (hud_banner(NULL, hud, &L, in, k, &b)) {
            clip_to(cr, b);
            hud_banner(cr, hud, &L, in, k, &b);
        }
    cairo_restore(cr);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        return RR_ENOMEM;
    return RR_OK;
}

int rr_hud_box(const rr_hud *hud, const rr_hud_input *in, int which, int box[4]) {
    rr_hud_input def;
    hud_layout L;
    hud_box b;
    if (!hud || !box || which < 0 || which >= RR_HUD_BOX_COUNT)
        return RR_EINVAL;
    if (!in) {
        rr_hud_input_init(&def);
        in = &def;
    }
    hud_layout_compute(hud, in, &L);
    switch (which) {
    case RR_HUD_BOX_PANEL:
        b = L.panel;
        break;
    case RR_HUD_BOX_GAUGE:
        b = L.gauge;
        break;
    case RR_HUD_BOX_ZONE:
        b = L.zone;
        break;
    case RR_HUD_BOX_ROLLOVER:
        b = L.rollover_row;
        break;
    case RR_HUD_BOX_CHART:
        b = L.chart;
        break;
    case RR_HUD_BOX_PLOT_RCF:
        b = L.plot_rcf;
        break;
    default:
        b = L.plot_phi;
        break;
    }
    box[0] = (int)floor(b.x);
    box[1] = (int)floor(b.y);
    box[2] = (int)ceil(b.x + b.w) - box[0];
    box[3] = (int)ceil(b.y + b.h) - box[1];
    return RR_OK;
}
