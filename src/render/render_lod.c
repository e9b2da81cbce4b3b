/* render_lod.c - a mesh's level-of-detail chain and the screen-space choice of a level
 * (render_lod.h). Each level is simplified from the full mesh (not from the level before), so its
 * error is measured against what the file holds. No GL here. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <meshoptimizer.h>

#include "render_lod.h"
#include "render_mesh.h"

/* levels stop growing coarser at this relative error (of the mesh's extent: 5 % of a 4.4 m body
 * is 22 cm, more than a pixel of any view in which the body is still drawn) or this size */
#define LOD_MAX_REL_ERROR 0.05f
#define LOD_MIN_TRIANGLES 48
/* vertices of the full mesh each level is measured at, at most */
#define LOD_MEASURE_MAX 24576
/* points where the normals of neighbouring vertices differ by more than this are kept: the
 * level's shading stays (locked_positions) */
#define LOD_LOCK_ANGLE (10.0 * 0.017453292519943295)
/* a normal turned by more than this changes the shading visibly (a highlight moves, a lit face
 * darkens): the surface where a level does so is its shading area */
#define LOD_SHADE_ANGLE (10.0 * 0.017453292519943295)

/* ---------------------------------------------------------------- measuring a level
 * A level's error as drawn: every vertex of the full mesh against the level's surface (the
 * closest point on its triangles, found through a uniform grid of their boxes): the largest
 * distance (the quadric error that meshoptimizer reports is an area-weighted mean, which a
 * maximum can exceed) and the largest angle between the vertex's normal and the level's
 * interpolated normal there, which the distance does not bound: a fillet collapsed by less
 * than a millimetre can turn a highlight. Of the triangles about as close as the closest (an
 * edge, a crease), the one whose normal agrees best counts. */
typedef struct lod_grid {
    int n[3];
    double lo[3], cell;
    size_t *start; /* per cell, into tri */
    unsigned *tri;
} lod_grid;

static int cell_of(const lod_grid *g, const double p[3], int a) {
    int c = (int)floor((p[a] - g->lo[a]) / g->cell);
    return c < 0 ? 0 : (c >= g->n[a] ? g->n[a] - 1 : c);
}

static void tri_box(const float *vert, size_t stride, const unsigned *t, double lo[3],
                    double hi[3]) {
    for (int a = 0; a < 3; a++) {
        lo[a] = INFINITY;
        hi[a] = -INFINITY;
        for (int k = 0; k < 3; k++) {
            double v = vert[(size_t)t[k] * stride + (size_t)a];
            lo[a] = fmin(lo[a], v);
            hi[a] = fmax(hi[a], v);
        }
    }
}

static int grid_build(lod_grid *g, const float *vert, size_t stride, const double lo[3],
                      const double hi[3], const unsigned *idx, size_t ntri) {
    memset(g, 0, sizeof *g);
    double ext = fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    /* about 2 cbrt(triangles) cells along the longest side (a few triangles a cell on a surface),
     * 16 to 128 */
    double cells = fmin(128.0, fmax(16.0, floor(2.0 * cbrt((double)ntri))));
    g->cell = ext / cells > 0.0 ? ext / cells : 1.0;
    size_t ncell = 1;
    for (int a = 0; a < 3; a++) {
        g->lo[a] = lo[a];
        g->n[a] = (int)((hi[a] - lo[a]) / g->cell) + 1;
        ncell *= (size_t)g->n[a];
    }
    g->start = calloc(ncell + 1, sizeof *g->start);
    if (!g->start)
        return -1;
    for (int pass = 0; pass < 2; pass++) {
        for (size_t t = 0; t < ntri; t++) {
            double blo[3], bhi[3];
            tri_box(vert, stride, idx + 3 * t, blo, bhi);
            int c0[3], c1[3];
            for (int a = 0; a < 3; a++) {
                c0[a] = cell_of(g, blo, a);
                c1[a] = cell_of(g, bhi, a);
            }
            for (int z = c0[2]; z <= c1[2]; z++)
                for (int y = c0[1]; y <= c1[1]; y++)
                    for (int x = c0[0]; x <= c1[0]; x++) {
                        size_t c =
                            ((size_t)z * (size_t)g->n[1] + (size_t)y) * (size_t)g->n[0] + (size_t)x;
                        if (pass == 0)
                            g->start[c + 1]++;
                        else
                            g->tri[g->start[c]++] = (unsigned)t;
                    }
        }
        if (pass == 0) {
            for (size_t c = 0; c < ncell; c++)
                g->start[c + 1] += g->start[c];
            g->tri = malloc((g->start[ncell] + 1) * sizeof *g->tri);
            if (!g->tri)
                return -1;
        } else { /* start[c] now holds the end of cell c: shift back */
            memmove(g->start + 1, g->start, ncell * sizeof *g->start);
            g->start[0] = 0;
        }
    }
    return 0;
}

static void grid_free(lod_grid *g) {
    free(g->start);
    free(g->tri);
}

/* closest point to p on triangle (a, b, c): barycentric weights w (Ericson, Real-Time Collision
 * Detection 5.1.5); returns the squared distance */
static double closest_on_tri(const double p[3], const double a[3], const double b[3],
                             const double c[3], double w[3]) {
    double ab[3], ac[3], ap[3], bp[3], cp[3];
    for (int k = 0; k < 3; k++) {
        ab[k] = b[k] - a[k];
        ac[k] = c[k] - a[k];
        ap[k] = p[k] - a[k];
        bp[k] = p[k] - b[k];
        cp[k] = p[k] - c[k];
    }
#define DOT3(u, v) ((u)[0] * (v)[0] + (u)[1] * (v)[1] + (u)[2] * (v)[2])
    double d1 = DOT3(ab, ap), d2 = DOT3(ac, ap), d3 = DOT3(ab, bp), d4 = DOT3(ac, bp);
    double d5 = DOT3(ab, cp), d6 = DOT3(ac, cp);
#undef DOT3
    double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
    if (d1 <= 0 && d2 <= 0) {
        w[0] = 1, w[1] = 0, w[2] = 0;
    } else if (d3 >= 0 && d4 <= d3) {
        w[0] = 0, w[1] = 1, w[2] = 0;
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        double v = d1 / (d1 - d3);
        w[0] = 1 - v, w[1] = v, w[2] = 0;
    } else if (d6 >= 0 && d5 <= d6) {
        w[0] = 0, w[1] = 0, w[2] = 1;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        double v = d2 / (d2 - d6);
        w[0] = 1 - v, w[1] = 0, w[2] = v;
    } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double v = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        w[0] = 0, w[1] = 1 - v, w[2] = v;
    } else {
        double den = va + vb + vc, v = vb / den, u = vc / den;
        w[0] = 1 - v - u, w[1] = v, w[2] = u;
    }
    double d2s = 0.0;
    for (int k = 0; k < 3; k++) {
        double q = w[0] * a[k] + w[1] * b[k] + w[2] * c[k] - p[k];
        d2s += q * q;
    }
    return d2s;
}

/* the triangles of g's cells in the cube of rings 0..ring about cell c: the smallest distance
 * to p (*d2min) with pass 0; with pass 1 the best normal agreement (*cmax, cosine with n) of
 * those within near of p */
static void visit(const lod_grid *g, const float *vert, size_t stride, const unsigned *idx,
                  const int c[3], int r0, const int lo[3], const int hi[3], const double p[3],
                  const double n[3], int pass, double near, double *d2min, double *cmax) {
    for (int z = lo[2]; z <= hi[2]; z++)
        for (int y = lo[1]; y <= hi[1]; y++)
            for (int x = lo[0]; x <= hi[0]; x++) {
                if (x < 0 || y < 0 || z < 0 || x >= g->n[0] || y >= g->n[1] || z >= g->n[2])
                    continue;
                int ring = abs(x - c[0]);
                ring = abs(y - c[1]) > ring ? abs(y - c[1]) : ring;
                ring = abs(z - c[2]) > ring ? abs(z - c[2]) : ring;
                if (ring < r0)
                    continue;
                size_t cc = ((size_t)z * (size_t)g->n[1] + (size_t)y) * (size_t)g->n[0] + (size_t)x;
                for (size_t k = g->start[cc]; k < g->start[cc + 1]; k++) {
                    const unsigned *t = idx + 3 * (size_t)g->tri[k];
                    double q[3][3], w[3];
                    for (int j = 0; j < 3; j++)
                        for (int a = 0; a < 3; a++)
                            q[j][a] = vert[(size_t)t[j] * stride + (size_t)a];
                    double d2 = closest_on_tri(p, q[0], q[1], q[2], w);
                    if (pass == 0) {
                        *d2min = fmin(*d2min, d2);
                        continue;
                    }
                    if (!(sqrt(d2) <= near))
                        continue;
                    double m[3] = {0, 0, 0}, mn = 0.0;
                    for (int a = 0; a < 3; a++) {
                        for (int j = 0; j < 3; j++)
                            m[a] += w[j] * vert[(size_t)t[j] * stride + 3 + (size_t)a];
                        mn += m[a] * m[a];
                    }
                    mn = sqrt(mn);
                    if (mn > 0.0)
                        *cmax = fmax(*cmax, (m[0] * n[0] + m[1] * n[1] + m[2] * n[2]) / mn);
                }
            }
}

/* the level idx (ntri triangles) against every vertex the full mesh's index buffer uses:
 * largest distance (*dist) and the area (varea: a third of each vertex's triangles) of the
 * vertices whose normal it turns by more than LOD_SHADE_ANGLE (*area). Returns 0, -1 out of
 * memory. */
static int measure_level(const float *vert, size_t nverts, size_t stride, const unsigned *full,
                         size_t nfull, const unsigned *idx, size_t ntri, const double lo[3],
                         const double hi[3], const double *varea, double *dist, double *area) {
    lod_grid g = {{0, 0, 0}, {0, 0, 0}, 0.0, NULL, NULL};
    unsigned char *seen = calloc(nverts, 1);
    if (!seen || grid_build(&g, vert, stride, lo, hi, idx, ntri)) {
        free(seen);
        grid_free(&g);
        return -1;
    }
    double dmax = 0.0, amax = 0.0;
    const double cos_lim = cos(LOD_SHADE_ANGLE);
    /* a large mesh is measured at every step-th of its vertices (in index order; the area they
     * stand for scaled by step): the build stays within a few hundred milliseconds */
    size_t nused = 0, ord = 0;
    for (size_t i = 0; i < nfull; i++)
        if (!seen[full[i]]) {
            seen[full[i]] = 1;
            nused++;
        }
    memset(seen, 0, nverts);
    const size_t step =
        nused > LOD_MEASURE_MAX ? (nused + LOD_MEASURE_MAX - 1) / LOD_MEASURE_MAX : 1;
    for (size_t i = 0; i < nfull; i++) {
        unsigned v = full[i];
        if (seen[v])
            continue;
        seen[v] = 1;
        if (ord++ % step)
            continue;
        const float *pv = vert + (size_t)v * stride;
        double p[3] = {pv[0], pv[1], pv[2]}, n[3] = {pv[3], pv[4], pv[5]};
        int c[3] = {cell_of(&g, p, 0), cell_of(&g, p, 1), cell_of(&g, p, 2)};
        /* rings of cells until no unseen triangle can be closer than the closest */
        double d2 = INFINITY, cmax = -1.0, margin = INFINITY;
        for (int a = 0; a < 3; a++) { /* p's distance to its own cell's faces */
            double o = p[a] - (g.lo[a] + c[a] * g.cell);
            margin = fmin(margin, fmin(o, g.cell - o));
        }
        margin = fmax(margin, 0.0);
        for (int ring = 0; ring < 64; ring++) {
            int clo[3], chi[3];
            for (int a = 0; a < 3; a++) {
                clo[a] = c[a] - ring;
                chi[a] = c[a] + ring;
            }
            visit(&g, vert, stride, idx, c, ring, clo, chi, p, n, 0, 0.0, &d2, &cmax);
            if (d2 < INFINITY && sqrt(d2) <= ring * g.cell + margin)
                break;
        }
        if (!(d2 < INFINITY))
            continue;
        /* the normal: the best agreeing of the triangles within twice the distance (and 1e-3
         * of a cell): a crease's two sides, an edge both share; the cells that box reaches */
        double near = 2.0 * sqrt(d2) + 1e-3 * g.cell;
        {
            double plo[3], phi[3];
            int clo[3], chi[3];
            for (int a = 0; a < 3; a++) {
                plo[a] = p[a] - near;
                phi[a] = p[a] + near;
            }
            for (int a = 0; a < 3; a++) {
                clo[a] = cell_of(&g, plo, a);
                chi[a] = cell_of(&g, phi, a);
            }
            visit(&g, vert, stride, idx, c, 0, clo, chi, p, n, 1, near, &d2, &cmax);
        }
        dmax = fmax(dmax, sqrt(d2));
        /* the vertex's weight falls linearly across its triangles: of their area (3 varea),
         * the part where the turned normal still counts is (1 - LOD_SHADE_ANGLE / angle)^2 */
        if (cmax < cos_lim) {
            double f = 1.0 - LOD_SHADE_ANGLE / acos(fmax(-1.0, cmax));
            amax += 3.0 * varea[v] * f * f * (double)step;
        }
    }
    free(seen);
    grid_free(&g);
    *dist = dmax;
    *area = amax;
    return 0;
}

/* The positions meshoptimizer simplifies: the mesh's, and two more copies of each point where
 * the surface turns its normal fast (any edge from the point, or two vertices at it, whose
 * normals differ by more than LOD_LOCK_ANGLE: creases, fillets, small features). meshoptimizer
 * 0.18 (no vertex lock of its own) keeps a point with more than two vertices at it where it is,
 * so such points stay and with them the shading there; the flat and gently curved rest is what
 * the levels simplify. Returns the positions (3 floats a vertex) and their count, or NULL. */
static float *locked_positions(const float *vert, size_t nverts, size_t stride,
                               const unsigned *index, size_t nindex, size_t *nout) {
    unsigned *pid = malloc((nverts ? nverts : 1) * sizeof *pid);
    float *pos = malloc((nverts ? nverts : 1) * 3 * sizeof *pos);
    unsigned char *lock = calloc(nverts ? nverts : 1, 1);
    float *out = NULL;
    if (!pid || !pos || !lock)
        goto done;
    for (size_t k = 0; k < nverts; k++)
        memcpy(pos + 3 * k, vert + k * stride, 3 * sizeof(float));
    /* pid: the point's number (0 .. np - 1) */
    size_t np = meshopt_generateVertexRemap(pid, NULL, nverts, pos, nverts, 3 * sizeof(float));
    unsigned *first = malloc((nverts ? nverts : 1) * sizeof *first);
    if (!first)
        goto done;
    for (size_t k = 0; k < nverts; k++)
        first[k] = UINT32_MAX;
    for (size_t k = 0; k < nverts; k++)
        if (first[pid[k]] == UINT32_MAX)
            first[pid[k]] = (unsigned)k;
    const double cl = cos(LOD_LOCK_ANGLE);
#define NDOT(a, b)                                                                                 \
    ((double)vert[(size_t)(a)*stride + 3] * vert[(size_t)(b)*stride + 3] +                         \
     (double)vert[(size_t)(a)*stride + 4] * vert[(size_t)(b)*stride + 4] +                         \
     (double)vert[(size_t)(a)*stride + 5] * vert[(size_t)(b)*stride + 5])
    for (size_t k = 0; k < nverts; k++) /* two vertices at one point with other normals */
        if (NDOT(k, first[pid[k]]) < cl)
            lock[pid[k]] = 1;
    for (size_t t = 0; t + 2 < nindex; t += 3)
        for (int e = 0; e < 3; e++) {
            unsigned a = index[t + (size_t)e], b = index[t + (size_t)(e + 1) % 3];
            if (NDOT(a, b) < cl)
                lock[pid[a]] = lock[pid[b]] = 1;
        }
#undef NDOT
    size_t nl = 0;
    for (size_t k = 0; k < np; k++)
        nl += lock[k];
    out = malloc((nverts + 2 * nl + 1) * 3 * sizeof *out);
    if (out) {
        memcpy(out, pos, nverts * 3 * sizeof *out);
        size_t m = nverts;
        for (size_t k = 0; k < np; k++)
            if (lock[k])
                for (int c = 0; c < 2; c++, m++)
                    memcpy(out + 3 * m, pos + 3 * (size_t)first[k], 3 * sizeof *out);
        *nout = m;
    }
    free(first);
done:
    free(pid);
    free(pos);
    free(lock);
    return out;
}

void render_lod_free(render_lod *c) {
    if (!c)
        return;
    free(c->index);
    free(c->vert);
    memset(c, 0, sizeof *c);
}

/* ---------------------------------------------------------------- meshes split at every face
 * A mesh whose faces have vertices of their own (an STL file with its facet normals: every
 * point has a vertex per face) gives meshoptimizer no edge to collapse (a point with more than
 * two vertices stays). Its levels are simplified on the points instead (pts, np, the triangles
 * as point numbers in pidx), and each corner of a level's triangle gets a vertex of its own: the
 * point, the normal averaged over the mesh's vertices at that point whose normals lie within
 * LOD_SMOOTH_ANGLE of the new face's (the facets a flat-shaded curve is made of; not those across
 * a crease) and the colour of the best agreeing one. */
#define LOD_SMOOTH_ANGLE (30.0 * 0.017453292519943295)

typedef struct welded {
    size_t np;
    float *pts;       /* np * 3 */
    unsigned *pidx;   /* nindex: the triangles as points */
    unsigned *vstart; /* np + 1: the mesh's vertices at each point, in vlist */
    unsigned *vlist;
} welded;

static void welded_free(welded *w) {
    free(w->pts);
    free(w->pidx);
    free(w->vstart);
    free(w->vlist);
    memset(w, 0, sizeof *w);
}

static int welded_build(const float *vert, size_t nverts, size_t stride, const unsigned *index,
                        size_t nindex, welded *w) {
    memset(w, 0, sizeof *w);
    unsigned *pid = malloc((nverts ? nverts : 1) * sizeof *pid);
    float *pos = malloc((nverts ? nverts : 1) * 3 * sizeof *pos);
    if (!pid || !pos) {
        free(pid);
        free(pos);
        return -1;
    }
    for (size_t k = 0; k < nverts; k++)
        memcpy(pos + 3 * k, vert + k * stride, 3 * sizeof(float));
    w->np = meshopt_generateVertexRemap(pid, NULL, nverts, pos, nverts, 3 * sizeof(float));
    w->pts = malloc((w->np ? w->np : 1) * 3 * sizeof *w->pts);
    w->pidx = malloc((nindex ? nindex : 1) * sizeof *w->pidx);
    w->vstart = calloc(w->np + 2, sizeof *w->vstart);
    w->vlist = malloc((nverts ? nverts : 1) * sizeof *w->vlist);
    if (!w->pts || !w->pidx || !w->vstart || !w->vlist) {
        free(pid);
        free(pos);
        welded_free(w);
        return -1;
    }
    for (size_t k = 0; k < nverts; k++) {
        memcpy(w->pts + 3 * (size_t)pid[k], pos + 3 * k, 3 * sizeof(float));
        w->vstart[pid[k] + 2]++;
    }
    for (size_t i = 0; i < nindex; i++)
        w->pidx[i] = pid[index[i]];
    for (size_t p = 0; p < w->np; p++)
        w->vstart[p + 2] += w->vstart[p + 1];
    for (size_t k = 0; k < nverts; k++)
        w->vlist[w->vstart[pid[k] + 1]++] = (unsigned)k;
    free(pid);
    free(pos);
    return 0;
}

/* the level's triangles (got point numbers in dst) as vertices of their own, appended to *ext
 * (next free vertex number base + *next): their indices replace dst. Returns 0, -1 out of memory */
static int welded_corners(const welded *w, const float *vert, size_t stride, unsigned *dst,
                          size_t got, size_t base, float **ext, size_t *next, size_t *cap) {
    if (*next + got > *cap) {
        size_t nc = (*next + got) * 2;
        float *e = realloc(*ext, nc * stride * sizeof *e);
        if (!e)
            return -1;
        *ext = e;
        *cap = nc;
    }
    const double cs = cos(LOD_SMOOTH_ANGLE);
    for (size_t t = 0; t + 2 < got; t += 3) {
        const float *q[3] = {w->pts + 3 * (size_t)dst[t], w->pts + 3 * (size_t)dst[t + 1],
                             w->pts + 3 * (size_t)dst[t + 2]};
        double fn[3];
        const double l = render_face_normal(q[0], q[1], q[2], fn);
        for (int a = 0; a < 3; a++)
            fn[a] = l > 0.0 ? fn[a] / l : 0.0;
        for (int c = 0; c < 3; c++) {
            unsigned p = dst[t + (size_t)c];
            double nn[3] = {0, 0, 0}, best = -2.0;
            unsigned bv = w->vlist[w->vstart[p]];
            for (unsigned j = w->vstart[p]; j < w->vstart[p + 1]; j++) {
                const float *vv = vert + (size_t)w->vlist[j] * stride;
                double d = fn[0] * vv[3] + fn[1] * vv[4] + fn[2] * vv[5];
                if (d > best) {
                    best = d;
                    bv = w->vlist[j];
                }
                if (d >= cs)
                    for (int a = 0; a < 3; a++)
                        nn[a] += vv[3 + a];
            }
            const float *src = vert + (size_t)bv * stride;
            double ln = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            float *o = *ext + *next * stride;
            memcpy(o, src, stride * sizeof(float));
            memcpy(o, q[c], 3 * sizeof(float));
            if (ln > 0.0)
                for (int a = 0; a < 3; a++)
                    o[3 + a] = (float)(nn[a] / ln);
            dst[t + (size_t)c] = (unsigned)(base + *next);
            (*next)++;
        }
    }
    return 0;
}

int render_lod_build(const float *vert, size_t nverts, size_t stride, const unsigned *index,
                     size_t nindex,
                     int (*keep)(const float *vert, size_t nverts, const unsigned *idx, size_t n,
                                 void *user),
                     void *user, render_lod *c) {
    memset(c, 0, sizeof *c);
    welded wd = {0, NULL, NULL, NULL, NULL};
    float *ext = NULL; /* the welded levels' vertices: the mesh's, then their own */
    size_t next = 0, ecap = 0;
    int weld = 0;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t k = 0; k < nverts; k++)
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], vert[k * stride + (size_t)a]);
            hi[a] = fmax(hi[a], vert[k * stride + (size_t)a]);
        }
    double r2 = 0.0;
    for (int a = 0; a < 3; a++) {
        c->centre[a] = nverts ? 0.5 * (lo[a] + hi[a]) : 0.0;
        r2 += nverts ? 0.25 * (hi[a] - lo[a]) * (hi[a] - lo[a]) : 0.0;
    }
    c->radius = sqrt(r2);
    /* room for every level: each at most half the one before */
    size_t cap = 2 * nindex + 3;
    unsigned *all = malloc(cap * sizeof *all), *tmp = malloc((nindex + 3) * sizeof *tmp);
    double *varea = calloc(nverts ? nverts : 1, sizeof *varea);
    if (!all || !tmp || !varea) {
        free(all);
        free(tmp);
        free(varea);
        return RR_ENOMEM;
    }
    for (size_t t = 0; t + 2 < nindex; t += 3) {
        const float *a = vert + (size_t)index[t] * stride,
                    *b = vert + (size_t)index[t + 1] * stride,
                    *q = vert + (size_t)index[t + 2] * stride;
        double u[3], w[3];
        for (int k = 0; k < 3; k++) {
            u[k] = (double)b[k] - a[k];
            w[k] = (double)q[k] - a[k];
        }
        double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
               cz = u[0] * w[1] - u[1] * w[0];
        double ar = 0.5 * sqrt(cx * cx + cy * cy + cz * cz) / 3.0;
        for (int k = 0; k < 3; k++)
            varea[index[t + (size_t)k]] += ar;
    }
    memcpy(all, index, nindex * sizeof *all);
    c->n = 1;
    c->count[0] = nindex;
    size_t used = nindex, prev = nindex;
    const float scale = nverts ? meshopt_simplifyScale(vert, nverts, stride * sizeof(float)) : 0.0f;
    size_t nlpos = 0;
    float *lpos = locked_positions(vert, nverts, stride, index, nindex, &nlpos);
    if (!lpos) {
        free(all);
        free(tmp);
        free(varea);
        return RR_ENOMEM;
    }
    double last_err = 0.0, last_ang = 0.0;
    int fail = 0;
    while (c->n < RR_RENDER_LOD_MAX && prev / 3 >= 2 * LOD_MIN_TRIANGLES && scale > 0.0f) {
        size_t target = (prev / 2) / 3 * 3;
        float err = 0.0f;
        size_t got;
        if (!weld)
            got = meshopt_simplify(tmp, index, nindex, lpos, nlpos, 3 * sizeof(float), target,
                                   LOD_MAX_REL_ERROR, 0, &err);
        else
            got = meshopt_simplify(tmp, wd.pidx, nindex, wd.pts, wd.np, 3 * sizeof(float), target,
                                   LOD_MAX_REL_ERROR, 0, &err);
        if (got == 0 || got > prev - prev / 8) { /* no real step: the error bound or topology */
            /* the mesh's own first level failed: a mesh split at every face? its points */
            if (weld || c->n > 1 || prev != nindex)
                break;
            if (welded_build(vert, nverts, stride, index, nindex, &wd)) {
                fail = 1;
                break;
            }
            weld = 1;
            if (wd.np * 2 > nverts) /* not split at its faces: nothing to gain */
                break;
            ecap = nverts + nindex;
            ext = malloc(ecap * stride * sizeof *ext);
            if (!ext) {
                fail = 1;
                break;
            }
            memcpy(ext, vert, nverts * stride * sizeof *ext);
            next = nverts;
            continue;
        }
        prev = got; /* the next level halves this one even when this one is refused */
        if (weld) {
            size_t base = 0;
            if (welded_corners(&wd, vert, stride, tmp, got, base, &ext, &next, &ecap)) {
                fail = 1;
                break;
            }
        }
        const float *lv = weld ? ext : vert;
        const size_t nlv = weld ? next : nverts;
        meshopt_optimizeVertexCache(tmp, tmp, got, nlv);
        if (keep && !keep(lv, nlv, tmp, got, user)) {
            if (weld)
                next -= got; /* the level's own vertices go too */
            continue;
        }
        double dist = 0.0, ang = 0.0;
        if (measure_level(lv, nlv, stride, index, nindex, tmp, got / 3, lo, hi, varea, &dist,
                          &ang)) {
            fail = 1;
            break;
        }
        double e = fmax(fmax((double)err * (double)scale, dist), last_err);
        double na = fmax(ang, last_ang);
        memcpy(all + used, tmp, got * sizeof *all);
        c->first[c->n] = used;
        c->count[c->n] = got;
        c->error[c->n] = e;
        c->shade_area[c->n] = na;
        c->n++;
        used += got;
        last_err = e;
        last_ang = na;
    }
    free(tmp);
    free(varea);
    free(lpos);
    welded_free(&wd);
    if (fail) {
        free(ext);
        free(all);
        memset(c, 0, sizeof *c);
        return RR_ENOMEM;
    }
    c->index = all;
    c->nindex = used;
    c->vert = ext; /* NULL: the levels index the mesh's own vertices */
    c->nverts = ext ? next : nverts;
    if (!ext)
        c->nverts = nverts;
    return RR_OK;
}

int render_lod_pick(const render_lod *c, double allowed, double max_area) {
    int k = 0;
    if (!(allowed > 0.0))
        return 0;
    while (k + 1 < c->n && c->error[k + 1] <= allowed && c->shade_area[k + 1] <= max_area)
        k++;
    return k;
}

double render_lod_allowed_persp(const double eye[3], const double fwd[3], double f_px, double px,
                                double znear, const double centre[3], double radius) {
    double d[3], z = 0.0, lat2 = 0.0;
    for (int a = 0; a < 3; a++) {
        d[a] = centre[a] - eye[a];
        z += d[a] * fwd[a];
    }
    for (int a = 0; a < 3; a++) {
        double l = d[a] - z * fwd[a];
        lat2 += l * l;
    }
    double zmin = z - radius;
    if (!(zmin > znear) || !(f_px > 0.0) || !(px > 0.0))
        return 0.0;
    double t = (sqrt(lat2) + radius) / zmin;
    return px * zmin / (f_px * sqrt(1.0 + t * t));
}
