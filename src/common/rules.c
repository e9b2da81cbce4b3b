/* rules.c - the domain rules in one home (rr_rules.h): RCF zones, NHTSA two-wheel lift, the
 * ladder of rollover states and its table, the phases of a trajectory row.
 *
 * Source: SPEC.md section 5 (RCF zones, two-wheel lift), docs/rollover.md (the ladder).
 *   States (mildest first): safe, marginal (RCF < 0.25 RCF_static), rcf_below_zero (the paper's
 *   criterion, eq. 28), wheel_lift (a wheel with Fz = 0), two_wheel_lift (both wheels of one side
 *   >= 50.8 mm off the road), tipping (from the two-wheel lift with the roll growing to the
 *   tip-over), rolled_over (at and after the tip-over). The state is the highest rung that applies.
 */
#include <math.h>
#include <string.h>

#include "rollreplay/rr_rules.h"

/* ---------------------------------------------------------------- the state table */
#define RR_RS_NAME_(id, name, word, words, r, g, b) name,
#define RR_RS_WORD_(id, name, word, words, r, g, b) word,
#define RR_RS_WORDS_(id, name, word, words, r, g, b) words,
#define RR_RS_RGB_(id, name, word, words, r, g, b) {r, g, b},
static const char *const state_name[RR_RS_COUNT] = {RR_ROLL_STATES(RR_RS_NAME_)};
static const char *const state_word[RR_RS_COUNT] = {RR_ROLL_STATES(RR_RS_WORD_)};
static const char *const state_words[RR_RS_COUNT] = {RR_ROLL_STATES(RR_RS_WORDS_)};
static const double state_rgb[RR_RS_COUNT][3] = {RR_ROLL_STATES(RR_RS_RGB_)};
#undef RR_RS_NAME_
#undef RR_RS_WORD_
#undef RR_RS_WORDS_
#undef RR_RS_RGB_

static int in_ladder(int s) { return s >= 0 && s < RR_RS_COUNT; }

const char *rr_roll_state_name(int s) { return in_ladder(s) ? state_name[s] : "unknown"; }
const char *rr_roll_state_word(int s) { return in_ladder(s) ? state_word[s] : "NO DATA"; }
const char *rr_roll_state_words(int s) { return in_ladder(s) ? state_words[s] : "no data"; }

void rr_roll_state_rgb(int s, double rgb[3]) {
    static const double grey[3] = {0.50, 0.52, 0.56};
    memcpy(rgb, in_ladder(s) ? state_rgb[s] : grey, 3 * sizeof(double));
}

int rr_roll_state_find(const char *name) {
    for (int s = 0; name && s < RR_RS_COUNT; s++)
        if (strcmp(name, state_name[s]) == 0)
            return s;
    return -1;
}

const char *rr_phase_name(int phase) {
    switch (phase) {
    case RR_PHASE_MODEL:
        return "model";
    case RR_PHASE_TIP:
        return "tip";
    case RR_PHASE_REST:
        return "rest";
    }
    return "unknown";
}

/* ---------------------------------------------------------------- the rules of the ladder */
int rr_rcf_zone(double rcf, double rcf_static) {
    if (isnan(rcf))
        return -1;
    if (rcf < 0.0)
        return 2;
    if (rcf < 0.25 * rcf_static)
        return 1;
    return 0;
}

int rr_two_wheel_side(const double gap[4]) {
    /* comparisons with NAN are false: an unknown gap is not a lift */
    if (gap[0] >= RR_TWO_WHEEL_LIFT_GAP && gap[2] >= RR_TWO_WHEEL_LIFT_GAP)
        return 1;
    if (gap[1] >= RR_TWO_WHEEL_LIFT_GAP && gap[3] >= RR_TWO_WHEEL_LIFT_GAP)
        return -1;
    return 0;
}

rr_roll_state rr_roll_state_eval(double rcf, double rcf_static, const int *lifted,
                                 const double *gap, int tipping, int rolled_over) {
    if (rolled_over)
        return RR_RS_ROLLED_OVER;
    if (tipping)
        return RR_RS_TIPPING;
    if (gap && rr_two_wheel_side(gap))
        return RR_RS_TWO_WHEEL_LIFT;
    if (lifted && (lifted[0] || lifted[1] || lifted[2] || lifted[3]))
        return RR_RS_WHEEL_LIFT;
    int z = rr_rcf_zone(rcf, rcf_static);
    return z == 2 ? RR_RS_RCF_BELOW_ZERO : z == 1 ? RR_RS_MARGINAL : RR_RS_SAFE;
}

void rr_run_rgb(int run, double rgb[3]) {
    /* run 0: the default body paint, linear (0.05, 0.20, 0.62) (render_mesh_prep.c), encoded;
     * run 1: Okabe-Ito yellow (240, 228, 66) */
    static const double c[2][3] = {{0.2478, 0.4845, 0.8095}, {0.94, 0.89, 0.26}};
    memcpy(rgb, c[run == 1], 3 * sizeof(double));
}
