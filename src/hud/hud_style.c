/* hud_style.c - the one table of colours, text sizes and layout lengths (720p pixels). */
#include "hud_internal.h"

/* the colours, one table for both layouts (they differ only in lengths and type sizes) */
#define HUD_STYLE_COLOURS                                                                          \
    /* panels and text */                                                                          \
    .panel_bg = {0.055, 0.065, 0.085, 0.78}, .panel_edge = {1.0, 1.0, 1.0, 0.16},                  \
    .text = {0.94, 0.95, 0.97, 1.0}, .text_dim = {0.63, 0.67, 0.73, 1.0},                          \
    .text_dark = {0.06, 0.07, 0.08, 1.0}, .separator = {1.0, 1.0, 1.0, 0.12}, /* RCF zones */      \
        .safe = {0.16, 0.74, 0.36, 1.0}, .marginal = {0.98, 0.68, 0.12, 1.0},                      \
    .danger = {0.90, 0.16, 0.14, 1.0}, .unknown = {0.50, 0.52, 0.56, 1.0}, /* dial */              \
        .dial_track = {0.0, 0.0, 0.0, 0.45}, .tick = {0.85, 0.87, 0.90, 0.85},                     \
    .needle = {0.97, 0.97, 0.98, 1.0}, .needle_edge = {0.0, 0.0, 0.0, 0.7},                        \
    .min_mark = {0.97, 0.97, 0.98, 1.0}, /* strip chart */                                         \
        .plot_bg = {0.0, 0.0, 0.0, 0.28}, .grid = {1.0, 1.0, 1.0, 0.10},                           \
    .zero_line = {1.0, 1.0, 1.0, 0.45}, .band_danger = {0.90, 0.16, 0.14, 0.22},                   \
    .band_marginal = {0.98, 0.68, 0.12, 0.14}, .rcf_curve = {0.96, 0.96, 0.97, 1.0},               \
    .phi_curve = {0.38, 0.72, 1.00, 1.0},                                                          \
    .cursor = {0.94, 0.95, 0.97, 0.95}, /* white: yellow is the ghost's */                         \
        .future_veil = {0.055, 0.065, 0.085, 0.55}, .spin_shade = {0.80, 0.30, 0.90, 0.20},        \
    .tip_shade = {0.55, 0.60, 0.70, 0.22}, /* wheel lift, banners, inset */                        \
        .lift = {1.00, 0.70, 0.08, 1.0}, .lift_text = {0.06, 0.05, 0.02, 1.0},                     \
    .banner_lift = {1.00, 0.70, 0.08, 0.94}, .banner_spin = {0.62, 0.22, 0.74, 0.94},              \
    .banner_text = {0.06, 0.05, 0.02, 1.0}, .inset_edge = {0.94, 0.95, 0.97, 0.95},                \
    .inset_shadow = {0.0, 0.0, 0.0, 0.55},

const hud_style hud_style_default = {
    HUD_STYLE_COLOURS.text_style =
        {
            [TXT_TITLE] = {HUD_FACE_SANS_BOLD, 17.0},
            [TXT_SUBTITLE] = {HUD_FACE_SANS, 12.5},
            [TXT_LABEL] = {HUD_FACE_SANS, 14.0},
            [TXT_VALUE] = {HUD_FACE_MONO_BOLD, 15.0},
            [TXT_UNIT] = {HUD_FACE_SANS, 12.5},
            [TXT_NOTE] = {HUD_FACE_SANS, 12.0},
            [TXT_TICK] = {HUD_FACE_SANS, 11.0},
            [TXT_HEAD] = {HUD_FACE_SANS_BOLD, 14.0},
            [TXT_GAUGE_VALUE] = {HUD_FACE_MONO_BOLD, 27.0},
            [TXT_STATE] = {HUD_FACE_SANS_BOLD, 13.0},
            [TXT_ROLLOVER] = {HUD_FACE_SANS_BOLD, 20.0},
            [TXT_BANNER] = {HUD_FACE_SANS_BOLD, 19.0},
            [TXT_LIFT] = {HUD_FACE_SANS_BOLD, 13.0},
            [TXT_CHART_VALUE] = {HUD_FACE_MONO_BOLD, 13.0},
        },
    .margin = 16.0,
    .radius = 9.0,
    .pad = 14.0,
    .panel_w = 290.0,
    .title_h = 24.0,
    .subtitle_h = 18.0,
    .sep_h = 8.0,
    .row_h = 24.0,
    .note_h = 17.0,
    .value_col = 56.0, /* from the panel's right edge to the values' right edge */
    .unit_gap = 6.0,
    .ghost_col = 104.0,
    .gauge_w = 250.0,
    .gauge_head_h = 28.0,
    .dial_r = 78.0,
    .dial_band = 12.0,
    .dial_sweep_deg = 240.0,
    .needle_w = 5.0,
    .zone_h = 26.0,
    .line_h = 20.0,
    .rollover_h = 34.0,
    .chart_h = 140.0,
    .gutter_w = 118.0,
    .plot_gap = 8.0,
    .axis_h = 18.0,
    .curve_w = 1.7,
    .cursor_w = 2.0,
    .lift_ring_r = 20.0,
    .lift_ring_w = 2.5,
    .lift_dx = 26.0,
    .lift_dy = 44.0,
    .banner_h = 38.0,
    .banner_gap = 8.0,
    .inset_border = 2.0,
};

/* the compact layout (frames narrower than RR_HUD_COMPACT_WIDTH): lengths in 360p pixels,
 * the type larger for the frame than the full layout's (its ticks 10 px at 360p, 5.5 before) */
const hud_style hud_style_compact = {
    HUD_STYLE_COLOURS.text_style =
        {
            [TXT_TITLE] = {HUD_FACE_SANS_BOLD, 12.5},
            [TXT_SUBTITLE] = {HUD_FACE_SANS, 10.0},
            [TXT_LABEL] = {HUD_FACE_SANS, 11.5},
            [TXT_VALUE] = {HUD_FACE_MONO_BOLD, 12.0},
            [TXT_UNIT] = {HUD_FACE_SANS, 10.0},
            [TXT_NOTE] = {HUD_FACE_SANS, 10.0},
            [TXT_TICK] = {HUD_FACE_SANS, 10.0},
            [TXT_HEAD] = {HUD_FACE_SANS_BOLD, 11.5},
            [TXT_GAUGE_VALUE] = {HUD_FACE_MONO_BOLD, 17.0},
            [TXT_STATE] = {HUD_FACE_SANS_BOLD, 10.5},
            [TXT_ROLLOVER] = {HUD_FACE_SANS_BOLD, 11.0},
            [TXT_BANNER] = {HUD_FACE_SANS_BOLD, 12.0},
            [TXT_LIFT] = {HUD_FACE_SANS_BOLD, 10.5},
            [TXT_CHART_VALUE] = {HUD_FACE_MONO_BOLD, 10.5},
        },
    .margin = 6.0,
    .radius = 5.0,
    .pad = 6.0,
    .panel_w = 150.0,
    .title_h = 16.0,
    .subtitle_h = 0.0,
    .sep_h = 3.0,
    .row_h = 14.0,
    .note_h = 13.0,
    .value_col = 30.0,
    .unit_gap = 3.0,
    .ghost_col = 62.0,
    .gauge_w = 124.0,
    .gauge_head_h = 18.0,
    .dial_r = 0.0,
    .dial_band = 6.0, /* the bar's height */
    .dial_sweep_deg = 240.0,
    .needle_w = 3.0,
    .zone_h = 15.0,
    .line_h = 13.0,
    .rollover_h = 14.0,
    .chart_h = 0.0, /* from the frame's height: rows of 0.075 h, at least a text line */
    .gutter_w = 80.0,
    .plot_gap = 3.0,
    .axis_h = 12.0,
    .curve_w = 1.4,
    .cursor_w = 1.5,
    .lift_ring_r = 10.0,
    .lift_ring_w = 2.0,
    .lift_dx = 12.0,
    .lift_dy = 20.0,
    .banner_h = 18.0,
    .banner_gap = 3.0,
    .inset_border = 1.0,
};
