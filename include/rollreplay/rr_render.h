/* rr_render.h - the off-screen renderer: rr_frame -> RGBA image, through OpenGL 4.5 core with
 * shaders (OSMesa / llvmpipe by default; the GL context lives in render_ctx_osmesa.c alone).
 *
 * Conventions: rr_common.h and rr_view.h (ISO 8855 world, z up; images RGBA8, top row first,
 * sRGB-encoded). Meshes (any format assimp reads) follow the glTF convention by default: Y up, +Z
 * forward, +X to the vehicle's left, any unit (other axes: rr_mesh_opts). Placement
 * (docs/rendering.md): x_iso = z_mesh, y_iso = x_mesh, z_iso = y_mesh; the body is scaled uniformly
 * to body_length, centred at x = (a - b)/2, y = 0, bottom at the ground clearance; a wheel is
 * scaled so its bbox height is 2 R0, centred on the wheel centre, axle along y, mirrored on the
 * right side.
 */
#ifndef RR_RENDER_H
#define RR_RENDER_H

#include "rr_budget.h"
#include "rr_common.h"
#include "rr_hud.h"
#include "rr_view.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rr_renderer rr_renderer; /* opaque: GL context, meshes, shaders, framebuffers */

/* The GL context backend. OSMesa (llvmpipe) is the default; EGL takes the first GPU device that
 * EGL_EXT_device_enumeration lists, else Mesa's surfaceless platform (llvmpipe again: its frames
 * are byte-identical to OSMesa's). Neither library is linked: it is opened at renderer creation. */
typedef enum rr_render_backend { RR_BACKEND_OSMESA = 0, RR_BACKEND_EGL = 1 } rr_render_backend;

/* "osmesa" / "egl"; the name for an unknown value is "?". */
const char *rr_render_backend_name(rr_render_backend b);
/* Parses a backend name. Returns RR_OK or RR_EINVAL (then *b is unchanged). */
int rr_render_backend_parse(const char *s, rr_render_backend *b);

/* ---------------------------------------------------------------- mesh options (no GL) */
/* How a mesh file is read (docs/rendering.md "Meshes from elsewhere"). Axes: "gltf" (Y up, +Z
 * forward, +X left: the default assets), "iso" (X forward, Y left, Z up), "sae" (X forward,
 * Y right, Z down) or "up=+z,forward=+x"; NULL or "" guesses from the file's metadata (FBX /
 * Collada UpAxis) and else its bounding box (a car body is longer than wide, wider than tall; the
 * roof, narrower than the floor, is up; the cabin sits behind the middle). */
typedef enum rr_mesh_placement {
    RR_MESH_FIT = 0, /* scaled to the vehicle: length 1.62 (a + b), bottom at 0.14 m (wheel:
                      * height 2 R0, centred on the wheel centre) */
    RR_MESH_OWN = 1  /* as modelled, in units: ground at the mesh's z = 0, origin below the CG,
                      * axles where the mesh has them */
} rr_mesh_placement;

typedef struct rr_mesh_opts {
    const char *axes;            /* nullable: guess */
    const char *units;           /* RR_MESH_OWN: "m" (default), "mm", "cm", "in"; NULL: m */
    rr_mesh_placement placement; /* default RR_MESH_FIT */
    double body_length;          /* fit: > 0 overrides 1.62 (a + b) */
    int body_color_set;          /* 1: body_color for the parts without a colour of their own */
    float body_color[3];         /* linear RGB (default: the default body's paint) */
    int max_triangles;           /* > 0: simplify to at most this many (meshoptimizer) */
    /* Mesh files are untrusted: assimp reads them in a child process with these limits, and a
     * crash or a limit reached is an error naming the file and the signal or limit. */
    int import_mem_mib;    /* address space the import may add, MiB (default RR_MESH_IMPORT_MIB) */
    int import_cpu_s;      /* CPU seconds (default RR_MESH_IMPORT_CPU_S); wall: 3x + 10 s */
    int import_in_process; /* 1: no child (benchmarks, debuggers; trusted files only) */
} rr_mesh_opts;

/* the limits table's defaults (rr_budget.h, docs/budgets.md) */
#define RR_MESH_IMPORT_MIB RR_BUDGET_MESH_MIB
#define RR_MESH_IMPORT_CPU_S RR_BUDGET_MESH_CPU_S

void rr_mesh_opts_default(rr_mesh_opts *o);
/* Parses an axes name as above into 3 axis codes (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z: the file
 * axis that becomes ISO x, y and z). Returns RR_OK or RR_EINVAL. Nullable: code. */
int rr_mesh_axes_parse(const char *s, int code[3]);
/* Parses "R,G,B" (0..1, sRGB as seen) or "#rrggbb" into linear RGB. Returns RR_OK/RR_EINVAL. */
int rr_mesh_color_parse(const char *s, float rgb[3]);

/* What loading a mesh did, for the user: one line (file, triangles read and drawn, bounding box
 * in the file and placed, scale, axes and why) and a warning when the placed body's proportions
 * are implausible for a vehicle ("" if none). */
typedef struct rr_mesh_report {
    char line[768];
    char warning[384];
    int triangles_file, triangles_drawn;
    double lo_file[3], hi_file[3], scale;
    char axes[48]; /* "iso", "gltf", "up=+z,forward=+x" as used */
    char why[160]; /* "given", "file metadata (UpAxis)", "guessed from the bounding box" */
    int normals_made, colour_default; /* flat normals made, body paint given to a part */
    int culled; /* closed and wound outward: back faces culled (0: drawn two-sided, which costs
                 * llvmpipe about twice the triangles and fragments) */
} rr_mesh_report;

typedef struct rr_render_opts {
    int width, height;     /* frame size (default 1280 x 720) */
    int msaa;              /* 0, 2 or 4 samples (default 4) */
    int shadows;           /* sun shadow map on/off (default 1) */
    int shadow_map_size;   /* texels per side (default 1024: the map is fitted to the vehicle) */
    rr_camera_kind camera; /* main view (default chase) */
    int inset;             /* 1: draw an inset view (default 1) */
    rr_camera_kind inset_camera; /* default side */
    int inset_box[4];   /* x, y, w, h in pixels, top-left origin; w = 0: below the top-right
                         * corner's gauge area (about 30 % of the frame) */
    int view_box[2][4]; /* x, y, w, h in pixels, top-left origin: free areas (clear of the HUD
                         * and the inset). The main camera keeps the vehicle inside the one of
                         * the two that holds it largest at the trajectory's start, shifting the
                         * view and shrinking it where the vehicle would not fit; w = 0: unused
                         * (both unused: the whole frame, as the camera sees it; the default) */
    int draw_path;      /* the path driven so far on the road (default 1) */
    const rr_camera *fixed_camera; /* nullable: a camera of the caller's for the main view,
                                    * read at every frame (tests, scripted shots) */
    const char *body_mesh; /* mesh files; NULL = the default assets (rr_render_find_asset) */
    const char *wheel_mesh;
    double body_length;   /* > 0 overrides 1.62 (a + b) */
    rr_mesh_opts mesh;    /* axes, units, placement, colour, triangle budget of the body (the
                           * wheel takes the axes and units; body_length above wins if > 0) */
    int wheels;           /* 0: draw no wheels (a body mesh with its own), default 1 */
    double ghost_alpha;   /* opacity of the ghost vehicle (rr_render_set_ghost), default 0.45 */
    float ghost_color[3]; /* its tint, linear RGB (default: rr_run_rgb(1), the ghost yellow) */
    rr_render_backend backend; /* GL context backend (default RR_BACKEND_OSMESA) */
    double lod_px; /* level of detail (docs/rendering.md): each draw of the body and the wheels
                    * (shadow pass, main view, inset, ghost) takes the coarsest simplified level
                    * whose geometric error, projected at the nearest point of the mesh's
                    * bounding sphere, is at most lod_px pixels (shadow map texels) and, in
                    * the shaded views, whose surface shaded differently (normals turned by
                    * more than 10 degrees) covers at most a pixel; default RR_RENDER_LOD_PX;
                    * 0: off, the meshes as loaded in every draw */
} rr_render_opts;

/* the default screen-space error of the level of detail, pixels (docs/rendering.md) */
#define RR_RENDER_LOD_PX 0.5
/* levels of detail a mesh has at most (level 0: the mesh as loaded) */
#define RR_RENDER_LOD_MAX 8

void rr_render_opts_default(rr_render_opts *o);

/* What the GL implementation said about itself (glGetString) and what the renderer got. */
typedef struct rr_render_info {
    char gl_vendor[128], gl_renderer[256], gl_version[256], glsl_version[128];
    char mesa_version[64]; /* parsed from GL_VERSION ("22.3.6"), "" if not Mesa */
    char backend[32];      /* "osmesa" or "egl" */
    char device[256];      /* where it draws: "osmesa", "egl surfaceless", "egl device 0: ..." */
    char profile[32];      /* "core" or "compatibility" */
    int samples;           /* MSAA samples actually used */
    int body_triangles, wheel_triangles;
    char body_mesh[512], wheel_mesh[512]; /* the files loaded */
    rr_mesh_report body_report, wheel_report;
    char inset_label[32]; /* "side view" etc., "" without an inset */
    double lod_px;        /* the level of detail's bound, pixels (0: off) */
    /* each mesh's levels of detail (0 body, 1 wheel): triangles and geometric error, metres */
    int lod_levels[2];
    int lod_triangles[2][RR_RENDER_LOD_MAX];
    double lod_error_m[2][RR_RENDER_LOD_MAX];
    double lod_shade_m2[2][RR_RENDER_LOD_MAX]; /* surface shaded differently, m^2 */
} rr_render_info;

/* Time spent in each stage of the last rr_render_frame, milliseconds (stages are separated with
 * glFinish only when timing is asked for). */
typedef struct rr_render_timing {
    double shadow_ms, main_ms, readback_ms;
    /* vehicle triangles submitted (body, wheels and ghost, every pass and rectangle) in the
     * shadow pass, the main view and the inset view */
    long triangles[3];
} rr_render_timing;

/* Creates the GL context (pins GALLIUM_DRIVER=llvmpipe when unset), loads and places the meshes
 * and builds the GPU resources. Returns RR_OK; RR_ENOTFOUND (mesh file missing), RR_EPARSE (assimp
 * cannot read it, or it has no triangles), RR_EINVAL (bad options), RR_EGL (no context) with d
 * naming the file; on failure *out is NULL. view (its trajectory gives the path and the cameras)
 * must outlive the renderer. Nullable: d. */
int rr_renderer_create(rr_renderer **out, const rr_render_opts *o, const rr_view *view, rr_diag *d);
/* Frees everything. Nullable: r. */
void rr_renderer_destroy(rr_renderer *r);
const rr_render_info *rr_renderer_info(const rr_renderer *r);

/* Draws frame f (shadow pass, main view, inset view), resolves and reads it back into img, which
 * must be width x height. Deterministic: the same frame gives the same bytes. Returns RR_OK or
 * RR_EGL / RR_EINVAL. Nullable: tm. */
int rr_render_frame(rr_renderer *r, const rr_frame *f, rr_image *img, rr_render_timing *tm);
/* The level of detail's bound for the frames that follow, pixels (rr_render_opts.lod_px; 0 or
 * outside 0..64: off, the meshes as loaded). */
void rr_render_set_lod(rr_renderer *r, double px);
/* A second vehicle for the frames that follow (another run at the same time: a "ghost"), drawn
 * over the scene, translucent (ghost_alpha) and tinted (ghost_color), after a depth-only pass so
 * each pixel blends once with what lies under it; where the main vehicle is in front of it (or
 * coincides with it) the main vehicle stays solid. The frame is copied; NULL removes the ghost.
 * The ghost uses this renderer's meshes and casts no shadow. */
void rr_render_set_ghost(rr_renderer *r, const rr_frame *ghost);

/* Projects a world point through the main camera of the last rendered frame into pixels (top-left
 * origin). Returns 1 if it lies in front of the camera, else 0. */
int rr_render_project(const rr_renderer *r, const double world[3], double px[2]);
/* Projects a world point through the main camera as it is placed and framed for frame f (no
 * drawing needed). Returns 1 if it lies in front of the camera, else 0. */
int rr_render_project_at(const rr_renderer *r, const rr_frame *f, const double world[3],
                         double px[2]);
/* The inset rectangle in pixels (top-left origin); w = 0 when there is none. */
void rr_render_inset_rect(const rr_renderer *r, int *x, int *y, int *w, int *h);

/* Fills the HUD input for frame f (values, lift labels at projected wheel positions, history
 * arrays pointing into the view's trajectory, inset rectangle). unavailable may be NULL. */
void rr_render_hud_input(const rr_renderer *r, const rr_view *v, const rr_frame *f,
                         const char *unavailable, rr_hud_input *in);

/* Finds a default asset ("vehicle/sedan_body.gltf") under RR_ASSET_DIR (compiled in), then
 * "assets/" next to the executable's parent directory, then "./assets". Returns RR_OK with the
 * path in buf, or RR_ENOTFOUND. */
int rr_render_find_asset(const char *rel, char *buf, size_t n);

/* ---------------------------------------------------------------- mesh placement (no GL) */
typedef struct rr_mesh {
    int nverts, ntris;
    float *vert;         /* nverts * 9: position (3), normal (3), linear base colour (3) */
    unsigned *index;     /* ntris * 3 */
    double lo[3], hi[3]; /* bounding box after placement, ISO axes */
} rr_mesh;

typedef enum rr_mesh_role { RR_MESH_BODY = 0, RR_MESH_WHEEL = 1 } rr_mesh_role;

/* Loads a mesh file with assimp, turns it to ISO axes (mo->axes, else guessed), places it
 * (mo->placement: body in vehicle axes at rest, wheel in its own frame centred on the wheel
 * centre), gives parts without a colour the body paint and faces without normals flat normals,
 * and simplifies it to mo->max_triangles. Returns RR_OK, RR_ENOTFOUND, RR_EPARSE (unreadable, no
 * triangles, a degenerate box) RR_EINVAL (bad axes or units) or RR_ENOMEM; on failure m is empty.
 * Nullable: mo (defaults), rep, d. */
int rr_mesh_load(rr_mesh *m, const char *path, rr_mesh_role role, const rr_view_vehicle *vv,
                 const rr_mesh_opts *mo, rr_mesh_report *rep, rr_diag *d);
void rr_mesh_free(rr_mesh *m);

#ifdef __cplusplus
}
#endif
#endif
