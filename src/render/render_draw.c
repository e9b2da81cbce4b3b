/* render_draw.c - the renderer: GPU resources, the shadow pass, the main and inset views, MSAA
 * resolve and readback. Draws only from rr_frame (STYLE 2.2); the context is render_ctx_*.c.
 *
 * Per frame: (1) shadow pass into a depth texture whose orthographic frustum is fitted to the
 * vehicle (the ground only receives); (2) main view into an RGBA8 framebuffer that holds
 * sRGB-encoded values (the shaders encode), front to back: body, four wheels (lifted ones
 * tinted), the road (the patch under the vehicle's shadow, marked in the stencil buffer, then
 * the rest without shadow lookups), the path so far blended onto it, sky (only in the rows above
 * the road); (3) the inset view into a corner of the same framebuffer. With msaa, (2) and (3)
 * are drawn single-sampled without the vehicle, then the vehicle's rectangles multisampled and
 * blit-resolved into them ("multisampling by rectangle" below); (4) glReadPixels as RGBA
 * (bottom row first) and flip into the caller's image (top row first).
 *
 * Speed on llvmpipe (bench/bench_render.c, docs/rendering.md): the cost is in the rasteriser
 * threads, per shaded 4x4 block and per sample, not in vertex work. So: closed meshes wound
 * outward are drawn with back faces culled (checked at load; others two-sided), no sRGB
 * framebuffer (it encodes every sample), fragment shaders without pow/exp, no shadow-map
 * lookups on the road outside the vehicle's shadow, multisampling only around the vehicle.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render_ctx.h"
#include "render_gl.h"
#include "render_lod.h"
#include "render_shaders.h"
#include "render_weld.h"
#include "rollreplay/rr_mat4.h"
#include "rollreplay/rr_render.h"

#define SUN_AZIMUTH_DEG 215.0 /* direction the sun is in, from +x toward +y */
#define SUN_ELEVATION_DEG 58.0
#define GROUND_HALF 400.0 /* the road's quad: half its side, m */
#define NEAR_PLANE 0.25   /* every view's near and far planes, m */
#define FAR_PLANE 800.0

typedef struct gpu_mesh {
    GLuint vao, vbo, ebo;
    GLsizei nidx;
    int cull;       /* closed and wound outward (checked at load): back faces can be culled */
    render_lod lod; /* levels of detail (index is NULL once uploaded: the levels are in ebo) */
} gpu_mesh;

/* what a draw's level of detail is chosen from (render_lod.h): a perspective view, or the shadow
 * map's orthographic one with its texel size */
typedef struct lod_cam {
    int ortho;
    double eye[3], fwd[3]; /* perspective: the camera and its unit view direction */
    double f_px;           /* pixels per unit of the image plane at distance 1 */
    double texel;          /* orthographic: world units per texel */
} lod_cam;

enum { VIEW_SHADOW = 0, VIEW_MAIN = 1, VIEW_INSET = 2 };

/* a simplified level is drawn in a shaded view only where the surface it shades differently (a
 * normal turned by more than 10 degrees, render_lod.h) covers at most this many pixels */
#define LOD_SHADE_PX2 1.0

typedef struct prog_loc {
    GLint model, normal_mat, vp, light_vp, eye, sun_dir, sun_color, sky_amb, ground_amb, fog,
        shadow, shadow_on, shadow_bias, tint, tint_amount, emissive, gloss, inv_vp, origin,
        half_width, pix_world;
} prog_loc;

struct rr_renderer {
    rr_glctx *ctx;
    rr_render_opts o;
    rr_render_info info;
    rr_view_vehicle vv;
    const rr_view *view; /* the caller's, outlives the renderer (cameras read the trajectory) */
    GLuint prog[RR_PROG_COUNT];
    prog_loc loc[RR_PROG_COUNT];
    gpu_mesh body, wheel, ground, patch, path;
    GLuint sky_vao;
    int path_cap;
    GLuint fbo_ms, rb_ms_color, rb_ms_depth; /* multisampled target (0 when msaa = 0) */
    GLuint fbo, rb_color, rb_depth;          /* single-sample: resolve / direct target */
    GLuint fbo_shadow, tex_shadow;
    unsigned char *staging; /* w*h*4, bottom row first */
    double light_vp[16];
    float patch_q[12]; /* the shadow patch's corners on the ground */
    double main_vp[16];
    int inset_x, inset_y, inset_w, inset_h; /* top-left origin */
    double sun_dir[3];
    double mesh_radius;              /* vehicle bounding radius for the shadow fit */
    double body_lo[3], body_hi[3];   /* placed body's box, vehicle axes at rest */
    double wheel_lo[3], wheel_hi[3]; /* the wheel mesh's box */
    int vbox[4];                     /* the free area chosen from o.view_box (w = 0: none) */
    rr_frame ghost;                  /* second run's vehicle (rr_render_set_ghost) */
    int has_ghost;
    long triangles[3]; /* vehicle triangles submitted per view in this frame (VIEW_*) */
};

static void choose_view_box(rr_renderer *r, const rr_frame *f);
static int rect_clip(const int a[4], const int b[4], int out[4]);

void rr_render_opts_default(rr_render_opts *o) {
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 720;
    o->msaa = 4;
    o->shadows = 1;
    o->shadow_map_size = 1024;
    o->camera = RR_CAM_CHASE;
    o->inset = 1;
    o->inset_camera = RR_CAM_SIDE;
    o->draw_path = 1;
    rr_mesh_opts_default(&o->mesh);
    o->wheels = 1;
    o->ghost_alpha = 0.45;
    o->lod_px = RR_RENDER_LOD_PX;
    {
        /* the ghost run's colour (rr_run_rgb, sRGB), in linear */
        double g[3];
        rr_run_rgb(1, g);
        for (int k = 0; k < 3; k++)
            o->ghost_color[k] =
                (float)(g[k] <= 0.04045 ? g[k] / 12.92 : pow((g[k] + 0.055) / 1.055, 2.4));
    }
}

static void to_float(const double *m, float *out, int n) {
    for (int i = 0; i < n; i++)
        out[i] = (float)m[i];
}

static void set_mat4(GLint loc, const double m[16]) {
    float f[16];
    if (loc < 0)
        return;
    to_float(m, f, 16);
    glUniformMatrix4fv(loc, 1, GL_FALSE, f);
}

/* upper 3x3 of a rigid (or mirrored rigid) transform: its own inverse transpose */
static void set_normal_mat(GLint loc, const double m[16]) {
    float f[9] = {(float)m[0], (float)m[1], (float)m[2], (float)m[4], (float)m[5],
                  (float)m[6], (float)m[8], (float)m[9], (float)m[10]};
    if (loc >= 0)
        glUniformMatrix3fv(loc, 1, GL_FALSE, f);
}

static void locate(GLuint p, prog_loc *l) {
    l->model = glGetUniformLocation(p, "uModel");
    l->normal_mat = glGetUniformLocation(p, "uNormalMat");
    l->vp = glGetUniformLocation(p, "uVP");
    l->light_vp = glGetUniformLocation(p, "uLightVP");
    l->eye = glGetUniformLocation(p, "uEye");
    l->sun_dir = glGetUniformLocation(p, "uSunDir");
    l->sun_color = glGetUniformLocation(p, "uSunColor");
    l->sky_amb = glGetUniformLocation(p, "uSkyAmb");
    l->ground_amb = glGetUniformLocation(p, "uGroundAmb");
    l->fog = glGetUniformLocation(p, "uFogColor");
    l->shadow = glGetUniformLocation(p, "uShadow");
    l->shadow_on = glGetUniformLocation(p, "uShadowOn");
    l->shadow_bias = glGetUniformLocation(p, "uShadowBias");
    l->tint = glGetUniformLocation(p, "uTint");
    l->tint_amount = glGetUniformLocation(p, "uTintAmount");
    l->emissive = glGetUniformLocation(p, "uEmissive");
    l->gloss = glGetUniformLocation(p, "uGloss");
    l->inv_vp = glGetUniformLocation(p, "uInvVP");
    l->origin = glGetUniformLocation(p, "uOrigin");
    l->half_width = glGetUniformLocation(p, "uHalfWidth");
    l->pix_world = glGetUniformLocation(p, "uPixWorld");
}

/* interleaved position / normal / colour layout (9 floats) */
static void vertex_layout(void) {
    GLsizei stride = 9 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void *)0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void *)(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, (void *)(6 * sizeof(float)));
}

/* ---------------------------------------------------------------- winding check
 * Back-face culling halves the triangles llvmpipe shades, but only a closed mesh wound outward
 * may be culled: a mesh from elsewhere with mixed or inward winding is drawn two-sided. Closed
 * and consistent: with vertices welded by position (rr_weld_ids: equal or within RR_WELD_EPS of
 * the size), every directed edge (u, v) is matched by as many (v, u); outward: each connected
 * piece encloses a positive signed volume. */
static int cmp_u64(const void *a, const void *b) {
    unsigned long long x = *(const unsigned long long *)a, y = *(const unsigned long long *)b;
    return x < y ? -1 : (x > y);
}

static unsigned uf_find(unsigned *par, unsigned i) {
    while (par[i] != i) {
        par[i] = par[par[i]];
        i = par[i];
    }
    return i;
}

static int mesh_closed_outward(const rr_mesh *m) {
    size_t nv = (size_t)m->nverts, nt = (size_t)m->ntris;
    unsigned *id = malloc(nv * sizeof *id), *par = malloc(nv * sizeof *par);
    unsigned long long *e = malloc(nt * 3 * sizeof *e), *rev = malloc(nt * 3 * sizeof *rev);
    double *vol = malloc(nv * sizeof *vol);
    int ok = id && par && e && rev && vol;
    if (ok)
        ok = rr_weld_ids(m->vert, 9, nv, id) == 0; /* welded by position (render_weld.h) */
    if (ok) {
        for (size_t k = 0; k < nv; k++)
            par[k] = (unsigned)k;
        size_t ne = 0;
        for (size_t t = 0; t < nt; t++) {
            unsigned v[3];
            for (int a = 0; a < 3; a++)
                v[a] = id[m->index[t * 3 + (size_t)a]];
            if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
                continue; /* degenerate: encloses nothing */
            for (int a = 0; a < 3; a++) {
                unsigned u = v[a], w = v[(a + 1) % 3];
                e[ne] = ((unsigned long long)u << 32) | w;
                rev[ne] = ((unsigned long long)w << 32) | u;
                ne++;
                unsigned ru = uf_find(par, u), rw = uf_find(par, w);
                if (ru != rw)
                    par[ru < rw ? rw : ru] = ru < rw ? ru : rw;
            }
        }
        qsort(e, ne, sizeof *e, cmp_u64);
        qsort(rev, ne, sizeof *rev, cmp_u64);
        ok = ne > 0 && !memcmp(e, rev, ne * sizeof *e);
        /* signed volume per piece (6x), at the piece's root; nan marks roots without triangles */
        for (size_t k = 0; k < nv; k++)
            vol[k] = NAN;
        for (size_t t = 0; ok && t < nt; t++) {
            const float *p[3];
            for (int a = 0; a < 3; a++)
                p[a] = m->vert + (size_t)id[m->index[t * 3 + (size_t)a]] * 9;
            double cx = (double)p[1][1] * p[2][2] - (double)p[1][2] * p[2][1];
            double cy = (double)p[1][2] * p[2][0] - (double)p[1][0] * p[2][2];
            double cz = (double)p[1][0] * p[2][1] - (double)p[1][1] * p[2][0];
            unsigned root = uf_find(par, id[m->index[t * 3]]);
            if (isnan(vol[root]))
                vol[root] = 0.0;
            vol[root] += p[0][0] * cx + p[0][1] * cy + p[0][2] * cz;
        }
        for (size_t k = 0; ok && k < nv; k++)
            ok = isnan(vol[k]) || vol[k] > 0.0;
    }
    free(id);
    free(par);
    free(e);
    free(rev);
    free(vol);
    return ok;
}

/* a level of detail is kept only where it can be drawn as the mesh is (render_lod_build) */
typedef struct lod_keep_ctx {
    const rr_mesh *m;
    int cull;
} lod_keep_ctx;

static int lod_keep(const float *vert, size_t nverts, const unsigned *idx, size_t n, void *user) {
    const lod_keep_ctx *k = user;
    if (!k->cull)
        return 1;
    rr_mesh lv = *k->m;
    lv.vert = (float *)vert;
    lv.nverts = (int)nverts;
    lv.index = (unsigned *)idx;
    lv.ntris = (int)(n / 3);
    return mesh_closed_outward(&lv);
}

/* the mesh's vertices and every level's indices (level 0 first: the mesh's own, so a draw of
 * level 0 is the draw without levels of detail) */
static int upload_mesh(gpu_mesh *g, const rr_mesh *m) {
    g->cull = mesh_closed_outward(m);
    lod_keep_ctx kc = {m, g->cull};
    if (render_lod_build(m->vert, (size_t)m->nverts, 9, m->index, (size_t)m->ntris * 3, lod_keep,
                         &kc, &g->lod))
        return RR_ENOMEM;
    glGenVertexArrays(1, &g->vao);
    glBindVertexArray(g->vao);
    glGenBuffers(1, &g->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
    /* the mesh's vertices first (level 0 draws them as before), then any of the levels' own */
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(g->lod.nverts * 9 * sizeof(float)),
                 g->lod.vert ? g->lod.vert : m->vert, GL_STATIC_DRAW);
    glGenBuffers(1, &g->ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(g->lod.nindex * sizeof(unsigned)),
                 g->lod.index, GL_STATIC_DRAW);
    vertex_layout();
    g->nidx = (GLsizei)(m->ntris * 3);
    glBindVertexArray(0);
    free(g->lod.index);
    free(g->lod.vert);
    g->lod.index = NULL;
    g->lod.vert = NULL;
    return RR_OK;
}

static void free_mesh(gpu_mesh *g) {
    if (g->ebo)
        glDeleteBuffers(1, &g->ebo);
    if (g->vbo)
        glDeleteBuffers(1, &g->vbo);
    if (g->vao)
        glDeleteVertexArrays(1, &g->vao);
    render_lod_free(&g->lod);
    memset(g, 0, sizeof *g);
}

/* ground: one large quad about the origin, moved under the camera's target every view
 * (uOrigin; the pattern is in world xy) */
static void make_ground(gpu_mesh *g) {
    static const float half = (float)GROUND_HALF;
    const float q[12] = {-half, -half, 0.0f, half, -half, 0.0f,
                         -half, half,  0.0f, half, half,  0.0f};
    glGenVertexArrays(1, &g->vao);
    glBindVertexArray(g->vao);
    glGenBuffers(1, &g->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof q, q, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), (void *)0);
    glBindVertexArray(0);
}

/* the shadow patch: the ground the light's frustum reaches, a quad rewritten every frame */
static void make_patch(gpu_mesh *g) {
    glGenVertexArrays(1, &g->vao);
    glBindVertexArray(g->vao);
    glGenBuffers(1, &g->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
    glBufferData(GL_ARRAY_BUFFER, 4 * 3 * sizeof(float), NULL, GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), (void *)0);
    glBindVertexArray(0);
}

/* the gauge's zones (rr_hud.h contract): 0 safe, 1 marginal (< 0.25 rcf_static), 2 below zero */
static int rcf_zone(double rcf, double rcf_static) {
    return rcf < 0.0 ? 2 : (rcf < 0.25 * rcf_static ? 1 : 0);
}

/* the path driven so far: a ribbon on the road along the trajectory's x, y, coloured by the RCF
 * zone at each sample (green safe, amber marginal, red below zero). Each sample gives two
 * vertices at its centreline point with the normal and the side (+1, -1) in the normal's slot:
 * the path shader widens the strip by a few pixels and antialiases its edges (PATH_HALF_WIDTH) */
#define PATH_HALF_WIDTH 0.09
static int make_path(rr_renderer *r, const rr_view *v) {
    const rr_traj *tr = v->traj;
    int n = tr->nrows;
    if (!tr->present[RR_CH_x] || !tr->present[RR_CH_y] || n < 2)
        return RR_OK;
    float *buf = malloc((size_t)n * 2 * 9 * sizeof(float));
    if (!buf)
        return RR_ENOMEM;
    const double *x = tr->col[RR_CH_x], *y = tr->col[RR_CH_y];
    const double *rcf = tr->present[RR_CH_rcf] ? tr->col[RR_CH_rcf] : NULL;
    const double z = 0.006;
    for (int i = 0; i < n; i++) {
        int a = i > 0 ? i - 1 : 0, b = i < n - 1 ? i + 1 : n - 1;
        double dx = x[b] - x[a], dy = y[b] - y[a], len = sqrt(dx * dx + dy * dy);
        double nx = len > 0 ? -dy / len : 0.0, ny = len > 0 ? dx / len : 1.0;
        float col[3] = {0.10f, 0.55f, 0.85f};
        if (rcf && isfinite(rcf[i])) {
            int zone = rcf_zone(rcf[i], v->veh.rcf_static);
            static const float zc[3][3] = {
                {0.05f, 0.60f, 0.12f}, {0.85f, 0.50f, 0.02f}, {0.85f, 0.04f, 0.03f}};
            memcpy(col, zc[zone < 0 ? 0 : (zone > 2 ? 2 : zone)], sizeof col);
        }
        for (int s = 0; s < 2; s++) {
            float *o = buf + ((size_t)i * 2 + (size_t)s) * 9;
            double sg = s ? -1.0 : 1.0;
            o[0] = (float)x[i];
            o[1] = (float)y[i];
            o[2] = (float)z;
            o[3] = (float)nx;
            o[4] = (float)ny;
            o[5] = (float)sg;
            memcpy(o + 6, col, sizeof col);
        }
    }
    glGenVertexArrays(1, &r->path.vao);
    glBindVertexArray(r->path.vao);
    glGenBuffers(1, &r->path.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, r->path.vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)n * 2 * 9 * sizeof(float)), buf,
                 GL_STATIC_DRAW);
    vertex_layout();
    glBindVertexArray(0);
    free(buf);
    r->path_cap = n;
    return RR_OK;
}

static int make_targets(rr_renderer *r, rr_diag *d) {
    int w = r->o.width, h = r->o.height;
    /* Colour buffers hold sRGB-encoded bytes, but as plain RGBA8: the shaders encode once per
     * pixel. An sRGB framebuffer would encode every sample on write, which made llvmpipe's 4x
     * MSAA pass about 1.5x slower; the price is a resolve that averages encoded values (edges
     * very slightly darker than a linear-light resolve). */
    /* single-sample target (resolve, or direct when msaa = 0) */
    glGenFramebuffers(1, &r->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
    glGenRenderbuffers(1, &r->rb_color);
    glBindRenderbuffer(GL_RENDERBUFFER, r->rb_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rb_color);
    {
        /* depth here too with msaa: the frame outside the vehicle's rectangles is drawn here */
        glGenRenderbuffers(1, &r->rb_depth);
        glBindRenderbuffer(GL_RENDERBUFFER, r->rb_depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  r->rb_depth);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        rr_diag_set(d, NULL, 0, "framebuffer", "complete", "incomplete", "RGBA8 target %dx%d", w,
                    h);
        return RR_EGL;
    }
    if (r->o.msaa > 0) {
        GLint maxs = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &maxs);
        int s = r->o.msaa > maxs ? maxs : r->o.msaa;
        glGenFramebuffers(1, &r->fbo_ms);
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
        glGenRenderbuffers(1, &r->rb_ms_color);
        glBindRenderbuffer(GL_RENDERBUFFER, r->rb_ms_color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  r->rb_ms_color);
        glGenRenderbuffers(1, &r->rb_ms_depth);
        glBindRenderbuffer(GL_RENDERBUFFER, r->rb_ms_depth);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  r->rb_ms_depth);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            rr_diag_set(d, NULL, 0, "msaa", "a complete multisampled framebuffer", NULL,
                        "%d samples", s);
            return RR_EGL;
        }
        GLint got = 0;
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
        r->info.samples = got;
    }
    if (r->o.shadows) {
        int sm = r->o.shadow_map_size;
        glGenTextures(1, &r->tex_shadow);
        glBindTexture(GL_TEXTURE_2D, r->tex_shadow);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, sm, sm, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_INT, NULL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        glGenFramebuffers(1, &r->fbo_shadow);
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_shadow);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, r->tex_shadow,
                               0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            rr_diag_set(d, NULL, 0, "shadow map", "a complete depth framebuffer", NULL, NULL);
            return RR_EGL;
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return RR_OK;
}

static void gl_strings(rr_render_info *info) {
    const char *s;
    s = (const char *)glGetString(GL_VENDOR);
    snprintf(info->gl_vendor, sizeof info->gl_vendor, "%s", s ? s : "");
    s = (const char *)glGetString(GL_RENDERER);
    snprintf(info->gl_renderer, sizeof info->gl_renderer, "%s", s ? s : "");
    s = (const char *)glGetString(GL_VERSION);
    snprintf(info->gl_version, sizeof info->gl_version, "%s", s ? s : "");
    s = (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION);
    snprintf(info->glsl_version, sizeof info->glsl_version, "%s", s ? s : "");
    const char *m = strstr(info->gl_version, "Mesa ");
    info->mesa_version[0] = '\0';
    if (m) {
        m += 5;
        size_t k = 0;
        while (m[k] && m[k] != ' ' && k + 1 < sizeof info->mesa_version) {
            info->mesa_version[k] = m[k];
            k++;
        }
        info->mesa_version[k] = '\0';
    }
}

int rr_renderer_create(rr_renderer **out, const rr_render_opts *o, const rr_view *view,
                       rr_diag *d) {
    *out = NULL;
    if (o->width < 16 || o->height < 16 || o->width > 8192 || o->height > 8192 ||
        (o->msaa != 0 && o->msaa != 2 && o->msaa != 4) || o->camera < 0 ||
        o->camera >= RR_CAM_COUNT || o->inset_camera < 0 || o->inset_camera >= RR_CAM_COUNT ||
        !(o->lod_px >= 0.0 && o->lod_px <= 64.0)) {
        rr_diag_set(d, NULL, 0, "render options",
                    "size 16..8192, msaa 0, 2 or 4, level-of-detail pixels 0..64", NULL, NULL);
        return RR_EINVAL;
    }
    rr_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return RR_ENOMEM;
    r->o = *o;
    if (r->o.shadow_map_size < 64)
        r->o.shadow_map_size = 1024;
    r->vv = view->veh;
    r->view = view;
    if (o->body_length > 0)
        r->vv.body_length = o->body_length;
    char bpath[512], wpath[512];
    int st = RR_OK;
    rr_mesh body = {0}, wheel = {0};
    /* meshes first: a bad file is the likeliest error and needs no GL */
    if (o->body_mesh)
        snprintf(bpath, sizeof bpath, "%s", o->body_mesh);
    else if (rr_render_find_asset("vehicle/sedan_body.gltf", bpath, sizeof bpath) != RR_OK) {
        rr_diag_set(d, "assets/vehicle/sedan_body.gltf", 0, "body mesh",
                    "the default assets or --body-mesh FILE", "not found", NULL);
        st = RR_ENOTFOUND;
        goto fail;
    }
    if (o->wheel_mesh)
        snprintf(wpath, sizeof wpath, "%s", o->wheel_mesh);
    else if (rr_render_find_asset("vehicle/wheel.gltf", wpath, sizeof wpath) != RR_OK) {
        rr_diag_set(d, "assets/vehicle/wheel.gltf", 0, "wheel mesh",
                    "the default assets or --wheel-mesh FILE", "not found", NULL);
        st = RR_ENOTFOUND;
        goto fail;
    }
    {
        /* the default assets are glTF axes, fitted; a file of the user's takes the options */
        rr_mesh_opts bo = r->o.mesh, wo;
        if (r->o.body_length > 0)
            bo.body_length = r->o.body_length;
        if (!o->body_mesh) {
            bo.axes = "gltf";
            bo.placement = RR_MESH_FIT;
            bo.units = NULL;
        }
        rr_mesh_opts_default(&wo);
        wo.max_triangles = 0;
        wo.import_mem_mib = bo.import_mem_mib;
        wo.import_cpu_s = bo.import_cpu_s;
        wo.import_in_process = bo.import_in_process;
        if (o->wheel_mesh) {
            wo.axes = r->o.mesh.axes;
            wo.units = r->o.mesh.units;
            wo.placement = r->o.mesh.placement;
        } else {
            wo.axes = "gltf";
        }
        if ((st = rr_mesh_load(&body, bpath, RR_MESH_BODY, &r->vv, &bo, &r->info.body_report, d)) ||
            (st =
                 rr_mesh_load(&wheel, wpath, RR_MESH_WHEEL, &r->vv, &wo, &r->info.wheel_report, d)))
            goto fail;
    }
    snprintf(r->info.body_mesh, sizeof r->info.body_mesh, "%s", bpath);
    snprintf(r->info.wheel_mesh, sizeof r->info.wheel_mesh, "%s", wpath);
    r->info.body_triangles = body.ntris;
    r->info.wheel_triangles = wheel.ntris;
    /* vehicle bounding radius about the body centre, for the shadow frustum */
    {
        double ex = 0.5 * (body.hi[0] - body.lo[0]), ey = 0.5 * (body.hi[1] - body.lo[1]);
        double ez = body.hi[2];
        double wy = fmax(r->vv.tf, r->vv.tr) + 0.5 * (wheel.hi[1] - wheel.lo[1]);
        ey = fmax(ey, wy);
        ex = fmax(ex, 0.5 * (r->vv.a + r->vv.b) + r->vv.tyre_radius);
        r->mesh_radius = sqrt(ex * ex + ey * ey + ez * ez) + 0.25;
        memcpy(r->body_lo, body.lo, sizeof r->body_lo);
        memcpy(r->body_hi, body.hi, sizeof r->body_hi);
        memcpy(r->wheel_lo, wheel.lo, sizeof r->wheel_lo);
        memcpy(r->wheel_hi, wheel.hi, sizeof r->wheel_hi);
    }

    if ((st = rr_glctx_create(&r->ctx, r->o.backend, &r->info, d)))
        goto fail;
    gl_strings(&r->info);
    for (int k = 0; k < RR_PROG_COUNT; k++) {
        char log[1024];
        r->prog[k] = rr_shader_program(k, log, sizeof log);
        if (!r->prog[k]) {
            rr_diag_set(d, NULL, 0, "shader", "a GLSL 3.30 compiler", r->info.gl_version, "%s",
                        log);
            st = RR_EGL;
            goto fail;
        }
        locate(r->prog[k], &r->loc[k]);
    }
    if (upload_mesh(&r->body, &body) || upload_mesh(&r->wheel, &wheel)) {
        st = RR_ENOMEM;
        goto fail;
    }
    r->info.lod_px = r->o.lod_px > 0.0 ? r->o.lod_px : 0.0;
    for (int k = 0; k < 2; k++) {
        const render_lod *c = k ? &r->wheel.lod : &r->body.lod;
        r->info.lod_levels[k] = c->n;
        for (int i = 0; i < c->n; i++) {
            r->info.lod_triangles[k][i] = (int)(c->count[i] / 3);
            r->info.lod_error_m[k][i] = c->error[i];
            r->info.lod_shade_m2[k][i] = c->shade_area[i];
        }
    }
    r->info.body_report.culled = r->body.cull;
    r->info.wheel_report.culled = r->wheel.cull;
    rr_mesh_free(&body);
    rr_mesh_free(&wheel);
    make_ground(&r->ground);
    make_patch(&r->patch);
    glGenVertexArrays(1, &r->sky_vao);
    if ((st = make_path(r, view)))
        goto fail;
    if ((st = make_targets(r, d)))
        goto fail;
    if (r->o.msaa == 0)
        r->info.samples = 0;
    r->staging = malloc((size_t)o->width * (size_t)o->height * 4);
    if (!r->staging) {
        st = RR_ENOMEM;
        goto fail;
    }
    {
        /* the free area for the vehicle, chosen at the trajectory's start */
        rr_frame *f0 = malloc(sizeof *f0);
        if (!f0) {
            st = RR_ENOMEM;
            goto fail;
        }
        rr_view_frame(view, view->t0, f0);
        choose_view_box(r, f0);
        free(f0);
    }
    double az = SUN_AZIMUTH_DEG * RR_DEG, el = SUN_ELEVATION_DEG * RR_DEG;
    r->sun_dir[0] = cos(el) * cos(az);
    r->sun_dir[1] = cos(el) * sin(az);
    r->sun_dir[2] = sin(el);
    if (r->o.inset) {
        snprintf(r->info.inset_label, sizeof r->info.inset_label, "%s view",
                 rr_camera_name(r->o.inset_camera));
        if (o->inset_box[2] > 16 && o->inset_box[3] > 16 && o->inset_box[0] >= 2 &&
            o->inset_box[1] >= 2 && o->inset_box[0] + o->inset_box[2] + 2 <= o->width &&
            o->inset_box[1] + o->inset_box[3] + 2 <= o->height) {
            r->inset_x = o->inset_box[0];
            r->inset_y = o->inset_box[1];
            r->inset_w = o->inset_box[2];
            r->inset_h = o->inset_box[3];
        } else {
            r->inset_w = o->width * 3 / 10;
            r->inset_h = o->height * 3 / 10;
            r->inset_x = o->width - r->inset_w - o->width / 64;
            r->inset_y = o->height * 4 / 10;
        }
    }
    if (glGetError() != GL_NO_ERROR) {
        rr_diag_set(d, NULL, 0, "OpenGL", "no error while creating resources", NULL, NULL);
        st = RR_EGL;
        goto fail;
    }
    *out = r;
    return RR_OK;
fail:
    rr_mesh_free(&body);
    rr_mesh_free(&wheel);
    rr_renderer_destroy(r);
    return st;
}

void rr_renderer_destroy(rr_renderer *r) {
    if (!r)
        return;
    /* the names below are this context's: make it (and its GL table) current first */
    if (r->ctx && rr_glctx_make_current(r->ctx) == RR_OK) {
        free_mesh(&r->body);
        free_mesh(&r->wheel);
        free_mesh(&r->ground);
        free_mesh(&r->patch);
        free_mesh(&r->path);
        if (r->sky_vao)
            glDeleteVertexArrays(1, &r->sky_vao);
        GLuint fbos[3] = {r->fbo_ms, r->fbo, r->fbo_shadow};
        GLuint rbs[4] = {r->rb_ms_color, r->rb_ms_depth, r->rb_color, r->rb_depth};
        glDeleteFramebuffers(3, fbos);
        glDeleteRenderbuffers(4, rbs);
        if (r->tex_shadow)
            glDeleteTextures(1, &r->tex_shadow);
        for (int k = 0; k < RR_PROG_COUNT; k++)
            if (r->prog[k])
                glDeleteProgram(r->prog[k]);
    }
    rr_glctx_destroy(r->ctx);
    free(r->staging);
    free(r);
}

const rr_render_info *rr_renderer_info(const rr_renderer *r) { return &r->info; }

/* ---------------------------------------------------------------- per frame */
/* the level of detail of mesh g drawn with model matrix m in view lc (render_lod.h): 0 with the
 * level of detail off */
static int lod_level(const rr_renderer *r, const gpu_mesh *g, const double m[16],
                     const lod_cam *lc) {
    if (g->lod.n <= 1 || !(r->o.lod_px > 0.0))
        return 0;
    double c[3], s = 0.0;
    rr_mat4_apply(m, g->lod.centre, c);
    for (int j = 0; j < 3; j++) /* the largest column norm: the matrix's largest scale */
        s = fmax(s, sqrt(m[4 * j] * m[4 * j] + m[4 * j + 1] * m[4 * j + 1] +
                         m[4 * j + 2] * m[4 * j + 2]));
    double allowed;
    if (lc->ortho)
        allowed = r->o.lod_px * lc->texel;
    else
        allowed = render_lod_allowed_persp(lc->eye, lc->fwd, lc->f_px, r->o.lod_px, NEAR_PLANE, c,
                                           g->lod.radius * s);
    /* shaded views: at most LOD_SHADE_PX2 pixels of surface shaded with a normal turned by
     * more than 10 degrees; allowed / lod_px is the size of a pixel at the sphere's nearest
     * point (mesh units). The shadow map holds depth alone: no normals. */
    double mpp = allowed / r->o.lod_px / (s > 0.0 ? s : 1.0);
    return render_lod_pick(&g->lod, s > 0.0 ? allowed / s : 0.0,
                           lc->ortho ? INFINITY : LOD_SHADE_PX2 * mpp * mpp);
}

static void lod_cam_persp(const rr_camera *cam, double f_px, lod_cam *lc) {
    double n = 0.0;
    memset(lc, 0, sizeof *lc);
    for (int a = 0; a < 3; a++) {
        lc->eye[a] = cam->eye[a];
        lc->fwd[a] = cam->target[a] - cam->eye[a];
        n += lc->fwd[a] * lc->fwd[a];
    }
    n = sqrt(n);
    for (int a = 0; a < 3; a++)
        lc->fwd[a] = n > 0.0 ? lc->fwd[a] / n : 0.0;
    lc->f_px = n > 0.0 ? f_px : 0.0;
}

/* mirrored: a model matrix whose upper 3x3 has a negative determinant turns the winding round;
 * level: the level of detail (lod_level), counted into the frame's triangles of view */
static void draw_mesh_culled(rr_renderer *r, const gpu_mesh *g, const double m[16], int level,
                             int view) {
    double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) +
                 m[8] * (m[1] * m[6] - m[2] * m[5]);
    if (g->cull) {
        glEnable(GL_CULL_FACE);
        glFrontFace(det < 0.0 ? GL_CW : GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glBindVertexArray(g->vao);
    const size_t first = level > 0 ? g->lod.first[level] : 0;
    const GLsizei count = level > 0 ? (GLsizei)g->lod.count[level] : g->nidx;
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, (void *)(first * sizeof(unsigned)));
    r->triangles[view] += count / 3;
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

static void wheel_model(const rr_frame *f, int i, double m[16]) {
    memcpy(m, f->wheel[i].m, 16 * sizeof m[0]);
    if (i % 2 == 1) { /* right side: mirror so the rim face points outward */
        double s[16];
        rr_mat4_scale(s, 1.0, -1.0, 1.0);
        rr_mat4_post(m, s);
    }
}

/* light frustum: orthographic, fitted to the vehicle's bounding sphere */
static void fit_light(rr_renderer *r, const rr_frame *f) {
    double c[3], p[3] = {0.5 * (r->vv.a - r->vv.b), 0.0, 0.7};
    rr_mat4_apply(f->ground, p, c);
    double dist = 20.0, rad = r->mesh_radius;
    double eye[3] = {c[0] + dist * r->sun_dir[0], c[1] + dist * r->sun_dir[1],
                     c[2] + dist * r->sun_dir[2]};
    double up[3] = {0.0, 0.0, 1.0}, v[16], pr[16];
    rr_mat4_look_at(v, eye, c, up);
    rr_mat4_ortho(pr, -rad, rad, -rad, rad, dist - rad - 1.0, dist + rad + 1.0);
    rr_mat4_mul(r->light_vp, pr, v);
    /* the rectangle in the light's axes (s, u: rows of the view matrix) that holds what casts
     * a shadow (the boxes of the body and the wheels: what the shadow pass draws), cast along
     * the sun onto the road: outside it the shadow map says "lit", so the road there needs no
     * lookups. 5 cm more each way (8 texels of the 2x2 filter at 1024), never beyond the
     * frustum's square cross-section (2 % more). A strip order quad. */
    const double s[3] = {v[0], v[4], v[8]}, u[3] = {v[1], v[5], v[9]}, k = 1.02 * rad;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (int b = 0; b < 1 + 4 * (r->o.wheels != 0); b++) {
        double m[16];
        if (b)
            wheel_model(f, b - 1, m);
        else
            memcpy(m, f->body, sizeof m);
        const double *blo = b ? r->wheel_lo : r->body_lo, *bhi = b ? r->wheel_hi : r->body_hi;
        for (int cn = 0; cn < 8; cn++) {
            double x[3] = {cn & 1 ? bhi[0] : blo[0], cn & 2 ? bhi[1] : blo[1],
                           cn & 4 ? bhi[2] : blo[2]},
                   wpt[3];
            rr_mat4_apply(m, x, wpt);
            double ds = 0.0, du = 0.0;
            for (int i = 0; i < 3; i++) {
                ds += s[i] * (wpt[i] - c[i]);
                du += u[i] * (wpt[i] - c[i]);
            }
            lo[0] = fmin(lo[0], ds);
            hi[0] = fmax(hi[0], ds);
            lo[1] = fmin(lo[1], du);
            hi[1] = fmax(hi[1], du);
        }
    }
    for (int i = 0; i < 2; i++) {
        lo[i] = isfinite(lo[i]) ? fmax(lo[i] - 0.05, -k) : -k;
        hi[i] = isfinite(hi[i]) ? fmin(hi[i] + 0.05, k) : k;
    }
    for (int q = 0; q < 4; q++) {
        double a = (q & 1) ? hi[0] : lo[0], b = (q & 2) ? hi[1] : lo[1], pt[3];
        for (int i = 0; i < 3; i++)
            pt[i] = c[i] + a * s[i] + b * u[i];
        double t = pt[2] / r->sun_dir[2];
        for (int i = 0; i < 3; i++)
            r->patch_q[q * 3 + i] = (float)(pt[i] - t * r->sun_dir[i]);
        r->patch_q[q * 3 + 2] = 0.0f;
    }
}

static void shadow_pass(rr_renderer *r, const rr_frame *f) {
    const prog_loc *l = &r->loc[RR_PROG_SHADOW];
    int sm = r->o.shadow_map_size;
    glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_shadow);
    glViewport(0, 0, sm, sm);
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glUseProgram(r->prog[RR_PROG_SHADOW]);
    set_mat4(l->light_vp, r->light_vp);
    set_mat4(l->model, f->body);
    /* the light's view: orthographic over 2 mesh_radius, sm texels */
    lod_cam lc;
    memset(&lc, 0, sizeof lc);
    lc.ortho = 1;
    lc.texel = 2.0 * r->mesh_radius / sm;
    draw_mesh_culled(r, &r->body, f->body, lod_level(r, &r->body, f->body, &lc), VIEW_SHADOW);
    for (int i = 0; i < 4 * (r->o.wheels != 0); i++) {
        double m[16];
        wheel_model(f, i, m);
        set_mat4(l->model, m);
        draw_mesh_culled(r, &r->wheel, m, lod_level(r, &r->wheel, m, &lc), VIEW_SHADOW);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
}

static const float fog_color[3] = {0.62f, 0.72f, 0.85f};

/* linear light to sRGB, for clear colours (the shaders encode their own output) */
static float srgb_encode(float c) {
    double x = c < 0.0f ? 0.0 : (c > 1.0f ? 1.0 : (double)c);
    return (float)(x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055);
}

static void common_uniforms(const rr_renderer *r, const prog_loc *l, const double vp[16],
                            const double eye[3]) {
    set_mat4(l->vp, vp);
    set_mat4(l->light_vp, r->light_vp);
    if (l->eye >= 0)
        glUniform3f(l->eye, (float)eye[0], (float)eye[1], (float)eye[2]);
    if (l->sun_dir >= 0)
        glUniform3f(l->sun_dir, (float)r->sun_dir[0], (float)r->sun_dir[1], (float)r->sun_dir[2]);
    if (l->sun_color >= 0)
        glUniform3f(l->sun_color, 2.9f, 2.75f, 2.5f);
    if (l->sky_amb >= 0)
        glUniform3f(l->sky_amb, 0.42f, 0.50f, 0.62f);
    if (l->ground_amb >= 0)
        glUniform3f(l->ground_amb, 0.16f, 0.15f, 0.14f);
    if (l->fog >= 0)
        glUniform3f(l->fog, fog_color[0], fog_color[1], fog_color[2]);
    if (l->shadow >= 0)
        glUniform1i(l->shadow, 0);
    if (l->shadow_on >= 0)
        glUniform1i(l->shadow_on, r->o.shadows ? 1 : 0);
    if (l->shadow_bias >= 0)
        glUniform1f(l->shadow_bias, 0.0008f);
}

void rr_render_set_lod(rr_renderer *r, double px) {
    r->o.lod_px = px > 0.0 && px <= 64.0 ? px : 0.0;
    r->info.lod_px = r->o.lod_px;
}

void rr_render_set_ghost(rr_renderer *r, const rr_frame *ghost) {
    r->has_ghost = ghost != NULL;
    if (ghost)
        r->ghost = *ghost;
}

/* the ghost vehicle, translucent, depth-tested against the scene: where the main vehicle is in
 * front of it (or coincides with it: the ghost is pushed back by a polygon offset) the main
 * vehicle stays solid. A depth-only pass first keeps the ghost's nearest surface per pixel, so
 * each pixel blends exactly once with what lies behind it, in the target's sRGB-encoded values. */
static void draw_ghost(rr_renderer *r, const double vp[16], const double eye[3], const lod_cam *lc,
                       int view) {
    const rr_frame *g = &r->ghost;
    const prog_loc *l = &r->loc[RR_PROG_LIT];
    glUseProgram(r->prog[RR_PROG_LIT]);
    common_uniforms(r, l, vp, eye);
    glUniform3f(l->tint, r->o.ghost_color[0], r->o.ghost_color[1], r->o.ghost_color[2]);
    glUniform1f(l->tint_amount, 1.0f);
    glUniform3f(l->emissive, 0.12f, 0.10f, 0.01f); /* a faint glow: readable in shade too */
    glUniform1f(l->gloss, 0.5f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 8.0f);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0) {
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        } else {
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDepthFunc(GL_LEQUAL);
            glDepthMask(GL_FALSE);
            glEnable(GL_BLEND);
            glBlendColor(0.0f, 0.0f, 0.0f, (float)r->o.ghost_alpha);
            glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
        }
        set_mat4(l->model, g->body);
        set_normal_mat(l->normal_mat, g->body);
        draw_mesh_culled(r, &r->body, g->body, lod_level(r, &r->body, g->body, lc), view);
        for (int i = 0; i < 4 * (r->o.wheels != 0); i++) {
            double m[16];
            wheel_model(g, i, m);
            set_mat4(l->model, m);
            set_normal_mat(l->normal_mat, m);
            draw_mesh_culled(r, &r->wheel, m, lod_level(r, &r->wheel, m, lc), view);
        }
    }
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

/* the path so far, after the road: blended by its coverage (the path shader), not written to
 * depth. vh: the viewport's height in pixels; k: the clip-space scale of the view (frame_into) */
static void draw_path(rr_renderer *r, const rr_frame *f, const rr_camera *cam, const double vp[16],
                      int vh, double k) {
    if (!(r->o.draw_path && r->path.vao && f->path_n >= 2))
        return;
    int n = f->path_n < r->path_cap ? f->path_n : r->path_cap;
    const prog_loc *l = &r->loc[RR_PROG_PATH];
    glUseProgram(r->prog[RR_PROG_PATH]);
    common_uniforms(r, l, vp, cam->eye);
    glUniform1f(l->tint_amount, 0.0f);
    glUniform3f(l->emissive, 0.0f, 0.0f, 0.0f);
    glUniform1f(l->gloss, 0.0f);
    glUniform1f(l->half_width, (float)PATH_HALF_WIDTH);
    glUniform1f(l->pix_world, (float)(2.0 * tan(0.5 * cam->fovy) / (vh * (k > 0.0 ? k : 1.0))));
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(r->path.vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * n);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

/* The rows of viewport vw (GL origin) from which up the sky can show: those the road's quad
 * (origin o, drawn with vp) leaves uncovered lie at or above the returned row. The quad is
 * clipped at the near plane and projected; being convex, its upper boundary is a concave
 * function of x and its lower one convex, so the viewport's two edge columns decide: if the
 * road covers the bottom row at both, the sky starts above the lower of the two tops. vw[1]
 * when in doubt, vw[1] + vw[3] when the road covers everything. */
static int sky_first_row(const double vp[16], const double o[2], const int vw[4]) {
    const double half = GROUND_HALF;
    double in[4][4], out[8][4];
    for (int q = 0; q < 4; q++) {
        static const int ord[4] = {0, 1, 3, 2}; /* the strip's corners in polygon order */
        int c = ord[q];
        double x = o[0] + ((c & 1) ? half : -half), y = o[1] + ((c & 2) ? half : -half);
        for (int i = 0; i < 4; i++)
            in[q][i] = vp[i] * x + vp[4 + i] * y + vp[12 + i];
    }
    int n = 0;
    for (int q = 0; q < 4; q++) { /* keep z >= -w */
        const double *a = in[q], *b = in[(q + 1) % 4];
        double da = a[2] + a[3], db = b[2] + b[3];
        if (da >= 0.0)
            memcpy(out[n++], a, sizeof in[0]);
        if ((da >= 0.0) != (db >= 0.0)) {
            double t = da / (da - db);
            for (int i = 0; i < 4; i++)
                out[n][i] = a[i] + t * (b[i] - a[i]);
            n++;
        }
    }
    if (n < 3)
        return vw[1];
    double sx[8], sy[8];
    for (int k = 0; k < n; k++) {
        if (!(out[k][3] > 1e-9))
            return vw[1];
        sx[k] = vw[0] + (0.5 * out[k][0] / out[k][3] + 0.5) * vw[2];
        sy[k] = vw[1] + (0.5 * out[k][1] / out[k][3] + 0.5) * vw[3];
    }
    double first = INFINITY;
    for (int e = 0; e < 2; e++) {
        double X = e ? vw[0] + vw[2] - 0.5 : vw[0] + 0.5, y0 = INFINITY, y1 = -INFINITY;
        for (int k = 0; k < n; k++) {
            int j = (k + 1) % n;
            double xa = sx[k], xb = sx[j];
            if ((xa <= X && X <= xb) || (xb <= X && X <= xa)) {
                double t = xb != xa ? (X - xa) / (xb - xa) : 0.0, y = sy[k] + t * (sy[j] - sy[k]);
                y0 = fmin(y0, xb != xa ? y : fmin(sy[k], sy[j]));
                y1 = fmax(y1, xb != xa ? y : fmax(sy[k], sy[j]));
            }
        }
        if (!(y1 >= y0) || y0 > vw[1] + 0.5)
            return vw[1];
        first = fmin(first, y1);
    }
    double row = floor(first) - 2.0;
    return row < vw[1] ? vw[1] : (row > vw[1] + vw[3] ? vw[1] + vw[3] : (int)row);
}

/* one view (main or inset) into viewport vw (GL origin, the one set), with scissor sc in
 * force (NULL: none); vehicle = 0 leaves out the vehicle and the ghost (their rectangles are
 * drawn multisampled) */
static void draw_view(rr_renderer *r, const rr_frame *f, const rr_camera *cam, double aspect,
                      const double adj[16], const int vw[4], const int *sc, int vehicle, int view) {
    const int vh = vw[3];
    double v[16], p0[16], p[16], vp[16];
    rr_mat4_look_at(v, cam->eye, cam->target, cam->up);
    rr_mat4_perspective(p0, cam->fovy, aspect, NEAR_PLANE, FAR_PLANE);
    if (adj)
        rr_mat4_mul(p, adj, p0);
    else
        memcpy(p, p0, sizeof p);
    rr_mat4_mul(vp, p, v);
    /* the level of detail: pixels per unit at distance 1 (the framing's zoom adj[0] included) */
    lod_cam lc;
    lod_cam_persp(cam, (adj ? adj[0] : 1.0) * 0.5 * vh / tan(0.5 * cam->fovy), &lc);

    /* front to back, so that early depth tests skip hidden fragments (with MSAA every shaded
     * fragment is costly on llvmpipe): vehicle, ground, the path blended onto it, then the sky
     * behind everything */
    /* lit geometry: body, wheels */
    const prog_loc *l = &r->loc[RR_PROG_LIT];
    if (vehicle) {
        glUseProgram(r->prog[RR_PROG_LIT]);
        common_uniforms(r, l, vp, cam->eye);
        glUniform3f(l->tint, 1.0f, 0.42f, 0.02f);
        set_mat4(l->model, f->body);
        set_normal_mat(l->normal_mat, f->body);
        glUniform1f(l->tint_amount, 0.0f);
        glUniform3f(l->emissive, 0.0f, 0.0f, 0.0f);
        glUniform1f(l->gloss, 1.0f);
        draw_mesh_culled(r, &r->body, f->body, lod_level(r, &r->body, f->body, &lc), view);
        glUniform1f(l->gloss, 0.3f);
        for (int i = 0; i < 4 * (r->o.wheels != 0); i++) {
            double m[16];
            wheel_model(f, i, m);
            set_mat4(l->model, m);
            set_normal_mat(l->normal_mat, m);
            int lifted = f->wheel[i].lifted;
            glUniform1f(l->tint_amount, lifted ? 0.6f : 0.0f);
            if (lifted)
                glUniform3f(l->emissive, 0.20f, 0.07f, 0.0f);
            else
                glUniform3f(l->emissive, 0.0f, 0.0f, 0.0f);
            draw_mesh_culled(r, &r->wheel, m, lod_level(r, &r->wheel, m, &lc), view);
        }
    }
    /* the road: first the patch the shadow map covers, marked in the stencil buffer, then the
     * grid centred under the camera's target where the patch is not (a polygon offset alone let
     * the two fight in rows of pixels: the clipped 800 m quad interpolates depth differently)
     * (the two shade alike where they meet) */
    {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glEnable(GL_STENCIL_TEST);
        if (r->o.shadows) {
            const prog_loc *lp = &r->loc[RR_PROG_GROUND_SHADOW];
            glUseProgram(r->prog[RR_PROG_GROUND_SHADOW]);
            common_uniforms(r, lp, vp, cam->eye);
            glUniform3f(lp->origin, 0.0f, 0.0f, 0.0f);
            glBindVertexArray(r->patch.vao);
            glStencilFunc(GL_ALWAYS, 1, 0xff);
            glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
            glPolygonOffset(1.0f, 4.0f);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
        glStencilFunc(GL_EQUAL, 0, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        const prog_loc *lg = &r->loc[RR_PROG_GROUND];
        glUseProgram(r->prog[RR_PROG_GROUND]);
        common_uniforms(r, lg, vp, cam->eye);
        glUniform3f(lg->origin, (float)cam->target[0], (float)cam->target[1], 0.0f);
        glPolygonOffset(1.0f, 16.0f);
        glBindVertexArray(r->ground.vao);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    draw_path(r, f, cam, vp, vh, adj ? adj[0] : 1.0);

    /* sky: the view ray per pixel through the inverse of (projection * rotation) */
    {
        double rot[16], inv[16];
        memcpy(rot, v, sizeof rot);
        rot[12] = rot[13] = rot[14] = 0.0;
        /* inverse of a perspective * rotation: R^T * P^-1 */
        double pinv[16] = {0}, pi0[16] = {0};
        pi0[0] = 1.0 / p0[0];
        pi0[5] = 1.0 / p0[5];
        pi0[11] = 1.0 / p0[14];
        pi0[14] = -1.0;
        pi0[15] = p0[10] / p0[14];
        if (adj) {
            /* (A P)^-1 = P^-1 A^-1; A scales x, y by k and adds (tx, ty) w */
            double ai[16];
            rr_mat4_identity(ai);
            ai[0] = ai[5] = 1.0 / adj[0];
            ai[12] = -adj[12] / adj[0];
            ai[13] = -adj[13] / adj[5];
            rr_mat4_mul(pinv, pi0, ai);
        } else {
            memcpy(pinv, pi0, sizeof pinv);
        }
        double rt[16];
        rr_mat4_identity(rt);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                rt[b * 4 + a] = rot[a * 4 + b];
        rr_mat4_mul(inv, rt, pinv);
        const prog_loc *ls = &r->loc[RR_PROG_SKY];
        glUseProgram(r->prog[RR_PROG_SKY]);
        set_mat4(ls->inv_vp, inv);
        glUniform3f(ls->eye, 0.0f, 0.0f, 0.0f);
        glUniform3f(ls->sun_dir, (float)r->sun_dir[0], (float)r->sun_dir[1], (float)r->sun_dir[2]);
        glUniform3f(ls->fog, fog_color[0], fog_color[1], fog_color[2]);
        glDepthFunc(GL_LEQUAL); /* at the far plane: only where nothing else was drawn */
        glDepthMask(GL_FALSE);
        glBindVertexArray(r->sky_vao);
        /* only the rows above the road: llvmpipe would depth-test every block of the view */
        const double o[2] = {cam->target[0], cam->target[1]};
        int y0 = sky_first_row(vp, o, vw), q[4] = {vw[0], y0, vw[2], vw[1] + vw[3] - y0};
        if (q[3] > 0 && (!sc || rect_clip(q, sc, q))) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(q[0], q[1], q[2], q[3]);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            if (sc)
                glScissor(sc[0], sc[1], sc[2], sc[3]);
            else
                glDisable(GL_SCISSOR_TEST);
        }
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
    }
    if (r->has_ghost && vehicle)
        draw_ghost(r, vp, cam->eye, &lc, view);
}

/* The main camera for frame f and the clip-space adjustment that frames the vehicle into
 * o.view_box: the vehicle's box (body box corners, wheels as boxes of the tyre radius, a margin
 * for the lift labels) projected, then scaled about the centre by k <= 1 only where it would not
 * fit, and shifted so its centre lies at the free area's centre. Identity without a view box,
 * with a fixed camera or when part of the vehicle is behind the camera. */
static double frame_into(const rr_renderer *r, const rr_frame *f, const rr_camera *cam,
                         const int vb[4], double adj[16]);

static void main_camera(const rr_renderer *r, const rr_frame *f, rr_camera *cam, double adj[16]) {
    rr_mat4_identity(adj);
    if (r->o.fixed_camera) {
        *cam = *r->o.fixed_camera;
        return;
    }
    rr_view_camera(r->view, f, r->o.camera, cam);
    frame_into(r, f, cam, r->vbox, adj);
}

/* the one free area of the two in o.view_box that holds the vehicle largest at frame f */
static void choose_view_box(rr_renderer *r, const rr_frame *f) {
    double best = -1.0;
    memset(r->vbox, 0, sizeof r->vbox);
    if (r->o.fixed_camera)
        return;
    for (int k = 0; k < 2; k++) {
        double adj[16];
        rr_camera cam;
        if (r->o.view_box[k][2] <= 0 || r->o.view_box[k][3] <= 0)
            continue;
        rr_view_camera(r->view, f, r->o.camera, &cam);
        double z = frame_into(r, f, &cam, r->o.view_box[k], adj);
        if (z > best + 1e-9) {
            best = z;
            memcpy(r->vbox, r->o.view_box[k], sizeof r->vbox);
        }
    }
}

/* fills adj for free area vb and returns its scale k (1 without reframing, 0 if vb is empty) */
static double frame_into(const rr_renderer *r, const rr_frame *f, const rr_camera *cam,
                         const int vb[4], double adj[16]) {
    const int w = r->o.width, h = r->o.height;
    rr_mat4_identity(adj);
    if (vb[2] <= 0 || vb[3] <= 0)
        return 0.0;
    double v[16], p[16], vp[16];
    rr_mat4_look_at(v, cam->eye, cam->target, cam->up);
    rr_mat4_perspective(p, cam->fovy, (double)w / (double)h, NEAR_PLANE, FAR_PLANE);
    rr_mat4_mul(vp, p, v);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    double pts[8 + 4 * 8][3];
    int n = 0;
    for (int c = 0; c < 8; c++) {
        double b[3] = {c & 1 ? r->body_hi[0] : r->body_lo[0], c & 2 ? r->body_hi[1] : r->body_lo[1],
                       c & 4 ? r->body_hi[2] : r->body_lo[2]};
        rr_mat4_apply(f->body, b, pts[n++]);
    }
    const double R = r->vv.tyre_radius;
    for (int i = 0; i < 4 * (r->o.wheels != 0); i++)
        for (int c = 0; c < 8; c++) {
            const double *q = f->wheel[i].centre;
            pts[n][0] = q[0] + (c & 1 ? R : -R);
            pts[n][1] = q[1] + (c & 2 ? R : -R);
            pts[n][2] = q[2] + (c & 4 ? R : -R);
            n++;
        }
    for (int k = 0; k < n; k++) {
        double ndc[3] = {0.0, 0.0, 0.0};
        if (!(rr_mat4_project(vp, pts[k], ndc) > 0.0) || !isfinite(ndc[0]) || !isfinite(ndc[1]))
            return 1.0;
        x0 = fmin(x0, ndc[0]);
        x1 = fmax(x1, ndc[0]);
        y0 = fmin(y0, ndc[1]);
        y1 = fmax(y1, ndc[1]);
    }
    /* the free area in NDC, less a margin of 3 % of the frame's height (lift rings) */
    const double mx = 2.0 * 0.03 * h / w, my = 2.0 * 0.03;
    const double fx0 = 2.0 * vb[0] / w - 1.0 + mx, fx1 = 2.0 * (vb[0] + vb[2]) / w - 1.0 - mx;
    const double fy0 = 1.0 - 2.0 * (vb[1] + vb[3]) / h + my, fy1 = 1.0 - 2.0 * vb[1] / h - my;
    if (!(fx1 > fx0) || !(fy1 > fy0) || !(x1 > x0) || !(y1 > y0))
        return 0.0;
    double k = fmin(1.0, fmin((fx1 - fx0) / (x1 - x0), (fy1 - fy0) / (y1 - y0)));
    adj[0] = adj[5] = k;
    adj[12] = 0.5 * (fx0 + fx1) - k * 0.5 * (x0 + x1);
    adj[13] = 0.5 * (fy0 + fy1) - k * 0.5 * (y0 + y1);
    return k;
}

/* ---------------------------------------------------------------- multisampling by rectangle
 * With msaa, only the vehicle's rectangles (main view, inset view: its projected boxes, and the
 * ghost's, plus a margin) are drawn multisampled; the rest of the frame single-sampled. Outside
 * them nothing has a geometric edge that multisampling would smooth: the road's lines and the
 * path ribbon are antialiased by the shaders, the inset's frame is pixel-aligned, the horizon
 * meets the sky in the fog colour. A pixel with one surface is the same either way (the shaders
 * run once per pixel, at its centre, and the resolve averages equal samples), so the frame is
 * that of full multisampling up to the path's edges. When the rectangles would cover most of
 * the frame, or part of the vehicle is behind a camera, the whole frame is multisampled. */
#define MS_MARGIN_PX 2

typedef struct frame_views {
    rr_camera cam, icam;
    double adj[16], vp[16], ivp[16];
    int inset;      /* an inset is drawn */
    int ibox[4];    /* the inset's viewport, GL origin (x, y, w, h) */
    int iborder[4]; /* the inset with its frame */
    int full;       /* multisample the whole frame */
    int rect[2][4]; /* the multisampled rectangles, GL origin */
    int nrect;
    int main_rect, inset_rect; /* the vehicle of that view lies in the rectangles */
} frame_views;

static void view_vp(const rr_camera *cam, double aspect, const double adj[16], double vp[16]) {
    double v[16], p0[16], p[16];
    rr_mat4_look_at(v, cam->eye, cam->target, cam->up);
    rr_mat4_perspective(p0, cam->fovy, aspect, NEAR_PLANE, FAR_PLANE);
    if (adj)
        rr_mat4_mul(p, adj, p0);
    else
        memcpy(p, p0, sizeof p);
    rr_mat4_mul(vp, p, v);
}

static int rect_clip(const int a[4], const int b[4], int out[4]) {
    int x0 = a[0] > b[0] ? a[0] : b[0], y0 = a[1] > b[1] ? a[1] : b[1];
    int x1 = a[0] + a[2] < b[0] + b[2] ? a[0] + a[2] : b[0] + b[2];
    int y1 = a[1] + a[3] < b[1] + b[3] ? a[1] + a[3] : b[1] + b[3];
    out[0] = x0;
    out[1] = y0;
    out[2] = x1 > x0 ? x1 - x0 : 0;
    out[3] = y1 > y0 ? y1 - y0 : 0;
    return out[2] > 0 && out[3] > 0;
}

static int rect_inside(const int a[4], const int b[4]) {
    return a[0] >= b[0] && a[1] >= b[1] && a[0] + a[2] <= b[0] + b[2] && a[1] + a[3] <= b[1] + b[3];
}

/* box lo..hi placed by m, projected by vp: grows the pixel bounds (x0, y0, x1, y1) in viewport
 * vw[4]; 0 when a corner is not in front of the camera */
static int grow_box(const double m[16], const double lo[3], const double hi[3], const double vp[16],
                    const int vw[4], double bb[4]) {
    for (int c = 0; c < 8; c++) {
        double b[3] = {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]};
        double w[3], ndc[3] = {0.0, 0.0, 0.0};
        rr_mat4_apply(m, b, w);
        if (!(rr_mat4_project(vp, w, ndc) > 1e-3) || !isfinite(ndc[0]) || !isfinite(ndc[1]))
            return 0;
        double px = vw[0] + (0.5 * ndc[0] + 0.5) * vw[2], py = vw[1] + (0.5 * ndc[1] + 0.5) * vw[3];
        bb[0] = fmin(bb[0], px);
        bb[1] = fmin(bb[1], py);
        bb[2] = fmax(bb[2], px);
        bb[3] = fmax(bb[3], py);
    }
    return 1;
}

/* the rectangle (GL origin) of the vehicle of f, and the ghost's, drawn with vp into viewport
 * vw, with a margin, clipped to it: 1 with out set, 0 when off the view, -1 when a corner is
 * behind the camera */
static int vehicle_rect(const rr_renderer *r, const rr_frame *f, const double vp[16],
                        const int vw[4], int out[4]) {
    double bb[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int g = 0; g < 1 + r->has_ghost; g++) {
        const rr_frame *v = g ? &r->ghost : f;
        if (!grow_box(v->body, r->body_lo, r->body_hi, vp, vw, bb))
            return -1;
        for (int i = 0; i < 4 * (r->o.wheels != 0); i++) {
            double m[16];
            wheel_model(v, i, m);
            if (!grow_box(m, r->wheel_lo, r->wheel_hi, vp, vw, bb))
                return -1;
        }
    }
    double x0 = floor(bb[0]) - MS_MARGIN_PX, y0 = floor(bb[1]) - MS_MARGIN_PX;
    double x1 = ceil(bb[2]) + MS_MARGIN_PX, y1 = ceil(bb[3]) + MS_MARGIN_PX;
    x0 = fmax(x0, vw[0]);
    y0 = fmax(y0, vw[1]);
    x1 = fmin(x1, vw[0] + vw[2]);
    y1 = fmin(y1, vw[1] + vw[3]);
    if (!(x1 > x0) || !(y1 > y0))
        return 0;
    out[0] = (int)x0;
    out[1] = (int)y0;
    out[2] = (int)(x1 - x0);
    out[3] = (int)(y1 - y0);
    return 1;
}

/* cameras, matrices and (with msaa) the multisampled rectangles of frame f */
static void frame_setup(rr_renderer *r, const rr_frame *f, frame_views *fv) {
    const int w = r->o.width, h = r->o.height;
    memset(fv, 0, sizeof *fv);
    main_camera(r, f, &fv->cam, fv->adj);
    view_vp(&fv->cam, (double)w / (double)h, fv->adj, fv->vp);
    memcpy(r->main_vp, fv->vp, sizeof fv->vp);
    fv->inset = r->o.inset && r->inset_w > 16;
    if (fv->inset) {
        const int b = 2;
        fv->ibox[0] = r->inset_x;
        fv->ibox[1] = h - r->inset_y - r->inset_h;
        fv->ibox[2] = r->inset_w;
        fv->ibox[3] = r->inset_h;
        fv->iborder[0] = fv->ibox[0] - b;
        fv->iborder[1] = fv->ibox[1] - b;
        fv->iborder[2] = fv->ibox[2] + 2 * b;
        fv->iborder[3] = fv->ibox[3] + 2 * b;
        rr_view_camera(r->view, f, r->o.inset_camera, &fv->icam);
        view_vp(&fv->icam, (double)r->inset_w / (double)r->inset_h, NULL, fv->ivp);
    }
    if (!r->o.msaa)
        return;
    const int frame[4] = {0, 0, w, h};
    int q[4], k = vehicle_rect(r, f, fv->vp, frame, q);
    if (k < 0) {
        fv->full = 1;
        return;
    }
    fv->main_rect = 1;
    if (k > 0)
        memcpy(fv->rect[fv->nrect++], q, sizeof q);
    if (fv->inset) {
        k = vehicle_rect(r, f, fv->ivp, fv->ibox, q);
        if (k < 0)
            memcpy(q, fv->ibox, sizeof q);
        fv->inset_rect = 1;
        if (k != 0)
            memcpy(fv->rect[fv->nrect++], q, sizeof q);
    }
    if (fv->nrect == 2) {
        int c[4];
        if (rect_clip(fv->rect[0], fv->rect[1], c)) { /* overlapping: their bounding box */
            int x0 = fv->rect[0][0] < q[0] ? fv->rect[0][0] : q[0];
            int y0 = fv->rect[0][1] < q[1] ? fv->rect[0][1] : q[1];
            int x1 = fv->rect[0][0] + fv->rect[0][2] > q[0] + q[2] ? fv->rect[0][0] + fv->rect[0][2]
                                                                   : q[0] + q[2];
            int y1 = fv->rect[0][1] + fv->rect[0][3] > q[1] + q[3] ? fv->rect[0][1] + fv->rect[0][3]
                                                                   : q[1] + q[3];
            const int u[4] = {x0, y0, x1 - x0, y1 - y0};
            memcpy(fv->rect[0], u, sizeof u);
            fv->nrect = 1;
        }
    }
    long area = 0;
    for (int i = 0; i < fv->nrect; i++)
        area += (long)fv->rect[i][2] * fv->rect[i][3];
    if (2 * area > (long)w * h)
        fv->full = 1;
}

/* depth 0 in each hole (within `within`, if given): nothing is drawn there afterwards; the
 * scissor is left as `restore` says (NULL: disabled) */
static void punch_holes(int (*holes)[4], int nholes, const int *within, const int *restore) {
    if (!nholes)
        return;
    glEnable(GL_SCISSOR_TEST);
    glClearDepth(0.0);
    for (int k = 0; k < nholes; k++) {
        int c[4];
        if (within ? rect_clip(holes[k], within, c) : (memcpy(c, holes[k], sizeof c), 1)) {
            glScissor(c[0], c[1], c[2], c[3]);
            glClear(GL_DEPTH_BUFFER_BIT);
        }
    }
    glClearDepth(1.0);
    if (restore)
        glScissor(restore[0], restore[1], restore[2], restore[3]);
    else
        glDisable(GL_SCISSOR_TEST);
}

/* the main view and the inset into the bound framebuffer, all of it or only within clip (GL
 * origin), less the holes; vmain, vinset: draw the vehicle in that view */
static void draw_frame(rr_renderer *r, const rr_frame *f, const frame_views *fv, const int *clip,
                       int (*holes)[4], int nholes, int vmain, int vinset) {
    const int w = r->o.width, h = r->o.height, frame[4] = {0, 0, w, h};
    glViewport(0, 0, w, h);
    if (clip) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(clip[0], clip[1], clip[2], clip[3]);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    glClearColor(srgb_encode(fog_color[0]), srgb_encode(fog_color[1]), srgb_encode(fog_color[2]),
                 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    punch_holes(holes, nholes, clip, clip);
    /* a rectangle inside the inset is all inset */
    if (!(clip && fv->inset && rect_inside(clip, fv->iborder))) {
        /* the inset is cleared and drawn over the main view: depth 0 there first, so that
         * early depth tests drop the main view's fragments under it (the same bytes, about a
         * tenth of the frame's road not shaded) */
        if (fv->inset) {
            int ih[1][4];
            memcpy(ih[0], fv->iborder, sizeof ih[0]);
            punch_holes(ih, 1, clip, clip);
        }
        draw_view(r, f, &fv->cam, (double)w / (double)h, fv->adj, frame, clip, vmain, VIEW_MAIN);
    }
    if (fv->inset) {
        int c[4], ib[4];
        memcpy(c, fv->iborder, sizeof c);
        if (!clip || rect_clip(fv->iborder, clip, c)) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(c[0], c[1], c[2], c[3]);
            float grey = srgb_encode(0.92f);
            glClearColor(grey, grey, grey, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            memcpy(ib, fv->ibox, sizeof ib);
            if (!clip || rect_clip(fv->ibox, clip, ib)) {
                glScissor(ib[0], ib[1], ib[2], ib[3]);
                glViewport(fv->ibox[0], fv->ibox[1], fv->ibox[2], fv->ibox[3]);
                punch_holes(holes, nholes, ib, ib);
                draw_view(r, f, &fv->icam, (double)r->inset_w / (double)r->inset_h, NULL, fv->ibox,
                          ib, vinset, VIEW_INSET);
            }
        }
    }
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, w, h);
}

int rr_render_frame(rr_renderer *r, const rr_frame *f, rr_image *img, rr_render_timing *tm) {
    int w = r->o.width, h = r->o.height;
    if (!img || img->w != w || img->h != h || !img->rgba)
        return RR_EINVAL;
    /* several renderers may share the thread (grids, tests): draw into this one's context */
    if (rr_glctx_make_current(r->ctx))
        return RR_EGL;
    double t0 = tm ? rr_clock_ms() : 0.0, t1 = 0.0, t2 = 0.0;
    memset(r->triangles, 0, sizeof r->triangles);
    fit_light(r, f);
    if (r->o.shadows) {
        /* before anything is drawn: llvmpipe waits for queued drawing that uses a buffer
         * before changing it */
        glBindBuffer(GL_ARRAY_BUFFER, r->patch.vbo);
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof r->patch_q, r->patch_q);
        shadow_pass(r, f);
        if (tm) {
            glFinish();
            t1 = rr_clock_ms();
        }
    } else {
        t1 = t0;
    }
    glDisable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r->tex_shadow);

    frame_views fv;
    frame_setup(r, f, &fv);
    if (!r->o.msaa) {
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
        draw_frame(r, f, &fv, NULL, NULL, 0, 1, 1);
    } else if (fv.full) {
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
        draw_frame(r, f, &fv, NULL, NULL, 0, 1, 1);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_ms);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    } else {
        /* single-sampled, less the vehicle's rectangles (depth 0 there, so that early depth
         * tests drop their fragments), then those rectangles multisampled and resolved in */
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
        draw_frame(r, f, &fv, NULL, fv.rect, fv.nrect, !fv.main_rect, !fv.inset_rect);
        glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_ms);
        for (int k = 0; k < fv.nrect; k++)
            draw_frame(r, f, &fv, fv.rect[k], NULL, 0, 1, 1);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo_ms);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo);
        for (int k = 0; k < fv.nrect; k++) {
            const int *q = fv.rect[k];
            glBlitFramebuffer(q[0], q[1], q[0] + q[2], q[1] + q[3], q[0], q[1], q[0] + q[2],
                              q[1] + q[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
    }
    if (tm) {
        glFinish();
        t2 = rr_clock_ms();
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, r->staging);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    /* GL's bottom row comes first: flip into the image's top-first order */
    size_t row = (size_t)w * 4;
    for (int y = 0; y < h; y++)
        memcpy(img->rgba + (size_t)y * (size_t)img->stride, r->staging + (size_t)(h - 1 - y) * row,
               row);
    if (glGetError() != GL_NO_ERROR)
        return RR_EGL;
    if (tm) {
        double t3 = rr_clock_ms();
        tm->shadow_ms = t1 - t0;
        tm->main_ms = t2 - t1;
        tm->readback_ms = t3 - t2;
        memcpy(tm->triangles, r->triangles, sizeof tm->triangles);
    }
    return RR_OK;
}

int rr_render_project(const rr_renderer *r, const double world[3], double px[2]) {
    double ndc[3] = {0, 0, 0};
    double wc = rr_mat4_project(r->main_vp, world, ndc);
    px[0] = (0.5 * ndc[0] + 0.5) * r->o.width;
    px[1] = (0.5 - 0.5 * ndc[1]) * r->o.height;
    return wc > 0.0;
}

int rr_render_project_at(const rr_renderer *r, const rr_frame *f, const double world[3],
                         double px[2]) {
    rr_camera cam;
    double adj[16], v[16], p0[16], p[16], vp[16], ndc[3] = {0, 0, 0};
    main_camera(r, f, &cam, adj);
    rr_mat4_look_at(v, cam.eye, cam.target, cam.up);
    rr_mat4_perspective(p0, cam.fovy, (double)r->o.width / (double)r->o.height, NEAR_PLANE,
                        FAR_PLANE);
    rr_mat4_mul(p, adj, p0);
    rr_mat4_mul(vp, p, v);
    double wc = rr_mat4_project(vp, world, ndc);
    px[0] = (0.5 * ndc[0] + 0.5) * r->o.width;
    px[1] = (0.5 - 0.5 * ndc[1]) * r->o.height;
    return wc > 0.0;
}

void rr_render_inset_rect(const rr_renderer *r, int *x, int *y, int *w, int *h) {
    *x = r->inset_x;
    *y = r->inset_y;
    *w = r->o.inset ? r->inset_w : 0;
    *h = r->o.inset ? r->inset_h : 0;
}
