/* render_lod.h - inside rr_render: a mesh's level-of-detail chain (render_lod.c, meshoptimizer, no
 * GL) and the choice of a level for one draw from the screen-space error (docs/rendering.md
 * "Level of detail").
 *
 * Level 0 is the mesh as loaded (its own index buffer, unchanged); level k > 0 is a quadric edge
 * collapse of it (meshoptimizer, seams and borders kept) to about half the triangles of level
 * k - 1, indexing the same vertices, with its geometric error in the mesh's units (metres once
 * placed). Errors grow with k. A draw takes the coarsest level whose error, projected to the
 * screen at the nearest point of the mesh's bounding sphere, is at most the allowed pixels. */
#ifndef RR_RENDER_LOD_H
#define RR_RENDER_LOD_H

#include <stddef.h>

#include "rollreplay/rr_render.h"

typedef struct render_lod {
    int n;                                /* levels (1: the mesh alone) */
    size_t first[RR_RENDER_LOD_MAX];      /* each level's first index in index[] */
    size_t count[RR_RENDER_LOD_MAX];      /* its index count (3 per triangle) */
    double error[RR_RENDER_LOD_MAX];      /* its error, mesh units; 0 for level 0 */
    double shade_area[RR_RENDER_LOD_MAX]; /* the surface it shades differently (a normal turned
                                           * by more than 10 degrees), mesh units squared */
    unsigned *index;                      /* all levels, level 0 first (a copy of the mesh's) */
    size_t nindex;
    float *vert;   /* NULL: the levels index the mesh's vertices; else the mesh's vertices then
                    * the levels' own (a mesh split at every face, render_lod.c) */
    size_t nverts; /* vertices the levels index */
    double centre[3], radius; /* bounding sphere (the box's centre, half diagonal) */
} render_lod;

/* Builds the chain of mesh m (vertices of stride floats: position, normal, ...). keep(vertices,
 * their count, level indices, count, user), nullable, may refuse a level (the winding check: a
 * level that could not be culled like the mesh is dropped). Returns RR_OK or RR_ENOMEM (then c is
 * empty). */
int render_lod_build(const float *vert, size_t nverts, size_t stride, const unsigned *index,
                     size_t nindex,
                     int (*keep)(const float *vert, size_t nverts, const unsigned *idx, size_t n,
                                 void *user),
                     void *user, render_lod *c);
void render_lod_free(render_lod *c);

/* The level to draw: the coarsest whose error is at most allowed (mesh units; <= 0 or nan: 0)
 * and whose shading area is at most max_area (mesh units squared; INFINITY where nothing is
 * shaded: the shadow map). */
int render_lod_pick(const render_lod *c, double allowed, double max_area);

/* The error (mesh units) a draw may have with a perspective camera at eye looking along fwd
 * (unit), f_px pixels per unit of the image plane at distance 1 (viewport height / 2 / tan(fovy /
 * 2), times any zoom), px pixels allowed, for a sphere (centre, radius) in world units: px z /
 * (f_px sec(theta)) at the sphere's nearest depth z, with theta the widest angle off the view
 * axis the sphere reaches (a displacement d at depth z and angle theta moves at most f_px d
 * sec(theta) / z pixels). 0 when the sphere reaches the near plane (znear) or closer. */
double render_lod_allowed_persp(const double eye[3], const double fwd[3], double f_px, double px,
                                double znear, const double centre[3], double radius);

#endif
