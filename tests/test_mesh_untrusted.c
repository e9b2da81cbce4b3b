/* test_mesh_untrusted.c - mesh files are untrusted input (issue 14): through "rollreplay render",
 * the models that crashed assimp (RAW/WithColor.raw, RAW/WithTexture.raw: SIGSEGV;
 * OpenGEX/camera.ogex, OpenGEX/collada.ogex: SIGABRT) exit 2 naming the file, as a body mesh, a
 * wheel mesh and a scene's render.body_mesh; invalid/OutOfMemory.off (12 GB without a limit)
 * exits 2 naming the address-space limit with the command's peak memory bounded; a FIFO as a mesh
 * (an import that blocks) is stopped at the wall-clock limit; a file whose import takes CPU
 * seconds (an OBJ written here: one face of 32767 vertices) runs into --mesh-cpu (SIGXCPU).
 * Copies of the small files are in tests/data/mesh/untrusted (BSD-3, see its README); collada.ogex
 * comes from Debian's assimp-testmodels when installed (else that check is skipped and says so).
 *
 * "test_mesh_untrusted sweep DIR" (ctest test_mesh_sweep, label slow): every file under DIR
 * (assimp-testmodels) through rr_mesh_load as a body and as a wheel: each must load or be a clean
 * error; no importer may die on a signal or run past the CPU or wall-clock limit (refusals at
 * the memory limit are counted: invalid/OutOfMemory.off is meant to reach it). Exit 77 (skipped)
 * when DIR is absent. argv[1]: rollreplay (first mode). */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_view.h"
#include "rr_test.h"

#define PKG_MODELS "/usr/share/assimp/models"

static const char *exe;
static char dir[400], traj[600];

typedef struct run_result {
    int status;     /* exit status, or 128 + signal */
    long maxrss_kb; /* the command's peak RSS, its children included */
    double wall_s;
    char err[8192]; /* stderr */
} run_result;

/* runs rollreplay with args (NULL-terminated), stdout to /dev/null, stderr captured */
static void run(run_result *r, const char *const *args) {
    char errpath[700];
    snprintf(errpath, sizeof errpath, "%s/stderr.txt", dir);
    memset(r, 0, sizeof *r);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    pid_t pid = fork();
    if (pid == 0) {
        int e = open(errpath, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int n = open("/dev/null", O_WRONLY);
        if (e < 0 || n < 0)
            _exit(127);
        dup2(n, 1);
        dup2(e, 2);
        const char *argv[64];
        int k = 0;
        argv[k++] = exe;
        for (int i = 0; args[i] && k < 63; i++)
            argv[k++] = args[i];
        argv[k] = NULL;
        execv(exe, (char *const *)argv);
        _exit(127);
    }
    int ws = 0;
    struct rusage ru;
    memset(&ru, 0, sizeof ru);
    while (wait4(pid, &ws, 0, &ru) < 0 && errno == EINTR)
        ;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    r->wall_s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    r->status = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
    r->maxrss_kb = ru.ru_maxrss;
    FILE *f = fopen(errpath, "r");
    if (f) {
        size_t n = fread(r->err, 1, sizeof r->err - 1, f);
        r->err[n] = '\0';
        fclose(f);
    }
}

static int exists(const char *p) {
    struct stat st;
    return stat(p, &st) == 0;
}

/* render the tiny trajectory with extra options; fresh output dir each time */
static void render_with(run_result *r, const char *opt, const char *val, const char *opt2,
                        const char *val2) {
    char out[700];
    snprintf(out, sizeof out, "%s/out", dir);
    char cmd[800];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    RR_CHECK(system(cmd) == 0);
    const char *args[] = {"render",         traj, "-o", out,  "--size", "64x36", "--quiet",
                          "--no-keyframes", opt,  val,  opt2, val2,     NULL};
    run(r, args);
}

static void expect_refused(const char *what, const run_result *r, const char *file,
                           const char *text, long max_kb) {
    RR_CHECK_MSG(r->status == 2, "%s: exit %d, expected 2; stderr: %s", what, r->status, r->err);
    RR_CHECK_MSG(strstr(r->err, file) != NULL, "%s: stderr does not name %s: %s", what, file,
                 r->err);
    RR_CHECK_MSG(!text || strstr(r->err, text) != NULL, "%s: stderr lacks '%s': %s", what, text,
                 r->err);
    RR_CHECK_MSG(r->maxrss_kb < max_kb, "%s: peak RSS %ld KiB, bound %ld KiB", what, r->maxrss_kb,
                 max_kb);
    fprintf(stderr, "  %s: exit %d, %.2f s, peak %ld KiB: %s", what, r->status, r->wall_s,
            r->maxrss_kb, r->err);
}

static void test_crashers(void) {
    static const char *const files[] = {"WithColor.raw", "WithTexture.raw", "camera.ogex"};
    run_result r;
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char rel[256];
        snprintf(rel, sizeof rel, "tests/data/mesh/untrusted/%s", files[i]);
        const char *p = rr_test_src(rel);
        render_with(&r, "--body-mesh", p, NULL, NULL);
        expect_refused(files[i], &r, files[i], "body mesh", 1L << 20);
        render_with(&r, "--wheel-mesh", p, NULL, NULL);
        expect_refused(files[i], &r, files[i], "wheel mesh", 1L << 20);
    }
    /* as the scene's render.body_mesh */
    char scene[700];
    snprintf(scene, sizeof scene, "%s/crash_scene.yaml", dir);
    FILE *f = fopen(scene, "w");
    RR_CHECK(f != NULL);
    if (f) {
        fprintf(f, "tyre: %s\nrender:\n  body_mesh: %s\n",
                rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"),
                rr_test_src("tests/data/mesh/untrusted/WithColor.raw"));
        fclose(f);
    }
    render_with(&r, "--scene", scene, NULL, NULL);
    expect_refused("scene render.body_mesh", &r, "WithColor.raw", "body mesh", 1L << 20);
    if (exists(PKG_MODELS "/OpenGEX/collada.ogex")) {
        render_with(&r, "--body-mesh", PKG_MODELS "/OpenGEX/collada.ogex", NULL, NULL);
        expect_refused("collada.ogex", &r, "collada.ogex", "body mesh", 1L << 20);
    } else {
        fprintf(stderr, "  skipped: OpenGEX/collada.ogex (assimp-testmodels not installed)\n");
    }
}

static void test_out_of_memory(void) {
    const char *p = rr_test_src("tests/data/mesh/untrusted/OutOfMemory.off");
    run_result r;
    /* 256 MiB for the import: the command's peak stays well under the parent plus that */
    render_with(&r, "--body-mesh", p, "--mesh-memory", "256");
    expect_refused("OutOfMemory.off, 256 MiB", &r, "OutOfMemory.off", "address-space limit",
                   600L * 1024);
    RR_CHECK(strstr(r.err, "256 MiB") != NULL);
    /* the default limit (2048 MiB) */
    render_with(&r, "--body-mesh", p, NULL, NULL);
    expect_refused("OutOfMemory.off, default", &r, "OutOfMemory.off", "address-space limit",
                   2600L * 1024);
}

static void test_wall_limit(void) {
    char fifo[700];
    snprintf(fifo, sizeof fifo, "%s/blocks.obj", dir);
    unlink(fifo);
    RR_CHECK(mkfifo(fifo, 0600) == 0);
    run_result r;
    render_with(&r, "--body-mesh", fifo, "--mesh-cpu", "1");
    expect_refused("FIFO as a mesh", &r, "blocks.obj", "wall-clock limit", 1L << 20);
    RR_CHECK_MSG(r.wall_s < 40, "took %.1f s", r.wall_s);
    unlink(fifo);
}

/* A CPU-bound import from a 0.9 MB file written here: one OBJ face of 32767 vertices (assimp's
 * limit) on a wavy loop, which assimp's triangulation takes ~7.5 CPU s over (measured on the
 * 2-core EPYC VM; O(n^2) ear clipping). SuzanneSubdiv_252.blend, used before, imports in under
 * 1 CPU s on a fast machine and then rendered (exit 0): the limit was not tested there. */
static void test_cpu_limit(void) {
    char obj[700];
    snprintf(obj, sizeof obj, "%s/one_face_32767.obj", dir);
    FILE *f = fopen(obj, "w");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    const int n = 32767;
    for (int i = 0; i < n; i++) {
        double a = 2.0 * M_PI * i / n, r = 1.0 + 0.3 * cos(7.0 * a);
        fprintf(f, "v %.6f %.6f 0\n", r * cos(a), r * sin(a));
    }
    fputs("f", f);
    for (int i = 1; i <= n; i++)
        fprintf(f, " %d", i);
    fputs("\n", f);
    RR_CHECK(fclose(f) == 0);
    run_result r;
    render_with(&r, "--body-mesh", obj, "--mesh-cpu", "1");
    expect_refused("one OBJ face of 32767 vertices, 1 CPU s", &r, "one_face_32767.obj",
                   "CPU time limit", 1L << 20);
    RR_CHECK(strstr(r.err, "SIGXCPU") != NULL || strstr(r.err, "SIGKILL") != NULL);
}

/* the control: the default meshes still render through the child */
static void test_default_renders(void) {
    run_result r;
    render_with(&r, "--mesh-cpu", "60", NULL, NULL);
    RR_CHECK_MSG(r.status == 0, "default meshes: exit %d: %s", r.status, r.err);
}

/* ---------------------------------------------------------------- sweep */
typedef struct sweep_counts {
    int files, loaded, refused, signals, timeouts, memory;
} sweep_counts;

static void sweep_file(const char *path, rr_mesh_role role, const rr_view_vehicle *vv,
                       sweep_counts *c) {
    rr_mesh_opts mo;
    rr_mesh_opts_default(&mo);
    mo.import_mem_mib = 1024;
    mo.import_cpu_s = 30;
    rr_mesh m;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_mesh_load(&m, path, role, vv, &mo, NULL, &d);
    if (st == RR_OK) {
        c->loaded++;
        rr_mesh_free(&m);
        return;
    }
    char msg[2048];
    rr_diag_format(&d, msg, sizeof msg);
    c->refused++;
    if (strstr(msg, "a crash of the importer") || strstr(msg, "gave no result")) {
        c->signals++;
        fprintf(stderr, "SIGNAL %s\n", msg);
    } else if (strstr(msg, "time limit") || strstr(msg, "wall-clock")) {
        c->timeouts++;
        fprintf(stderr, "TIMEOUT %s\n", msg);
    } else if (strstr(msg, "address-space limit")) {
        c->memory++; /* refused at the limit, as meant (invalid/OutOfMemory.off) */
        fprintf(stderr, "memory limit: %s\n", msg);
    }
}

static int cmp_str(const void *a, const void *b) {
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void collect(const char *root, char ***list, int *n, int *cap) {
    DIR *dp = opendir(root);
    if (!dp)
        return;
    struct dirent *e;
    while ((e = readdir(dp))) {
        if (e->d_name[0] == '.')
            continue;
        char p[2048];
        snprintf(p, sizeof p, "%s/%s", root, e->d_name);
        struct stat st;
        if (lstat(p, &st) != 0)
            continue;
        if (S_ISDIR(st.st_mode))
            collect(p, list, n, cap);
        else if (S_ISREG(st.st_mode)) {
            if (*n == *cap) {
                *cap = *cap ? 2 * *cap : 256;
                *list = realloc(*list, (size_t)*cap * sizeof **list);
            }
            (*list)[(*n)++] = strdup(p);
        }
    }
    closedir(dp);
}

static int sweep(const char *root) {
    struct stat st;
    if (stat(root, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "skipped: %s is absent (Debian package assimp-testmodels)\n", root);
        return 77;
    }
    char **list = NULL;
    int n = 0, cap = 0;
    collect(root, &list, &n, &cap);
    qsort(list, (size_t)n, sizeof *list, cmp_str);
    rr_view_vehicle vv;
    memset(&vv, 0, sizeof vv);
    vv.a = 1.253;
    vv.b = 1.508;
    vv.tf = vv.tr = 0.76;
    vv.tyre_radius = 0.3135;
    vv.body_length = 1.62 * (vv.a + vv.b);
    vv.ground_clearance = 0.14;
    sweep_counts body = {0}, wheel = {0};
    double t0 = rr_clock_s();
    for (int i = 0; i < n; i++) {
        body.files++;
        wheel.files++;
        sweep_file(list[i], RR_MESH_BODY, &vv, &body);
        sweep_file(list[i], RR_MESH_WHEEL, &vv, &wheel);
        free(list[i]);
    }
    free(list);
    fprintf(stderr, "sweep of %s in %.1f s:\n", root, rr_clock_s() - t0);
    const sweep_counts *cs[2] = {&body, &wheel};
    for (int k = 0; k < 2; k++)
        fprintf(stderr,
                "  %s: %d files, %d loaded, %d refused (%d at the memory limit), %d signals, "
                "%d timeouts\n",
                k ? "wheel" : "body ", cs[k]->files, cs[k]->loaded, cs[k]->refused, cs[k]->memory,
                cs[k]->signals, cs[k]->timeouts);
    RR_CHECK(body.files > 0);
    RR_CHECK(body.loaded > 0);
    RR_CHECK(body.signals == 0 && wheel.signals == 0);
    RR_CHECK(body.timeouts == 0 && wheel.timeouts == 0);
    return RR_TEST_RESULT();
}

int main(int argc, char **argv) {
    if (argc >= 3 && !strcmp(argv[1], "sweep"))
        return sweep(argv[2]);
    if (argc < 2) {
        fprintf(stderr, "usage: test_mesh_untrusted ROLLREPLAY | sweep DIR\n");
        return 2;
    }
    exe = argv[1];
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(dir, sizeof dir, "%s/test_mesh_untrusted", bd ? bd : ".");
    char cmd[1000];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
    if (system(cmd) != 0)
        return 1;
    snprintf(traj, sizeof traj, "%s/traj.csv", dir);
    FILE *f = fopen(traj, "w");
    if (!f)
        return 1;
    fprintf(f, "t_s,phi_rad\n0,0\n0.05,0.01\n");
    fclose(f);
    RR_RUN(test_default_renders);
    RR_RUN(test_crashers);
    RR_RUN(test_out_of_memory);
    RR_RUN(test_wall_limit);
    RR_RUN(test_cpu_limit);
    return RR_TEST_RESULT();
}
