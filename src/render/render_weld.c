/* render_weld.c - which vertices of a mesh are one point: sort by position, then join each
 * vertex with the following ones (in x order) that lie within eps in x, y and z, by union-find. */
#include "render_weld.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define WELD_WINDOW 64 /* later vertices in x order looked at per vertex */

typedef struct weld_key {
    float p[3];
    unsigned idx;
} weld_key;

static int cmp_key(const void *a, const void *b) {
    const weld_key *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x->p[k] != y->p[k])
            return x->p[k] < y->p[k] ? -1 : 1;
    return x->idx < y->idx ? -1 : (x->idx > y->idx);
}

static unsigned find(unsigned *par, unsigned i) {
    while (par[i] != i) {
        par[i] = par[par[i]];
        i = par[i];
    }
    return i;
}

int rr_weld_ids(const float *vert, size_t stride, size_t nv, unsigned *id) {
    weld_key *keys = malloc((nv ? nv : 1) * sizeof *keys);
    unsigned *par = malloc((nv ? nv : 1) * sizeof *par);
    if (!keys || !par) {
        free(keys);
        free(par);
        return -1;
    }
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t k = 0; k < nv; k++) {
        memcpy(keys[k].p, vert + k * stride, sizeof keys[k].p);
        keys[k].idx = (unsigned)k;
        par[k] = (unsigned)k;
        for (int a = 0; a < 3; a++) {
            lo[a] = fminf(lo[a], keys[k].p[a]);
            hi[a] = fmaxf(hi[a], keys[k].p[a]);
        }
    }
    double diag2 = 0.0;
    for (int a = 0; nv && a < 3; a++)
        diag2 += ((double)hi[a] - lo[a]) * ((double)hi[a] - lo[a]);
    const double eps = RR_WELD_EPS * sqrt(diag2);
    qsort(keys, nv, sizeof *keys, cmp_key);
    for (size_t k = 0; k < nv; k++)
        for (size_t j = k + 1; j < nv && j <= k + WELD_WINDOW; j++) {
            if ((double)keys[j].p[0] - keys[k].p[0] > eps)
                break;
            if (fabs((double)keys[j].p[1] - keys[k].p[1]) <= eps &&
                fabs((double)keys[j].p[2] - keys[k].p[2]) <= eps) {
                unsigned ra = find(par, keys[k].idx), rb = find(par, keys[j].idx);
                if (ra != rb) /* the smaller index is the root */
                    par[ra < rb ? rb : ra] = ra < rb ? ra : rb;
            }
        }
    for (size_t k = 0; k < nv; k++)
        id[k] = find(par, (unsigned)k);
    free(keys);
    free(par);
    return 0;
}
