/* cmd_compare.c - "rollreplay compare A B": two PNG files, two frame directories or two run
 * directories (trajectory.csv + frames). Prints a summary, writes report.json / index.html /
 * img/ into DIFFDIR (-o, replaced as a whole), and with --update copies B's differing or new
 * frames over A's, listing each. Frames of renders with frames.json are paired index by index
 * when the settings agree; other settings are refused unless --allow-settings-change, which pairs
 * frames by trajectory time (frames.csv). Comparing nothing is an error, never a pass.
 * Exit status: 0 within tolerance (or updated), 1 different, 2 error. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

static void usage(FILE *f) {
    fprintf(f,
            "usage: rollreplay compare A B [-o DIFFDIR] [options]\n"
            "\n"
            "Compares A (the reference, e.g. golden frames) with B (the candidate). A and B are\n"
            "two PNG files, two frame directories, or two run directories (trajectory.csv and\n"
            "frames/). Runs compare the trajectories first, then the frames, and say whether\n"
            "the physics or only the drawing changed.\n"
            "Exit status: 0 within tolerance, 1 different, 2 error.\n"
            "  -o DIFFDIR               write report.json, index.html and img/ (A, B, diff of\n"
            "                           each differing frame) into DIFFDIR\n"
            "  --force                  replace an earlier report in DIFFDIR\n"
            "  --threshold T            YIQ colour threshold 0..1 (default 0.1)\n"
            "  --include-aa             count anti-aliased pixels as differences\n"
            "  --max-diff-pixels N      pass with at most N differing pixels per frame\n"
            "  --max-diff-ratio R       pass with at most this fraction of differing pixels\n"
            "                           (neither given: no differing pixel allowed)\n"
            "  --mask X,Y,W,H           ignore a rectangle, e.g. the HUD clock (repeatable)\n"
            "  --mask-image PNG         ignore pixels where this image's alpha is non-zero\n"
            "  --allow-size-mismatch    compare images of different sizes (the surplus differs)\n"
            "  --alpha A                opacity of A's grey copy in diff images (default 0.1)\n"
            "  --tol CH=ABS[:REL]       trajectory tolerance for channel CH (or * for all);\n"
            "                           passes if max|A-B| <= ABS + REL*peak|B|\n"
            "                           (default 1e-9:1e-6) (repeatable)\n"
            "  --allow-settings-change  compare renders of other size, fps, time range, camera,\n"
            "                           slow motion or renderer: frames are paired by\n"
            "                           trajectory time (frames.csv); else that is an error\n"
            "  --update                 copy B's differing and new frames over A's and list them\n"
            "  --verbose                every channel out of tolerance, not only the worst\n"
            "  --quiet                  print only the verdict line\n"
            "Nothing compared (no frame pair, no trajectory row) is an error (exit 2).\n");
    rr_cli_budget_usage(f, RR_CLI_BUDGET_PIXELS);
    fprintf(f, "                      (read from each PNG's header before it is decoded)\n");
}

static int is_dir(const char *p) {
    struct stat s;
    return stat(p, &s) == 0 && S_ISDIR(s.st_mode);
}
static int is_file(const char *p) {
    struct stat s;
    return stat(p, &s) == 0 && S_ISREG(s.st_mode);
}

/* run directory: trajectory.csv inside; its frames are in frames/ or beside it */
static int ends_with_csv(const char *p) {
    size_t l = strlen(p);
    return l > 4 && !strcmp(p + l - 4, ".csv");
}
static int run_traj(const char *dir, char *out, size_t n) {
    snprintf(out, n, "%s/trajectory.csv", dir);
    return is_file(out);
}
static void run_frames(const char *dir, char *out, size_t n) {
    snprintf(out, n, "%s/frames", dir);
    if (!is_dir(out))
        snprintf(out, n, "%s", dir);
}

/* "frame_000008.png  t = 0.800 s" (the time when known; B's name when it differs) */
static void frame_label(const rr_frame_result *f, char *buf, size_t n) {
    int k = snprintf(buf, n, "%s", f->name);
    if (f->name_b[0] && k >= 0 && (size_t)k < n)
        k += snprintf(buf + k, n - (size_t)k, " / %s", f->name_b);
    if (isfinite(f->t) && k >= 0 && (size_t)k < n)
        snprintf(buf + k, n - (size_t)k, "  t = %.3f s", f->t);
}

/* index of "frame_NNNNNN.png", -1 for other names */
static long frame_number(const char *name) {
    if (strncmp(name, "frame_", 6) != 0)
        return -1;
    char *end = NULL;
    long k = strtol(name + 6, &end, 10);
    return end != name + 6 && !strcmp(end, ".png") && k >= 0 ? k : -1;
}

static void print_stats_line(const rr_frame_result *f) {
    const rr_image_stats *s = &f->st;
    char psnr[32], name[600];
    if (isfinite(s->psnr))
        snprintf(psnr, sizeof psnr, "%.2f dB", s->psnr);
    else
        snprintf(psnr, sizeof psnr, "inf");
    frame_label(f, name, sizeof name);
    printf("  %-34s %s: %lld px differ (%.4f %%), %lld anti-aliased, max delta %.3f, "
           "PSNR %s, SSIM %.5f\n",
           name, s->pass ? "ok  " : "DIFF", s->n_diff, 100.0 * s->diff_ratio, s->n_aa, s->max_delta,
           psnr, s->ssim);
}

static void print_frames(const rr_frameset_diff *fs, int quiet) {
    if (quiet) {
        /* quiet keeps the reason for an exit status 2: every frame that could not be compared */
        for (int k = 0; k < fs->n; k++)
            if (fs->frames[k].status == RR_FRAME_ERROR)
                fprintf(stderr, "rollreplay: compare: %s: %s\n", fs->frames[k].name,
                        fs->frames[k].error_msg);
        return;
    }
    int *idx = malloc(sizeof(int) * (size_t)(fs->n > 0 ? fs->n : 1));
    if (!idx)
        return;
    rr_frameset_order_worst_first(fs, idx);
    for (int k = 0; k < fs->n; k++) {
        const rr_frame_result *f = &fs->frames[idx[k]];
        char name[600];
        frame_label(f, name, sizeof name);
        if (f->status == RR_FRAME_SAME && fs->n > 1)
            continue;
        switch (f->status) {
        case RR_FRAME_ONLY_A:
            printf("  %-34s only in A\n", name);
            break;
        case RR_FRAME_ONLY_B:
            printf("  %-34s only in B\n", name);
            break;
        case RR_FRAME_ERROR:
            printf("  %-34s error: %s\n", name, f->error_msg);
            break;
        default:
            print_stats_line(f);
        }
    }
    free(idx);
    printf("frames: %d compared: %d within tolerance, %d different, %d only in A, %d only in B, "
           "%d errors\n",
           fs->n, fs->n_same, fs->n_different, fs->n_only_a, fs->n_only_b, fs->n_error);
}

/* how far over its limit a channel is (channels only on one side first) */
static double overshoot(const rr_traj_channel_diff *cd) {
    if (cd->state == 2 || cd->state == 3 || cd->n_nan)
        return INFINITY;
    return cd->limit > 0 ? cd->max_abs / cd->limit : INFINITY;
}

static void print_channel(int c, const rr_traj_channel_diff *cd) {
    const char *u = rr_compare_unit_label(rr_channel_unit(c));
    if (cd->state == 2 || cd->state == 3)
        printf("  %-10s only in %s\n", rr_channel_name(c), cd->state == 2 ? "A" : "B");
    else
        printf(
            "  %-10s max |A-B| %.4g%s%s at t = %.4g s (%.3g of peak %.4g%s%s; limit %.3g%s%s)%s\n",
            rr_channel_name(c), cd->max_abs, u[0] ? " " : "", u, cd->t_max, cd->max_rel, cd->peak_b,
            u[0] ? " " : "", u, cd->limit, u[0] ? " " : "", u, cd->n_nan ? ", NaN mismatch" : "");
}

/* the channels out of tolerance, worst (furthest over its limit) first: the first few, or with
 * verbose every one */
static void print_traj(const rr_traj_diff *t, int quiet, int verbose) {
    if (!quiet) {
        int order[RR_TRAJ_NCH], n = 0;
        for (int c = 0; c < RR_TRAJ_NCH; c++)
            if (t->ch[c].over)
                order[n++] = c;
        for (int i = 1; i < n; i++) /* insertion sort: at most RR_TRAJ_NCH entries */
            for (int k = i; k > 0 && overshoot(&t->ch[order[k]]) > overshoot(&t->ch[order[k - 1]]);
                 k--) {
                int x = order[k];
                order[k] = order[k - 1];
                order[k - 1] = x;
            }
        int shown = verbose ? n : (n < 6 ? n : 6);
        for (int i = 0; i < shown; i++)
            print_channel(order[i], &t->ch[order[i]]);
        if (shown < n)
            printf("  ... %d more channels out of tolerance (--verbose lists every one)\n",
                   n - shown);
        if (t->span_differs)
            printf("  end time %.6g s in A, %.6g s in B\n", t->t_end_a, t->t_end_b);
    }
    printf("trajectory: %s (%d channels compared, %d out of tolerance%s)\n",
           t->differs ? "changed" : "within tolerance", t->n_compared, t->n_over,
           t->resampled ? "; B interpolated at A's times" : "");
    if (isfinite(t->t_cont_a) || isfinite(t->t_cont_b)) {
        printf("  not compared: the roll-plane continuation (not the 9-DOF model)");
        if (isfinite(t->t_cont_a))
            printf(", A from %.6g s (%d rows)", t->t_cont_a, t->rows_a - t->model_rows_a);
        if (isfinite(t->t_cont_b))
            printf(", B from %.6g s (%d rows)", t->t_cont_b, t->rows_b - t->model_rows_b);
        printf("\n");
    }
}

/* a message about a file in the report's temporary directory names the file in DIFFDIR (the
 * temporary's random name means nothing to the user and is gone after the failure) */
static void name_in_diffdir(rr_diag *d, const char *tmp, const char *diffdir) {
    size_t n = tmp ? strlen(tmp) : 0;
    if (!n || strncmp(d->file, tmp, n) || (d->file[n] != '/' && d->file[n] != '\0'))
        return;
    char buf[sizeof d->file];
    snprintf(buf, sizeof buf, "%.300s%.200s", diffdir, d->file + n);
    memcpy(d->file, buf, sizeof buf);
}

/* copies B's frames that differ or are new over A's; lists each. Returns 0 or 2. */
static int update_frames(const char *dir_a, const char *dir_b, const rr_frameset_diff *fs,
                         int single_file) {
    int rc = 0, n = 0;
    char src[4608], dst[4608];
    rr_diag d;
    if (!single_file && !is_dir(dir_a)) {
        rr_diag_clear(&d);
        if (rr_mkdirs(dir_a, &d) != RR_OK) {
            rr_cli_error("--update", RR_EIO, &d);
            return 2;
        }
        printf("update: created %s\n", dir_a);
    }
    for (int i = 0; i < fs->n; i++) {
        const rr_frame_result *f = &fs->frames[i];
        int missing_a = f->status == RR_FRAME_ONLY_B ||
                        (f->status == RR_FRAME_ERROR && single_file && !is_file(dir_a));
        if (f->status == RR_FRAME_ONLY_A) {
            printf("update: kept %s/%s (not in B)\n", dir_a, f->name);
            continue;
        }
        if (f->status == RR_FRAME_SAME || (f->status == RR_FRAME_ERROR && !missing_a))
            continue;
        if (single_file) {
            snprintf(src, sizeof src, "%s", dir_b);
            snprintf(dst, sizeof dst, "%s", dir_a);
        } else {
            snprintf(src, sizeof src, "%s/%s", dir_b, f->name);
            snprintf(dst, sizeof dst, "%s/%s", dir_a, f->name);
        }
        rr_diag_clear(&d);
        int st = rr_compare_copy_file(src, dst, &d);
        if (st != RR_OK) {
            rr_cli_error("--update", st, &d);
            rc = 2;
            continue;
        }
        n++;
        if (missing_a)
            printf("update: added %s (from %s)\n", dst, src);
        else
            printf("update: replaced %s (%lld pixels differed) with %s\n", dst, f->st.n_diff, src);
    }
    printf("update: %d file(s) written\n", n);
    return rc;
}

int cmd_compare(int argc, char **argv) {
    const char *pa = NULL, *pb = NULL, *diffdir = NULL, *mask_png = NULL;
    int update = 0, quiet = 0, verbose = 0, allow_settings = 0, force = 0;
    rr_image_compare_opts o;
    rr_image_compare_opts_default(&o);
    rr_traj_compare_opts to;
    rr_traj_compare_opts_default(&to);
    rr_diag d;
    rr_diag_clear(&d);
    rr_budget budget;
    rr_budget_default(&budget);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bo = rr_cli_budget_option(argc, argv, &i, RR_CLI_BUDGET_PIXELS, &budget);
        if (bo >= 0) {
            if (bo)
                return bo;
            continue;
        }
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "-o") && v) {
            diffdir = v;
            i++;
        } else if (!strcmp(a, "--force")) {
            force = 1;
        } else if (!strcmp(a, "--threshold") && v) {
            if (rr_parse_double(v, 0, 1, &o.threshold) != RR_OK)
                return rr_cli_bad_value("compare", a, v, "a number 0..1");
            i++;
        } else if (!strcmp(a, "--include-aa")) {
            o.include_aa = 1;
        } else if (!strcmp(a, "--max-diff-pixels") && v) {
            long n;
            if (rr_parse_long(v, 0, LONG_MAX, &n) != RR_OK)
                return rr_cli_bad_value("compare", a, v, "a whole number N >= 0");
            o.max_diff_pixels = n;
            i++;
        } else if (!strcmp(a, "--max-diff-ratio") && v) {
            if (rr_parse_double(v, 0, 1, &o.max_diff_ratio) != RR_OK)
                return rr_cli_bad_value("compare", a, v, "a fraction 0..1");
            i++;
        } else if (!strcmp(a, "--mask") && v) {
            if (o.n_masks >= RR_COMPARE_MAX_MASKS ||
                rr_rect_parse(v, &o.masks[o.n_masks]) != RR_OK) {
                char exp[96];
                snprintf(exp, sizeof exp, "X,Y,W,H (integers, W and H >= 0; at most %d masks)",
                         RR_COMPARE_MAX_MASKS);
                return rr_cli_bad_value("compare", a, v, exp);
            }
            o.n_masks++;
            i++;
        } else if (!strcmp(a, "--mask-image") && v) {
            mask_png = v;
            i++;
        } else if (!strcmp(a, "--allow-size-mismatch")) {
            o.allow_size_mismatch = 1;
        } else if (!strcmp(a, "--alpha") && v) {
            if (rr_parse_double(v, 0, 1, &o.alpha) != RR_OK)
                return rr_cli_bad_value("compare", a, v, "an opacity 0..1");
            i++;
        } else if (!strcmp(a, "--tol") && v) {
            if (rr_traj_tol_parse(&to, v, &d) != RR_OK) {
                rr_cli_error("compare", RR_EINVAL, &d);
                return 2;
            }
            i++;
        } else if (!strcmp(a, "--update")) {
            update = 1;
        } else if (!strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (!strcmp(a, "--verbose")) {
            verbose = 1;
        } else if (!strcmp(a, "--allow-settings-change")) {
            allow_settings = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "rollreplay: compare: unknown option or missing value: %s\n\n", a);
            usage(stderr);
            return 2;
        } else if (!pa) {
            pa = a;
        } else if (!pb) {
            pb = a;
        } else {
            fprintf(stderr, "rollreplay: compare: more than two inputs: %s\n", a);
            return 2;
        }
    }
    if (!pa || !pb) {
        usage(stderr);
        return 2;
    }

    o.max_pixels = budget.max_pixels;
    rr_image mask = {0};
    if (mask_png) {
        int st = rr_png_check_pixels(mask_png, o.max_pixels, &d);
        if (st == RR_OK)
            st = rr_png_read(mask_png, &mask, &d);
        if (st != RR_OK) {
            rr_cli_error("--mask-image", st, &d);
            return 2;
        }
        o.mask_image = &mask;
    }

    /* what are A and B? B decides; a missing A is allowed only with --update */
    int kind, a_missing = !is_file(pa) && !is_dir(pa), traj_only = 0;
    char ta[4200], tb[4200], fa[4200], fb[4200];
    if (is_file(pb) && (ends_with_csv(pb) || ends_with_csv(pa))) {
        /* two trajectory files: the physics only */
        kind = RR_COMPARE_RUNS;
        traj_only = 1;
        snprintf(ta, sizeof ta, "%s", pa);
        snprintf(tb, sizeof tb, "%s", pb);
        if (!a_missing && !is_file(pa)) {
            fprintf(stderr, "rollreplay: compare: %s is a trajectory file, %s is not a file\n", pb,
                    pa);
            rr_image_free(&mask);
            return 2;
        }
    } else if (is_file(pb))
        kind = RR_COMPARE_IMAGES;
    else if (is_dir(pb))
        kind = run_traj(pb, tb, sizeof tb) ? RR_COMPARE_RUNS : RR_COMPARE_FRAMES;
    else {
        fprintf(stderr, "rollreplay: compare: %s: no such file or directory\n", pb);
        rr_image_free(&mask);
        return 2;
    }
    if (a_missing && !update) {
        fprintf(stderr,
                "rollreplay: compare: %s: no such file or directory (a missing reference is "
                "an error; --update creates it from B)\n",
                pa);
        rr_image_free(&mask);
        return 2;
    }
    if (!a_missing && !traj_only && (kind == RR_COMPARE_IMAGES) != is_file(pa)) {
        fprintf(stderr,
                "rollreplay: compare: %s and %s are not of the same kind (file vs "
                "directory)\n",
                pa, pb);
        rr_image_free(&mask);
        return 2;
    }

    /* a run (trajectory + frames) against frames without a trajectory: the physics cannot be
     * compared, and the run directory holds no frames of its own at the top */
    if (kind == RR_COMPARE_FRAMES && !a_missing && run_traj(pa, ta, sizeof ta)) {
        fprintf(stderr,
                "rollreplay: compare: %s is a run (trajectory.csv and frames), %s holds no "
                "trajectory: nothing to compare the trajectory with; to compare the frames "
                "alone: rollreplay compare %s/frames %s\n",
                pa, pb, pa, pb);
        rr_image_free(&mask);
        return 2;
    }

    rr_traj_diff tdiff, *tdp = NULL;
    rr_frameset_diff fs;
    memset(&fs, 0, sizeof fs);
    rr_frames_info ia, ib;
    memset(&ia, 0, sizeof ia);
    memset(&ib, 0, sizeof ib);
    char tmpdir[1200] = "", why[2048] = "";
    const char *dd = NULL; /* where this report is made (diffdir replaced at the end) */
    char **na = NULL, **nb = NULL, **pair_a = NULL, **pair_b = NULL;
    double *pair_t = NULL;
    int ka = 0, kb = 0, npairs = 0, by_time = 0;
    int st = RR_OK, status = 2;
    snprintf(fa, sizeof fa, "%s", pa);
    snprintf(fb, sizeof fb, "%s", pb);
    if (traj_only && a_missing) {
        fprintf(stderr, "rollreplay: compare: %s: no such file (--update applies to frames)\n", pa);
        rr_image_free(&mask);
        return 2;
    }
    if (kind == RR_COMPARE_RUNS && !traj_only && (a_missing || !run_traj(pa, ta, sizeof ta))) {
        /* reference frames (e.g. a golden set) against a run: compare the run's frames */
        kind = RR_COMPARE_FRAMES;
        run_frames(pb, fb, sizeof fb);
    } else if (kind == RR_COMPARE_RUNS) {
        rr_traj tra, trb;
        rr_traj_init_empty(&tra);
        rr_traj_init_empty(&trb);
        st = rr_traj_read(ta, &tra, NULL, &d);
        if (st == RR_OK)
            st = rr_traj_read(tb, &trb, NULL, &d);
        if (st == RR_OK && (tra.nrows < 1 || trb.nrows < 1)) {
            rr_diag_set(&d, tra.nrows < 1 ? ta : tb, 0, NULL, "trajectory rows", "none",
                        "nothing to compare");
            st = RR_EINVAL;
        }
        if (st == RR_OK)
            st = rr_traj_compare(&tra, &trb, &to, &tdiff, &d);
        rr_traj_free(&tra);
        rr_traj_free(&trb);
        if (st == RR_OK && tdiff.n_compared < 1) {
            rr_diag_set(&d, NULL, 0, NULL, NULL, NULL,
                        "the trajectories %s and %s share no channel: nothing compared", ta, tb);
            st = RR_EINVAL;
        }
        if (st != RR_OK) {
            rr_cli_error("compare: trajectory", st, &d);
            rr_image_free(&mask);
            return 2;
        }
        tdp = &tdiff;
        if (!traj_only) {
            run_frames(pa, fa, sizeof fa);
            run_frames(pb, fb, sizeof fb);
            /* two run directories, neither with frames: the physics only */
            traj_only = !strcmp(fa, pa) && !strcmp(fb, pb);
        }
    } else if (kind == RR_COMPARE_FRAMES) {
        /* a render directory (frames.json, frames/): its frames */
        if (!a_missing)
            run_frames(pa, fa, sizeof fa);
        run_frames(pb, fb, sizeof fb);
    }

    if (diffdir && (st = rr_compare_diffdir_begin(diffdir, force, tmpdir, sizeof tmpdir, &d))) {
        rr_cli_error("compare: -o", st, &d);
        rr_image_free(&mask);
        return 2;
    }
    dd = diffdir ? tmpdir : NULL;
    if ((kind == RR_COMPARE_FRAMES || kind == RR_COMPARE_RUNS) && !a_missing && !traj_only) {
        /* what each render was: same settings pair index by index, others are refused unless
         * asked for, then paired by trajectory time */
        if ((st = rr_frames_info_load(fa, &ia, &d)) || (st = rr_frames_info_load(fb, &ib, &d))) {
            rr_cli_error("compare", st, &d);
            goto out;
        }
        if (ia.have_json && ib.have_json && rr_frames_info_diff(&ia, &ib, why, sizeof why)) {
            if (!allow_settings) {
                fprintf(stderr,
                        "rollreplay: compare: A and B were rendered with different settings: "
                        "%s; frames of different renders are not compared index by index "
                        "(--allow-settings-change pairs them by trajectory time)\n",
                        why);
                goto out;
            }
            if (!ia.t || !ib.t) {
                fprintf(stderr,
                        "rollreplay: compare: pairing by trajectory time needs frames.csv beside "
                        "%s\n",
                        ia.t ? ib.json_path : ia.json_path);
                goto out;
            }
            by_time = 1;
        }
    }
    if (traj_only) {
        /* no frames on either side: nothing to pair */
    } else if (kind == RR_COMPARE_IMAGES) {
        st = rr_compare_png_files(fa, fb, &o, dd, &fs, &d);
    } else if (a_missing) {
        /* --update into a missing reference set: everything in B is new */
        char **names = NULL;
        int n = 0;
        st = rr_png_list(fb, &names, &n, &d);
        if (st == RR_OK) {
            fs.frames = calloc((size_t)n + 1, sizeof *fs.frames);
            if (!fs.frames)
                st = RR_ENOMEM;
            for (int k = 0; fs.frames && k < n; k++) {
                snprintf(fs.frames[k].name, sizeof fs.frames[k].name, "%s", names[k]);
                fs.frames[k].status = RR_FRAME_ONLY_B;
                fs.frames[k].t = NAN;
            }
            fs.n = fs.frames ? n : 0;
            fs.n_only_b = fs.n;
            rr_names_free(names, n);
        }
    } else if (by_time) {
        /* A's frame j and B's frame k show the same trajectory time */
        st = rr_png_list(fa, &na, &ka, &d);
        if (st == RR_OK)
            st = rr_png_list(fb, &nb, &kb, &d);
        pair_a = calloc((size_t)ka + 1, sizeof *pair_a);
        pair_b = calloc((size_t)ka + 1, sizeof *pair_b);
        pair_t = calloc((size_t)ka + 1, sizeof *pair_t);
        if (st == RR_OK && (!pair_a || !pair_b || !pair_t))
            st = RR_ENOMEM;
        for (int i = 0; st == RR_OK && i < ka; i++) {
            long ja = frame_number(na[i]);
            if (ja < 0 || ja >= ia.n_t)
                continue;
            for (int k = 0; k < kb; k++) {
                long jb = frame_number(nb[k]);
                if (jb >= 0 && jb < ib.n_t && fabs(ib.t[jb] - ia.t[ja]) <= 1e-6) {
                    pair_a[npairs] = na[i];
                    pair_b[npairs] = nb[k];
                    pair_t[npairs++] = ia.t[ja];
                    break;
                }
            }
        }
        if (st == RR_OK)
            st = rr_compare_frame_pairs(fa, fb, (const char *const *)pair_a,
                                        (const char *const *)pair_b, pair_t, npairs, &o, dd, &fs,
                                        &d);
    } else {
        st = rr_compare_frame_dirs(fa, fb, &o, dd, &fs, &d);
        /* each frame's trajectory time, from A's frames.csv */
        for (int k = 0; st == RR_OK && k < fs.n; k++) {
            long j = frame_number(fs.frames[k].name);
            if (j >= 0 && j < ia.n_t)
                fs.frames[k].t = ia.t[j];
        }
    }
    rr_image_free(&mask);
    if (st != RR_OK) {
        name_in_diffdir(&d, tmpdir, diffdir);
        rr_cli_error("compare", st, &d);
        goto out;
    }
    /* nothing compared is an error, never "within tolerance" */
    if (kind != RR_COMPARE_IMAGES && !a_missing && !traj_only &&
        fs.n_same + fs.n_different + fs.n_error == 0) {
        if (by_time)
            fprintf(stderr,
                    "rollreplay: compare: no frame of A (%d in %s) shows a trajectory time that a "
                    "frame of B (%d in %s) shows: nothing compared\n",
                    ka, fa, kb, fb);
        else
            fprintf(stderr,
                    "rollreplay: compare: nothing compared: %s holds %d PNG frames, %s holds %d, "
                    "and no frame is in both\n",
                    fa, fs.n_only_a, fb, fs.n_only_b);
        goto out;
    }

    status = 0;
    int frames_differ = fs.n_different || (!by_time && (fs.n_only_a || fs.n_only_b));
    if (fs.n_error && !(update && a_missing))
        status = 2;
    else if (frames_differ || (tdp && tdp->differs))
        status = 1;
    if (tdp)
        print_traj(tdp, quiet, verbose);
    if (kind == RR_COMPARE_IMAGES && fs.n == 1) {
        if (fs.frames[0].status == RR_FRAME_ERROR)
            fprintf(stderr, "rollreplay: compare: %s\n", fs.frames[0].error_msg);
        else if (!quiet)
            print_stats_line(&fs.frames[0]);
    } else if (traj_only) {
        if (!quiet)
            printf("frames: none on either side (trajectories only)\n");
    } else {
        print_frames(&fs, quiet);
        if (by_time && !quiet)
            printf("frames paired by trajectory time (%s): %d pairs; %d frames of A and %d of B "
                   "show a time the other render has no frame at\n",
                   why, npairs, ka - npairs, kb - npairs);
    }
    const rr_frameset_diff *fsp = traj_only ? NULL : &fs;
    const char *verdict = rr_compare_verdict(kind, tdp, fsp, status);
    if (diffdir) {
        rr_compare_report r = {kind, pa, pb, &o, tdp, fsp, status, verdict};
        rr_diag_clear(&d);
        st = rr_compare_report_write(dd, &r, &d);
        if (st == RR_OK)
            st = rr_compare_diffdir_commit(diffdir, tmpdir, force, &d);
        if (st != RR_OK) {
            name_in_diffdir(&d, tmpdir, diffdir);
            rr_cli_error("compare: report", st, &d);
            status = 2;
            verdict = rr_compare_verdict(kind, tdp, fsp, status); /* not "within tolerance" */
        } else {
            tmpdir[0] = '\0';
            if (!quiet)
                printf("report: %s/index.html, %s/report.json\n", diffdir, diffdir);
        }
    }
    printf("compare: %s\n", verdict);
    if (update && status != 2) {
        int urc =
            update_frames(kind == RR_COMPARE_IMAGES ? pa : fa, kind == RR_COMPARE_IMAGES ? pb : fb,
                          &fs, kind == RR_COMPARE_IMAGES);
        status = urc ? 2 : 0;
    }
out:
    rr_image_free(&mask);
    rr_compare_diffdir_abort(tmpdir);
    rr_frames_info_free(&ia);
    rr_frames_info_free(&ib);
    rr_names_free(na, ka);
    rr_names_free(nb, kb);
    free(pair_a);
    free(pair_b);
    free(pair_t);
    rr_frameset_diff_free(&fs);
    return status;
}
