/* test_video.c - the video module without GL: ffmpeg output checked with ffprobe and by decoding
 * the first frame back (codec tolerance, orientation), odd sizes, WebM and GIF, a missing and a
 * failing ffmpeg, abort, frames.csv, key frames against summary.json, contact sheet and grid
 * pixels. Frames are synthetic 160x96 pictures; outputs go under $RR_BUILD_DIR/test_video. */
#include <dirent.h>
#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_video.h"
#include "rr_test.h"

#define W 160
#define H 96
#define NF 8

static char outdir[1024];

static const char *out_path(const char *name) {
    static char buf[4][1200];
    static int k = 0;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", outdir, name);
    return buf[k];
}

/* temp files (".<name>.<random>.tmp", rr_wfile_open) left beside path */
static int temps_left(const char *path) {
    char dir[1024], pre[300];
    const char *slash = strrchr(path, '/');
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
    snprintf(pre, sizeof pre, ".%s.", slash ? slash + 1 : path);
    DIR *dp = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (dp && (e = readdir(dp)))
        if (!strncmp(e->d_name, pre, strlen(pre)))
            n++;
    if (dp)
        closedir(dp);
    return n;
}

static int exists(const char *p) {
    struct stat sb;
    return stat(p, &sb) == 0;
}

/* a picture that is obviously not symmetric top to bottom: warm smooth top, a dark bottom band,
 * a white square near the top-left corner that moves right by 4 px per frame */
static void make_frame(rr_image *img, int j) {
    for (int y = 0; y < img->h; y++)
        for (int x = 0; x < img->w; x++) {
            uint8_t *p = img->rgba + (size_t)y * (size_t)img->stride + 4 * (size_t)x;
            int bottom = y >= img->h * 2 / 3;
            p[0] = (uint8_t)(bottom ? 20 : 200 + x * 40 / img->w);
            p[1] = (uint8_t)(bottom ? 30 : 60 + y * 60 / img->h);
            p[2] = (uint8_t)(bottom ? 90 : 40);
            p[3] = 255;
            int sx = 10 + 4 * j;
            if (x >= sx && x < sx + 16 && y >= 8 && y < 24)
                p[0] = p[1] = p[2] = 250;
        }
}

/* writes nf synthetic frames of w x h to a video; returns the status of close */
static int write_video(const char *path, int w, int h, int nf, const rr_video_opts *o, rr_diag *d) {
    rr_image img;
    rr_image_init(&img, w, h);
    rr_video *v = NULL;
    int st = rr_video_open(&v, path, w, h, o, d);
    for (int j = 0; st == RR_OK && j < nf; j++) {
        make_frame(&img, j);
        st = rr_video_write(v, &img, d);
    }
    if (st == RR_OK)
        st = rr_video_close(v, d);
    else if (v)
        rr_video_close(v, NULL);
    rr_image_free(&img);
    return st;
}

typedef struct probe {
    int width, height, frames;
    double duration;
    char codec[32], pix_fmt[32];
} probe;

static int ffprobe(const char *path, probe *p) {
    char cmd[1400];
    snprintf(cmd, sizeof cmd,
             "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
             "stream=codec_name,width,height,pix_fmt,nb_read_frames:format=duration "
             "-of default=noprint_wrappers=1 '%s'",
             path);
    memset(p, 0, sizeof *p);
    p->duration = NAN;
    FILE *f = popen(cmd, "r");
    if (!f)
        return -1;
    char line[256];
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = '\0';
        char *eq = strchr(line, '=');
        if (!eq)
            continue;
        *eq = '\0';
        const char *k = line, *val = eq + 1;
        if (!strcmp(k, "width"))
            p->width = atoi(val);
        else if (!strcmp(k, "height"))
            p->height = atoi(val);
        else if (!strcmp(k, "nb_read_frames"))
            p->frames = atoi(val);
        else if (!strcmp(k, "duration"))
            p->duration = atof(val);
        else if (!strcmp(k, "codec_name"))
            snprintf(p->codec, sizeof p->codec, "%s", val);
        else if (!strcmp(k, "pix_fmt"))
            snprintf(p->pix_fmt, sizeof p->pix_fmt, "%s", val);
    }
    return pclose(f);
}

/* decodes the first frame to RGB24 (w x h) */
static int decode_first(const char *path, unsigned char *rgb, size_t n) {
    char cmd[1400];
    snprintf(cmd, sizeof cmd,
             "ffmpeg -v error -nostdin -i '%s' -frames:v 1 -f rawvideo -pix_fmt rgb24 pipe:1",
             path);
    FILE *f = popen(cmd, "r");
    if (!f)
        return -1;
    size_t k = fread(rgb, 1, n, f);
    int st = pclose(f);
    return k == n && st == 0 ? 0 : -1;
}

/* mean absolute difference per channel between decoded RGB and img, optionally with img flipped */
static double mean_diff(const unsigned char *rgb, const rr_image *img, int flip) {
    double s = 0;
    for (int y = 0; y < img->h; y++) {
        int sy = flip ? img->h - 1 - y : y;
        for (int x = 0; x < img->w; x++)
            for (int c = 0; c < 3; c++)
                s += fabs((double)rgb[((size_t)y * img->w + x) * 3 + c] -
                          (double)img->rgba[(size_t)sy * img->stride + 4 * (size_t)x + c]);
    }
    return s / (3.0 * img->w * img->h);
}

static void test_format(void) {
    rr_video_format f = RR_VIDEO_GIF;
    RR_CHECK(rr_video_format_from_path("a/b.mp4", &f) == RR_OK && f == RR_VIDEO_MP4);
    RR_CHECK(rr_video_format_from_path("x.WEBM", &f) == RR_OK && f == RR_VIDEO_WEBM);
    RR_CHECK(rr_video_format_from_path("x.gif", &f) == RR_OK && f == RR_VIDEO_GIF);
    RR_CHECK(rr_video_format_from_path("x.avi", &f) == RR_EUNSUPPORTED && f == RR_VIDEO_GIF);
    RR_CHECK(rr_video_format_from_path("dir.mp4/file", &f) == RR_EUNSUPPORTED);
    rr_video *v = (rr_video *)1;
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_video_open(&v, out_path("x.avi"), W, H, NULL, &d) == RR_EUNSUPPORTED && !v);
    rr_video_opts o;
    rr_video_opts_default(&o);
    RR_CHECK(o.fps == 30 && o.crf == 20 && !o.codec);
    o.crf = 99;
    RR_CHECK(rr_video_open(&v, out_path("x.mp4"), W, H, &o, &d) == RR_EINVAL && !v);
}

static void test_mp4(void) {
    const char *mp4 = out_path("clip.mp4"), *png = out_path("clip_frame0.png");
    unlink(mp4);
    rr_image img;
    rr_image_init(&img, W, H);
    make_frame(&img, 0);
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_png_write_atomic(png, &img, 1, 1, &d) == RR_OK);
    rr_video_opts o;
    rr_video_opts_default(&o);
    int st = write_video(mp4, W, H, NF, &o, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(exists(mp4));
    RR_CHECK(temps_left(mp4) == 0);
    probe p;
    RR_CHECK(ffprobe(mp4, &p) == 0);
    RR_CHECK(p.width == W && p.height == H);
    RR_CHECK_MSG(p.frames == NF, "%d frames", p.frames);
    RR_CHECK_NEAR(p.duration, (double)NF / 30.0, 0.002, 0);
    RR_CHECK(!strcmp(p.codec, "h264"));
    RR_CHECK(!strcmp(p.pix_fmt, "yuv420p"));
    /* the first decoded frame against the PNG: close, and the right way up */
    rr_image ref;
    RR_CHECK(rr_png_read(png, &ref, &d) == RR_OK);
    unsigned char *rgb = malloc((size_t)W * H * 3);
    RR_CHECK(decode_first(mp4, rgb, (size_t)W * H * 3) == 0);
    double e = mean_diff(rgb, &ref, 0), ef = mean_diff(rgb, &ref, 1);
    fprintf(stderr, "  first frame: mean |diff| %.2f (flipped %.2f)\n", e, ef);
    RR_CHECK(e < 4.0);
    RR_CHECK(ef > 10.0 * e && ef > 30.0);
    /* the white square is near the top-left corner */
    const unsigned char *q = rgb + ((size_t)16 * W + 18) * 3;
    RR_CHECK(q[0] > 220 && q[1] > 220 && q[2] > 220);
    free(rgb);
    rr_image_free(&ref);
    rr_image_free(&img);
}

static void test_odd_size_and_formats(void) {
    rr_diag d;
    rr_diag_clear(&d);
    probe p;
    const char *odd = out_path("odd.mp4");
    RR_CHECK(write_video(odd, 161, 97, 3, NULL, &d) == RR_OK);
    RR_CHECK(ffprobe(odd, &p) == 0 && p.width == 162 && p.height == 98 && p.frames == 3);
    const char *webm = out_path("clip.webm");
    RR_CHECK(write_video(webm, W, H, 4, NULL, &d) == RR_OK);
    RR_CHECK(ffprobe(webm, &p) == 0 && p.width == W && p.height == H && p.frames == 4);
    RR_CHECK(!strcmp(p.codec, "vp9") && !strcmp(p.pix_fmt, "yuv420p"));
    const char *gif = out_path("clip.gif");
    rr_video_opts o;
    rr_video_opts_default(&o);
    o.fps = 10;
    RR_CHECK(write_video(gif, W, H, 4, &o, &d) == RR_OK);
    RR_CHECK(ffprobe(gif, &p) == 0 && p.width == W && p.height == H && p.frames == 4);
    RR_CHECK(!strcmp(p.codec, "gif"));
    RR_CHECK_NEAR(p.duration, 0.4, 0.011, 0);
}

static void test_missing_ffmpeg(void) {
    rr_video_opts o;
    rr_video_opts_default(&o);
    o.ffmpeg = "rr-no-such-ffmpeg";
    rr_diag d;
    rr_diag_clear(&d);
    rr_video *v = (rr_video *)1;
    const char *path = out_path("missing.mp4");
    RR_CHECK(rr_video_open(&v, path, W, H, &o, &d) == RR_ENOTFOUND && !v);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(strstr(msg, "Debian package 'ffmpeg'") != NULL, "%s", msg);
    RR_CHECK(strstr(msg, "rr-no-such-ffmpeg") != NULL);
    RR_CHECK(!exists(path));
}

static void test_failing_ffmpeg(void) {
    rr_video_opts o;
    rr_video_opts_default(&o);
    o.codec = "rr_no_such_encoder";
    rr_diag d;
    rr_diag_clear(&d);
    const char *path = out_path("fail.mp4");
    unlink(path);
    rr_image img;
    rr_image_init(&img, W, H);
    rr_video *v = NULL;
    RR_CHECK(rr_video_open(&v, path, W, H, &o, &d) == RR_OK);
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s", rr_video_temp_path(v));
    RR_CHECK(strstr(rr_video_command(v), "-c:v rr_no_such_encoder -crf 20") != NULL);
    int st = RR_OK;
    /* ffmpeg fails at start: a write or the close reports it */
    for (int j = 0; j < 200 && st == RR_OK; j++)
        st = rr_video_write(v, &img, &d);
    int cst = rr_video_close(v, st == RR_OK ? &d : NULL);
    RR_CHECK(st != RR_OK || cst != RR_OK);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(strstr(msg, "ffmpeg failed") && strstr(msg, "rr_no_such_encoder"), "%s", msg);
    RR_CHECK_MSG(strstr(msg, "exit status") != NULL, "%s", msg);
    RR_CHECK(!exists(path) && !exists(tmp));
    rr_image_free(&img);
}

static void test_abort(void) {
    const char *path = out_path("aborted.mp4");
    unlink(path);
    rr_image img;
    rr_image_init(&img, W, H);
    make_frame(&img, 0);
    rr_video *v = NULL;
    RR_CHECK(rr_video_open(&v, path, W, H, NULL, NULL) == RR_OK);
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s", rr_video_temp_path(v));
    RR_CHECK(rr_video_write(v, &img, NULL) == RR_OK && rr_video_write(v, &img, NULL) == RR_OK);
    RR_CHECK(rr_video_frames(v) == 2);
    rr_video_abort(v);
    RR_CHECK(!exists(path) && !exists(tmp));
    /* no frame at all is an error too, and leaves nothing */
    RR_CHECK(rr_video_open(&v, path, W, H, NULL, NULL) == RR_OK);
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_video_close(v, &d) == RR_EIO);
    RR_CHECK(!exists(path));
    rr_image_free(&img);
}

static void test_frames_csv(void) {
    const char *path = out_path("frames.csv");
    rr_frames_csv *c = NULL;
    RR_CHECK(rr_frames_csv_open(&c, path, 1, NULL) == RR_OK);
    rr_frame f, g;
    memset(&f, 0, sizeof f);
    memset(&g, 0, sizeof g);
    for (int i = 0; i < 4; i++)
        f.wheel[i].gap = 0;
    f.wheel[1].lifted = 1;
    f.wheel[1].gap = 0.0125;
    f.rcf = 3.5;
    f.rcf_min = 3.25;
    f.phi = 0.1;
    f.speed = 20.8333333;
    f.beta = NAN;
    g.rcf = 4.0;
    g.phi = 0.09;
    for (long j = 0; j < 3; j++) {
        f.t = 0.5 + j / 30.0;
        g.t = f.t;
        RR_CHECK(rr_frames_csv_row(c, j, j / 30.0, &f, j == 2 ? NULL : &g) == RR_OK);
    }
    RR_CHECK(rr_frames_csv_close(c, NULL) == RR_OK);
    FILE *fp = fopen(path, "r");
    RR_CHECK(fp != NULL);
    if (!fp)
        return;
    char line[2048];
    int n = 0, cols0 = 0;
    while (fgets(line, sizeof line, fp)) {
        int cols = 1;
        for (char *p = line; *p; p++)
            cols += *p == ',';
        if (n == 0) {
            cols0 = cols;
            RR_CHECK(!strncmp(line, "frame,t_video_s,t_s,speed_mps,", 30));
            RR_CHECK(strstr(line, ",ghost_rcf_m2ps2,") != NULL);
        } else {
            RR_CHECK(cols == cols0);
        }
        if (n == 2) {
            long j;
            double tv, t, sp;
            RR_CHECK(sscanf(line, "%ld,%lf,%lf,%lf", &j, &tv, &t, &sp) == 4);
            RR_CHECK(j == 1);
            RR_CHECK_NEAR(tv, 1 / 30.0, 1e-9, 0);
            RR_CHECK_NEAR(t, 0.5 + 1 / 30.0, 1e-9, 0);
            RR_CHECK_NEAR(sp, 20.8333333, 1e-7, 0);
            RR_CHECK(strstr(line, ",nan,") != NULL); /* beta */
            RR_CHECK(strstr(line, ",3.5,3.25,safe,safe,model,0,0,0,1,0,0,0,0.0125,0,0,") != NULL);
        }
        if (n == 3)
            RR_CHECK(strstr(line, ",nan,nan,nan,nan,unknown\n") != NULL);
        n++;
    }
    fclose(fp);
    RR_CHECK(cols0 == 29);
    RR_CHECK(n == 4);
}

/* key frames of the SUV fishhook (lift, two-wheel lift, RCF < 0) against its summary.json */
static double jnum(json_object *o, const char *k) {
    json_object *v;
    if (!json_object_object_get_ex(o, k, &v) || json_object_is_type(v, json_type_null))
        return NAN;
    return json_object_get_double(v);
}

static void test_keyframes_vs_summary(void) {
    const char *bd = getenv("RR_BUILD_DIR");
    char cmd[2048];
    snprintf(cmd, sizeof cmd,
             "%s/rollreplay simulate scenes/fishhook_suv.yaml -o '%s' --force --quiet",
             bd ? bd : ".", out_path("suv"));
    RR_CHECK(system(cmd) == 0);
    char tpath[1200], spath[1200];
    snprintf(tpath, sizeof tpath, "%s/trajectory.csv", out_path("suv"));
    snprintf(spath, sizeof spath, "%s/summary.json", out_path("suv"));
    rr_traj tr;
    rr_diag d;
    RR_CHECK(rr_traj_read(tpath, &tr, NULL, &d) == RR_OK);
    json_object *js = json_object_from_file(spath);
    RR_CHECK(js != NULL);
    if (!js || tr.nrows < 2)
        return;
    rr_view v;
    RR_CHECK(rr_view_init(&v, &tr, &d) == RR_OK);
    double out_dt = tr.col[RR_CH_t][1] - tr.col[RR_CH_t][0];
    rr_keyframe k[RR_KEY_COUNT];
    int n = rr_keyframes_find(&v, k);
    json_object *m = NULL, *ev = NULL;
    json_object_object_get_ex(js, "metrics", &m);
    json_object_object_get_ex(js, "events", &ev);
    const char *keys[RR_KEY_COUNT] = {"t_max_abs_phi_s", "t_first_lift_s",     "t_two_wheel_lift_s",
                                      "t_min_rcf_s",     "t_rcf_below_zero_s", "t_tipping_s",
                                      "t_rolled_over_s"};
    int expected = 0;
    for (int i = 0; i < RR_KEY_COUNT; i++)
        expected += !isnan(jnum(m, keys[i]));
    RR_CHECK_MSG(n == expected && n == 5, "%d key frames, summary has %d events", n, expected);
    for (int i = 0; i < n; i++) {
        double ts = jnum(m, keys[k[i].kind]);
        /* summary times are integration steps, key frames recorded rows: one row apart at most */
        RR_CHECK_MSG(fabs(k[i].t - ts) <= out_dt + 1e-9, "%s: %.4f vs summary %.4f",
                     rr_keyframe_name(k[i].kind), k[i].t, ts);
        if (i)
            RR_CHECK(k[i].t >= k[i - 1].t);
        if (k[i].kind == RR_KEY_PEAK_ROLL)
            RR_CHECK_NEAR(fabs(k[i].phi), jnum(m, "max_abs_phi_rad"), 0, 0.01);
        if (k[i].kind == RR_KEY_MIN_RCF)
            RR_CHECK_NEAR(k[i].rcf, jnum(m, "min_rcf"), 0.02, 0);
        if (k[i].kind == RR_KEY_RCF_NEGATIVE)
            RR_CHECK(k[i].rcf < 0);
    }
    /* the first lifted wheel and the two-wheel side match the summary's events */
    int first_wheel = 0;
    const char *side = "";
    for (size_t e = 0; ev && e < json_object_array_length(ev); e++) {
        json_object *x = json_object_array_get_idx(ev, e), *kind, *val;
        json_object_object_get_ex(x, "kind", &kind);
        const char *ks = json_object_get_string(kind);
        if (!first_wheel && !strcmp(ks, "wheel_lift") &&
            json_object_object_get_ex(x, "wheel", &val))
            first_wheel = json_object_get_int(val);
        if (!side[0] && !strcmp(ks, "two_wheel_lift") && json_object_object_get_ex(x, "side", &val))
            side = json_object_get_string(val);
    }
    for (int i = 0; i < n; i++) {
        if (k[i].kind == RR_KEY_FIRST_LIFT)
            RR_CHECK_MSG(k[i].wheel == first_wheel, "wheel %d vs %d", k[i].wheel, first_wheel);
        if (k[i].kind == RR_KEY_TWO_WHEEL_LIFT) {
            RR_CHECK(k[i].wheel == (!strcmp(side, "left") ? 1 : -1));
            RR_CHECK(k[i].gap >= 0.0508);
        }
    }
    char l1[160], l2[160];
    for (int i = 0; i < n; i++)
        if (k[i].kind == RR_KEY_TWO_WHEEL_LIFT) {
            rr_keyframe_caption(&k[i], l1, sizeof l1, l2, sizeof l2);
            RR_CHECK_MSG(strstr(l1, "two-wheel lift (right side)  t = 2.6") == l1, "%s", l1);
            RR_CHECK(strstr(l2, "roll ") == l2 && strstr(l2, " mm"));
        }
    /* the first lift is the instant the load reaches zero: "lift-off", never "gap 0 mm" */
    for (int i = 0; i < n; i++)
        if (k[i].kind == RR_KEY_FIRST_LIFT) {
            rr_keyframe_caption(&k[i], l1, sizeof l1, l2, sizeof l2);
            RR_CHECK_MSG(!strstr(l2, "gap 0 mm") && (k[i].gap >= 0.5e-3 || strstr(l2, "lift-off")),
                         "%s", l2);
        }

    /* the sheet: one flat colour per key frame, each thumbnail where the layout says */
    rr_image fr[RR_KEY_COUNT];
    for (int i = 0; i < n; i++) {
        rr_image_init(&fr[i], 320, 180);
        for (int p = 0; p < 320 * 180; p++) {
            fr[i].rgba[4 * p] = (uint8_t)(40 * i + 20);
            fr[i].rgba[4 * p + 1] = (uint8_t)(200 - 30 * i);
            fr[i].rgba[4 * p + 2] = 128;
            fr[i].rgba[4 * p + 3] = 255;
        }
    }
    rr_sheet_opts so;
    rr_sheet_opts_default(&so);
    so.tile_w = 160;
    so.title = "fishhook_suv";
    const char *sheet = out_path("keyframes.png");
    RR_CHECK(rr_sheet_write(sheet, k, fr, n, &so, &d) == RR_OK);
    rr_sheet_layout l;
    RR_CHECK(rr_sheet_layout_compute(n, 320, 180, &so, &l) == RR_OK);
    RR_CHECK(l.tile_h == 90 && l.cols == 3 && l.rows == 2);
    rr_image s;
    RR_CHECK(rr_png_read(sheet, &s, &d) == RR_OK);
    RR_CHECK(s.w == l.sheet_w && s.h == l.sheet_h);
    for (int i = 0; i < n; i++) {
        const uint8_t *c = s.rgba + (size_t)(l.y[i] + 45) * s.stride + 4 * (size_t)(l.x[i] + 80);
        RR_CHECK_MSG(abs(c[0] - (40 * i + 20)) <= 1 && abs(c[1] - (200 - 30 * i)) <= 1,
                     "thumb %d: %d %d %d", i, c[0], c[1], c[2]);
        /* caption text: bright pixels in the band below the thumbnail */
        int bright = 0;
        for (int y = l.y[i] + l.tile_h; y < l.y[i] + l.tile_h + l.caption_h; y++)
            for (int x = l.x[i]; x < l.x[i] + l.tile_w; x++)
                bright += s.rgba[(size_t)y * s.stride + 4 * (size_t)x] > 180;
        RR_CHECK_MSG(bright > 100, "caption %d: %d bright pixels", i, bright);
    }
    rr_image_free(&s);
    for (int i = 0; i < n; i++)
        rr_image_free(&fr[i]);
    json_object_put(js);
    rr_view_free(&v);
    rr_traj_free(&tr);
}

static void test_grid_compose(void) {
    rr_grid_layout l;
    RR_CHECK(rr_grid_layout_compute(3, 2, 161, 90, &l) == RR_OK);
    RR_CHECK(l.cols == 2 && l.rows == 2 && l.width % 2 == 0 && l.height % 2 == 0);
    RR_CHECK(rr_grid_layout_compute(0, 2, 160, 90, &l) == RR_EINVAL);
    RR_CHECK(rr_grid_layout_compute(3, 2, 160, 90, &l) == RR_OK);
    rr_image tiles[3], out;
    static const uint8_t col[3][3] = {{220, 30, 30}, {30, 200, 40}, {40, 60, 230}};
    for (int i = 0; i < 3; i++) {
        rr_image_init(&tiles[i], 160, 90);
        for (int p = 0; p < 160 * 90; p++)
            memcpy(tiles[i].rgba + 4 * p, col[i], 3), tiles[i].rgba[4 * p + 3] = 255;
    }
    rr_image_init(&out, l.width, l.height);
    rr_grid *g = NULL;
    RR_CHECK(rr_grid_create(&g, &l) == RR_OK);
    const char *labels[3] = {"Ks x0.6", "Ks x1.0", "Ks x1.4"};
    RR_CHECK(rr_grid_compose(g, tiles, labels, 1.5, 0.0, 6.0, &out) == RR_OK);
    for (int i = 0; i < 3; i++) {
        int x, y;
        rr_grid_tile_origin(&l, i, &x, &y);
        RR_CHECK(x == 2 + (i % 2) * 162);
        /* every pixel of the tile copied exactly */
        int bad = 0;
        for (int yy = 0; yy < 90; yy++)
            for (int xx = 0; xx < 160; xx++)
                bad += memcmp(out.rgba + (size_t)(y + yy) * out.stride + 4 * (size_t)(x + xx),
                              col[i], 3) != 0;
        RR_CHECK_MSG(bad == 0, "tile %d: %d pixels differ", i, bad);
        int bright = 0;
        for (int yy = y - l.label_h; yy < y; yy++)
            for (int xx = x; xx < x + 160; xx++)
                bright += out.rgba[(size_t)yy * out.stride + 4 * (size_t)xx + 1] > 180;
        RR_CHECK_MSG(bright > 30, "label %d: %d bright pixels", i, bright);
    }
    /* time bar: orange up to a quarter of the track, grey after it */
    int yb = l.height - l.bar_h + l.bar_h / 2;
    int orange_end = 0;
    for (int x = 0; x < l.width; x++) {
        const uint8_t *p = out.rgba + (size_t)yb * out.stride + 4 * (size_t)x;
        if (p[0] > 200 && p[1] > 100 && p[1] < 180 && p[2] < 60)
            orange_end = x;
    }
    RR_CHECK_MSG(orange_end > 20 && orange_end < l.width / 3, "orange to x = %d", orange_end);
    RR_CHECK(rr_grid_compose(g, tiles, labels, 6.0, 0.0, 6.0, &out) == RR_OK);
    int orange_full = 0;
    for (int x = 0; x < l.width; x++) {
        const uint8_t *p = out.rgba + (size_t)yb * out.stride + 4 * (size_t)x;
        if (p[0] > 200 && p[1] > 100 && p[1] < 180 && p[2] < 60)
            orange_full = x;
    }
    RR_CHECK(orange_full > 3 * orange_end);
    rr_image bad = {0};
    rr_image_init(&bad, 10, 10);
    RR_CHECK(rr_grid_compose(g, tiles, labels, 0, 0, 1, &bad) == RR_EINVAL);
    rr_image_free(&bad);
    rr_grid_destroy(g);
    for (int i = 0; i < 3; i++)
        rr_image_free(&tiles[i]);
    rr_image_free(&out);
}

int main(void) {
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(outdir, sizeof outdir, "%s/test_video", bd ? bd : ".");
    rr_mkdirs(outdir, NULL);
    RR_RUN(test_format);
    RR_RUN(test_mp4);
    RR_RUN(test_odd_size_and_formats);
    RR_RUN(test_missing_ffmpeg);
    RR_RUN(test_failing_ffmpeg);
    RR_RUN(test_abort);
    RR_RUN(test_frames_csv);
    RR_RUN(test_keyframes_vs_summary);
    RR_RUN(test_grid_compose);
    rr_video_release_fonts();
    return RR_TEST_RESULT();
}
