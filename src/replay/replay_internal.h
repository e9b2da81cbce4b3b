/* replay_internal.h - what the replay files share: the journal of a frame range (its files under
 * DIR/journal/, the per-frame records) and the assembly of a frames directory. */
#ifndef REPLAY_INTERNAL_H
#define REPLAY_INTERNAL_H

#include <signal.h>
#include <stddef.h>

#include <json-c/json.h>

#include "rollreplay/rr_replay.h"

/* DIR/journal/part_AAAAAA-BBBBBB.<ext> (ext: json, log, csv, lock) */
/* Every output a replay is about to write is refused if it exists, unless o->force or
 * o->resume: the video file o->video, and outdir/NAME for each name of the NULL-terminated list
 * (frames.json, frames.csv, keyframes.png, grid.json). Checked before anything is drawn. Returns
 * RR_OK or RR_EEXIST (d names the file and the options). */
int rr_replay_outputs_free(const char *outdir, const rr_replay_opts *o, const char *const *names,
                           rr_diag *d);
/* The video an assembly (rollreplay frames DIR --video FILE, a Slurm assemble job) is about to
 * write: RR_EEXIST naming it and --force when it exists (also as a dangling symbolic link) and
 * force is 0, else RR_OK. */
int rr_replay_video_free(const char *video, int force, rr_diag *d);
void rj_part_path(char *buf, size_t n, const char *outdir, long a, long b, const char *ext);
/* DIR/frames/frame_%06ld.png */
void rj_frame_path(char *buf, size_t n, const char *outdir, long j);

/* One frame's record: the frame file's size and SHA-256, appended to the part's log after the
 * frame was renamed into place. */
typedef struct rj_rec {
    int have;
    long long size;
    char sha[65];
} rj_rec;

/* Reads the records of frames a..b from a log (JSON lines; a later record of a frame replaces
 * an earlier one; a torn or malformed line, e.g. the last one after a crash, is skipped).
 * recs has b - a + 1 entries. A missing log gives no records. Returns RR_OK or RR_EIO. */
int rj_log_read(const char *path, long a, long b, rj_rec *recs, rr_diag *d);
/* One record line, written with a single write(2) on an O_APPEND descriptor. */
int rj_log_append(int fd, long j, long long size, const char *sha);
/* Size and SHA-256 of a file. Returns RR_OK, RR_ENOTFOUND or RR_EIO. */
int rj_file_hash(const char *path, long long *size, char sha[65], rr_diag *d);

/* Removes the temporaries of NAME (rr_wfile_temp_parse, or an older "NAME.tmp.PID") in dir whose
 * NAME satisfies keep(NAME, user) and whose PID is not a live process (or, with any_pid, whatever
 * the PID). Returns the number removed. */
typedef int (*rj_match_fn)(const char *name, void *user);
int rj_remove_temps(const char *dir, rj_match_fn match, void *user, int any_pid);

/* Writes a JSON object (pretty, as frames.json) atomically. */
int rj_write_json(const char *path, json_object *o, rr_diag *d);
/* Reads a JSON object from a file. Returns RR_OK, RR_ENOTFOUND or RR_EPARSE. */
int rj_read_json(const char *path, json_object **out, rr_diag *d);

/* Names the top-level (and "options" / "renderer") keys whose values differ between a and b,
 * ignoring the keys listed in skip (NULL-terminated), as "fps 10 (was 5); ...". Returns the
 * number of differences. */
int rj_json_diff(json_object *now, json_object *was, const char *const *skip, char *buf, size_t n);

/* Assembles DIR from its parts: every frame 0..count-1 in exactly one part, each with a record
 * whose size (and, with verify, SHA-256) matches the file; writes DIR/frames.csv (the parts'
 * rows in order) and DIR/frames.json ("complete": true; "video": video when not NULL). With
 * video_path, encodes the frames into it first (vo: crf, codec, preset). Returns RR_OK,
 * RR_EINVAL (incomplete or inconsistent: d says which frame or part) or RR_EIO. The part that
 * starts at own_first is this process's (its lock is not looked at; -1: none). Nullable:
 * video_path, vo, stop, d. */
int rj_assemble(const char *outdir, int verify, long own_first, const char *video_path,
                const rr_video_opts *vo, const volatile sig_atomic_t *stop,
                rr_replay_check_result *res, rr_diag *d);

#endif
