/* plot_draw.c - figure layout and the one cairo drawing code behind PNG, SVG and PDF output.
 *
 * Everything is laid out in points (1/72 in, origin top-left); PNG output scales by dpi/72, so the
 * three formats share one drawing and one layout (rr_plot_layout_compute). Text uses cairo's toy
 * font API with DejaVu Sans, no hinting, so PNG and SVG bytes are deterministic.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_plot.h"

#define FONT_FACE "DejaVu Sans"
#define DEFAULT_LINE_PT 1.4
#define TICK_PT 3.5
#define PAD_PT 4.0
#define BAR_PT 10.0    /* colour bar width */
#define BAR_GAP_PT 8.0 /* between the plot area and the colour bar */

/* palette (Okabe-Ito, colour-blind safe), black first so one-colour prints stay readable */
static const double palette[8][3] = {
    {0.00, 0.00, 0.00},    {0.835, 0.369, 0.000}, {0.000, 0.447, 0.698}, {0.000, 0.620, 0.451},
    {0.800, 0.475, 0.655}, {0.902, 0.624, 0.000}, {0.337, 0.706, 0.914}, {0.941, 0.894, 0.259}};

void rr_plot_panel_init(rr_plot_panel *p) {
    memset(p, 0, sizeof *p);
    p->xmin = p->xmax = p->ymin = p->ymax = NAN;
    p->grid = 1;
    p->weight = 1;
    p->legend = 1;
}

void rr_plot_figure_init(rr_plot_figure *f) {
    memset(f, 0, sizeof *f);
    f->legend_pos = RR_LEGEND_BEST;
    f->share_y = 1;
    f->width_in = 6.4;
    f->height_in = 4.0;
    f->dpi = 150;
    f->font_pt = 9;
    for (int i = 0; i < 4; i++)
        f->margin_pt[i] = NAN;
    for (int i = 0; i < RR_PLOT_MAX_PANELS; i++)
        rr_plot_panel_init(&f->panel[i]);
}

int rr_plot_panel_add(rr_plot_panel *p, const double *x, const double *y, int n,
                      const char *label) {
    if (p->n_series >= RR_PLOT_MAX_SERIES)
        return RR_ERANGE;
    rr_plot_series *s = &p->series[p->n_series++];
    memset(s, 0, sizeof *s);
    s->x = x;
    s->y = y;
    s->n = n;
    snprintf(s->label, sizeof s->label, "%s", label ? label : "");
    s->dash = -1;
    s->color = -1;
    return RR_OK;
}

const char *rr_plot_format_ext(rr_plot_format fmt) {
    switch (fmt) {
    case RR_PLOT_PNG:
        return "png";
    case RR_PLOT_SVG:
        return "svg";
    case RR_PLOT_PDF:
        return "pdf";
    }
    return "?";
}

static const char *const legend_names[RR_LEGEND_N_POS] = {"best", "outside", "ne",  "nw",
                                                          "se",   "sw",      "none"};

const char *rr_plot_legend_name(int pos) {
    return pos >= 0 && pos < RR_LEGEND_N_POS ? legend_names[pos] : "?";
}

int rr_plot_legend_parse(const char *s) {
    static const char *const words[4] = {"upper right", "upper left", "lower right", "lower left"};
    for (int k = 0; k < RR_LEGEND_N_POS; k++)
        if (!strcmp(s, legend_names[k]))
            return k;
    for (int k = 0; k < 4; k++)
        if (!strcmp(s, words[k]))
            return RR_LEGEND_NE + k;
    return -1;
}

int rr_plot_format_parse(const char *s) {
    for (int k = 0; k < 3; k++)
        if (!strcmp(s, rr_plot_format_ext((rr_plot_format)k)))
            return k;
    return -1;
}

/* ---------------------------------------------------------------- ticks */
/* a "nice" step (1, 2, 2.5, 5 x 10^k) giving about target intervals over span */
static double nice_step(double span, int target) {
    double raw = span / target, mag = pow(10.0, floor(log10(raw))), r = raw / mag;
    double m = r <= 1.0 ? 1 : r <= 2.0 ? 2 : r <= 2.5 ? 2.5 : r <= 5.0 ? 5 : 10;
    return m * mag;
}

static int decimals_for(double step) {
    int dec = 0;
    while (dec < 8 && fabs(step * pow(10.0, dec) - floor(step * pow(10.0, dec) + 0.5)) > 1e-6)
        dec++;
    return dec;
}

/* data range of a panel's series along x (axis 0) or y (axis 1), restricted to the other axis'
 * fixed limits where given */
static void data_range(const rr_plot_panel *p, int axis, double *lo, double *hi) {
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int s = 0; s < p->n_series; s++) {
        const rr_plot_series *se = &p->series[s];
        const double *v = axis ? se->y : se->x, *o = axis ? se->x : se->y;
        double omin = axis ? p->xmin : p->ymin, omax = axis ? p->xmax : p->ymax;
        for (int i = 0; i < se->n; i++) {
            if (!isfinite(v[i]) || !isfinite(o[i]))
                continue;
            if ((isfinite(omin) && o[i] < omin) || (isfinite(omax) && o[i] > omax))
                continue;
            if (v[i] < *lo)
                *lo = v[i];
            if (v[i] > *hi)
                *hi = v[i];
        }
    }
    if (p->field && p->field->nx > 0 && p->field->ny > 0) {
        const double *v = axis ? p->field->y : p->field->x;
        int n = axis ? p->field->ny : p->field->nx;
        *lo = fmin(*lo, v[0]);
        *hi = fmax(*hi, v[n - 1]);
    }
    if (!isfinite(*lo)) {
        *lo = 0;
        *hi = 1;
    }
}

/* the finite range of a field's values */
static void field_range(const rr_plot_field *fz, double *lo, double *hi) {
    *lo = INFINITY;
    *hi = -INFINITY;
    for (long k = 0; k < (long)fz->nx * fz->ny; k++)
        if (isfinite(fz->z[k])) {
            *lo = fmin(*lo, fz->z[k]);
            *hi = fmax(*hi, fz->z[k]);
        }
    if (!isfinite(*lo)) {
        *lo = 0;
        *hi = 1;
    }
}

/* final limits and ticks for one axis: fixed limits stay, automatic ones widen to a tick */
static void axis_limits(double fixlo, double fixhi, double dlo, double dhi, int integer, int target,
                        double pad, double *lo, double *hi, double *t0, double *step) {
    double a = isfinite(fixlo) ? fixlo : dlo, b = isfinite(fixhi) ? fixhi : dhi;
    if (!(b > a)) {
        double w = fabs(a) > 0 ? 0.1 * fabs(a) : 1.0;
        a -= w;
        b += w;
    }
    const double span = b - a;
    if (!isfinite(fixlo) && !integer)
        a -= pad * span;
    if (!isfinite(fixhi) && !integer)
        b += pad * span;
    if (integer) {
        /* whole numbers (cycles): half a step of room around the first and last */
        double st = fmax(1, floor(nice_step(b - a, target) + 0.5));
        if (!isfinite(fixlo))
            a = floor(a + 1e-9) - 0.5;
        if (!isfinite(fixhi))
            b = ceil(b - 1e-9) + 0.5;
        *lo = a;
        *hi = b;
        *step = st;
        *t0 = ceil(a / st - 1e-9) * st;
        if (*t0 < a)
            *t0 += st;
        return;
    }
    double st = nice_step(b - a, target);
    if (!isfinite(fixlo))
        a = floor(a / st + 1e-9) * st;
    if (!isfinite(fixhi))
        b = ceil(b / st - 1e-9) * st;
    *lo = a;
    *hi = b;
    *step = st;
    *t0 = ceil(a / st - 1e-9) * st;
}

static void fmt_tick(char *buf, size_t n, double v, double step) {
    int dec = decimals_for(step);
    if (fabs(v) < step * 1e-6)
        v = 0;
    /* U+2212 MINUS SIGN for negative labels */
    snprintf(buf, n, "%s%.*f", v < 0 ? "\xe2\x88\x92" : "", dec, fabs(v));
}

/* ---------------------------------------------------------------- text */
/* Drawing state attached to a cairo context: the font family, an optional list of every text
 * drawn (rr_plot_texts, and SVG <text> output), and whether glyphs are drawn at all. */
typedef struct text_piece {
    char text[256];
    cairo_matrix_t m;  /* user-to-device matrix at the time it was drawn */
    double x, y, size; /* baseline start, user space */
    int bold;
    double rgb[3];
} text_piece;

typedef struct draw_state {
    const char *family;
    int role, panel;     /* what the next texts are (set by the drawing code) */
    rr_plot_text *boxes; /* nullable */
    int max_boxes, n_boxes;
    text_piece *pieces; /* SVG text mode: pieces instead of glyphs */
    int max_pieces, n_pieces, overflow;
    int glyphs; /* 1 draw the glyphs (0: svg text mode) */
} draw_state;

static const cairo_user_data_key_t state_key;

static draw_state *state_of(cairo_t *cr) { return cairo_get_user_data(cr, &state_key); }

static void set_role(cairo_t *cr, int role, int panel) {
    draw_state *st = state_of(cr);
    if (st) {
        st->role = role;
        st->panel = panel;
    }
}

static void set_font(cairo_t *cr, double size, int bold) {
    const draw_state *st = state_of(cr);
    cairo_select_font_face(cr, st && st->family && st->family[0] ? st->family : FONT_FACE,
                           CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
}

static double font_size(cairo_t *cr) {
    cairo_matrix_t m;
    cairo_get_font_matrix(cr, &m);
    return m.yy;
}

static int font_bold(cairo_t *cr) {
    cairo_font_face_t *ff = cairo_get_font_face(cr);
    return cairo_font_face_get_type(ff) == CAIRO_FONT_TYPE_TOY &&
           cairo_toy_font_face_get_weight(ff) == CAIRO_FONT_WEIGHT_BOLD;
}

static double text_w(cairo_t *cr, const char *s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    return e.x_advance;
}

/* a label split into runs of normal and subscript text: "a_y" -> "a" + sub "y", "z_{u1}" ->
 * "z" + sub "u1"; a subscript without braces is the letters and digits after '_' */
#define MAX_RUNS 8
typedef struct rich {
    int n;
    char run[MAX_RUNS][128];
    int sub[MAX_RUNS];
} rich;

static int is_alnum_ascii(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

static void rich_parse(const char *s, int markup, rich *r) {
    memset(r, 0, sizeof *r);
    int k = 0;
    size_t len = 0;
    for (const char *p = s; *p;) {
        if (markup && *p == '_' && (p[1] == '{' || is_alnum_ascii(p[1])) && k + 2 < MAX_RUNS) {
            const char *a = p + 1, *b;
            if (*a == '{') {
                a++;
                b = strchr(a, '}');
                if (!b)
                    b = a + strlen(a);
            } else {
                for (b = a; is_alnum_ascii(*b); b++)
                    ;
            }
            if (len)
                k++; /* close the normal run before it */
            snprintf(r->run[k], sizeof r->run[k], "%.*s", (int)(b - a), a);
            r->sub[k++] = 1;
            len = 0;
            p = *b == '}' ? b + 1 : b;
            continue;
        }
        if (len + 1 < sizeof r->run[k])
            r->run[k][len++] = *p;
        p++;
    }
    r->n = len || k == 0 ? k + 1 : k;
}

#define SUB_SCALE 0.72
#define SUB_DROP 0.22

static double rich_w(cairo_t *cr, const rich *r) {
    double size = font_size(cr), w = 0;
    for (int k = 0; k < r->n; k++) {
        cairo_set_font_size(cr, r->sub[k] ? SUB_SCALE * size : size);
        w += text_w(cr, r->run[k]);
    }
    cairo_set_font_size(cr, size);
    return w;
}

static void record_piece(cairo_t *cr, draw_state *st, const char *s, double x, double y) {
    if (!st->pieces)
        return;
    if (st->n_pieces >= st->max_pieces) {
        st->overflow = 1;
        return;
    }
    text_piece *tp = &st->pieces[st->n_pieces++];
    snprintf(tp->text, sizeof tp->text, "%s", s);
    cairo_get_matrix(cr, &tp->m);
    tp->x = x;
    tp->y = y;
    tp->size = font_size(cr);
    tp->bold = font_bold(cr);
    double a = 1;
    tp->rgb[0] = tp->rgb[1] = tp->rgb[2] = 0;
    cairo_pattern_get_rgba(cairo_get_source(cr), &tp->rgb[0], &tp->rgb[1], &tp->rgb[2], &a);
}

/* draws s with its anchor at (x, y): ax 0 left, 0.5 centre, 1 right; ay 0 top, 0.5 middle,
 * 1 baseline-ish bottom (font ascent based, independent of the string's glyphs); markup 1 reads
 * "_x" as a subscript. Records the ink box (device space) in the context's text list. */
static void text_at_m(cairo_t *cr, double x, double y, double ax, double ay, const char *s,
                      int markup) {
    rich r;
    rich_parse(s, markup, &r);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    const double size = font_size(cr);
    double w = rich_w(cr, &r), h = fe.ascent * 0.78; /* cap height of DejaVu ~ 0.73 em */
    double cx = x - ax * w, cy = y + h * (1 - ay);
    draw_state *st = state_of(cr);
    double ix0 = INFINITY, iy0 = INFINITY, ix1 = -INFINITY, iy1 = -INFINITY;
    for (int k = 0; k < r.n; k++) {
        double fs = r.sub[k] ? SUB_SCALE * size : size, by = cy + (r.sub[k] ? SUB_DROP * size : 0);
        cairo_set_font_size(cr, fs);
        cairo_text_extents_t e;
        cairo_text_extents(cr, r.run[k], &e);
        if (e.width > 0 || e.height > 0) {
            /* the ink box's four corners in device space */
            double px[4] = {cx + e.x_bearing, cx + e.x_bearing + e.width, cx + e.x_bearing,
                            cx + e.x_bearing + e.width};
            double py[4] = {by + e.y_bearing, by + e.y_bearing, by + e.y_bearing + e.height,
                            by + e.y_bearing + e.height};
            for (int c = 0; c < 4; c++) {
                cairo_user_to_device(cr, &px[c], &py[c]);
                ix0 = fmin(ix0, px[c]);
                ix1 = fmax(ix1, px[c]);
                iy0 = fmin(iy0, py[c]);
                iy1 = fmax(iy1, py[c]);
            }
        }
        if (st && !st->glyphs) {
            record_piece(cr, st, r.run[k], cx, by);
        } else {
            cairo_move_to(cr, cx, by);
            cairo_show_text(cr, r.run[k]);
        }
        cx += e.x_advance;
    }
    cairo_set_font_size(cr, size);
    cairo_new_path(cr);
    if (st && st->boxes && isfinite(ix0)) {
        if (st->n_boxes < st->max_boxes) {
            rr_plot_text *b = &st->boxes[st->n_boxes];
            snprintf(b->text, sizeof b->text, "%s", s);
            b->role = st->role;
            b->panel = st->panel;
            b->x0 = ix0;
            b->y0 = iy0;
            b->x1 = ix1;
            b->y1 = iy1;
        }
        st->n_boxes++;
    }
}

static void text_at(cairo_t *cr, double x, double y, double ax, double ay, const char *s) {
    text_at_m(cr, x, y, ax, ay, s, 0);
}

static void copy_trunc(char *dst, size_t n, const char *src) {
    size_t l = strlen(src);
    if (l >= n)
        l = n - 1;
    memcpy(dst, src, l);
    dst[l] = '\0';
}

/* word-wraps s into lines of at most width; returns the number of lines, copying them into
 * lines[] (each up to 255 bytes) when given */
static int wrap_text(cairo_t *cr, const char *s, double width, char (*lines)[256], int max_lines) {
    int nl = 0;
    char cur[256] = "";
    const char *p = s;
    while (*p && nl < max_lines) {
        while (*p == ' ')
            p++;
        const char *q = p;
        while (*q && *q != ' ' && *q != '\n')
            q++;
        char word[256];
        size_t wl = (size_t)(q - p) < sizeof word - 1 ? (size_t)(q - p) : sizeof word - 1;
        memcpy(word, p, wl);
        word[wl] = '\0';
        char trial[512];
        snprintf(trial, sizeof trial, "%s%s%s", cur, cur[0] ? " " : "", word);
        if (cur[0] && text_w(cr, trial) > width) {
            if (lines)
                snprintf(lines[nl], 256, "%s", cur);
            nl++;
            snprintf(cur, sizeof cur, "%s", word);
        } else {
            copy_trunc(cur, sizeof cur, trial);
        }
        p = q;
        if (*p == '\n') {
            if (lines && nl < max_lines)
                snprintf(lines[nl], 256, "%s", cur);
            nl++;
            cur[0] = '\0';
            p++;
        }
    }
    if (cur[0] && nl < max_lines) {
        if (lines)
            snprintf(lines[nl], 256, "%s", cur);
        nl++;
    }
    return nl;
}

/* splits s into two lines at the space that makes the longer of the two shortest (markup
 * measured as drawn); returns 1, or 0 when s has no space (one line) */
static int split2(cairo_t *cr, const char *s, char out[2][256]) {
    double best = INFINITY;
    int found = 0;
    size_t n = strlen(s);
    for (size_t k = 1; k + 1 < n && k < 255; k++) {
        if (s[k] != ' ')
            continue;
        char a[256], b[256];
        snprintf(a, sizeof a, "%.*s", (int)k, s);
        snprintf(b, sizeof b, "%s", s + k + 1);
        rich ra, rb;
        rich_parse(a, 1, &ra);
        rich_parse(b, 1, &rb);
        double w = fmax(rich_w(cr, &ra), rich_w(cr, &rb));
        if (w < best) {
            best = w;
            memcpy(out[0], a, sizeof a);
            memcpy(out[1], b, sizeof b);
            found = 1;
        }
    }
    if (!found)
        snprintf(out[0], 256, "%s", s);
    return found;
}

/* ---------------------------------------------------------------- layout */
typedef struct box {
    double x0, y0, x1, y1;
} box;
static double legend_place(const rr_plot_figure *f, const rr_plot_layout *L, int i,
                           const rr_plot_panel *p, double bw, double bh, const box *avoid,
                           int n_avoid, double *bx, double *by);

#define MAX_CAPTION_LINES 12

typedef struct text_sizes {
    double font, small, title;
    double line_h, small_h, title_h;
} text_sizes;

static void sizes_of(const rr_plot_figure *f, text_sizes *ts) {
    ts->font = f->font_pt;
    ts->small = 0.85 * f->font_pt;
    ts->title = 1.15 * f->font_pt;
    ts->line_h = 1.3 * ts->font;
    ts->small_h = 1.3 * ts->small;
    ts->title_h = 1.35 * ts->title;
}

/* legend box size of a panel (small font set by the caller); returns the number of entries */
#define LEGEND_SAMPLE 22
static int legend_size(cairo_t *cr, const text_sizes *ts, const rr_plot_panel *p, double *bw,
                       double *bh) {
    int nl = 0;
    double lw_max = 0;
    for (int k = 0; k < p->n_series; k++)
        if (p->series[k].label[0]) {
            nl++;
            lw_max = fmax(lw_max, text_w(cr, p->series[k].label));
        }
    *bw = LEGEND_SAMPLE + 10 + lw_max + 6;
    *bh = nl * ts->small_h + 5;
    return nl;
}

/* legend entries in rows of at most width (outside legends above a panel); returns the number of
 * rows, and each entry's row and x offset when given */
static int legend_rows(cairo_t *cr, const text_sizes *ts, const rr_plot_panel *p, double width,
                       double *xoff) {
    (void)ts;
    int rows = 0;
    double x = 0;
    for (int k = 0; k < p->n_series; k++) {
        if (!p->series[k].label[0])
            continue;
        double ew = LEGEND_SAMPLE + 6 + text_w(cr, p->series[k].label) + 12;
        if (rows == 0 || (x > 0 && x + ew - 12 > width)) {
            rows++;
            x = 0;
        }
        if (xoff) {
            xoff[2 * k] = rows - 1;
            xoff[2 * k + 1] = x;
        }
        x += ew;
    }
    return rows;
}

static int has_legend(const rr_plot_figure *f, const rr_plot_panel *p) {
    return p->legend && f->legend_pos != RR_LEGEND_NONE;
}

/* the panels that share y limits with panel i: same y label, both automatic */
static int shares_y(const rr_plot_figure *f, int i, int j) {
    const rr_plot_panel *a = &f->panel[i], *b = &f->panel[j];
    return f->share_y && a->ylabel[0] && !strcmp(a->ylabel, b->ylabel) && isnan(a->ymin) &&
           isnan(a->ymax) && isnan(b->ymin) && isnan(b->ymax);
}

static int layout_with(cairo_t *cr, const rr_plot_figure *f, rr_plot_layout *L, rr_diag *d,
                       const int *legend_above) {
    memset(L, 0, sizeof *L);
    if (f->n_panels < 1 || f->n_panels > RR_PLOT_MAX_PANELS) {
        rr_diag_set(d, NULL, 0, "panels", "1 to 4 panels", NULL, "figure has %d panels",
                    f->n_panels);
        return RR_EINVAL;
    }
    if (!(f->width_in > 0.5 && f->width_in < 100 && f->height_in > 0.5 && f->height_in < 100)) {
        rr_diag_set(d, NULL, 0, "size_in", "width and height between 0.5 and 100 in", NULL, NULL);
        return RR_EINVAL;
    }
    if (!(f->dpi >= 10 && f->dpi <= 2400)) {
        rr_diag_set(d, NULL, 0, "dpi", "10 to 2400", NULL, NULL);
        return RR_EINVAL;
    }
    if (!(f->font_pt >= 3 && f->font_pt <= 72)) {
        rr_diag_set(d, NULL, 0, "font_pt", "3 to 72 pt", NULL, NULL);
        return RR_EINVAL;
    }
    if (f->legend_pos < 0 || f->legend_pos >= RR_LEGEND_N_POS) {
        rr_diag_set(d, NULL, 0, "legend", "best, outside, ne, nw, se, sw or none", NULL, NULL);
        return RR_EINVAL;
    }
    text_sizes ts;
    sizes_of(f, &ts);
    L->width_pt = f->width_in * 72.0;
    L->height_pt = f->height_in * 72.0;
    L->n_panels = f->n_panels;

    /* limits and ticks first: the widest y tick label sets the left margin; panels with the
     * same quantity (same y label) share their y range */
    double max_label_w = 0, ylo[RR_PLOT_MAX_PANELS], yhi[RR_PLOT_MAX_PANELS];
    int any_ylabel = 0;
    set_font(cr, ts.font, 0);
    for (int i = 0; i < f->n_panels; i++)
        data_range(&f->panel[i], 1, &ylo[i], &yhi[i]);
    for (int i = 0; i < f->n_panels; i++) {
        const rr_plot_panel *p = &f->panel[i];
        double lo, hi;
        data_range(p, 0, &lo, &hi);
        axis_limits(p->xmin, p->xmax, lo, hi, p->integer_x, 8, 0.0, &L->panel[i].xmin,
                    &L->panel[i].xmax, &L->panel[i].xtick0, &L->panel[i].xstep);
        lo = ylo[i];
        hi = yhi[i];
        for (int j = 0; j < f->n_panels; j++)
            if (j != i && shares_y(f, i, j)) {
                lo = fmin(lo, ylo[j]);
                hi = fmax(hi, yhi[j]);
            }
        int ytarget = f->n_panels > 1 ? 4 : 6;
        axis_limits(p->ymin, p->ymax, lo, hi, 0, ytarget, 0.03, &L->panel[i].ymin,
                    &L->panel[i].ymax, &L->panel[i].ytick0, &L->panel[i].ystep);
        for (double v = L->panel[i].ytick0; v <= L->panel[i].ymax + 1e-9 * L->panel[i].ystep;
             v += L->panel[i].ystep) {
            char b[64];
            fmt_tick(b, sizeof b, v, L->panel[i].ystep);
            double w = text_w(cr, b);
            if (w > max_label_w)
                max_label_w = w;
        }
        if (p->ylabel[0])
            any_ylabel = 1;
    }

    /* margins; a y label too long for its panel wraps to two lines (the left margin grows by a
     * line), and shrinks only if two lines still do not fit; legends above a panel take rows
     * there. The heights depend on the width (legend rows) and the width on the heights (label
     * lines): iterate to a fixed point (three passes at most). */
    /* a field's colour scale; its bar (and the bar's tick labels and label) widen the right
     * margin */
    double bar_w = 0;
    for (int i = 0; i < f->n_panels; i++) {
        const rr_plot_field *fz = f->panel[i].field;
        if (!fz || fz->nx < 2 || fz->ny < 2)
            continue;
        double lo, hi, wmax = 0;
        field_range(fz, &lo, &hi);
        axis_limits(fz->zmin, fz->zmax, lo, hi, 0, 6, 0.0, &L->panel[i].zmin, &L->panel[i].zmax,
                    &L->panel[i].ztick0, &L->panel[i].zstep);
        for (double v = L->panel[i].ztick0; v <= L->panel[i].zmax + 1e-9 * L->panel[i].zstep;
             v += L->panel[i].zstep) {
            char b[64];
            fmt_tick(b, sizeof b, v, L->panel[i].zstep);
            wmax = fmax(wmax, text_w(cr, b));
        }
        bar_w = fmax(bar_w, BAR_GAP_PT + BAR_PT + TICK_PT + 2 + wmax + 4 +
                                (fz->zlabel[0] ? ts.line_h : 0));
    }
    double mr = isfinite(f->margin_pt[1]) ? f->margin_pt[1] : 12 + bar_w;
    int title_lines = 0;
    if (f->title[0]) {
        set_font(cr, ts.title, 1);
        title_lines = wrap_text(cr, f->title, L->width_pt - 4 * PAD_PT, NULL, 4);
        set_font(cr, ts.font, 0);
    }
    double mt = isfinite(f->margin_pt[2])
                    ? f->margin_pt[2]
                    : (f->title[0] ? title_lines * ts.title_h + 3 * PAD_PT : 2 * PAD_PT);
    double cap_h = 0;
    if (f->caption[0]) {
        set_font(cr, ts.small, 0);
        int nl = wrap_text(cr, f->caption, L->width_pt - 2 * PAD_PT - 6, NULL, MAX_CAPTION_LINES);
        cap_h = nl * ts.small_h + PAD_PT;
        set_font(cr, ts.font, 0);
    }
    if (f->grow_height)
        L->height_pt += cap_h + (mt - 2 * PAD_PT);
    const double xdeco = TICK_PT + 2 + ts.line_h; /* ticks and tick labels below each panel */
    const double mb = isfinite(f->margin_pt[3]) ? f->margin_pt[3] : 0;
    double wsum = 0;
    for (int i = 0; i < f->n_panels; i++)
        wsum += f->panel[i].weight > 0 ? f->panel[i].weight : 1;
    int ylines = any_ylabel ? 1 : 0;
    for (int pass = 0; pass < 3; pass++) {
        double ml = isfinite(f->margin_pt[0])
                        ? f->margin_pt[0]
                        : PAD_PT + ylines * ts.line_h + max_label_w + TICK_PT + 3;
        const double pw = L->width_pt - ml - mr;
        if (pw < 20) {
            rr_diag_set(d, NULL, 0, "size_in", "a figure wide enough for its axes", NULL, NULL);
            return RR_EINVAL;
        }
        double above[RR_PLOT_MAX_PANELS], below[RR_PLOT_MAX_PANELS], deco_total = 0;
        for (int i = 0; i < f->n_panels; i++) {
            const rr_plot_panel *p = &f->panel[i];
            below[i] = xdeco + (p->xlabel[0] ? ts.line_h : 0) + PAD_PT;
            above[i] = p->title[0] ? ts.line_h : (i > 0 ? PAD_PT : 0);
            L->panel[i].legend_above = legend_above && legend_above[i] && has_legend(f, p);
            if (L->panel[i].legend_above) {
                set_font(cr, ts.small, 0);
                above[i] += legend_rows(cr, &ts, p, pw, NULL) * ts.small_h + 4;
                set_font(cr, ts.font, 0);
            }
            if (i == f->n_panels - 1 && isfinite(f->margin_pt[3]))
                below[i] = 0;
            deco_total += below[i] + above[i];
        }
        double avail = L->height_pt - mt - deco_total - cap_h - mb;
        if (avail < 20 * f->n_panels) {
            rr_diag_set(d, NULL, 0, "size_in", "a figure tall enough for its panels and caption",
                        NULL, "only %.0f pt left for %d panels", avail, f->n_panels);
            return RR_EINVAL;
        }
        double y = mt;
        int need = any_ylabel ? 1 : 0;
        for (int i = 0; i < f->n_panels; i++) {
            const rr_plot_panel *p = &f->panel[i];
            double h = avail * (p->weight > 0 ? p->weight : 1) / wsum;
            y += above[i];
            L->panel[i].x = ml;
            L->panel[i].w = pw;
            L->panel[i].y = y;
            L->panel[i].h = h;
            y += h + below[i];
            L->panel[i].ylabel_lines = p->ylabel[0] ? 1 : 0;
            L->panel[i].ylabel_pt = ts.font;
            if (!p->ylabel[0])
                continue;
            rich r;
            rich_parse(p->ylabel, 1, &r);
            if (rich_w(cr, &r) <= h - 2)
                continue;
            char lines[2][256];
            int nl = split2(cr, p->ylabel, lines) ? 2 : 1;
            double wmax = 0;
            for (int l = 0; l < nl; l++) {
                rich_parse(lines[l], 1, &r);
                wmax = fmax(wmax, rich_w(cr, &r));
            }
            L->panel[i].ylabel_lines = nl;
            if (nl == 2)
                need = 2;
            if (wmax > h - 2)
                L->panel[i].ylabel_pt = fmax(3.0, ts.font * (h - 2) / wmax);
        }
        if (need <= ylines || isfinite(f->margin_pt[0]))
            break;
        ylines = need;
    }
    /* whole-number axes (cycles) label every number when the widest label fits in its slot */
    for (int i = 0; i < f->n_panels; i++) {
        if (!f->panel[i].integer_x || !isnan(f->panel[i].xmin) || L->panel[i].xstep <= 1)
            continue;
        char b[64];
        fmt_tick(b, sizeof b, L->panel[i].xmax, 1);
        double slot = L->panel[i].w / (L->panel[i].xmax - L->panel[i].xmin);
        if (slot >= text_w(cr, b) + 0.6 * ts.font) {
            L->panel[i].xstep = 1;
            L->panel[i].xtick0 = ceil(L->panel[i].xmin - 1e-9);
        }
    }
    return RR_OK;
}

static cairo_t *scratch_cr(cairo_surface_t **surf) {
    *surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    return cairo_create(*surf);
}

static void attach_state(cairo_t *cr, draw_state *st, const rr_plot_figure *f) {
    st->family = f->font_family;
    st->role = RR_TEXT_TITLE;
    st->panel = -1;
    cairo_set_user_data(cr, &state_key, st, NULL);
}

int rr_plot_layout_compute(const rr_plot_figure *f, rr_plot_layout *L, rr_diag *d) {
    cairo_surface_t *s;
    cairo_t *cr = scratch_cr(&s);
    draw_state st = {0};
    st.glyphs = 1;
    attach_state(cr, &st, f);
    /* legends above their panel: all with OUTSIDE; with BEST, those that would cover data
     * wherever they went inside (a second pass makes room for them) */
    int above[RR_PLOT_MAX_PANELS] = {0}, any = 0;
    for (int i = 0; i < f->n_panels && i < RR_PLOT_MAX_PANELS; i++)
        above[i] = f->legend_pos == RR_LEGEND_OUTSIDE;
    int rc = layout_with(cr, f, L, d, above);
    if (rc == RR_OK && f->legend_pos == RR_LEGEND_BEST) {
        text_sizes ts;
        sizes_of(f, &ts);
        set_font(cr, ts.small, 0);
        for (int i = 0; i < f->n_panels; i++) {
            double bw, bh, bx, by;
            const rr_plot_panel *p = &f->panel[i];
            if (has_legend(f, p) && legend_size(cr, &ts, p, &bw, &bh) > 0 &&
                legend_place(f, L, i, p, bw, bh, NULL, 0, &bx, &by) > 0)
                above[i] = any = 1;
        }
        if (any)
            rc = layout_with(cr, f, L, d, above);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return rc;
}

static void map_pt(const rr_plot_layout *L, int i, double x, double y, double *px, double *py) {
    const double fx = (x - L->panel[i].xmin) / (L->panel[i].xmax - L->panel[i].xmin);
    const double fy = (y - L->panel[i].ymin) / (L->panel[i].ymax - L->panel[i].ymin);
    *px = L->panel[i].x + fx * L->panel[i].w;
    *py = L->panel[i].y + (1 - fy) * L->panel[i].h;
}

int rr_plot_map(const rr_plot_figure *f, const rr_plot_layout *L, int i, rr_plot_format fmt,
                double x, double y, double *ox, double *oy) {
    if (i < 0 || i >= L->n_panels)
        return RR_EINVAL;
    map_pt(L, i, x, y, ox, oy);
    if (fmt == RR_PLOT_PNG) {
        double s = f->dpi / 72.0;
        *ox *= s;
        *oy *= s;
    }
    return RR_OK;
}

/* ---------------------------------------------------------------- drawing */
static void set_dash(cairo_t *cr, int dash, double lw) {
    static const double dashed[] = {5.5, 3.0}, dotted[] = {0.1, 2.6},
                        dashdot[] = {6, 2.5, 0.1, 2.5}, longd[] = {11, 3.5};
    cairo_set_line_cap(cr, dash == RR_DASH_DOTTED || dash == RR_DASH_DASHDOT ? CAIRO_LINE_CAP_ROUND
                                                                             : CAIRO_LINE_CAP_BUTT);
    double k = lw / DEFAULT_LINE_PT > 0.7 ? lw / DEFAULT_LINE_PT : 0.7, v[4];
    const double *src = NULL;
    int n = 0;
    switch (dash) {
    case RR_DASH_DASHED:
        src = dashed, n = 2;
        break;
    case RR_DASH_DOTTED:
        src = dotted, n = 2;
        break;
    case RR_DASH_DASHDOT:
        src = dashdot, n = 4;
        break;
    case RR_DASH_LONG:
        src = longd, n = 2;
        break;
    default:
        break;
    }
    for (int j = 0; j < n; j++)
        v[j] = src[j] * k;
    cairo_set_dash(cr, n ? v : NULL, n, 0);
}

static void marker(cairo_t *cr, int shape, double x, double y, double r) {
    switch (shape % 5) {
    case 0:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0, 2 * RR_PI);
        break;
    case 1:
        cairo_rectangle(cr, x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
        break;
    case 2:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + r, y + 0.75 * r);
        cairo_line_to(cr, x - r, y + 0.75 * r);
        cairo_close_path(cr);
        break;
    case 3:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    default:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x + r, y - r);
        cairo_line_to(cr, x - r, y + r);
        break;
    }
}

static int series_dash(const rr_plot_series *s, int k) {
    return s->dash >= 0 ? s->dash % RR_DASH_N : k % RR_DASH_N;
}
static int series_color(const rr_plot_series *s, int k) {
    return s->color >= 0 ? s->color % 8 : k % 8;
}
static int series_shape(const rr_plot_series *s, int k) {
    return s->marker_shape > 0 ? s->marker_shape - 1 : k;
}

/* one series: a single path (NAN breaks it into sub-paths), then its markers as another */
static void draw_series(cairo_t *cr, const rr_plot_layout *L, int i, const rr_plot_series *s,
                        int k) {
    const double *c = palette[series_color(s, k)];
    double lw = s->width_pt > 0 ? s->width_pt : DEFAULT_LINE_PT;
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, lw);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    set_dash(cr, series_dash(s, k), lw);
    cairo_new_path(cr);
    int pen = 0;
    if (s->markers == 2)
        pen = -1; /* markers only */
    for (int j = 0; j < s->n; j++) {
        if (!isfinite(s->x[j]) || !isfinite(s->y[j])) {
            pen = 0;
            continue;
        }
        if (pen < 0)
            break;
        double px, py;
        map_pt(L, i, s->x[j], s->y[j], &px, &py);
        if (pen)
            cairo_line_to(cr, px, py);
        else
            cairo_move_to(cr, px, py);
        pen = 1;
    }
    cairo_stroke(cr);
    if (s->markers) {
        cairo_set_dash(cr, NULL, 0, 0);
        cairo_set_line_width(cr, s->markers == 2 ? lw : 0.9);
        for (int j = 0; j < s->n; j++) {
            if (!isfinite(s->x[j]) || !isfinite(s->y[j]))
                continue;
            double px, py;
            map_pt(L, i, s->x[j], s->y[j], &px, &py);
            marker(cr, series_shape(s, k), px, py, s->markers == 2 ? 3.2 : 2.6);
        }
        cairo_stroke(cr);
    }
}

/* obstacles a legend should not cover besides the data: the span notes and the panel note */

static double overlap(box a, box b) {
    double w = fmin(a.x1, b.x1) - fmax(a.x0, b.x0), h = fmin(a.y1, b.y1) - fmax(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

/* data points under a box: every series sampled along its line (segments split so that no
 * step is longer than 2 pt, so a line crossing the box counts even between samples) */
static long points_under(const rr_plot_layout *L, int i, const rr_plot_panel *p, box b) {
    long cnt = 0;
    for (int s = 0; s < p->n_series; s++) {
        const rr_plot_series *se = &p->series[s];
        double qx = NAN, qy = NAN;
        for (int j = 0; j < se->n; j++) {
            double px, py;
            if (!isfinite(se->x[j]) || !isfinite(se->y[j])) {
                qx = NAN;
                continue;
            }
            map_pt(L, i, se->x[j], se->y[j], &px, &py);
            int steps = 1;
            if (isfinite(qx)) {
                double len = hypot(px - qx, py - qy);
                if (len < 1.0 && j + 1 < se->n)
                    continue; /* dense data: keep the last counted point as the anchor */
                steps = len > 2 ? (int)fmin(ceil(len / 2), 400) : 1;
            }
            for (int k = 1; k <= steps; k++) {
                double fx = isfinite(qx) ? qx + (px - qx) * k / steps : px,
                       fy = isfinite(qx) ? qy + (py - qy) * k / steps : py;
                if (fx >= b.x0 && fx <= b.x1 && fy >= b.y0 && fy <= b.y1)
                    cnt++;
            }
            qx = px;
            qy = py;
        }
    }
    return cnt;
}

/* where the legend of panel i goes (top-left corner of its box) */
static double legend_place(const rr_plot_figure *f, const rr_plot_layout *L, int i,
                           const rr_plot_panel *p, double bw, double bh, const box *avoid,
                           int n_avoid, double *bx, double *by) {
    const double x0 = L->panel[i].x, y0 = L->panel[i].y, w = L->panel[i].w, h = L->panel[i].h;
    const double left = x0 + 4, right = x0 + w - bw - 4, mid = x0 + (w - bw) / 2;
    const double top = y0 + 4, bottom = y0 + h - bh - 4, centre = y0 + (h - bh) / 2;
    switch (f->legend_pos) {
    case RR_LEGEND_NE:
        *bx = right, *by = top;
        return 0;
    case RR_LEGEND_NW:
        *bx = left, *by = top;
        return 0;
    case RR_LEGEND_SE:
        *bx = right, *by = bottom;
        return 0;
    case RR_LEGEND_SW:
        *bx = left, *by = bottom;
        return 0;
    default:
        break;
    }
    /* best: corners first, then the edge middles, then the centre; ties keep the earlier */
    const double cx[9] = {right, left, right, left, mid, mid, left, right, mid};
    const double cy[9] = {top, top, bottom, bottom, top, bottom, centre, centre, centre};
    double best = -1;
    int bk = 0;
    for (int k = 0; k < 9; k++) {
        box b = {cx[k] - 3, cy[k] - 3, cx[k] + bw + 3, cy[k] + bh + 3};
        double cost = (double)points_under(L, i, p, b);
        for (int o = 0; o < n_avoid; o++)
            cost += overlap(b, avoid[o]) > 0 ? 1e6 : 0; /* never over a note */
        if (best < 0 || cost < best) {
            best = cost;
            bk = k;
        }
    }
    *bx = cx[bk];
    *by = cy[bk];
    return best;
}

/* ---------------------------------------------------------------- fields (heat maps) */
/* colour of value v on panel i's scale: diverging (red below the level, white at it, blue
 * above; ColorBrewer RdBu's ends) or sequential (viridis, five of its anchors) */
static void field_color(const rr_plot_field *fz, double lo, double hi, double v, double rgb[3]) {
    static const double seq[5][3] = {{0.267, 0.005, 0.329},
                                     {0.229, 0.322, 0.546},
                                     {0.128, 0.567, 0.551},
                                     {0.369, 0.789, 0.383},
                                     {0.993, 0.906, 0.144}};
    static const double red[3] = {0.698, 0.094, 0.169}, mid[3] = {0.969, 0.969, 0.969},
                        blue[3] = {0.129, 0.400, 0.675};
    if (fz->diverging && isfinite(fz->level)) {
        double t;
        const double *end;
        if (v < fz->level) {
            t = lo < fz->level ? (fz->level - v) / (fz->level - lo) : 1;
            end = red;
        } else {
            t = hi > fz->level ? (v - fz->level) / (hi - fz->level) : 1;
            end = blue;
        }
        t = fmin(1, fmax(0, t));
        for (int c = 0; c < 3; c++)
            rgb[c] = mid[c] + (end[c] - mid[c]) * (0.15 + 0.85 * t);
        return;
    }
    double t = hi > lo ? fmin(1, fmax(0, (v - lo) / (hi - lo))) * 4 : 0;
    int k = (int)fmin(3, floor(t));
    for (int c = 0; c < 3; c++)
        rgb[c] = seq[k][c] + (seq[k + 1][c] - seq[k][c]) * (t - k);
}

/* the band value v falls in: the middle of its half tick interval of the colour bar */
static double band_of(const rr_plot_layout *L, int i, double v) {
    const double t0 = L->panel[i].ztick0, st = 0.5 * L->panel[i].zstep;
    double b = floor((v - t0) / st);
    double m = t0 + (b + 0.5) * st;
    return fmin(L->panel[i].zmax, fmax(L->panel[i].zmin, m));
}

/* cell index and fraction of coordinate v in the increasing nodes c[0..n-1]; -1 outside */
static int cell_of(const double *c, int n, double v, double *frac) {
    if (!(v >= c[0] && v <= c[n - 1]))
        return -1;
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int m = (lo + hi) / 2;
        if (c[m] <= v)
            lo = m;
        else
            hi = m;
    }
    *frac = (v - c[lo]) / (c[lo + 1] - c[lo]);
    return lo;
}

static double bilinear(const rr_plot_field *fz, int ci, double fx, int cj, double fy) {
    const double *z = fz->z;
    const int nx = fz->nx;
    double a = z[cj * nx + ci], b = z[cj * nx + ci + 1], c = z[(cj + 1) * nx + ci],
           e = z[(cj + 1) * nx + ci + 1];
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + e * fx) * fy;
}

/* the filled map: an image at the device resolution (at least 2 px per point) painted into the
 * plot area; in a cell with a missing corner each pixel takes its nearest node's value, and
 * stays transparent where that node has none (as outside the grid) */
static void draw_field(cairo_t *cr, const rr_plot_layout *L, int i, const rr_plot_field *fz) {
    const double x0 = L->panel[i].x, y0 = L->panel[i].y, w = L->panel[i].w, h = L->panel[i].h;
    double sx = 1, sy = 0;
    cairo_user_to_device_distance(cr, &sx, &sy);
    const double scale = fmax(2.0, hypot(sx, sy));
    const int W = (int)ceil(w * scale), H = (int)ceil(h * scale);
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
    if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return;
    }
    cairo_surface_flush(img);
    unsigned char *data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    int *cx = malloc((size_t)W * sizeof *cx);
    double *fxs = malloc((size_t)W * sizeof *fxs);
    if (!cx || !fxs) {
        free(cx);
        free(fxs);
        cairo_surface_destroy(img);
        return;
    }
    const double xmin = L->panel[i].xmin, xmax = L->panel[i].xmax, ymin = L->panel[i].ymin,
                 ymax = L->panel[i].ymax;
    for (int u = 0; u < W; u++)
        cx[u] = cell_of(fz->x, fz->nx, xmin + (u + 0.5) / W * (xmax - xmin), &fxs[u]);
    for (int v = 0; v < H; v++) {
        uint32_t *row = (uint32_t *)(void *)(data + (size_t)v * (size_t)stride);
        double fy;
        int cj = cell_of(fz->y, fz->ny, ymax - (v + 0.5) / H * (ymax - ymin), &fy);
        for (int u = 0; u < W; u++) {
            row[u] = 0;
            if (cj < 0 || cx[u] < 0)
                continue;
            double z = bilinear(fz, cx[u], fxs[u], cj, fy);
            if (!isfinite(z)) /* a corner has no value: the nearest node's value, if it has one */
                z = fz->z[(cj + (fy >= 0.5)) * fz->nx + cx[u] + (fxs[u] >= 0.5)];
            if (!isfinite(z))
                continue;
            double rgb[3];
            field_color(fz, L->panel[i].zmin, L->panel[i].zmax, band_of(L, i, z), rgb);
            row[u] = 0xff000000u | (uint32_t)lround(rgb[0] * 255) << 16 |
                     (uint32_t)lround(rgb[1] * 255) << 8 | (uint32_t)lround(rgb[2] * 255);
        }
    }
    free(cx);
    free(fxs);
    cairo_surface_mark_dirty(img);
    cairo_save(cr);
    cairo_translate(cr, x0, y0);
    cairo_scale(cr, w / W, h / H);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(img);
}

/* the contour at fz->level: marching squares, the crossing on each cell edge by linear
 * interpolation (saddles split by the cell's mean). Returns the number of segments; the label
 * anchor (the segment midpoint farthest from the plot area's edges) into *ax, *ay. */
static int draw_contour(cairo_t *cr, const rr_plot_layout *L, int i, const rr_plot_field *fz,
                        double *ax, double *ay) {
    const double lv = fz->level;
    const double x0 = L->panel[i].x, y0 = L->panel[i].y, w = L->panel[i].w, h = L->panel[i].h;
    int nseg = 0;
    double best = -1;
    cairo_new_path(cr);
    for (int cj = 0; cj + 1 < fz->ny; cj++)
        for (int ci = 0; ci + 1 < fz->nx; ci++) {
            /* corners counter-clockwise from (ci, cj) */
            const int ix[4] = {ci, ci + 1, ci + 1, ci}, iy[4] = {cj, cj, cj + 1, cj + 1};
            double z[4];
            int code = 0, ok = 1;
            for (int k = 0; k < 4; k++) {
                z[k] = fz->z[iy[k] * fz->nx + ix[k]];
                ok = ok && isfinite(z[k]);
                code |= (z[k] >= lv) << k;
            }
            if (!ok || code == 0 || code == 15)
                continue;
            /* crossing points on the four edges (k -> k+1) */
            double px[4], py[4];
            int has[4];
            for (int k = 0; k < 4; k++) {
                int a = k, b = (k + 1) & 3;
                has[k] = ((z[a] >= lv) != (z[b] >= lv));
                if (!has[k])
                    continue;
                double t = (lv - z[a]) / (z[b] - z[a]);
                double xa = fz->x[ix[a]], ya = fz->y[iy[a]], xb = fz->x[ix[b]], yb = fz->y[iy[b]];
                map_pt(L, i, xa + t * (xb - xa), ya + t * (yb - ya), &px[k], &py[k]);
            }
            int pairs[2][2], np = 0;
            if (code == 5 || code == 10) { /* saddle: the mean decides which corners join */
                double m = 0.25 * (z[0] + z[1] + z[2] + z[3]);
                int join02 = (m >= lv) == (z[0] >= lv);
                if (join02 == (code == 5)) {
                    pairs[0][0] = 0, pairs[0][1] = 1, pairs[1][0] = 2, pairs[1][1] = 3;
                } else {
                    pairs[0][0] = 0, pairs[0][1] = 3, pairs[1][0] = 1, pairs[1][1] = 2;
                }
                np = 2;
            } else {
                int e[2], ne = 0;
                for (int k = 0; k < 4 && ne < 2; k++)
                    if (has[k])
                        e[ne++] = k;
                pairs[0][0] = e[0], pairs[0][1] = e[1];
                np = 1;
            }
            for (int q = 0; q < np; q++) {
                int a = pairs[q][0], b = pairs[q][1];
                cairo_move_to(cr, px[a], py[a]);
                cairo_line_to(cr, px[b], py[b]);
                double mx = 0.5 * (px[a] + px[b]), my = 0.5 * (py[a] + py[b]);
                double room = fmin(fmin(mx - x0, x0 + w - mx), fmin(my - y0, y0 + h - my));
                if (room > best) {
                    best = room;
                    *ax = mx;
                    *ay = my;
                }
                nseg++;
            }
        }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.8);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    return nseg;
}

/* the colour bar right of panel i: the bands, a frame, ticks with labels, the level marked */
static void draw_colorbar(cairo_t *cr, const rr_plot_layout *L, int i, const rr_plot_field *fz,
                          const text_sizes *ts) {
    const double bx = L->panel[i].x + L->panel[i].w + BAR_GAP_PT, by = L->panel[i].y,
                 bh = L->panel[i].h;
    const double lo = L->panel[i].zmin, hi = L->panel[i].zmax, st = L->panel[i].zstep;
    if (!(hi > lo))
        return;
#define ZY(v) (by + bh - ((v)-lo) / (hi - lo) * bh)
    for (double v = L->panel[i].ztick0 - st; v < hi; v += 0.5 * st) {
        double a = fmax(lo, v), b = fmin(hi, v + 0.5 * st);
        if (!(b > a))
            continue;
        double rgb[3];
        field_color(fz, lo, hi, band_of(L, i, 0.5 * (a + b)), rgb);
        cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
        cairo_rectangle(cr, bx, ZY(b), BAR_PT, ZY(a) - ZY(b));
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, bx, by, BAR_PT, bh);
    cairo_stroke(cr);
    if (isfinite(fz->level) && fz->level > lo && fz->level < hi) {
        cairo_set_line_width(cr, 1.8);
        cairo_move_to(cr, bx, ZY(fz->level));
        cairo_line_to(cr, bx + BAR_PT, ZY(fz->level));
        cairo_stroke(cr);
    }
    set_font(cr, ts->font, 0);
    set_role(cr, RR_TEXT_TICK, i);
    cairo_set_line_width(cr, 0.8);
    double wmax = 0;
    char b[64];
    for (double v = L->panel[i].ztick0; v <= hi + 1e-9 * st; v += st) {
        double y = ZY(v);
        cairo_move_to(cr, bx + BAR_PT, y);
        cairo_line_to(cr, bx + BAR_PT + TICK_PT, y);
        cairo_stroke(cr);
        fmt_tick(b, sizeof b, v, st);
        wmax = fmax(wmax, text_w(cr, b));
        text_at(cr, bx + BAR_PT + TICK_PT + 2, y, 0, 0.5, b);
    }
    if (fz->zlabel[0]) {
        set_role(cr, RR_TEXT_YLABEL, i);
        cairo_save(cr);
        cairo_translate(cr, bx + BAR_PT + TICK_PT + 2 + wmax + 4, by + bh / 2);
        cairo_rotate(cr, RR_PI / 2);
        text_at_m(cr, 0, 0, 0.5, 1, fz->zlabel, 1);
        cairo_restore(cr);
    }
#undef ZY
}

static void draw_panel(cairo_t *cr, const rr_plot_figure *f, const rr_plot_layout *L, int i,
                       const text_sizes *ts) {
    const rr_plot_panel *p = &f->panel[i];
    const double x0 = L->panel[i].x, y0 = L->panel[i].y, w = L->panel[i].w, h = L->panel[i].h;
    const double xs = L->panel[i].xstep, ys = L->panel[i].ystep;
    double px, py;

    /* shaded spans (spin-out): grey band, hatch, note at the top */
    for (int k = 0; k < p->n_spans; k++) {
        double a = fmax(p->spans[k].x0, L->panel[i].xmin),
               b = fmin(p->spans[k].x1, L->panel[i].xmax);
        if (!(b > a))
            continue;
        double xa, xb;
        map_pt(L, i, a, 0, &xa, &py);
        map_pt(L, i, b, 0, &xb, &py);
        cairo_save(cr);
        cairo_rectangle(cr, xa, y0, xb - xa, h);
        cairo_clip_preserve(cr);
        cairo_set_source_rgb(cr, 0.92, 0.92, 0.92);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.83, 0.83, 0.83);
        cairo_set_line_width(cr, 0.5);
        for (double s = xa - h; s < xb; s += 7) {
            cairo_move_to(cr, s, y0 + h);
            cairo_line_to(cr, s + h, y0);
        }
        cairo_stroke(cr);
        cairo_restore(cr);
    }

    /* a field under everything else; its contour goes on top of it, under the series */
    const rr_plot_field *fz = p->field && p->field->nx >= 2 && p->field->ny >= 2 ? p->field : NULL;
    double lab_x = NAN, lab_y = NAN;
    int n_contour = 0;
    if (fz) {
        cairo_save(cr);
        cairo_rectangle(cr, x0, y0, w, h);
        cairo_clip(cr);
        draw_field(cr, L, i, fz);
        if (isfinite(fz->level))
            n_contour = draw_contour(cr, L, i, fz, &lab_x, &lab_y);
        cairo_restore(cr);
    }

    /* grid */
    if (p->grid) {
        cairo_set_source_rgb(cr, 0.86, 0.86, 0.86);
        cairo_set_line_width(cr, 0.5);
        cairo_set_dash(cr, NULL, 0, 0);
        for (double v = L->panel[i].xtick0; v <= L->panel[i].xmax + 1e-9 * xs; v += xs) {
            map_pt(L, i, v, 0, &px, &py);
            cairo_move_to(cr, px, y0);
            cairo_line_to(cr, px, y0 + h);
        }
        for (double v = L->panel[i].ytick0; v <= L->panel[i].ymax + 1e-9 * ys; v += ys) {
            map_pt(L, i, 0, v, &px, &py);
            cairo_move_to(cr, x0, py);
            cairo_line_to(cr, x0 + w, py);
        }
        cairo_stroke(cr);
    }
    /* zero line when zero is inside the y range */
    if (!fz && L->panel[i].ymin < 0 && L->panel[i].ymax > 0) {
        map_pt(L, i, 0, 0, &px, &py);
        cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
        cairo_set_line_width(cr, 0.6);
        cairo_move_to(cr, x0, py);
        cairo_line_to(cr, x0 + w, py);
        cairo_stroke(cr);
    }

    /* series, clipped to the plot area */
    cairo_save(cr);
    cairo_rectangle(cr, x0, y0, w, h);
    cairo_clip(cr);
    for (int k = 0; k < p->n_series; k++)
        if (!fz || p->series[k].markers != 2)
            draw_series(cr, L, i, &p->series[k], k);
    cairo_restore(cr);
    /* marks on a field sit on its nodes, the edge ones included: not clipped */
    for (int k = 0; fz && k < p->n_series; k++)
        if (p->series[k].markers == 2)
            draw_series(cr, L, i, &p->series[k], k);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    box avoid[RR_PLOT_MAX_SPANS + 2];
    int n_avoid = 0;
    /* the contour's label on the line, on a white ground kept inside the plot area */
    if (fz && n_contour > 0 && fz->level_label[0]) {
        set_font(cr, ts->small, 1);
        set_role(cr, RR_TEXT_NOTE, i);
        cairo_font_extents_t fe;
        cairo_font_extents(cr, &fe);
        double tw = text_w(cr, fz->level_label), th = fe.ascent * 0.78;
        double tx = fmin(fmax(lab_x - tw / 2, x0 + 3), x0 + w - tw - 3);
        double ty = fmin(fmax(lab_y + th / 2, y0 + th + 3), y0 + h - 3);
        box bb = {tx - 2.5, ty - th - 2.5, tx + tw + 2.5, ty + 2.5};
        cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
        cairo_rectangle(cr, bb.x0, bb.y0, bb.x1 - bb.x0, bb.y1 - bb.y0);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text_at(cr, tx, ty, 0, 1, fz->level_label);
        avoid[n_avoid++] = bb;
        set_font(cr, ts->font, 0);
    }
    if (fz)
        draw_colorbar(cr, L, i, fz, ts);
    /* span notes on top of the data, on a white ground, word-wrapped to the room right of the
     * span's start (or the whole plot width when that is too narrow), lines stacked up from the
     * bottom of the plot area: never clipped */
    double ybot = y0 + h - 4; /* baseline of the next note's last line; notes stack upwards */
    set_font(cr, ts->small, 0);
    set_role(cr, RR_TEXT_SPAN, i);
    for (int k = 0; k < p->n_spans; k++) {
        double a = fmax(p->spans[k].x0, L->panel[i].xmin);
        if (!(fmin(p->spans[k].x1, L->panel[i].xmax) > a) || !p->spans[k].label[0])
            continue;
        double xa;
        map_pt(L, i, a, 0, &xa, &py);
        double room = x0 + w - xa - 6;
        double tx = xa + 3;
        if (room < fmin(0.45 * w, text_w(cr, p->spans[k].label))) {
            room = w - 8;
            tx = x0 + 4;
        }
        char lines[6][256];
        const double lh = ts->small_h;
        int nl = wrap_text(cr, p->spans[k].label, room, lines, 6);
        if ((nl * lh > 0.5 * h || nl > 3) && p->spans[k].short_label[0])
            nl = wrap_text(cr, p->spans[k].short_label, room, lines, 6);
        double lw = 0;
        for (int l = 0; l < nl; l++)
            lw = fmax(lw, text_w(cr, lines[l]));
        if (tx + lw > x0 + w - 3)
            tx = fmax(x0 + 3, x0 + w - 3 - lw);
        cairo_font_extents_t fe;
        cairo_font_extents(cr, &fe);
        const double cap = fe.ascent * 0.78;
        box bb = {tx - 2, ybot - cap - 2 - (nl - 1) * lh, tx + lw + 2, ybot + 3};
        cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
        cairo_rectangle(cr, bb.x0, bb.y0, bb.x1 - bb.x0, bb.y1 - bb.y0);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
        for (int l = 0; l < nl; l++)
            text_at(cr, tx, ybot - (nl - 1 - l) * lh, 0, 1, lines[l]);
        if (n_avoid < RR_PLOT_MAX_SPANS + 1)
            avoid[n_avoid++] = bb;
        ybot = bb.y0 - 3 - (fe.descent > 0 ? fe.descent : 0);
    }

    /* frame and ticks */
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, x0, y0, w, h);
    cairo_stroke(cr);
    set_font(cr, ts->font, 0);
    set_role(cr, RR_TEXT_TICK, i);
    char b[64];
    for (double v = L->panel[i].xtick0; v <= L->panel[i].xmax + 1e-9 * xs; v += xs) {
        map_pt(L, i, v, 0, &px, &py);
        cairo_move_to(cr, px, y0 + h);
        cairo_line_to(cr, px, y0 + h + TICK_PT);
        cairo_stroke(cr);
        fmt_tick(b, sizeof b, v, xs);
        text_at(cr, px, y0 + h + TICK_PT + 2, 0.5, 0, b);
    }
    for (double v = L->panel[i].ytick0; v <= L->panel[i].ymax + 1e-9 * ys; v += ys) {
        map_pt(L, i, 0, v, &px, &py);
        cairo_move_to(cr, x0, py);
        cairo_line_to(cr, x0 - TICK_PT, py);
        cairo_stroke(cr);
        fmt_tick(b, sizeof b, v, ys);
        text_at(cr, x0 - TICK_PT - 2, py, 1, 0.5, b);
    }
    /* axis labels and panel title */
    set_role(cr, RR_TEXT_XLABEL, i);
    if (p->xlabel[0])
        text_at_m(cr, x0 + w / 2, y0 + h + TICK_PT + 2 + ts->line_h, 0.5, 0, p->xlabel, 1);
    set_role(cr, RR_TEXT_YLABEL, i);
    if (p->ylabel[0]) {
        char lines[2][256];
        int nl = 1;
        snprintf(lines[0], sizeof lines[0], "%s", p->ylabel);
        if (L->panel[i].ylabel_lines > 1)
            nl = split2(cr, p->ylabel, lines) ? 2 : 1;
        cairo_save(cr);
        set_font(cr, L->panel[i].ylabel_pt > 0 ? L->panel[i].ylabel_pt : ts->font, 0);
        for (int l = 0; l < nl; l++) {
            cairo_save(cr);
            cairo_translate(cr, PAD_PT + l * ts->line_h, y0 + h / 2);
            cairo_rotate(cr, -RR_PI / 2);
            text_at_m(cr, 0, 0, 0.5, 0, lines[l], 1);
            cairo_restore(cr);
        }
        cairo_restore(cr);
        set_font(cr, ts->font, 0);
    }
    if (p->title[0]) {
        set_role(cr, RR_TEXT_PANEL_TITLE, i);
        double lift = 0;
        if (L->panel[i].legend_above && has_legend(f, p)) {
            set_font(cr, ts->small, 0);
            lift = legend_rows(cr, ts, p, w, NULL) * ts->small_h + 4;
        }
        set_font(cr, ts->font, 1);
        text_at(cr, x0, y0 - 3 - lift, 0, 1, p->title);
        set_font(cr, ts->font, 0);
    }
    if (p->note[0]) {
        set_role(cr, RR_TEXT_NOTE, i);
        set_font(cr, ts->small, 0);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text_at(cr, x0 + 4, y0 + 4, 0, 0, p->note);
        cairo_text_extents_t e;
        cairo_text_extents(cr, p->note, &e);
        if (n_avoid < RR_PLOT_MAX_SPANS + 2)
            avoid[n_avoid++] = (box){x0 + 2, y0 + 2, x0 + 6 + e.x_advance, y0 + 6 + ts->small_h};
    }

    /* legend: an opaque box with a line sample (the series' dash, colour and marker) per entry */
    set_font(cr, ts->small, 0);
    set_role(cr, RR_TEXT_LEGEND, i);
    double bw, bh;
    int nl = legend_size(cr, ts, p, &bw, &bh);
    if (has_legend(f, p) && nl > 0) {
        const double sample = LEGEND_SAMPLE, rowh = ts->small_h;
        double bx = 0, by = 0, xoff[2 * RR_PLOT_MAX_SERIES];
        int above = L->panel[i].legend_above;
        if (above) {
            /* rows above the plot area, left-aligned with it */
            int rows = legend_rows(cr, ts, p, w, xoff);
            bx = x0 - 4;
            by = y0 - rows * rowh - 4;
        } else {
            legend_place(f, L, i, p, bw, bh, avoid, n_avoid, &bx, &by);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_rectangle(cr, bx, by, bw, bh);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
            cairo_set_line_width(cr, 0.5);
            cairo_stroke(cr);
        }
        int row = 0;
        for (int k = 0; k < p->n_series; k++) {
            const rr_plot_series *s = &p->series[k];
            if (!s->label[0])
                continue;
            double lx = bx + (above ? xoff[2 * k + 1] : 0);
            double ly = by + 2.5 + ((above ? xoff[2 * k] : row) + 0.5) * rowh;
            const double *c = palette[series_color(s, k)];
            double lw = s->width_pt > 0 ? s->width_pt : DEFAULT_LINE_PT;
            cairo_set_source_rgb(cr, c[0], c[1], c[2]);
            cairo_set_line_width(cr, lw);
            set_dash(cr, series_dash(s, k), lw);
            if (s->markers != 2) {
                cairo_move_to(cr, lx + 4, ly);
                cairo_line_to(cr, lx + 4 + sample, ly);
                cairo_stroke(cr);
            }
            cairo_set_dash(cr, NULL, 0, 0);
            if (s->markers) {
                cairo_set_line_width(cr, s->markers == 2 ? lw : 0.9);
                marker(cr, series_shape(s, k), lx + 4 + sample / 2, ly,
                       s->markers == 2 ? 3.2 : 2.6);
                cairo_stroke(cr);
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            text_at(cr, lx + 4 + sample + 6, ly, 0, 0.5, s->label);
            row++;
        }
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    }
}

static void draw_figure(cairo_t *cr, const rr_plot_figure *f, const rr_plot_layout *L) {
    text_sizes ts;
    sizes_of(f, &ts);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
    if (f->title[0]) {
        set_role(cr, RR_TEXT_TITLE, -1);
        set_font(cr, ts.title, 1);
        cairo_set_source_rgb(cr, 0, 0, 0);
        char lines[4][256];
        int nl = wrap_text(cr, f->title, L->width_pt - 4 * PAD_PT, lines, 4);
        for (int k = 0; k < nl; k++)
            text_at(cr, L->width_pt / 2, 2 * PAD_PT + k * ts.title_h, 0.5, 0, lines[k]);
    }
    for (int i = 0; i < f->n_panels; i++)
        draw_panel(cr, f, L, i, &ts);
    if (f->caption[0]) {
        char lines[MAX_CAPTION_LINES][256];
        set_role(cr, RR_TEXT_CAPTION, -1);
        set_font(cr, ts.small, 0);
        int nl = wrap_text(cr, f->caption, L->width_pt - 2 * PAD_PT - 6, lines, MAX_CAPTION_LINES);
        cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
        double y = L->height_pt - nl * ts.small_h - 2;
        for (int k = 0; k < nl; k++)
            text_at(cr, PAD_PT + 3, y + k * ts.small_h, 0, 0, lines[k]);
    }
}

/* ---------------------------------------------------------------- output */
static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len) {
    return fwrite(data, 1, len, (FILE *)closure) == len ? CAIRO_STATUS_SUCCESS
                                                        : CAIRO_STATUS_WRITE_ERROR;
}

typedef struct membuf {
    char *p;
    size_t n, cap;
    int failed;
} membuf;

static cairo_status_t write_mem(void *closure, const unsigned char *data, unsigned int len) {
    membuf *m = closure;
    if (m->n + len + 1 > m->cap) {
        size_t cap = m->cap ? m->cap : 1 << 16;
        while (cap < m->n + len + 1)
            cap *= 2;
        char *np = realloc(m->p, cap);
        if (!np) {
            m->failed = 1;
            return CAIRO_STATUS_NO_MEMORY;
        }
        m->p = np;
        m->cap = cap;
    }
    memcpy(m->p + m->n, data, len);
    m->n += len;
    m->p[m->n] = '\0';
    return CAIRO_STATUS_SUCCESS;
}

typedef struct write_job {
    const rr_plot_figure *f;
    const rr_plot_layout *L;
    rr_plot_format fmt;
} write_job;

static int raster_size(const rr_plot_figure *f, const rr_plot_layout *L, int *w, int *h) {
    *w = (int)floor(L->width_pt / 72.0 * f->dpi + 0.5);
    *h = (int)floor(L->height_pt / 72.0 * f->dpi + 0.5);
    return (*w > 0 && *h > 0 && (double)*w * *h < 4e8) ? RR_OK : RR_EINVAL;
}

/* the pixel budget of a PNG figure, before its surface is made */
static int raster_budget(const rr_plot_figure *f, const rr_plot_layout *L, const char *path,
                         rr_diag *d) {
    long long w = (long long)floor(L->width_pt / 72.0 * f->dpi + 0.5);
    long long h = (long long)floor(L->height_pt / 72.0 * f->dpi + 0.5);
    rr_budget b;
    rr_budget_default(&b);
    if (f->max_pixels > 0)
        b.max_pixels = f->max_pixels;
    int rc = rr_budget_check_pixels(&b, w, h, d);
    if (rc != RR_OK && d && path)
        snprintf(d->file, sizeof d->file, "%s", path);
    return rc;
}

static cairo_surface_t *make_raster(const rr_plot_figure *f, const rr_plot_layout *L) {
    int w, h;
    if (raster_size(f, L, &w, &h) != RR_OK)
        return NULL;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return NULL;
    }
    cairo_t *cr = cairo_create(s);
    draw_state st = {0};
    st.glyphs = 1;
    attach_state(cr, &st, f);
    cairo_scale(cr, f->dpi / 72.0, f->dpi / 72.0);
    draw_figure(cr, f, L);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    return s;
}

static void xml_escaped(FILE *fp, const char *s) {
    for (; *s; s++) {
        switch (*s) {
        case '<':
            fputs("&lt;", fp);
            break;
        case '>':
            fputs("&gt;", fp);
            break;
        case '&':
            fputs("&amp;", fp);
            break;
        case '"':
            fputs("&quot;", fp);
            break;
        default:
            fputc(*s, fp);
        }
    }
}

/* SVG with editable text: cairo draws everything but the glyphs; the texts follow as <text>
 * elements (same font, size, colour, position and rotation) before the closing </svg>. */
static int write_svg_text(FILE *fp, const write_job *j) {
    membuf mb = {0};
    enum { MAX_PIECES = 4096 };
    text_piece *pieces = calloc(MAX_PIECES, sizeof *pieces);
    if (!pieces)
        return RR_ENOMEM;
    cairo_surface_t *s =
        cairo_svg_surface_create_for_stream(write_mem, &mb, j->L->width_pt, j->L->height_pt);
    cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    cairo_t *cr = cairo_create(s);
    draw_state st = {0};
    st.pieces = pieces;
    st.max_pieces = MAX_PIECES;
    attach_state(cr, &st, j->f);
    draw_figure(cr, j->f, j->L);
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    cairo_status_t cst = cairo_surface_status(s);
    cairo_surface_destroy(s);
    int rc = RR_OK;
    char *end = mb.p ? strstr(mb.p, "</svg>") : NULL;
    if (mb.failed || st.overflow)
        rc = RR_ENOMEM;
    else if (cst != CAIRO_STATUS_SUCCESS || !end)
        rc = RR_EIO;
    if (rc == RR_OK) {
        fwrite(mb.p, 1, (size_t)(end - mb.p), fp);
        const char *fam = j->f->font_family[0] ? j->f->font_family : FONT_FACE;
        fputs("<g id=\"text\">\n", fp);
        for (int k = 0; k < st.n_pieces; k++) {
            const text_piece *tp = &pieces[k];
            fprintf(fp,
                    "<text transform=\"matrix(%.6g %.6g %.6g %.6g %.6g %.6g)\" x=\"%.4f\" "
                    "y=\"%.4f\" font-family=\"",
                    tp->m.xx, tp->m.yx, tp->m.xy, tp->m.yy, tp->m.x0, tp->m.y0, tp->x, tp->y);
            xml_escaped(fp, fam);
            fprintf(fp, "\" font-size=\"%.4g\"%s fill=\"rgb(%d,%d,%d)\" xml:space=\"preserve\">",
                    tp->size, tp->bold ? " font-weight=\"bold\"" : "",
                    (int)floor(255 * tp->rgb[0] + 0.5), (int)floor(255 * tp->rgb[1] + 0.5),
                    (int)floor(255 * tp->rgb[2] + 0.5));
            xml_escaped(fp, tp->text);
            fputs("</text>\n", fp);
        }
        fputs("</g>\n", fp);
        fputs(end, fp);
        if (ferror(fp))
            rc = RR_EIO;
    }
    free(mb.p);
    free(pieces);
    return rc;
}

static int write_cb(FILE *fp, void *user) {
    const write_job *j = user;
    cairo_surface_t *s = NULL;
    cairo_status_t st;
    if (j->fmt == RR_PLOT_PNG) {
        s = make_raster(j->f, j->L);
        if (!s)
            return RR_ENOMEM;
        st = cairo_surface_write_to_png_stream(s, write_stream, fp);
        cairo_surface_destroy(s);
        return st == CAIRO_STATUS_SUCCESS ? RR_OK : RR_EIO;
    }
    if (j->fmt == RR_PLOT_SVG && j->f->svg_text)
        return write_svg_text(fp, j);
    if (j->fmt == RR_PLOT_SVG) {
        s = cairo_svg_surface_create_for_stream(write_stream, fp, j->L->width_pt, j->L->height_pt);
        cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    } else {
        s = cairo_pdf_surface_create_for_stream(write_stream, fp, j->L->width_pt, j->L->height_pt);
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "rollreplay");
        /* an empty date leaves CreationDate out: the same figure gives the same bytes */
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "");
        if (j->f->title[0])
            cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, j->f->title);
    }
    cairo_t *cr = cairo_create(s);
    draw_state dst = {0};
    dst.glyphs = 1;
    attach_state(cr, &dst, j->f);
    draw_figure(cr, j->f, j->L);
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    return st == CAIRO_STATUS_SUCCESS ? RR_OK : RR_EIO;
}

int rr_plot_texts(const rr_plot_figure *f, rr_plot_text *out, int max, int *n, rr_diag *d) {
    rr_plot_layout L;
    *n = 0;
    int rc = rr_plot_layout_compute(f, &L, d);
    if (rc != RR_OK)
        return rc;
    cairo_rectangle_t ext = {0, 0, L.width_pt, L.height_pt};
    cairo_surface_t *s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &ext);
    cairo_t *cr = cairo_create(s);
    draw_state st = {0};
    st.glyphs = 1;
    st.boxes = out;
    st.max_boxes = max;
    attach_state(cr, &st, f);
    draw_figure(cr, f, &L);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    *n = st.n_boxes;
    return RR_OK;
}

int rr_plot_write(const rr_plot_figure *f, rr_plot_format fmt, const char *path, rr_diag *d) {
    rr_plot_layout L;
    int rc = rr_plot_layout_compute(f, &L, d);
    if (rc != RR_OK) {
        if (d && !d->file[0])
            snprintf(d->file, sizeof d->file, "%s", path);
        return rc;
    }
    if (fmt < RR_PLOT_PNG || fmt > RR_PLOT_PDF) {
        rr_diag_set(d, path, 0, "format", "png, svg or pdf", NULL, NULL);
        return RR_EINVAL;
    }
    if (fmt == RR_PLOT_PNG && (rc = raster_budget(f, &L, path, d)) != RR_OK)
        return rc;
    write_job j = {f, &L, fmt};
    return rr_write_atomic(path, write_cb, &j, d);
}

int rr_plot_render_image(const rr_plot_figure *f, rr_image *img, rr_diag *d) {
    rr_plot_layout L;
    int rc = rr_plot_layout_compute(f, &L, d);
    if (rc != RR_OK)
        return rc;
    if ((rc = raster_budget(f, &L, NULL, d)) != RR_OK)
        return rc;
    cairo_surface_t *s = make_raster(f, &L);
    if (!s)
        return RR_ENOMEM;
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    rc = rr_image_init(img, w, h);
    if (rc == RR_OK) {
        const unsigned char *src = cairo_image_surface_get_data(s);
        int ss = cairo_image_surface_get_stride(s);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                /* cairo ARGB32 is premultiplied native-endian; the background is opaque */
                uint32_t v;
                memcpy(&v, src + (size_t)y * (size_t)ss + 4 * (size_t)x, 4);
                uint8_t *o = img->rgba + (size_t)y * (size_t)img->stride + 4 * (size_t)x;
                o[0] = (uint8_t)(v >> 16);
                o[1] = (uint8_t)(v >> 8);
                o[2] = (uint8_t)v;
                o[3] = (uint8_t)(v >> 24);
            }
    }
    cairo_surface_destroy(s);
    return rc;
}

void rr_plot_release_fonts(void) {
    cairo_debug_reset_static_data();
    FcFini();
}
