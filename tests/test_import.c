/* test_import.c - trajectories from other tools (rr_io.h import maps): map entries and units,
 * a CarSim-like export with a map (deg -> rad, g -> m/s^2, ignored columns named), a units row,
 * ';' with a decimal comma, a decreasing time (line and data row), an unknown unit, suffix-style
 * names without a map, SAE J670 sign flips, the scene's import: section and the example maps in
 * scenes/import/ (each read against a file with its tool's column names). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rollreplay/rr_scene.h"
#include "rr_test.h"

static char tmpdir[512];

static const char *tmp_path(const char *name) {
    static char buf[4][1024];
    static int k = 0;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

static const char *write_file(const char *name, const char *text) {
    const char *p = tmp_path(name);
    FILE *f = fopen(p, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return p;
}

static void test_map_entries(void) {
    rr_import_map m;
    rr_diag d;
    rr_import_map_init(&m);
    RR_CHECK(rr_import_map_add(&m, "Roll_deg=phi:deg", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Vy=v:m/s:neg", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Vx=speed:km/h", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Junk=ignore", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Dz=zs:neg", NULL, 0, &d) == RR_OK);
    RR_CHECK(m.ncols == 5);
    RR_CHECK(m.col[1].neg == 1 && !strcmp(m.col[1].unit, "m/s") && m.col[1].channel == RR_CH_v);
    RR_CHECK(m.col[2].channel == RR_IMPORT_SPEED);
    RR_CHECK(m.col[3].channel == RR_IMPORT_IGNORE);
    RR_CHECK(m.col[4].neg == 1 && m.col[4].unit[0] == '\0');
    /* a later entry for the same column replaces the earlier one */
    RR_CHECK(rr_import_map_add(&m, "Roll_deg=phi:rad", NULL, 0, &d) == RR_OK);
    RR_CHECK(m.ncols == 5 && !strcmp(m.col[0].unit, "rad"));
    /* errors name the entry, the unit and what fits */
    RR_CHECK(rr_import_map_add(&m, "Roll=phi:furlong", "--map", 0, &d) == RR_ENOTFOUND);
    RR_CHECK(!strcmp(d.key, "Roll") && !strcmp(d.found, "furlong") && strstr(d.expected, "deg"));
    RR_CHECK(rr_import_map_add(&m, "Roll=phi:m/s", "--map", 0, &d) == RR_EPARSE);
    RR_CHECK(rr_import_map_add(&m, "Roll=roll", "--map", 0, &d) == RR_ENOTFOUND);
    RR_CHECK(!strcmp(d.found, "roll"));
    RR_CHECK(rr_import_map_add(&m, "Roll", "--map", 0, &d) == RR_EPARSE);
    RR_CHECK(rr_import_map_add(&m, "Roll=phi:deg:flip", "--map", 0, &d) == RR_EPARSE);
    /* unit factors */
    double s = 0;
    RR_CHECK(rr_import_unit_scale(RR_CH_ay, "g", &s) == RR_OK && s == 9.80665);
    RR_CHECK(rr_import_unit_scale(RR_CH_r, "deg/s", &s) == RR_OK && fabs(s - RR_DEG) < 1e-15);
    RR_CHECK(rr_import_unit_scale(RR_IMPORT_SPEED, "mph", &s) == RR_OK && s == 0.44704);
    RR_CHECK(rr_import_unit_scale(RR_CH_fz1, "kN", &s) == RR_OK && s == 1000.0);
    RR_CHECK(rr_import_unit_scale(RR_CH_zs, "mm", &s) == RR_OK && s == 1e-3);
    RR_CHECK(rr_import_unit_scale(RR_CH_t, "ms", &s) == RR_OK && s == 1e-3);
    RR_CHECK(rr_import_unit_scale(RR_CH_t, "deg", &s) == RR_EINVAL);
    /* options */
    RR_CHECK(rr_import_map_option(&m, "delimiter", ";", NULL, 0, &d) == RR_OK &&
             m.delimiter == ';');
    RR_CHECK(rr_import_map_option(&m, "axes", "sae", NULL, 0, &d) == RR_OK && m.sae == 1);
    RR_CHECK(rr_import_map_option(&m, "units_row", "maybe", NULL, 0, &d) == RR_EPARSE);
    RR_CHECK(rr_import_map_option(&m, "colour", "red", NULL, 0, &d) == RR_EPARSE);
}

/* the header of the issue: Time,Roll_deg,Yaw_rate,Ay_g,SWA_deg,Vy */
static void test_carsim_like(void) {
    const char *p = write_file("carsim.csv", "Time,Roll_deg,Yaw_rate,Ay_g,SWA_deg,Vy,Extra\n"
                                             "0,0,0,0,0,0,7\n"
                                             "0.1,2,10,0.5,90,0.3,7\n"
                                             "0.2,4,20,1,180,0.6,7\n");
    rr_import_map m;
    rr_import_map_init(&m);
    rr_diag d;
    const char *entries[] = {"Time=t",    "Roll_deg=phi:deg", "Yaw_rate=r:deg/s",
                             "Ay_g=ay:g", "SWA_deg=swa:deg",  "Vy=v:m/s"};
    for (int i = 0; i < 6; i++)
        RR_CHECK(rr_import_map_add(&m, entries[i], "--map", 0, &d) == RR_OK);
    rr_traj tr;
    rr_import_report rep;
    RR_CHECK(rr_traj_import(p, &m, &tr, &rep, &d) == RR_OK);
    RR_CHECK(tr.nrows == 3);
    if (tr.nrows == 3) {
        RR_CHECK_NEAR(tr.col[RR_CH_phi][1], 2 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_r][2], 20 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_ay][1], 0.5 * 9.80665, 1e-12, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_swa][2], RR_PI, 1e-12, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_v][2], 0.6, 1e-15, 0);
    }
    RR_CHECK(rep.given[RR_CH_phi] && rep.given[RR_CH_v] && !rep.given[RR_CH_x]);
    RR_CHECK(!strcmp(rep.ignored, "Extra"));
    RR_CHECK(strstr(d.msg, "Extra") != NULL);
    RR_CHECK(rep.delimiter == ',' && rep.units_row == 0);
    rr_traj_free(&tr);
    /* without the map the header has no time column: refused at the header line */
    RR_CHECK(rr_traj_import(p, NULL, &tr, &rep, &d) == RR_EPARSE);
    RR_CHECK(d.line == 1 && strstr(d.expected, "time") != NULL);
}

static void test_units_row_semicolon(void) {
    const char *p = write_file("units.csv", "# a test-track log\n"
                                            "Zeit;Wank;Querbeschl;Geschw\n"
                                            "[s];[deg];[g];[km/h]\n"
                                            "0,0;0,5;0,10;72,0\n"
                                            "0,5;1,5;0,20;72,0\n");
    rr_import_map m;
    rr_import_map_init(&m);
    rr_diag d;
    RR_CHECK(rr_import_map_add(&m, "Zeit=t", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Wank=phi", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Querbeschl=ay", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_add(&m, "Geschw=speed", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_import_map_option(&m, "decimal", ",", NULL, 0, &d) == RR_OK);
    rr_traj tr;
    rr_import_report rep;
    int st = rr_traj_import(p, &m, &tr, &rep, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(rep.delimiter == ';' && rep.units_row == 1);
    RR_CHECK(tr.nrows == 2);
    if (tr.nrows == 2) {
        RR_CHECK_NEAR(tr.col[RR_CH_t][1], 0.5, 0, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_phi][1], 1.5 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_ay][0], 0.1 * 9.80665, 1e-12, 0);
    }
    double u0 = 0;
    RR_CHECK(rep.has_speed && rr_traj_meta_get_num(&tr, RR_META_u0, &u0));
    RR_CHECK_NEAR(u0, 20.0, 1e-9, 0);
    rr_traj_free(&tr);

    /* an unknown unit in the units row names the column and the units row's line */
    p = write_file("badunit.csv", "Zeit;Wank\n[s];[furlong]\n0;0\n");
    RR_CHECK(rr_traj_import(p, &m, &tr, &rep, &d) == RR_ENOTFOUND);
    RR_CHECK(d.line == 2 && !strcmp(d.key, "Wank") && !strcmp(d.found, "furlong"));
    /* a decreasing time names the line and the data row */
    p = write_file("decreasing.csv", "Zeit;Wank\n[s];[deg]\n0;0\n0,1;1\n0,3;2\n0,2;3\n");
    RR_CHECK(rr_traj_import(p, &m, &tr, &rep, &d) == RR_EPARSE);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(d.line == 6 && !strcmp(d.key, "Zeit") && strstr(d.msg, "data row 4"), "%s", msg);
    RR_CHECK(strstr(d.expected, "strictly increasing") != NULL);
    RR_CHECK(tr.nrows == 0 && tr.col[RR_CH_t] == NULL);
    /* a tab-separated file is sniffed too */
    p = write_file("tab.csv", "t_s\tphi_deg\n0\t1\n0.1\t2\n");
    RR_CHECK(rr_traj_import(p, NULL, &tr, &rep, &d) == RR_OK && rep.delimiter == '\t');
    rr_traj_free(&tr);
}

static void test_suffix_names(void) {
    const char *p = write_file("suffix.csv", "t_s,phi_deg,ay_g,r_degps,speed_kmh,zs_mm,other\n"
                                             "0,1,0.5,10,90,5,1\n"
                                             "0.1,2,1.0,20,90,10,1\n");
    rr_traj tr;
    rr_import_report rep;
    rr_diag d;
    RR_CHECK(rr_traj_import(p, NULL, &tr, &rep, &d) == RR_OK);
    RR_CHECK(tr.present[RR_CH_phi] && tr.present[RR_CH_ay] && tr.present[RR_CH_r] &&
             tr.present[RR_CH_zs]);
    if (tr.nrows == 2) {
        RR_CHECK_NEAR(tr.col[RR_CH_phi][1], 2 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_ay][0], 0.5 * 9.80665, 1e-12, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_r][1], 20 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_zs][1], 0.01, 1e-15, 0);
    }
    double u0 = 0;
    RR_CHECK(rr_traj_meta_get_num(&tr, RR_META_u0, &u0) && fabs(u0 - 25.0) < 1e-9);
    RR_CHECK(!strcmp(rep.ignored, "other"));
    rr_traj_free(&tr);
}

static void test_sae_flips(void) {
    const char *p = write_file("sae.csv", "t_s,phi_rad,r_radps,ay_mps2,y_m,x_m,swa_rad,fz1_n\n"
                                          "0,0.1,0.2,3,1,5,0.4,3000\n");
    rr_import_map m;
    rr_import_map_init(&m);
    rr_diag d;
    RR_CHECK(rr_import_map_option(&m, "axes", "sae", NULL, 0, &d) == RR_OK);
    rr_traj tr;
    RR_CHECK(rr_traj_import(p, &m, &tr, NULL, &d) == RR_OK);
    if (tr.nrows == 1) {
        RR_CHECK(tr.col[RR_CH_phi][0] == 0.1); /* roll: same sign in both frames */
        RR_CHECK(tr.col[RR_CH_r][0] == -0.2);
        RR_CHECK(tr.col[RR_CH_ay][0] == -3);
        RR_CHECK(tr.col[RR_CH_y][0] == -1);
        RR_CHECK(tr.col[RR_CH_x][0] == 5);
        RR_CHECK(tr.col[RR_CH_swa][0] == -0.4);
        RR_CHECK(tr.col[RR_CH_fz1][0] == 3000); /* loads: positive magnitudes */
    }
    rr_traj_free(&tr);
    /* a neg entry and the SAE switch cancel */
    RR_CHECK(rr_import_map_add(&m, "r_radps=r:neg", NULL, 0, &d) == RR_OK);
    RR_CHECK(rr_traj_import(p, &m, &tr, NULL, &d) == RR_OK);
    if (tr.nrows == 1)
        RR_CHECK(tr.col[RR_CH_r][0] == 0.2);
    rr_traj_free(&tr);
}

static void test_scene_section(void) {
    char text[2048];
    snprintf(text, sizeof text,
             "tyre: %s\n"
             "import:\n"
             "  tool: test rig\n"
             "  delimiter: \";\"\n"
             "  axes: sae\n"
             "  columns:\n"
             "    Time: t:s\n"
             "    Roll: \"phi:deg\"\n",
             rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"));
    const char *p = write_file("import_scene.yaml", text);
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_diag d;
    int st = rr_scene_load(p, NULL, 0, sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(sc->import.ncols == 2 && sc->import.sae == 1 && sc->import.delimiter == ';');
    RR_CHECK(!strcmp(sc->import.tool, "test rig"));
    rr_scene_free(sc);
    /* a bad unit in the section names the scene file and the line */
    snprintf(text, sizeof text,
             "tyre: %s\nimport:\n  columns:\n    Time: t:s\n    Roll: \"phi:parsec\"\n",
             rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"));
    p = write_file("import_bad.yaml", text);
    RR_CHECK(rr_scene_load(p, NULL, 0, sc, &d) == RR_ENOTFOUND);
    RR_CHECK(d.line == 5 && !strcmp(d.key, "Roll") && !strcmp(d.found, "parsec"));
    rr_scene_free(sc);
    /* a scene without the section keeps the reader's defaults */
    snprintf(text, sizeof text, "tyre: %s\n", rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"));
    p = write_file("no_import.yaml", text);
    RR_CHECK(rr_scene_load(p, NULL, 0, sc, &d) == RR_OK);
    RR_CHECK(sc->import.ncols == 0 && sc->import.units_row == -1 && sc->import.decimal == '.');
    rr_scene_free(sc);
    free(sc);
}

/* scenes/import/px4_ulog_angular_velocity.yaml against a ulog2csv-shaped file (FRD axes) */
static void test_example_px4(void) {
    rr_import_map m;
    rr_import_map_init(&m);
    rr_diag d;
    int st =
        rr_import_map_load(rr_test_src("scenes/import/px4_ulog_angular_velocity.yaml"), &m, &d);
    RR_CHECK(st == RR_OK && m.sae == 1 && m.ncols == 8);
    const char *p = write_file("log_vehicle_angular_velocity_0.csv",
                               "timestamp,timestamp_sample,xyz[0],xyz[1],xyz[2],"
                               "xyz_derivative[0],xyz_derivative[1],xyz_derivative[2]\n"
                               "1000000,999000,0.1,0.02,0.3,1.5,0,0\n"
                               "1010000,1009000,0.2,0.04,0.6,1.5,0,0\n");
    rr_traj tr;
    rr_import_report rep;
    st = rr_traj_import(p, &m, &tr, &rep, &d);
    RR_CHECK(st == RR_OK && tr.nrows == 2);
    if (tr.nrows == 2) {
        RR_CHECK_NEAR(tr.col[RR_CH_t][1], 1.01, 1e-12, 0);
        RR_CHECK(tr.col[RR_CH_p][1] == 0.2);   /* roll rate about forward x: kept */
        RR_CHECK(tr.col[RR_CH_q][1] == -0.04); /* FRD pitch rate: nose up positive */
        RR_CHECK(tr.col[RR_CH_r][1] == -0.6);  /* FRD yaw rate: right turn positive */
        RR_CHECK(tr.col[RR_CH_phidd][0] == 1.5);
    }
    RR_CHECK(rep.ignored[0] == '\0' && rep.unmatched[0] == '\0');
    rr_traj_free(&tr);
}

/* scenes/import/carsim.yaml against a file with the documented CarSim names */
static void test_example_carsim(void) {
    rr_import_map m;
    rr_import_map_init(&m);
    rr_diag d;
    RR_CHECK(rr_import_map_load(rr_test_src("scenes/import/carsim.yaml"), &m, &d) == RR_OK);
    RR_CHECK(m.sae == 0 && m.ncols == 7);
    const char *p = write_file("carsim_run.csv", "Time,Xo,Yo,Yaw,Roll,Pitch,Steer_SW,Vx\n"
                                                 "0,0,0,0,0,0,0,75\n"
                                                 "0.5,10.4,0.1,2,1,0.5,45,75\n");
    rr_traj tr;
    rr_import_report rep;
    RR_CHECK(rr_traj_import(p, &m, &tr, &rep, &d) == RR_OK && tr.nrows == 2);
    if (tr.nrows == 2) {
        RR_CHECK(tr.col[RR_CH_x][1] == 10.4 && tr.col[RR_CH_y][1] == 0.1);
        RR_CHECK_NEAR(tr.col[RR_CH_psi][1], 2 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_phi][1], RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_theta][1], 0.5 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(tr.col[RR_CH_swa][1], 45 * RR_DEG, 1e-15, 0);
    }
    RR_CHECK(!strcmp(rep.ignored, "Vx")); /* not in the map: named */
    rr_traj_free(&tr);
}

int main(void) {
    const char *base = getenv("RR_BUILD_DIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/test_import_tmp.%ld", base ? base : "/tmp", (long)getpid());
    if (rr_mkdirs(tmpdir, NULL) != RR_OK)
        return EXIT_FAILURE;
    RR_RUN(test_map_entries);
    RR_RUN(test_carsim_like);
    RR_RUN(test_units_row_semicolon);
    RR_RUN(test_suffix_names);
    RR_RUN(test_sae_flips);
    RR_RUN(test_scene_section);
    RR_RUN(test_example_px4);
    RR_RUN(test_example_carsim);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        fprintf(stderr, "cannot remove %s\n", tmpdir);
    return RR_TEST_RESULT();
}
