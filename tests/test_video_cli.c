/* test_video_cli.c - the video features end to end (GL). Grid: each tile of a three-run grid
 * holds exactly the pixels of that run rendered alone, in the order given (and in the reversed
 * order when the arguments are reversed), labels and grid.json follow the runs, frames.csv has
 * one row per PNG, and --video gives a video with the grid's frame count and size. render
 * --video: ffprobe count, size and
 * duration, the first decoded frame against the first PNG and upside down, the same decoded
 * frames as the plain ffmpeg command on the PNGs, --no-frames, a failing and a missing ffmpeg;
 * --ghost in frames.csv; the key-frame sheet. Runs are the paper's three fishhook stiffness
 * cases at 160x96, a few frames at 10 fps. */
#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_rules.h"
#include "rr_test.h"

#define TW 160
#define TH 96

static char outdir[1024];
static int expect_failure; /* quiet about commands that are meant to fail */
static const char *cases[3] = {"ks060", "ks100", "ks140"};

static int run(const char *args) {
    const char *bd = getenv("RR_BUILD_DIR");
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "%s/rollreplay %s", bd ? bd : ".", args);
    int st = system(cmd);
    if (st != 0 && !expect_failure)
        fprintf(stderr, "  command failed (%d): %s\n", st, cmd);
    return st;
}

static const char *dir(const char *name) {
    static char buf[8][1200];
    static int k = 0;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", outdir, name);
    return buf[k];
}

/* number of pixels of tile (x, y, TW x TH) in a that differ from the tile at (bx, by) in b */
static long tile_diff(const rr_image *a, int x, int y, const rr_image *b, int bx, int by) {
    long n = 0;
    for (int yy = 0; yy < TH; yy++)
        n += memcmp(a->rgba + (size_t)(y + yy) * a->stride + 4 * (size_t)x,
                    b->rgba + (size_t)(by + yy) * b->stride + 4 * (size_t)bx, 4 * TW) != 0;
    return n;
}

static void tile_xy(json_object *js, int i, int *x, int *y) {
    json_object *runs, *r, *v;
    json_object_object_get_ex(js, "runs", &runs);
    r = json_object_array_get_idx(runs, (size_t)i);
    json_object_object_get_ex(r, "x", &v);
    *x = json_object_get_int(v);
    json_object_object_get_ex(r, "y", &v);
    *y = json_object_get_int(v);
}

static const char *run_label(json_object *js, int i) {
    json_object *runs, *r, *v;
    json_object_object_get_ex(js, "runs", &runs);
    r = json_object_array_get_idx(runs, (size_t)i);
    json_object_object_get_ex(r, "label", &v);
    return json_object_get_string(v);
}

static void test_grid_order(void) {
    char args[4096];
    for (int i = 0; i < 3; i++) {
        snprintf(args, sizeof args,
                 "simulate scenes/paper/fishhook_%s.yaml -o '%s' --force --quiet", cases[i],
                 dir(cases[i]));
        RR_CHECK(run(args) == 0);
    }
    const char *common = "--size 160x96 --fps 10 --time 2.1:2.2 --msaa 0 --force --quiet";
    /* each run alone, then all three in order and reversed */
    for (int i = 0; i < 3; i++) {
        char name[64];
        snprintf(name, sizeof name, "single_%s", cases[i]);
        snprintf(args, sizeof args, "grid '%s' --cols 1 -o '%s' %s", dir(cases[i]), dir(name),
                 common);
        RR_CHECK(run(args) == 0);
    }
    /* tile order against each run alone: with each tile on its own scale (a single-run grid
     * has only its own) */
    snprintf(args, sizeof args,
             "grid '%s' '%s' '%s' --cols 2 -o '%s' %s --independent-scales --video '%s'",
             dir("ks060"), dir("ks100"), dir("ks140"), dir("grid"), common, dir("grid.mp4"));
    RR_CHECK(run(args) == 0);
    snprintf(args, sizeof args,
             "grid '%s' '%s' '%s' --cols 3 -o '%s' %s --independent-scales --labels C,B,A",
             dir("ks140"), dir("ks100"), dir("ks060"), dir("grid_rev"), common);
    RR_CHECK(run(args) == 0);
    /* by default one scale for all: ks060 rolls most, so its tile is as alone, the stiffer
     * runs' charts are drawn on its larger span (and differ from their runs alone) */
    snprintf(args, sizeof args, "grid '%s' '%s' '%s' --cols 3 -o '%s' %s", dir("ks060"),
             dir("ks100"), dir("ks140"), dir("grid_shared"), common);
    RR_CHECK(run(args) == 0);

    char p[1400];
    snprintf(p, sizeof p, "%s/grid.json", dir("grid"));
    json_object *js = json_object_from_file(p);
    snprintf(p, sizeof p, "%s/grid.json", dir("grid_rev"));
    json_object *jr = json_object_from_file(p);
    snprintf(p, sizeof p, "%s/grid.json", dir("single_ks060"));
    json_object *j1 = json_object_from_file(p);
    RR_CHECK(js && jr && j1);
    if (!js || !jr || !j1)
        return;
    json_object *v;
    json_object_object_get_ex(js, "count", &v);
    int count = json_object_get_int(v);
    RR_CHECK(count == 2);
    json_object_object_get_ex(js, "cols", &v);
    RR_CHECK(json_object_get_int(v) == 2);
    for (int i = 0; i < 3; i++) {
        char want[64];
        snprintf(want, sizeof want, "paper/fishhook_%s", cases[i]); /* short: the scene */
        RR_CHECK_MSG(!strcmp(run_label(js, i), want), "label %d: %s", i, run_label(js, i));
    }
    RR_CHECK(!strcmp(run_label(jr, 0), "C") && !strcmp(run_label(jr, 2), "A"));
    int sx, sy;
    tile_xy(j1, 0, &sx, &sy);
    for (int f = 0; f < count; f++) {
        rr_image single[3], g, gr;
        char name[64];
        for (int i = 0; i < 3; i++) {
            snprintf(name, sizeof name, "single_%s", cases[i]);
            snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir(name), f);
            RR_CHECK(rr_png_read(p, &single[i], NULL) == RR_OK);
        }
        snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir("grid"), f);
        RR_CHECK(rr_png_read(p, &g, NULL) == RR_OK);
        snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir("grid_rev"), f);
        RR_CHECK(rr_png_read(p, &gr, NULL) == RR_OK);
        for (int i = 0; i < 3; i++) {
            int x, y;
            tile_xy(js, i, &x, &y);
            long dsame = tile_diff(&g, x, y, &single[i], sx, sy);
            long dother = tile_diff(&g, x, y, &single[(i + 1) % 3], sx, sy);
            RR_CHECK_MSG(dsame == 0, "frame %d tile %d: %ld rows differ from its run alone", f, i,
                         dsame);
            RR_CHECK_MSG(dother > TH / 4, "frame %d tile %d: only %ld rows differ from another run",
                         f, i, dother);
            tile_xy(jr, 2 - i, &x, &y);
            long drev = tile_diff(&gr, x, y, &single[i], sx, sy);
            RR_CHECK_MSG(drev == 0, "reversed frame %d tile %d: %ld rows differ", f, 2 - i, drev);
        }
        snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir("grid_shared"), f);
        rr_image gs;
        RR_CHECK(rr_png_read(p, &gs, NULL) == RR_OK);
        snprintf(p, sizeof p, "%s/grid.json", dir("grid_shared"));
        json_object *jsh = json_object_from_file(p);
        RR_CHECK(jsh != NULL);
        for (int i = 0; jsh && i < 3; i++) {
            int x, y;
            tile_xy(jsh, i, &x, &y);
            long d = tile_diff(&gs, x, y, &single[i], sx, sy);
            if (i == 0)
                RR_CHECK_MSG(d == 0, "shared: frame %d tile 0 (largest roll) differs by %ld", f, d);
            else
                RR_CHECK_MSG(d > 0, "shared: frame %d tile %d drawn on its own scale", f, i);
        }
        if (jsh)
            json_object_put(jsh);
        rr_image_free(&gs);
        for (int i = 0; i < 3; i++)
            rr_image_free(&single[i]);
        rr_image_free(&g);
        rr_image_free(&gr);
    }
    /* frames.csv: one row per PNG, the shared time and per-tile values */
    snprintf(p, sizeof p, "%s/frames.csv", dir("grid"));
    FILE *fp = fopen(p, "r");
    RR_CHECK(fp != NULL);
    int rows = 0;
    char line[4096];
    double rcf[3] = {0};
    while (fp && fgets(line, sizeof line, fp)) {
        if (rows == 0)
            RR_CHECK(strstr(line, "frame,t_video_s,t_s,tile1_t_s,") == line);
        if (rows == 1) {
            double t, tv, tt[3], phi[3], ay[3];
            char ro[3][32];
            long j;
            int k =
                sscanf(line,
                       "%ld,%lf,%lf,%lf,%lf,%lf,%lf,%31[a-z_],%lf,%lf,%lf,%lf,%31[a-z_],%lf,%lf,"
                       "%lf,%lf,%31[a-z_]",
                       &j, &tv, &t, &tt[0], &phi[0], &ay[0], &rcf[0], ro[0], &tt[1], &phi[1],
                       &ay[1], &rcf[1], ro[1], &tt[2], &phi[2], &ay[2], &rcf[2], ro[2]);
            for (int q = 0; k == 18 && q < 3; q++)
                RR_CHECK_MSG(rr_roll_state_find(ro[q]) >= 0, "tile %d state '%s'", q + 1, ro[q]);
            RR_CHECK(k == 18 && j == 0);
            RR_CHECK_NEAR(t, 2.1, 1e-9, 0);
            RR_CHECK_NEAR(tt[2], 2.1, 1e-9, 0);
        }
        rows++;
    }
    if (fp)
        fclose(fp);
    RR_CHECK(rows == count + 1);
    /* the paper's finding, visible in the data the tiles drew: softer is lower RCF */
    RR_CHECK_MSG(rcf[0] < rcf[1] && rcf[1] < rcf[2], "RCF %g %g %g", rcf[0], rcf[1], rcf[2]);
    /* the video: as many frames as PNGs, the grid's size */
    char cmd[2048];
    snprintf(cmd, sizeof cmd,
             "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
             "stream=width,height,nb_read_frames -of csv=p=0 '%s'",
             dir("grid.mp4"));
    FILE *pf = popen(cmd, "r");
    int w = 0, h = 0, n = 0;
    RR_CHECK(pf && fscanf(pf, "%d,%d,%d", &w, &h, &n) == 3);
    if (pf)
        pclose(pf);
    json_object_object_get_ex(js, "width", &v);
    RR_CHECK(w == json_object_get_int(v));
    json_object_object_get_ex(js, "height", &v);
    RR_CHECK(h == json_object_get_int(v));
    RR_CHECK(n == count);
    json_object_put(js);
    json_object_put(jr);
    json_object_put(j1);
}

/* runs a command with stderr captured into err; returns the exit status */
static int run_err(const char *args, char *err, size_t n) {
    char ep[1300], full[8192];
    snprintf(ep, sizeof ep, "%s/stderr.txt", outdir);
    snprintf(full, sizeof full, "%s 2>'%s'", args, ep);
    int st = run(full);
    err[0] = '\0';
    FILE *f = fopen(ep, "r");
    if (f) {
        size_t k = fread(err, 1, n - 1, f);
        err[k] = '\0';
        fclose(f);
    }
    return st;
}

static int count_lines(const char *path) {
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    int n = 0, c;
    while ((c = fgetc(f)) != EOF)
        n += c == '\n';
    fclose(f);
    return n;
}

static int exists(const char *p) {
    struct stat sb;
    return stat(p, &sb) == 0;
}

/* render --video: ffprobe agrees with frames.json, frames.csv and the PNGs; the first decoded
 * frame is the first PNG (codec tolerance), right way up; --no-frames; ffmpeg errors */
static void test_render_video(void) {
    char args[4096], p[1400], err[8192];
    const char *vid = dir("render.mp4");
    unlink(vid);
    snprintf(args, sizeof args,
             "render '%s/trajectory.csv' -o '%s' --size 160x96 --fps 10 --time 2.0:2.5 --msaa 0 "
             "--force --quiet --video '%s'",
             dir("ks060"), dir("render"), vid);
    RR_CHECK(run(args) == 0);
    snprintf(p, sizeof p, "%s/frames.json", dir("render"));
    json_object *js = json_object_from_file(p), *v;
    RR_CHECK(js != NULL);
    if (!js)
        return;
    json_object_object_get_ex(js, "count", &v);
    int count = json_object_get_int(v);
    RR_CHECK(count == 6);
    RR_CHECK(json_object_object_get_ex(js, "video", &v) && !strcmp(json_object_get_string(v), vid));
    json_object_put(js);
    snprintf(p, sizeof p, "%s/frames.csv", dir("render"));
    RR_CHECK(count_lines(p) == count + 1);
    snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir("render"), count - 1);
    RR_CHECK(exists(p));
    char cmd[2048];
    snprintf(cmd, sizeof cmd,
             "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
             "stream=width,height,nb_read_frames:format=duration -of csv=p=0 '%s'",
             vid);
    FILE *pf = popen(cmd, "r");
    int w = 0, h = 0, n = 0;
    double dur = 0;
    RR_CHECK(pf && fscanf(pf, "%d,%d,%d %lf", &w, &h, &n, &dur) == 4);
    if (pf)
        pclose(pf);
    RR_CHECK(w == 160 && h == 96 && n == count);
    RR_CHECK_NEAR(dur, count / 10.0, 0.002, 0);
    /* first decoded frame against frame_000000.png, and against it upside down */
    rr_image png;
    snprintf(p, sizeof p, "%s/frames/frame_000000.png", dir("render"));
    RR_CHECK(rr_png_read(p, &png, NULL) == RR_OK);
    snprintf(cmd, sizeof cmd,
             "ffmpeg -v error -nostdin -i '%s' -frames:v 1 -f rawvideo -pix_fmt rgb24 pipe:1", vid);
    unsigned char *rgb = malloc(160 * 96 * 3);
    pf = popen(cmd, "r");
    RR_CHECK(pf && fread(rgb, 1, 160 * 96 * 3, pf) == 160 * 96 * 3);
    if (pf)
        pclose(pf);
    double e = 0, ef = 0;
    for (int y = 0; y < 96; y++)
        for (int x = 0; x < 160; x++)
            for (int c = 0; c < 3; c++) {
                double q = rgb[(y * 160 + x) * 3 + c];
                e += fabs(q - png.rgba[(size_t)y * png.stride + 4 * x + c]);
                ef += fabs(q - png.rgba[(size_t)(95 - y) * png.stride + 4 * x + c]);
            }
    e /= 160 * 96 * 3;
    ef /= 160 * 96 * 3;
    fprintf(stderr, "  render video: first frame mean |diff| %.2f, upside down %.2f\n", e, ef);
    RR_CHECK(e < 10.0 && ef > 5 * e); /* HUD text at 160x96 is the hard part for CRF 20 */
    free(rgb);
    rr_image_free(&png);
    /* the README's plain ffmpeg command on the PNG sequence decodes to the same frames */
    char md5a[64] = "", md5b[64] = "";
    snprintf(
        cmd, sizeof cmd,
        "ffmpeg -v error -nostdin -y -framerate 10 -i '%s/frames/frame_%%06d.png' -c:v libx264 "
        "-crf 20 -pix_fmt yuv420p '%s' && ffmpeg -v error -nostdin -i '%s' -f framemd5 - | "
        "grep -v '^#' | md5sum",
        dir("render"), dir("plain.mp4"), dir("plain.mp4"));
    pf = popen(cmd, "r");
    RR_CHECK(pf && fscanf(pf, "%63s", md5a) == 1);
    if (pf)
        pclose(pf);
    snprintf(cmd, sizeof cmd,
             "ffmpeg -v error -nostdin -i '%s' -f framemd5 - | grep -v '^#' | md5sum", vid);
    pf = popen(cmd, "r");
    RR_CHECK(pf && fscanf(pf, "%63s", md5b) == 1);
    if (pf)
        pclose(pf);
    RR_CHECK_MSG(md5a[0] && !strcmp(md5a, md5b), "decoded frames differ: %s vs %s", md5a, md5b);

    /* --no-frames: the video and frames.csv, no PNG */
    const char *vid2 = dir("noframes.webm");
    snprintf(args, sizeof args,
             "render '%s/trajectory.csv' -o '%s' --size 160x96 --fps 10 --time 2.0:2.2 --msaa 0 "
             "--force --quiet --no-frames --no-keyframes --video '%s'",
             dir("ks060"), dir("noframes"), vid2);
    RR_CHECK(run(args) == 0);
    RR_CHECK(exists(vid2));
    snprintf(p, sizeof p, "%s/frames/frame_000000.png", dir("noframes"));
    RR_CHECK(!exists(p));
    snprintf(p, sizeof p, "%s/frames.csv", dir("noframes"));
    RR_CHECK(count_lines(p) == 4);
    snprintf(p, sizeof p, "%s/keyframes.png", dir("noframes"));
    RR_CHECK(!exists(p));

    /* a failing ffmpeg: its message, no video under the final name */
    const char *vid3 = dir("fail.mp4");
    snprintf(args, sizeof args,
             "render '%s/trajectory.csv' -o '%s' --size 160x96 --fps 10 --time 2.0:2.2 --msaa 0 "
             "--force --quiet --no-keyframes --codec rr_no_such_encoder --video '%s'",
             dir("ks060"), dir("fail"), vid3);
    expect_failure = 1;
    RR_CHECK(run_err(args, err, sizeof err) != 0);
    RR_CHECK_MSG(strstr(err, "ffmpeg failed") && strstr(err, "rr_no_such_encoder"), "%s", err);
    RR_CHECK(!exists(vid3));
    /* a missing ffmpeg: the Debian package named */
    snprintf(args, sizeof args,
             "render '%s/trajectory.csv' -o '%s' --size 160x96 --fps 10 --time 2.0:2.2 --force "
             "--quiet --video '%s'",
             dir("ks060"), dir("fail"), vid3);
    char envargs[4200];
    snprintf(envargs, sizeof envargs, "%s", args);
    setenv("RR_FFMPEG", "rr-no-such-ffmpeg", 1);
    RR_CHECK(run_err(envargs, err, sizeof err) != 0);
    unsetenv("RR_FFMPEG");
    expect_failure = 0;
    RR_CHECK_MSG(strstr(err, "Debian package 'ffmpeg'") != NULL, "%s", err);
    RR_CHECK(!exists(vid3));
}

/* --ghost: frames.csv carries the ghost at the same trajectory time; key frames of an SUV run
 * with wheel lift: the sheet is written and frames.json names it */
static void test_ghost_and_keyframes(void) {
    char args[4096], p[1400];
    snprintf(args, sizeof args,
             "render '%s/trajectory.csv' --ghost '%s/trajectory.csv' -o '%s' --size 160x96 "
             "--fps 10 --time 1.6:1.9 --msaa 0 --force --quiet",
             dir("ks100"), dir("ks060"), dir("ghost"));
    RR_CHECK(run(args) == 0);
    snprintf(p, sizeof p, "%s/frames.csv", dir("ghost"));
    FILE *f = fopen(p, "r");
    RR_CHECK(f != NULL);
    char line[4096];
    int rows = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (rows++ == 0) {
            RR_CHECK(strstr(line, ",ghost_t_s,ghost_phi_rad,ghost_ay_mps2,ghost_rcf_m2ps2,") !=
                     NULL);
            continue;
        }
        /* t_s is column 3, ghost_t_s column 25 */
        double t = NAN, gt = NAN, grcf = NAN, rcf = NAN;
        char *tok = strtok(line, ",");
        for (int c = 1; tok; c++, tok = strtok(NULL, ",")) {
            if (c == 3)
                t = atof(tok);
            if (c == 10)
                rcf = atof(tok);
            if (c == 25)
                gt = atof(tok);
            if (c == 28)
                grcf = atof(tok);
        }
        RR_CHECK_NEAR(gt, t, 1e-9, 0);
        /* the ghost is the softer vehicle: lower RCF at the same time */
        RR_CHECK_MSG(grcf < rcf, "t %g: ghost RCF %g, main %g", t, grcf, rcf);
    }
    if (f)
        fclose(f);
    RR_CHECK(rows == 5);
    snprintf(p, sizeof p, "%s/frames.json", dir("ghost"));
    json_object *js = json_object_from_file(p), *v;
    RR_CHECK(js && json_object_object_get_ex(js, "ghost", &v) &&
             strstr(json_object_get_string(v), "ks060"));
    RR_CHECK(js && json_object_object_get_ex(js, "keyframes", &v) && v &&
             !strcmp(json_object_get_string(v), "keyframes.png"));
    if (js)
        json_object_put(js);
    snprintf(p, sizeof p, "%s/keyframes.png", dir("ghost"));
    rr_image sheet;
    RR_CHECK(rr_png_read(p, &sheet, NULL) == RR_OK);
    /* ks100: peak roll (1.72 s) and minimum RCF (1.65 s), both inside --time 1.6:1.9, two
     * thumbnails of 480 px side by side (events outside --time are not drawn) */
    RR_CHECK_MSG(sheet.w == 8 + 2 * (480 + 8), "sheet %dx%d", sheet.w, sheet.h);
    rr_image_free(&sheet);
}

static void test_grid_errors(void) {
    expect_failure = 1;
    RR_CHECK(run("grid 2>/dev/null") != 0);
    char args[2048];
    snprintf(args, sizeof args, "grid '%s' --labels a,b -o '%s' 2>/dev/null", dir("ks060"),
             dir("bad"));
    RR_CHECK(run(args) != 0);
    snprintf(args, sizeof args, "grid '%s' --video x.avi 2>/dev/null", dir("ks060"));
    RR_CHECK(run(args) != 0);
    snprintf(args, sizeof args, "grid '%s' --no-frames 2>/dev/null", dir("ks060"));
    RR_CHECK(run(args) != 0);
    expect_failure = 0;
}

int main(void) {
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(outdir, sizeof outdir, "%s/test_video_cli", bd ? bd : ".");
    rr_mkdirs(outdir, NULL);
    RR_RUN(test_grid_order);
    RR_RUN(test_render_video);
    RR_RUN(test_ghost_and_keyframes);
    RR_RUN(test_grid_errors);
    return RR_TEST_RESULT();
}
