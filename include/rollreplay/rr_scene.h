/* rr_scene.h - the files that describe a run, in the simulator's types: scenes (YAML via
 * libfyaml), .tir property files, sweep files, run summaries (JSON via json-c). Target rr_scene,
 * built from src/io beside rr_io (rr_io.h: the formats that need only the trajectory contract),
 * above rr_io and rr_sim. Every call that touches a file fills a nullable rr_diag with file,
 * line, key, expected, found.
 */
#ifndef RR_SCENE_H
#define RR_SCENE_H

#include <stdint.h>
#include <stdio.h>

#include "rr_common.h"
#include "rr_io.h"
#include "rr_sim.h"
#include "rr_traj.h"
#include "rr_tyre.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- .tir property files */
/* Loads a TNO/ADAMS .tir file: [SECTION]s, KEY = value lines, '$' and '!' comments, {...} tables
 * skipped, quoted strings, LF or CRLF. Selects MF 5.2 or 6.1 from FITTYP (or PAC2002 format).
 * A coefficient that the chosen equations need and the file lacks is RR_EPARSE naming the key.
 * On failure p is left zeroed. */
int rr_tir_load(const char *path, rr_tyre_params *p, rr_diag *d);

/* ---------------------------------------------------------------- scenes */
#define RR_SCENE_MAX_OVERRIDES 32

/* A cache of the files scenes read (scene and vehicle YAML, .tir files, the hashes of steering
 * tables), for loading many scenes from the same files (a sweep's cases): each file is read,
 * checked and hashed once and each .tir parsed once, keyed by its path. Entries never change
 * once made, so worker threads share one cache (lookups take its mutex). A scene loaded through
 * a cache keeps a pointer to it (rr_scene.files): its input hash and summary name the SHA-256 of
 * exactly the bytes that were parsed, even if a file changes on disk meanwhile; such a scene must
 * not outlive the cache. A file that fails to read or parse is not kept (the next load reports
 * the same error). */
typedef struct rr_scene_files rr_scene_files;
/* NULL when out of memory. */
rr_scene_files *rr_scene_files_create(void);
/* Frees every entry. Nullable: fc. */
void rr_scene_files_destroy(rr_scene_files *fc);

typedef struct rr_tyre_override {
    char key[32];
    double value;
} rr_tyre_override;

typedef struct rr_scene {
    char path[512];   /* scene file as given (the vehicle file with vehicle_only) */
    int vehicle_only; /* 1: rr_scene_load_vehicle: a vehicle file, no scene (no speed) */
    char name[128];   /* scene name (default: file stem) */
    char description[512];
    char vehicle_path[512];   /* resolved vehicle file ("" if inline / default) */
    char tyre_path[512];      /* resolved .tir path (front and rear) */
    char tyre_path_rear[512]; /* "" = same as front */
    int n_tyre_overrides;
    rr_tyre_override tyre_overrides[RR_SCENE_MAX_OVERRIDES];
    rr_model model;       /* vehicle (with tyres loaded), options, u0 */
    rr_maneuver maneuver; /* table arrays owned by the scene */
    rr_import_map import; /* "import:" section (rr_import_map_init defaults without one) */
    rr_sim_opts sim;
    char table_path[512]; /* maneuver table CSV ("" if none) */
    /* render section (consumed by the renderer; defaults filled by the loader) */
    struct {
        char camera[32];       /* chase | side | top | trackside | orbit */
        char inset_camera[32]; /* "" = no inset */
        int width, height;
        double fps;
        double slowmo;
        char body_mesh[512], wheel_mesh[512]; /* resolved paths, "" = built-in assets */
        int msaa;                             /* 0, 2 or 4 */
        int shadows;                          /* 0/1 */
        int png_level;                        /* zlib level 0..9 */
        int angles_deg;                       /* HUD/figure angle units: 1 degrees, 0 radians */
        char mesh_axes[48];                   /* "" = guessed (rr_mesh_opts) */
        char mesh_units[8];                   /* m, mm, cm, in (placement own) */
        int mesh_placement;                   /* 0 fit, 1 own */
        int mesh_max_triangles;               /* body budget, 0 = no simplification */
        char body_color[32];                  /* "" = the default paint */
        int wheels;                           /* 0: the body mesh has its own */
    } render;
    rr_scene_files *files; /* the cache it was loaded through (rr_scene_load_cached), or NULL */
} rr_scene;

/* The name a scene or sweep file without name: gets, used for the default output directory
 * out/NAME: the file's stem with every character outside A-Z a-z 0-9 _ . - made '_', and the dots
 * too where they would leave out/ ("...yaml" gives "__", "." "_"), "scene" when nothing is left. */
void rr_default_name(const char *path, char *out, size_t n);

/* Loads a scene file; overrides ("vehicle.ks_scale=1.4") are applied after the file and before
 * validation, through the same key table. Relative paths in the scene resolve against the scene's
 * directory. Unknown keys, wrong types and out-of-range values are RR_EPARSE / RR_ERANGE with file,
 * line and key in d (an override's "file" is "--set"). Nullable: overrides when n_overrides = 0. */
int rr_scene_load(const char *path, const char *const *overrides, int n_overrides, rr_scene *sc,
                  rr_diag *d);
/* rr_scene_load through a file cache (byte for byte the same scene, the same errors); sc->files
 * is fc. Nullable: fc (then rr_scene_load). */
int rr_scene_load_cached(rr_scene_files *fc, const char *path, const char *const *overrides,
                         int n_overrides, rr_scene *sc, rr_diag *d);
/* Loads only a vehicle file (the vehicle.* keys at its top level, as a scene's vehicle.file) with
 * the given .tir file, every other key at its default (sc->vehicle_only = 1; the name is the
 * file's). For replays of imported trajectories (render --vehicle). Errors as rr_scene_load. */
int rr_scene_load_vehicle(const char *vehicle_path, const char *tyre_path, rr_scene *sc,
                          rr_diag *d);
/* Frees the maneuver table and zeroes sc. Nullable: sc. */
void rr_scene_free(rr_scene *sc);
/* Writes the trajectory metadata a scene decides (scene, maneuver, integrator, dt, angles from
 * render.angles; RR_TRAJ_META_KEYS). The model's own keys are rr_simulate's
 * (rr_traj_set_model_meta). Returns RR_OK or RR_ERANGE (the metadata is full). */
int rr_scene_traj_meta(const rr_scene *sc, rr_traj *tr);
/* RR_OK when key is a scene key that --set accepts (a leaf of the key table or
 * tyre.scaling.NAME), else RR_EPARSE with the key in d. */
int rr_scene_key_check(const char *key, rr_diag *d);
/* SHA-256 (64 hex chars) of a loaded scene as it will run: the program version, every key of the
 * table with its resolved value (numbers exactly, as C99 hex floats; the files the simulation
 * reads -- vehicle, front and rear .tir, steering table -- by the SHA-256 of their bytes instead of
 * their paths, so the hash does not depend on the working directory), the tyre scaling overrides,
 * then extra. Two scenes that simulate alike for every reason the loader knows have equal hashes.
 * Returns RR_OK, or RR_EIO / RR_ENOTFOUND when an input file cannot be read (d names it).
 * Nullable: extra, d. */
int rr_scene_input_hash(const rr_scene *sc, const char *extra, char hex[65], rr_diag *d);
/* Writes the scene format reference (docs/scene-format.md) generated from the loader's key table.
 * Returns RR_OK or RR_EIO. */
int rr_scene_doc_write(FILE *f);

/* ---------------------------------------------------------------- sweep files */
/* A sweep file (docs/sweep.md) as read, before expansion: the base scene, the dimensions whose
 * product is the case list, an optional per-case threshold search and the metric columns. Every
 * value keeps its text as written, because it is handed to the scene loader exactly as --set
 * key=TEXT would be; ranges ({from, to, step} / {from, to, n}) are expanded here into such texts
 * (shortest exact decimal). Every key and value keeps its line for messages. */
#define RR_SWEEP_MAX_KEYS 32
#define RR_SWEEP_MAX_METRICS 48
#define RR_SWEEP_KEY_LEN 128

typedef enum rr_sweep_dim_kind {
    RR_SWEEP_VARY = 0, /* one key of vary: (full factorial: one dimension per key) */
    RR_SWEEP_ZIP,      /* zip: several keys varied together (equal-length lists) */
    RR_SWEEP_CASES,    /* cases: explicit override maps (a key a case leaves out keeps the base) */
    RR_SWEEP_SAMPLE    /* sample: Latin hypercube, n rows over ranges (rows made by rr_sweep) */
} rr_sweep_dim_kind;

typedef struct rr_sweep_dim {
    rr_sweep_dim_kind kind;
    int line; /* where the block (or the vary key) starts */
    int nkeys;
    char keys[RR_SWEEP_MAX_KEYS][RR_SWEEP_KEY_LEN];
    int key_line[RR_SWEEP_MAX_KEYS];
    int nrows;
    char **cell;    /* nrows * nkeys value texts, row-major; NULL = not set (cases) */
    int *cell_line; /* line of each cell */
    /* sample only: the range of each key, n = nrows, seed */
    double lo[RR_SWEEP_MAX_KEYS], hi[RR_SWEEP_MAX_KEYS];
    uint64_t seed;
} rr_sweep_dim;

typedef struct rr_sweep_spec {
    char path[512];  /* the sweep file as given */
    char sha256[65]; /* of its bytes */
    char name[128];  /* name: (default: file stem) */
    char description[512];
    char base[512]; /* base: resolved against the sweep file's directory */
    int base_line;
    int ndims;
    rr_sweep_dim dims[RR_SWEEP_MAX_KEYS];
    int has_search;
    struct {
        char key[RR_SWEEP_KEY_LEN];
        double from, to, tol;
        char criterion[48];
        int line, key_line, criterion_line;
    } search;
    int nmetrics; /* 0 = the default columns */
    char metrics[RR_SWEEP_MAX_METRICS][48];
    int metric_line[RR_SWEEP_MAX_METRICS];
} rr_sweep_spec;

/* Loads a sweep file. Unknown keys, a key that --set does not know (rr_scene_key_check), a key
 * given twice, an empty list, step 0 or of the wrong sign, n < 1, unequal zip lists, a bad range
 * or tolerance are RR_EPARSE / RR_ERANGE with file, line and key in d. Metric and criterion names
 * are checked by rr_sweep (they are its columns). On failure sp is freed and zeroed. */
int rr_sweep_spec_load(const char *path, rr_sweep_spec *sp, rr_diag *d);
/* Frees the cells and zeroes sp. Nullable: sp. */
void rr_sweep_spec_free(rr_sweep_spec *sp);

/* ---------------------------------------------------------------- run summary */
/* Writes DIR/summary.json: metrics, events, per-cycle table, scene/vehicle/tyre names and SHA-256,
 * program version, integrator statistics. Atomic. */
int rr_summary_write(const char *path, const rr_scene *sc, const rr_run_result *res, rr_diag *d);
/* The same with one more top-level member extra_key whose value is the JSON text extra_json (a
 * sweep's "case": input hash, overrides, search). RR_EINVAL when extra_json does not parse.
 * write_flags as rr_write_atomic_ex (RR_WRITE_*). Nullable: extra_key, extra_json. */
int rr_summary_write_extra(const char *path, const rr_scene *sc, const rr_run_result *res,
                           const char *extra_key, const char *extra_json, unsigned write_flags,
                           rr_diag *d);

#ifdef __cplusplus
}
#endif
#endif
