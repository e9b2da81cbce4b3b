/* replay_journal.c - the record of a frame range on disk, made so that the state after a crash
 * (SIGKILL, power loss) is enough to resume by construction:
 *   DIR/journal/part_A-B.json  what is rendered (frames.json's content for the whole render),
 *                              written before the first frame of the range
 *   DIR/journal/part_A-B.log   one JSON line per frame {"frame", "bytes", "sha256"}, appended
 *                              after the frame was written, fsynced and renamed into place
 *   DIR/journal/part_A-B.csv   the range's frames.csv rows, written when the range is done
 *   DIR/journal/part_A-B.lock  flock lock of the process drawing the range (rr_lock)
 * A frame on disk without a record, or whose size or hash differs from its record, is not
 * trusted. Assembly checks that the parts tile 0..count-1 and writes DIR/frames.csv and
 * DIR/frames.json from them, so a single process and merged shards give the same bytes. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "replay_internal.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

void rj_part_path(char *buf, size_t n, const char *outdir, long a, long b, const char *ext) {
    snprintf(buf, n, "%s/journal/part_%06ld-%06ld.%s", outdir, a, b, ext);
}

void rj_frame_path(char *buf, size_t n, const char *outdir, long j) {
    snprintf(buf, n, "%s/frames/frame_%06ld.png", outdir, j);
}

int rj_file_hash(const char *path, long long *size, char sha[65], rr_diag *d) {
    struct stat sb;
    if (stat(path, &sb) != 0) {
        int e = errno;
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "%s", strerror(e));
        return e == ENOENT ? RR_ENOTFOUND : RR_EIO;
    }
    *size = (long long)sb.st_size;
    return rr_file_sha256(path, sha, d);
}

int rj_log_append(int fd, long j, long long size, const char *sha) {
    char line[160];
    int n = snprintf(line, sizeof line, "{\"frame\": %ld, \"bytes\": %lld, \"sha256\": \"%s\"}\n",
                     j, size, sha);
    if (n <= 0 || (size_t)n >= sizeof line)
        return RR_EINVAL;
    return write(fd, line, (size_t)n) == n ? RR_OK : RR_EIO;
}

int rj_log_read(const char *path, long a, long b, rj_rec *recs, rr_diag *d) {
    memset(recs, 0, (size_t)(b - a + 1) * sizeof *recs);
    int ost = RR_EIO;
    rr_diag ld;
    rr_diag_clear(&ld);
    FILE *f = rr_fopen_regular(path, &ost, &ld); /* a FIFO never blocks */
    if (!f) {
        if (ost == RR_ENOTFOUND)
            return RR_OK;
        if (d)
            *d = ld;
        return RR_EIO;
    }
    char *line = NULL;
    size_t cap = 0;
    while (getline(&line, &cap, f) > 0) {
        size_t len = strlen(line);
        if (len == 0 || line[len - 1] != '\n')
            continue; /* torn last line: the record was not finished */
        json_object *o = json_tokener_parse(line), *jf, *jb, *js;
        if (o && json_object_object_get_ex(o, "frame", &jf) &&
            json_object_object_get_ex(o, "bytes", &jb) &&
            json_object_object_get_ex(o, "sha256", &js) && json_object_is_type(jf, json_type_int) &&
            json_object_is_type(jb, json_type_int) && json_object_is_type(js, json_type_string) &&
            json_object_get_string_len(js) == 64) {
            long j = (long)json_object_get_int64(jf);
            if (j >= a && j <= b) {
                rj_rec *r = &recs[j - a];
                r->have = 1;
                r->size = (long long)json_object_get_int64(jb);
                snprintf(r->sha, sizeof r->sha, "%s", json_object_get_string(js));
            }
        }
        json_object_put(o);
    }
    free(line);
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "read error");
        return RR_EIO;
    }
    return RR_OK;
}

/* a temporary: rr_wfile's (".NAME.PID.HEX.tmp"), or the older "NAME.tmp.PID" of an earlier
 * version's directory */
static int temp_name(const char *s, char *name, size_t n, long *pid) {
    if (rr_wfile_temp_parse(s, name, n, pid))
        return 1;
    const char *t = strstr(s, ".tmp.");
    if (!t)
        return 0;
    const char *p = t + 5;
    char *end = NULL;
    long v = strtol(p, &end, 10);
    if (end == p || *end || v <= 0)
        return 0;
    if ((size_t)(t - s) >= n)
        return 0;
    memcpy(name, s, (size_t)(t - s));
    name[t - s] = '\0';
    *pid = v;
    return 1;
}

int rj_remove_temps(const char *dir, rj_match_fn match, void *user, int any_pid) {
    DIR *dd = opendir(dir);
    if (!dd)
        return 0;
    int removed = 0;
    struct dirent *e;
    while ((e = readdir(dd))) {
        char name[512];
        long pid;
        if (!temp_name(e->d_name, name, sizeof name, &pid) || !match(name, user))
            continue;
        if (pid == (long)getpid())
            continue; /* ours: removed by whoever made it */
        if (!any_pid && !(kill((pid_t)pid, 0) != 0 && errno == ESRCH))
            continue; /* a live process may still be writing it */
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        if (unlink(p) == 0)
            removed++;
    }
    closedir(dd);
    return removed;
}

static int write_json_fn(FILE *f, void *user) {
    const char *s = json_object_to_json_string_ext(
        user, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED | JSON_C_TO_STRING_NOSLASHESCAPE);
    if (fputs(s, f) < 0 || fputc('\n', f) == EOF)
        return RR_EIO;
    return RR_OK;
}

int rj_write_json(const char *path, json_object *o, rr_diag *d) {
    return rr_write_atomic(path, write_json_fn, o, d);
}

int rj_read_json(const char *path, json_object **out, rr_diag *d) {
    *out = NULL;
    struct stat sb;
    if (stat(path, &sb) != 0) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "%s", strerror(errno));
        return RR_ENOTFOUND;
    }
    json_object *o = json_object_from_file(path);
    if (!o || !json_object_is_type(o, json_type_object)) {
        json_object_put(o);
        rr_diag_set(d, path, 0, NULL, "a JSON object", NULL, "%s", json_util_get_last_err());
        return RR_EPARSE;
    }
    *out = o;
    return RR_OK;
}

static int skipped(const char *key, const char *const *skip) {
    for (int i = 0; skip && skip[i]; i++)
        if (!strcmp(key, skip[i]))
            return 1;
    return 0;
}

static void shorten(const char *s, char *buf, size_t n) {
    /* long values (hashes, paths) are cut to keep the message readable */
    size_t len = strlen(s);
    if (len > 40)
        snprintf(buf, n, "%.16s...%s", s, s + len - 8);
    else
        snprintf(buf, n, "%s", s);
}

static int diff_obj(json_object *now, json_object *was, const char *prefix, const char *const *skip,
                    char *buf, size_t n) {
    int k = 0;
    json_object_object_foreach(now, key, vnow) {
        if (skipped(key, skip))
            continue;
        json_object *vwas = NULL;
        int has = json_object_object_get_ex(was, key, &vwas);
        if (has && json_object_is_type(vnow, json_type_object) &&
            json_object_is_type(vwas, json_type_object)) {
            k += diff_obj(vnow, vwas, key, skip, buf, n);
            continue;
        }
        if (has && json_object_equal(vnow, vwas))
            continue;
        char a[64], b[64];
        shorten(json_object_to_json_string_ext(vnow, JSON_C_TO_STRING_PLAIN |
                                                         JSON_C_TO_STRING_NOSLASHESCAPE),
                a, sizeof a);
        shorten(has ? json_object_to_json_string_ext(vwas, JSON_C_TO_STRING_PLAIN |
                                                               JSON_C_TO_STRING_NOSLASHESCAPE)
                    : "(none)",
                b, sizeof b);
        size_t len = strlen(buf);
        snprintf(buf + len, n - len, "%s%s%s%s %s (was %s)", len ? "; " : "", prefix,
                 prefix[0] ? "." : "", key, a, b);
        k++;
    }
    return k;
}

int rj_json_diff(json_object *now, json_object *was, const char *const *skip, char *buf, size_t n) {
    buf[0] = '\0';
    return diff_obj(now, was, "", skip, buf, n);
}

/* ---------------------------------------------------------------- assembly */
typedef struct part {
    long a, b;
    json_object *man; /* part_A-B.json */
} part;

static int cmp_part(const void *x, const void *y) {
    const part *p = x, *q = y;
    return p->a < q->a ? -1 : p->a > q->a ? 1 : (p->b < q->b ? -1 : p->b > q->b);
}

/* the parts DIR/journal holds, sorted by first frame; *np = 0 when there are none */
static int list_parts(const char *outdir, part **out, int *np, rr_diag *d) {
    *out = NULL;
    *np = 0;
    char jdir[1100];
    snprintf(jdir, sizeof jdir, "%.1000s/journal", outdir);
    DIR *dd = opendir(jdir);
    if (!dd)
        return RR_OK;
    part *ps = NULL;
    int n = 0, cap = 0, st = RR_OK;
    struct dirent *e;
    while ((e = readdir(dd))) {
        long a, b;
        char tail[16];
        if (sscanf(e->d_name, "part_%ld-%ld.%15s", &a, &b, tail) != 3 || strcmp(tail, "json"))
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 8;
            part *np2 = realloc(ps, (size_t)cap * sizeof *ps);
            if (!np2) {
                st = RR_ENOMEM;
                break;
            }
            ps = np2;
        }
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", jdir, e->d_name);
        ps[n].a = a;
        ps[n].b = b;
        if ((st = rj_read_json(p, &ps[n].man, d)))
            break;
        n++;
    }
    closedir(dd);
    if (st) {
        for (int i = 0; i < n; i++)
            json_object_put(ps[i].man);
        free(ps);
        return st;
    }
    if (n)
        qsort(ps, (size_t)n, sizeof *ps, cmp_part);
    *out = ps;
    *np = n;
    return RR_OK;
}

static void free_parts(part *ps, int n) {
    for (int i = 0; i < n; i++)
        json_object_put(ps[i].man);
    free(ps);
}

static long get_long(json_object *o, const char *key) {
    json_object *v;
    return json_object_object_get_ex(o, key, &v) ? (long)json_object_get_int64(v) : -1;
}

typedef struct csv_cat {
    const char *outdir;
    const part *ps;
    int n;
    rr_diag *d;
} csv_cat;

/* DIR/frames.csv: the first part's header, then every part's rows in frame order */
static int write_csv_cat(FILE *f, void *user) {
    const csv_cat *c = user;
    for (int i = 0; i < c->n; i++) {
        char p[1400];
        rj_part_path(p, sizeof p, c->outdir, c->ps[i].a, c->ps[i].b, "csv");
        FILE *in = rr_fopen_regular(p, NULL, c->d); /* a FIFO never blocks */
        if (!in)
            return RR_EIO;
        char *line = NULL;
        size_t cap = 0;
        int first = 1;
        while (getline(&line, &cap, in) > 0) {
            if (first && i > 0) {
                first = 0;
                continue; /* the header once */
            }
            first = 0;
            fputs(line, f);
        }
        free(line);
        int bad = ferror(in);
        fclose(in);
        if (bad)
            return RR_EIO;
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

int rj_assemble(const char *outdir, int verify, long own_first, const char *video_path,
                const rr_video_opts *vo, const volatile sig_atomic_t *stop,
                rr_replay_check_result *res, rr_diag *d) {
    part *ps = NULL;
    int np = 0;
    unsigned char *owner = NULL; /* part index + 1 of each frame */
    rj_rec *recs = NULL;
    rr_video *video = NULL;
    json_object *out = NULL;
    rr_image img;
    memset(&img, 0, sizeof img);
    int st = list_parts(outdir, &ps, &np, d);
    if (st)
        goto done;
    if (!np) {
        rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                    "no journal of a render here (DIR/journal/part_*.json): not a frames "
                    "directory of rollreplay render/run, or rendered before journals");
        st = RR_ENOTFOUND;
        goto done;
    }
    /* one render: every part describes the same frames */
    json_object *frames0;
    if (!json_object_object_get_ex(ps[0].man, "render", &frames0) ||
        !json_object_is_type(frames0, json_type_object)) {
        rr_diag_set(d, outdir, 0, "render", "an object", NULL, "in journal part %06ld-%06ld",
                    ps[0].a, ps[0].b);
        st = RR_EPARSE;
        goto done;
    }
    for (int i = 1; i < np; i++) {
        json_object *fi;
        char why[1024];
        if (!json_object_object_get_ex(ps[i].man, "render", &fi) ||
            rj_json_diff(fi, frames0, NULL, why, sizeof why) ||
            rj_json_diff(frames0, fi, NULL, why, sizeof why)) {
            rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                        "parts %06ld-%06ld and %06ld-%06ld were rendered with other settings: %s",
                        ps[i].a, ps[i].b, ps[0].a, ps[0].b, why);
            st = RR_EINVAL;
            goto done;
        }
    }
    long count = get_long(frames0, "count");
    if (count < 1) {
        rr_diag_set(d, outdir, 0, "count", "a frame count >= 1", NULL, "in the journal");
        st = RR_EPARSE;
        goto done;
    }
    if (count > rr_limit_get(RR_LIMIT_FRAMES)->hi) { /* a journal's count is data */
        rr_diag_set(d, outdir, 0, "count", NULL, NULL,
                    "the journal says %ld frames, more than any render draws (--max-frames is at "
                    "most %ld)",
                    count, rr_limit_get(RR_LIMIT_FRAMES)->hi);
        st = RR_ERANGE;
        goto done;
    }
    res->count = count;
    res->parts = np;
    owner = calloc((size_t)count, 1);
    recs = calloc((size_t)count, sizeof *recs);
    if (!owner || !recs || np > 250) {
        st = np > 250 ? RR_ERANGE : RR_ENOMEM;
        if (np > 250)
            rr_diag_set(d, outdir, 0, NULL, "at most 250 parts", NULL, NULL);
        else
            rr_diag_set(d, outdir, 0, "count", NULL, NULL,
                        "the journal says %ld frames: out of memory for their records", count);
        goto done;
    }
    /* every index once */
    for (int i = 0; i < np; i++) {
        if (ps[i].a < 0 || ps[i].b >= count || ps[i].a > ps[i].b) {
            rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                        "journal part %06ld-%06ld lies outside the render's %ld frames", ps[i].a,
                        ps[i].b, count);
            st = RR_EINVAL;
            goto done;
        }
        for (long j = ps[i].a; j <= ps[i].b; j++) {
            if (owner[j]) {
                rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                            "frame %ld is drawn twice: by parts %06ld-%06ld and %06ld-%06ld", j,
                            ps[owner[j] - 1].a, ps[owner[j] - 1].b, ps[i].a, ps[i].b);
                st = RR_EINVAL;
                goto done;
            }
            owner[j] = (unsigned char)(i + 1);
        }
    }
    for (long j = 0; j < count; j++)
        if (!owner[j]) {
            long k = j;
            while (k + 1 < count && !owner[k + 1])
                k++;
            rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                        "frames %ld..%ld are missing: no part of the render covers them "
                        "(render them with --frames %ld:%ld)",
                        j, k, j, k);
            st = RR_EINVAL;
            goto done;
        }
    /* every part finished, none still drawing */
    for (int i = 0; i < np; i++) {
        char p[1400];
        long holder = 0;
        rj_part_path(p, sizeof p, outdir, ps[i].a, ps[i].b, "lock");
        if (ps[i].a != own_first && rr_lock_held(p, &holder)) {
            rr_diag_set(d, outdir, 0, NULL, NULL, NULL,
                        "frames %ld..%ld are still being drawn (pid %ld)", ps[i].a, ps[i].b,
                        holder);
            st = RR_EEXIST;
            goto done;
        }
        rj_part_path(p, sizeof p, outdir, ps[i].a, ps[i].b, "log");
        if ((st = rj_log_read(p, ps[i].a, ps[i].b, recs + ps[i].a, d)))
            goto done;
    }
    /* every frame there, as recorded */
    double t0 = rr_clock_s();
    for (long j = 0; j < count; j++) {
        char p[1100];
        rj_frame_path(p, sizeof p, outdir, j);
        const rj_rec *r = &recs[j];
        struct stat sb;
        if (!r->have || stat(p, &sb) != 0) {
            rr_diag_set(d, p, 0, NULL, NULL, NULL, "frame %ld is missing%s (part %06ld-%06ld)", j,
                        r->have ? "" : " or has no record", ps[owner[j] - 1].a, ps[owner[j] - 1].b);
            st = RR_EINVAL;
            goto done;
        }
        if ((long long)sb.st_size != r->size) {
            rr_diag_set(d, p, 0, NULL, NULL, NULL,
                        "frame %ld has %lld bytes, its record says %lld: damaged", j,
                        (long long)sb.st_size, r->size);
            st = RR_EINVAL;
            goto done;
        }
        if (verify) {
            char sha[65];
            if ((st = rr_file_sha256(p, sha, d)))
                goto done;
            if (strcmp(sha, r->sha)) {
                rr_diag_set(d, p, 0, NULL, NULL, NULL,
                            "frame %ld: SHA-256 %.12s... differs from its record %.12s...: "
                            "damaged",
                            j, sha, r->sha);
                st = RR_EINVAL;
                goto done;
            }
        }
    }
    res->verify_s = rr_clock_s() - t0;
    /* the video from the frames, in order */
    if (video_path) {
        double tv = rr_clock_s();
        rr_video_opts o;
        if (vo)
            o = *vo;
        else
            rr_video_opts_default(&o);
        json_object *v;
        o.fps = json_object_object_get_ex(frames0, "fps", &v) ? json_object_get_double(v) : 30;
        int w = (int)get_long(frames0, "width"), h = (int)get_long(frames0, "height");
        if ((st = rr_video_open(&video, video_path, w, h, &o, d)))
            goto done;
        for (long j = 0; j < count; j++) {
            if (stop && *stop) {
                st = RR_EINTERRUPTED;
                rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "interrupted");
                goto done;
            }
            char p[1100];
            rj_frame_path(p, sizeof p, outdir, j);
            rr_image_free(&img);
            if ((st = rr_png_read(p, &img, d)))
                goto done;
            if (img.w != w || img.h != h) {
                rr_diag_set(d, p, 0, NULL, NULL, NULL, "frame is %dx%d, the render %dx%d", img.w,
                            img.h, w, h);
                st = RR_EINVAL;
                goto done;
            }
            if ((st = rr_video_write(video, &img, d)))
                goto done;
        }
        rr_video *vv = video;
        video = NULL;
        if ((st = rr_video_close(vv, d)))
            goto done;
        if (stop && *stop) { /* stopped while ffmpeg finished: no half-made result */
            unlink(video_path);
            st = RR_EINTERRUPTED;
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "interrupted");
            goto done;
        }
        res->video_s = rr_clock_s() - tv;
    }
    /* frames.csv, then frames.json (last: it says the set is complete) */
    snprintf(res->csv_path, sizeof res->csv_path, "%.1080s/frames.csv", outdir);
    csv_cat cc = {outdir, ps, np, d};
    if ((st = rr_write_atomic(res->csv_path, write_csv_cat, &cc, d)))
        goto done;
    out = json_object_get(frames0);
    if (video_path)
        json_object_object_add(out, "video", json_object_new_string(video_path));
    json_object_object_add(out, "complete", json_object_new_boolean(1));
    json_object_object_add(out, "done", json_object_new_int64(count));
    snprintf(res->json_path, sizeof res->json_path, "%.1080s/frames.json", outdir);
    if ((st = rj_write_json(res->json_path, out, d)))
        goto done;
    st = RR_OK;
done:
    rr_video_abort(video);
    rr_image_free(&img);
    if (out)
        json_object_put(out);
    free(owner);
    free(recs);
    free_parts(ps, np);
    return st;
}
