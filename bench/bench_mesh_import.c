/* bench_mesh_import.c - what isolating the mesh import costs (issue 14): rr_mesh_load of the
 * default body and wheel (assets/vehicle/sedan_body.gltf, wheel.gltf) and of their OBJ twins,
 * in a child process with resource limits (the default) against in this process
 * (import_in_process), interleaved, the median of --repeat loads each. Prints ms per load and the
 * ratio. Not a test; run from the source root: build/bench/bench_mesh_import [--repeat 21] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_view.h"

static int cmp_d(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n) {
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv) {
    int repeat = 21;
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--repeat") && i + 1 < argc)
            repeat = atoi(argv[++i]);
    if (repeat < 1 || repeat > 1000) {
        fprintf(stderr, "usage: bench_mesh_import [--repeat N (1..1000)]\n");
        return 2;
    }
    rr_view_vehicle vv;
    memset(&vv, 0, sizeof vv);
    vv.a = 1.253;
    vv.b = 1.508;
    vv.tf = vv.tr = 0.76;
    vv.tyre_radius = 0.3135;
    vv.body_length = 1.62 * (vv.a + vv.b);
    vv.ground_clearance = 0.14;
    static const struct {
        const char *rel;
        rr_mesh_role role;
    } files[] = {{"vehicle/sedan_body.gltf", RR_MESH_BODY},
                 {"vehicle/wheel.gltf", RR_MESH_WHEEL},
                 {"vehicle/sedan_body.obj", RR_MESH_BODY},
                 {"vehicle/wheel.obj", RR_MESH_WHEEL}};
    double *tc = malloc((size_t)repeat * sizeof *tc), *tp = malloc((size_t)repeat * sizeof *tp);
    if (!tc || !tp)
        return 1;
    printf("mesh import: child process with limits vs in process, median of %d loads\n", repeat);
    printf("%-26s %9s %10s %12s %7s\n", "file", "triangles", "child ms", "in-proc ms", "ratio");
    double sum_c = 0, sum_p = 0;
    for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
        char path[1024];
        if (rr_render_find_asset(files[k].rel, path, sizeof path) != RR_OK) {
            fprintf(stderr, "bench_mesh_import: %s not found\n", files[k].rel);
            return 1;
        }
        int ntris = 0;
        for (int r = 0; r < repeat; r++) {
            for (int mode = 0; mode < 2; mode++) {
                rr_mesh_opts mo;
                rr_mesh_opts_default(&mo);
                mo.import_in_process = mode;
                mo.max_triangles = 0;
                rr_mesh m;
                rr_diag d;
                rr_diag_clear(&d);
                double t0 = rr_clock_ms();
                int st = rr_mesh_load(&m, path, files[k].role, &vv, &mo, NULL, &d);
                double dt = rr_clock_ms() - t0;
                if (st) {
                    char msg[1024];
                    rr_diag_format(&d, msg, sizeof msg);
                    fprintf(stderr, "bench_mesh_import: %s\n", msg);
                    return 1;
                }
                ntris = m.ntris;
                rr_mesh_free(&m);
                (mode ? tp : tc)[r] = dt;
            }
        }
        double mc = median(tc, repeat), mp = median(tp, repeat);
        sum_c += mc;
        sum_p += mp;
        printf("%-26s %9d %10.2f %12.2f %7.2f\n", files[k].rel, ntris, mc, mp, mc / mp);
    }
    printf("%-26s %9s %10.2f %12.2f %7.2f\n", "all four", "", sum_c, sum_p, sum_c / sum_p);
    free(tc);
    free(tp);
    return 0;
}
