/* replay_painter.c - the renderer and the HUD of one run (and its ghost): the run at t, its
 * ghost at the same t, the HUD over them. The inset view sits below the HUD's gauge,
 * right-aligned with it and clear of the strip chart, at most 30 % of the frame high. */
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
    ro.camera = o->camera;
    ro.inset = o->inset;
    ro.inset_camera = o->inset_camera;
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
        int g[4], c[4];
        if (rr_hud_box(p->hud, NULL, RR_HUD_BOX_GAUGE, g) == RR_OK &&
            rr_hud_box(p->hud, NULL, RR_HUD_BOX_CHART, c) == RR_OK) {
            int top = g[1] + g[3] + o->height / 60, room = c[1] - o->height / 60 - top;
            int ih = room < o->height * 3 / 10 ? room : o->height * 3 / 10;
            int iw = ih * 16 / 9;
            if (ih > 32) {
                ro.inset_box[0] = g[0] + g[2] - iw;
                ro.inset_box[1] = top;
                ro.inset_box[2] = iw;
                ro.inset_box[3] = ih;
            }
        }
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
        if (p->gview) {
            in.has_ghost = 1;
            in.ghost_rcf = p->gframe.rcf;
            in.main_label = p->main_label;
            in.ghost_label = p->ghost_label;
        }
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
