/* test_angles.c - render.angles end to end: one scene run twice, once as it is (degrees) and once
 * with --set render.angles=rad. The trajectory records the choice (metadata "angles"), the
 * renderer reads it back (frames.json "angles"; the HUD frame differs only where the HUD is), the
 * key-frame captions and the figures (report, axis labels) change units, and render --angles
 * wins over the trajectory. argv[1] is the rollreplay executable. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_video.h"
#include "rollreplay/rr_view.h"
#include "rr_test.h"
#include "rr_test_cli.h"

static const char *exe;
static char dir[1024];

static int sh(const char *fmt, const char *a, const char *b) {
    char args[4096], cmd[8192];
    snprintf(args, sizeof args, fmt, a, b);
    snprintf(cmd, sizeof cmd, "'%s' %s --quiet >/dev/null 2>&1", exe, args);
    return rr_test_sh(cmd);
}

/* number of pixels that differ between two PNGs of the same size (-1 if unreadable) */
static long diff_pixels(const char *pa, const char *pb) {
    rr_image a = {0}, b = {0};
    long n = -1;
    if (rr_png_read(pa, &a, NULL) == RR_OK && rr_png_read(pb, &b, NULL) == RR_OK && a.w == b.w &&
        a.h == b.h) {
        n = 0;
        for (int y = 0; y < a.h; y++)
            n += memcmp(a.rgba + (size_t)y * (size_t)a.stride,
                        b.rgba + (size_t)y * (size_t)b.stride, 4 * (size_t)a.w) != 0;
    }
    rr_image_free(&a);
    rr_image_free(&b);
    return n;
}

static void test_trajectory_and_frames(void) {
    char deg[1100], rad[1100], over[1100];
    snprintf(deg, sizeof deg, "%s/deg", dir);
    snprintf(rad, sizeof rad, "%s/rad", dir);
    snprintf(over, sizeof over, "%s/over", dir);
    const char *common = "--size 160x96 --fps 10 --time 1.2:1.3 --force";
    char args[2048];
    snprintf(args, sizeof args, "run scenes/fishhook.yaml -o '%%s' %s%%s", common);
    RR_CHECK(sh(args, deg, "") == 0);
    RR_CHECK(sh(args, rad, " --set render.angles=rad") == 0);

    /* the trajectory records the scene's choice; the default is degrees */
    char *ta = rr_test_slurp_in(deg, "trajectory.csv", NULL),
         *tb = rr_test_slurp_in(rad, "trajectory.csv", NULL);
    RR_CHECK(ta && strstr(ta, "\n# angles = deg\n"));
    RR_CHECK(tb && strstr(tb, "\n# angles = rad\n"));
    free(ta);
    free(tb);
    char *ja = rr_test_slurp_in(deg, "frames.json", NULL),
         *jb = rr_test_slurp_in(rad, "frames.json", NULL);
    RR_CHECK(ja && strstr(ja, "\"angles\": \"deg\""));
    RR_CHECK(jb && strstr(jb, "\"angles\": \"rad\""));
    free(ja);
    free(jb);

    /* the same vehicle and camera: only the HUD's angle texts (and the roll chart's scale)
     * differ, so some rows differ but most do not */
    char fa[1300], fb[1300];
    snprintf(fa, sizeof fa, "%s/frames/frame_000000.png", deg);
    snprintf(fb, sizeof fb, "%s/frames/frame_000000.png", rad);
    long rows = diff_pixels(fa, fb);
    RR_CHECK_MSG(rows > 0 && rows < 96 / 2, "%ld of 96 rows differ", rows);

    /* render --angles wins over the trajectory: the degrees run drawn in radians is the radians
     * run's frame exactly */
    char tpath[1200];
    snprintf(tpath, sizeof tpath, "%s/trajectory.csv", deg);
    snprintf(args, sizeof args, "render '%%s' -o '%%s' %s --angles rad --no-keyframes", common);
    RR_CHECK(sh(args, tpath, over) == 0);
    char *jo = rr_test_slurp_in(over, "frames.json", NULL);
    RR_CHECK(jo && strstr(jo, "\"angles\": \"rad\""));
    free(jo);
    snprintf(fa, sizeof fa, "%s/frames/frame_000000.png", over);
    RR_CHECK(diff_pixels(fa, fb) == 0);
    RR_CHECK(sh("render '%s' -o '%s' --angles grad", tpath, over) == 2);
}

static void test_keyframe_captions(void) {
    char p[1300];
    rr_traj tr;
    snprintf(p, sizeof p, "%s/rad/trajectory.csv", dir);
    RR_CHECK(rr_traj_read(p, &tr, NULL, NULL) == RR_OK);
    rr_view v;
    RR_CHECK(rr_view_init(&v, &tr, NULL) == RR_OK);
    RR_CHECK(v.veh.angles_deg == 0);
    rr_keyframe k[RR_KEY_COUNT];
    int n = rr_keyframes_find(&v, k);
    RR_CHECK(n >= 1);
    char l1[256], l2[256];
    for (int i = 0; i < n; i++) {
        rr_keyframe_caption(&k[i], l1, sizeof l1, l2, sizeof l2);
        RR_CHECK_MSG(strstr(l2, " rad ") && !strstr(l2, "deg"), "%s", l2);
        /* the same key frame in degrees */
        k[i].angles_deg = 1;
        rr_keyframe_caption(&k[i], l1, sizeof l1, l2, sizeof l2);
        RR_CHECK_MSG(strstr(l2, " deg ") && !strstr(l2, "rad"), "%s", l2);
    }
    rr_view_free(&v);
    rr_traj_free(&tr);
}

static void test_figures(void) {
    char deg[1100], rad[1100], fd[1200], fr[1200];
    snprintf(deg, sizeof deg, "%s/deg", dir);
    snprintf(rad, sizeof rad, "%s/rad", dir);
    snprintf(fd, sizeof fd, "%s/fig_deg", dir);
    snprintf(fr, sizeof fr, "%s/fig_rad", dir);
    RR_CHECK(sh("figures '%s' -c phi -f png --dpi 50 --size 4x3 --report R.md -o '%s'", deg, fd) ==
             0);
    RR_CHECK(sh("figures '%s' -c phi -f png --dpi 50 --size 4x3 --report R.md -o '%s'", rad, fr) ==
             0);
    char *ra = rr_test_slurp_in(fd, "R.md", NULL), *rb = rr_test_slurp_in(fr, "R.md", NULL);
    RR_CHECK(ra && strstr(ra, "Angles in degrees."));
    RR_CHECK(rb && strstr(rb, "Angles in radians."));
    free(ra);
    free(rb);
    char pa[1300], pb[1300];
    snprintf(pa, sizeof pa, "%s/phi.png", fd);
    snprintf(pb, sizeof pb, "%s/phi.png", fr);
    RR_CHECK(diff_pixels(pa, pb) > 0); /* axis label and tick values */
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: test_angles ROLLREPLAY\n");
        return 2;
    }
    exe = argv[1];
    RR_CHECK(rr_test_workdir("test_angles", dir, sizeof dir) == 0);
    RR_RUN(test_trajectory_and_frames);
    RR_RUN(test_keyframe_captions);
    RR_RUN(test_figures);
    return RR_TEST_RESULT();
}
