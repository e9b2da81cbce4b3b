/* test_scene.c - scene files: the default vehicle (Table A1, SPEC 2 consistency), every override
 * kind, one bad file per error (status, line, key), the steering table, the generated
 * docs/scene-format.md (up to date; RR_UPDATE_DOCS=1 rewrites it), the documented defaults, and
 * the run summary JSON. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <json-c/json.h>

#include "io/io_scene_keys.h"
#include "rollreplay/rr_scene.h"
#include "rr_test.h"

#define GOOD(f) rr_test_src("tests/data/good/" f)
#define BAD(f) rr_test_src("tests/data/bad/scenes/" f)

static int ends_with(const char *s, const char *tail) {
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && !strcmp(s + a - b, tail);
}

static void test_default_vehicle(void) {
    rr_scene sc;
    rr_diag d;
    int st = rr_scene_load(GOOD("fishhook.yaml"), NULL, 0, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    const rr_vehicle *v = &sc.model.veh;
    RR_CHECK(!strcmp(sc.name, "test/fishhook_9dof"));
    RR_CHECK(!strcmp(v->name, "paper-table-a1"));
    RR_CHECK(ends_with(sc.vehicle_path, "tests/data/good/../../../scenes/vehicles/paper_a1.yaml"));
    RR_CHECK(ends_with(sc.tyre_path, "tests/data/good/../../../assets/tyres/mf_185_80R14.tir"));
    /* Table A1 */
    RR_CHECK_NEAR(v->ms, 1350, 0, 0);
    for (int i = 0; i < 4; i++) {
        RR_CHECK_NEAR(v->mu[i], 42, 0, 0);
        RR_CHECK_NEAR(v->ks[i], 20000, 0, 0);
        RR_CHECK_NEAR(v->cs[i], 1500, 0, 0);
    }
    RR_CHECK_NEAR(v->Ixx, 380, 0, 0);
    RR_CHECK_NEAR(v->Iyy, 1000, 0, 0);
    RR_CHECK_NEAR(v->Izz, 2240, 0, 0);
    RR_CHECK_NEAR(v->a, 1.253, 0, 0);
    RR_CHECK_NEAR(v->b, 1.508, 0, 0);
    RR_CHECK_NEAR(v->tf, 0.75, 0, 0);
    RR_CHECK_NEAR(v->tr, 0.75, 0, 0);
    RR_CHECK_NEAR(v->hs + v->hra, 0.6, 1e-15, 0);
    RR_CHECK_NEAR(v->steer_ratio, 20, 0, 0);
    RR_CHECK_NEAR(v->c_delta_phi, 0.07, 0, 0);
    RR_CHECK_NEAR(v->c_gamma, 0.8, 0, 0);
    /* SPEC 2: Table A2 roll stiffness and damping = sum Ks t^2, sum Cs t^2 */
    double kroll = 0, croll = 0;
    for (int i = 0; i < 4; i++) {
        double t = i < 2 ? v->tf : v->tr;
        kroll += v->ks[i] * v->ks_scale * t * t;
        croll += v->cs[i] * v->cs_scale * t * t;
    }
    RR_CHECK_NEAR(kroll, 45000, 1e-9, 0);
    RR_CHECK_NEAR(croll, 3375, 1e-9, 0);
    RR_CHECK_NEAR(rr_ssf(v), 1.25, 1e-12, 0);
    /* kt from the vehicle wins over the .tir's 175000; radius 0 -> the .tir's 0.376 */
    RR_CHECK_NEAR(v->kt, 200000, 0, 0);
    RR_CHECK_NEAR(v->tyre_radius, 0.376, 1e-12, 0);
    RR_CHECK(v->tyre[0].FNOMIN > 0 && v->tyre[1].FNOMIN == v->tyre[0].FNOMIN);
    RR_CHECK(sc.tyre_path_rear[0] == '\0');
    /* units converted to SI */
    RR_CHECK_NEAR(sc.model.u0, 75 / 3.6, 1e-12, 0);
    RR_CHECK(sc.maneuver.kind == RR_MAN_FISHHOOK);
    RR_CHECK_NEAR(sc.maneuver.amplitude_rad, 270 * RR_DEG, 1e-12, 0);
    RR_CHECK_NEAR(sc.maneuver.rate_radps, 720 * RR_DEG, 1e-12, 0);
    RR_CHECK_NEAR(sc.sim.dt, 0.001, 0, 0);
    RR_CHECK(sc.model.opts.kind == RR_MODEL_9DOF);
    rr_scene_free(&sc);
}

static void test_mapping_scene(void) {
    rr_scene sc;
    rr_diag d;
    int st = rr_scene_load(GOOD("mapping.yaml"), NULL, 0, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    const rr_vehicle *v = &sc.model.veh;
    RR_CHECK(!strcmp(sc.name, "mapping")); /* file stem */
    RR_CHECK_NEAR(v->ks_scale, 0.6, 0, 0);
    RR_CHECK_NEAR(v->hs, 0.4, 0, 0);
    RR_CHECK_NEAR(v->hra, 0.2, 0, 0);
    RR_CHECK_NEAR(v->ks[0], 21000, 0, 0);
    RR_CHECK_NEAR(v->ks[3], 19000, 0, 0);
    RR_CHECK_NEAR(v->ms, 1350, 0, 0); /* from the file */
    /* kt: 0 takes the front .tir VERTICAL_STIFFNESS (PacejkaBook: 200000) */
    RR_CHECK_NEAR(v->kt, v->tyre[0].VERTICAL_STIFFNESS, 0, 0);
    RR_CHECK_NEAR(v->tyre_radius, 0.3135, 1e-12, 0);
    RR_CHECK(ends_with(sc.tyre_path_rear, "mf_185_80R14.tir"));
    RR_CHECK_NEAR(v->tyre[1].UNLOADED_RADIUS, 0.376, 1e-12, 0);
    RR_CHECK(sc.n_tyre_overrides == 2);
    RR_CHECK_NEAR(v->tyre[0].LFZO, 0.9, 0, 0);
    RR_CHECK_NEAR(v->tyre[1].LFZO, 0.9, 0, 0);
    RR_CHECK_NEAR(v->tyre[1].LMUY, 1.1, 0, 0);
    RR_CHECK(sc.model.opts.kind == RR_MODEL_3DOF && sc.model.opts.slip == RR_SLIP_ATAN2);
    RR_CHECK(sc.model.opts.load_path == RR_LOAD_PAPER && !sc.model.opts.aligning_moment);
    RR_CHECK_NEAR(sc.model.opts.spinout_beta, 20 * RR_DEG, 1e-15, 0);
    RR_CHECK_NEAR(sc.model.u0, 20, 0, 0);
    RR_CHECK(sc.maneuver.kind == RR_MAN_SINE && sc.maneuver.cycles == 11);
    RR_CHECK(sc.maneuver.direction == -1);
    RR_CHECK_NEAR(sc.maneuver.frequency_hz, 0.46, 0, 0);
    RR_CHECK(sc.sim.integrator == RR_INT_DOPRI5);
    RR_CHECK_NEAR(sc.sim.rtol, 1e-6, 0, 0);
    RR_CHECK_NEAR(sc.sim.duration, 25, 0, 0);
    RR_CHECK(!strcmp(sc.render.camera, "side") && sc.render.inset_camera[0] == '\0');
    RR_CHECK(sc.render.width == 640 && sc.render.height == 360);
    RR_CHECK_NEAR(sc.render.fps, 25, 0, 0);
    RR_CHECK_NEAR(sc.render.slowmo, 2, 0, 0);
    RR_CHECK(ends_with(sc.render.body_mesh, "tests/data/good/meshes/body.obj"));
    RR_CHECK(sc.render.wheel_mesh[0] == '\0');
    RR_CHECK(sc.render.msaa == 0 && !sc.render.shadows && sc.render.png_level == 6);
    RR_CHECK(sc.render.angles_deg == 0);
    rr_scene_free(&sc);
}

static void test_overrides(void) {
    rr_scene sc;
    rr_diag d;
    const char *ov[] = {"vehicle.ks_scale=1.4",
                        "maneuver.type=sine",
                        "maneuver.frequency_hz=0.46",
                        "speed_kmh=60",
                        "tyre.scaling.LFZO=1.2",
                        "model.type=3dof",
                        "simulation.duration_s=25",
                        "vehicle.ks=[20000, 20000, 18000, 18000]",
                        "vehicle.mu=40",
                        "model.frozen_unsprung=true",
                        "render.size=320x240",
                        "render.inset_camera=none",
                        "name=\"ov/test\"",
                        "tyre.rear_file=../../../assets/tyres/PacejkaBook_Defaults.tir",
                        "maneuver.direction=right"};
    int n = (int)(sizeof ov / sizeof ov[0]);
    int st = rr_scene_load(GOOD("fishhook.yaml"), ov, n, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    const rr_vehicle *v = &sc.model.veh;
    RR_CHECK_NEAR(v->ks_scale, 1.4, 0, 0);
    RR_CHECK(sc.maneuver.kind == RR_MAN_SINE);
    RR_CHECK_NEAR(sc.maneuver.frequency_hz, 0.46, 0, 0);
    /* the scene's fishhook keys still apply on top of the sine defaults */
    RR_CHECK_NEAR(sc.maneuver.amplitude_rad, 270 * RR_DEG, 1e-12, 0);
    RR_CHECK_NEAR(sc.model.u0, 60 / 3.6, 1e-12, 0);
    RR_CHECK_NEAR(v->tyre[0].LFZO, 1.2, 0, 0);
    RR_CHECK_NEAR(v->tyre[1].LFZO, 1.2, 0, 0);
    RR_CHECK(sc.n_tyre_overrides == 1 && !strcmp(sc.tyre_overrides[0].key, "LFZO"));
    RR_CHECK(sc.model.opts.kind == RR_MODEL_3DOF && sc.model.opts.frozen_unsprung);
    RR_CHECK_NEAR(sc.sim.duration, 25, 0, 0);
    RR_CHECK_NEAR(v->ks[1], 20000, 0, 0);
    RR_CHECK_NEAR(v->ks[2], 18000, 0, 0);
    RR_CHECK_NEAR(v->mu[3], 40, 0, 0);
    RR_CHECK(sc.render.width == 320 && sc.render.height == 240 && !sc.render.inset_camera[0]);
    RR_CHECK(!strcmp(sc.name, "ov/test"));
    RR_CHECK(ends_with(sc.tyre_path_rear, "PacejkaBook_Defaults.tir"));
    RR_CHECK_NEAR(v->tyre[1].UNLOADED_RADIUS, 0.3135, 1e-12, 0);
    RR_CHECK(sc.maneuver.direction == -1);
    rr_scene_free(&sc);
    /* a vehicle file replaced from the command line */
    const char *ov2[] = {"vehicle=../bad/scenes/bad_vehicle.yaml"};
    RR_CHECK(rr_scene_load(GOOD("fishhook.yaml"), ov2, 1, &sc, &d) == RR_EPARSE);
    RR_CHECK(ends_with(d.file, "bad_vehicle.yaml") && d.line == 3 && !strcmp(d.key, "wheelbase"));
}

static void check_bad_override(const char *ov, int status, const char *key) {
    rr_scene sc;
    rr_diag d;
    const char *list[1] = {ov};
    int st = rr_scene_load(GOOD("fishhook.yaml"), list, 1, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == status, "%s: status %d want %d (%s)", ov, st, status, msg);
    RR_CHECK_MSG(!strcmp(d.file, "--set"), "%s: file '%s' (%s)", ov, d.file, msg);
    RR_CHECK_MSG(d.line == 0, "%s: line %d", ov, d.line);
    RR_CHECK_MSG(!strcmp(d.key, key), "%s: key '%s' want '%s'", ov, d.key, key);
    RR_CHECK(sc.maneuver.table_t == NULL && sc.path[0] == '\0'); /* freed on failure */
}

static void test_bad_overrides(void) {
    check_bad_override("vehicle.wheelbase=2.7", RR_EPARSE, "vehicle.wheelbase");
    check_bad_override("novalue", RR_EPARSE, "novalue");
    check_bad_override("vehicle.ks_scale=soft", RR_EPARSE, "vehicle.ks_scale");
    check_bad_override("vehicle.ks_scale=-1", RR_ERANGE, "vehicle.ks_scale");
    check_bad_override("speed_kmh=.nan", RR_ERANGE, "speed_kmh");
    check_bad_override("model.type=12dof", RR_EPARSE, "model.type");
    check_bad_override("tyre.scaling.LNOPE=1", RR_EPARSE, "tyre.scaling.LNOPE");
    check_bad_override("vehicle.ks=[1, 2, 3]", RR_EPARSE, "vehicle.ks");
    check_bad_override("simulation.output_dt_s=0.0015", RR_ERANGE, "simulation.output_dt_s");
    check_bad_override("render.size=100x100x3", RR_EPARSE, "render.size");
    check_bad_override("model={type: 4dof}", RR_EPARSE, "model.type");
    /* limits come from the key table (docs/scene-format.md is generated from it) and an
     * override's error names --set, not the scene's line */
    check_bad_override("maneuver.cycles=200", RR_ERANGE, "maneuver.cycles");
    check_bad_override("maneuver.cycles=65", RR_ERANGE, "maneuver.cycles");
    check_bad_override("maneuver.amplitude_deg=? r:\t:", RR_EPARSE, "maneuver.amplitude_deg");
    /* did you mean: the nearest key of the table by edit distance, with its description */
    const struct {
        const char *ov, *want;
    } hints[] = {
        {"vehicle.mass=2000", "did you mean vehicle.ms (sprung mass)?"},
        {"vehicle.kss_scale=1", "did you mean vehicle.ks_scale"},
        {"tyre.scaling.LMUX=1", "LMUX is a longitudinal coefficient; this model uses only lateral"},
        {"tyre.scaling.PDX1=1", "PDX1 is a longitudinal coefficient"},
    };
    for (size_t k = 0; k < sizeof hints / sizeof hints[0]; k++) {
        rr_scene sc;
        rr_diag d;
        const char *list[1] = {hints[k].ov};
        RR_CHECK(rr_scene_load(GOOD("fishhook.yaml"), list, 1, &sc, &d) == RR_EPARSE);
        char msg[1024];
        rr_diag_format(&d, msg, sizeof msg);
        RR_CHECK_MSG(strstr(msg, hints[k].want) != NULL, "%s: %s", hints[k].ov, msg);
    }
    /* far from every key: no guess */
    rr_scene sc;
    rr_diag d;
    const char *far[1] = {"zzzzzzzzzzzz=1"};
    RR_CHECK(rr_scene_load(GOOD("fishhook.yaml"), far, 1, &sc, &d) == RR_EPARSE);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(!strstr(msg, "did you mean"), "%s", msg);
}

static void check_bad(const char *file, int status, int line, const char *key, const char *in) {
    rr_scene sc;
    rr_diag d;
    int st = rr_scene_load(rr_test_src(file), NULL, 0, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == status, "%s: status %d (%s) want %d: %s", file, st, rr_strerror(st), status,
                 msg);
    RR_CHECK_MSG(d.line == line, "%s: line %d want %d: %s", file, d.line, line, msg);
    RR_CHECK_MSG(!strcmp(d.key, key), "%s: key '%s' want '%s': %s", file, d.key, key, msg);
    RR_CHECK_MSG(ends_with(d.file, in), "%s: file '%s' want '%s'", file, d.file, in);
    RR_CHECK(sc.path[0] == '\0');
}

static void test_bad_files(void) {
#define B(name) "tests/data/bad/scenes/" name
    check_bad(B("unknown_key.yaml"), RR_EPARSE, 4, "model.damping_mode", "unknown_key.yaml");
    check_bad(B("wrong_type.yaml"), RR_EPARSE, 3, "simulation.duration_s", "wrong_type.yaml");
    check_bad(B("negative_mass.yaml"), RR_ERANGE, 4, "vehicle.ms", "negative_mass.yaml");
    check_bad(B("nan.yaml"), RR_ERANGE, 4, "maneuver.amplitude_deg", "nan.yaml");
    check_bad(B("missing_tyre.yaml"), RR_ENOTFOUND, 3, "tyre.file", "missing_tyre.yaml");
    check_bad(B("a_directory.yaml"), RR_EIO, 0, "", "a_directory.yaml");
    check_bad(B("empty.yaml"), RR_EPARSE, 0, "", "empty.yaml");
    /* a YAML syntax error names the key it is in */
    check_bad(B("syntax.yaml"), RR_EPARSE, 3, "maneuver", "syntax.yaml");
    check_bad(B("bad_enum.yaml"), RR_EPARSE, 3, "simulation.integrator", "bad_enum.yaml");
    check_bad(B("output_dt.yaml"), RR_ERANGE, 4, "simulation.output_dt_s", "output_dt.yaml");
    check_bad(B("both_speeds.yaml"), RR_EPARSE, 3, "speed_mps", "both_speeds.yaml");
    check_bad(B("bad_scaling.yaml"), RR_EPARSE, 5, "tyre.scaling.LXYZ", "bad_scaling.yaml");
    check_bad(B("bad_size.yaml"), RR_ERANGE, 3, "render.size", "bad_size.yaml");
    check_bad(B("bad_vehicle_key.yaml"), RR_EPARSE, 3, "wheelbase", "bad_vehicle.yaml");
    check_bad(B("no_such_scene.yaml"), RR_ENOTFOUND, 0, "", "no_such_scene.yaml");
    /* an explicit key with a tab before ':' crashed Debian 12's libfyaml (SIGSEGV); refused
     * before libfyaml sees it, with its line */
    check_bad(B("explicit_key_tab.yaml"), RR_EPARSE, 3, "", "explicit_key_tab.yaml");
#undef B
    /* the message reads file:line: key: expected X, got Y */
    rr_scene sc;
    rr_diag d;
    char msg[1024];
    RR_CHECK(rr_scene_load(BAD("wrong_type.yaml"), NULL, 0, &sc, &d) == RR_EPARSE);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(ends_with(msg, "wrong_type.yaml:3: simulation.duration_s: expected a number in s, "
                                "got \"eight\""),
                 "%s", msg);
}

static void test_table_maneuver(void) {
    rr_scene sc;
    rr_diag d;
    int st = rr_scene_load(GOOD("table.yaml"), NULL, 0, &sc, &d);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(sc.maneuver.kind == RR_MAN_TABLE && sc.maneuver.n_table == 4);
    if (sc.maneuver.n_table == 4) {
        RR_CHECK_NEAR(sc.maneuver.table_t[2], 1.0, 0, 0);
        RR_CHECK_NEAR(sc.maneuver.table_swa[1], 90 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(sc.maneuver.table_swa[2], -90 * RR_DEG, 1e-15, 0);
        RR_CHECK_NEAR(rr_maneuver_eval(&sc.maneuver, 0.25), 45 * RR_DEG, 1e-12, 0);
    }
    RR_CHECK(ends_with(sc.table_path, "tests/data/good/steer.csv"));
    rr_scene_free(&sc);
    RR_CHECK(sc.maneuver.table_t == NULL);
    /* type table without a file */
    const char *ov[] = {"maneuver.type=table"};
    RR_CHECK(rr_scene_load(GOOD("fishhook.yaml"), ov, 1, &sc, &d) == RR_EPARSE);
    RR_CHECK(!strcmp(d.key, "maneuver.table"));
}

/* every documented default is what a scene without the key gets */
static void test_documented_defaults(void) {
    rr_scene sc;
    rr_diag d;
    RR_CHECK(rr_scene_load(GOOD("minimal.yaml"), NULL, 0, &sc, &d) == RR_OK);
    int n;
    const rr_scene_key *k = rr_scene_keys(&n);
    int checked = 0;
    for (int i = 0; i < n; i++) {
        char *end = NULL;
        double want = strtod(k[i].deflt, &end);
        if (end == k[i].deflt || *end)
            continue;
        const char *p = (const char *)&sc + k[i].off;
        double got;
        double scale = k[i].scale != 0 ? k[i].scale : 1.0;
        if (k[i].type == RR_KT_NUM || k[i].type == RR_KT_NUM4)
            got = *(const double *)p / scale;
        else if (k[i].type == RR_KT_INT || k[i].type == RR_KT_ENUM)
            got = *(const int *)p;
        else
            continue;
        if (!strcmp(k[i].key, "vehicle.tyre_radius")) /* 0 = the front .tir's radius */
            RR_CHECK_NEAR(got, sc.model.veh.tyre[0].UNLOADED_RADIUS, 1e-12, 0);
        else if (!strcmp(k[i].key, "speed_mps"))
            RR_CHECK_NEAR(got, want, 1e-4, 0); /* documented rounded */
        else
            RR_CHECK_MSG(fabs(got - want) <= 1e-12 * fabs(want), "%s: default %.17g, documented %s",
                         k[i].key, got, k[i].deflt);
        checked++;
    }
    RR_CHECK(checked > 40);
    /* enum and bool defaults */
    RR_CHECK(sc.model.opts.kind == RR_MODEL_9DOF && sc.maneuver.kind == RR_MAN_FISHHOOK);
    RR_CHECK(sc.model.opts.aligning_moment == 1 && sc.render.shadows == 1);
    RR_CHECK(!strcmp(sc.render.camera, "chase") && !strcmp(sc.render.inset_camera, "auto"));
    RR_CHECK(sc.render.width == 1280 && sc.render.height == 720 && sc.render.angles_deg == 1);
    RR_CHECK(!strcmp(sc.name, "minimal") && sc.vehicle_path[0] == '\0');
    rr_scene_free(&sc);
}

static void test_doc_up_to_date(void) {
    char *gen = rr_test_generated_doc("docs/scene-format.md", rr_scene_doc_write, "test_scene");
    if (!gen)
        return;
    /* every key of the table is in the doc */
    int n;
    const rr_scene_key *k = rr_scene_keys(&n);
    for (int i = 0; i < n; i++) {
        char pat[128];
        snprintf(pat, sizeof pat, "| `%s` |", k[i].key);
        RR_CHECK_MSG(strstr(gen, pat) != NULL, "%s not documented", k[i].key);
    }
    free(gen);
}

static json_object *get(json_object *o, const char *path) {
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *tok = strtok(buf, "."); tok && o; tok = strtok(NULL, ".")) {
        json_object *next = NULL;
        if (!json_object_object_get_ex(o, tok, &next))
            return NULL;
        o = next;
    }
    return o;
}

static int has_null(json_object *o, const char *path) {
    char buf[256], *dot;
    snprintf(buf, sizeof buf, "%s", path);
    dot = strrchr(buf, '.');
    json_object *parent = o, *v = NULL;
    if (dot) {
        *dot = '\0';
        parent = get(o, buf);
    }
    return parent && json_object_object_get_ex(parent, dot ? dot + 1 : buf, &v) && v == NULL;
}

static void test_summary(void) {
    rr_scene sc;
    rr_diag d;
    const char *ov[] = {"tyre.scaling.LFZO=1.2"};
    RR_CHECK(rr_scene_load(GOOD("fishhook.yaml"), ov, 1, &sc, &d) == RR_OK);
    rr_run_result *res = calloc(1, sizeof *res);
    rr_metrics *mt = &res->metrics;
    mt->ssf = 1.25;
    mt->rcf_static = 7.3575;
    mt->min_rcf = 1.5;
    mt->t_min_rcf = 2.25;
    mt->t_rcf_negative = NAN;
    mt->t_spinout = NAN;
    mt->t_first_lift = 1.125;
    mt->t_two_wheel_lift = NAN;
    mt->max_gap[1] = 0.03;
    mt->n_events = 2;
    mt->events[0] = (rr_event){RR_EV_WHEEL_LIFT, 1, 1.125, 1.5, 0.03};
    mt->events[1] = (rr_event){RR_EV_TWO_WHEEL_LIFT, -1, 3.0, INFINITY, 0.06};
    mt->n_cycles = 1;
    mt->cycles[0] = (rr_cycle_stats){1, 0.0, 2.5, 1.5, 6.0, 0.02, 0.1, 2.0, NAN, 0};
    res->status = RR_OK;
    res->t_end = 8;
    res->n_steps = 8000;
    res->n_derivs = 32000;
    char path[600];
    const char *bd = getenv("RR_BUILD_DIR");
    snprintf(path, sizeof path, "%s/test_scene_summary.%ld.json", bd ? bd : "/tmp", (long)getpid());
    RR_CHECK(rr_summary_write(path, &sc, res, &d) == RR_OK);
    json_object *j = json_object_from_file(path);
    RR_CHECK(j != NULL);
    if (j) {
        RR_CHECK(!strcmp(json_object_get_string(get(j, "program.name")), "rollreplay"));
        RR_CHECK(!strcmp(json_object_get_string(get(j, "program.version")), rr_version()));
        char hex[65];
        RR_CHECK(rr_file_sha256(sc.path, hex, NULL) == RR_OK);
        RR_CHECK(!strcmp(json_object_get_string(get(j, "scene.sha256")), hex));
        RR_CHECK(!strcmp(json_object_get_string(get(j, "scene.name")), "test/fishhook_9dof"));
        RR_CHECK(strlen(json_object_get_string(get(j, "vehicle.sha256"))) == 64);
        RR_CHECK(strlen(json_object_get_string(get(j, "tyre.sha256"))) == 64);
        RR_CHECK_NEAR(json_object_get_double(get(j, "vehicle.ms")), 1350, 0, 0);
        RR_CHECK_NEAR(json_object_get_double(get(j, "vehicle.hra")), 0.3, 0, 0);
        RR_CHECK_NEAR(json_object_get_double(get(j, "tyre.scaling.LFZO")), 1.2, 0, 0);
        RR_CHECK(json_object_get_int(get(j, "tyre.fittyp")) == sc.model.veh.tyre[0].fittyp);
        RR_CHECK(!strcmp(json_object_get_string(get(j, "model.type")), "9dof"));
        RR_CHECK(!strcmp(json_object_get_string(get(j, "maneuver.type")), "fishhook"));
        RR_CHECK_NEAR(json_object_get_double(get(j, "maneuver.amplitude_rad")), 270 * RR_DEG, 0,
                      0);                                                     /* lossless */
        RR_CHECK(json_object_get_double(get(j, "speed_mps")) == sc.model.u0); /* lossless */
        RR_CHECK_NEAR(sc.model.u0, 75 / 3.6, 1e-14, 0);
        RR_CHECK(!strcmp(json_object_get_string(get(j, "simulation.status")), "ok"));
        RR_CHECK(has_null(j, "simulation.error"));
        RR_CHECK(json_object_get_int(get(j, "simulation.steps")) == 8000);
        RR_CHECK(json_object_get_int(get(j, "simulation.derivative_evaluations")) == 32000);
        RR_CHECK_NEAR(json_object_get_double(get(j, "metrics.rcf_static")), 7.3575, 0, 0);
        RR_CHECK(has_null(j, "metrics.t_rcf_below_zero_s"));
        RR_CHECK(has_null(j, "metrics.t_spinout_s"));
        RR_CHECK_NEAR(json_object_get_double(get(j, "metrics.t_first_lift_s")), 1.125, 0, 0);
        json_object *gap = get(j, "metrics.max_gap_m");
        RR_CHECK(gap && json_object_array_length(gap) == 4);
        if (gap)
            RR_CHECK_NEAR(json_object_get_double(json_object_array_get_idx(gap, 1)), 0.03, 0, 0);
        json_object *ev = get(j, "events");
        RR_CHECK(ev && json_object_array_length(ev) == 2);
        if (ev && json_object_array_length(ev) == 2) {
            json_object *e0 = json_object_array_get_idx(ev, 0),
                        *e1 = json_object_array_get_idx(ev, 1);
            RR_CHECK(!strcmp(json_object_get_string(get(e0, "kind")), "wheel_lift"));
            RR_CHECK(json_object_get_int(get(e0, "wheel")) == 2); /* 1-based */
            RR_CHECK(has_null(e0, "side") && !get(e0, "open"));
            RR_CHECK(!strcmp(json_object_get_string(get(e1, "kind")), "two_wheel_lift"));
            RR_CHECK(!strcmp(json_object_get_string(get(e1, "side")), "right"));
            RR_CHECK(has_null(e1, "t_end_s") && json_object_get_boolean(get(e1, "open")));
            RR_CHECK(has_null(e1, "wheel"));
        }
        json_object *cy = get(j, "cycles");
        RR_CHECK(cy && json_object_array_length(cy) == 1);
        if (cy && json_object_array_length(cy) == 1) {
            json_object *c0 = json_object_array_get_idx(cy, 0);
            RR_CHECK(json_object_get_int(get(c0, "index")) == 1);
            RR_CHECK(has_null(c0, "lag_s"));
            RR_CHECK_NEAR(json_object_get_double(get(c0, "max_abs_phidd_radps2")), 2.0, 0, 0);
        }
        json_object_put(j);
    }
    /* deterministic: the same input writes the same bytes */
    char path2[640];
    snprintf(path2, sizeof path2, "%s.2", path);
    RR_CHECK(rr_summary_write(path2, &sc, res, &d) == RR_OK);
    FILE *a = fopen(path, "rb"), *b = fopen(path2, "rb");
    int same = a && b;
    while (same) {
        int ca = fgetc(a), cb = fgetc(b);
        same = ca == cb;
        if (ca == EOF)
            break;
    }
    RR_CHECK(same);
    if (a)
        fclose(a);
    if (b)
        fclose(b);
    unlink(path);
    unlink(path2);
    free(res);
    rr_scene_free(&sc);
}

int main(void) {
    RR_RUN(test_default_vehicle);
    RR_RUN(test_mapping_scene);
    RR_RUN(test_overrides);
    RR_RUN(test_bad_overrides);
    RR_RUN(test_bad_files);
    RR_RUN(test_table_maneuver);
    RR_RUN(test_documented_defaults);
    RR_RUN(test_doc_up_to_date);
    RR_RUN(test_summary);
    return RR_TEST_RESULT();
}
