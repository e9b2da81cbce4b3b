/* io_scene.c - scene files (YAML via libfyaml's document API) into an rr_scene.
 *
 * One table of keys (io_scene_keys.h) drives everything: the file is flattened into a list of
 * (key, scalar text, file, line) assignments, checked against the table (unknown keys, wrong node
 * kinds), then applied in order: vehicle file, scene file, --set overrides. Each value is parsed
 * and range-checked by its table entry, so a bad value names its file, line and key. After that
 * come the checks across keys (output_dt a multiple of dt, ...), rr_vehicle_check,
 * rr_maneuver_check, the .tir loading (rr_tir_load) with scaling overrides, and the steering
 * table CSV (libcsv). On failure sc is freed and zeroed. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <csv.h>
#include <libfyaml.h>

#include "io_import.h"
#include "io_scene_files.h"
#include "io_scene_keys.h"
#include "io_yaml.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_scene.h"

_Static_assert(sizeof(rr_model_kind) == sizeof(int), "enum fields are stored as int");
_Static_assert(sizeof(rr_maneuver_kind) == sizeof(int), "enum fields are stored as int");
_Static_assert(sizeof(rr_integrator) == sizeof(int), "enum fields are stored as int");
_Static_assert(sizeof(rr_after_rollover) == sizeof(int), "enum fields are stored as int");

/* ---------------------------------------------------------------- the key table */
static const rr_kenum e_model[] = {{"9dof", RR_MODEL_9DOF}, {"3dof", RR_MODEL_3DOF}, {NULL, 0}};
static const rr_kenum e_load[] = {
    {"roll_axis", RR_LOAD_ROLL_AXIS}, {"paper", RR_LOAD_PAPER}, {NULL, 0}};
static const rr_kenum e_slip[] = {{"paper", RR_SLIP_PAPER}, {"atan2", RR_SLIP_ATAN2}, {NULL, 0}};
static const rr_kenum e_man[] = {{"fishhook", RR_MAN_FISHHOOK},
                                 {"sine", RR_MAN_SINE},
                                 {"sine_dwell", RR_MAN_SINE_DWELL},
                                 {"step", RR_MAN_STEP},
                                 {"table", RR_MAN_TABLE},
                                 {"none", RR_MAN_NONE},
                                 {NULL, 0}};
static const rr_kenum e_after[] = {{"stop", RR_AFTER_STOP}, {"tip", RR_AFTER_TIP}, {NULL, 0}};
static const rr_kenum e_dir[] = {{"left", 1}, {"right", -1}, {NULL, 0}};
static const rr_kenum e_int[] = {{"rk4", RR_INT_RK4}, {"dopri5", RR_INT_DOPRI5}, {NULL, 0}};
static const rr_kenum e_cam[] = {{"chase", 0},     {"side", 0},  {"top", 0},
                                 {"trackside", 0}, {"orbit", 0}, {NULL, 0}};
static const rr_kenum e_inset[] = {{"auto", 0},      {"chase", 0}, {"side", 0}, {"top", 0},
                                   {"trackside", 0}, {"orbit", 0}, {"none", 0}, {NULL, 0}};
static const rr_kenum e_msaa[] = {{"0", 0}, {"2", 2}, {"4", 4}, {NULL, 0}};
static const rr_kenum e_angles[] = {{"deg", 1}, {"rad", 0}, {NULL, 0}};
static const rr_kenum e_place[] = {{"fit", 0}, {"own", 1}, {NULL, 0}};
static const rr_kenum e_munits[] = {{"m", 0}, {"mm", 0}, {"cm", 0}, {"in", 0}, {NULL, 0}};

#define OFF(m) offsetof(rr_scene, m)
#define SZ(m) sizeof(((rr_scene *)0)->m)
#define V(m) OFF(model.veh.m)
#define GT0 RR_KR_GT, 0, 0
#define GE0 RR_KR_GE, 0, 0
#define ANY RR_KR_NONE, 0, 0
#define SIM RR_KR_NONE, 0, 0 /* the simulator's vehicle limits (key_range) */

static const rr_scene_key keys[] = {
    /* top level */
    {"name", RR_KT_NAME, OFF(name), SZ(name), 0, ANY, NULL, "", "file stem",
     "Scene name, used for the default output directory `out/NAME`. Characters A-Z a-z 0-9 _ . / "
     "-, no `..`, no leading `/`."},
    {"description", RR_KT_STR, OFF(description), SZ(description), 0, ANY, NULL, "", "\"\"",
     "Free text."},
    {"speed_kmh", RR_KT_NUM, OFF(model.u0), 0, 1.0 / 3.6, RR_KR_GT | RR_KR_LE, 0, 1000, NULL,
     "km/h", "75", "Constant forward speed. Give speed_kmh or speed_mps, not both."},
    {"speed_mps", RR_KT_NUM, OFF(model.u0), 0, 1.0, RR_KR_GT | RR_KR_LE, 0, 300, NULL, "m/s",
     "20.8333", "Constant forward speed in m/s (instead of speed_kmh)."},
    /* vehicle */
    {"vehicle.file", RR_KT_PATH, OFF(vehicle_path), SZ(vehicle_path), 0, ANY, NULL, "", "none",
     "Vehicle file (relative to the scene file). `vehicle: FILE` is short for "
     "`vehicle: {file: FILE}`. Without it the paper's Table A1 vehicle is used. Any vehicle key "
     "below may also be given in the scene's vehicle mapping, where it wins over the file."},
    {"vehicle.name", RR_KT_STR, V(name), SZ(model.veh.name), 0, ANY, NULL, "", "paper-table-a1",
     "Vehicle name."},
    {"vehicle.ms", RR_KT_NUM, V(ms), 0, 1, SIM, NULL, "kg", "1350", "Sprung mass."},
    {"vehicle.mu", RR_KT_NUM4, V(mu), 0, 1, SIM, NULL, "kg", "42",
     "Unsprung mass per wheel: a number or a list of 4 (LF, RF, LR, RR)."},
    {"vehicle.Ixx", RR_KT_NUM, V(Ixx), 0, 1, SIM, NULL, "kg m^2", "380",
     "Sprung-mass roll inertia about its CG (Ixx_s)."},
    {"vehicle.Iyy", RR_KT_NUM, V(Iyy), 0, 1, SIM, NULL, "kg m^2", "1000",
     "Sprung-mass pitch inertia about its CG (Iyy_s)."},
    {"vehicle.Izz", RR_KT_NUM, V(Izz), 0, 1, SIM, NULL, "kg m^2", "2240",
     "Sprung-mass yaw inertia about its CG."},
    {"vehicle.Ixz", RR_KT_NUM, V(Ixz), 0, 1, SIM, NULL, "kg m^2", "0",
     "Sprung-mass product of inertia."},
    {"vehicle.Izz_u", RR_KT_NUM, V(Izz_u), 0, 1, SIM, NULL, "kg m^2", "1",
     "Yaw inertia of one unsprung mass about its own CG."},
    {"vehicle.a", RR_KT_NUM, V(a), 0, 1, SIM, NULL, "m", "1.253", "Sprung CG to front axle."},
    {"vehicle.b", RR_KT_NUM, V(b), 0, 1, SIM, NULL, "m", "1.508", "Sprung CG to rear axle."},
    {"vehicle.tf", RR_KT_NUM, V(tf), 0, 1, SIM, NULL, "m", "0.75", "Half track, front."},
    {"vehicle.tr", RR_KT_NUM, V(tr), 0, 1, SIM, NULL, "m", "0.75", "Half track, rear."},
    {"vehicle.hs", RR_KT_NUM, V(hs), 0, 1, SIM, NULL, "m", "0.3",
     "Sprung CG height above the roll axis."},
    {"vehicle.hra", RR_KT_NUM, V(hra), 0, 1, SIM, NULL, "m", "0.3",
     "Roll axis height above the ground."},
    {"vehicle.ks", RR_KT_NUM4, V(ks), 0, 1, SIM, NULL, "N/m", "20000",
     "Suspension stiffness per wheel: a number or a list of 4."},
    {"vehicle.cs", RR_KT_NUM4, V(cs), 0, 1, SIM, NULL, "N s/m", "1500",
     "Suspension damping per wheel: a number or a list of 4."},
    {"vehicle.ks_scale", RR_KT_NUM, V(ks_scale), 0, 1, SIM, NULL, "", "1",
     "Multiplier on ks (paper section 4: 0.6, 1.0, 1.4)."},
    {"vehicle.cs_scale", RR_KT_NUM, V(cs_scale), 0, 1, SIM, NULL, "", "1", "Multiplier on cs."},
    {"vehicle.kt", RR_KT_NUM, V(kt), 0, 1, GE0, NULL, "N/m", "200000",
     "Tyre vertical stiffness; wins over the .tir VERTICAL_STIFFNESS; 0 takes the .tir value."},
    {"vehicle.steer_ratio", RR_KT_NUM, V(steer_ratio), 0, 1, SIM, NULL, "", "20",
     "Hand-wheel angle / road-wheel angle."},
    {"vehicle.c_delta_phi", RR_KT_NUM, V(c_delta_phi), 0, 1, SIM, NULL, "rad/rad", "0.07",
     "Rear roll steer: delta_r = c_delta_phi * phi."},
    {"vehicle.c_gamma", RR_KT_NUM, V(c_gamma), 0, 1, SIM, NULL, "rad/rad", "0.8",
     "Roll camber: gamma = c_gamma * phi (road-referenced)."},
    {"vehicle.tyre_radius", RR_KT_NUM, V(tyre_radius), 0, 1, GE0, NULL, "m", "0",
     "Unloaded tyre radius; 0 takes UNLOADED_RADIUS from the front .tir."},
    {"vehicle.body_width", RR_KT_NUM, V(body_width), 0, 1, GE0, NULL, "m", "0",
     "Body width, side to side (the tip-over continuation's side, docs/rollover.md); 0 takes the "
     "shipped body's 1.75 m scaled with the wheelbase (a + b) / 2.761 m, as the renderer draws "
     "it."},
    {"vehicle.body_height", RR_KT_NUM, V(body_height), 0, 1, GE0, NULL, "m", "0",
     "Body top above the road at rest; 0 takes the shipped body's 0.14 + 1.31 (a + b) / 2.761 m."},
    /* tyre */
    {"tyre.file", RR_KT_PATH, OFF(tyre_path), SZ(tyre_path), 0, ANY, NULL, "", "required",
     "Front (and by default rear) .tir property file, relative to the scene file. `tyre: FILE` "
     "is short for `tyre: {file: FILE}`."},
    {"tyre.rear_file", RR_KT_PATH, OFF(tyre_path_rear), SZ(tyre_path_rear), 0, ANY, NULL, "",
     "same as file", "Rear-axle .tir file."},
    {"tyre.scaling", RR_KT_SCALING, 0, 0, 0, ANY, NULL, "", "none",
     "Mapping of Magic Formula coefficient names (any rr_tyre_param_set accepts: LFZO, LMUY, "
     "LKY, ..., PDY1, ...) to values, applied to both axles after loading. In --set: "
     "tyre.scaling.LFZO=1.2."},
    /* model */
    {"model.type", RR_KT_ENUM, OFF(model.opts.kind), 0, 0, ANY, e_model, "", "9dof",
     "Vehicle model: 9-DOF (paper section 2) or 3-DOF Segel roll-yaw model."},
    {"model.frozen_unsprung", RR_KT_BOOL, OFF(model.opts.frozen_unsprung), 0, 0, ANY, NULL, "",
     "false", "9-DOF: hold the unsprung masses at rest (paper figs. 10-11, 16-17)."},
    {"model.load_path", RR_KT_ENUM, OFF(model.opts.load_path), 0, 0, ANY, e_load, "", "roll_axis",
     "How tyre lateral forces load the wheels (SPEC 3)."},
    {"model.slip", RR_KT_ENUM, OFF(model.opts.slip), 0, 0, ANY, e_slip, "", "paper",
     "Slip angle formula: paper eqs. 26-27 or per-wheel atan2."},
    {"model.aligning_moment", RR_KT_BOOL, OFF(model.opts.aligning_moment), 0, 0, ANY, NULL, "",
     "true", "Include the tyre aligning moment in the yaw equation."},
    {"model.spinout_beta_deg", RR_KT_NUM, OFF(model.opts.spinout_beta), 0, RR_DEG,
     RR_KR_GT | RR_KR_LE, 0, 90, NULL, "deg", "15",
     "Body slip angle beyond which the vehicle has spun out."},
    {"model.stop_at_spinout", RR_KT_BOOL, OFF(model.opts.stop_at_spinout), 0, 0, ANY, NULL, "",
     "false", "End the run at spin-out instead of integrating on."},
    {"model.after_rollover", RR_KT_ENUM, OFF(model.opts.after_rollover), 0, 0, ANY, e_after, "",
     "stop",
     "What follows the tip-over, where the 9-DOF model stops being valid (docs/rollover.md): "
     "stop ends the run there; tip continues for the picture with the roll-plane rigid body "
     "about the outer contact line until the body's side meets the road (rows with phase tip, "
     "then rest), excluded from the metrics."},
    /* maneuver */
    {"maneuver.type", RR_KT_ENUM, OFF(maneuver.kind), 0, 0, ANY, e_man, "", "fishhook",
     "Steering program (SPEC 4). Defaults of the other maneuver keys depend on it."},
    {"maneuver.start_s", RR_KT_NUM, OFF(maneuver.start_s), 0, 1, GE0, NULL, "s", "0",
     "Time the steering begins."},
    {"maneuver.amplitude_deg", RR_KT_NUM, OFF(maneuver.amplitude_rad), 0, RR_DEG,
     RR_KR_GE | RR_KR_LE, 0, 3600, NULL, "deg", "270", "Hand-wheel amplitude."},
    {"maneuver.rate_degps", RR_KT_NUM, OFF(maneuver.rate_radps), 0, RR_DEG, GT0, NULL, "deg/s",
     "720", "Hand-wheel ramp rate (fishhook, step)."},
    {"maneuver.dwell_s", RR_KT_NUM, OFF(maneuver.dwell_s), 0, 1, GE0, NULL, "s", "0.25",
     "Fishhook dwell T1; sine_dwell: the dwell (default 0.5 for that type)."},
    {"maneuver.hold_s", RR_KT_NUM, OFF(maneuver.hold_s), 0, 1, GE0, NULL, "s", "3",
     "Fishhook: hold after the countersteer."},
    {"maneuver.roll_rate_feedback", RR_KT_BOOL, OFF(maneuver.roll_rate_feedback), 0, 0, ANY, NULL,
     "", "false", "Fishhook: countersteer when the roll rate falls to feedback_roll_rate_degps."},
    {"maneuver.feedback_roll_rate_degps", RR_KT_NUM, OFF(maneuver.feedback_roll_rate_radps), 0,
     RR_DEG, GE0, NULL, "deg/s", "1.5", "Roll-rate threshold of the feedback fishhook."},
    {"maneuver.frequency_hz", RR_KT_NUM, OFF(maneuver.frequency_hz), 0, 1, RR_KR_GT | RR_KR_LE, 0,
     100, NULL, "Hz", "0.3", "Sine frequency; sine_dwell (default 0.7 for that type)."},
    {"maneuver.cycles", RR_KT_INT, OFF(maneuver.cycles), 0, 0, RR_KR_GE | RR_KR_LE, 1,
     RR_MAX_CYCLES, NULL, "", "3", "Sine: whole cycles."},
    {"maneuver.direction", RR_KT_ENUM, OFF(maneuver.direction), 0, 0, ANY, e_dir, "", "left",
     "Direction of the first steer."},
    {"maneuver.table", RR_KT_PATH, OFF(table_path), SZ(table_path), 0, ANY, NULL, "", "none",
     "type table: CSV file (relative to the scene) with header t_s,swa_deg or t_s,swa_rad, "
     "increasing t; linear between points, held after the last."},
    /* simulation */
    {"simulation.duration_s", RR_KT_NUM, OFF(sim.duration), 0, 1, RR_KR_GT | RR_KR_LE, 0, 3600,
     NULL, "s", "8", "Simulated time."},
    {"simulation.dt_s", RR_KT_NUM, OFF(sim.dt), 0, 1, RR_KR_GT | RR_KR_LE, 0, 0.1, NULL, "s",
     "0.001", "RK4 step; DOPRI5 initial and maximum step."},
    {"simulation.output_dt_s", RR_KT_NUM, OFF(sim.output_dt), 0, 1, RR_KR_GT | RR_KR_LE, 0, 10,
     NULL, "s", "0.01", "Trajectory sample interval; a whole multiple of dt_s for rk4."},
    {"simulation.integrator", RR_KT_ENUM, OFF(sim.integrator), 0, 0, ANY, e_int, "", "rk4",
     "Fixed-step RK4 or adaptive Dormand-Prince 5(4)."},
    {"simulation.rtol", RR_KT_NUM, OFF(sim.rtol), 0, 1, RR_KR_GE | RR_KR_LT, 1e-14, 1, NULL, "",
     "1e-08",
     "DOPRI5 relative tolerance. Below 1e-14 it asks for more digits than a double holds (about "
     "16): the step size control can never meet it."},
    {"simulation.atol", RR_KT_NUM, OFF(sim.atol), 0, 1, GT0, NULL, "", "1e-10",
     "DOPRI5 absolute tolerance."},
    /* render */
    {"render.camera", RR_KT_STRENUM, OFF(render.camera), SZ(render.camera), 0, ANY, e_cam, "",
     "chase", "Main camera."},
    {"render.inset_camera", RR_KT_STRENUM, OFF(render.inset_camera), SZ(render.inset_camera), 0,
     ANY, e_inset, "", "auto",
     "Picture-in-picture camera (auto: chase under a side main view, else side), or none. Frames "
     "narrower than 800 px have none."},
    {"render.size", RR_KT_SIZE, 0, 0, 0, ANY, NULL, "pixels", "1280x720",
     "Frame size WIDTHxHEIGHT, both even and >= 16, at most 8192."},
    {"render.fps", RR_KT_NUM, OFF(render.fps), 0, 1, RR_KR_GT | RR_KR_LE, 0, 1000, NULL, "1/s",
     "30", "Video frame rate."},
    {"render.slowmo", RR_KT_NUM, OFF(render.slowmo), 0, 1, RR_KR_GT | RR_KR_LE, 0, 1000, NULL, "",
     "1", "Slow-motion factor (2 = half speed)."},
    {"render.body_mesh", RR_KT_PATH, OFF(render.body_mesh), SZ(render.body_mesh), 0, ANY, NULL, "",
     "\"\"", "Body mesh (relative to the scene); \"\" = built-in asset."},
    {"render.wheel_mesh", RR_KT_PATH, OFF(render.wheel_mesh), SZ(render.wheel_mesh), 0, ANY, NULL,
     "", "\"\"", "Wheel mesh; \"\" = built-in asset."},
    {"render.mesh_axes", RR_KT_STR, OFF(render.mesh_axes), SZ(render.mesh_axes), 0, ANY, NULL, "",
     "\"\"", "Axes of the mesh files: gltf, iso, sae or up=+z,forward=+x; \"\" = guessed."},
    {"render.mesh_units", RR_KT_STRENUM, OFF(render.mesh_units), SZ(render.mesh_units), 0, ANY,
     e_munits, "", "m", "Unit of the mesh files with mesh_placement: own."},
    {"render.mesh_placement", RR_KT_ENUM, OFF(render.mesh_placement), 0, 0, ANY, e_place, "", "fit",
     "fit: scaled to the vehicle; own: as modelled (ground at the mesh's z = 0)."},
    {"render.mesh_max_triangles", RR_KT_INT, OFF(render.mesh_max_triangles), 0, 0, RR_KR_GE, 0, 0,
     NULL, "", "12000", "Body mesh triangle budget (meshoptimizer simplification); 0 = none."},
    {"render.body_color", RR_KT_STR, OFF(render.body_color), SZ(render.body_color), 0, ANY, NULL,
     "", "\"\"", "Paint of body parts without a colour: R,G,B in 0..1 or #rrggbb."},
    {"render.wheels", RR_KT_BOOL, OFF(render.wheels), 0, 0, ANY, NULL, "", "true",
     "Draw the wheels (false: a body mesh with its own)."},
    {"render.msaa", RR_KT_ENUM, OFF(render.msaa), 0, 0, ANY, e_msaa, "", "4",
     "Multisample anti-aliasing samples."},
    {"render.shadows", RR_KT_BOOL, OFF(render.shadows), 0, 0, ANY, NULL, "", "true",
     "Draw shadows."},
    {"render.png_level", RR_KT_INT, OFF(render.png_level), 0, 0, RR_KR_GE | RR_KR_LE, 0, 9, NULL,
     "", "1", "PNG level of the frames, 0..9 (1: run-length deflate, fastest; 2..9 zlib's)."},
    {"render.angles", RR_KT_ENUM, OFF(render.angles_deg), 0, 0, ANY, e_angles, "", "deg",
     "Angle units in the HUD, key frames and figures; recorded in the trajectory (`angles`)."},
};
#define NKEYS ((int)(sizeof keys / sizeof keys[0]))

static const char *const sections[] = {"vehicle",  "tyre",       "model",
                                       "maneuver", "simulation", "render"};
#define NSECTIONS ((int)(sizeof sections / sizeof sections[0]))

const rr_scene_key *rr_scene_keys(int *n) {
    if (n)
        *n = NKEYS;
    return keys;
}

const char *const *rr_scene_sections(int *n) {
    if (n)
        *n = NSECTIONS;
    return sections;
}

static int find_key(const char *full) {
    for (int i = 0; i < NKEYS; i++)
        if (strcmp(keys[i].key, full) == 0)
            return i;
    return -1;
}

/* Levenshtein distance of a and b (ASCII key paths, at most 63 bytes each are compared) */
static int edit_distance(const char *a, const char *b) {
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 63)
        la = 63;
    if (lb > 63)
        lb = 63;
    int prev[64], cur[64];
    for (int j = 0; j <= lb; j++)
        prev[j] = j;
    for (int i = 1; i <= la; i++) {
        cur[0] = i;
        for (int j = 1; j <= lb; j++) {
            int sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
            int del = prev[j] + 1, ins = cur[j - 1] + 1;
            cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
        memcpy(prev, cur, sizeof(int) * (size_t)(lb + 1));
    }
    return prev[lb];
}

/* "unknown key; did you mean vehicle.ms (sprung mass)?" for the nearest key of the table by
 * edit distance (at most 2, or a third of the name), else "unknown key" */
static void unknown_key_msg(const char *full, char *out, size_t n) {
    int best = -1, bd = 1 << 30;
    for (int i = 0; i < NKEYS; i++) {
        int dd = edit_distance(full, keys[i].key);
        if (dd < bd) {
            bd = dd;
            best = i;
        }
    }
    int lim = (int)strlen(full) / 3;
    if (lim < 2)
        lim = 2;
    if (best < 0 || bd > lim) {
        snprintf(out, n, "unknown key");
        return;
    }
    /* the key's description up to its first full stop, lower-case first letter */
    char doc[96];
    const char *dsc = keys[best].doc ? keys[best].doc : "";
    size_t dl = strcspn(dsc, ".:;(");
    while (dl > 0 && dsc[dl - 1] == ' ')
        dl--;
    if (dl >= sizeof doc)
        dl = sizeof doc - 1;
    memcpy(doc, dsc, dl);
    doc[dl] = '\0';
    if (doc[0] >= 'A' && doc[0] <= 'Z' && !(doc[1] >= 'A' && doc[1] <= 'Z'))
        doc[0] = (char)(doc[0] - 'A' + 'a');
    if (doc[0])
        snprintf(out, n, "unknown key; did you mean %s (%s)?", keys[best].key, doc);
    else
        snprintf(out, n, "unknown key; did you mean %s?", keys[best].key);
}

static int is_section(const char *full) {
    for (int i = 0; i < NSECTIONS; i++)
        if (strcmp(sections[i], full) == 0)
            return 1;
    return 0;
}

int rr_scene_key_check(const char *key, rr_diag *d) {
    RR_ASSERT(key);
    if (!strncmp(key, "tyre.scaling.", 13) && key[13])
        return RR_OK;
    int k = find_key(key);
    if (k >= 0 && keys[k].type != RR_KT_SCALING)
        return RR_OK;
    rr_diag_set(d, NULL, 0, key, is_section(key) ? "a key inside the section" : "a known scene key",
                NULL, "unknown key");
    return RR_EPARSE;
}

/* ---------------------------------------------------------------- assignments */
enum { SRC_VEHICLE = 0, SRC_SCENE = 1, SRC_SET = 2 };

typedef struct scalar {
    char *text;
    int plain;   /* unquoted YAML scalar */
    int is_null; /* plain ~, null or empty */
} scalar;

typedef struct assign {
    int k;         /* key index, or the scaling entry for tyre.scaling.* */
    char key[160]; /* as written in its source (for messages) */
    char sub[32];  /* tyre.scaling: the coefficient name */
    int is_seq, nitems;
    scalar v;        /* scalar value */
    scalar items[4]; /* sequence items (first 4 of nitems) */
    const char *file;
    int line;
    int src;
} assign;

typedef struct origin {
    const char *file;
    int line;
} origin;

typedef struct ctx {
    rr_scene *sc;
    rr_diag *d;
    char dir[512]; /* scene directory ("" = current) */
    assign *a;
    int n, cap;
    origin org[NKEYS];
    origin scale_org[RR_SCENE_MAX_OVERRIDES];
    char vehicle_file[512]; /* resolved vehicle file name for messages */
    int speed_seen_kmh, speed_seen_mps;
    char *text[2];      /* scene and vehicle file contents (libfyaml points into them) */
    rr_scene_files *fc; /* nullable: the file cache (then the texts are the cache's) */
} ctx;

static void free_scalar(scalar *s) {
    free(s->text);
    s->text = NULL;
}

static void free_assigns(ctx *c) {
    for (int i = 0; i < c->n; i++) {
        free_scalar(&c->a[i].v);
        for (int j = 0; j < 4; j++)
            free_scalar(&c->a[i].items[j]);
    }
    free(c->a);
    c->a = NULL;
    c->n = c->cap = 0;
}

static assign *new_assign(ctx *c) {
    if (c->n == c->cap) {
        int cap = c->cap ? 2 * c->cap : 64;
        assign *p = realloc(c->a, (size_t)cap * sizeof *p);
        if (!p)
            return NULL;
        c->a = p;
        c->cap = cap;
    }
    assign *a = &c->a[c->n++];
    memset(a, 0, sizeof *a);
    return a;
}

static int take_scalar(struct fy_node *n, scalar *s) {
    size_t len = 0;
    const char *t = n ? fy_node_get_scalar(n, &len) : NULL;
    s->text = malloc(len + 1);
    if (!s->text)
        return RR_ENOMEM;
    if (t)
        memcpy(s->text, t, len);
    s->text[len] = '\0';
    s->plain = !n || fy_node_get_style(n) == FYNS_PLAIN;
    s->is_null = io_yaml_is_null(n);
    return RR_OK;
}

static int raw_scalar(const char *text, scalar *s) {
    s->text = malloc(strlen(text) + 1);
    if (!s->text)
        return RR_ENOMEM;
    strcpy(s->text, text);
    s->plain = 1;
    s->is_null = 0;
    return RR_OK;
}

static int err(ctx *c, int st, const char *file, int line, const char *key, const char *expected,
               const char *found, const char *msg) {
    rr_diag_set(c->d, file, line, key, expected, found, msg ? "%s" : NULL, msg);
    return st;
}

/* records one leaf value (scalar or list) of key index k */
static int add_leaf(ctx *c, int k, const char *shown, const char *sub, struct fy_node *val,
                    const char *file, int line, int src) {
    const rr_scene_key *kd = &keys[k];
    if (val && fy_node_is_mapping(val))
        return err(c, RR_EPARSE, file, line, shown,
                   kd->type == RR_KT_NUM4 ? "a number or a list of 4 numbers" : "a scalar",
                   "a mapping", NULL);
    if (val && fy_node_is_sequence(val) && kd->type != RR_KT_NUM4)
        return err(c, RR_EPARSE, file, line, shown, "a scalar", "a list", NULL);
    assign *a = new_assign(c);
    if (!a)
        return RR_ENOMEM;
    a->k = k;
    snprintf(a->key, sizeof a->key, "%s", shown);
    if (sub)
        snprintf(a->sub, sizeof a->sub, "%s", sub);
    a->file = file;
    a->line = line;
    a->src = src;
    if (val && fy_node_is_sequence(val)) {
        a->is_seq = 1;
        a->nitems = fy_node_sequence_item_count(val);
        void *it = NULL;
        struct fy_node *item;
        int i = 0;
        while ((item = fy_node_sequence_iterate(val, &it)) && i < 4) {
            if (!fy_node_is_scalar(item))
                return err(c, RR_EPARSE, file, line, shown, "a list of 4 numbers",
                           "a list holding a collection", NULL);
            if (take_scalar(item, &a->items[i]) != RR_OK)
                return RR_ENOMEM;
            i++;
        }
        return RR_OK;
    }
    return take_scalar(val, &a->v);
}

/* flattens a mapping at prefix ("" = root) into assignments; unknown keys are errors */
static int flatten(ctx *c, struct fy_node *map, const char *prefix, size_t strip, const char *file,
                   int src) {
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it))) {
        struct fy_node *kn = fy_node_pair_key(p), *val = fy_node_pair_value(p);
        int line = src == SRC_SET ? 0 : io_yaml_line(kn, 0);
        if (!kn || !fy_node_is_scalar(kn))
            return err(c, RR_EPARSE, file, line, prefix, "a scalar key", io_yaml_kind(kn), NULL);
        scalar ks;
        if (take_scalar(kn, &ks) != RR_OK)
            return RR_ENOMEM;
        char full[160], shown[160];
        snprintf(full, sizeof full, "%s%s%s", prefix, prefix[0] ? "." : "", ks.text);
        snprintf(shown, sizeof shown, "%s", strlen(full) > strip ? full + strip : full);
        free_scalar(&ks);
        int vline = val && fy_node_is_scalar(val) && src != SRC_SET ? io_yaml_line(val, 0) : line;
        if (vline <= 0)
            vline = line;
        int st;
        if (!strcmp(full, "tyre.scaling")) {
            if (!val || !fy_node_is_mapping(val))
                return err(c, RR_EPARSE, file, line, shown, "a mapping NAME: value",
                           io_yaml_kind(val), NULL);
            void *it2 = NULL;
            struct fy_node_pair *p2;
            int k = find_key("tyre.scaling");
            while ((p2 = fy_node_mapping_iterate(val, &it2))) {
                struct fy_node *k2 = fy_node_pair_key(p2), *v2 = fy_node_pair_value(p2);
                scalar s2;
                if (!k2 || !fy_node_is_scalar(k2))
                    return err(c, RR_EPARSE, file, io_yaml_line(k2, 0), shown, "a coefficient name",
                               io_yaml_kind(k2), NULL);
                if (take_scalar(k2, &s2) != RR_OK)
                    return RR_ENOMEM;
                char shown2[200];
                snprintf(shown2, sizeof shown2, "%s.%s", shown, s2.text);
                st = add_leaf(c, k, shown2, s2.text, v2, file,
                              src == SRC_SET ? 0 : io_yaml_line(k2, 0), src);
                free_scalar(&s2);
                if (st)
                    return st;
            }
            continue;
        }
        if (!strcmp(full, "import") && src == SRC_SCENE) {
            /* the import map for trajectories from other tools (io_import.c) */
            if ((st = io_import_parse_node(val, file, &c->sc->import, c->d)))
                return st;
            continue;
        }
        int k = find_key(full);
        if (k >= 0 && !(src == SRC_VEHICLE && !strcmp(full, "vehicle.file"))) {
            if (!strcmp(full, "speed_kmh") || !strcmp(full, "speed_mps")) {
                int *mine = full[6] == 'k' ? &c->speed_seen_kmh : &c->speed_seen_mps;
                int other = full[6] == 'k' ? c->speed_seen_mps : c->speed_seen_kmh;
                if (src == SRC_SCENE && other)
                    return err(c, RR_EPARSE, file, line, shown,
                               "exactly one of speed_kmh and speed_mps", "both", NULL);
                *mine = 1;
            }
            if ((st = add_leaf(c, k, shown, NULL, val, file, vline, src)))
                return st;
            continue;
        }
        if (is_section(full) && !(src == SRC_VEHICLE)) {
            if (val && fy_node_is_mapping(val)) {
                if ((st = flatten(c, val, full, strip, file, src)))
                    return st;
                continue;
            }
            /* vehicle: FILE and tyre: FILE */
            if ((!strcmp(full, "vehicle") || !strcmp(full, "tyre")) && val &&
                fy_node_is_scalar(val)) {
                /* full is "vehicle" or "tyre" here */
                const char *fk = !strcmp(full, "vehicle") ? "vehicle.file" : "tyre.file";
                if ((st = add_leaf(c, find_key(fk), shown, NULL, val, file, vline, src)))
                    return st;
                continue;
            }
            return err(c, RR_EPARSE, file, line, shown, "a mapping", io_yaml_kind(val), NULL);
        }
        char msg[200];
        unknown_key_msg(full, msg, sizeof msg);
        return err(c, RR_EPARSE, file, line, shown, "a known key", NULL, msg);
    }
    return RR_OK;
}

/* The dotted key path a YAML syntax error lies in ("maneuver.amplitude_deg"): libfyaml's event
 * parser replays the (UTF-8 checked) text up to the error, keeping the stack of mapping keys. ""
 * when the error is at the top level. */
static void syntax_error_key(const char *text, size_t len, char *out, size_t n) {
    out[0] = '\0';
    struct fy_parse_cfg cfg;
    struct fy_diag *diag = io_yaml_quiet(&cfg);
    if (!diag)
        return;
    struct fy_parser *fyp = fy_parser_create(&cfg);
    enum { DEPTH = 16 };
    char key[DEPTH][64];
    int is_map[DEPTH], want_key[DEPTH], depth = 0;
    if (fyp && fy_parser_set_string(fyp, text, len) == 0) {
        struct fy_event *ev;
        while ((ev = fy_parser_parse(fyp)) != NULL) {
            int t = ev->type, container = t == FYET_MAPPING_START || t == FYET_SEQUENCE_START;
            /* a value (scalar or container) in a mapping completes its key */
            if ((t == FYET_SCALAR || t == FYET_ALIAS || container) && depth > 0 &&
                is_map[depth - 1]) {
                if (want_key[depth - 1] && t == FYET_SCALAR) {
                    /* plain keys only: libfyaml 0.7.12 leaks the text buffer of a quoted
                     * scalar it formats on this error path (fuzz input {, LSan);
                     * rollreplay's keys are plain */
                    const char *k = fy_token_scalar_style(ev->scalar.value) == FYSS_PLAIN
                                        ? fy_token_get_text0(ev->scalar.value)
                                        : NULL;
                    snprintf(key[depth - 1], sizeof key[0], "%s", k ? k : "");
                    want_key[depth - 1] = 0;
                    fy_parser_event_free(fyp, ev);
                    continue;
                }
                if (!container)
                    want_key[depth - 1] = 1;
            }
            if (container && depth < DEPTH) {
                is_map[depth] = t == FYET_MAPPING_START;
                want_key[depth] = 1;
                key[depth][0] = '\0';
                depth++;
            } else if ((t == FYET_MAPPING_END || t == FYET_SEQUENCE_END) && depth > 0) {
                depth--;
                if (depth > 0 && is_map[depth - 1])
                    want_key[depth - 1] = 1;
            }
            fy_parser_event_free(fyp, ev);
        }
        size_t k = 0;
        for (int i = 0; i < depth && k + 1 < n; i++) {
            if (!is_map[i] || !key[i][0] || want_key[i])
                continue; /* a key whose value is complete is not the one the error is in */
            int w = snprintf(out + k, n - k, "%s%s", k ? "." : "", key[i]);
            if (w < 0)
                break;
            k += (size_t)w;
        }
        if (k >= n)
            out[n - 1] = '\0';
    }
    if (fyp)
        fy_parser_destroy(fyp);
    fy_diag_destroy(diag);
}

/* ---------------------------------------------------------------- YAML documents */
/* Parses YAML text that rr_text_check has passed (libfyaml's directive scanner spins for ever
 * on a '%' line with a byte that is not UTF-8: it must never see such text). Errors are
 * collected, never printed; the first one becomes d with the file and line. A document built
 * with errors is refused (libfyaml may return a partial one). */
static int parse_yaml(ctx *c, const char *file, const char *text, size_t len,
                      struct fy_document **out) {
    rr_yaml_error e;
    int st = rr_yaml_build(text, len, out, &e);
    if (st != RR_EPARSE)
        return st;
    int line = e.line;
    if (!strcmp(file, "--set"))
        line = 0; /* a one-line value: the line says nothing */
    /* name the key the error is in, where there is one */
    char inkey[160] = "";
    if (strcmp(file, "--set") != 0 && e.from_libfyaml)
        syntax_error_key(text, len, inkey, sizeof inkey); /* never on text the guard refused */
    return err(c, RR_EPARSE, file, line, inkey[0] ? inkey : NULL, NULL, NULL,
               e.msg[0] ? e.msg : "YAML syntax error");
}

static int load_doc(ctx *c, const char *path, struct fy_document **out) {
    *out = NULL;
    const char *text = NULL;
    size_t len = 0;
    int st;
    if (c->fc) {
        st = io_files_yaml(c->fc, path, "a file", &text, &len, c->d);
    } else {
        char **slot = c->text[0] ? &c->text[1] : &c->text[0];
        st = io_yaml_read(path, "a file", slot, &len, c->d);
        text = *slot;
    }
    if (st != RR_OK)
        return st;
    struct fy_document *fyd = NULL;
    st = parse_yaml(c, path, text, len, &fyd);
    if (st == RR_OK && (st = io_yaml_root_mapping(fyd, path, c->d)) != RR_OK) {
        if (fyd)
            fy_document_destroy(fyd);
        fyd = NULL;
    }
    *out = fyd;
    return st;
}

/* What flattening a file gave (cached per file and kind of source in rr_scene_files): its
 * assignments, the speed keys it set and, for a scene, its import map. */
typedef struct flat {
    int n;
    assign *a;
    int kmh, mps;
    rr_import_map import;
} flat;

static void free_scalar_copy(scalar *s) { free(s->text); }

static void flat_free(void *p) {
    flat *f = p;
    if (!f)
        return;
    for (int i = 0; i < f->n; i++) {
        free_scalar_copy(&f->a[i].v);
        for (int j = 0; j < 4; j++)
            free_scalar_copy(&f->a[i].items[j]);
    }
    free(f->a);
    free(f);
}

static int copy_scalar(scalar *to, const scalar *from) {
    *to = *from;
    to->text = NULL;
    if (from->text && !(to->text = strdup(from->text)))
        return RR_ENOMEM;
    return RR_OK;
}

/* n assignments from src appended to c (or into a flat's array), texts copied, file set */
static int copy_assigns(assign *to, const assign *from, int n, const char *file) {
    for (int i = 0; i < n; i++) {
        to[i] = from[i];
        to[i].v.text = NULL;
        for (int j = 0; j < 4; j++)
            to[i].items[j].text = NULL;
        to[i].file = file;
        if (copy_scalar(&to[i].v, &from[i].v) != RR_OK)
            return RR_ENOMEM;
        for (int j = 0; j < 4; j++)
            if (copy_scalar(&to[i].items[j], &from[i].items[j]) != RR_OK)
                return RR_ENOMEM;
    }
    return RR_OK;
}

/* Parses and flattens the YAML file at path (also the name in messages) at prefix; through the
 * file cache, the second time a file is flattened its assignments are copied from the first
 * (same text, so the same assignments, lines and flags): no YAML parse per case of a sweep. */
static int flatten_file(ctx *c, const char *path, const char *prefix, size_t strip, int src) {
    if (c->fc) {
        const flat *f = io_files_flat(c->fc, path, src);
        if (f) {
            for (int i = 0; i < f->n; i++)
                if (!new_assign(c))
                    return RR_ENOMEM;
            int st = copy_assigns(&c->a[c->n - f->n], f->a, f->n, path);
            if (st != RR_OK)
                return st;
            c->speed_seen_kmh |= f->kmh;
            c->speed_seen_mps |= f->mps;
            if (src == SRC_SCENE)
                c->sc->import = f->import;
            return RR_OK;
        }
    }
    struct fy_document *doc = NULL;
    int n0 = c->n;
    int st = load_doc(c, path, &doc);
    if (st == RR_OK)
        st = flatten(c, fy_document_root(doc), prefix, strip, path, src);
    if (doc)
        fy_document_destroy(doc);
    if (st == RR_OK && c->fc) {
        flat *f = calloc(1, sizeof *f);
        int n = c->n - n0;
        if (f && (f->a = calloc((size_t)(n > 0 ? n : 1), sizeof *f->a)) &&
            copy_assigns(f->a, &c->a[n0], n, NULL) == RR_OK) {
            f->n = n;
            f->kmh = src == SRC_SCENE && c->speed_seen_kmh; /* the scene's, flattened first */
            f->mps = src == SRC_SCENE && c->speed_seen_mps;
            f->import = c->sc->import;
            io_files_flat_keep(c->fc, path, src, f, flat_free);
        } else if (f) {
            f->n = n; /* frees what was copied */
            flat_free(f);
        }
    }
    return st;
}

/* one --set key=value */
static int flatten_override(ctx *c, const char *ov) {
    const char *eq = strchr(ov, '=');
    char key[160];
    if (!eq || eq == ov || (size_t)(eq - ov) >= sizeof key)
        return err(c, RR_EPARSE, "--set", 0, ov, "key.path=value", ov, NULL);
    snprintf(key, sizeof key, "%.*s", (int)(eq - ov), ov);
    const char *val = eq + 1;
    int st = rr_text_check("--set", ov, strlen(ov), c->d);
    if (st != RR_OK) {
        if (c->d) {
            c->d->line = 0;
            snprintf(c->d->key, sizeof c->d->key, "%s", key);
        }
        return st;
    }
    /* a decimal number for a leaf key: the plain scalar YAML would give, without parsing it */
    if (rr_parse_is_decimal(val)) { /* YAML reads it as this number */
        int k = find_key(key);
        const char *sub = NULL;
        if (k < 0 && !strncmp(key, "tyre.scaling.", 13) && key[13]) {
            k = find_key("tyre.scaling");
            sub = key + 13;
        }
        if (k >= 0 && strcmp(key, "tyre.scaling") != 0) {
            assign *a = new_assign(c);
            if (!a)
                return RR_ENOMEM;
            a->k = k;
            snprintf(a->key, sizeof a->key, "%s", key);
            if (sub)
                snprintf(a->sub, sizeof a->sub, "%.31s", sub); /* as add_leaf truncates it */
            a->file = "--set";
            a->src = SRC_SET;
            return raw_scalar(val, &a->v);
        }
    }
    /* the value as a YAML node (quotes, lists); plain text for strings it does not parse as */
    struct fy_document *fyd = NULL;
    rr_diag yerr;
    rr_diag_clear(&yerr);
    rr_diag *keep = c->d;
    c->d = &yerr;
    int yst = val[0] ? parse_yaml(c, "--set", val, strlen(val), &fyd) : RR_OK;
    c->d = keep;
    struct fy_node *root = fyd ? fy_document_root(fyd) : NULL;
    int k = find_key(key);
    const char *sub = NULL;
    if (k < 0 && !strncmp(key, "tyre.scaling.", 13) && key[13]) {
        k = find_key("tyre.scaling");
        sub = key + 13;
    } else if (!strcmp(key, "tyre.scaling")) {
        k = -1;
    }
    if (k < 0 && is_section(key)) {
        if (root && fy_node_is_mapping(root)) {
            st = flatten(c, root, key, 0, "--set", SRC_SET);
        } else if (!strcmp(key, "vehicle") || !strcmp(key, "tyre")) {
            snprintf(key + strlen(key), sizeof key - strlen(key), ".file");
            k = find_key(key);
            goto leaf;
        } else {
            st = err(c, RR_EPARSE, "--set", 0, key, "a mapping", io_yaml_kind(root), NULL);
        }
        if (fyd)
            fy_document_destroy(fyd);
        return st;
    }
    if (k < 0) {
        if (fyd)
            fy_document_destroy(fyd);
        char msg[200];
        unknown_key_msg(key, msg, sizeof msg);
        return err(c, RR_EPARSE, "--set", 0, key, "a known key", NULL, msg);
    }
leaf:;
    rr_ktype t = keys[k].type;
    int stringy = t == RR_KT_STR || t == RR_KT_NAME || t == RR_KT_PATH || t == RR_KT_STRENUM ||
                  t == RR_KT_ENUM || t == RR_KT_SIZE;
    if (root && (fy_node_is_scalar(root) || fy_node_is_sequence(root))) {
        st = add_leaf(c, k, key, sub, root, "--set", 0, SRC_SET);
    } else if (stringy || !val[0]) {
        assign *a = new_assign(c);
        if (!a) {
            st = RR_ENOMEM;
        } else {
            a->k = k;
            snprintf(a->key, sizeof a->key, "%s", key);
            if (sub)
                snprintf(a->sub, sizeof a->sub, "%.31s", sub);
            a->file = "--set";
            a->src = SRC_SET;
            st = raw_scalar(val, &a->v);
        }
    } else {
        st = err(c, RR_EPARSE, "--set", 0, key, "a number or list",
                 root ? io_yaml_kind(root) : "text that is not valid YAML",
                 yst != RR_OK && yerr.msg[0] ? yerr.msg : NULL);
    }
    if (fyd)
        fy_document_destroy(fyd);
    return st;
}

/* ---------------------------------------------------------------- value parsing */
static void quote(char *buf, size_t n, const scalar *s) {
    if (s->is_null)
        snprintf(buf, n, "null");
    else
        snprintf(buf, n, "\"%.200s\"", s->text);
}

/* a plain scalar as a number: YAML's .nan / .inf spellings, else the whole text by strtod (the
 * range checks come later, with the key's limits). RR_OK or RR_EPARSE. */
static int parse_num(const scalar *s, double *out) {
    if (!s->plain || s->is_null)
        return RR_EPARSE;
    const char *t = s->text;
    if (!strcmp(t, ".nan") || !strcmp(t, ".NaN") || !strcmp(t, ".NAN")) {
        *out = NAN;
        return RR_OK;
    }
    int neg = t[0] == '-';
    const char *u = (t[0] == '-' || t[0] == '+') ? t + 1 : t;
    if (!strcmp(u, ".inf") || !strcmp(u, ".Inf") || !strcmp(u, ".INF")) {
        *out = neg ? -INFINITY : INFINITY;
        return RR_OK;
    }
    char *end = NULL;
    errno = 0;
    double v = strtod(t, &end);
    if (end == t || *end != '\0')
        return RR_EPARSE;
    *out = v;
    return RR_OK;
}

/* The range of a key. A vehicle key's comes from the simulator's one table of vehicle limits
 * (rr_vehicle_limit_find, rr_sim.h), so the loader, rr_vehicle_check and docs/scene-format.md
 * cannot disagree; only kt and tyre_radius keep the table's >= 0 here, their 0 meaning "from the
 * front .tir" (filled before the simulator's check). */
static void key_range(const rr_scene_key *kd, unsigned *r, double *lo, double *hi) {
    *r = kd->range;
    *lo = kd->lo;
    *hi = kd->hi;
    if (strncmp(kd->key, "vehicle.", 8) != 0 || (kd->type != RR_KT_NUM && kd->type != RR_KT_NUM4) ||
        !strcmp(kd->key, "vehicle.kt") || !strcmp(kd->key, "vehicle.tyre_radius"))
        return;
    const rr_vehicle_limit *l = rr_vehicle_limit_find(kd->key + 8);
    if (!l)
        return;
    *r = l->kind == RR_VLIM_POS ? RR_KR_GT : l->kind == RR_VLIM_NONNEG ? RR_KR_GE : RR_KR_NONE;
    *lo = 0.0;
    *hi = 0.0;
}

static int range_ok(const rr_scene_key *kd, double v, char *exp, size_t n) {
    unsigned r;
    double klo, khi;
    key_range(kd, &r, &klo, &khi);
    int ok = isfinite(v);
    ok = ok && (!(r & RR_KR_GT) || v > klo) && (!(r & RR_KR_GE) || v >= klo);
    ok = ok && (!(r & RR_KR_LE) || v <= khi) && (!(r & RR_KR_LT) || v < khi);
    if (!ok) {
        char lo[64] = "", hi[64] = "";
        if (r & (RR_KR_GT | RR_KR_GE))
            snprintf(lo, sizeof lo, "%s %g", (r & RR_KR_GT) ? ">" : ">=", klo);
        if (r & (RR_KR_LE | RR_KR_LT))
            snprintf(hi, sizeof hi, "%s %g", (r & RR_KR_LE) ? "<=" : "<", khi);
        snprintf(exp, n, "a finite number%s%s%s%s", lo[0] || hi[0] ? " " : "", lo,
                 lo[0] && hi[0] ? " and " : "", hi);
    }
    return ok;
}

static void resolve(const ctx *c, const char *rel, char *out, size_t n) {
    if (!rel[0] || rel[0] == '/' || !c->dir[0])
        snprintf(out, n, "%s", rel);
    else
        snprintf(out, n, "%s/%s", c->dir, rel);
}

static int name_ok(const char *s) {
    if (!s[0] || s[0] == '/' || strstr(s, ".."))
        return 0;
    for (const char *p = s; *p; p++) {
        char ch = *p;
        int ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
                 ch == '_' || ch == '.' || ch == '/' || ch == '-';
        if (!ok)
            return 0;
    }
    return 1;
}

static void enum_list(const rr_kenum *e, char *buf, size_t n) {
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; e[i].name && k < n; i++) {
        int w = snprintf(buf + k, n - k, "%s%s", i ? " | " : "one of ", e[i].name);
        if (w > 0)
            k += (size_t)w;
    }
}

/* applies one assignment to the scene */
static int apply(ctx *c, const assign *a) {
    const rr_scene_key *kd = &keys[a->k];
    char *base = (char *)c->sc;
    char found[256], exp[256];
    const scalar *s = &a->v;
    double v;
    quote(found, sizeof found, s);
    switch (kd->type) {
    case RR_KT_NUM: {
        double scale = kd->scale != 0 ? kd->scale : 1.0;
        if (parse_num(s, &v) != RR_OK) {
            snprintf(exp, sizeof exp, "a number%s%s", kd->unit[0] ? " in " : "", kd->unit);
            return err(c, RR_EPARSE, a->file, a->line, a->key, exp, found, NULL);
        }
        if (!range_ok(kd, v, exp, sizeof exp))
            return err(c, RR_ERANGE, a->file, a->line, a->key, exp, s->text, NULL);
        *(double *)(base + kd->off) = v * scale;
        break;
    }
    case RR_KT_NUM4: {
        double vals[4];
        if (a->is_seq) {
            if (a->nitems != 4) {
                snprintf(found, sizeof found, "a list of %d", a->nitems);
                return err(c, RR_EPARSE, a->file, a->line, a->key,
                           "a number or a list of 4 numbers", found, NULL);
            }
            for (int i = 0; i < 4; i++) {
                if (parse_num(&a->items[i], &vals[i]) != RR_OK) {
                    quote(found, sizeof found, &a->items[i]);
                    return err(c, RR_EPARSE, a->file, a->line, a->key, "a list of 4 numbers", found,
                               NULL);
                }
            }
        } else {
            if (parse_num(s, &vals[0]) != RR_OK)
                return err(c, RR_EPARSE, a->file, a->line, a->key,
                           "a number or a list of 4 numbers", found, NULL);
            vals[1] = vals[2] = vals[3] = vals[0];
        }
        for (int i = 0; i < 4; i++) {
            if (!range_ok(kd, vals[i], exp, sizeof exp)) {
                snprintf(found, sizeof found, "%g", vals[i]);
                return err(c, RR_ERANGE, a->file, a->line, a->key, exp, found, NULL);
            }
            ((double *)(base + kd->off))[i] = vals[i];
        }
        break;
    }
    case RR_KT_INT: {
        char *end = NULL;
        long iv = s->plain && !s->is_null ? strtol(s->text, &end, 10) : 0;
        if (!end || end == s->text || *end)
            return err(c, RR_EPARSE, a->file, a->line, a->key, "an integer", found, NULL);
        if (!range_ok(kd, (double)iv, exp, sizeof exp))
            return err(c, RR_ERANGE, a->file, a->line, a->key, exp, s->text, NULL);
        *(int *)(base + kd->off) = (int)iv;
        break;
    }
    case RR_KT_BOOL: {
        const char *t = s->text;
        int b;
        if (s->plain && (!strcmp(t, "true") || !strcmp(t, "True") || !strcmp(t, "TRUE")))
            b = 1;
        else if (s->plain && (!strcmp(t, "false") || !strcmp(t, "False") || !strcmp(t, "FALSE")))
            b = 0;
        else
            return err(c, RR_EPARSE, a->file, a->line, a->key, "true or false", found, NULL);
        *(int *)(base + kd->off) = b;
        break;
    }
    case RR_KT_ENUM:
    case RR_KT_STRENUM: {
        int i;
        for (i = 0; kd->enums[i].name; i++)
            if (!s->is_null && !strcmp(kd->enums[i].name, s->text))
                break;
        if (!kd->enums[i].name) {
            enum_list(kd->enums, exp, sizeof exp);
            return err(c, RR_EPARSE, a->file, a->line, a->key, exp, found, NULL);
        }
        if (kd->type == RR_KT_ENUM)
            *(int *)(base + kd->off) = kd->enums[i].value;
        else
            snprintf(base + kd->off, kd->size, "%s",
                     strcmp(kd->enums[i].name, "none") ? kd->enums[i].name : "");
        break;
    }
    case RR_KT_STR:
    case RR_KT_NAME:
    case RR_KT_PATH: {
        const char *t = s->is_null ? "" : s->text;
        char buf[1024];
        if (kd->type == RR_KT_PATH)
            resolve(c, t, buf, sizeof buf);
        else
            snprintf(buf, sizeof buf, "%s", t);
        if (strlen(buf) >= kd->size) {
            snprintf(exp, sizeof exp, "at most %zu characters", kd->size - 1);
            return err(c, RR_ERANGE, a->file, a->line, a->key, exp, found, NULL);
        }
        if (kd->type == RR_KT_NAME && !name_ok(buf))
            return err(c, RR_EPARSE, a->file, a->line, a->key,
                       "a name of A-Z a-z 0-9 _ . / - without \"..\" or a leading \"/\"", found,
                       NULL);
        snprintf(base + kd->off, kd->size, "%s", buf);
        break;
    }
    case RR_KT_SIZE: {
        int w = 0, h = 0;
        int ps = s->is_null ? RR_EPARSE : rr_parse_size(s->text, 16, 8192, &w, &h);
        if (ps == RR_EPARSE)
            return err(c, RR_EPARSE, a->file, a->line, a->key, "WIDTHxHEIGHT, e.g. 1280x720", found,
                       NULL);
        if (ps != RR_OK || (w & 1) || (h & 1))
            return err(c, RR_ERANGE, a->file, a->line, a->key,
                       "even width and height from 16 to 8192", s->text, NULL);
        c->sc->render.width = w;
        c->sc->render.height = h;
        break;
    }
    case RR_KT_SCALING: {
        if (parse_num(s, &v) != RR_OK)
            return err(c, RR_EPARSE, a->file, a->line, a->key, "a number", found, NULL);
        if (!isfinite(v))
            return err(c, RR_ERANGE, a->file, a->line, a->key, "a finite number", s->text, NULL);
        rr_scene *sc = c->sc;
        int i;
        for (i = 0; i < sc->n_tyre_overrides; i++)
            if (!strcmp(sc->tyre_overrides[i].key, a->sub))
                break;
        if (i == RR_SCENE_MAX_OVERRIDES)
            return err(c, RR_ERANGE, a->file, a->line, a->key, "at most 32 tyre overrides", NULL,
                       NULL);
        if (strlen(a->sub) >= sizeof sc->tyre_overrides[0].key)
            return err(c, RR_EPARSE, a->file, a->line, a->key, "a coefficient name", found, NULL);
        snprintf(sc->tyre_overrides[i].key, sizeof sc->tyre_overrides[i].key, "%s", a->sub);
        sc->tyre_overrides[i].value = v;
        c->scale_org[i].file = a->file;
        c->scale_org[i].line = a->line;
        if (i == sc->n_tyre_overrides)
            sc->n_tyre_overrides++;
        break;
    }
    }
    c->org[a->k].file = a->file;
    c->org[a->k].line = a->line;
    return RR_OK;
}

/* where a key was last set (file, line) for checks across keys; the scene file if not set */
static origin where(const ctx *c, const char *key) {
    int k = find_key(key);
    origin o = {c->sc->path, 0};
    if (k >= 0 && c->org[k].file)
        o = c->org[k];
    return o;
}

static int err_at(ctx *c, int st, const char *key, const char *expected, const char *found,
                  const char *msg) {
    origin o = where(c, key);
    return err(c, st, o.file, o.line, key, expected, found, msg);
}

/* ---------------------------------------------------------------- steering table CSV */
typedef struct table_reader {
    int line, field, header, col_t, col_swa, ncols;
    double swa_scale;
    double t, swa;
    int have_t, have_swa;
    double *tt, *ss;
    int n, cap;
    int status;
    char bad[128];
    char badcol[32];
} table_reader;

static void tab_field(void *s, size_t len, void *user) {
    table_reader *r = user;
    char buf[128];
    size_t n = len < sizeof buf - 1 ? len : sizeof buf - 1;
    if (s)
        memcpy(buf, s, n);
    buf[s ? n : 0] = '\0';
    int k = r->field++;
    if (r->status)
        return;
    if (r->header) {
        if (!strcmp(buf, "t_s"))
            r->col_t = k;
        else if (!strcmp(buf, "swa_deg")) {
            r->col_swa = k;
            r->swa_scale = RR_DEG;
        } else if (!strcmp(buf, "swa_rad")) {
            r->col_swa = k;
            r->swa_scale = 1.0;
        }
        return;
    }
    if (k != r->col_t && k != r->col_swa)
        return;
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end || !isfinite(v)) {
        r->status = RR_EPARSE;
        snprintf(r->bad, sizeof r->bad, "\"%.100s\"", buf);
        snprintf(r->badcol, sizeof r->badcol, "%s", k == r->col_t ? "t_s" : "swa");
        return;
    }
    if (k == r->col_t)
        r->t = v;
    else
        r->swa = v * r->swa_scale;
}

static void tab_record(int ch, void *user) {
    table_reader *r = user;
    (void)ch;
    r->field = 0;
    if (r->status)
        return;
    if (r->header) {
        r->header = 0;
        if (r->col_t < 0 || r->col_swa < 0) {
            r->status = RR_EPARSE;
            snprintf(r->bad, sizeof r->bad, "a header without t_s and swa_deg/swa_rad");
            snprintf(r->badcol, sizeof r->badcol, "header");
        }
        return;
    }
    if (r->n > 0 && !(r->t > r->tt[r->n - 1])) {
        r->status = RR_EPARSE;
        snprintf(r->bad, sizeof r->bad, "%g after %g", r->t, r->tt[r->n - 1]);
        snprintf(r->badcol, sizeof r->badcol, "t_s");
        return;
    }
    if (r->n == r->cap) {
        int cap = r->cap ? 2 * r->cap : 256;
        double *a = realloc(r->tt, (size_t)cap * sizeof *a);
        if (a)
            r->tt = a;
        double *b = a ? realloc(r->ss, (size_t)cap * sizeof *b) : NULL;
        if (b)
            r->ss = b;
        if (!a || !b) {
            r->status = RR_ENOMEM;
            return;
        }
        r->cap = cap;
    }
    r->tt[r->n] = r->t;
    r->ss[r->n] = r->swa;
    r->n++;
}

static int load_table(ctx *c) {
    rr_scene *sc = c->sc;
    const char *path = sc->table_path;
    if (!path[0])
        return err_at(c, RR_EPARSE, "maneuver.table", "a CSV file for maneuver type table", "none",
                      NULL);
    int ost = RR_EIO;
    rr_diag od;
    rr_diag_clear(&od);
    FILE *f = rr_fopen_regular(path, &ost, &od); /* a FIFO never blocks */
    if (!f) {
        origin o = where(c, "maneuver.table");
        char why[640];
        rr_diag_format(&od, why, sizeof why);
        rr_diag_set(c->d, o.file, o.line, "maneuver.table", NULL, NULL, "cannot open %s", why);
        return ost;
    }
    table_reader r;
    memset(&r, 0, sizeof r);
    r.header = 1;
    r.col_t = r.col_swa = -1;
    struct csv_parser csv;
    if (csv_init(&csv, CSV_APPEND_NULL) != 0) {
        fclose(f);
        return RR_ENOMEM;
    }
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    while (!r.status && (len = getline(&line, &cap, f)) >= 0) {
        r.line++;
        if (len == 0 || line[0] == '#' || line[0] == '\n' || line[0] == '\r')
            continue;
        csv_parse(&csv, line, (size_t)len, tab_field, tab_record, &r);
        if (!r.status && line[len - 1] != '\n')
            csv_fini(&csv, tab_field, tab_record, &r);
    }
    free(line);
    csv_free(&csv);
    fclose(f);
    if (!r.status && r.n < 1) {
        r.status = RR_EPARSE;
        snprintf(r.bad, sizeof r.bad, "no rows");
        snprintf(r.badcol, sizeof r.badcol, "t_s");
    }
    if (r.status) {
        free(r.tt);
        free(r.ss);
        if (r.status == RR_ENOMEM)
            return RR_ENOMEM;
        return err(c, RR_EPARSE, path, r.line, r.badcol, "increasing numeric t_s and swa", r.bad,
                   NULL);
    }
    sc->maneuver.n_table = r.n;
    sc->maneuver.table_t = r.tt;
    sc->maneuver.table_swa = r.ss;
    return RR_OK;
}

/* ---------------------------------------------------------------- tyres */
static int load_tyres(ctx *c) {
    rr_scene *sc = c->sc;
    rr_vehicle *veh = &sc->model.veh;
    if (!sc->tyre_path[0])
        return err(c, RR_EPARSE, sc->path, 0, "tyre", "a .tir file (tyre: FILE)", "none", NULL);
    const char *files[2] = {sc->tyre_path,
                            sc->tyre_path_rear[0] ? sc->tyre_path_rear : sc->tyre_path};
    const char *keyname[2] = {"tyre.file", sc->tyre_path_rear[0] ? "tyre.rear_file" : "tyre.file"};
    for (int ax = 0; ax < 2; ax++) {
        struct stat sb;
        if (stat(files[ax], &sb) != 0) {
            int e = errno;
            origin o = where(c, keyname[ax]);
            rr_diag_set(c->d, o.file, o.line, keyname[ax], "an existing .tir file", files[ax], "%s",
                        strerror(e));
            return e == ENOENT ? RR_ENOTFOUND : RR_EIO;
        }
        if (S_ISDIR(sb.st_mode))
            return err_at(c, RR_EIO, keyname[ax], "a .tir file", "a directory", files[ax]);
        if (ax == 1 && files[1] == files[0]) {
            veh->tyre[1] = veh->tyre[0];
            break;
        }
        int st = c->fc ? io_files_tir(c->fc, files[ax], &veh->tyre[ax], c->d)
                       : rr_tir_load(files[ax], &veh->tyre[ax], c->d);
        if (st != RR_OK)
            return st;
    }
    for (int i = 0; i < sc->n_tyre_overrides; i++) {
        for (int ax = 0; ax < 2; ax++) {
            if (rr_tyre_param_set(&veh->tyre[ax], sc->tyre_overrides[i].key,
                                  sc->tyre_overrides[i].value) != RR_OK) {
                char key[64];
                const char *nm = sc->tyre_overrides[i].key;
                snprintf(key, sizeof key, "tyre.scaling.%s", nm);
                /* a longitudinal coefficient (LMUX, LKX, LXAL, PDX1, QSX1, RBX1, ...) is a real
                 * name, just not one this pure-lateral model reads: say so */
                size_t nl = strlen(nm);
                int longi =
                    nl >= 3 && ((nm[0] == 'L' && (nm[nl - 1] == 'X' || !strcmp(nm, "LXAL"))) ||
                                (strchr("PQRS", nm[0]) && nm[2] == 'X'));
                if (longi) {
                    char msg[160];
                    snprintf(msg, sizeof msg,
                             "%s is a longitudinal coefficient; this model uses only lateral "
                             "ones (Fy, Mz)",
                             nm);
                    return err(c, RR_EPARSE, c->scale_org[i].file, c->scale_org[i].line, key,
                               "a lateral Magic Formula coefficient (LFZO, LMUY, LKY, PDY1, ...)",
                               nm, msg);
                }
                return err(c, RR_EPARSE, c->scale_org[i].file, c->scale_org[i].line, key,
                           "a Magic Formula coefficient name (LFZO, LMUY, PDY1, ...)", nm, NULL);
            }
        }
    }
    if (!(veh->kt > 0)) {
        if (!(veh->tyre[0].VERTICAL_STIFFNESS > 0))
            return err_at(c, RR_ERANGE, "vehicle.kt", "> 0 (the .tir has no VERTICAL_STIFFNESS)",
                          "0", NULL);
        veh->kt = veh->tyre[0].VERTICAL_STIFFNESS;
    }
    if (!(veh->tyre_radius > 0))
        veh->tyre_radius = veh->tyre[0].UNLOADED_RADIUS;
    return RR_OK;
}

/* ---------------------------------------------------------------- the loader */
static void defaults(rr_scene *sc) {
    rr_vehicle_default(&sc->model.veh);
    rr_model_opts_default(&sc->model.opts);
    sc->model.u0 = rr_meta_default_num(RR_META_u0); /* the paper's 75 km/h */
    rr_maneuver_default(&sc->maneuver, RR_MAN_FISHHOOK);
    rr_sim_opts_default(&sc->sim);
    snprintf(sc->render.camera, sizeof sc->render.camera, "chase");
    snprintf(sc->render.inset_camera, sizeof sc->render.inset_camera, "auto");
    sc->render.width = 1280;
    sc->render.height = 720;
    sc->render.fps = 30;
    sc->render.slowmo = 1.0;
    sc->render.msaa = 4;
    sc->render.shadows = 1;
    sc->render.png_level = 1;
    sc->render.angles_deg = 1;
    sc->render.mesh_max_triangles = 12000;
    sc->render.wheels = 1;
    snprintf(sc->render.mesh_units, sizeof sc->render.mesh_units, "m");
}

static int check_keys(ctx *c) {
    rr_scene *sc = c->sc;
    char found[64];
    /* output_dt a whole multiple of dt for the fixed-step integrator */
    if (sc->sim.integrator == RR_INT_RK4) {
        double r = sc->sim.output_dt / sc->sim.dt, rn = floor(r + 0.5);
        if (rn < 1 || fabs(r - rn) > 1e-9 * r) {
            snprintf(found, sizeof found, "%g / %g = %.6g", sc->sim.output_dt, sc->sim.dt, r);
            return err_at(c, RR_ERANGE, "simulation.output_dt_s", "a whole multiple of dt_s", found,
                          NULL);
        }
    }
    if (sc->sim.output_dt > sc->sim.duration) {
        snprintf(found, sizeof found, "%g > duration %g", sc->sim.output_dt, sc->sim.duration);
        return err_at(c, RR_ERANGE, "simulation.output_dt_s", "at most duration_s", found, NULL);
    }
    return RR_OK;
}

/* the simulator's own checks (after tyres and table are in), mapped back to the key's line */
static int check_sim(ctx *c) {
    rr_scene *sc = c->sc;
    rr_diag vd;
    rr_diag_clear(&vd);
    int st = rr_vehicle_check(&sc->model.veh, &vd);
    if (st != RR_OK) {
        char key[160], base[160];
        snprintf(key, sizeof key, "vehicle.%s", vd.key);
        snprintf(base, sizeof base, "%.*s", (int)strcspn(key, "["), key); /* "vehicle.mu[2]" */
        origin o = where(c, base);
        if (o.file == sc->path && c->vehicle_file[0] && !o.line)
            o.file = c->vehicle_file;
        rr_diag_set(c->d, o.file, o.line, key, vd.expected, vd.found, "%s", vd.msg);
        return st;
    }
    rr_diag_clear(&vd);
    if ((st = rr_sim_check_step(&sc->model, &sc->sim, &vd)) != RR_OK) {
        /* named where the lighter of the two is set: the mass, else the step */
        origin o = where(c, "vehicle.mu"), od = where(c, "simulation.dt_s");
        const char *key = "vehicle.mu";
        int mu_set = !strcmp(o.file, "--set"), dt_set = !strcmp(od.file, "--set");
        if ((dt_set && !mu_set) || (!mu_set && !o.line && od.line)) {
            o = od;
            key = "simulation.dt_s";
        }
        if (o.file == sc->path && c->vehicle_file[0] && !o.line)
            o.file = c->vehicle_file;
        rr_diag_set(c->d, o.file, o.line, key, vd.expected, vd.found, "%s", vd.msg);
        return st;
    }
    rr_diag_clear(&vd);
    st = rr_maneuver_check(&sc->maneuver, &vd);
    if (st != RR_OK) {
        char key[160];
        snprintf(key, sizeof key, "maneuver.%s", vd.key);
        origin o = where(c, key);
        if (!o.line)
            o = where(c, "maneuver.type");
        rr_diag_set(c->d, o.file, o.line, key, vd.expected, vd.found, "%s", vd.msg);
        return st;
    }
    return RR_OK;
}

static void scene_dir(const char *path, char *dir, size_t n) {
    const char *slash = strrchr(path, '/');
    if (!slash)
        dir[0] = '\0';
    else if (slash == path)
        snprintf(dir, n, "/");
    else
        snprintf(dir, n, "%.*s", (int)(slash - path), path);
}

/* the default name: the file's stem made a name (name_ok), so that out/NAME stays inside out/
 * whatever the file is called: "...yaml" gives "__", "my scene.yaml" "my_scene" */
void rr_default_name(const char *path, char *out, size_t n) {
    RR_ASSERT(path && out && n > 0);
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    snprintf(out, n, "%.*s", (int)len, base);
    for (char *p = out; *p; p++)
        if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
              *p == '_' || *p == '.' || *p == '-'))
            *p = '_';
    if (!name_ok(out) || !strcmp(out, "."))
        for (char *p = out; *p; p++)
            if (*p == '.')
                *p = '_';
    if (!out[0])
        snprintf(out, n, "scene");
}

/* last assignment of key index k in [0, n), or -1 */
static int last_of(const ctx *c, int k) {
    for (int i = c->n - 1; i >= 0; i--)
        if (c->a[i].k == k)
            return i;
    return -1;
}

int rr_scene_traj_meta(const rr_scene *sc, rr_traj *tr) {
    int st = rr_traj_meta_put_str(tr, RR_META_scene, sc->name);
    if (!st)
        st = rr_traj_meta_put_str(tr, RR_META_maneuver, rr_maneuver_kind_name(sc->maneuver.kind));
    if (!st)
        st = rr_traj_meta_put_str(tr, RR_META_integrator,
                                  sc->sim.integrator == RR_INT_RK4 ? "rk4" : "dopri5");
    if (!st)
        st = rr_traj_meta_put_num(tr, RR_META_dt, sc->sim.dt);
    if (!st)
        st = rr_traj_meta_put_str(tr, RR_META_angles, sc->render.angles_deg ? "deg" : "rad");
    return st;
}

/* a scene file with overrides, or (tyre_only != NULL) only the vehicle file at path with that
 * tyre and every other key at its default */
static int scene_load(rr_scene_files *fc, const char *path, const char *tyre_only,
                      const char *const *overrides, int n_overrides, rr_scene *sc, rr_diag *d) {
    RR_ASSERT(path && sc);
    memset(sc, 0, sizeof *sc);
    rr_import_map_init(&sc->import);
    rr_diag_clear(d);
    ctx *c = calloc(1, sizeof *c);
    if (!c)
        return RR_ENOMEM;
    c->sc = sc;
    c->d = d;
    c->fc = fc;
    snprintf(sc->path, sizeof sc->path, "%s", path);
    scene_dir(path, c->dir, sizeof c->dir);
    /* scene and overrides first: they say which vehicle file and maneuver type to start from */
    int st = tyre_only ? RR_OK : flatten_file(c, sc->path, "", 0, SRC_SCENE);
    for (int i = 0; st == RR_OK && i < n_overrides; i++)
        st = flatten_override(c, overrides[i]);
    int n_scene = c->n;
    defaults(sc);
    if (tyre_only) {
        snprintf(sc->vehicle_path, sizeof sc->vehicle_path, "%s", path);
        snprintf(sc->tyre_path, sizeof sc->tyre_path, "%s", tyre_only);
    }
    if (st == RR_OK) {
        int iv = last_of(c, find_key("vehicle.file"));
        if (iv >= 0)
            st = apply(c, &c->a[iv]);
        if (st == RR_OK && sc->vehicle_path[0]) {
            snprintf(c->vehicle_file, sizeof c->vehicle_file, "%s", sc->vehicle_path);
            st = flatten_file(c, c->vehicle_file, "vehicle", strlen("vehicle."), SRC_VEHICLE);
        }
    }
    if (st == RR_OK) {
        int im = last_of(c, find_key("maneuver.type"));
        if (im >= 0 && (st = apply(c, &c->a[im])) == RR_OK)
            rr_maneuver_default(&sc->maneuver, sc->maneuver.kind);
    }
    /* apply: vehicle file (appended last), then scene, then overrides */
    for (int i = n_scene; st == RR_OK && i < c->n; i++)
        st = apply(c, &c->a[i]);
    for (int i = 0; st == RR_OK && i < n_scene; i++)
        st = apply(c, &c->a[i]);
    if (st == RR_OK && !sc->name[0])
        rr_default_name(path, sc->name, sizeof sc->name);
    if (st == RR_OK)
        st = check_keys(c);
    if (st == RR_OK && sc->maneuver.kind == RR_MAN_TABLE)
        st = load_table(c);
    if (st == RR_OK)
        st = load_tyres(c);
    if (st == RR_OK)
        st = check_sim(c);
    free(c->text[0]);
    free(c->text[1]);
    free_assigns(c);
    free(c);
    if (st != RR_OK)
        rr_scene_free(sc);
    else
        sc->files = fc;
    return st;
}

int rr_scene_load(const char *path, const char *const *overrides, int n_overrides, rr_scene *sc,
                  rr_diag *d) {
    return scene_load(NULL, path, NULL, overrides, n_overrides, sc, d);
}

int rr_scene_load_cached(rr_scene_files *fc, const char *path, const char *const *overrides,
                         int n_overrides, rr_scene *sc, rr_diag *d) {
    return scene_load(fc, path, NULL, overrides, n_overrides, sc, d);
}

int rr_scene_load_vehicle(const char *vehicle_path, const char *tyre_path, rr_scene *sc,
                          rr_diag *d) {
    RR_ASSERT(vehicle_path && tyre_path);
    int st = scene_load(NULL, vehicle_path, tyre_path, NULL, 0, sc, d);
    if (st == RR_OK)
        sc->vehicle_only = 1;
    return st;
}

void rr_scene_free(rr_scene *sc) {
    if (!sc)
        return;
    free(sc->maneuver.table_t);
    free(sc->maneuver.table_swa);
    memset(sc, 0, sizeof *sc);
}

/* ---------------------------------------------------------------- documentation */
static const char *type_text(const rr_scene_key *k, char *buf, size_t n) {
    switch (k->type) {
    case RR_KT_NUM:
        return "number";
    case RR_KT_INT:
        return "integer";
    case RR_KT_BOOL:
        return "true / false";
    case RR_KT_STR:
        return "string";
    case RR_KT_NAME:
        return "name";
    case RR_KT_PATH:
        return "path";
    case RR_KT_NUM4:
        return "number or list of 4";
    case RR_KT_SIZE:
        return "WxH";
    case RR_KT_SCALING:
        return "mapping NAME: number";
    case RR_KT_ENUM:
    case RR_KT_STRENUM: {
        size_t w = 0;
        buf[0] = '\0';
        for (int i = 0; k->enums[i].name && w < n; i++) {
            int m = snprintf(buf + w, n - w, "%s`%s`", i ? " \\| " : "", k->enums[i].name);
            if (m > 0)
                w += (size_t)m;
        }
        return buf;
    }
    }
    return "?";
}

static void range_text(const rr_scene_key *k, char *buf, size_t n) {
    unsigned r;
    double klo, khi;
    key_range(k, &r, &klo, &khi);
    buf[0] = '\0';
    if (k->type != RR_KT_NUM && k->type != RR_KT_NUM4 && k->type != RR_KT_INT)
        return;
    char lo[48] = "", hi[48] = "";
    if (r & (RR_KR_GT | RR_KR_GE))
        snprintf(lo, sizeof lo, "%s %g", (r & RR_KR_GT) ? ">" : ">=", klo);
    if (r & (RR_KR_LE | RR_KR_LT))
        snprintf(hi, sizeof hi, "%s %g", (r & RR_KR_LE) ? "<=" : "<", khi);
    snprintf(buf, n, "%s%s%s", lo, lo[0] && hi[0] ? ", " : "", hi);
}

int rr_scene_doc_write(FILE *f) {
    RR_ASSERT(f);
    fprintf(f,
            "# Scene file format\n\n"
            "<!-- Generated from the key table in src/io/io_scene.c by rr_scene_doc_write();\n"
            "     test_scene checks that it is up to date (RR_UPDATE_DOCS=1 rewrites it). -->\n\n"
            "A scene is a YAML mapping (read with libfyaml). Units are SI unless the key names "
            "its unit\n(`_deg`, `_kmh`, `_hz`, ...); the loader converts to SI. Relative paths "
            "resolve against the\ndirectory of the scene file. Unknown keys, wrong types and "
            "bad enum values are parse errors\n(`file:line: key: expected X, got Y`); "
            "out-of-range values (negative mass, NaN, ...) are range\nerrors.\n\n"
            "Order of application: defaults (the paper's Table A1 vehicle, maneuver defaults "
            "for its\ntype), the vehicle file, the scene's `vehicle:` mapping and other keys, "
            "then `--set key.path=value`\noverrides (the value is read as a YAML scalar or "
            "list, e.g. `--set vehicle.ks_scale=1.4`,\n`--set tyre.scaling.LFZO=1.2`, "
            "`--set vehicle.ks=[20000,20000,18000,18000]`); an override's\nerrors name "
            "`--set` as the file. Then the checks across keys: `output_dt_s` a whole "
            "multiple of\n`dt_s` for rk4 and at most `duration_s`; the steering table for "
            "`type: table`; the .tir files\n(a missing one names the `tyre.file` line) and "
            "the `tyre.scaling` names; `kt` and `tyre_radius`\nfrom the front .tir where they "
            "are 0; last the simulator's vehicle and maneuver checks.\n\n"
            "A vehicle file holds the `vehicle.*` keys at its top level (without the "
            "`vehicle.` prefix and\nwithout `file`), see `scenes/vehicles/paper_a1.yaml`.\n");
    int n;
    const rr_scene_key *k = rr_scene_keys(&n);
    char cur[32] = "", tbuf[256], rbuf[128];
    for (int i = 0; i < n; i++) {
        const char *dot = strchr(k[i].key, '.');
        char sec[32];
        snprintf(sec, sizeof sec, "%.*s", dot ? (int)(dot - k[i].key) : 0, k[i].key);
        if (i == 0 || strcmp(cur, sec) != 0) {
            snprintf(cur, sizeof cur, "%s", sec);
            fprintf(f, "\n## %s\n\n", sec[0] ? sec : "Top level");
            fprintf(f, "| key | type | unit | range | default | description |\n"
                       "| --- | --- | --- | --- | --- | --- |\n");
        }
        range_text(&k[i], rbuf, sizeof rbuf);
        fprintf(f, "| `%s` | %s | %s | %s | %s | %s |\n", k[i].key,
                type_text(&k[i], tbuf, sizeof tbuf), k[i].unit, rbuf, k[i].deflt, k[i].doc);
    }
    fprintf(f, "\n## import\n\n"
               "The import map for trajectories from other tools (`rollreplay render --scene`), "
               "see\n[import.md](import.md): `tool`, `delimiter`, `units_row`, `decimal`, "
               "`comment`, `axes` and\n`columns: {SOURCE: \"channel[:unit][:neg]\"}`.\n");
    fprintf(f, "\n## Steering table CSV (`maneuver.type: table`)\n\n"
               "A header `t_s,swa_deg` or `t_s,swa_rad` (other columns ignored, `#` lines "
               "skipped), then rows\nwith strictly increasing `t_s`. The hand-wheel angle is "
               "linear between points and held after\nthe last.\n");
    return ferror(f) ? RR_EIO : RR_OK;
}
