/* test_plot_cli.c - "rollreplay figures" as users run it: bad specs give "file:line: key:
 * expected X, got Y" and exit status 2; ad-hoc figures from run directories are written. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_plot.h"
#include "rr_test.h"
#include "rr_test_cli.h"

static char outdir[1024];

/* runs the program with args, stderr captured into err; returns the exit status */
static int run(const char *args, char *err, size_t n) {
    const char *bd = getenv("RR_BUILD_DIR");
    char cmd[4096], errf[1100];
    snprintf(errf, sizeof errf, "%s/stderr.txt", outdir);
    snprintf(cmd, sizeof cmd, "'%s/rollreplay' figures %s >/dev/null", bd ? bd : ".", args);
    return rr_test_run_err(cmd, errf, err, n);
}

static void test_bad(void) {
    static const struct {
        const char *file, *want;
    } cases[] = {
        {"unknown_channel.yaml", "unknown_channel.yaml:9: panels.y: expected a trajectory channel"},
        {"undefined_run.yaml", "undefined_run.yaml:9: panels.runs: expected a run defined under "
                               "runs:, got b"},
        {"unknown_key.yaml", "unknown_key.yaml:3: colour: expected title, output, report, notes"},
        {"wrong_type.yaml", "wrong_type.yaml:2: dpi: expected a number, got high"},
        {"bad_stat.yaml", "bad_stat.yaml:8: panels.cycles: expected a cycle statistic"},
        {"missing_run.yaml", "missing_run.yaml:3: runs.ghost: expected an existing run"},
        {"empty_trajectory.yaml", "empty_trajectory.yaml:3: runs.empty: expected a trajectory "
                                  "with at least two samples, got an empty trajectory"},
        {"syntax.yaml", "syntax.yaml:"},
    };
    char err[4096], args[1400];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(args, sizeof args, "tests/data/bad/figures/%s -o '%s/bad'", cases[i].file, outdir);
        int st = run(args, err, sizeof err);
        fprintf(stderr, "  %s: %d %s", cases[i].file, st, err);
        RR_CHECK_MSG(st == 2, "%s: exit %d", cases[i].file, st);
        RR_CHECK_MSG(strstr(err, cases[i].want) != NULL, "%s: stderr '%s' lacks '%s'",
                     cases[i].file, err, cases[i].want);
    }
    /* bad options */
    RR_CHECK(run("tests/data/bad/figures/unknown_key.yaml --dpi 5", err, sizeof err) == 2);
    RR_CHECK(strstr(err, "--dpi: expected a resolution") != NULL);
    RR_CHECK(run("no/such/run -c phi", err, sizeof err) == 2);
    RR_CHECK(strstr(err, "run not found") != NULL);
}

static void test_adhoc(void) {
    /* two straight-line runs on disk */
    rr_diag d;
    char dir[2][1200];
    for (int k = 0; k < 2; k++) {
        rr_traj tr;
        rr_traj_init_empty(&tr);
        rr_traj_add_channel(&tr, RR_CH_t);
        rr_traj_add_channel(&tr, RR_CH_phi);
        rr_traj_add_channel(&tr, RR_CH_ay);
        rr_traj_reserve(&tr, 101);
        for (int i = 0; i <= 100; i++) {
            double row[RR_TRAJ_NCH];
            row[RR_CH_t] = 0.05 * i;
            row[RR_CH_phi] = (k + 1) * 0.01 * row[RR_CH_t];
            row[RR_CH_ay] = (k + 1) * row[RR_CH_t];
            rr_traj_append(&tr, row);
        }
        /* directory names with a dot: the legend keeps them whole */
        snprintf(dir[k], sizeof dir[k], "%s/hs0.4%c", outdir, '0' + 5 * k);
        rr_mkdirs(dir[k], &d);
        char p[2500];
        snprintf(p, sizeof p, "%s/trajectory.csv", dir[k]);
        RR_CHECK(rr_traj_write(p, &tr, &d) == RR_OK);
        rr_traj_free(&tr);
    }
    char args[4000], err[4096];
    snprintf(args, sizeof args, "'%s' '%s' -c phi,ay --compare --dpi 72 --size 5x3 -o '%s/adhoc'",
             dir[0], dir[1], outdir);
    int st = run(args, err, sizeof err);
    RR_CHECK_MSG(st == 0, "exit %d: %s", st, err);
    const char *files[] = {"phi.png", "phi.svg", "phi.pdf", "ay.png", "ay.svg", "ay.pdf"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char p[1300];
        struct stat sb;
        snprintf(p, sizeof p, "%s/adhoc/%s", outdir, files[i]);
        RR_CHECK_MSG(stat(p, &sb) == 0 && sb.st_size > 500, "%s", p);
    }
    /* the PNG is 5 x 3 in at 72 dpi */
    char p[1300];
    snprintf(p, sizeof p, "%s/adhoc/phi.png", outdir);
    rr_image im = {0};
    RR_CHECK(rr_png_read(p, &im, &d) == RR_OK);
    RR_CHECK(im.w == 360 && im.h == 216);
    rr_image_free(&im);
    RR_CHECK(run("--help", err, sizeof err) == 0);

    /* editable SVG: the legend names are the whole directory names, or --labels */
    snprintf(args, sizeof args, "'%s' '%s' -c phi -f svg --svg-text -o '%s/names'", dir[0], dir[1],
             outdir);
    RR_CHECK_MSG(run(args, err, sizeof err) == 0, "%s", err);
    snprintf(p, sizeof p, "%s/names/phi.svg", outdir);
    FILE *fp = fopen(p, "r");
    char buf[1 << 16] = "";
    size_t n = fp ? fread(buf, 1, sizeof buf - 1, fp) : 0;
    buf[n] = '\0';
    if (fp)
        fclose(fp);
    RR_CHECK(strstr(buf, ">hs0.40</text>") && strstr(buf, ">hs0.45</text>"));
    snprintf(args, sizeof args,
             "'%s' '%s' -c phi --compare -f svg,pdf --svg-text --labels 'soft,stiff' "
             "--preset single --legend outside -o '%s/labels'",
             dir[0], dir[1], outdir);
    RR_CHECK_MSG(run(args, err, sizeof err) == 0, "%s", err);
    snprintf(p, sizeof p, "%s/labels/phi.svg", outdir);
    fp = fopen(p, "r");
    n = fp ? fread(buf, 1, sizeof buf - 1, fp) : 0;
    buf[n] = '\0';
    if (fp)
        fclose(fp);
    RR_CHECK(strstr(buf, ">soft</text>") && strstr(buf, ">stiff</text>"));
    RR_CHECK(!strstr(buf, "error")); /* the error summary is not in the picture */
    /* the preset leaves title and caption out of the picture: they are in phi.md */
    snprintf(p, sizeof p, "%s/labels/phi.md", outdir);
    fp = fopen(p, "r");
    n = fp ? fread(buf, 1, sizeof buf - 1, fp) : 0;
    buf[n] = '\0';
    if (fp)
        fclose(fp);
    RR_CHECK_MSG(strstr(buf, "Maximum error of soft (a) vs stiff (b)") != NULL, "%s", buf);
    snprintf(args, sizeof args, "'%s' '%s' --labels one", dir[0], dir[1]);
    RR_CHECK(run(args, err, sizeof err) == 2 && strstr(err, "--labels: expected 2"));
    RR_CHECK(run("x --legend middle", err, sizeof err) == 2 && strstr(err, "best, outside"));
    RR_CHECK(run("x --preset a4", err, sizeof err) == 2 && strstr(err, "single"));
    snprintf(args, sizeof args, "'%s' -c nosuch", dir[0]);
    RR_CHECK(run(args, err, sizeof err) == 2 && strstr(err, " phi ") && !strstr(err, ".h"));
}

int main(void) {
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(outdir, sizeof outdir, "%s/test_plot_cli_out", bd ? bd : ".");
    rr_diag d;
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", outdir); /* figures refuse to overwrite (--force) */
    RR_CHECK(system(cmd) == 0);
    rr_mkdirs(outdir, &d);
    RR_RUN(test_bad);
    RR_RUN(test_adhoc);
    rr_plot_release_fonts();
    return RR_TEST_RESULT();
}
