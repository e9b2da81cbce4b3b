/* test_render_cli.c - "rollreplay render" end to end at 320x180: a partial-columns trajectory
 * renders (and frames.json says what was missing), existing frames are refused without --force,
 * two renders give byte-identical frames, --lod is recorded, checked and refused on resume when
 * it changed, a missing or unreadable mesh is exit status 2.
 * argv[1] is the rollreplay executable. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "rr_test.h"

static const char *exe;
static char dir[1024];

static int run(const char *args) {
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' render %s --size 320x180 --quiet 2>/dev/null", exe, args);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static long file_size(const char *p) {
    struct stat s;
    return stat(p, &s) == 0 ? (long)s.st_size : -1;
}

static char *slurp(const char *p, long *n) {
    FILE *f = fopen(p, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)*n + 1);
    if (b && fread(b, 1, (size_t)*n, f) != (size_t)*n) {
        free(b);
        b = NULL;
    }
    if (b)
        b[*n] = '\0';
    fclose(f);
    return b;
}

/* frames 0..n-1 of the runs a and b (directories in dir) are the same bytes */
static int same_frames(const char *a, const char *b, int n) {
    int same = 1;
    for (int j = 0; j < n; j++) {
        char pa[1300], pb[1300];
        snprintf(pa, sizeof pa, "%s/%s/frames/frame_%06d.png", dir, a, j);
        snprintf(pb, sizeof pb, "%s/%s/frames/frame_%06d.png", dir, b, j);
        long na = 0, nb = 0;
        char *ba = slurp(pa, &na), *bb = slurp(pb, &nb);
        same = same && ba && bb && na == nb && memcmp(ba, bb, (size_t)na) == 0;
        free(ba);
        free(bb);
    }
    return same;
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: test_render_cli ROLLREPLAY\n");
        return 2;
    }
    exe = argv[1];
    const char *b = getenv("RR_BUILD_DIR");
    snprintf(dir, sizeof dir, "%s/test_render_cli", b ? b : ".");
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
    RR_CHECK(system(cmd) == 0);
    /* a trajectory from elsewhere: time, yaw rate and roll only, 0.5 s */
    char csv[1200];
    snprintf(csv, sizeof csv, "%s/partial.csv", dir);
    FILE *f = fopen(csv, "w");
    fprintf(f, "# u0 = 20\nt_s,r_radps,phi_rad\n");
    for (int i = 0; i <= 50; i++)
        fprintf(f, "%.2f,%.4f,%.4f\n", 0.01 * i, 0.02 * i, 0.002 * i);
    fclose(f);

    char args[6000], frame0[1300], json[1300];
    snprintf(args, sizeof args, "'%s' -o '%s/a' --fps 10 --time 0:0.2", csv, dir);
    RR_CHECK(run(args) == 0);
    snprintf(frame0, sizeof frame0, "%s/a/frames/frame_000000.png", dir);
    RR_CHECK(file_size(frame0) > 1000);
    snprintf(frame0, sizeof frame0, "%s/a/frames/frame_000002.png", dir);
    RR_CHECK(file_size(frame0) > 1000);
    snprintf(frame0, sizeof frame0, "%s/a/frames/frame_000003.png", dir);
    RR_CHECK(file_size(frame0) == -1); /* 0, 0.1, 0.2 s: three frames */
    snprintf(json, sizeof json, "%s/a/frames.json", dir);
    long n = 0;
    char *js = slurp(json, &n);
    RR_CHECK(js != NULL);
    if (js) {
        RR_CHECK(strstr(js, "\"count\": 3") != NULL);
        RR_CHECK(strstr(js, "\"GL_RENDERER\": \"llvmpipe") != NULL);
        RR_CHECK(strstr(js, "\"trajectory_sha256\"") != NULL);
        RR_CHECK(strstr(js, "\"rcf\"") != NULL); /* listed as missing */
        const char *der = strstr(js, "\"channels_derived\"");
        RR_CHECK(der && strstr(der, "\"x\"") && strstr(der, "\"y\"") && strstr(der, "\"psi\""));
        free(js);
    }
    /* existing frames: refused without --force */
    RR_CHECK(run(args) == 2);
    /* same inputs, second directory: same bytes */
    snprintf(args, sizeof args, "'%s' -o '%s/b' --fps 10 --time 0:0.2", csv, dir);
    RR_CHECK(run(args) == 0);
    RR_CHECK(same_frames("a", "b", 3));
    /* --force with fewer frames: overwritten, and the stale ones removed */
    snprintf(args, sizeof args, "'%s' -o '%s/a' --fps 5 --time 0:0.2 --force", csv, dir);
    RR_CHECK(run(args) == 0);
    snprintf(frame0, sizeof frame0, "%s/a/frames/frame_000002.png", dir);
    RR_CHECK(file_size(frame0) == -1);
    /* --lod: recorded in frames.json, 0 draws every triangle (other bytes than the default's
     * level of detail would be allowed, the same bytes twice are required), out of range is
     * refused, and a resume with another bound is refused by name */
    snprintf(args, sizeof args, "'%s' -o '%s/l0' --fps 10 --time 0:0.2 --lod 0", csv, dir);
    RR_CHECK(run(args) == 0);
    snprintf(json, sizeof json, "%s/l0/frames.json", dir);
    js = slurp(json, &n);
    RR_CHECK(js && strstr(js, "\"lod_px\": 0.0") != NULL);
    free(js);
    snprintf(json, sizeof json, "%s/a/frames.json", dir);
    js = slurp(json, &n);
    RR_CHECK(js && strstr(js, "\"lod_px\": 0.5") != NULL);
    free(js);
    snprintf(args, sizeof args, "'%s' -o '%s/l1' --fps 10 --time 0:0.2 --lod 0", csv, dir);
    RR_CHECK(run(args) == 0);
    RR_CHECK(same_frames("l0", "l1", 3));
    snprintf(args, sizeof args, "'%s' -o '%s/l2' --lod -1", csv, dir);
    RR_CHECK(run(args) == 2);
    snprintf(args, sizeof args, "'%s' -o '%s/l2' --lod 0.5px", csv, dir);
    RR_CHECK(run(args) == 2);
    snprintf(cmd, sizeof cmd,
             "'%s' render '%s' -o '%s/l0' --fps 10 --time 0:0.2 --size 320x180 --quiet --resume "
             "2>&1 | grep -q 'options.lod_px 0.5 (was 0.0)'",
             exe, csv, dir);
    RR_CHECK(system(cmd) == 0);
    /* meshes: missing file, unreadable file */
    snprintf(args, sizeof args, "'%s' -o '%s/c' --body-mesh '%s/nope.gltf'", csv, dir, dir);
    RR_CHECK(run(args) == 2);
    snprintf(args, sizeof args, "'%s' -o '%s/c' --wheel-mesh '%s'", csv, dir, csv);
    RR_CHECK(run(args) == 2);
    snprintf(frame0, sizeof frame0, "%s/c/frames/frame_000000.png", dir);
    RR_CHECK(file_size(frame0) == -1);
    return RR_TEST_RESULT();
}
