/* cmd_sweep_render.c - "rollreplay sweep render DIR --cases worst:N|boundary:N|I,J,...":
 * argument parsing only. rr_sweep chooses the cases and gives each a trajectory (kept, or
 * simulated again after its input hash is checked); rr_replay draws them as one grid. */
#if defined(RR_HAVE_VIDEO) && defined(RR_HAVE_REPLAY) && defined(RR_HAVE_SWEEP)
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_sweep.h"

static void usage(FILE *f) {
    fprintf(f,
            "usage: rollreplay sweep render DIR --cases worst:N|boundary:N|I,J,... [-o OUT]\n"
            "                               [--cols N] [grid options] [--quiet]\n\n"
            "Draws chosen cases of the sweep in DIR side by side as one grid at one time base\n"
            "with shared scales, each tile labelled with the case's varied values:\n"
            "OUT/frames/, OUT/frames.csv, OUT/grid.json and OUT/frames.json (the sweep, the\n"
            "case indices and input hashes); default OUT: DIR/render.\n"
            "  --cases worst:N     the N cases with the lowest min RCF (N <= 16)\n"
            "  --cases boundary:N  the N cases with min RCF closest to 0 (the RCF = 0 boundary)\n"
            "  --cases I,J,...     these case indices, in this order\n"
            "A case the sweep kept a trajectory of (--keep) is drawn from it; any other is\n"
            "simulated again from its overrides into OUT/cases/<hash>/, after its input hash is\n"
            "computed again and found equal to the sweep's (a changed base scene or tyre file is\n"
            "an error). Grid options: --size WxH (each tile, default 640x360), --fps, --time a:b,\n"
            "--slowmo, --camera, --msaa, --no-shadows, --backend, --no-hud, --video FILE,\n"
            "--no-frames, --crf, --codec, --preset, --png-level, --force, --independent-scales\n"
            "(see rollreplay grid --help).\n");
}

static void on_progress(const rr_replay_progress *p, void *user) {
    rr_cli_progress *prog = user;
    if (p->stage == RR_REPLAY_START) {
        fprintf(stderr, "rollreplay: sweep render: %ld frames of %dx%d at %g fps into %s\n",
                p->total, p->width, p->height, p->fps,
                p->frame_dir[0] ? p->frame_dir : "(no PNGs)");
        rr_cli_progress_start(prog, "sweep render", "frames", (double)p->total);
    } else if (p->stage == RR_REPLAY_FRAME)
        rr_cli_progress_update(prog, (double)p->done);
    else
        rr_cli_progress_finish(prog, (double)p->done);
}

static void on_notice(const char *msg, void *user) {
    (void)user;
    fprintf(stderr, "rollreplay: %s\n", msg);
}

int cmd_sweep_render(int argc, char **argv) {
    const char *dir = NULL, *cases = NULL, *outdir = NULL;
    int cols = 0, quiet = 0;
    rr_replay_opts o;
    rr_cli_grid_defaults(&o);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int g;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--cases") || !strcmp(a, "-o") || !strcmp(a, "--cols")) {
            if (!v)
                return rr_cli_bad_value("sweep render", a, NULL, "a value");
            i++;
            if (!strcmp(a, "--cases"))
                cases = v;
            else if (!strcmp(a, "-o"))
                outdir = v;
            else if (rr_parse_int(v, 1, RR_SWEEP_PICK_MAX, &cols) != RR_OK)
                return rr_cli_bad_value("sweep render", a, v, "an integer 1..16");
        } else if ((g = rr_cli_grid_option("sweep render", argc, argv, &i, &o)) != 0) {
            if (g != 1)
                return g;
        } else if (!strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rollreplay: sweep render: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (!dir) {
            dir = a;
        } else {
            return rr_cli_bad_value("sweep render", "DIR", a, "one sweep directory");
        }
    }
    if (!dir || !cases) {
        usage(stderr);
        return 2;
    }
    if (!o.png && !o.video)
        return rr_cli_bad_value("sweep render", "--no-frames", "",
                                "--video FILE as well (else nothing is written)");
    char out[1100];
    snprintf(out, sizeof out, "%s", outdir ? outdir : "");
    if (!outdir)
        snprintf(out, sizeof out, "%.1000s/render", dir);
    rr_sweep_pick pick;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_sweep_pick_cases(dir, cases, &pick, &d);
    if (st == RR_OK)
        st = rr_sweep_pick_trajectories(&pick, out, &d);
    if (st != RR_OK) {
        rr_cli_error("sweep render", st, &d);
        return 2;
    }
    rr_replay_sweep_case rc[RR_SWEEP_PICK_MAX];
    for (int k = 0; k < pick.n; k++) {
        rc[k] = (rr_replay_sweep_case){pick.c[k].index, pick.c[k].hash, pick.c[k].label,
                                       pick.c[k].trajectory, pick.c[k].resimulated};
        if (!quiet)
            fprintf(stderr, "rollreplay: sweep render: tile %d: case %s (%s)\n", k + 1,
                    pick.c[k].label, pick.c[k].resimulated ? "simulated again" : "kept");
    }
    rr_replay_sweep sw = {pick.name, pick.dir, pick.spec_sha256, pick.selection, pick.n, rc};
    rr_cli_progress prog;
    memset(&prog, 0, sizeof prog);
    if (!quiet) {
        o.progress = on_progress;
        o.progress_user = &prog;
        o.notice = on_notice;
    }
    if (!cols)
        cols = pick.n <= 3 ? pick.n : (int)ceil(sqrt((double)pick.n));
    rr_replay_grid_result res;
    st = rr_replay_sweep_grid(&sw, cols, out, &o, &res, &d);
    rr_replay_release_fonts();
    if (st) {
        rr_cli_error(res.what ? res.what : "sweep render", st, &d);
        return 2;
    }
    if (!quiet)
        printf("sweep render %s: %d cases, %ld frames of %dx%d in %s%s%s; %s\n", pick.name, pick.n,
               res.count, res.width, res.height, res.frame_dir, o.video ? ", video " : "",
               o.video ? o.video : "", res.json_path);
    return 0;
}
#else
typedef int rr_cmd_sweep_render_unused; /* ISO C: a translation unit is not empty */
#endif
