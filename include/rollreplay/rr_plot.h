/* rr_plot.h - report figures from trajectories: one cairo drawing code, PNG, SVG and PDF out.
 *
 * Two layers:
 *   1. Drawing (plot_draw.c): an rr_plot_figure is one or more panels stacked vertically, each
 *      with its own axes, series (line style AND colour distinct per series, optional markers),
 *      shaded x-spans (e.g. "after spin-out, not physical") and a legend. rr_plot_write() draws it
 *      with cairo into PNG (raster at dpi), SVG or PDF (vector, 72 pt per inch), atomically.
 *      rr_plot_layout() gives the plot-area rectangles and final axis limits, so data-to-pixel
 *      mapping (rr_plot_map) is the same numbers the drawing uses.
 *   2. Figure sets (plot_spec.c, plot_runs.c, plot_report.c): a YAML file (libfyaml) names runs
 *      (run directories with trajectory.csv + summary.json), figures (channels, per-cycle
 *      statistics, layout) and the paper's claims; rr_plot_set_make() draws every figure and
 *      writes REPORT.md.
 *
 * Conventions (rr_common.h): data in SI; angles are shown in degrees or radians as the spec, the
 * scene (trajectory metadata "angles_deg") or the caller asks. Coordinates returned by
 * rr_plot_map are in output units with the origin top-left: pixels for PNG (points * dpi / 72),
 * points for SVG and PDF.
 *
 * "Maximum error" (the paper's figures 6-17; SPEC section 3) between run a (9-DOF) and run b
 * (3-DOF) for one channel x, over t <= t_cmp (the earlier spin-out time of the two, else the end):
 *     peak error      e_peak = (max|x_a| - max|x_b|) / max|x_b|
 *     pointwise error e_pt   = max_t |x_a(t) - x_b(t)| / max|x_b|     (x_b sampled at a's times)
 * rr_plot_max_error() computes both; figure captions quote the same definition
 * (RR_PLOT_MAX_ERROR_DEF).
 */
#ifndef RR_PLOT_H
#define RR_PLOT_H

#include "rr_common.h"
#include "rr_io.h"
#include "rr_rules.h"
#include "rr_traj.h"

#ifdef __cplusplus
extern "C" {
#endif

#define RR_PLOT_MAX_SERIES 8
#define RR_PLOT_MAX_PANELS 4
#define RR_PLOT_MAX_SPANS 4

#define RR_PLOT_MAX_ERROR_DEF                                                                      \
    "maximum error = (max|a| - max|b|)/max|b|, the relative difference of the peak magnitudes "    \
    "of the two runs over the compared time; pointwise = max|a(t) - b(t)|/max|b|"

typedef enum rr_plot_format { RR_PLOT_PNG = 0, RR_PLOT_SVG = 1, RR_PLOT_PDF = 2 } rr_plot_format;

/* Where a panel's legend goes. BEST: of nine places inside the plot area (corners, edge middles,
 * centre), the one over the fewest data points and notes; OUTSIDE: right of the plot area (the
 * right margin widens to hold it); the four corners; NONE: no legend. The box is opaque. */
typedef enum rr_plot_legend_pos {
    RR_LEGEND_BEST = 0,
    RR_LEGEND_OUTSIDE,
    RR_LEGEND_NE,
    RR_LEGEND_NW,
    RR_LEGEND_SE,
    RR_LEGEND_SW,
    RR_LEGEND_NONE,
    RR_LEGEND_N_POS
} rr_plot_legend_pos;
/* "best", "outside", "ne" (or "upper right"), "nw", "se", "sw", "none"; parse returns -1 for
 * anything else */
const char *rr_plot_legend_name(int pos);
int rr_plot_legend_parse(const char *s);

/* Line styles, in the order series get them: distinct without colour. */
typedef enum rr_plot_dash {
    RR_DASH_SOLID = 0,
    RR_DASH_DASHED,
    RR_DASH_DOTTED,
    RR_DASH_DASHDOT,
    RR_DASH_LONG,
    RR_DASH_N
} rr_plot_dash;

/* One line. The arrays are borrowed (the caller keeps them alive until rr_plot_write returns);
 * a NAN in x or y breaks the line. */
typedef struct rr_plot_series {
    const double *x, *y;
    int n;
    char label[128];  /* legend text, "" = not in the legend */
    int dash;         /* rr_plot_dash, -1 = by series index */
    int color;        /* palette index 0..7, -1 = by series index */
    int markers;      /* 1: also draw a marker at every point (shape by series index); 2: the
                       * markers only, no line (scattered points) */
    int marker_shape; /* 0 = by series index, else 1 + shape (0 circle, 1 square, 2 triangle,
                       * 3 diamond, 4 cross) */
    double width_pt;  /* line width, 0 = default (1.4 pt) */
} rr_plot_series;

/* A shaded x-range with a note, e.g. the region after spin-out. */
typedef struct rr_plot_span {
    double x0, x1; /* data units; clipped to the axes */
    char label[256];
    char short_label[96]; /* drawn instead when label would take over half the panel's height */
} rr_plot_span;

/* A scalar field on a rectangular grid drawn under the series: a filled map (the value at every
 * pixel interpolated bilinearly between the grid nodes, coloured in bands at the colour bar's
 * ticks and halfway between them), an optional contour line at one level with its label on the line
 * (marching squares with the same linear interpolation along the cell edges), and a colour bar
 * right of the panel. The arrays are borrowed like a series'. */
typedef struct rr_plot_field {
    const double *x, *y; /* nx and ny node coordinates, strictly increasing */
    const double *z;     /* nx * ny values, z[j * nx + i] at (x[i], y[j]); NAN = no value: the
                          * cells around it fall back to each pixel's nearest node, and the
                          * quarter cells nearest to it stay blank */
    int nx, ny;
    double zmin, zmax;    /* colour scale, NAN = the data's range (widened to nice ticks) */
    int diverging;        /* 1: blue above the contour level, red below it (e.g. RCF at 0) */
    double level;         /* the contour drawn as a line, NAN = none */
    char level_label[64]; /* its label on the line ("RCF = 0"), "" = none */
    char zlabel[128];     /* colour bar label (units as in axis labels) */
} rr_plot_field;

typedef struct rr_plot_panel {
    char title[128]; /* "" = none */
    /* axis labels: "_x" or "_{xy}" is drawn as a subscript (a_y, z_{u1}); legend labels, titles
     * and notes are drawn as written */
    char xlabel[192], ylabel[128];
    double xmin, xmax, ymin, ymax; /* NAN = automatic (data range widened to nice ticks) */
    int grid;                      /* 1: light grid at the major ticks */
    int integer_x;                 /* 1: x ticks on whole numbers only (cycle panels) */
    double weight;                 /* relative height among the panels (0 = 1) */
    int legend;                    /* 1: draw a legend (default), 0: none */
    int n_series;
    rr_plot_series series[RR_PLOT_MAX_SERIES];
    int n_spans;
    rr_plot_span spans[RR_PLOT_MAX_SPANS]; /* notes word-wrap inside the plot area */
    char note[256];             /* small text in the top-left corner of the plot area, "" = none */
    const rr_plot_field *field; /* nullable: a filled map under the series (borrowed) */
} rr_plot_panel;

typedef struct rr_plot_figure {
    char title[256];            /* above the panels, "" = none */
    char caption[1536];         /* word-wrapped below the panels, "" = none */
    double width_in, height_in; /* figure size, inches */
    double dpi;                 /* raster resolution (PNG); vector output is resolution-free */
    long long max_pixels;       /* PNG: width x height at dpi at most this, checked before the
                                 * surface is made (rr_budget.h; 0: RR_BUDGET_PIXELS) */
    double font_pt;             /* base font size, points */
    char font_family[64];       /* fontconfig family, "" = DejaVu Sans */
    int legend_pos;             /* rr_plot_legend_pos for every panel that has a legend */
    int share_y;  /* 1 (default): panels with the same y label and automatic y limits share them */
    int svg_text; /* SVG only: 1 = text as <text> elements (editable), 0 = glyph outlines */
    int grow_height; /* 1: height_in is the plot's; the title and caption add to it (presets) */
    /* plot-area margins in points (left, right, top, bottom of the panel stack); NAN = automatic
     * from the text sizes. Fixing them fixes the data-to-pixel mapping (tests). */
    double margin_pt[4];
    int n_panels;
    rr_plot_panel panel[RR_PLOT_MAX_PANELS];
    rr_plot_field field_store[RR_PLOT_MAX_PANELS]; /* fields the figure builder fills */
} rr_plot_figure;

/* Final geometry of a figure, in points (origin top-left). */
typedef struct rr_plot_layout {
    double width_pt, height_pt;
    int n_panels;
    struct {
        double x, y, w, h;                   /* plot area */
        double xmin, xmax, ymin, ymax;       /* final axis limits */
        double xtick0, xstep, ytick0, ystep; /* first major tick and tick spacing */
        int legend_above;                    /* 1: the legend sits in rows above the plot area */
        int ylabel_lines;                    /* the y label's lines (1, or 2 when too long) */
        double ylabel_pt;                    /* its font size (smaller only if 2 lines overflow) */
        double zmin, zmax, ztick0, zstep;    /* a field's colour scale and its bar's ticks */
    } panel[RR_PLOT_MAX_PANELS];
} rr_plot_layout;

/* Fills defaults: 6.4 x 4.0 in, 150 dpi, 9 pt DejaVu Sans, automatic margins and limits, grid
 * on, best legend place, shared y limits. */
void rr_plot_figure_init(rr_plot_figure *f);
/* Fills defaults for one panel (automatic limits, grid, legend). */
void rr_plot_panel_init(rr_plot_panel *p);
/* Adds a series to a panel. Returns RR_OK or RR_ERANGE when the panel is full. */
int rr_plot_panel_add(rr_plot_panel *p, const double *x, const double *y, int n, const char *label);

/* Computes panel rectangles and axis limits. Returns RR_OK or RR_EINVAL (no panels, bad size)
 * with d->key naming the field. Nullable: d. */
int rr_plot_layout_compute(const rr_plot_figure *f, rr_plot_layout *L, rr_diag *d);
/* Maps data (x, y) of panel i to output coordinates for format fmt at the figure's dpi
 * (PNG: device pixels, pixel k covers [k, k + 1)). Returns RR_OK or RR_EINVAL. */
int rr_plot_map(const rr_plot_figure *f, const rr_plot_layout *L, int i, rr_plot_format fmt,
                double x, double y, double *ox, double *oy);

/* Draws the figure into path in format fmt, atomically (temp + fsync + rename: on failure path
 * is untouched). Deterministic in every format: same figure, same bytes (the PDF carries no
 * CreationDate; cairo 1.16 would write a fixed date without its "D:" prefix, so none is written).
 * Returns RR_OK, RR_EINVAL, RR_ENOMEM or RR_EIO. Nullable: d. */
int rr_plot_write(const rr_plot_figure *f, rr_plot_format fmt, const char *path, rr_diag *d);
/* Draws into an RGBA image of the figure's raster size (for tests and previews). img must be
 * empty; the caller frees it with rr_image_free. */
int rr_plot_render_image(const rr_plot_figure *f, rr_image *img, rr_diag *d);
/* Every text a figure draws, with its ink box in points (origin top-left), so callers and tests
 * can check that nothing leaves the canvas or its panel. */
typedef enum rr_plot_text_role {
    RR_TEXT_TITLE = 0,
    RR_TEXT_CAPTION,
    RR_TEXT_TICK,
    RR_TEXT_XLABEL,
    RR_TEXT_YLABEL,
    RR_TEXT_PANEL_TITLE,
    RR_TEXT_NOTE,
    RR_TEXT_SPAN,
    RR_TEXT_LEGEND
} rr_plot_text_role;
typedef struct rr_plot_text {
    char text[256];
    int role, panel;       /* rr_plot_text_role; panel index, -1 for figure-level text */
    double x0, y0, x1, y1; /* ink box, points */
} rr_plot_text;
/* Lays out and draws f (into no file), listing up to max texts in out; *n is the count drawn
 * (may exceed max). Returns RR_OK or the layout's error. */
int rr_plot_texts(const rr_plot_figure *f, rr_plot_text *out, int max, int *n, rr_diag *d);

/* Frees the font caches cairo and fontconfig keep for the life of the process (call once at exit,
 * after the last drawing; leak checkers then see nothing). Drawing again afterwards is allowed. */
void rr_plot_release_fonts(void);
/* "png", "svg", "pdf"; parse returns -1 for anything else. */
const char *rr_plot_format_ext(rr_plot_format fmt);
int rr_plot_format_parse(const char *s);

/* ---------------------------------------------------------------- comparisons and statistics */
typedef struct rr_plot_error {
    double peak;                /* (max|a| - max|b|)/max|b| */
    double pointwise;           /* max|a - b|/max|b| */
    double max_a, max_b, t_cmp; /* peak magnitudes and the end of the compared time */
} rr_plot_error;

/* Maximum error of channel ch between trajectories a and b over t <= t_end (INFINITY = all of a).
 * Returns RR_OK, RR_ENOTFOUND (channel absent) or RR_ERANGE (max|b| = 0 or no samples). */
int rr_plot_max_error(const rr_traj *a, const rr_traj *b, int ch, double t_end, rr_plot_error *e);

/* Per-cycle statistics recomputed from a trajectory (SPEC 5) with the simulator's definition
 * (rr_cycles_feed, rr_rules.h): the windows start at the hand-wheel angle's first zero crossing
 * in its first direction, the period is the time to the next such crossing, and the cycles run
 * to where the steer returns to zero for good (a last one at least half done counts); a cycle is
 * "after spin-out" when it ends after t_spinout (NAN = never). Returns the number of cycles
 * (<= max_cycles), or -1 when swa or t is absent. Channels absent give NAN statistics. */
int rr_plot_cycles_from_traj(const rr_traj *tr, double t_spinout, rr_cycle_stats *cyc,
                             int max_cycles);

/* ---------------------------------------------------------------- figure sets (YAML) */
#define RR_PLOT_MAX_RUNS 32
#define RR_PLOT_MAX_FIGS 48
#define RR_PLOT_MAX_CLAIMS 24
#define RR_PLOT_MAX_YCH 4

typedef enum rr_plot_panel_kind {
    RR_PANEL_TIME = 0,     /* channels against time */
    RR_PANEL_XY = 1,       /* channels against another channel */
    RR_PANEL_CYCLES = 2,   /* one per-cycle statistic against cycle number */
    RR_PANEL_SWEEP = 3,    /* sweep runs: results.csv columns y against column x (one line per
                            * value of column by) */
    RR_PANEL_SWEEP_MAP = 4 /* sweep run: a filled map of column map over columns x and y */
} rr_plot_panel_kind;

typedef enum rr_plot_cycle_stat {
    RR_CYC_MIN_RCF = 0,
    RR_CYC_MAX_ABS_AY,
    RR_CYC_MAX_CG_RISE,
    RR_CYC_MAX_ABS_PHI,
    RR_CYC_MAX_ABS_PHIDD,
    RR_CYC_LAG,
    RR_CYC_N
} rr_plot_cycle_stat;

typedef struct rr_plot_run {
    char id[64];     /* key in the spec's runs: map */
    char path[512];  /* run directory, trajectory CSV or scene YAML as written */
    char label[128]; /* legend text */
    int line;        /* spec line, for diagnostics */
    /* filled by rr_plot_set_load_runs */
    char traj_path[1024], summary_path[1024];
    int loaded, has_summary;
    rr_traj traj;
    double t_spinout;      /* NAN if none (summary t_spinout_s, else first spun = 1) */
    double t_continuation; /* first row of the roll-plane continuation (phase), NAN if none */
    double rcf_static;     /* summary metrics.rcf_static, else NAN */
    char nan_note[512];    /* the plotted channels' nan values in words (rr_traj_nan_report),
                            * drawn as gaps; "" when none (figures warns with it) */
    int n_cycles;
    rr_cycle_stats cycles[RR_MAX_CYCLES];
    int cycles_source; /* 0 none, 1 summary.json, 2 recomputed from the trajectory */
    int is_sweep;      /* 1: path is a sweep directory; table holds its results.csv */
    rr_table table;
} rr_plot_run;

typedef struct rr_plot_panel_spec {
    rr_plot_panel_kind kind;
    int x_ch; /* RR_PANEL_XY: channel on x */
    int n_y;
    int y_ch[RR_PLOT_MAX_YCH]; /* time / xy panels: channels drawn for every run */
    rr_plot_cycle_stat stat;   /* cycle panels */
    int n_runs;
    int run[RR_PLOT_MAX_SERIES]; /* indices into the set's runs */
    char ylabel[128];            /* "" = from the channel */
    char unit[16];               /* display unit ("" = by channel: deg, deg/s, m/s^2, mm, ...) */
    double ylim[2], xlim[2];     /* NAN = automatic */
    double weight;
    int line;
    /* sweep panels: results.csv column names (x, y, by, the mapped column) */
    char col_x[96], col_y[RR_PLOT_MAX_YCH][96], col_by[96], col_map[96];
} rr_plot_panel_spec;

typedef struct rr_plot_fig_spec {
    char name[64]; /* output file stem */
    char title[256];
    char caption[1024];
    int paper_figure;           /* 0 = none */
    int compare;                /* 1: max error between the first two runs of the first panel */
    double paper_error_pct;     /* the paper's printed "maximum error", NAN if none */
    double width_in, height_in; /* 0 = the set's */
    int n_panels;
    rr_plot_panel_spec panel[RR_PLOT_MAX_PANELS];
    int line;
} rr_plot_fig_spec;

typedef enum rr_plot_claim_kind {
    RR_CLAIM_PEAK_ERROR = 0, /* e_peak of channel between runs[0], runs[1] within [lo, hi] */
    RR_CLAIM_MIN_DIFF,       /* (min ch of runs[0] - min of each other run)/rcf_static <= hi */
    RR_CLAIM_CYCLE_NEGATIVE, /* stat of runs[0] first < 0 at cycle == cycle (partly: other) */
    RR_CLAIM_CYCLE_POSITIVE  /* stat of runs[0] > 0 in every physical cycle */
} rr_plot_claim_kind;

typedef struct rr_plot_claim {
    char id[64];
    char text[512];  /* the paper's claim, as SPEC section 7 words it */
    char paper[128]; /* the paper's number, "" = none */
    rr_plot_claim_kind kind;
    int n_runs;
    int run[RR_PLOT_MAX_SERIES];
    int ch; /* channel (peak_error, min_diff) */
    rr_plot_cycle_stat stat;
    double lo, hi;   /* bounds (NAN = open) */
    int cycle;       /* cycle_negative: expected first negative cycle */
    char figure[64]; /* figure name it belongs to, "" = none */
    int line;
} rr_plot_claim;

typedef struct rr_plot_set {
    char path[512]; /* spec file ("" for an ad-hoc set) */
    char title[256];
    char output[512]; /* default output directory */
    char report[128]; /* report file name in the output directory, "" = none */
    char notes[4096]; /* markdown added to the report under "Notes", "" = none */
    unsigned formats; /* bit (1 << rr_plot_format) */
    double width_in, height_in, dpi, font_pt;
    long long max_pixels; /* each PNG figure's pixel budget (--max-pixels; 0: RR_BUDGET_PIXELS) */
    char font_family[64]; /* "" = DejaVu Sans */
    int legend_pos;       /* rr_plot_legend_pos */
    /* 1: the title / the caption (with the maximum-error summary) is not drawn; it goes to
     * NAME.md beside the figure and, as always, to the report */
    int no_title, no_caption;
    int svg_text;           /* 1: SVG text as <text> elements */
    double preset_width_in; /* > 0: a journal preset; every figure this wide, its height scaled */
    int grid;
    int angles_deg; /* 1 degrees, 0 radians, -1 = from the scene (metadata), else degrees */
    int n_runs;
    rr_plot_run run[RR_PLOT_MAX_RUNS];
    int n_figs;
    rr_plot_fig_spec fig[RR_PLOT_MAX_FIGS];
    int n_claims;
    rr_plot_claim claim[RR_PLOT_MAX_CLAIMS];
} rr_plot_set;

/* Empty set with defaults (png+svg+pdf, 6.4 x 4.0 in, 200 dpi, 9 pt, grid, angles from scene). */
void rr_plot_set_init(rr_plot_set *s);
/* Journal presets: "single" (one column, 3.5 in wide, 8 pt) and "double" (two columns, 7 in,
 * 8 pt). Every figure keeps its aspect ratio at the preset width; titles and captions go to the
 * side files (no_title, no_caption). Returns RR_OK or RR_EINVAL for another name. */
int rr_plot_set_preset(rr_plot_set *s, const char *name);
/* Parses a figure-set YAML file (libfyaml) into s (init first). Unknown keys, wrong types,
 * unknown channels or statistics, and runs a figure names but the runs: map lacks are RR_EPARSE
 * with file, line, key, expected and found in d. Loads no data. */
int rr_plot_set_load(const char *path, rr_plot_set *s, rr_diag *d);
/* Adds a run (run directory, trajectory CSV or scene YAML -> out/<scene name>). */
int rr_plot_set_add_run(rr_plot_set *s, const char *id, const char *path, const char *label,
                        rr_diag *d);
/* Reads every run's trajectory (rr_traj_read) and summary.json (json-c; per-cycle statistics
 * from it, else recomputed). A missing run is RR_ENOTFOUND naming the run and its spec line; an
 * empty trajectory or one lacking a channel a figure needs is RR_EPARSE / RR_ENOTFOUND. */
int rr_plot_set_load_runs(rr_plot_set *s, rr_diag *d);
/* Frees loaded trajectories. Nullable: s. */
void rr_plot_set_free(rr_plot_set *s);

/* Timing and counts of one rr_plot_set_make call. */
typedef struct rr_plot_stats {
    int n_figures, n_files;
    double seconds;
} rr_plot_stats;

/* Draws every figure of a loaded set into outdir (created) in the set's formats, and writes the
 * report when the set names one. Returns RR_OK or the first error. Nullable: st, d. */
int rr_plot_set_make(const rr_plot_set *s, const char *outdir, rr_plot_stats *st, rr_diag *d);
/* Every file rr_plot_set_make would write into outdir (each figure in each format, the NAME.md
 * side files, the report) refused if it exists: RR_OK, or RR_EEXIST naming the first such file
 * and --force. Called before anything is drawn, unless the user said --force. Nullable: d. */
int rr_plot_set_outputs_free(const rr_plot_set *s, const char *outdir, rr_diag *d);
/* Builds the rr_plot_figure of figure k (borrowing the set's arrays; scratch holds converted
 * values and must hold at least rr_plot_fig_scratch_len(s, k) doubles). */
size_t rr_plot_fig_scratch_len(const rr_plot_set *s, int k);
int rr_plot_fig_build(const rr_plot_set *s, int k, rr_plot_figure *f, double *scratch, rr_diag *d);

/* ---------------------------------------------------------------- sweep figures */
/* Figures of a sweep directory (DIR/results.csv, docs/sweep.md) into outdir, in the formats,
 * size, fonts and angle units of style (a set made with rr_plot_set_init and the command-line
 * options; its runs and figures are not used): every metric column that is not the same in every
 * case against the first numeric varied key, one line per value of the next varied key with at
 * most 7 values, spun-out cases marked; with two numeric varied keys, a filled map of min RCF
 * over them with the RCF = 0 boundary drawn and labelled and the spun-out and failed cases
 * marked, and with search: the same map of the threshold. outdir/FIGURES.md lists them. Where
 * more keys vary than a figure has axes, each point is the worst case of its group (lowest min
 * RCF). Returns RR_OK, RR_ENOTFOUND (no results.csv), RR_EPARSE (not a results table, with file
 * and line), RR_EINVAL (no numeric varied key) or a write error. Nullable: st, d. */
int rr_plot_sweep_make(const rr_plot_set *style, const char *dir, const char *outdir,
                       rr_plot_stats *st, rr_diag *d);
/* RR_OK when outdir holds no figures of a sweep yet (no FIGURES.md), else RR_EEXIST naming it
 * (the command then refuses unless --force). Nullable: d. */
int rr_plot_sweep_outputs_free(const char *outdir, rr_diag *d);

/* Display conversion for a channel unit ("rad" -> deg when angles_deg, "m" -> unit "mm", ...):
 * returns the factor and writes the display unit text. */
double rr_plot_display_unit(const char *ch_unit, int angles_deg, const char *want, char *out,
                            size_t n);

#ifdef __cplusplus
}
#endif
#endif
