/* render_shaders.h - GLSL programs of the renderer (internal). */
#ifndef RR_RENDER_SHADERS_H
#define RR_RENDER_SHADERS_H

#include <stddef.h>

#include "render_gl.h"

enum {
    RR_PROG_LIT = 0,
    RR_PROG_GROUND,        /* the road outside the shadow map: no texture lookups */
    RR_PROG_GROUND_SHADOW, /* the patch under the vehicle that the shadow map covers */
    RR_PROG_SKY,
    RR_PROG_SHADOW,
    RR_PROG_PATH, /* the path ribbon, edges antialiased by coverage (blended) */
    RR_PROG_COUNT
};

/* Compiles and links program k. Returns 0 on failure with the driver's log in log. */
GLuint rr_shader_program(int k, char *log, size_t n);

#endif
