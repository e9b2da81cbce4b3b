/* rr_io.h - the file formats that need only the trajectory contract (rr_common.h, rr_traj.h):
 * safe (atomic) writes, locks, trajectory CSV (libcsv) and import maps (YAML via libfyaml), PNG
 * (libpng). Target rr_io: compare, plot and video read and write files through it without the
 * simulator. What needs the simulator's types (scenes, .tir files, sweep files, run summaries)
 * is rr_scene.h (target rr_scene, the same folder). Every call that touches a file fills a
 * nullable rr_diag with file, line, key, expected, found.
 */
#ifndef RR_IO_H
#define RR_IO_H

#include <stdint.h>
#include <stdio.h>

#include "rr_common.h"
#include "rr_traj.h"

/* ---------------------------------------------------------------- YAML documents */
struct fy_document;

/* The first error of a YAML text: 1-based line (0 if unknown), its message ("" if none), and
 * whether libfyaml reported it (0: rr_yaml_build's own guard refused the text before libfyaml
 * saw it, and no libfyaml call may be made on that text). */
typedef struct rr_yaml_error {
    int line;
    int from_libfyaml;
    char msg[256];
} rr_yaml_error;

/* The one libfyaml document builder of the program (scenes, sweep files, import maps, figure
 * sets). text must have passed rr_text_check (libfyaml 0.7's directive scanner spins for ever on
 * a '%' line with a byte that is not UTF-8). It refuses, before libfyaml sees it, the one other
 * construct the Debian 12 libfyaml (0.7.12) crashes on: an explicit mapping key ('? ' in block
 * context) followed on its line by a tab before ':' makes fy_parse_cleanup touch freed memory
 * (a 6-byte scene "? r:\t:" was a SIGSEGV; libfyaml issue #57, fixed upstream after 0.7.12).
 * rollreplay's files never need explicit keys, so every block-context '? ' indicator is refused,
 * with its line. Errors are collected, never printed. The document points into text, which must
 * outlive it. Returns RR_OK with *out set, RR_ENOMEM, or RR_EPARSE with the first error in *e and
 * *out NULL (a document built with errors is destroyed, never returned). Nullable: e. */
int rr_yaml_build(const char *text, size_t len, struct fy_document **out, rr_yaml_error *e);

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- safe writes */
/* The one way rollreplay writes a file. The data goes to a temp file in the target's directory,
 * created with O_CREAT|O_EXCL|O_NOFOLLOW under an unpredictable name (".<name>.<pid>.<16 random
 * hex digits>.tmp", mode 0666 less the umask): a file or symlink planted there cannot redirect the
 * write; the writer's pid lets a later run tell a dead writer's leftovers (rr_wfile_temp_parse). It
 * is then flushed, fsynced, renamed over the target, and the directory is fsynced. On any failure
 * the target is left as it was and the temp removed. I/O errors carry the errno text ("No space
 * left on device").
 *
 * With RR_WRITE_NOREPLACE the target is never overwritten: the temp is hard-linked to it (which
 * fails if it exists, also when another process created it meanwhile) and unlinked; an existing
 * target is RR_EEXIST. RR_WRITE_REPLACE (0) renames over whatever is there.
 *
 * RR_WRITE_NOSYNC leaves out the two fsyncs: the rename still makes the file appear whole or not
 * at all to every other process, even if this one is killed; only a power cut may lose it. For
 * many small files that their reader validates anyway (a sweep's case summaries, which resume
 * re-reads and recomputes when they do not parse). */
enum { RR_WRITE_REPLACE = 0, RR_WRITE_NOREPLACE = 1, RR_WRITE_NOSYNC = 2 };

/* A file being written (streaming variant, for outputs written piece by piece or by a child
 * process: frames.csv, the ffmpeg video). The caller owns the struct. */
typedef struct rr_wfile {
    int fd;  /* the temp's descriptor (a child may write to it) */
    FILE *f; /* stdio stream on fd ("wb") */
    int flags;
    char path[1024]; /* target */
    char tmp[1100];  /* temp name, "" once committed or aborted */
} rr_wfile;

/* Creates the temp for path. Returns RR_OK, RR_EINVAL (path too long), RR_EEXIST (NOREPLACE and
 * path exists), RR_ENOTFOUND (no such directory) or RR_EIO, with d filled; on failure w->f is NULL
 * and nothing is left on disk. */
int rr_wfile_open(rr_wfile *w, const char *path, int flags, rr_diag *d);
/* Flushes, fsyncs, closes and renames (or links, for NOREPLACE) the temp to the target, then
 * fsyncs the directory. Returns RR_OK, RR_EEXIST or RR_EIO; on failure the temp is removed and
 * the target untouched. w is closed either way. */
int rr_wfile_commit(rr_wfile *w, rr_diag *d);
/* Closes and removes the temp; the target is untouched. Nullable: w (and a closed w). */
void rr_wfile_abort(rr_wfile *w);
/* errno text for a failed write on w's stream, "write error" when errno says nothing. */
const char *rr_wfile_strerror(int errnum);
/* 1 when a directory entry is one of rr_wfile's temporaries: the target's name goes into name
 * (n bytes) and the writer's pid into *pid; else 0. */
int rr_wfile_temp_parse(const char *entry, char *name, size_t n, long *pid);

/* A directory written as a whole (compare's report): rr_tempdir_make creates an empty directory
 * beside path under the same unpredictable hidden name as rr_wfile's temps (".<name>.<pid>.<16
 * random hex digits>.tmp", mode 0777 less the umask, so rr_wfile_temp_parse tells a dead writer's
 * leftovers); mkdir never follows or reuses what is planted there. Its name goes into tmp (n
 * bytes). Returns RR_OK, RR_EINVAL (path too long), RR_ENOTFOUND (no such parent) or RR_EIO.
 * rr_tempdir_commit puts tmp in place of path: a rename when path is absent or an empty
 * directory; with RR_WRITE_REPLACE an existing path (a directory, or a symbolic link, which is
 * replaced, never followed) is swapped with tmp in one step (renameat2 RENAME_EXCHANGE) and the
 * old tree then removed, so that path always names a whole old or a whole new directory. Without
 * it an existing non-empty path is RR_EEXIST. Then the parent is fsynced. On failure tmp is
 * removed and path left as it was; RR_OK, RR_EEXIST or RR_EIO. rr_tempdir_remove removes a tree
 * without following symbolic links (nullable, "" is nothing). */
int rr_tempdir_make(const char *path, char *tmp, size_t n, rr_diag *d);
int rr_tempdir_commit(const char *tmp, const char *path, int flags, rr_diag *d);
void rr_tempdir_remove(const char *tmp);

/* The whole-file variant: the callback writes to f and returns RR_OK or an error; on any failure
 * the temp file is removed and path is untouched. rr_write_atomic replaces an existing file. */
typedef int (*rr_write_fn)(FILE *f, void *user);
int rr_write_atomic(const char *path, rr_write_fn fn, void *user, rr_diag *d);
int rr_write_atomic_ex(const char *path, int flags, rr_write_fn fn, void *user, rr_diag *d);
/* Directory part of path into buf: "." when there is none, "/" for a file in the root. */
void rr_path_dirname(const char *path, char *buf, size_t n);
/* Creates a directory and its parents (like mkdir -p). */
int rr_mkdirs(const char *path, rr_diag *d);
/* SHA-256 of a file as 64 hex chars (+NUL), used to name inputs in summaries. */
int rr_file_sha256(const char *path, char hex[65], rr_diag *d);
/* The lowercase hex text of a 32-byte SHA-256 digest (64 characters and a NUL): the one spelling
 * of every hash the program writes (input hashes, journals, sweep.json). */
void rr_sha256_hex(const unsigned char digest[32], char hex[65]);

/* ---------------------------------------------------------------- locks */
/* An advisory lock (flock) on a lock file, released by the kernel when the holder exits or is
 * killed (SIGKILL included). The file holds the holder's pid, for messages; it is never removed.
 * Processes of one program coordinate through it (e.g. two renderers on one frame range): it
 * does not stop a process that does not ask for the lock. */
typedef struct rr_lock {
    int fd; /* -1: not held */
    char path[1024];
} rr_lock;

/* Creates path if needed (not through a symbolic link) and takes its lock without waiting.
 * Returns RR_OK (l holds it), RR_EEXIST (another process or another rr_lock of this process
 * holds it; d names the file and the holder's pid), RR_EINVAL or RR_EIO; on failure l->fd is -1.
 * Nullable: d. */
int rr_lock_acquire(rr_lock *l, const char *path, rr_diag *d);
/* 1 when path exists and its lock is held (by another process, or another descriptor of this
 * one), with the holder's pid in *holder (0 if unknown); 0 when it is free or absent.
 * Nullable: holder. */
int rr_lock_held(const char *path, long *holder);
/* Releases the lock (the file stays). Nullable: l; a lock not held is left alone. */
void rr_lock_release(rr_lock *l);

/* ---------------------------------------------------------------- trajectory import maps */
/* Trajectories from other tools (docs/import.md): an import map names, for source columns, the
 * channel, the unit and a sign flip; reader options say the delimiter, a units row under the
 * header, the comment character, the decimal point and the source's axes. Without a map, columns
 * named in the project's suffix style ("phi_deg", "ay_g", "r_degps", "speed_kmh") are understood.
 * Units: s ms us ns, rad deg, rad/s deg/s, rad/s2 deg/s2, m/s2 g (9.80665 m/s2), m/s km/h mph, m
 * mm, N kN, N.m. SAE J670 source axes (x forward, y right, z down) flip every quantity along or
 * about y and z (y, v, ay, psi, r, beta, theta, q, zs, cgrise, zu, steer angles, slip angles, Fy,
 * Mz); roll and x keep their sign (both frames turn about the same forward x), normal loads are
 * read as positive magnitudes. */
#define RR_IMPORT_MAX_COLS 96
#define RR_IMPORT_SPEED (-2)  /* pseudo channel "speed": the forward speed (sets u0) */
#define RR_IMPORT_IGNORE (-3) /* "ignore": a column read and left out without a warning */

typedef struct rr_import_col {
    char source[64];  /* column name in the file, as in its header */
    int channel;      /* rr_channel, RR_IMPORT_SPEED or RR_IMPORT_IGNORE */
    char unit[24];    /* unit as written; "" = the units row's, else the channel's own */
    int neg;          /* 1: flip the sign */
    char origin[300]; /* where the entry came from ("map.yaml:12", "--map") for messages */
    int line;
} rr_import_col;

typedef struct rr_import_map {
    int ncols;
    rr_import_col col[RR_IMPORT_MAX_COLS];
    char delimiter; /* ',' ';' '\t'; 0 = sniffed from the header line (default) */
    int units_row;  /* -1 sniffed (default): a row under the header with a non-number time cell;
                     * 0 none; 1 the row under the header holds units */
    char decimal;   /* '.' (default) or ',' */
    char comment;   /* comment-line character (default '#'; '#' lines "key = value" before the
                     * header are metadata) */
    int sae;        /* 1: the source uses SAE J670 axes */
    char tool[128]; /* what the map is for ("CarSim ...") or "" */
    char origin[300];
    long max_rows; /* data rows read at most (rr_budget.h; 0: RR_BUDGET_ROWS); more: RR_ERANGE */
} rr_import_map;

/* What a read took from the file, for messages and frames.json. */
typedef struct rr_import_report {
    unsigned char given[RR_TRAJ_NCH]; /* channels read from columns */
    char columns[2048];               /* "Roll_deg -> phi [deg]" per used column, "; " separated */
    char ignored[1024];   /* columns neither used nor mapped, ", " separated ("" = none) */
    char unmatched[1024]; /* map entries whose column is not in the file */
    char delimiter;       /* the delimiter used */
    int units_row;        /* 1 if a units row was read */
    int has_speed;        /* a forward-speed column was read: u0 metadata = its mean */
    char speed_column[64];
    double speed_min, speed_mean, speed_max; /* m/s */
} rr_import_report;

/* Empty map with the default reader options. */
void rr_import_map_init(rr_import_map *m);
/* Adds "Source=channel[:unit][:neg]" (channel may be "speed" or "ignore"). A later entry for the
 * same source replaces an earlier one. Returns RR_OK, or RR_EPARSE / RR_ENOTFOUND (unknown
 * channel or unit, or a unit of another kind than the channel's) / RR_ERANGE (map full) with d
 * naming origin (e.g. "--map", or a file) and line. Nullable: origin, d. */
int rr_import_map_add(rr_import_map *m, const char *spec, const char *origin, int line, rr_diag *d);
/* Sets a reader option by name: delimiter (",", ";", "tab", "auto"), units_row (true, false,
 * auto), decimal ("." or ","), comment (one character), axes (iso, sae), tool (text). Returns
 * RR_OK or RR_EPARSE with d. Nullable: d. */
int rr_import_map_option(rr_import_map *m, const char *key, const char *value, const char *origin,
                         int line, rr_diag *d);
/* Reads the "import:" section of a YAML file (a scene or a map of its own, scenes/import/):
 *   import: {tool: TEXT, delimiter: ..., units_row: ..., decimal: ..., comment: ..., axes: ...,
 *            columns: {SOURCE: "channel[:unit][:neg]", ...}}
 * into m (entries added to what m holds). A file without the section leaves m unchanged. Errors
 * name the file, line and key. Nullable: d. */
int rr_import_map_load(const char *path, rr_import_map *m, rr_diag *d);
/* Converts a value written in unit to the SI unit of channel ch (RR_IMPORT_SPEED: m/s): stores
 * the factor in *scale. Returns RR_OK or RR_ENOTFOUND (unknown unit) / RR_EINVAL (another kind).
 * Nullable: scale. */
int rr_import_unit_scale(int ch, const char *unit, double *scale);
/* 1 if channel ch changes sign between ISO 8855 and SAE J670 axes. */
int rr_import_sae_flips(int ch);

/* ---------------------------------------------------------------- trajectory CSV (SPEC 6) */
/* Writes "# key = value" metadata, a header of name_unit columns, then one row per sample with
 * %.9g values, atomically. Only present channels are written. */
int rr_traj_write(const char *path, const rr_traj *tr, rr_diag *d);
/* Reads a trajectory CSV (metadata optional; any subset of known columns in any order; t required
 * and strictly increasing; LF or CRLF). Unknown columns are ignored and, on success, listed in
 * d->msg ("ignored columns: ..."). missing[ch] = 1 for channels absent. A non-numeric cell is
 * RR_EPARSE with line and column name in d; a format newer than RR_TRAJ_FORMAT_VERSION is
 * RR_EUNSUPPORTED. On failure tr is empty. Nullable: missing, d. */
int rr_traj_read(const char *path, rr_traj *tr, unsigned char missing[RR_TRAJ_NCH], rr_diag *d);
/* rr_traj_read with an import map and reader options (NULL: none, defaults) and a report of what
 * was taken. Columns resolve, in this order: the map, the project's own names ("phi_rad"), the
 * suffix style ("phi_deg"), a bare channel name with the units row's unit. A time that is not
 * strictly increasing is RR_EPARSE naming the line and the data row; an unknown unit in the units
 * row or the map is RR_ENOTFOUND naming the column. On success d->msg lists ignored columns (as
 * rr_traj_read). On failure tr is empty. Nullable: m, rep, d. */
int rr_traj_import(const char *path, const rr_import_map *m, rr_traj *tr, rr_import_report *rep,
                   rr_diag *d);
/* Writes the trajectory format reference (docs/trajectory-format.md) generated from the channel
 * and metadata tables (RR_TRAJ_CHANNELS, RR_TRAJ_META_KEYS). Returns RR_OK or RR_EIO. */
int rr_traj_doc_write(FILE *f);

/* ---------------------------------------------------------------- results tables */
/* A sweep's results.csv (docs/sweep.md) read back as text: "# key = value" lines before the
 * header, a header row of column names (units in the names), one row of cells per case. The
 * columns between "input_hash" and "status" are the sweep's varied keys (n_keys of them, from
 * key_col on). Read with libcsv after rr_text_check. */
typedef struct rr_table {
    int n_meta;
    char **meta_key, **meta_val; /* "# key = value" lines, in order */
    int ncols;
    char **col; /* header names */
    int nrows;
    char **cell;         /* nrows x ncols texts ("" = empty) */
    int key_col, n_keys; /* varied keys: columns key_col .. key_col + n_keys - 1 */
} rr_table;

/* Reads a results table. A row whose cell count differs from the header's is RR_EPARSE naming
 * the file and line; no header is RR_EPARSE. On failure t is empty. Nullable: d. */
int rr_table_read(const char *path, rr_table *t, rr_diag *d);
/* Frees the table (it is left empty). Nullable: t. */
void rr_table_free(rr_table *t);
/* Column index of name, -1 if there is none. */
int rr_table_find(const rr_table *t, const char *name);
/* Value of a "# key = value" line, NULL if there is none. */
const char *rr_table_meta(const rr_table *t, const char *key);
/* The cell of row r, column c as text ("" when out of range). */
const char *rr_table_text(const rr_table *t, int r, int c);
/* The cell as a number: NAN when empty, not a number or out of range. */
double rr_table_num(const rr_table *t, int r, int c);

/* ---------------------------------------------------------------- PNG */
/* Writes RGBA (or RGB when drop_alpha) atomically. Level 1, the fastest: the Sub filter and
 * run-length deflate (io_png_rle.c); 0 and 2-9: libpng with that zlib level (0 unfiltered). The
 * file is a function of the pixels and the level. */
int rr_png_write_atomic(const char *path, const rr_image *img, int level, int drop_alpha,
                        rr_diag *d);
/* Reads any PNG into RGBA8. */
int rr_png_read(const char *path, rr_image *img, rr_diag *d);

#ifdef __cplusplus
}
#endif
#endif
