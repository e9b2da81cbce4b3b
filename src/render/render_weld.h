/* render_weld.h - inside rr_render: which vertices of a mesh are one point (render_weld.c), for
 * the winding check that decides back-face culling (render_draw.c) and the weld before
 * simplification (render_mesh_prep.c). */
#ifndef RR_RENDER_WELD_H
#define RR_RENDER_WELD_H

#include <stddef.h>

/* Positions closer than this, relative to the bounding box's diagonal, are one point: 45 um on a
 * 4.5 m body. A mesh whose shared edges were written with rounding (subdivided, then printed to
 * six digits) is closed all the same. */
#define RR_WELD_EPS 1e-5

/* id[k] = the smallest index of the vertices that are one point with vertex k (positions are the
 * first three floats of every stride floats). Equal positions and positions within RR_WELD_EPS
 * of the diagonal in x, y and z are joined; candidates are looked for among the next 64 vertices
 * in x order, so a plane of many equal x costs no more than that (a weld missed there only leaves
 * two points apart). Returns 0, or -1 when out of memory (id untouched). */
int rr_weld_ids(const float *vert, size_t stride, size_t nv, unsigned *id);

#endif
