/* video_keyframes.c - key frames of a run (peak roll, first wheel lift, two-wheel lift, minimum
 * RCF, RCF < 0) found over the trajectory's rows, and the contact sheet that shows them:
 * thumbnails downscaled with cairo (bilinear-or-better filter), each captioned with its time
 * and values. The events use the definitions of the run summary (SPEC 5), evaluated on the
 * recorded rows, so they agree with summary.json to one output interval. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_video.h"
#include "video_internal.h"

static const char *const key_names[RR_KEY_COUNT] = {
    "peak roll", "first wheel lift", "two-wheel lift", "minimum RCF",
    "RCF < 0",   "tipping",          "rolled over",
};

const char *rr_keyframe_name(rr_keyframe_kind k) {
    return (unsigned)k < RR_KEY_COUNT ? key_names[k] : "?";
}

static double at(const rr_traj *tr, int c, int i) {
    return tr->present[c] && tr->col[c] ? tr->col[c][i] : NAN;
}

static void fill_values(const rr_traj *tr, int i, rr_keyframe *k) {
    k->t = at(tr, RR_CH_t, i);
    k->phi = at(tr, RR_CH_phi, i);
    k->rcf = at(tr, RR_CH_rcf, i);
    k->ay = at(tr, RR_CH_ay, i);
    double g = NAN;
    for (int w = 0; w < 4; w++) {
        double x = at(tr, RR_CH_gap1 + w, i);
        if (!isnan(x) && (isnan(g) || x > g))
            g = x;
    }
    k->gap = g;
}

int rr_keyframes_find(const rr_view *v, rr_keyframe out[RR_KEY_COUNT]) {
    const rr_traj *tr = v->traj;
    int row[RR_KEY_COUNT], side[RR_KEY_COUNT];
    for (int k = 0; k < RR_KEY_COUNT; k++)
        row[k] = -1, side[k] = 0;
    double best_phi = -1.0, best_rcf = INFINITY;
    for (int i = 0; i < tr->nrows; i++) {
        double phi = at(tr, RR_CH_phi, i), rcf = at(tr, RR_CH_rcf, i), ph = at(tr, RR_CH_phase, i);
        /* the states, as the view labels each row (the simulator's channel or the ladder) */
        if (row[RR_KEY_TIPPING] < 0 && v->state[i] == RR_RS_TIPPING)
            row[RR_KEY_TIPPING] = i;
        if (row[RR_KEY_ROLLED_OVER] < 0 && v->state[i] == RR_RS_ROLLED_OVER)
            row[RR_KEY_ROLLED_OVER] = i;
        if (!isnan(ph) && ph > 0.5)
            continue; /* the continuation is not the model: no extremes from it */
        if (!isnan(phi) && fabs(phi) > best_phi) {
            best_phi = fabs(phi);
            row[RR_KEY_PEAK_ROLL] = i;
        }
        if (!isnan(rcf) && rcf < best_rcf) {
            best_rcf = rcf;
            row[RR_KEY_MIN_RCF] = i;
        }
        if (row[RR_KEY_RCF_NEGATIVE] < 0 && !isnan(rcf) && rcf < 0)
            row[RR_KEY_RCF_NEGATIVE] = i;
        if (row[RR_KEY_FIRST_LIFT] < 0)
            for (int w = 0; w < 4; w++)
                if (at(tr, RR_CH_lift1 + w, i) > 0.5) {
                    row[RR_KEY_FIRST_LIFT] = i;
                    side[RR_KEY_FIRST_LIFT] = w + 1;
                    break;
                }
        if (row[RR_KEY_TWO_WHEEL_LIFT] < 0) {
            /* both wheels of one side >= 50.8 mm up (the one rule, on the row itself) */
            double g[4];
            for (int w = 0; w < 4; w++)
                g[w] = at(tr, RR_CH_gap1 + w, i);
            int s = rr_two_wheel_side(g);
            if (s) {
                row[RR_KEY_TWO_WHEEL_LIFT] = i;
                side[RR_KEY_TWO_WHEEL_LIFT] = s;
            }
        }
    }
    int n = 0;
    for (int k = 0; k < RR_KEY_COUNT; k++) {
        if (row[k] < 0)
            continue;
        rr_keyframe *o = &out[n++];
        memset(o, 0, sizeof *o);
        o->kind = (rr_keyframe_kind)k;
        o->wheel = side[k];
        o->angles_deg = v->veh.angles_deg;
        fill_values(tr, row[k], o);
    }
    /* time order, ties in kind order (insertion sort: at most seven) */
    for (int i = 1; i < n; i++) {
        rr_keyframe x = out[i];
        int j = i - 1;
        while (j >= 0 && (out[j].t > x.t || (out[j].t == x.t && out[j].kind > x.kind))) {
            out[j + 1] = out[j];
            j--;
        }
        out[j + 1] = x;
    }
    return n;
}

void rr_keyframe_caption(const rr_keyframe *k, char *line1, size_t n1, char *line2, size_t n2) {
    static const char *const wheel_names[5] = {"", "LF", "RF", "LR", "RR"};
    char extra[64] = "";
    if (k->kind == RR_KEY_FIRST_LIFT && k->wheel >= 1 && k->wheel <= 4)
        snprintf(extra, sizeof extra, " (%s)", wheel_names[k->wheel]);
    else if (k->kind == RR_KEY_TWO_WHEEL_LIFT && k->wheel)
        snprintf(extra, sizeof extra, " (%s side)", k->wheel > 0 ? "left" : "right");
    snprintf(line1, n1, "%s%s  t = %.3f s", rr_keyframe_name(k->kind), extra, k->t);
    char gap[48] = "";
    /* the first lift is the instant the wheel's load reaches zero: its gap is still 0 mm, so it
     * says "lift-off" rather than "gap 0 mm" */
    if ((k->kind == RR_KEY_FIRST_LIFT || k->kind == RR_KEY_TWO_WHEEL_LIFT) && !isnan(k->gap)) {
        if (fabs(k->gap) < 0.5e-3)
            snprintf(gap, sizeof gap, "  lift-off");
        else
            snprintf(gap, sizeof gap, "  gap %.0f mm", 1e3 * k->gap);
    }
    snprintf(line2, n2, "roll %.*f %s  RCF %.2f m2/s2  ay %.2f g%s", k->angles_deg ? 1 : 3,
             k->phi * rr_angle_scale(k->angles_deg), rr_angle_unit(k->angles_deg), k->rcf,
             k->ay / RR_G, gap);
}

void rr_sheet_opts_default(rr_sheet_opts *o) {
    memset(o, 0, sizeof *o);
    o->tile_w = 480;
    o->cols = 3;
    o->t0 = -INFINITY;
    o->t1 = INFINITY;
}

int rr_sheet_layout_compute(int n, int src_w, int src_h, const rr_sheet_opts *o,
                            rr_sheet_layout *l) {
    rr_sheet_opts def;
    if (!o) {
        rr_sheet_opts_default(&def);
        o = &def;
    }
    if (n < 1 || n > RR_KEY_COUNT || src_w < 1 || src_h < 1 || o->tile_w < 16 || o->cols < 1)
        return RR_EINVAL;
    memset(l, 0, sizeof *l);
    l->tile_w = o->tile_w;
    l->tile_h = (int)lround((double)o->tile_w * src_h / src_w);
    if (l->tile_h < 1)
        l->tile_h = 1;
    l->pad = 8;
    l->caption_h = 40;
    l->title_h = o->title && *o->title ? 28 : 0;
    l->cols = n < o->cols ? n : o->cols;
    l->rows = (n + l->cols - 1) / l->cols;
    l->sheet_w = l->pad + l->cols * (l->tile_w + l->pad);
    l->sheet_h = l->pad + l->title_h + l->rows * (l->tile_h + l->caption_h + l->pad);
    for (int i = 0; i < n; i++) {
        l->x[i] = l->pad + (i % l->cols) * (l->tile_w + l->pad);
        l->y[i] = l->pad + l->title_h + (i / l->cols) * (l->tile_h + l->caption_h + l->pad);
    }
    return RR_OK;
}

int rr_sheet_write(const char *path, const rr_keyframe *k, const rr_image *frames, int n,
                   const rr_sheet_opts *o, rr_diag *d) {
    rr_sheet_layout l;
    if (!path || !k || !frames || n < 1)
        return RR_EINVAL;
    for (int i = 0; i < n; i++)
        if (!frames[i].rgba || frames[i].w != frames[0].w || frames[i].h != frames[0].h)
            return RR_EINVAL;
    if (rr_sheet_layout_compute(n, frames[0].w, frames[0].h, o, &l))
        return RR_EINVAL;
    int st = RR_ENOMEM;
    rr_image sheet = {0};
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, l.sheet_w, l.sheet_h);
    cairo_t *cr = cairo_create(s);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
        goto done;
    cairo_set_source_rgb(cr, 0.12, 0.12, 0.14);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    if (l.title_h) {
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_font_size(cr, 16);
        cairo_move_to(cr, l.pad, l.pad + 18);
        cairo_show_text(cr, o->title);
    }
    for (int i = 0; i < n; i++) {
        cairo_surface_t *src = rr_video_surface_from_image(&frames[i]);
        if (!src)
            goto done;
        cairo_save(cr);
        cairo_rectangle(cr, l.x[i], l.y[i], l.tile_w, l.tile_h);
        cairo_clip(cr);
        cairo_translate(cr, l.x[i], l.y[i]);
        cairo_scale(cr, (double)l.tile_w / frames[i].w, (double)l.tile_h / frames[i].h);
        cairo_set_source_surface(cr, src, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
        cairo_paint(cr);
        cairo_restore(cr);
        cairo_surface_destroy(src);
        char l1[160], l2[160];
        rr_keyframe_caption(&k[i], l1, sizeof l1, l2, sizeof l2);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_font_size(cr, 14);
        cairo_move_to(cr, l.x[i] + 2, l.y[i] + l.tile_h + 16);
        cairo_show_text(cr, l1);
        cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, l.x[i] + 2, l.y[i] + l.tile_h + 33);
        cairo_show_text(cr, l2);
    }
    cairo_surface_flush(s);
    if ((st = rr_image_init(&sheet, l.sheet_w, l.sheet_h)))
        goto done;
    rr_video_image_from_surface(s, &sheet);
    st = rr_png_write_atomic(path, &sheet, 6, 1, d);
done:
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    rr_image_free(&sheet);
    return st;
}

int rr_keysheet_make(const char *path, const rr_view *v, int w, int h, rr_keyframe_render_fn fn,
                     void *user, const rr_sheet_opts *o, rr_keyframe *keys, int *n_out,
                     rr_diag *d) {
    rr_keyframe kf[RR_KEY_COUNT];
    int n = rr_keyframes_find(v, kf);
    /* events outside the rendered time window (render --time a:b) are not drawn */
    if (o) {
        int m = 0;
        for (int i = 0; i < n; i++)
            if (kf[i].t >= o->t0 - 1e-9 && kf[i].t <= o->t1 + 1e-9)
                kf[m++] = kf[i];
        n = m;
    }
    if (keys)
        memcpy(keys, kf, sizeof kf);
    if (n_out)
        *n_out = n;
    if (n == 0)
        return RR_OK;
    rr_image img[RR_KEY_COUNT];
    memset(img, 0, sizeof img);
    int st = RR_OK;
    for (int i = 0; i < n && st == RR_OK; i++) {
        if ((st = rr_image_init(&img[i], w, h)))
            break;
        st = fn(kf[i].t, &img[i], user);
    }
    if (st == RR_OK)
        st = rr_sheet_write(path, kf, img, n, o, d);
    for (int i = 0; i < n; i++)
        rr_image_free(&img[i]);
    return st;
}
