/* budget.c - the bounds checked before work starts (rr_budget.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_parse.h"

void rr_budget_default(rr_budget *b) {
    RR_ASSERT(b);
    b->max_frames = RR_BUDGET_FRAMES;
    b->max_pixels = RR_BUDGET_PIXELS;
    b->max_rows = RR_BUDGET_ROWS;
    b->max_samples = RR_BUDGET_SAMPLES;
    b->max_memory = RR_BUDGET_MEMORY;
}

int rr_budget_parse_bytes(const char *s, double *out) {
    if (!s || !*s)
        return RR_EPARSE;
    static const struct {
        const char *suffix;
        double scale;
    } units[] = {{"GiB", 1073741824.0}, {"MiB", 1048576.0}, {"KiB", 1024.0}, {"G", 1073741824.0},
                 {"M", 1048576.0},      {"K", 1024.0},      {"k", 1024.0},   {"B", 1.0}};
    char num[64];
    size_t len = strlen(s);
    if (len >= sizeof num)
        return RR_EPARSE;
    double scale = 1.0;
    memcpy(num, s, len + 1);
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
        size_t k = strlen(units[i].suffix);
        if (len > k && !strcmp(s + len - k, units[i].suffix)) {
            num[len - k] = '\0';
            scale = units[i].scale;
            break;
        }
    }
    double v;
    int st = rr_parse_double(num, 0.0, 1e30, &v);
    if (st)
        return st == RR_ENONFINITE ? RR_ERANGE : st;
    if (!(v > 0))
        return RR_ERANGE;
    *out = v * scale;
    return RR_OK;
}

void rr_budget_bytes_text(double bytes, char *buf, size_t n) {
    static const char *const unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 5) {
        bytes /= 1024.0;
        u++;
    }
    if (u == 0)
        snprintf(buf, n, "%.0f B", bytes);
    else
        snprintf(buf, n, "%.*f %s", bytes < 10 ? 2 : bytes < 100 ? 1 : 0, bytes, unit[u]);
}

static const char *lead(const char *what) { return what && *what ? what : ""; }

int rr_budget_check_frames(const rr_budget *b, long long frames, const char *what, rr_diag *d) {
    RR_ASSERT(b);
    if (frames <= b->max_frames)
        return RR_OK;
    rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                "%s%s%lld frames, more than the budget of %ld frames per render; nothing was "
                "drawn (--max-frames N raises it, --time a:b or --fps F draws fewer)",
                lead(what), what && *what ? " would draw " : "the render would draw ", frames,
                b->max_frames);
    return RR_ERANGE;
}

int rr_budget_check_pixels(const rr_budget *b, long long w, long long h, rr_diag *d) {
    RR_ASSERT(b);
    if (w * h <= b->max_pixels)
        return RR_OK;
    rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                "a frame of %lldx%lld is %lld pixels, more than the budget of %lld pixels per "
                "frame (--max-pixels N raises it)",
                w, h, w * h, b->max_pixels);
    return RR_ERANGE;
}

int rr_budget_check_rows(const rr_budget *b, long long rows, const char *file, int line,
                         rr_diag *d) {
    RR_ASSERT(b);
    if (rows <= b->max_rows)
        return RR_OK;
    rr_diag_set(d, file, line, NULL, NULL, NULL,
                "more than %ld data rows, the budget for one trajectory (--max-rows N raises it)",
                b->max_rows);
    return RR_ERANGE;
}

int rr_budget_check_samples(const rr_budget *b, long long samples, const char *what, rr_diag *d) {
    RR_ASSERT(b);
    if (samples <= b->max_samples)
        return RR_OK;
    rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                "%s%s%lld output samples (duration_s / output_dt_s + 1), more than the budget "
                "of %ld; nothing was simulated (--max-samples N raises it, a larger "
                "simulation.output_dt_s writes fewer)",
                lead(what), what && *what ? ": the run would write " : "the run would write ",
                samples, b->max_samples);
    return RR_ERANGE;
}

int rr_budget_check_memory(const rr_budget *b, double bytes, const char *what, const char *how,
                           rr_diag *d) {
    RR_ASSERT(b);
    if (bytes <= b->max_memory)
        return RR_OK;
    char need[32], have[32];
    rr_budget_bytes_text(bytes, need, sizeof need);
    rr_budget_bytes_text(b->max_memory, have, sizeof have);
    rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                "%s%sis estimated to take %s of memory%s%s%s, more than the budget of %s; "
                "nothing was started (--max-memory SIZE raises it, e.g. --max-memory 16G)",
                lead(what), what && *what ? " " : "the run ", need, how && *how ? " (" : "",
                how && *how ? how : "", how && *how ? ")" : "", have);
    return RR_ERANGE;
}
