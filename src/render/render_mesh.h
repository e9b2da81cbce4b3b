/* render_mesh.h - inside rr_render: a mesh as the file holds it (render_mesh.c, through assimp)
 * before render_mesh_prep.c turns it into a placed rr_mesh (axes, units, placement, colour,
 * normals, simplification, report). */
#ifndef RR_RENDER_MESH_H
#define RR_RENDER_MESH_H

#include "rollreplay/rr_render.h"

/* axis codes: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z; -1 unknown */
typedef struct mesh_raw {
    long nverts, ntris;
    float *vert;               /* nverts * 9: position, normal, linear colour, in the file's axes */
    unsigned char *has_normal; /* per vertex: the file gave a normal */
    unsigned char *has_colour; /* per vertex: its material gave a colour */
    unsigned *index;           /* ntris * 3 */
    int meta_up, meta_front;   /* from the file's metadata (UpAxis, FrontAxis and signs), -1 none */
    double meta_unit;          /* UnitScaleFactor to metres (0: none) */
} mesh_raw;

/* Reads path with assimp (structure validated, triangulated, vertices joined, scene graph
 * transforms applied) into raw, in this process. Returns RR_OK, RR_ENOTFOUND, RR_EPARSE
 * (unreadable, no triangles) or RR_ENOMEM with d naming the file; on failure raw is empty. what
 * names the role in messages ("body mesh"). */
int render_mesh_import_here(const char *path, const char *what, mesh_raw *raw, rr_diag *d);

/* The same in a child process (render_mesh_child.c) under the limits of mo (address space beyond
 * the parent's, CPU seconds; wall clock 3 x that + 10 s), the result handed back over a
 * pipe and checked (counts, indices, finite positions). A child that dies on a signal or runs
 * past a limit is RR_EPARSE with d naming the file and the signal or limit; a child stopped by
 * SIGINT/SIGTERM is RR_EINTERRUPTED. mo->import_in_process calls render_mesh_import_here. */
int render_mesh_import(const char *path, const char *what, const rr_mesh_opts *mo, mesh_raw *raw,
                       rr_diag *d);
void render_mesh_raw_free(mesh_raw *raw);
/* The normal of the triangle a, b, c (positions, 3 floats each), not normalised: (b - a) x
 * (c - a) in double. Returns its length (0 for a degenerate triangle). */
double render_face_normal(const float *a, const float *b, const float *c, double n[3]);

#endif
