/* test_rollover_cli.c - the rollover states end to end, as a user runs them:
 *   - the default fishhook: the CLI summary reports rcf_below_zero with its time, the worst state
 *     and the recovery, and no word says rolled over; frames.csv holds the states by name;
 *   - rollover_suv with model.after_rollover=tip rendered from straight above with a box body
 *     whose roof is magenta and sides cyan (the shipped body's placement rule scales it to the
 *     vehicle's body_width x body_height): before the tip-over the camera sees the roof, at rest
 *     it sees a side, which needs a roll above 80 deg (side / (side + roof) > 0.85 for this box:
 *     tan(phi) > 5.67 * 1.82 / 1.64, phi > 81 deg); frames.csv says rolled_over / rest;
 *   - the continuation left out of compare and of figure errors, and shaded in figures.
 * argv[1] is the rollreplay executable. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_io.h"
#include "rr_test.h"
#include "rr_test_cli.h"

static const char *exe;
static char dir[1024];

/* a closed box in glTF axes (Y up, +Z forward, +X left), outward faces, per-face colours */
static void write_box(const char *obj, const char *mtl) {
    const double L = 1.62 * (1.25 + 1.45), W = 1.82, H = 1.78 - 0.14; /* rollover_suv */
    const double x = 0.5 * W, z = 0.5 * L;
    FILE *m = fopen(mtl, "w");
    RR_CHECK(m != NULL);
    if (!m)
        return;
    fprintf(m, "newmtl roof\nKd 1 0 1\nnewmtl side\nKd 0 1 1\nnewmtl rest\nKd 0.5 0.5 0.5\n");
    fclose(m);
    FILE *f = fopen(obj, "w");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    const char *slash = strrchr(mtl, '/');
    fprintf(f, "mtllib %s\n", slash ? slash + 1 : mtl);
    /* 8 corners: index = 1 + (X > 0) + 2 (Y > 0) + 4 (Z > 0) */
    for (int k = 0; k < 8; k++)
        fprintf(f, "v %.6f %.6f %.6f\n", k & 1 ? x : -x, k & 2 ? H : 0.0, k & 4 ? z : -z);
    /* faces, counter-clockwise seen from outside */
    fprintf(f, "vn 0 1 0\nvn 0 -1 0\nvn 1 0 0\nvn -1 0 0\nvn 0 0 1\nvn 0 0 -1\n");
    fprintf(f, "usemtl roof\nf 3//1 7//1 8//1\nf 3//1 8//1 4//1\n"); /* Y = H */
    fprintf(f, "usemtl side\nf 2//3 4//3 8//3\nf 2//3 8//3 6//3\n"); /* X = +x */
    fprintf(f, "f 1//4 5//4 7//4\nf 1//4 7//4 3//4\n");              /* X = -x */
    fprintf(f, "usemtl rest\nf 1//2 2//2 6//2\nf 1//2 6//2 5//2\n"); /* Y = 0 */
    fprintf(f, "f 5//5 6//5 8//5\nf 5//5 8//5 7//5\nf 1//6 3//6 4//6\nf 1//6 4//6 2//6\n");
    fclose(f);
}

/* magenta (roof) and cyan (side) pixels in the middle of the frame (clear of the HUD) */
static void count_faces(const char *png, long *roof, long *side) {
    rr_image img;
    rr_diag d;
    *roof = *side = 0;
    RR_CHECK_MSG(rr_png_read(png, &img, &d) == RR_OK, "%s", png);
    if (!img.rgba)
        return;
    for (int y = img.h / 5; y < img.h * 3 / 4; y++)
        for (int x = img.w * 3 / 10; x < img.w * 7 / 10; x++) {
            const unsigned char *p = img.rgba + (size_t)y * img.stride + 4 * (size_t)x;
            int r = p[0], g = p[1], b = p[2];
            if (r > 110 && b > 110 && g < r - 60 && g < b - 60)
                (*roof)++;
            else if (g > 110 && b > 110 && r < g - 60 && r < b - 60)
                (*side)++;
        }
    rr_image_free(&img);
}

/* the last data line of a CSV and the index of a column by name */
static int column(const char *csv, const char *name) {
    const char *nl = strchr(csv, '\n');
    int k = 0;
    for (const char *p = csv; p && p < nl; k++) {
        const char *e = strpbrk(p, ",\n");
        if ((size_t)(e - p) == strlen(name) && !strncmp(p, name, strlen(name)))
            return k;
        p = e && *e == ',' ? e + 1 : NULL;
    }
    return -1;
}

static void field(const char *line, int k, char *out, size_t n) {
    const char *p = line;
    for (int i = 0; i < k && p; i++) {
        p = strchr(p, ',');
        if (p)
            p++;
    }
    out[0] = '\0';
    if (!p)
        return;
    size_t len = strcspn(p, ",\n");
    if (len >= n)
        len = n - 1;
    memcpy(out, p, len);
    out[len] = '\0';
}

static const char *last_line(const char *csv) {
    const char *end = csv + strlen(csv);
    while (end > csv && end[-1] == '\n')
        end--;
    const char *p = end;
    while (p > csv && p[-1] != '\n')
        p--;
    return p;
}

static void test_default_scene_words(void) {
    char cmd[4096], p[1200];
    snprintf(cmd, sizeof cmd,
             "'%s' run '%s' -o '%s/fishhook' --size 320x180 --fps 10 --time 0:6 --force "
             "--no-keyframes > '%s/fishhook.out' 2>&1",
             exe, rr_test_src("scenes/fishhook.yaml"), dir, dir);
    RR_CHECK(rr_test_sh(cmd) == 0);
    snprintf(p, sizeof p, "%s/fishhook.out", dir);
    char *out = rr_test_slurp(p, NULL);
    RR_CHECK(out != NULL);
    if (out) {
        RR_CHECK_MSG(strstr(out, "rcf_below_zero  first at t = 2.167 s") != NULL, "%s", out);
        RR_CHECK(strstr(out, "rollover criterion (eq. 28)") != NULL);
        RR_CHECK(strstr(out, "worst state: rcf_below_zero; at the end: safe") != NULL);
        RR_CHECK(strstr(out, "ROLLOVER") == NULL && strstr(out, "ROLLED OVER") == NULL &&
                 strstr(out, "rolled_over") == NULL);
    }
    free(out);
    snprintf(p, sizeof p, "%s/fishhook/frames.csv", dir);
    char *csv = rr_test_slurp(p, NULL);
    RR_CHECK(csv != NULL);
    if (csv) {
        int ks = column(csv, "state"), kw = column(csv, "worst_state");
        RR_CHECK(ks > 0 && kw > 0);
        char s[64], w[64];
        field(last_line(csv), ks, s, sizeof s);
        field(last_line(csv), kw, w, sizeof w);
        RR_CHECK_MSG(!strcmp(s, "safe") && !strcmp(w, "rcf_below_zero"), "state %s, worst %s", s,
                     w);
        RR_CHECK(strstr(csv, "rolled_over") == NULL && strstr(csv, "tipping") == NULL);
    }
    free(csv);
    snprintf(p, sizeof p, "%s/fishhook/summary.json", dir);
    char *js = rr_test_slurp(p, NULL);
    RR_CHECK(js && strstr(js, "\"worst_state\": \"rcf_below_zero\"") != NULL);
    RR_CHECK(js && strstr(js, "\"t_rolled_over_s\": null") != NULL);
    free(js);
}

static void test_tip_on_its_side(void) {
    char cmd[8192], obj[1200], mtl[1200], p[1200];
    snprintf(obj, sizeof obj, "%s/box.obj", dir);
    snprintf(mtl, sizeof mtl, "%s/box.mtl", dir);
    write_box(obj, mtl);
    snprintf(cmd, sizeof cmd,
             "'%s' simulate '%s' -o '%s/suv' --set model.after_rollover=tip --force > "
             "'%s/suv.out' 2>&1",
             exe, rr_test_src("scenes/rollover_suv.yaml"), dir, dir);
    RR_CHECK(rr_test_sh(cmd) == 0);
    snprintf(p, sizeof p, "%s/suv.out", dir);
    char *out = rr_test_slurp(p, NULL);
    RR_CHECK(out && strstr(out, "ROLLED OVER at t = 3.122 s") != NULL);
    RR_CHECK(out && strstr(out, "roll-plane continuation to t = 6.000 s, on its side") != NULL);
    free(out);
    /* two instants from straight above: upright (2.0 s) and at rest (6.0 s) */
    snprintf(cmd, sizeof cmd,
             "'%s' render '%s/suv/trajectory.csv' --scene '%s' -o '%s/top' --camera top --inset "
             "none --body-mesh '%s' --size 640x360 --fps 0.25 --time 2:6 --force --quiet "
             "--no-keyframes 2>&1",
             exe, dir, rr_test_src("scenes/rollover_suv.yaml"), dir, obj);
    RR_CHECK(rr_test_sh(cmd) == 0);
    long roof0, side0, roof1, side1;
    snprintf(p, sizeof p, "%s/top/frames/frame_000000.png", dir);
    count_faces(p, &roof0, &side0);
    snprintf(p, sizeof p, "%s/top/frames/frame_000001.png", dir);
    count_faces(p, &roof1, &side1);
    fprintf(stderr,
            "  from above: upright roof %ld / side %ld px, at rest roof %ld / side %ld px\n", roof0,
            side0, roof1, side1);
    RR_CHECK(roof0 > 2000 && side0 < roof0 / 10);
    RR_CHECK_MSG(side1 > 2000 && (double)side1 / (double)(side1 + roof1) > 0.85,
                 "at rest: side %ld px, roof %ld px", side1, roof1);
    snprintf(p, sizeof p, "%s/top/frames.csv", dir);
    char *csv = rr_test_slurp(p, NULL);
    RR_CHECK(csv != NULL);
    if (csv) {
        char s[64], w[64], ph[64];
        field(last_line(csv), column(csv, "state"), s, sizeof s);
        field(last_line(csv), column(csv, "worst_state"), w, sizeof w);
        field(last_line(csv), column(csv, "phase"), ph, sizeof ph);
        RR_CHECK_MSG(!strcmp(s, "rolled_over") && !strcmp(w, "rolled_over") && !strcmp(ph, "rest"),
                     "state %s, worst %s, phase %s", s, w, ph);
    }
    free(csv);
}

/* the continuation is left out of comparisons and shaded in figures: the tip run of
 * test_tip_on_its_side against the stop run of the same scene compares equal, naming the
 * continuation's start; its figure carries the shading note, its maximum error covers the model
 * only (0 %), and an ad-hoc figure's REPORT.md says so */
static void test_continuation_excluded(void) {
    char cmd[8192], p[1200];
    snprintf(cmd, sizeof cmd, "'%s' simulate '%s' -o '%s/stop' --force > /dev/null 2>&1", exe,
             rr_test_src("scenes/rollover_suv.yaml"), dir);
    RR_CHECK(rr_test_sh(cmd) == 0);
    snprintf(cmd, sizeof cmd, "'%s' compare '%s/stop' '%s/suv' -o '%s/cmp' > '%s/cmp.out' 2>&1",
             exe, dir, dir, dir, dir);
    RR_CHECK_MSG(rr_test_sh(cmd) == 0, "a tip run compared with its stop run differs");
    snprintf(p, sizeof p, "%s/cmp.out", dir);
    char *out = rr_test_slurp(p, NULL);
    RR_CHECK(out && strstr(out, "not compared: the roll-plane continuation (not the 9-DOF model), "
                                "B from 3.125 s") != NULL);
    RR_CHECK(out && strstr(out, "frames: none on either side (trajectories only)") != NULL);
    free(out);
    snprintf(p, sizeof p, "%s/cmp/report.json", dir);
    char *js = rr_test_slurp(p, NULL);
    RR_CHECK(js && strstr(js, "\"t_continuation_b\": 3.125") != NULL);
    free(js);
    /* the same two trajectories as files */
    snprintf(cmd, sizeof cmd,
             "'%s' compare '%s/suv/trajectory.csv' '%s/stop/trajectory.csv' > /dev/null 2>&1", exe,
             dir, dir);
    RR_CHECK(rr_test_sh(cmd) == 0);
    /* figures: shading note in the SVG text, maximum error over the model only */
    snprintf(cmd, sizeof cmd,
             "'%s' figures '%s/suv' '%s/stop' -o '%s/fig' -f svg --svg-text -c phi --compare "
             "--report REPORT.md --labels tip,stop > /dev/null 2>&1",
             exe, dir, dir, dir);
    RR_CHECK(rr_test_sh(cmd) == 0);
    snprintf(p, sizeof p, "%s/fig/phi.svg", dir);
    char *svg = rr_test_slurp(p, NULL);
    RR_CHECK(svg && strstr(svg, "after the tip-over (tip 3.12 s): roll-plane") != NULL);
    free(svg);
    snprintf(p, sizeof p, "%s/fig/REPORT.md", dir);
    char *rep = rr_test_slurp(p, NULL);
    RR_CHECK(rep && strstr(rep, "over 0\xe2\x80\x93"
                                "3.12 s: +0.00 %") != NULL);
    RR_CHECK(rep &&
             strstr(rep, "roll-plane continuation after a tip-over is not the model") != NULL);
    free(rep);
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: test_rollover_cli ROLLREPLAY\n");
        return 2;
    }
    exe = argv[1];
    RR_CHECK(rr_test_workdir("test_rollover_cli", dir, sizeof dir) == 0);
    RR_RUN(test_default_scene_words);
    RR_RUN(test_tip_on_its_side);
    RR_RUN(test_continuation_excluded);
    return RR_TEST_RESULT();
}
