/* replay_seq.c - a frame sequence on disk: the frames directory, the range's lock and journal,
 * the PNG / ffmpeg sink on the writer thread (each PNG written to a temporary name, fsynced,
 * renamed into place, then recorded with its size and SHA-256), resume, the video finished and
 * renamed into place at the end, and the progress events. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "replay_internal.h"
#include "rollreplay/rr_io.h"

struct rr_replay_seq {
    rr_video_sink sink; /* frame_dir, png, video; its d holds the writer's first failure */
    rr_frame_writer *fw;
    long count, first, last, done;
    int w, h;
    double fps, t_open;
    rr_replay_progress_fn progress;
    void *progress_user;
    char gl_renderer[256], gl_version[256];
    char outdir[1024];
    /* journal (render_json given) */
    int journaled;
    rr_lock lock;
    int log_fd;
    unsigned char *have; /* last - first + 1: frame on disk as recorded */
    long reused, redrawn;
    rr_diag rec_d; /* the writer's first record failure */
    int rec_err;
};

static void report(const rr_replay_seq *s, rr_replay_stage stage) {
    if (!s->progress)
        return;
    rr_replay_progress p = {stage,  s->done,           s->last - s->first + 1, s->w,         s->h,
                            s->fps, s->sink.frame_dir, s->gl_renderer,         s->gl_version};
    s->progress(&p, s->progress_user);
}

/* index of a "frame_NNNNNN.png" name, -1 if it is not one */
static long frame_index(const char *name) {
    if (strncmp(name, "frame_", 6) != 0)
        return -1;
    char *end = NULL;
    long k = strtol(name + 6, &end, 10);
    if (end == name + 6 || strcmp(end, ".png") != 0 || k < 0)
        return -1;
    return k;
}

/* frames of [a, b] in dir: refused unless force; with force removed, and with whole (the
 * sequence is the whole render) also those numbered count or more */
static int prepare_dir(const char *dir, int force, long a, long b, long count, int whole,
                       rr_diag *d) {
    DIR *dd = opendir(dir);
    if (!dd)
        return RR_OK;
    struct dirent *e;
    int existing = 0, st = RR_OK;
    while ((e = readdir(dd))) {
        long k = frame_index(e->d_name);
        int mine = k >= a && k <= b;
        if (k < 0 || !(mine || (whole && k >= count)))
            continue;
        if (!force) {
            if (mine) {
                existing++;
                break;
            }
            continue;
        }
        if (!whole || k >= count || mine) {
            char p[1400];
            snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
            if (unlink(p) != 0 && errno != ENOENT) {
                rr_diag_set(d, p, 0, NULL, NULL, NULL, "cannot remove frame: %s", strerror(errno));
                st = RR_EIO;
                break;
            }
        }
    }
    closedir(dd);
    if (existing) {
        if (whole)
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                        "%s already holds frames; use --resume to finish an interrupted render, "
                        "--force to overwrite them or -o to choose another directory",
                        dir);
        else
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                        "%s already holds frames of %ld..%ld; use --resume, --force or -o", dir, a,
                        b);
        return RR_EEXIST;
    }
    return st;
}

int rr_replay_outputs_free(const char *outdir, const rr_replay_opts *o, const char *const *names,
                           rr_diag *d) {
    if (o->force || o->resume)
        return RR_OK;
    struct stat sb;
    char p[1200];
    /* frames there: the frame check of rr_replay_seq_open refuses, pointing to --resume */
    snprintf(p, sizeof p, "%.1000s/frames", outdir);
    DIR *dd = opendir(p);
    if (dd) {
        struct dirent *e;
        int frames = 0;
        while (!frames && (e = readdir(dd)))
            frames = frame_index(e->d_name) >= 0;
        closedir(dd);
        if (frames)
            return RR_OK;
    }
    const char *taken = NULL;
    if (o->video && lstat(o->video, &sb) == 0)
        taken = o->video;
    for (int i = 0; !taken && names && names[i]; i++) {
        snprintf(p, sizeof p, "%.1000s/%s", outdir, names[i]);
        if (lstat(p, &sb) == 0)
            taken = p;
    }
    if (!taken)
        return RR_OK;
    rr_diag_set(d, taken, 0, NULL, NULL, NULL,
                "already exists; use --force to overwrite it, --resume to finish the render it "
                "belongs to, or -o / another file name");
    return RR_EEXIST;
}

int rr_replay_video_free(const char *video, int force, rr_diag *d) {
    struct stat sb;
    if (force || !video || lstat(video, &sb) != 0)
        return RR_OK;
    rr_diag_set(d, video, 0, NULL, NULL, NULL,
                "already exists; use --force to overwrite it, or another file name");
    return RR_EEXIST;
}

/* ---------------------------------------------------------------- the writer's side */
/* frame j to the PNG sequence (temporary name, fsync, rename) and the video, then its record */
static int seq_write(const rr_image *img, long j, void *user) {
    rr_replay_seq *s = user;
    int png = s->sink.png;
    if (s->have && s->have[j - s->first])
        s->sink.png = 0; /* kept from an earlier run: only the video wants it */
    int st = rr_video_sink_write(img, j, &s->sink);
    s->sink.png = png;
    if (st || !s->journaled || (s->have && s->have[j - s->first]))
        return st;
    char p[1100], sha[65];
    long long size;
    rj_frame_path(p, sizeof p, s->outdir, j);
    if ((st = rj_file_hash(p, &size, sha, &s->sink.d)))
        return st;
    if ((st = rj_log_append(s->log_fd, j, size, sha))) {
        rr_diag_set(&s->sink.d, NULL, 0, NULL, NULL, NULL, "cannot append to the journal: %s",
                    strerror(errno));
        return st;
    }
    return RR_OK;
}

/* ---------------------------------------------------------------- journal */
/* names of this range's temporaries (frames of the range, its journal files) */
typedef struct range_match {
    long a, b;
    char part[64]; /* "part_A-B." */
} range_match;

static int match_frame(const char *name, void *user) {
    const range_match *m = user;
    long k = frame_index(name);
    return k >= m->a && k <= m->b;
}

static int match_part(const char *name, void *user) {
    const range_match *m = user;
    return !strncmp(name, m->part, strlen(m->part));
}

static int match_top(const char *name, void *user) {
    (void)user;
    return !strcmp(name, "frames.json") || !strcmp(name, "frames.csv") ||
           !strcmp(name, "keyframes.png");
}

static int match_video(const char *name, void *user) { return !strcmp(name, (const char *)user); }

/* removes what earlier processes left half-written: a temporary of this range can only be an
 * earlier holder's (this process holds the range's lock); the directory's own files only when
 * the process that made them is gone */
static void remove_stale(const rr_replay_seq *s, const rr_replay_opts *o) {
    range_match m = {s->first, s->last, ""};
    snprintf(m.part, sizeof m.part, "part_%06ld-%06ld.", s->first, s->last);
    char dir[1100];
    snprintf(dir, sizeof dir, "%.1000s/frames", s->outdir);
    rj_remove_temps(dir, match_frame, &m, 1);
    snprintf(dir, sizeof dir, "%.1000s/journal", s->outdir);
    rj_remove_temps(dir, match_part, &m, 1);
    rj_remove_temps(s->outdir, match_top, NULL, 0);
    if (o->video) {
        char vdir[1100];
        rr_path_dirname(o->video, vdir, sizeof vdir);
        const char *base = strrchr(o->video, '/');
        base = base ? base + 1 : o->video;
        rj_remove_temps(vdir, match_video, (void *)base, 0);
    }
}

/* another process drawing frames that overlap a..b (a different split) */
static int overlapping_holder(const char *outdir, long a, long b, long *pid, long *oa, long *ob) {
    char jdir[1100];
    snprintf(jdir, sizeof jdir, "%.1000s/journal", outdir);
    DIR *dd = opendir(jdir);
    if (!dd)
        return 0;
    struct dirent *e;
    int found = 0;
    while (!found && (e = readdir(dd))) {
        long x, y;
        char tail[16];
        if (sscanf(e->d_name, "part_%ld-%ld.%15s", &x, &y, tail) != 3 || strcmp(tail, "lock") ||
            (x == a && y == b) || y < a || x > b)
            continue;
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", jdir, e->d_name);
        if (rr_lock_held(p, pid)) {
            *oa = x;
            *ob = y;
            found = 1;
        }
    }
    closedir(dd);
    return found;
}

/* with force: the journal of every other part that overlaps a..b goes (its frames are being
 * redrawn), and frames.json (the set is no longer what it described) */
static void remove_overlapping_parts(const char *outdir, long a, long b) {
    char jdir[1100];
    snprintf(jdir, sizeof jdir, "%.1000s/journal", outdir);
    DIR *dd = opendir(jdir);
    if (!dd)
        return;
    struct dirent *e;
    while ((e = readdir(dd))) {
        long x, y;
        char tail[16];
        if (sscanf(e->d_name, "part_%ld-%ld.%15s", &x, &y, tail) != 3 || strchr(tail, '.') ||
            !strcmp(tail, "lock") || (x == a && y == b) || y < a || x > b)
            continue;
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", jdir, e->d_name);
        unlink(p);
    }
    closedir(dd);
    char p[1100];
    snprintf(p, sizeof p, "%.1000s/frames.json", outdir);
    unlink(p);
}

/* resume: compares the render with the journal's and keeps the frames that match their
 * records */
static int resume_check(rr_replay_seq *s, json_object *now, rr_diag *d) {
    char p[1400];
    rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "json");
    json_object *was = NULL;
    int st = rj_read_json(p, &was, NULL);
    if (st == RR_ENOTFOUND) {
        /* another split of the frames, or another render (other fps, time range: other
         * count): the settings that differ are named */
        long oa, ob;
        char jdir[1100], other[1400] = "";
        snprintf(jdir, sizeof jdir, "%.1000s/journal", s->outdir);
        DIR *dd = opendir(jdir);
        struct dirent *e;
        while (dd && (e = readdir(dd))) {
            char tail[16];
            /* other shards of the same split (disjoint ranges) are no concern */
            if (sscanf(e->d_name, "part_%ld-%ld.%15s", &oa, &ob, tail) == 3 &&
                !strcmp(tail, "json") && !(ob < s->first || oa > s->last)) {
                snprintf(other, sizeof other, "%s/%s", jdir, e->d_name);
                break;
            }
        }
        if (dd)
            closedir(dd);
        if (!other[0])
            return RR_OK; /* nothing recorded for this range yet: all of it is drawn */
        if (rj_read_json(other, &was, NULL) == RR_OK) {
            json_object *wr = NULL;
            char why[1024] = "";
            static const char *const skip[] = {"video", NULL};
            int nd = json_object_object_get_ex(was, "render", &wr)
                         ? rj_json_diff(now, wr, skip, why, sizeof why)
                         : 0;
            json_object_put(was);
            if (nd > 0) {
                rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                            "--resume: %s holds a render with other settings: %s; render into "
                            "another directory, or use --force to start again",
                            s->outdir, why);
                return RR_EINVAL;
            }
        }
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "--resume: %s holds frames %ld..%ld of another split of the render; resume "
                    "with the same --frames / --shard, or use --force",
                    s->outdir, oa, ob);
        return RR_EINVAL;
    }
    if (st) {
        rr_diag_set(d, p, 0, NULL, NULL, NULL, "--resume: the journal cannot be read");
        return st;
    }
    json_object *wr = NULL;
    char why[1024] = "";
    static const char *const skip[] = {"video", NULL};
    if (!json_object_object_get_ex(was, "render", &wr) ||
        rj_json_diff(now, wr, skip, why, sizeof why) > 0) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "--resume: %s holds a render with other settings: %s; render into another "
                    "directory, or use --force to start again",
                    s->outdir, why[0] ? why : "the journal is damaged");
        json_object_put(was);
        return RR_EINVAL;
    }
    json_object_put(was);
    long n = s->last - s->first + 1;
    rj_rec *recs = calloc((size_t)n, sizeof *recs);
    if (!recs)
        return RR_ENOMEM;
    rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "log");
    if ((st = rj_log_read(p, s->first, s->last, recs, d))) {
        free(recs);
        return st;
    }
    for (long i = 0; i < n; i++) {
        char fp[1100], sha[65];
        long long size;
        rj_frame_path(fp, sizeof fp, s->outdir, s->first + i);
        int on_disk = rj_file_hash(fp, &size, sha, NULL) == RR_OK;
        if (on_disk && recs[i].have && recs[i].size == size && !strcmp(recs[i].sha, sha)) {
            s->have[i] = 1;
            s->reused++;
        } else if (on_disk) {
            unlink(fp); /* damaged, or never recorded: drawn again */
            s->redrawn++;
        }
    }
    free(recs);
    return RR_OK;
}

/* the journal of the range: lock, refusal / force / resume, description, the record log */
static int open_journal(rr_replay_seq *s, const rr_replay_seq_spec *spec, const rr_replay_opts *o,
                        rr_diag *d) {
    char p[1400], jdir[1100];
    snprintf(jdir, sizeof jdir, "%.1000s/journal", s->outdir);
    int st;
    if ((st = rr_mkdirs(jdir, d)))
        return st;
    rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "lock");
    if ((st = rr_lock_acquire(&s->lock, p, d))) {
        if (st == RR_EEXIST) {
            long pid = 0;
            rr_lock_held(p, &pid);
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                        "another rollreplay (pid %ld) is drawing frames %ld..%ld into %s; wait "
                        "for it or stop it",
                        pid, s->first, s->last, s->outdir);
        }
        return st;
    }
    long pid = 0, oa = 0, ob = 0;
    if (overlapping_holder(s->outdir, s->first, s->last, &pid, &oa, &ob)) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "another rollreplay (pid %ld) is drawing frames %ld..%ld into %s, which "
                    "overlap frames %ld..%ld",
                    pid, oa, ob, s->outdir, s->first, s->last);
        return RR_EEXIST;
    }
    json_object *now = json_tokener_parse(spec->render_json);
    if (!now)
        return RR_EINVAL;
    remove_stale(s, o);
    int whole = s->first == 0 && s->last == s->count - 1;
    if (o->resume) {
        st = resume_check(s, now, d);
    } else {
        st = prepare_dir(s->sink.frame_dir, o->force, s->first, s->last, s->count, whole, d);
        if (!st && o->force)
            remove_overlapping_parts(s->outdir, s->first, s->last);
        if (!st) { /* a fresh range: its earlier records no longer hold */
            rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "log");
            unlink(p);
            rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "csv");
            unlink(p);
        }
    }
    if (!st) {
        /* the description first, then records: a record always has its render */
        json_object *man = json_object_new_object();
        json_object_object_add(man, "format", json_object_new_int(1));
        json_object_object_add(man, "first", json_object_new_int64(s->first));
        json_object_object_add(man, "last", json_object_new_int64(s->last));
        json_object_object_add(man, "render", json_object_get(now));
        rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "json");
        st = rj_write_json(p, man, d);
        json_object_put(man);
    }
    json_object_put(now);
    if (st)
        return st;
    rj_part_path(p, sizeof p, s->outdir, s->first, s->last, "log");
    s->log_fd = open(p, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (s->log_fd < 0) {
        rr_diag_set(d, p, 0, NULL, NULL, NULL, "cannot open the journal: %s", strerror(errno));
        return RR_EIO;
    }
    return RR_OK;
}

int rr_replay_seq_open(rr_replay_seq **out, const char *outdir, int w, int h,
                       const rr_replay_seq_spec *spec, const rr_replay_opts *o,
                       const char *gl_renderer, const char *gl_version, rr_diag *d) {
    RR_ASSERT(out && outdir && spec && o);
    *out = NULL;
    if (!o->png && !o->video) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "no PNG frames and no video: nothing to write");
        return RR_EINVAL;
    }
    if (o->resume && !o->png) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "--resume needs the PNG frames (a render with --no-frames keeps nothing to "
                    "resume from)");
        return RR_EINVAL;
    }
    if (o->resume && o->force) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "--resume keeps frames, --force redraws them: give one of them");
        return RR_EINVAL;
    }
    if (strlen(outdir) > 1000) {
        rr_diag_set(d, outdir, 0, NULL, "a directory name shorter than 1000 characters", NULL,
                    NULL);
        return RR_EINVAL;
    }
    if (spec->count < 1 || spec->first < 0 || spec->last >= spec->count ||
        spec->first > spec->last) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "frames %ld..%ld of a render of %ld frames",
                    spec->first, spec->last, spec->count);
        return RR_EINVAL;
    }
    rr_replay_seq *s = calloc(1, sizeof *s);
    if (!s)
        return RR_ENOMEM;
    s->lock.fd = -1;
    s->log_fd = -1;
    s->count = spec->count;
    s->first = spec->first;
    s->last = spec->last;
    s->w = w;
    s->h = h;
    s->fps = o->fps;
    s->progress = o->progress;
    s->progress_user = o->progress_user;
    snprintf(s->outdir, sizeof s->outdir, "%s", outdir);
    snprintf(s->gl_renderer, sizeof s->gl_renderer, "%s", gl_renderer ? gl_renderer : "");
    snprintf(s->gl_version, sizeof s->gl_version, "%s", gl_version ? gl_version : "");
    s->sink.png = o->png;
    s->sink.png_level = o->png_level;
    int st;
    char framedir[1100];
    snprintf(framedir, sizeof framedir, "%s/frames", outdir);
    if ((st = rr_mkdirs(o->png ? framedir : outdir, d)))
        goto fail;
    if (o->png)
        snprintf(s->sink.frame_dir, sizeof s->sink.frame_dir, "%.1010s", framedir);
    if (spec->render_json && o->png) {
        s->journaled = 1;
        s->have = calloc((size_t)(s->last - s->first + 1), 1);
        if (!s->have) {
            st = RR_ENOMEM;
            goto fail;
        }
        if ((st = open_journal(s, spec, o, d)))
            goto fail;
        s->done = s->reused;
    } else if (o->png && (st = prepare_dir(framedir, o->force, s->first, s->last, s->count,
                                           s->first == 0 && s->last == s->count - 1, d))) {
        goto fail;
    }
    if (o->video) {
        rr_video_opts vo = o->video_opts;
        vo.fps = o->fps;
        if ((st = rr_video_open(&s->sink.video, o->video, w, h, &vo, d)))
            goto fail;
    }
    if ((st = rr_frame_writer_create(&s->fw, w, h, seq_write, s)))
        goto fail;
    s->t_open = rr_clock_s();
    report(s, RR_REPLAY_START);
    *out = s;
    return RR_OK;
fail:
    rr_replay_seq_destroy(s);
    return st;
}

const char *rr_replay_seq_frame_dir(const rr_replay_seq *s) { return s->sink.frame_dir; }

int rr_replay_seq_have(const rr_replay_seq *s, long j) {
    return s->have && j >= s->first && j <= s->last && s->have[j - s->first];
}

long rr_replay_seq_reused(const rr_replay_seq *s) { return s->reused; }
long rr_replay_seq_redrawn(const rr_replay_seq *s) { return s->redrawn; }
long rr_replay_seq_done(const rr_replay_seq *s) { return s->done; }

rr_image *rr_replay_seq_acquire(rr_replay_seq *s) { return rr_frame_writer_acquire(s->fw); }

int rr_replay_seq_submit(rr_replay_seq *s, long j, rr_diag *d) {
    int st = rr_frame_writer_submit(s->fw, j);
    if (st) {
        if (d)
            *d = s->sink.d;
        return st;
    }
    s->done++;
    report(s, RR_REPLAY_FRAME);
    return RR_OK;
}

int rr_replay_seq_keep(rr_replay_seq *s, long j, rr_diag *d) {
    if (!s->sink.video) { /* nothing to pass it on to */
        report(s, RR_REPLAY_FRAME);
        return RR_OK;
    }
    /* the video needs every frame: the kept one is read back */
    char p[1100];
    rj_frame_path(p, sizeof p, s->outdir, j);
    rr_image img;
    int st = rr_png_read(p, &img, d);
    if (st)
        return st;
    rr_image *dst = rr_frame_writer_acquire(s->fw);
    if (img.w != dst->w || img.h != dst->h) {
        rr_diag_set(d, p, 0, NULL, NULL, NULL, "frame is %dx%d, the render %dx%d", img.w, img.h,
                    dst->w, dst->h);
        rr_image_free(&img);
        return RR_EINVAL;
    }
    for (int y = 0; y < img.h; y++)
        memcpy(dst->rgba + (size_t)y * dst->stride, img.rgba + (size_t)y * img.stride,
               4 * (size_t)img.w);
    rr_image_free(&img);
    st = rr_frame_writer_submit(s->fw, j);
    if (st && d)
        *d = s->sink.d;
    if (!st)
        report(s, RR_REPLAY_FRAME);
    return st;
}

int rr_replay_seq_end_frames(rr_replay_seq *s, rr_diag *d) {
    int st = rr_frame_writer_flush(s->fw);
    if (st) {
        if (d)
            *d = s->sink.d;
        return st;
    }
    rr_video_end_input(s->sink.video);
    return RR_OK;
}

int rr_replay_seq_finish(rr_replay_seq *s, rr_replay_seq_stats *stats, rr_diag *d) {
    int st = rr_replay_seq_end_frames(s, d);
    if (st)
        return st;
    double finish_ms = 0;
    if (s->sink.video) {
        /* ffmpeg finishes the file (encoder delay) and it is renamed into place */
        double tv = rr_clock_s();
        rr_video *v = s->sink.video;
        s->sink.video = NULL;
        if ((st = rr_video_close(v, d)))
            return st;
        finish_ms = 1e3 * (rr_clock_s() - tv);
    }
    if (stats) {
        stats->png_ms = s->sink.png_ms;
        stats->video_ms = s->sink.video_ms;
        stats->writer_busy_ms = rr_frame_writer_busy_ms(s->fw);
        stats->video_finish_ms = finish_ms;
        stats->wall_s = rr_clock_s() - s->t_open;
    }
    report(s, RR_REPLAY_FINISH);
    return RR_OK;
}

void rr_replay_seq_stop(rr_replay_seq *s) {
    if (!s)
        return;
    if (s->fw)
        rr_frame_writer_flush(s->fw); /* the frame being written is committed and recorded */
    rr_video_abort(s->sink.video);    /* ffmpeg stopped, its temporary file removed */
    s->sink.video = NULL;
}

void rr_replay_seq_destroy(rr_replay_seq *s) {
    if (!s)
        return;
    rr_replay_seq_stop(s);
    rr_frame_writer_destroy(s->fw);
    if (s->log_fd >= 0)
        close(s->log_fd);
    rr_lock_release(&s->lock);
    free(s->have);
    free(s);
}
