/* rr_hud.h - the 2-D overlay drawn with cairo over each rendered frame: RCF gauge, HUD values,
 * strip chart, wheel-lift labels, banners. Knows nothing of GL or of the physics: it draws the
 * numbers it is given. Conventions: rr_common.h (SI in, display units chosen by angles_deg). */
#ifndef RR_HUD_H
#define RR_HUD_H

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rr_hud rr_hud; /* opaque: cairo surface, fonts, cached static layers */

/* Everything one frame's overlay shows. NAN in a value means "not available" (drawn as "n/a"). */
typedef struct rr_hud_input {
    const char *scene_name;   /* nullable */
    const char *model_name;   /* "9-DOF", "3-DOF", nullable */
    double t, t_start, t_end; /* current time and the trajectory's time span, s */
    double speed_mps;         /* forward speed */
    int speed_assumed;        /* 1: not measured, a default: labelled "assumed speed" */
    double swa_rad;           /* hand-wheel angle */
    double ay_mps2;           /* lateral acceleration (shown in g) */
    double phi_rad;           /* roll angle */
    double r_radps;           /* yaw rate */
    double beta_rad;          /* body slip */
    double rcf;               /* rollover critical factor now, m^2/s^2 */
    double rcf_min;           /* minimum RCF so far */
    double rcf_static;        /* RCF at rest, g (tf+tr)/2: the gauge's full scale */
    int state;                /* rr_roll_state now (rr_rules.h's ladder); -1: from rcf alone */
    int worst_state;          /* the worst state so far ("worst so far"); -1: none shown */
    double t_worst;           /* first time the worst state was reached, NAN if unknown */
    int angles_deg;           /* 1: show angles in degrees, 0: radians */
    /* wheel lift: labels at the wheels' projected screen positions (pixels, top-left origin) */
    int lifted[4];
    double gap_m[4];
    double wheel_px[4][2];
    int wheel_visible[4];
    /* two-wheel lift banner */
    int two_wheel_lift;      /* active at t */
    double two_wheel_lift_t; /* its start time (NAN if none so far) */
    /* spin-out: everything after it is not physical (banner from t_spinout on, chart shaded) */
    int spun_out;
    double t_spinout; /* NAN if none */
    /* the roll-plane continuation past the tip-over (banner from t_continuation on, chart
     * shaded): not the 9-DOF model */
    int continuation;
    double t_continuation; /* NAN if none */
    /* strip chart: the whole run's history, cursor at t */
    int n_hist;
    const double *hist_t, *hist_rcf, *hist_phi; /* nullable arrays of n_hist values */
    /* shared scales (a grid: the same roll or RCF value at the same height in every tile):
     * the largest |roll| (rad), the lowest and highest RCF the chart and gauge must span; NAN =
     * from this run's own history */
    double scale_phi_max, scale_rcf_lo, scale_rcf_hi;
    const char *unavailable; /* nullable: "channels not in the trajectory: ..." */
    /* optional second run (ghost vehicle), drawn in rr_run_rgb(1): its own column in the values
     * panel (headed by the two legend labels), its RCF needle, state and spin-out in the gauge,
     * its traces in the strip chart, a banner from its spin-out on */
    int has_ghost;
    double ghost_rcf;
    const char *main_label, *ghost_label; /* nullable */
    double ghost_speed_mps, ghost_swa_rad, ghost_ay_mps2, ghost_phi_rad, ghost_r_radps,
        ghost_beta_rad;
    int ghost_state; /* rr_roll_state, -1: from ghost_rcf alone */
    int ghost_spun_out;
    double ghost_t_spinout; /* NAN if none */
    int ghost_n_hist;
    const double *ghost_hist_t, *ghost_hist_rcf, *ghost_hist_phi; /* nullable */
    /* optional inset rectangle to frame (pixels, top-left origin; w = 0 for none) */
    int inset_x, inset_y, inset_w, inset_h;
    const char *inset_label; /* nullable */
} rr_hud_input;

/* Sets every value of in to "not available" (NAN), every flag and count to 0, every pointer to
 * NULL, wheel_px to NAN, state and worst_state to -1 and angles_deg to 1: fill in what you have,
 * then draw. */
void rr_hud_input_init(rr_hud_input *in);

/* Frames narrower than this get the compact layout: the panel shows time, roll and lateral
 * acceleration only, the gauge is a bar, the type is larger for the frame (its smallest text at
 * least 8 px high), and the replay leaves out the inset view. */
#define RR_HUD_COMPACT_WIDTH 800

/* Creates an overlay renderer for w x h frames (fonts "DejaVu Sans" and "DejaVu Sans Mono"
 * resolved through fontconfig). Returns RR_OK, RR_ENOMEM, RR_EINVAL (w or h < 16), or
 * RR_ENOTFOUND (a font family is not installed: d names it); on failure *out is NULL.
 * Nullable: d. */
int rr_hud_create(rr_hud **out, int w, int h, rr_diag *d);
/* Draws the overlay for in and composites it over frame (RGBA8, top row first, same size as
 * created). Deterministic: the same input gives the same bytes. Pixels outside the widgets'
 * boxes (rr_hud_box) and pixels the overlay leaves transparent keep their exact bytes. Returns
 * RR_OK, RR_EINVAL (NULL argument or a frame of another size: frame unchanged) or RR_ENOMEM. */
int rr_hud_draw(rr_hud *hud, const rr_hud_input *in, rr_image *frame);
/* Frees everything. Nullable: hud. */
void rr_hud_destroy(rr_hud *hud);
/* 1 when hud uses the compact layout (w < RR_HUD_COMPACT_WIDTH). */
int rr_hud_compact(const rr_hud *hud);

/* One text as the overlay draws it: the string, its font size (em, pixels) and its ink box. */
typedef struct rr_hud_text {
    char str[96];
    double size_px;
    double x, y, w, h; /* ink box, pixels, top-left origin */
} rr_hud_text;
/* Lays out and draws the overlay for in (static layer included) into the handle's own surface,
 * listing every text drawn in out (up to max). Returns the number of texts drawn (which may
 * exceed max) or -1 on bad arguments. The next rr_hud_draw redraws its static layer. */
int rr_hud_texts(rr_hud *hud, const rr_hud_input *in, rr_hud_text *out, int max);
/* Wheel i's lift label plate (the text; the ring sits on the wheel) as it is drawn for in: fills
 * box {x, y, w, h} and returns 1, or returns 0 when wheel i shows no label. The plate goes above
 * the wheel on the side away from the frame's centre, else on the first other side (above-inner,
 * below-outer, below-inner) where it clears the panel, the gauge, the chart and the inset. */
int rr_hud_lift_box(const rr_hud *hud, const rr_hud_input *in, int i, int box[4]);

/* Colour zone of the RCF gauge: 0 safe, 1 marginal, 2 below zero (the paper's criterion). The
 * rule is rr_rcf_zone's (rr_rules.h); a NAN rcf_static leaves out the marginal zone. Returns -1
 * (unknown, drawn grey) when rcf is NAN. */
int rr_hud_rcf_zone(double rcf, double rcf_static);

/* Widget boxes, for tests and for placing other things (an inset view) beside the overlay. */
enum rr_hud_box_id {
    RR_HUD_BOX_PANEL,    /* values panel, top left: taller by a line per note shown */
    RR_HUD_BOX_GAUGE,    /* RCF gauge, top right: taller by two legend lines with has_ghost */
    RR_HUD_BOX_ZONE,     /* the gauge's zone plate, filled with the zone colour */
    RR_HUD_BOX_ROLLOVER, /* the gauge's "worst so far" row (a "ROLLED OVER" plate once rolled) */
    RR_HUD_BOX_CHART,    /* strip chart, bottom */
    RR_HUD_BOX_PLOT_RCF, /* RCF plot area: t_start at its left edge, t_end at its right edge */
    RR_HUD_BOX_PLOT_PHI, /* roll-angle plot area, same time axis */
    RR_HUD_BOX_COUNT
};
/* Fills box with {x, y, w, h} in pixels (top-left origin) of widget which as it is laid out for
 * in (NULL: as for rr_hud_input_init). Returns RR_OK or RR_EINVAL (box unchanged). Nullable: in. */
int rr_hud_box(const rr_hud *hud, const rr_hud_input *in, int which, int box[4]);

#ifdef __cplusplus
}
#endif
#endif
