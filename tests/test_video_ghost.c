/* test_video_ghost.c - the ghost vehicle (rr_render_set_ghost) seen from straight above with a
 * fixed camera: its pixels lie where its pose puts it (footprint centroid at the projection of
 * its body centre, 1.2 m to the left of the main vehicle), it is translucent (between the picture
 * without it and the opaque ghost, per channel), where it overlaps the main vehicle the main
 * vehicle stays solid (no pixel of it changes), it is yellow over the ground, and pixels it does
 * not cover keep their exact bytes. Two renderers live in one process here (as in grids): each
 * draws into its own context. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_render.h"
#include "rr_test.h"

#define W 240
#define H 160
#define OFFSET 1.2 /* ghost to the left, m */

static void make_traj(rr_traj *tr, double y) {
    rr_traj_init(tr, 2);
    double row[RR_TRAJ_NCH];
    for (int i = 0; i < 2; i++) {
        memset(row, 0, sizeof row);
        row[RR_CH_t] = i;
        row[RR_CH_y] = y;
        row[RR_CH_rcf] = 7.3575;
        rr_traj_append(tr, row);
    }
}

static const uint8_t *px(const rr_image *im, int x, int y) {
    return im->rgba + (size_t)y * (size_t)im->stride + 4 * (size_t)x;
}

static void test_ghost(void) {
    rr_traj tm, tg;
    make_traj(&tm, 0.0);
    make_traj(&tg, OFFSET);
    rr_view vm, vg;
    RR_CHECK(rr_view_init(&vm, &tm, NULL) == RR_OK);
    RR_CHECK(rr_view_init(&vg, &tg, NULL) == RR_OK);
    rr_frame *fm = malloc(sizeof *fm), *fg = malloc(sizeof *fg);
    rr_view_frame(&vm, 0.5, fm);
    rr_view_frame(&vg, 0.5, fg);

    /* straight down on the pair, vehicle front up in the picture */
    rr_camera cam = {
        {0.0, OFFSET / 2, 30.0}, {0.0, OFFSET / 2, 0.0}, {1.0, 0.0, 0.0}, 16.0 * RR_DEG};
    rr_render_opts o;
    rr_render_opts_default(&o);
    o.width = W;
    o.height = H;
    o.msaa = 0;
    o.shadows = 0;
    o.inset = 0;
    o.draw_path = 0;
    o.fixed_camera = &cam;
    RR_CHECK(o.ghost_alpha > 0.3 && o.ghost_alpha < 0.7);
    rr_renderer *r = NULL, *ropaque = NULL;
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_renderer_create(&r, &o, &vm, &d) == RR_OK);
    rr_render_opts oo = o;
    oo.ghost_alpha = 1.0;
    RR_CHECK(rr_renderer_create(&ropaque, &oo, &vm, &d) == RR_OK);
    if (!r || !ropaque)
        return;
    rr_image a, b, c;
    rr_image_init(&a, W, H);
    rr_image_init(&b, W, H);
    rr_image_init(&c, W, H);
    /* a: main only; b: with the ghost; c: with an opaque ghost (the other renderer) */
    RR_CHECK(rr_render_frame(r, fm, &a, NULL) == RR_OK);
    rr_render_set_ghost(r, fg);
    rr_render_set_ghost(ropaque, fg);
    RR_CHECK(rr_render_frame(ropaque, fm, &c, NULL) == RR_OK);
    RR_CHECK(rr_render_frame(r, fm, &b, NULL) == RR_OK);

    /* the ghost's footprint (pixels that changed) is centred where its pose projects */
    double sx = 0, sy = 0;
    long n = 0, n_over_main = 0, not_between = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *pa = px(&a, x, y), *pb = px(&b, x, y), *pc = px(&c, x, y);
            if (memcmp(pa, pb, 3) == 0)
                continue;
            n++;
            sx += x;
            sy += y;
            for (int k = 0; k < 3; k++) {
                int lo = pa[k] < pc[k] ? pa[k] : pc[k], hi = pa[k] < pc[k] ? pc[k] : pa[k];
                not_between += pb[k] < lo - 1 || pb[k] > hi + 1;
            }
        }
    RR_CHECK_MSG(n > 1500, "ghost covers %ld pixels", n);
    double gc[3] = {fg->body[12], fg->body[13], 0.6}, gp[2];
    /* the body mesh is centred at x = (a - b) / 2 in vehicle axes */
    double xoff = (vm.veh.a - vm.veh.b) / 2;
    gc[0] += xoff;
    RR_CHECK(rr_render_project(r, gc, gp) == 1);
    fprintf(stderr,
            "  ghost footprint %ld px, centroid (%.1f, %.1f), pose projects to (%.1f, %.1f)\n", n,
            sx / n, sy / n, gp[0], gp[1]);
    /* the main vehicle hides the ghost's strip under it: the centroid moves a few pixels away */
    RR_CHECK_NEAR(sx / n, gp[0], 8.0, 0);
    RR_CHECK_NEAR(sy / n, gp[1], 3.0, 0);
    /* the main vehicle projects elsewhere: the footprint is not the main vehicle's */
    double mc[3] = {fm->body[12] + xoff, fm->body[13], 0.6}, mp[2];
    rr_render_project(r, mc, mp);
    RR_CHECK(fabs(mp[0] - gp[0]) > 10.0);
    /* translucent: every changed pixel lies between the picture without it and the opaque one */
    RR_CHECK_MSG(not_between == 0, "%ld channel values outside [a, c]", not_between);

    /* where both vehicles are (0.6 m left of the main one's centre line, inside both bodies, at
     * the same height): the main vehicle stays solid, the ghost is behind or inside it */
    double pm[3] = {fm->body[12] + xoff, 0.6, 0.9}, pp[2];
    rr_render_project(r, pm, pp);
    int ox = (int)lround(pp[0]), oy = (int)lround(pp[1]);
    const uint8_t *qa = px(&a, ox, oy), *qb = px(&b, ox, oy);
    RR_CHECK_MSG(memcmp(qa, qb, 3) == 0, "overlap: main %d %d %d, with the ghost %d %d %d", qa[0],
                 qa[1], qa[2], qb[0], qb[1], qb[2]);
    n_over_main = 0;
    long n_main = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *pa = px(&a, x, y), *pb = px(&b, x, y);
            /* the main car is blue: it stays solid, but for the low side faces along its left
             * edge, which the ghost's roof (as high as its own) does lie in front of */
            n_main += pa[2] > pa[0] + 40;
            if (pa[2] > pa[0] + 40 && memcmp(pa, pb, 3) != 0)
                n_over_main++;
        }
    RR_CHECK_MSG(n_main > 1000 && n_over_main < n_main / 10,
                 "%ld of the main vehicle's %ld pixels changed", n_over_main, n_main);
    /* the ghost is rr_run_rgb(1)'s yellow: redder and greener than blue where it covers the
     * ground */
    double pgd[3] = {fg->body[12] + xoff, OFFSET + 0.6, 0.9}, pg[2];
    rr_render_project(r, pgd, pg);
    const uint8_t *qg = px(&b, (int)lround(pg[0]), (int)lround(pg[1]));
    const uint8_t *qg0 = px(&a, (int)lround(pg[0]), (int)lround(pg[1]));
    RR_CHECK_MSG(qg[0] > qg0[0] + 20 && qg[1] > qg0[1] + 20 && qg[0] > qg[2] + 40,
                 "ghost over ground %d %d %d (was %d %d %d)", qg[0], qg[1], qg[2], qg0[0], qg0[1],
                 qg0[2]);
    /* right of the main vehicle nothing changes, byte for byte */
    double pr[3] = {fm->body[12], -1.6, 0.0}, prr[2];
    rr_render_project(r, pr, prr);
    int rx = (int)lround(prr[0]), dir = prr[0] > mp[0] ? 1 : -1;
    long changed_right = 0;
    for (int y = 0; y < H; y++)
        for (int x = rx; x < W && x >= 0; x += dir)
            changed_right += memcmp(px(&a, x, y), px(&b, x, y), 4) != 0;
    RR_CHECK_MSG(changed_right == 0, "%ld pixels right of the main vehicle changed", changed_right);
    /* removing the ghost gives the first picture back exactly */
    rr_render_set_ghost(r, NULL);
    RR_CHECK(rr_render_frame(r, fm, &b, NULL) == RR_OK);
    RR_CHECK(memcmp(a.rgba, b.rgba, (size_t)a.stride * H) == 0);

    rr_image_free(&a);
    rr_image_free(&b);
    rr_image_free(&c);
    rr_renderer_destroy(r);
    rr_renderer_destroy(ropaque);
    free(fm);
    free(fg);
    rr_view_free(&vm);
    rr_view_free(&vg);
    rr_traj_free(&tm);
    rr_traj_free(&tg);
}

int main(void) {
    RR_RUN(test_ghost);
    return RR_TEST_RESULT();
}
