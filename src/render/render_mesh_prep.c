/* render_mesh_prep.c - a mesh as the file holds it (render_mesh.c) made ready to draw: its axes
 * turned to ISO 8855 (given, from the file's metadata, or guessed from the bounding box), placed
 * (fit to the vehicle, or as modelled in its own units), parts without a colour painted, faces
 * without normals given flat ones, heavy meshes simplified to a triangle budget (meshoptimizer:
 * quadric edge collapse that keeps the silhouette, then vertex-cache order), and one report line
 * saying what was done and why (docs/rendering.md). No GL here. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <meshoptimizer.h>

#include "render_mesh.h"
#include "render_weld.h"

/* the default body's paint (assets/vehicle/README.md), linear RGB */
static const float default_paint[3] = {0.05f, 0.20f, 0.62f};
static const float default_wheel_grey[3] = {0.04f, 0.04f, 0.045f};

#define DEFAULT_BUDGET 12000

void rr_mesh_opts_default(rr_mesh_opts *o) {
    memset(o, 0, sizeof *o);
    o->placement = RR_MESH_FIT;
    o->max_triangles = DEFAULT_BUDGET;
    o->import_mem_mib = RR_MESH_IMPORT_MIB;
    o->import_cpu_s = RR_MESH_IMPORT_CPU_S;
    memcpy(o->body_color, default_paint, sizeof o->body_color);
}

void rr_mesh_free(rr_mesh *m) {
    if (!m)
        return;
    free(m->vert);
    free(m->index);
    memset(m, 0, sizeof *m);
}

/* ---------------------------------------------------------------- axes */
static const char axis_name[6][3] = {"+x", "-x", "+y", "-y", "+z", "-z"};

static int axis_code(const char *s) {
    for (int c = 0; c < 6; c++)
        if (!strcasecmp(s, axis_name[c]) || (!strcasecmp(s, axis_name[c] + 1) && c % 2 == 0))
            return c;
    return -1;
}

static void code_vec(int c, double v[3]) {
    v[0] = v[1] = v[2] = 0.0;
    v[c / 2] = c % 2 ? -1.0 : 1.0;
}

static int vec_code(const double v[3]) {
    for (int a = 0; a < 3; a++)
        if (fabs(v[a]) > 0.5)
            return 2 * a + (v[a] < 0 ? 1 : 0);
    return -1;
}

/* code[0..2]: the file axes that become ISO x (forward), y (left), z (up); y = z x x */
static int axes_from_up_forward(int up, int fwd, int code[3]) {
    if (up < 0 || fwd < 0 || up / 2 == fwd / 2)
        return RR_EINVAL;
    double z[3], x[3], y[3];
    code_vec(up, z);
    code_vec(fwd, x);
    y[0] = z[1] * x[2] - z[2] * x[1];
    y[1] = z[2] * x[0] - z[0] * x[2];
    y[2] = z[0] * x[1] - z[1] * x[0];
    code[0] = fwd;
    code[1] = vec_code(y);
    code[2] = up;
    return RR_OK;
}

int rr_mesh_axes_parse(const char *s, int code[3]) {
    int tmp[3];
    int *c = code ? code : tmp;
    if (!s)
        return RR_EINVAL;
    if (!strcasecmp(s, "gltf"))
        return axes_from_up_forward(2, 4, c); /* Y up, +Z forward */
    if (!strcasecmp(s, "iso"))
        return axes_from_up_forward(4, 0, c); /* Z up, X forward */
    if (!strcasecmp(s, "sae"))
        return axes_from_up_forward(5, 0, c); /* Z down, X forward */
    /* up=+z,forward=+x (either order) */
    char buf[64];
    snprintf(buf, sizeof buf, "%s", s);
    int up = -1, fwd = -1;
    char *save = NULL;
    for (char *p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
        while (*p == ' ')
            p++;
        if (!strncasecmp(p, "up=", 3))
            up = axis_code(p + 3);
        else if (!strncasecmp(p, "forward=", 8))
            fwd = axis_code(p + 8);
        else
            return RR_EINVAL;
    }
    return axes_from_up_forward(up, fwd, c);
}

/* the name of an axes triple: gltf / iso / sae where it is one, else up=..,forward=.. */
static void axes_text(const int code[3], char *buf, size_t n) {
    static const char *const names[] = {"gltf", "iso", "sae"};
    for (int i = 0; i < 3; i++) {
        int c[3];
        rr_mesh_axes_parse(names[i], c);
        if (c[0] == code[0] && c[1] == code[1] && c[2] == code[2]) {
            snprintf(buf, n, "%s", names[i]);
            return;
        }
    }
    snprintf(buf, n, "up=%s,forward=%s", axis_name[code[2]], axis_name[code[0]]);
}

int rr_mesh_color_parse(const char *s, float rgb[3]) {
    double v[3];
    unsigned h;
    char end;
    if (s[0] == '#' && strlen(s) == 7 && sscanf(s + 1, "%6x%c", &h, &end) == 1) {
        v[0] = ((h >> 16) & 255) / 255.0;
        v[1] = ((h >> 8) & 255) / 255.0;
        v[2] = (h & 255) / 255.0;
    } else if (sscanf(s, "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &end) != 3) {
        return RR_EINVAL;
    }
    for (int i = 0; i < 3; i++) {
        if (!(v[i] >= 0.0 && v[i] <= 1.0))
            return RR_EINVAL;
        /* sRGB as seen -> linear (IEC 61966-2-1) */
        rgb[i] = (float)(v[i] <= 0.04045 ? v[i] / 12.92 : pow((v[i] + 0.055) / 1.055, 2.4));
    }
    return RR_OK;
}

static void bbox(const float *vert, long n, double lo[3], double hi[3]) {
    for (int a = 0; a < 3; a++) {
        lo[a] = DBL_MAX;
        hi[a] = -DBL_MAX;
    }
    for (long k = 0; k < n; k++)
        for (int a = 0; a < 3; a++) {
            double x = vert[k * 9 + a];
            if (x < lo[a])
                lo[a] = x;
            if (x > hi[a])
                hi[a] = x;
        }
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* spread (5th to 95th percentile) of coordinate `lat` over the vertices whose coordinate `up`
 * lies in [u0, u1], and the mean of coordinate `fwd` over them; 0 if none */
static int band(const mesh_raw *raw, int up, double u0, double u1, int lat, int fwd, double *spread,
                double *mean_fwd) {
    double *xs = malloc((size_t)raw->nverts * sizeof *xs);
    if (!xs)
        return 0;
    long n = 0;
    double sf = 0;
    for (long k = 0; k < raw->nverts; k++) {
        const float *v = raw->vert + k * 9;
        if (v[up] >= u0 && v[up] <= u1) {
            xs[n++] = v[lat];
            sf += v[fwd];
        }
    }
    if (n < 2) {
        free(xs);
        return 0;
    }
    qsort(xs, (size_t)n, sizeof *xs, cmp_double);
    *spread = xs[(long)(0.95 * (double)(n - 1))] - xs[(long)(0.05 * (double)(n - 1))];
    *mean_fwd = sf / (double)n;
    free(xs);
    return 1;
}

/* the axes of a body from its shape: the longest extent is the length, the shortest the height
 * (a car is wider than tall); up is the end whose band is narrower (the roof over the floor);
 * forward points away from where the roof band sits (the cabin is behind the middle) */
static void guess_body_axes(const mesh_raw *raw, int meta_up, int code[3], char *why, size_t n) {
    double lo[3], hi[3], e[3];
    bbox(raw->vert, raw->nverts, lo, hi);
    for (int a = 0; a < 3; a++)
        e[a] = hi[a] - lo[a];
    int order[3] = {0, 1, 2}; /* longest first */
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++)
            if (e[order[j]] > e[order[i]]) {
                int t = order[i];
                order[i] = order[j];
                order[j] = t;
            }
    int fa = order[0], la = order[1], ua = order[2];
    int up_sign = 0;
    if (meta_up >= 0) {
        ua = meta_up / 2;
        up_sign = meta_up % 2 ? -1 : 1;
        fa = e[(ua + 1) % 3] >= e[(ua + 2) % 3] ? (ua + 1) % 3 : (ua + 2) % 3;
        la = 3 - ua - fa;
    }
    double h = e[ua], sp_hi = 0, sp_lo = 0, mf_hi = 0, mf_lo = 0;
    int ok_hi = band(raw, ua, hi[ua] - 0.15 * h, hi[ua], la, fa, &sp_hi, &mf_hi);
    int ok_lo = band(raw, ua, lo[ua], lo[ua] + 0.15 * h, la, fa, &sp_lo, &mf_lo);
    if (!up_sign)
        up_sign = ok_hi && ok_lo && sp_lo < sp_hi ? -1 : 1;
    double mf_top = up_sign > 0 ? mf_hi : mf_lo;
    int top_ok = up_sign > 0 ? ok_hi : ok_lo;
    double centre = 0.5 * (lo[fa] + hi[fa]);
    int fwd_sign = top_ok && mf_top > centre ? -1 : 1;
    axes_from_up_forward(2 * ua + (up_sign < 0), 2 * fa + (fwd_sign < 0), code);
    int close = e[order[0]] < 1.05 * e[order[1]] || e[order[1]] < 1.05 * e[order[2]];
    snprintf(why, n, "%s%s",
             meta_up >= 0 ? "up from the file's UpAxis, forward guessed from the bounding box"
                          : "guessed from the bounding box (longest forward, shortest up)",
             close ? "; extents nearly equal, give --mesh-axes" : "");
}

/* a wheel: the axle is its shortest extent; glTF-like (axle along x) reads as glTF */
static void guess_wheel_axes(const mesh_raw *raw, int code[3], char *why, size_t n) {
    double lo[3], hi[3], e[3];
    bbox(raw->vert, raw->nverts, lo, hi);
    for (int a = 0; a < 3; a++)
        e[a] = hi[a] - lo[a];
    int axle = e[0] <= e[1] && e[0] <= e[2] ? 0 : (e[1] <= e[2] ? 1 : 2);
    if (axle == 0)
        rr_mesh_axes_parse("gltf", code);
    else if (axle == 1)
        rr_mesh_axes_parse("iso", code);
    else
        axes_from_up_forward(3, 0, code); /* axle z: x forward, -y up, z left */
    snprintf(why, n, "guessed: the axle along the shortest extent");
}

double render_face_normal(const float *a, const float *b, const float *c, double n[3]) {
    double u[3], w[3];
    for (int i = 0; i < 3; i++) {
        u[i] = (double)b[i] - a[i];
        w[i] = (double)c[i] - a[i];
    }
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    return sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

/* ---------------------------------------------------------------- simplification */
/* welds equal vertices, then collapses edges (meshoptimizer's quadric simplifier, silhouettes
 * and attribute seams kept) until at most budget triangles remain, relaxing the error bound as
 * needed; the sloppy simplifier only when the topology allows no more. Then vertex-cache order
 * and a compact vertex buffer. Returns RR_OK or RR_ENOMEM; raw is replaced. */
static int simplify(mesh_raw *raw, long budget, double *err_out) {
    size_t ni = (size_t)raw->ntris * 3, nv = (size_t)raw->nverts;
    unsigned *remap = malloc(nv * sizeof *remap);
    unsigned *idx = malloc(ni * sizeof *idx), *dst = malloc(ni * sizeof *dst);
    /* the per-vertex flags ride along as two more floats so the weld keeps them */
    float *v = malloc(nv * 11 * sizeof *v);
    if (!remap || !idx || !dst || !v) {
        free(remap);
        free(idx);
        free(dst);
        free(v);
        return RR_ENOMEM;
    }
    for (size_t k = 0; k < nv; k++) {
        memcpy(v + k * 11, raw->vert + k * 9, 9 * sizeof(float));
        v[k * 11 + 9] = raw->has_normal[k];
        v[k * 11 + 10] = raw->has_colour[k];
    }
    /* points within RR_WELD_EPS take one position first (remap holds their ids for now): a
     * crack of rounding between two faces is no border to the simplifier, which keeps borders,
     * so the two sides would be simplified apart and the result could not be culled */
    if (rr_weld_ids(v, 11, nv, remap) == 0)
        for (size_t k = 0; k < nv; k++)
            memcpy(v + k * 11, v + (size_t)remap[k] * 11, 3 * sizeof(float));
    size_t nu = meshopt_generateVertexRemap(remap, raw->index, ni, v, nv, 11 * sizeof(float));
    meshopt_remapIndexBuffer(idx, raw->index, ni, remap);
    meshopt_remapVertexBuffer(v, v, nv, 11 * sizeof(float), remap);
    size_t target = (size_t)budget * 3, got = ni;
    float err = 0.0f;
    static const float bounds[] = {0.002f, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f};
    for (size_t b = 0; b < sizeof bounds / sizeof bounds[0] && got > target; b++)
        got = meshopt_simplify(dst, idx, ni, v, nu, 11 * sizeof(float), target, bounds[b], 0, &err);
    if (got > target)
        got = meshopt_simplifySloppy(dst, idx, ni, v, nu, 11 * sizeof(float), target, 1.0f, &err);
    meshopt_optimizeVertexCache(idx, dst, got, nu);
    size_t nk = meshopt_optimizeVertexFetch(v, idx, got, v, nu, 11 * sizeof(float));
    free(raw->index);
    raw->index = idx;
    raw->ntris = (long)(got / 3);
    raw->nverts = (long)nk;
    for (size_t k = 0; k < nk; k++) {
        memmove(raw->vert + k * 9, v + k * 11, 9 * sizeof(float));
        raw->has_normal[k] = v[k * 11 + 9] > 0.5f;
        raw->has_colour[k] = v[k * 11 + 10] > 0.5f;
    }
    free(remap);
    free(dst);
    free(v);
    *err_out = err;
    return RR_OK;
}

/* ---------------------------------------------------------------- normals */
/* triangles with a vertex that has no normal get three vertices of their own with the face
 * normal (flat shading: no smoothing across what the file left unsaid) */
static int flat_normals(mesh_raw *raw, int *made) {
    long need = 0;
    for (long t = 0; t < raw->ntris; t++)
        for (int c = 0; c < 3; c++)
            if (!raw->has_normal[raw->index[t * 3 + c]]) {
                need++;
                break;
            }
    *made = need > 0;
    if (!need)
        return RR_OK;
    long nv = raw->nverts + 3 * need;
    float *vert = realloc(raw->vert, (size_t)nv * 9 * sizeof(float));
    if (!vert)
        return RR_ENOMEM;
    raw->vert = vert;
    unsigned char *hc = realloc(raw->has_colour, (size_t)nv);
    if (!hc)
        return RR_ENOMEM;
    raw->has_colour = hc;
    unsigned char *hn = realloc(raw->has_normal, (size_t)nv);
    if (!hn)
        return RR_ENOMEM;
    raw->has_normal = hn;
    long k = raw->nverts;
    for (long t = 0; t < raw->ntris; t++) {
        unsigned *tri = raw->index + t * 3;
        if (raw->has_normal[tri[0]] && raw->has_normal[tri[1]] && raw->has_normal[tri[2]])
            continue;
        const float *a = vert + (size_t)tri[0] * 9, *b = vert + (size_t)tri[1] * 9,
                    *c = vert + (size_t)tri[2] * 9;
        double nn[3];
        double len = render_face_normal(a, b, c, nn);
        for (int cn = 0; cn < 3; cn++) {
            float *o = vert + (size_t)k * 9;
            memmove(o, vert + (size_t)tri[cn] * 9, 9 * sizeof(float));
            for (int i = 0; i < 3; i++)
                o[3 + i] = len > 0 ? (float)(nn[i] / len) : (i == 2 ? 1.0f : 0.0f);
            hc[k] = hc[tri[cn]];
            hn[k] = 1;
            tri[cn] = (unsigned)k;
            k++;
        }
    }
    raw->nverts = k;
    return RR_OK;
}

/* ---------------------------------------------------------------- the whole preparation */
static double units_factor(const char *u) {
    if (!u || !*u || !strcmp(u, "m"))
        return 1.0;
    if (!strcmp(u, "mm"))
        return 1e-3;
    if (!strcmp(u, "cm"))
        return 1e-2;
    if (!strcmp(u, "in"))
        return 0.0254;
    return 0.0;
}

/* a warning when the placed body is not shaped like a vehicle (length > width, not much taller
 * than wide), naming the axes the bounding-box guess would take */
static void proportions(const rr_mesh *m, const int g[3], const int used[3], rr_mesh_report *rep) {
    double l = m->hi[0] - m->lo[0], w = m->hi[1] - m->lo[1], h = m->hi[2] - m->lo[2];
    if (l >= 1.4 * w && l >= 1.4 * h && h <= 1.4 * w)
        return;
    char name[48], alt[96] = "";
    axes_text(g, name, sizeof name);
    if (g[0] != used[0] || g[1] != used[1] || g[2] != used[2])
        snprintf(alt, sizeof alt, "; the bounding box suggests --mesh-axes %s", name);
    snprintf(rep->warning, sizeof rep->warning,
             "body proportions implausible for a vehicle (length %.2f, width %.2f, height %.2f "
             "m: %s)%s",
             l, w, h,
             h > 1.4 * w ? "taller than wide: the height axis looks like the length"
                         : "not longest along x: the length axis is not forward",
             alt);
}

int rr_mesh_load(rr_mesh *m, const char *path, rr_mesh_role role, const rr_view_vehicle *vv,
                 const rr_mesh_opts *mo_in, rr_mesh_report *rep_out, rr_diag *d) {
    memset(m, 0, sizeof *m);
    rr_mesh_opts mo_def;
    rr_mesh_report rep_local;
    rr_mesh_report *rep = rep_out ? rep_out : &rep_local;
    memset(rep, 0, sizeof *rep);
    if (!mo_in) {
        rr_mesh_opts_default(&mo_def);
        mo_def.max_triangles = 0;
    }
    const rr_mesh_opts *mo = mo_in ? mo_in : &mo_def;
    const char *what = role == RR_MESH_BODY ? "body mesh" : "wheel mesh";
    int code[3];
    if (mo->axes && *mo->axes && rr_mesh_axes_parse(mo->axes, code) != RR_OK) {
        rr_diag_set(d, NULL, 0, "mesh axes", "gltf, iso, sae or up=+z,forward=+x", mo->axes, NULL);
        return RR_EINVAL;
    }
    double unit = units_factor(mo->units);
    if (!(unit > 0)) {
        rr_diag_set(d, NULL, 0, "mesh units", "m, mm, cm or in", mo->units, NULL);
        return RR_EINVAL;
    }
    mesh_raw raw;
    int st = render_mesh_import(path, what, mo, &raw, d);
    if (st)
        return st;
    rep->triangles_file = (int)raw.ntris;
    bbox(raw.vert, raw.nverts, rep->lo_file, rep->hi_file);
    /* axes: given, the file's metadata, or the shape */
    if (mo->axes && *mo->axes)
        snprintf(rep->why, sizeof rep->why, "given");
    else if (role == RR_MESH_BODY)
        guess_body_axes(&raw, raw.meta_up, code, rep->why, sizeof rep->why);
    else
        guess_wheel_axes(&raw, code, rep->why, sizeof rep->why);
    axes_text(code, rep->axes, sizeof rep->axes);
    int guess[3] = {code[0], code[1], code[2]};
    if (role == RR_MESH_BODY && mo->axes && *mo->axes) {
        char why[160];
        guess_body_axes(&raw, raw.meta_up, guess, why, sizeof why);
    }
    /* simplify before anything is unshared */
    double serr = 0;
    if (mo->max_triangles > 0 && raw.ntris > mo->max_triangles &&
        (st = simplify(&raw, mo->max_triangles, &serr))) {
        render_mesh_raw_free(&raw);
        return st;
    }
    if ((st = flat_normals(&raw, &rep->normals_made))) {
        render_mesh_raw_free(&raw);
        return st;
    }
    /* to ISO axes; parts without a colour get the paint */
    const float *paint = role == RR_MESH_BODY ? mo->body_color : default_wheel_grey;
    double lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX};
    for (long k = 0; k < raw.nverts; k++) {
        float *o = raw.vert + k * 9, p[6];
        for (int a = 0; a < 3; a++) {
            int c = code[a];
            float sg = c % 2 ? -1.0f : 1.0f;
            p[a] = sg * o[c / 2];
            p[3 + a] = sg * o[3 + c / 2];
        }
        memcpy(o, p, sizeof p);
        if (!raw.has_colour[k]) {
            memcpy(o + 6, paint, 3 * sizeof(float));
            rep->colour_default = 1;
        }
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], o[a]);
            hi[a] = fmax(hi[a], o[a]);
        }
    }
    /* place: uniform scale and offset */
    double s, off[3] = {0, 0, 0};
    if (mo->placement == RR_MESH_OWN) {
        s = (!mo->units && raw.meta_unit > 0) ? raw.meta_unit : unit;
        if (role == RR_MESH_WHEEL)
            for (int a = 0; a < 3; a++)
                off[a] = -s * 0.5 * (lo[a] + hi[a]);
    } else if (role == RR_MESH_BODY) {
        double len = mo->body_length > 0 ? mo->body_length : vv->body_length;
        double ext = hi[0] - lo[0];
        s = ext > 0 ? len / ext : 1.0;
        off[0] = 0.5 * (vv->a - vv->b) - s * 0.5 * (lo[0] + hi[0]);
        off[1] = -s * 0.5 * (lo[1] + hi[1]);
        off[2] = vv->ground_clearance - s * lo[2];
    } else {
        double ext = hi[2] - lo[2];
        s = ext > 0 ? 2.0 * vv->tyre_radius / ext : 1.0;
        for (int a = 0; a < 3; a++)
            off[a] = -s * 0.5 * (lo[a] + hi[a]);
    }
    if (!(isfinite(s) && s > 0) || !(hi[0] > lo[0] && hi[1] > lo[1] && hi[2] > lo[2])) {
        rr_diag_set(d, path, 0, what, "a mesh with a non-degenerate bounding box", NULL, NULL);
        render_mesh_raw_free(&raw);
        return RR_EPARSE;
    }
    for (int a = 0; a < 3; a++) {
        m->lo[a] = s * lo[a] + off[a];
        m->hi[a] = s * hi[a] + off[a];
    }
    for (long k = 0; k < raw.nverts; k++) {
        float *o = raw.vert + k * 9;
        for (int a = 0; a < 3; a++)
            o[a] = (float)(s * o[a] + off[a]);
        double n = sqrt((double)o[3] * o[3] + (double)o[4] * o[4] + (double)o[5] * o[5]);
        if (n > 0)
            for (int a = 3; a < 6; a++)
                o[a] = (float)(o[a] / n);
    }
    rep->scale = s;
    m->vert = raw.vert;
    m->index = raw.index;
    m->nverts = (int)raw.nverts;
    m->ntris = (int)raw.ntris;
    rep->triangles_drawn = m->ntris;
    free(raw.has_normal);
    free(raw.has_colour);
    if (role == RR_MESH_BODY)
        proportions(m, guess, code, rep);
    char simp[96] = "";
    if (rep->triangles_drawn < rep->triangles_file)
        snprintf(simp, sizeof simp, " (simplified to %d, error %.2g of its size)",
                 rep->triangles_drawn, serr);
    snprintf(
        rep->line, sizeof rep->line,
        "%s %s: %d triangles%s; box in the file [%.4g, %.4g] x [%.4g, %.4g] x [%.4g, %.4g], "
        "placed [%.3f, %.3f] x [%.3f, %.3f] x [%.3f, %.3f] m (scale %.4g, %s); axes %s (%s)%s%s",
        what, path, rep->triangles_file, simp, rep->lo_file[0], rep->hi_file[0], rep->lo_file[1],
        rep->hi_file[1], rep->lo_file[2], rep->hi_file[2], m->lo[0], m->hi[0], m->lo[1], m->hi[1],
        m->lo[2], m->hi[2], s,
        mo->placement == RR_MESH_OWN ? "own placement" : "fitted to the vehicle", rep->axes,
        rep->why, rep->normals_made ? "; flat normals made" : "",
        rep->colour_default ? "; parts without colour painted" : "");
    return RR_OK;
}
