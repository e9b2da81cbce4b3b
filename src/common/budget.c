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
    b->mesh_mib = RR_BUDGET_MESH_MIB;
    b->mesh_cpu_s = RR_BUDGET_MESH_CPU_S;
}

/* ---------------------------------------------------------------- the one table */
static const rr_limit limits[RR_LIMIT_COUNT] = {
    [RR_LIMIT_FRAMES] = {"--max-frames", "N", "refuse a render of more than N frames", "100000",
                         "frames of one render (all shards together)", "100000 (55 min at 30 fps)",
                         "render, run, grid",
                         "from the time span, `--fps` and `--slowmo`, before the renderer starts",
                         1, 2000000000L, "a whole number 1..2000000000"},
    [RR_LIMIT_PIXELS] = {"--max-pixels", "N", "refuse frames of more than N pixels", "16777216",
                         "pixels of one frame", "16777216 (4096 x 4096)",
                         "render, run, grid, compare, figures",
                         "before the renderer starts; compare: from each PNG's header, before it "
                         "is decoded; figures: each PNG figure (inches x dpi), before it is drawn",
                         1, 8192L * 8192L, "a pixel count 1..67108864"},
    [RR_LIMIT_ROWS] = {"--max-rows", "N", "refuse a trajectory of more than N rows", "10000000",
                       "data rows of a trajectory read", "10000000", "render",
                       "while reading: the row after the bound is refused, naming file and line", 1,
                       2000000000L, "a whole number 1..2000000000"},
    [RR_LIMIT_SAMPLES] = {"--max-samples", "N",
                          "refuse a simulation of more than N output samples\n", "5000000",
                          "output samples of a simulation", "5000000 (an hour at 1 kHz)",
                          "simulate, run, sweep",
                          "`duration_s / output_dt_s + 1`, before the run; sweep: every case, "
                          "before any case runs (the largest is named by index and overrides)",
                          1, 2000000000L, "a whole number 1..2000000000"},
    [RR_LIMIT_MEMORY] = {"--max-memory", "SIZE", "refuse a run estimated to need more memory", "4G",
                         "estimated memory of a run", "4 GiB", "simulate, run, render, grid, sweep",
                         "simulation: samples x 60 channels x 8 bytes; sweep: that of its largest "
                         "case times the trajectories held at once (one per thread, two with "
                         "`search:`, none with `--keep none`); render: 128 MiB + (24 + 7 x "
                         "msaa) bytes per pixel (max RSS of llvmpipe renders at 1024^2 and "
                         "2048^2)",
                         1, 0, "a size > 0 in bytes, e.g. 8G, 512M"},
    [RR_LIMIT_MESH_MEMORY] = {"--mesh-memory", "MIB",
                              "address space a mesh import may add, MiB; mesh files\nare read in "
                              "a child process under these limits",
                              "2048", "address space a mesh import may add to the command's own",
                              "2048 MiB", "render, run",
                              "RLIMIT_AS of the import's child process: the command's size at "
                              "the fork + MIB; reached: exit 2 naming the file and the limit",
                              16, 1048576L, "MiB, an integer 16..1048576"},
    [RR_LIMIT_MESH_CPU] = {"--mesh-cpu", "S", "CPU seconds a mesh import may take", "60",
                           "CPU time of a mesh import", "60 s", "render, run",
                           "RLIMIT_CPU of the child (SIGXCPU), and a wall clock of 3 x S + 10 s; "
                           "reached: exit 2 naming the file and the limit",
                           1, 86400L, "seconds, an integer 1..86400"},
};

const rr_limit *rr_limit_get(rr_limit_id id) {
    return (int)id >= 0 && id < RR_LIMIT_COUNT ? &limits[id] : NULL;
}

const rr_limit *rr_limit_find(const char *option) {
    for (int i = 0; option && i < RR_LIMIT_COUNT; i++)
        if (!strcmp(option, limits[i].option))
            return &limits[i];
    return NULL;
}

int rr_budget_set(rr_budget *b, rr_limit_id id, const char *s) {
    RR_ASSERT(b && (int)id >= 0 && id < RR_LIMIT_COUNT);
    if (id == RR_LIMIT_MEMORY) {
        double v;
        int st = rr_budget_parse_bytes(s, &v);
        if (st == RR_OK)
            b->max_memory = v;
        return st;
    }
    long n;
    int st = rr_parse_long(s ? s : "", limits[id].lo, limits[id].hi, &n);
    if (st != RR_OK)
        return st;
    switch (id) {
    case RR_LIMIT_FRAMES:
        b->max_frames = n;
        break;
    case RR_LIMIT_PIXELS:
        b->max_pixels = n;
        break;
    case RR_LIMIT_ROWS:
        b->max_rows = n;
        break;
    case RR_LIMIT_SAMPLES:
        b->max_samples = n;
        break;
    case RR_LIMIT_MESH_MEMORY:
        b->mesh_mib = n;
        break;
    default:
        b->mesh_cpu_s = n;
    }
    return RR_OK;
}

int rr_budget_doc_write(FILE *f) {
    fputs("# Budgets: bounds checked before any work\n"
          "\n"
          "<!-- generated from the limits table in src/common/budget.c (rr_budget_doc_write); "
          "test_parse\n"
          "     checks it, RR_UPDATE_DOCS=1 build/tests/test_parse rewrites it -->\n"
          "\n"
          "A command checks what it is about to do against a budget *before* it simulates, opens "
          "a renderer,\n"
          "reads a mesh or creates a file, and refuses with the number it computed, the bound and "
          "the option\n"
          "that raises it (exit status 2). The bounds, their options and their checks live in one "
          "place\n"
          "(`include/rollreplay/rr_budget.h`, the table in `src/common/budget.c`); the estimates "
          "live with what\n"
          "they estimate (`rr_sim_memory_estimate` in `rr_sim.h`, `rr_replay_memory_estimate` in "
          "`rr_replay.h`).\n"
          "A mesh import is not estimated: it runs in a child process under the two mesh limits.\n"
          "\n"
          "| bound | default | option | accepted | commands | checked |\n"
          "| --- | --- | --- | --- | --- | --- |\n",
          f);
    for (int i = 0; i < RR_LIMIT_COUNT; i++) {
        const rr_limit *l = &limits[i];
        fprintf(f, "| %s | %s | `%s %s` | %s | %s | %s |\n", l->bound, l->def, l->option, l->arg,
                l->expected, l->commands, l->checked);
    }
    fputs("\n"
          "A value outside what an option accepts is an error naming the option (`rollreplay: "
          "--max-frames:\n"
          "expected a whole number 1..2000000000, got '1e9'`): every value is read whole, with "
          "the range checked\n"
          "(`rr_parse.h`).\n"
          "\n"
          "Examples (from `tests/test_hardening.sh`; the first command also prints what it read "
          "from the\n"
          "file before the refusal; test_docs_examples runs them and checks the text):\n"
          "\n"
          "```console\n"
          "$ rollreplay render tests/data/bad/traj/far_future.csv     # t = 0 and t = 1e12 s\n"
          "rollreplay: tests/data/bad/traj/far_future.csv: t = 0..1e+12 s at 30 fps (slow motion "
          "1) would draw\n"
          "30000000000001 frames, more than the budget of 100000 frames per render; nothing was "
          "drawn\n"
          "(--max-frames N raises it, --time a:b or --fps F draws fewer)\n"
          "$ rollreplay simulate tests/data/good/fishhook.yaml --set simulation.duration_s=3600 "
          "--set simulation.dt_s=1e-5 \\\n"
          "      --set simulation.output_dt_s=1e-5 --max-samples 400000000\n"
          "rollreplay: tests/data/good/fishhook.yaml is estimated to take 161 GiB of memory "
          "(360000001 samples of 60 channels),\n"
          "more than the budget of 4.00 GiB; nothing was started (--max-memory SIZE raises it, "
          "e.g. --max-memory 16G)\n"
          "```\n",
          f);
    return ferror(f) ? RR_EIO : RR_OK;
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
