/* test_replay.c - the replay library without GL: one set of defaults (a scene whose render
 * section is left out gives exactly rr_replay_opts_default; what the caller gave wins over the
 * scene), frame times held at the end, and the frame sequence on disk: synthetic frames written
 * through the writer thread read back bit for bit, a directory that holds frames refused, with
 * force the frames beyond the new count removed, progress events counted. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_scene.h"
#include "rr_test.h"

static char outdir[1024];

static void test_defaults_and_scene(void) {
    rr_replay_opts def, o;
    rr_replay_opts_default(&def);
    RR_CHECK(def.width == 1280 && def.height == 720 && def.fps == 30 && def.slowmo == 1);
    RR_CHECK(def.png && def.keyframes && def.hud && !def.force && !def.video);
    /* the paper scenes carry no render section: the loader's defaults are the replay defaults */
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_diag d;
    int st = rr_scene_load(rr_test_src("scenes/paper/fishhook_ks100.yaml"), NULL, 0, sc, &d);
    RR_CHECK(st == RR_OK);
    if (st == RR_OK) {
        o = def;
        RR_CHECK(rr_replay_opts_apply_scene(&o, sc, 0, &d) == RR_OK);
        RR_CHECK(o.width == def.width && o.height == def.height);
        RR_CHECK(o.fps == def.fps && o.slowmo == def.slowmo);
        RR_CHECK(o.camera == def.camera && o.inset == def.inset &&
                 o.inset_camera == def.inset_camera);
        RR_CHECK(o.msaa == def.msaa && o.shadows == def.shadows && o.png_level == def.png_level);
        RR_CHECK(!o.body_mesh && !o.wheel_mesh);
        /* what the caller gave stays; the rest follows the scene */
        const char *sets[] = {"render.size=320x200", "render.fps=12", "render.camera=top"};
        rr_scene_free(sc);
        st = rr_scene_load(rr_test_src("scenes/paper/fishhook_ks100.yaml"), sets, 3, sc, &d);
        RR_CHECK(st == RR_OK);
        o = def;
        o.width = 640;
        o.height = 480;
        RR_CHECK(rr_replay_opts_apply_scene(&o, sc, RR_REPLAY_GIVEN_SIZE, &d) == RR_OK);
        RR_CHECK(o.width == 640 && o.height == 480);
        RR_CHECK(o.fps == 12 && o.camera == RR_CAM_TOP);
    }
    rr_scene_free(sc);
    free(sc);
}

static void test_frame_time(void) {
    RR_CHECK_NEAR(rr_replay_frame_time(1.0, 2.0, 10, 1, 0), 1.0, 0, 0);
    RR_CHECK_NEAR(rr_replay_frame_time(1.0, 2.0, 10, 1, 5), 1.5, 1e-12, 0);
    RR_CHECK_NEAR(rr_replay_frame_time(1.0, 2.0, 10, 2, 5), 1.25, 1e-12, 0);
    RR_CHECK_NEAR(rr_replay_frame_time(1.0, 2.0, 10, 1, 50), 2.0, 0, 0); /* held at the end */
}

static int n_start, n_frame, n_finish;
static void on_progress(const rr_replay_progress *p, void *user) {
    (void)user;
    n_start += p->stage == RR_REPLAY_START;
    n_frame += p->stage == RR_REPLAY_FRAME;
    n_finish += p->stage == RR_REPLAY_FINISH;
}

/* frame j: a pattern that differs from frame to frame */
static void paint(rr_image *img, long j) {
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++) {
            uint8_t *p = img->rgba + (size_t)y * img->stride + 4 * (size_t)x;
            p[0] = (uint8_t)(x * 7 + j * 31);
            p[1] = (uint8_t)(y * 5 + j);
            p[2] = (uint8_t)(x ^ y);
            p[3] = 255;
        }
}

static int write_seq(const char *dir, long count, int force, rr_diag *d) {
    rr_replay_opts o;
    rr_replay_opts_default(&o);
    o.force = force;
    o.progress = on_progress;
    rr_replay_seq *s = NULL;
    rr_replay_seq_spec spec = {count, 0, count - 1, NULL};
    int st = rr_replay_seq_open(&s, dir, 40, 24, &spec, &o, NULL, NULL, d);
    if (st)
        return st;
    for (long j = 0; j < count && !st; j++) {
        rr_image *img = rr_replay_seq_acquire(s);
        paint(img, j);
        st = rr_replay_seq_submit(s, j, d);
    }
    if (!st)
        st = rr_replay_seq_finish(s, NULL, d);
    rr_replay_seq_destroy(s);
    return st;
}

static void test_sequence(void) {
    char dir[1100], p[1200];
    snprintf(dir, sizeof dir, "%s/seq", outdir);
    snprintf(p, sizeof p, "rm -rf '%s'", dir);
    RR_CHECK(system(p) == 0);
    rr_diag d;
    rr_diag_clear(&d);
    n_start = n_frame = n_finish = 0;
    RR_CHECK(write_seq(dir, 5, 0, &d) == RR_OK);
    RR_CHECK(n_start == 1 && n_frame == 5 && n_finish == 1);
    rr_image want, got;
    rr_image_init(&want, 40, 24);
    for (long j = 0; j < 5; j++) {
        snprintf(p, sizeof p, "%s/frames/frame_%06ld.png", dir, j);
        paint(&want, j);
        RR_CHECK(rr_png_read(p, &got, NULL) == RR_OK);
        RR_CHECK(got.w == 40 && got.h == 24 &&
                 memcmp(got.rgba, want.rgba, (size_t)want.stride * 24) == 0);
        rr_image_free(&got);
    }
    rr_image_free(&want);
    /* frames there: refused, and nothing is touched */
    rr_diag_clear(&d);
    RR_CHECK(write_seq(dir, 3, 0, &d) == RR_EEXIST);
    RR_CHECK(strstr(d.msg, "already holds frames") != NULL);
    snprintf(p, sizeof p, "%s/frames/frame_000004.png", dir);
    RR_CHECK(access(p, F_OK) == 0);
    /* forced with fewer frames: the ones beyond the new count are gone */
    RR_CHECK(write_seq(dir, 3, 1, &d) == RR_OK);
    RR_CHECK(access(p, F_OK) != 0);
    snprintf(p, sizeof p, "%s/frames/frame_000002.png", dir);
    RR_CHECK(access(p, F_OK) == 0);
    /* neither PNGs nor a video: nothing to do, refused */
    rr_replay_opts o;
    rr_replay_opts_default(&o);
    o.png = 0;
    rr_replay_seq *s = NULL;
    rr_replay_seq_spec spec = {3, 0, 2, NULL};
    RR_CHECK(rr_replay_seq_open(&s, dir, 40, 24, &spec, &o, NULL, NULL, &d) == RR_EINVAL && !s);
}

int main(void) {
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(outdir, sizeof outdir, "%s/test_replay", bd ? bd : ".");
    rr_mkdirs(outdir, NULL);
    RR_RUN(test_defaults_and_scene);
    RR_RUN(test_frame_time);
    RR_RUN(test_sequence);
    rr_replay_release_fonts();
    return RR_TEST_RESULT();
}
