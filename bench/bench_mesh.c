/* bench_mesh.c - frame time at 1280x720 for body meshes of growing size, with and without the
 * load-time simplification (issue 13): the default body (10188 triangles), the default body with
 * every triangle split 2 x 2 (40752, "41k") and 5 x 5 (254700, "over 200k"), each drawn full and
 * simplified to the budget (default: the library's, rr_mesh_opts_default). Meshes are generated
 * into --out (OBJ with the default materials, and without them for the silhouette check). Prints
 * load and draw times (median over the frames, best of --repeat interleaved rounds), whether the
 * body's back faces are culled, the ratio to the default body, and how far the simplified
 * silhouette moved at 720p (mean distance in pixels). Not a test: run from the source root:
 *   build/bench/bench_mesh [--frames 20] [--repeat 1] [--budget N] [--out build/bench_mesh] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_view.h"

typedef struct obj {
    int nv, nt, nmat;
    float *v;
    int *f, *mat;
    char mats[16][32];
} obj;

static int read_obj(const char *path, obj *m) {
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    memset(m, 0, sizeof *m);
    m->v = malloc(400000 * sizeof(float));
    m->f = malloc(300000 * sizeof(int));
    m->mat = malloc(100000 * sizeof(int));
    char line[512];
    int cur = 0;
    while (fgets(line, sizeof line, f)) {
        if (!strncmp(line, "v ", 2) && m->nv < 130000) {
            float *p = m->v + 3 * m->nv++;
            if (sscanf(line + 2, "%f %f %f", &p[0], &p[1], &p[2]) != 3)
                m->nv--;
        } else if (!strncmp(line, "usemtl ", 7)) {
            char name[32] = "";
            if (sscanf(line + 7, "%31s", name) != 1)
                continue;
            cur = -1;
            for (int i = 0; i < m->nmat; i++)
                if (!strcmp(m->mats[i], name))
                    cur = i;
            if (cur < 0 && m->nmat < 16) {
                snprintf(m->mats[m->nmat], sizeof m->mats[0], "%s", name);
                cur = m->nmat++;
            }
        } else if (!strncmp(line, "f ", 2) && m->nt < 100000) {
            int a, b, c;
            if (sscanf(line + 2, "%d%*[^ ] %d%*[^ ] %d", &a, &b, &c) == 3) {
                int *t = m->f + 3 * m->nt;
                t[0] = a - 1, t[1] = b - 1, t[2] = c - 1;
                m->mat[m->nt++] = cur;
            }
        }
    }
    fclose(f);
    return m->nt > 0;
}

/* every triangle split n x n (flat: the normals are made per face at load) */
static long write_split(const obj *m, int n, const char *path, int materials) {
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    if (materials)
        fprintf(f, "mtllib sedan_body.mtl\n");
    long nv = 0, nt = 0;
    int cur = -2;
    for (int t = 0; t < m->nt; t++) {
        const float *c[3] = {m->v + 3 * m->f[3 * t], m->v + 3 * m->f[3 * t + 1],
                             m->v + 3 * m->f[3 * t + 2]};
        if (materials && m->mat[t] != cur) {
            cur = m->mat[t];
            fprintf(f, "usemtl %s\n", m->mats[cur]);
        }
        /* the (n+1)(n+2)/2 lattice points of this triangle */
        long base = nv;
        for (int i = 0; i <= n; i++)
            for (int j = 0; j <= n - i; j++) {
                double u = (double)i / n, w = (double)j / n;
                fprintf(f, "v %.6f %.6f %.6f\n",
                        c[0][0] + u * (c[1][0] - c[0][0]) + w * (c[2][0] - c[0][0]),
                        c[0][1] + u * (c[1][1] - c[0][1]) + w * (c[2][1] - c[0][1]),
                        c[0][2] + u * (c[1][2] - c[0][2]) + w * (c[2][2] - c[0][2]));
                nv++;
            }
#define L(i, j) (base + (long)(i) * (n + 1) - (long)(i) * ((i)-1) / 2 + (j) + 1)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n - i; j++) {
                fprintf(f, "f %ld %ld %ld\n", L(i, j), L(i + 1, j), L(i, j + 1));
                nt++;
                if (j < n - i - 1) {
                    fprintf(f, "f %ld %ld %ld\n", L(i + 1, j), L(i + 1, j + 1), L(i, j + 1));
                    nt++;
                }
            }
#undef L
    }
    fclose(f);
    return nt;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

typedef struct result {
    double load_ms, frame_ms;
    int drawn, file, culled;
} result;

/* one renderer for body at budget: load time, median frame time; img (nullable) gets frame 0 */
static int bench(const rr_view *v, const char *body, int budget, const float *color, int shadows,
                 int frames, result *res, rr_image *img0) {
    rr_render_opts o;
    rr_render_opts_default(&o);
    o.body_mesh = body;
    o.mesh.max_triangles = budget;
    o.shadows = shadows;
    if (color) {
        o.mesh.body_color_set = 1;
        memcpy(o.mesh.body_color, color, sizeof o.mesh.body_color);
    }
    rr_renderer *r = NULL;
    rr_diag d;
    double t0 = rr_clock_ms();
    int st = rr_renderer_create(&r, &o, v, &d);
    if (st) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "bench_mesh: %s\n", buf);
        return st;
    }
    res->load_ms = rr_clock_ms() - t0;
    res->drawn = rr_renderer_info(r)->body_report.triangles_drawn;
    res->file = rr_renderer_info(r)->body_report.triangles_file;
    res->culled = rr_renderer_info(r)->body_report.culled;
    rr_image img;
    rr_image_init(&img, o.width, o.height);
    rr_frame *fr = malloc(sizeof *fr);
    double *ms = malloc((size_t)frames * sizeof *ms);
    for (int j = -2; j < frames && st == RR_OK; j++) { /* two warm-up frames */
        rr_view_frame(v, v->t0 + (v->t1 - v->t0) * (j < 0 ? 0 : j) / frames, fr);
        double a = rr_clock_ms();
        st = rr_render_frame(r, fr, &img, NULL);
        if (j >= 0)
            ms[j] = rr_clock_ms() - a;
        if (j == 0 && img0 && rr_image_init(img0, img.w, img.h) == RR_OK)
            for (int y = 0; y < img.h; y++)
                memcpy(img0->rgba + y * img0->stride, img.rgba + y * img.stride, 4 * (size_t)img.w);
    }
    qsort(ms, (size_t)frames, sizeof *ms, cmp_double);
    res->frame_ms = 0.5 * (ms[(frames - 1) / 2] + ms[frames / 2]);
    free(ms);
    free(fr);
    rr_image_free(&img);
    rr_renderer_destroy(r);
    return st;
}

static int magenta(const unsigned char *p) { return p[0] > 150 && p[1] < 90 && p[2] > 150; }

/* the body drawn magenta (no materials, no shadows), full and simplified: the differing body
 * pixels over the full one's outline length, i.e. the mean distance the silhouette moved */
static double silhouette_px(const rr_image *a, const rr_image *s) {
    long xor_px = 0, edge = 0;
    for (int y = 1; y < a->h - 1; y++)
        for (int x = 1; x < a->w - 1; x++) {
            const unsigned char *pa = a->rgba + y * a->stride + 4 * x;
            int ma = magenta(pa), ms = magenta(s->rgba + y * s->stride + 4 * x);
            xor_px += ma != ms;
            if (ma && !(magenta(pa + 4) && magenta(pa - 4) && magenta(pa + a->stride) &&
                        magenta(pa - a->stride)))
                edge++;
        }
    return edge > 0 ? (double)xor_px / (double)edge : -1.0;
}

int main(int argc, char **argv) {
    int frames = 20, repeat = 1;
    rr_mesh_opts mdef;
    rr_mesh_opts_default(&mdef);
    int budget = mdef.max_triangles;
    const char *out = "build/bench_mesh";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--repeat") && i + 1 < argc)
            repeat = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--budget") && i + 1 < argc)
            budget = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else {
            fprintf(stderr, "usage: bench_mesh [--frames N] [--repeat R] [--budget TRIANGLES] "
                            "[--out DIR]\n");
            return 2;
        }
    }
    if (frames < 3)
        frames = 3;
    if (repeat < 1)
        repeat = 1;
    if (budget < 1) {
        fprintf(stderr, "bench_mesh: --budget: expected a triangle count >= 1\n");
        return 2;
    }
    char src[1100], path41[1200], path200[1200], plain41[1200], plain200[1200], cmd[4096];
    if (rr_render_find_asset("vehicle/sedan_body.obj", src, sizeof src) != RR_OK)
        return 2;
    mkdir(out, 0755);
    snprintf(cmd, sizeof cmd, "cp \"$(dirname '%.1000s')/sedan_body.mtl\" '%s/'", src, out);
    if (system(cmd) != 0)
        return 2;
    obj m;
    if (!read_obj(src, &m))
        return 2;
    snprintf(path41, sizeof path41, "%s/body_41k.obj", out);
    snprintf(path200, sizeof path200, "%s/body_255k.obj", out);
    snprintf(plain41, sizeof plain41, "%s/body_41k_plain.obj", out);
    snprintf(plain200, sizeof plain200, "%s/body_255k_plain.obj", out);
    long n41 = write_split(&m, 2, path41, 1), n200 = write_split(&m, 5, path200, 1);
    if (write_split(&m, 2, plain41, 0) != n41 || write_split(&m, 5, plain200, 0) != n200)
        return 2;
    fprintf(stderr, "bench_mesh: %ld and %ld triangle bodies in %s\n", n41, n200, out);
    /* a drive with some roll and yaw: the view of a partial trajectory */
    rr_traj tr;
    rr_traj_init_empty(&tr);
    rr_traj_add_channel(&tr, RR_CH_t);
    rr_traj_add_channel(&tr, RR_CH_phi);
    rr_traj_add_channel(&tr, RR_CH_r);
    rr_traj_reserve(&tr, 64);
    for (int i = 0; i < 51; i++) {
        double row[RR_TRAJ_NCH];
        row[RR_CH_t] = 0.02 * i;
        row[RR_CH_phi] = 0.1 * i / 50.0;
        row[RR_CH_r] = 0.3 * i / 50.0;
        rr_traj_append(&tr, row);
    }
    rr_traj_meta_set(&tr, "u0", "20.8333333");
    rr_traj_derive_missing(&tr, 0.0, NULL);
    rr_view v;
    if (rr_view_init(&v, &tr, NULL) != RR_OK)
        return 2;
    struct {
        const char *name, *path;
        int budget;
    } cfg[] = {{"default body", NULL, 0},
               {"41k body, full", path41, 0},
               {"41k body, simplified", path41, budget},
               {"255k body, full", path200, 0},
               {"255k body, simplified", path200, budget}};
    enum { NCFG = sizeof cfg / sizeof cfg[0] };
    result best[NCFG];
    char defpath[1200];
    if (rr_render_find_asset("vehicle/sedan_body.gltf", defpath, sizeof defpath))
        return 2;
    /* the configurations in turn, repeat times over: the best median of each (a shared machine
     * slows whichever runs when it is busy; interleaving spreads that over all of them) */
    for (int rep = 0; rep < repeat; rep++)
        for (int k = 0; k < NCFG; k++) {
            result r;
            if (bench(&v, cfg[k].path ? cfg[k].path : defpath, cfg[k].budget, NULL, 1, frames, &r,
                      NULL))
                return 2;
            if (rep == 0 || r.frame_ms < best[k].frame_ms)
                best[k] = r;
        }
    printf("1280x720, %d frames each (median, best of %d interleaved rounds), msaa 4, shadows, "
           "no HUD; budget %d\n",
           frames, repeat, budget);
    printf("%-24s %10s %10s %7s %10s %10s %8s\n", "body", "triangles", "drawn", "culled", "load ms",
           "frame ms", "ratio");
    for (int k = 0; k < NCFG; k++)
        printf("%-24s %10d %10d %7s %10.0f %10.1f %8.2f\n", cfg[k].name, best[k].file,
               best[k].drawn, best[k].culled ? "yes" : "no", best[k].load_ms, best[k].frame_ms,
               best[k].frame_ms / best[0].frame_ms);
    /* silhouettes at 720p: the body in one flat colour, full against simplified */
    static const float magenta_lin[3] = {1.0f, 0.0f, 1.0f};
    const char *plain[2] = {plain41, plain200};
    for (int k = 0; k < 2; k++) {
        rr_image full, simp;
        result r;
        if (bench(&v, plain[k], 0, magenta_lin, 0, 3, &r, &full) ||
            bench(&v, plain[k], budget, magenta_lin, 0, 3, &r, &simp))
            return 2;
        printf("silhouette, %s body simplified to %d: moved %.3f px on average\n",
               k ? "255k" : "41k", r.drawn, silhouette_px(&full, &simp));
        rr_image_free(&full);
        rr_image_free(&simp);
    }
    rr_view_free(&v);
    rr_traj_free(&tr);
    free(m.v);
    free(m.f);
    free(m.mat);
    return 0;
}
