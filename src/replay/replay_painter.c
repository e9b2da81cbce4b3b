/* replay_painter.c - the renderer and the HUD of one run (and its ghost): the run at t, its
 * ghost at the same t, the HUD over them. The inset view sits below the HUD's gauge,
 * right-aligned with it and clear of the strip chart, at most 30 % of the frame high (none in
 * the compact layout), and the main camera frames the vehicle into the area the HUD and the
 * inset leave free (place_views). */
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"

struct rr_replay_painter {
    rr_renderer *r;
    rr_hud *hud; /* NULL without the rr_hud module or with o->hud = 0 */
    const rr_view *view, *gview;
    rr_frame frame, gframe;
    const char *unavail, *main_label, *ghost_label;
};

#ifdef RR_RENDER_HAVE_HUD
/* The inset below the gauge, right-aligned with it, clear of the strip chart, at most 30 % of
 * the frame high (none in the compact layout); the vehicle's free areas: the column between the
 * panel and the gauge/inset, and the band under the panel beside the inset, both above the
 * chart. The boxes are the tallest the run can show (its ghost, its notes). */
static void place_views(const rr_hud *hud, const rr_replay_opts *o, int ghost, const char *unavail,
                        rr_render_opts *ro) {
    rr_hud_input in;
    int pb[4], g[4], c[4], W = o->width, H = o->height, gap = H / 60 > 2 ? H / 60 : 2;
    rr_hud_input_init(&in);
    in.has_ghost = ghost;
    in.unavailable = unavail;
    in.two_wheel_lift_t = 0.0; /* the note a two-wheel lift leaves */
    if (rr_hud_box(hud, &in, RR_HUD_BOX_PANEL, pb) || rr_hud_box(hud, &in, RR_HUD_BOX_GAUGE, g) ||
        rr_hud_box(hud, &in, RR_HUD_BOX_CHART, c))
        return;
    int ix = W, iy = 0, iw = 0, ih = 0;
    if (rr_hud_compact(hud)) {
        ro->inset = 0;
    } else if (ro->inset) {
        int top = g[1] + g[3] + gap, room = c[1] - gap - top;
        ih = room < H * 3 / 10 ? room : H * 3 / 10;
        iw = ih * 16 / 9;
        if (ih > 32) {
            ix = g[0] + g[2] - iw;
            iy = top;
            ro->inset_box[0] = ix;
            ro->inset_box[1] = iy;
            ro->inset_box[2] = iw;
            ro->inset_box[3] = ih;
        } else {
            ix = W, iw = ih = 0;
        }
    }
    const int right = (iw > 0 ? (ix < g[0] ? ix : g[0]) : g[0]) - gap;
    const int bottom = c[1] - gap;
    /* column: between the panel and the gauge (and inset), full height above the chart */
    int cx = pb[0] + pb[2] + gap;
    ro->view_box[0][0] = cx;
    ro->view_box[0][1] = pb[1];
    ro->view_box[0][2] = right - cx;
    ro->view_box[0][3] = bottom - pb[1];
    /* band: under the panel (and the gauge, without an inset) across to the inset */
    int by = pb[1] + pb[3] + gap, bright = iw > 0 ? ix - gap : W - pb[0];
    if (iw == 0 && g[1] + g[3] + gap > by)
        by = g[1] + g[3] + gap;
    ro->view_box[1][0] = pb[0];
    ro->view_box[1][1] = by;
    ro->view_box[1][2] = bright - pb[0];
    ro->view_box[1][3] = bottom - by;
    for (int k = 0; k < 2; k++)
        if (ro->view_box[k][2] < 16 || ro->view_box[k][3] < 16)
            memset(ro->view_box[k], 0, sizeof ro->view_box[k]);
}
#endif

int rr_replay_painter_create(rr_replay_painter **out, const rr_replay_opts *o, const rr_view *v,
                             const rr_view *gv, const char *main_label, const char *ghost_label,
                             const char *unavail, rr_diag *d) {
    RR_ASSERT(out && o && v);
    *out = NULL;
    rr_replay_painter *p = calloc(1, sizeof *p);
    if (!p)
        return RR_ENOMEM;
    p->view = v;
    p->gview = gv;
    p->unavail = unavail;
    p->main_label = main_label;
    p->ghost_label = ghost_label;
    rr_render_opts ro;
    rr_render_opts_default(&ro);
    ro.width = o->width;
    ro.height = o->height;
    ro.msaa = o->msaa;
    ro.backend = (rr_render_backend)o->backend;
    ro.shadows = o->shadows;
    ro.lod_px = o->lod_px;
    ro.camera = o->camera;
    ro.inset = o->inset;
    ro.inset_camera = rr_replay_inset_camera(o);
    ro.body_mesh = o->body_mesh;
    ro.wheel_mesh = o->wheel_mesh;
    ro.mesh.axes = o->mesh_axes;
    ro.mesh.units = o->mesh_units;
    ro.mesh.placement = o->mesh_placement ? RR_MESH_OWN : RR_MESH_FIT;
    ro.mesh.max_triangles = o->mesh_max_triangles;
    ro.mesh.import_mem_mib = o->mesh_import_mib;
    ro.mesh.import_cpu_s = o->mesh_import_cpu_s;
    ro.wheels = o->wheels;
    int st;
    if (o->body_color) {
        if (rr_mesh_color_parse(o->body_color, ro.mesh.body_color)) {
            rr_diag_set(d, NULL, 0, "body colour", "R,G,B in 0..1 or #rrggbb", o->body_color, NULL);
            free(p);
            return RR_EINVAL;
        }
        ro.mesh.body_color_set = 1;
    }
#ifdef RR_RENDER_HAVE_HUD
    if (o->hud) {
        if ((st = rr_hud_create(&p->hud, o->width, o->height, d)))
            goto fail;
        place_views(p->hud, o, gv != NULL, unavail, &ro);
    }
#endif
    if ((st = rr_renderer_create(&p->r, &ro, v, d)))
        goto fail;
    *out = p;
    return RR_OK;
fail:
    rr_replay_painter_destroy(p);
    return st;
}

void rr_replay_painter_sample(rr_replay_painter *p, double t) {
    rr_view_frame(p->view, t, &p->frame);
    if (p->gview)
        rr_view_frame(p->gview, t, &p->gframe);
}

#ifdef RR_RENDER_HAVE_HUD
/* the ghost's values, state, spin-out and history for the HUD */
static void ghost_input(const rr_replay_painter *p, rr_hud_input *in) {
    const rr_frame *g = &p->gframe;
    const rr_traj *gt = p->gview->traj;
    in->has_ghost = 1;
    in->ghost_rcf = g->rcf;
    in->main_label = p->main_label;
    in->ghost_label = p->ghost_label;
    in->ghost_speed_mps = g->speed;
    in->ghost_swa_rad = g->swa;
    in->ghost_ay_mps2 = g->ay;
    in->ghost_phi_rad = g->row[RR_CH_phi];
    in->ghost_r_radps = g->r;
    in->ghost_beta_rad = g->beta;
    in->ghost_state = g->state;
    in->ghost_spun_out = g->spun;
    in->ghost_t_spinout = g->t_spinout;
    in->ghost_n_hist = gt->nrows;
    in->ghost_hist_t = gt->col[RR_CH_t];
    in->ghost_hist_rcf = gt->present[RR_CH_rcf] ? gt->col[RR_CH_rcf] : NULL;
    in->ghost_hist_phi = gt->present[RR_CH_phi] ? gt->col[RR_CH_phi] : NULL;
}
#endif

int rr_replay_painter_draw(rr_replay_painter *p, double t, rr_image *img, rr_diag *d) {
    int st;
    rr_replay_painter_sample(p, t);
    if (p->gview)
        rr_render_set_ghost(p->r, &p->gframe);
    if ((st = rr_render_frame(p->r, &p->frame, img, NULL))) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "render: %s", rr_strerror(st));
        return st;
    }
#ifdef RR_RENDER_HAVE_HUD
    if (p->hud) {
        rr_hud_input in;
        rr_render_hud_input(p->r, p->view, &p->frame, p->unavail, &in);
        if (p->gview)
            ghost_input(p, &in);
        if ((st = rr_hud_draw(p->hud, &in, img))) {
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "HUD: %s", rr_strerror(st));
            return st;
        }
    }
#endif
    return RR_OK;
}

const rr_frame *rr_replay_painter_frame(const rr_replay_painter *p) { return &p->frame; }

const rr_frame *rr_replay_painter_ghost_frame(const rr_replay_painter *p) {
    return p->gview ? &p->gframe : NULL;
}

rr_renderer *rr_replay_painter_renderer(rr_replay_painter *p) { return p->r; }

rr_hud *rr_replay_painter_hud(rr_replay_painter *p) { return p->hud; }

void rr_replay_painter_destroy(rr_replay_painter *p) {
    if (!p)
        return;
    rr_renderer_destroy(p->r);
#ifdef RR_RENDER_HAVE_HUD
    rr_hud_destroy(p->hud);
#endif
    free(p);
}
