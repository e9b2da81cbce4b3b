/* render_overlay.c - what the HUD (rr_hud, cairo) is told for one frame: values from the frame,
 * lift labels at the wheels' projected screen positions, the whole run's history for the strip
 * chart, the inset rectangle. Fills a struct only; the drawing is rr_hud_draw's. */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_render.h"

void rr_render_hud_input(const rr_renderer *r, const rr_view *v, const rr_frame *f,
                         const char *unavailable, rr_hud_input *in) {
    const rr_traj *tr = v->traj;
#ifdef RR_RENDER_HAVE_HUD
    rr_hud_input_init(in);
#else
    memset(in, 0, sizeof *in);
#endif
    in->scene_name = v->veh.scene[0] ? v->veh.scene : NULL;
    in->model_name = rr_view_model_label(v->veh.model);
    in->t = f->t;
    in->t_start = v->t0;
    in->t_end = v->t1;
    in->speed_mps = f->speed;
    in->speed_assumed = v->veh.speed_assumed;
    in->swa_rad = f->swa;
    in->ay_mps2 = f->ay;
    in->phi_rad = f->row[RR_CH_phi];
    in->r_radps = f->r;
    in->beta_rad = f->beta;
    in->rcf = f->rcf;
    in->rcf_min = f->rcf_min;
    in->rcf_static = v->veh.rcf_static;
    in->state = f->state;
    in->worst_state = f->worst_state;
    in->t_worst = f->t_worst;
    in->angles_deg = v->veh.angles_deg;
    int ix, iy, iw, ih;
    rr_render_inset_rect(r, &ix, &iy, &iw, &ih);
    for (int i = 0; i < 4; i++) {
        in->lifted[i] = f->wheel[i].lifted;
        in->gap_m[i] = f->wheel[i].gap;
        double px[2];
        int front = rr_render_project_at(r, f, f->wheel[i].centre, px);
        in->wheel_px[i][0] = px[0];
        in->wheel_px[i][1] = px[1];
        in->wheel_visible[i] = front && isfinite(px[0]) && isfinite(px[1]);
    }
    /* in the continuation the wheels are off the road because the vehicle lies on its side */
    in->two_wheel_lift = f->two_wheel_lift && f->phase == RR_PHASE_MODEL;
    in->two_wheel_lift_t = f->t_two_wheel_lift;
    in->spun_out = f->spun;
    in->t_spinout = f->t_spinout;
    in->continuation = f->phase != RR_PHASE_MODEL;
    in->t_continuation = f->t_continuation;
    in->n_hist = tr->nrows;
    in->hist_t = tr->col[RR_CH_t];
    in->hist_rcf = tr->present[RR_CH_rcf] ? tr->col[RR_CH_rcf] : NULL;
    in->hist_phi = tr->present[RR_CH_phi] ? tr->col[RR_CH_phi] : NULL;
    in->unavailable = unavailable;
    in->inset_x = ix;
    in->inset_y = iy;
    in->inset_w = iw;
    in->inset_h = ih;
    in->inset_label = iw > 0 ? rr_renderer_info(r)->inset_label : NULL;
}
