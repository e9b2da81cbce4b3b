/* hud_internal.h - what the overlay's files share: the style table (every colour and layout
 * constant), the layout of one frame, the handle, and the drawing entry points.
 *
 * Lengths in the style table are in 720p pixels; the layout multiplies them by s = h / 720
 * (never below HUD_MIN_SCALE, so that text stays legible on thumbnails, unless the widgets
 * would then overlap). */
#ifndef RR_HUD_INTERNAL_H
#define RR_HUD_INTERNAL_H

#include <stdint.h>

#include <cairo.h>

#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_rules.h"

#define HUD_TILE 32          /* compositing granularity, pixels */
#define HUD_MIN_SCALE 0.45   /* smallest layout scale of the full layout */
#define HUD_REF_HEIGHT 720.0 /* frame height the full style's lengths are given for */
/* the compact layout (frames narrower than RR_HUD_COMPACT_WIDTH): lengths given for 360 px high
 * frames, scale h / 360 but never below HUD_COMPACT_MIN_SCALE, so that its smallest text (10 px
 * at 360 px) stays at least 8 px high on 320x180 thumbnails and grid tiles */
#define HUD_COMPACT_REF_HEIGHT 360.0
#define HUD_COMPACT_MIN_SCALE 0.8

typedef struct hud_rgba {
    double r, g, b, a;
} hud_rgba;

typedef struct hud_box {
    double x, y, w, h;
} hud_box;

/* font faces resolved through fontconfig */
enum { HUD_FACE_SANS, HUD_FACE_SANS_BOLD, HUD_FACE_MONO, HUD_FACE_MONO_BOLD, HUD_FACE_COUNT };

/* text styles: one scaled font each, created once per handle */
enum hud_text {
    TXT_TITLE,       /* scene name */
    TXT_SUBTITLE,    /* model name */
    TXT_LABEL,       /* row labels */
    TXT_VALUE,       /* row values (mono) */
    TXT_UNIT,        /* units beside values */
    TXT_NOTE,        /* small notes */
    TXT_TICK,        /* axis and dial tick labels */
    TXT_HEAD,        /* widget headings ("RCF", "roll") */
    TXT_GAUGE_VALUE, /* the big RCF number (mono bold) */
    TXT_STATE,       /* zone plate word */
    TXT_ROLLOVER,    /* the "ROLLED OVER" plate */
    TXT_BANNER,      /* banners */
    TXT_LIFT,        /* wheel-lift labels */
    TXT_CHART_VALUE, /* current values in the chart gutter (mono) */
    TXT_COUNT
};

typedef struct hud_text_style {
    int face;
    double size; /* 720p pixels */
} hud_text_style;

/* Every colour and layout constant of the overlay. */
typedef struct hud_style {
    hud_rgba panel_bg, panel_edge, text, text_dim, text_dark, separator;
    hud_rgba safe, marginal, danger, unknown;
    hud_rgba dial_track, tick, needle, needle_edge, min_mark;
    hud_rgba plot_bg, grid, zero_line, band_danger, band_marginal;
    hud_rgba rcf_curve, phi_curve, cursor, future_veil, spin_shade, tip_shade;
    hud_rgba lift, lift_text, banner_lift, banner_spin, banner_text, inset_edge, inset_shadow;
    hud_text_style text_style[TXT_COUNT];
    double margin, radius, pad;
    /* values panel (ghost_col: the ghost's value column, added with a ghost) */
    double panel_w, title_h, subtitle_h, sep_h, row_h, note_h, value_col, unit_gap, ghost_col;
    /* gauge */
    double gauge_w, gauge_head_h, dial_r, dial_band, dial_sweep_deg, needle_w, zone_h, line_h,
        rollover_h;
    /* strip chart */
    double chart_h, gutter_w, plot_gap, axis_h, curve_w, cursor_w;
    /* wheel lift, banners, inset */
    double lift_ring_r, lift_ring_w, lift_dx, lift_dy, banner_h, banner_gap, inset_border;
} hud_style;

extern const hud_style hud_style_default;
extern const hud_style hud_style_compact;

/* One frame's layout, pixels. Also the ranges the static layer was drawn with. */
typedef struct hud_layout {
    double s;
    int compact; /* the compact layout: fewer rows, a bar instead of the dial, no inset */
    int n_rows;  /* value rows in the panel */
    int axis;    /* time-axis labels under the chart */
    hud_box panel, gauge, zone, rollover_row, chart, plot_rcf, plot_phi;
    hud_box bar; /* compact: the RCF bar (zones, needle) */
    double gauge_cx, gauge_cy, gauge_r;
    int n_notes;
} hud_layout;

/* the texts drawn while a recorder is attached (rr_hud_texts) */
typedef struct hud_rec {
    rr_hud_text *out;
    int n, max;
} hud_rec;

/* Ranges derived from the run (rcf_static, history): fixed while the static layer is valid. */
typedef struct hud_ranges {
    double rcf_lo, rcf_hi; /* gauge and RCF plot span, m^2/s^2 */
    double t0, t1;         /* chart time span, s */
    double phi_lim;        /* roll plot spans [-phi_lim, phi_lim], display units */
    double phi_unit;       /* display units per radian */
} hud_ranges;

struct rr_hud {
    int w, h;
    double s;
    const hud_style *st;
    cairo_surface_t *surf; /* the overlay, ARGB32 premultiplied */
    cairo_t *cr;
    cairo_surface_t *stat; /* static layer: gauge face, chart axes and curves */
    cairo_font_options_t *font_opts;
    cairo_font_face_t *face[HUD_FACE_COUNT];
    cairo_scaled_font_t *font[TXT_COUNT];
    uint8_t *tiles; /* per tile: 1 when some widget box touches it this frame */
    int tiles_x, tiles_y;
    uint64_t static_key;
    int static_valid;
    int compact;     /* w < RR_HUD_COMPACT_WIDTH */
    hud_rgba run[2]; /* the main run's and the ghost's colours (rr_run_rgb) */
    hud_ranges rg;
    hud_rec *rec; /* nullable: texts are recorded */
};

/* hud_fonts.c */
int hud_fonts_create(rr_hud *hud, rr_diag *d);
void hud_fonts_destroy(rr_hud *hud);
/* Draws str with text style ts, its baseline at y; align -1 left of x, 0 centred, +1 right. */
void hud_text(cairo_t *cr, const rr_hud *hud, int ts, double x, double y, int align, hud_rgba c,
              const char *str);
/* Advance width of str in style ts, pixels. */
double hud_text_width(cairo_t *cr, const rr_hud *hud, int ts, const char *str);
/* Copies str into buf, cut with an ellipsis so that it fits max_w pixels in style ts. */
void hud_text_fit(cairo_t *cr, const rr_hud *hud, int ts, const char *str, double max_w, char *buf,
                  size_t n);

/* hud_layout.c */
void hud_layout_compute(const rr_hud *hud, const rr_hud_input *in, hud_layout *L);
void hud_ranges_compute(const rr_hud_input *in, hud_ranges *rg);
uint64_t hud_static_key(const rr_hud_input *in);
/* A "nice" tick step (1, 2 or 5 times a power of ten) giving about n ticks over span. */
double hud_nice_step(double span, double n);

/* hud_draw.c */
void hud_draw_static(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in);
void hud_draw_panel(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in);
void hud_draw_gauge(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in);
void hud_draw_chart(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in);
/* Wheel-lift label of wheel i: fills box (pixels: plate, leader and ring) and, nullable, plate
 * (the plate alone) and, when cr is not NULL, draws it. Returns 0 when wheel i shows no label. */
int hud_lift_label(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in,
                   int i, hud_box *box, hud_box *plate);
/* Banner k (0 two-wheel lift, 1 spin-out, 2 roll-plane continuation, 3 the ghost's spin-out):
 * as hud_lift_label. */
#define HUD_N_BANNERS 4
int hud_banner(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in, int k,
               hud_box *box);
/* Inset frame: as hud_lift_label. */
int hud_inset(cairo_t *cr, const rr_hud *hud, const hud_layout *L, const rr_hud_input *in,
              hud_box *box);
void hud_set_rgba(cairo_t *cr, hud_rgba c);
void hud_round_rect(cairo_t *cr, hud_box b, double r);

/* hud_blend.c */
void hud_tiles_clear(rr_hud *hud);
void hud_tiles_mark(rr_hud *hud, hud_box b);
/* Copies the static layer into the overlay over every marked tile. */
void hud_tiles_restore(rr_hud *hud);
/* Blends the overlay (premultiplied) over frame on every marked tile. */
void hud_tiles_composite(const rr_hud *hud, rr_image *frame);

#endif
