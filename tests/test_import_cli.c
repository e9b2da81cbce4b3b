/* test_import_cli.c - "rollreplay render" of another tool's trajectory, end to end at 160x90:
 * the CarSim-like export of issue 13 with --map and --scene renders; frames.json names what was
 * given, derived (x, y from the scene's speed) and ignored; frames.csv (the HUD values) holds the
 * converted inputs; a file without a speed says "assumed"; an SAE twin of an ISO file renders the
 * same frames byte for byte; a decreasing time is exit status 2. argv[1]: rollreplay. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rr_test.h"
#include "rr_test_cli.h"

#define RR_DEG (3.14159265358979323846 / 180.0)

static const char *exe;
static char dir[1024];

static int run(const char *args) {
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' render %s --size 160x90 --fps 10 --no-keyframes 2>>'%s/log'",
             exe, args, dir);
    return rr_test_sh(cmd);
}

/* byte-for-byte equality of two files */
static int files_equal(const char *a, const char *b) {
    char *x = rr_test_slurp(a, NULL), *y = rr_test_slurp(b, NULL);
    int eq = x && y && strlen(x) == strlen(y) && !memcmp(x, y, strlen(x));
    /* PNGs hold NULs: compare by size and bytes */
    if (x && y) {
        FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
        eq = fa && fb;
        int ca = 0, cb = 0;
        while (eq && (ca = fgetc(fa)) != EOF) {
            cb = fgetc(fb);
            eq = ca == cb;
        }
        if (eq)
            eq = fgetc(fb) == EOF;
        if (fa)
            fclose(fa);
        if (fb)
            fclose(fb);
    }
    free(x);
    free(y);
    return eq;
}

/* 1 if the JSON array under "key" holds the string item (item NULL: the array is empty) */
static int json_list_has(const char *js, const char *key, const char *item) {
    char k[128];
    snprintf(k, sizeof k, "\"%s\":", key);
    const char *a = js ? strstr(js, k) : NULL;
    const char *open = a ? strchr(a, '[') : NULL;
    const char *close = open ? strchr(open, ']') : NULL;
    if (!close)
        return 0;
    if (!item)
        return memchr(open, '"', (size_t)(close - open)) == NULL;
    char q[128];
    snprintf(q, sizeof q, "\"%s\"", item);
    const char *h = strstr(open, q);
    return h && h < close;
}

/* the value of column col in the frames.csv row of frame j */
static double csv_value(const char *csv, long j, const char *col) {
    const char *nl = strchr(csv, '\n');
    if (!nl)
        return NAN;
    int k = 0, want = -1;
    for (const char *p = csv; p < nl; k++) {
        const char *e = memchr(p, ',', (size_t)(nl - p));
        if (!e)
            e = nl;
        if ((size_t)(e - p) == strlen(col) && !strncmp(p, col, (size_t)(e - p)))
            want = k;
        p = e + 1;
    }
    if (want < 0)
        return NAN;
    const char *row = nl + 1;
    for (long r = 0; r < j && row; r++) {
        row = strchr(row, '\n');
        row = row ? row + 1 : NULL;
    }
    if (!row)
        return NAN;
    for (int c = 0; c < want; c++) {
        row = strchr(row, ',');
        if (!row)
            return NAN;
        row++;
    }
    return strtod(row, NULL);
}

int main(int argc, char **argv) {
    if (argc < 2)
        return 2;
    exe = argv[1];
    RR_CHECK(rr_test_workdir("test_import_cli", dir, sizeof dir) == 0);
    char path[1400], args[6000];

    /* the CarSim-like export: Time,Roll_deg,Yaw_rate,Ay_g,SWA_deg,Vy (+ one unmapped column) */
    char csv[1200];
    snprintf(csv, sizeof csv, "%s/carsim_export.csv", dir);
    FILE *f = fopen(csv, "w");
    fprintf(f, "Time,Roll_deg,Yaw_rate,Ay_g,SWA_deg,Vy,Brake_pct\n");
    for (int i = 0; i <= 40; i++) {
        double t = 0.01 * i;
        fprintf(f, "%.2f,%.4f,%.4f,%.4f,%.3f,%.4f,0\n", t, 10.0 * t, 20.0 * t, 1.0 * t, 200.0 * t,
                0.5 * t);
    }
    fclose(f);
    snprintf(args, sizeof args,
             "'%s' -o '%s/cs' --time 0:0.3 --scene '%s' --map Time=t --map Roll_deg=phi:deg "
             "--map Yaw_rate=r:deg/s --map Ay_g=ay:g --map SWA_deg=swa:deg --map Vy=v:m/s",
             csv, dir, rr_test_src("scenes/fishhook_suv.yaml"));
    RR_CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/cs/frames.json", dir);
    char *js = rr_test_slurp(path, NULL);
    RR_CHECK(js != NULL);
    if (js) {
        const char *g = strstr(js, "\"channels_given\"");
        const char *m = strstr(js, "\"channels_missing\"");
        RR_CHECK(g && m && g < m);
        if (g && m) {
            const char *need[] = {"\"phi\"", "\"r\"", "\"ay\"", "\"swa\"", "\"v\""};
            for (int i = 0; i < 5; i++) {
                const char *h = strstr(g, need[i]);
                RR_CHECK_MSG(h && h < m, "%s not in channels_given", need[i]);
            }
        }
        const char *dv = strstr(js, "\"channels_derived\"");
        RR_CHECK(dv && strstr(dv, "\"x\"") && strstr(dv, "\"y\"") && strstr(dv, "\"beta\""));
        RR_CHECK(strstr(js, "\"speed_source\": \"scene fishhook_suv") != NULL);
        RR_CHECK(strstr(js, "\"speed_mps\": 20.83") != NULL);
        RR_CHECK(json_list_has(js, "ignored", "Brake_pct"));
        RR_CHECK(json_list_has(js, "channels_assumed", NULL));
    }
    free(js);
    /* the HUD's values at frame 2 (t = 0.2 s): the converted inputs */
    snprintf(path, sizeof path, "%s/cs/frames.csv", dir);
    char *fc = rr_test_slurp(path, NULL);
    RR_CHECK(fc != NULL);
    if (fc) {
        RR_CHECK_NEAR(csv_value(fc, 2, "t_s"), 0.2, 1e-9, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "phi_rad"), 2.0 * RR_DEG, 1e-7, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "r_radps"), 4.0 * RR_DEG, 1e-7, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "ay_mps2"), 0.2 * 9.80665, 1e-7, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "swa_rad"), 40.0 * RR_DEG, 1e-7, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "speed_mps"), 75.0 / 3.6, 1e-6, 0);
        RR_CHECK_NEAR(csv_value(fc, 2, "beta_rad"), atan(0.1 / (75.0 / 3.6)), 1e-7, 0);
    }
    free(fc);
    /* the warning names the ignored column, the vehicle's source is said */
    snprintf(path, sizeof path, "%s/log", dir);
    char *log = rr_test_slurp(path, NULL);
    RR_CHECK(log && strstr(log, "ignored: Brake_pct"));
    RR_CHECK(log && strstr(log, "vehicle from scene fishhook_suv"));
    free(log);

    /* suffix-style names, no speed: the speed is assumed and says so */
    snprintf(csv, sizeof csv, "%s/suffix.csv", dir);
    f = fopen(csv, "w");
    fprintf(f, "t_s,phi_deg,ay_g,r_degps\n0,0,0,0\n0.1,1,0.1,2\n0.2,2,0.2,4\n");
    fclose(f);
    snprintf(args, sizeof args, "'%s' -o '%s/sx'", csv, dir);
    RR_CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/sx/frames.json", dir);
    js = rr_test_slurp(path, NULL);
    RR_CHECK(json_list_has(js, "channels_assumed", "speed"));
    RR_CHECK(js && strstr(js, "\"speed_source\": \"assumed\""));
    RR_CHECK(json_list_has(js, "channels_derived", "psi"));
    RR_CHECK(!json_list_has(js, "channels_derived", "x"));
    free(js);

    /* SAE twin: the same motion written in SAE J670 signs renders the same frames */
    char iso[1200], sae[1200];
    snprintf(iso, sizeof iso, "%s/iso.csv", dir);
    snprintf(sae, sizeof sae, "%s/sae.csv", dir);
    FILE *fi = fopen(iso, "w"), *fs = fopen(sae, "w");
    const char *hdr = "t_s,phi_rad,r_radps,ay_mps2,v_mps,swa_rad,theta_rad,zs_m\n";
    fputs(hdr, fi);
    fputs(hdr, fs);
    for (int i = 0; i <= 30; i++) {
        double t = 0.01 * i, phi = 0.1 * t, r = 0.5 * t, ay = 4 * t, v = 0.3 * t, swa = 2 * t,
               th = 0.02 * t, zs = 0.01 * t;
        fprintf(fi, "%.2f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t, phi, r, ay, v, swa, th, zs);
        fprintf(fs, "%.2f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t, phi, -r, -ay, -v, -swa, -th,
                -zs);
    }
    fclose(fi);
    fclose(fs);
    snprintf(args, sizeof args, "'%s' -o '%s/iso' --scene '%s'", iso, dir,
             rr_test_src("scenes/fishhook_suv.yaml"));
    RR_CHECK(run(args) == 0);
    snprintf(args, sizeof args, "'%s' -o '%s/sae' --sae --scene '%s'", sae, dir,
             rr_test_src("scenes/fishhook_suv.yaml"));
    RR_CHECK(run(args) == 0);
    for (int j = 0; j <= 3; j++) {
        char a[1400], c[1400];
        snprintf(a, sizeof a, "%s/iso/frames/frame_%06d.png", dir, j);
        snprintf(c, sizeof c, "%s/sae/frames/frame_%06d.png", dir, j);
        RR_CHECK_MSG(files_equal(a, c), "frame %d of the SAE twin differs", j);
    }
    /* and without --sae it does not */
    snprintf(args, sizeof args, "'%s' -o '%s/sae_wrong' --scene '%s'", sae, dir,
             rr_test_src("scenes/fishhook_suv.yaml"));
    RR_CHECK(run(args) == 0);
    {
        char a[1400], c[1400];
        snprintf(a, sizeof a, "%s/iso/frames/frame_000003.png", dir);
        snprintf(c, sizeof c, "%s/sae_wrong/frames/frame_000003.png", dir);
        RR_CHECK(!files_equal(a, c));
    }

    /* a decreasing time and an unknown unit: exit status 2, nothing rendered */
    snprintf(csv, sizeof csv, "%s/bad.csv", dir);
    f = fopen(csv, "w");
    fprintf(f, "t_s;phi_deg\n0;0\n0,2;1\n0,1;2\n");
    fclose(f);
    snprintf(args, sizeof args, "'%s' -o '%s/bad' --decimal ,", csv, dir);
    RR_CHECK(run(args) == 2);
    snprintf(args, sizeof args, "'%s' -o '%s/bad2' --map phi_deg=phi:furlong", csv, dir);
    RR_CHECK(run(args) == 2);
    snprintf(path, sizeof path, "%s/log", dir);
    log = rr_test_slurp(path, NULL);
    RR_CHECK(log && strstr(log, "bad.csv:4: t_s: expected strictly increasing time, got 0.1 "
                                "after 0.2: data row 3"));
    RR_CHECK(log && strstr(log, "furlong"));
    free(log);

    /* --vehicle: the vehicle from a vehicle file, no scene: the speed stays assumed; RCF is
     * derived (eq. 28) because the vehicle is known, and not without it */
    snprintf(csv, sizeof csv, "%s/carsim_export.csv", dir);
    snprintf(args, sizeof args,
             "'%s' -o '%s/veh' --time 0:0.3 --vehicle '%s' --map Time=t --map Roll_deg=phi:deg "
             "--map Ay_g=ay:g",
             csv, dir, rr_test_src("scenes/vehicles/paper_a1.yaml"));
    RR_CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/veh/frames.json", dir);
    js = rr_test_slurp(path, NULL);
    RR_CHECK(js && strstr(js, "\"vehicle_source\": \"vehicle file ") != NULL);
    RR_CHECK(js && strstr(js, "\"speed_source\": \"assumed\"") != NULL);
    RR_CHECK(json_list_has(js, "channels_derived", "rcf"));
    RR_CHECK(json_list_has(js, "channels_assumed", "speed"));
    free(js);
    snprintf(path, sizeof path, "%s/veh/frames.csv", dir);
    fc = rr_test_slurp(path, NULL);
    if (fc) { /* frame 2, t = 0.2 s: phi 2 deg, ay 0.2 g; paper vehicle tf = tr = 0.75 m,
               * hs = hra = 0.3 m; phi linear in t, so the inertia term is 0 */
        double phi = 2.0 * 3.14159265358979323846 / 180.0, ay = 0.2 * 9.80665;
        RR_CHECK_NEAR(csv_value(fc, 2, "rcf_m2ps2"), 9.81 * (0.75 - 0.3 * phi) - ay * 0.6, 1e-6,
                      1e-6);
    }
    RR_CHECK(fc != NULL);
    free(fc);
    snprintf(args, sizeof args,
             "'%s' -o '%s/noveh' --time 0:0.3 --map Time=t --map Roll_deg=phi:deg --map Ay_g=ay:g",
             csv, dir);
    RR_CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/noveh/frames.json", dir);
    js = rr_test_slurp(path, NULL);
    RR_CHECK(js && !json_list_has(js, "channels_derived", "rcf"));
    free(js);
    snprintf(args, sizeof args, "'%s' -o '%s/badveh' --vehicle '%s/none.yaml'", csv, dir, dir);
    RR_CHECK(run(args) == 2);
    snprintf(path, sizeof path, "%s/log", dir);
    log = rr_test_slurp(path, NULL);
    RR_CHECK(log && strstr(log, "vehicle from vehicle file "));
    RR_CHECK(log && strstr(log, "none.yaml"));
    free(log);
    return RR_TEST_RESULT();
}
