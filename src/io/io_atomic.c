/* io_atomic.c - the one safe-write helper (temp created O_CREAT|O_EXCL|O_NOFOLLOW under a random
 * name in the target's directory, fsync, rename or link, directory fsync; Redis rdbSave with a
 * temp that cannot be hijacked), the same for a directory written as a whole, mkdir -p and SHA-256
 * of input files (nettle). On any failure the destination is left as it was. */
#define _GNU_SOURCE /* getentropy, renameat2, nftw */
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include <nettle/sha2.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"
void rr_path_dirname(const char *path, char *buf, size_t n) {
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(buf, n, ".");
    else if (slash == path)
        snprintf(buf, n, "/");
    else
        snprintf(buf, n, "%.*s", (int)(slash - path), path);
}

const char *rr_wfile_strerror(int errnum) { return errnum ? strerror(errnum) : "write error"; }

/* 64 unpredictable bits: the kernel's entropy, or (where that fails) clock and address bits */
static unsigned long long random_bits(void) {
    unsigned long long r = 0;
    if (getentropy(&r, sizeof r) == 0)
        return r;
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    r = (unsigned long long)ts.tv_nsec * 0x9E3779B97F4A7C15ull ^ (unsigned long long)ts.tv_sec;
    r ^= (unsigned long long)(size_t)&r * 0xBF58476D1CE4E5B9ull ^ (unsigned long long)getpid();
    return r;
}

/* ".<name>.<pid>.<16 random hex>.tmp" beside path (rr_wfile_temp_parse reads it back) */
static void temp_name(const char *path, char *buf, size_t n) {
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    snprintf(buf, n, "%.*s.%s.%ld.%016llx.tmp", (int)(base - path), path, base, (long)getpid(),
             random_bits());
}

static int io_status(int e) { return e == ENOENT || e == ENOTDIR ? RR_ENOTFOUND : RR_EIO; }

int rr_wfile_open(rr_wfile *w, const char *path, int flags, rr_diag *d) {
    RR_ASSERT(w && path);
    memset(w, 0, sizeof *w);
    w->fd = -1;
    w->flags = flags;
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof w->path - 40 || path[n - 1] == '/') {
        rr_diag_set(d, path, 0, NULL, "a file path shorter than 984 bytes", NULL, NULL);
        return RR_EINVAL;
    }
    memcpy(w->path, path, n + 1);
    if (flags & RR_WRITE_NOREPLACE) {
        struct stat sb;
        if (lstat(path, &sb) == 0) {
            rr_diag_set(d, path, 0, NULL, NULL, NULL,
                        "exists; use --force to overwrite it or choose another output");
            return RR_EEXIST;
        }
    }
    char dir[1100];
    rr_path_dirname(path, dir, sizeof dir);
    for (int tries = 0; tries < 16; tries++) {
        temp_name(path, w->tmp, sizeof w->tmp); /* path < 984 bytes: the name always fits */
        w->fd = open(w->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (w->fd >= 0 || errno != EEXIST)
            break;
    }
    if (w->fd < 0) {
        int e = errno;
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot create a temporary file in %s: %s", dir,
                    strerror(e));
        w->tmp[0] = '\0';
        return io_status(e);
    }
    w->f = fdopen(w->fd, "wb");
    if (!w->f) {
        int e = errno;
        close(w->fd);
        unlink(w->tmp);
        w->fd = -1;
        w->tmp[0] = '\0';
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "fdopen: %s", strerror(e));
        return RR_ENOMEM;
    }
    return RR_OK;
}

int rr_wfile_temp_parse(const char *e, char *name, size_t n, long *pid) {
    /* ".<name>.<pid>.<16 hex>.tmp" */
    size_t len = strlen(e);
    if (len < 1 + 1 + 1 + 1 + 1 + 16 + 4 || e[0] != '.' || strcmp(e + len - 4, ".tmp"))
        return 0;
    const char *hex = e + len - 4 - 16;
    for (int i = 0; i < 16; i++)
        if (!isxdigit((unsigned char)hex[i]) || isupper((unsigned char)hex[i]))
            return 0;
    if (hex[-1] != '.')
        return 0;
    const char *p = hex - 2; /* last digit of the pid */
    while (p > e && isdigit((unsigned char)*p))
        p--;
    if (*p != '.' || p == hex - 2 || p <= e + 1)
        return 0;
    char *end;
    long v = strtol(p + 1, &end, 10);
    if (end != hex - 1 || v <= 0)
        return 0;
    size_t nl = (size_t)(p - (e + 1));
    if (nl >= n)
        return 0;
    memcpy(name, e + 1, nl);
    name[nl] = '\0';
    *pid = v;
    return 1;
}

void rr_wfile_abort(rr_wfile *w) {
    if (!w)
        return;
    if (w->f)
        fclose(w->f);
    else if (w->fd >= 0)
        close(w->fd);
    w->f = NULL;
    w->fd = -1;
    if (w->tmp[0])
        unlink(w->tmp);
    w->tmp[0] = '\0';
}

int rr_wfile_commit(rr_wfile *w, rr_diag *d) {
    RR_ASSERT(w && w->f);
    errno = 0;
    int bad = fflush(w->f) != 0 || ferror(w->f);
    if (!bad && !(w->flags & RR_WRITE_NOSYNC) && fsync(w->fd) != 0)
        bad = 1;
    int e = errno;
    if (fclose(w->f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    w->f = NULL;
    w->fd = -1;
    if (bad) {
        rr_diag_set(d, w->path, 0, NULL, NULL, NULL, "writing failed: %s", rr_wfile_strerror(e));
        unlink(w->tmp);
        w->tmp[0] = '\0';
        return RR_EIO;
    }
    if (w->flags & RR_WRITE_NOREPLACE) {
        /* link fails if the target exists, whoever created it meanwhile */
        if (link(w->tmp, w->path) != 0) {
            e = errno;
            unlink(w->tmp);
            w->tmp[0] = '\0';
            if (e == EEXIST) {
                rr_diag_set(d, w->path, 0, NULL, NULL, NULL,
                            "exists (created while this command wrote it); use --force to "
                            "overwrite it");
                return RR_EEXIST;
            }
            rr_diag_set(d, w->path, 0, NULL, NULL, NULL, "cannot create: %s", strerror(e));
            return RR_EIO;
        }
        unlink(w->tmp);
    } else if (rename(w->tmp, w->path) != 0) {
        e = errno;
        rr_diag_set(d, w->path, 0, NULL, NULL, NULL, "cannot replace: %s", strerror(e));
        unlink(w->tmp);
        w->tmp[0] = '\0';
        return RR_EIO;
    }
    w->tmp[0] = '\0';
    /* make the rename itself durable; failure here does not undo the write */
    char dir[1100];
    rr_path_dirname(w->path, dir, sizeof dir);
    int dfd = w->flags & RR_WRITE_NOSYNC ? -1 : open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
    return RR_OK;
}

/* ---------------------------------------------------------------- directories */
static int rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw) {
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path) == 0 || errno == ENOENT ? 0 : -1;
}

void rr_tempdir_remove(const char *tmp) {
    struct stat sb;
    if (!tmp || !tmp[0] || lstat(tmp, &sb) != 0)
        return;
    (void)nftw(tmp, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

int rr_tempdir_make(const char *path, char *tmp, size_t n, rr_diag *d) {
    RR_ASSERT(path && tmp && n > 0);
    tmp[0] = '\0';
    size_t len = strlen(path);
    while (len > 1 && path[len - 1] == '/')
        len--; /* "report/" is the directory "report" */
    if (len == 0 || len >= 984 || n < len + 40) {
        rr_diag_set(d, path, 0, NULL, "a directory path shorter than 984 bytes", NULL, NULL);
        return RR_EINVAL;
    }
    char p[1024];
    memcpy(p, path, len);
    p[len] = '\0';
    int e = 0;
    for (int tries = 0; tries < 16; tries++) {
        temp_name(p, tmp, n);
        if (mkdir(tmp, 0777) == 0)
            return RR_OK;
        e = errno;
        if (e != EEXIST)
            break;
    }
    char dir[1100];
    rr_path_dirname(p, dir, sizeof dir);
    rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot create a temporary directory in %s: %s", dir,
                strerror(e));
    tmp[0] = '\0';
    return io_status(e);
}

int rr_tempdir_commit(const char *tmp, const char *path, int flags, rr_diag *d) {
    RR_ASSERT(tmp && tmp[0] && path);
    int e = 0;
    /* absent, or an empty directory: the kernel replaces only that */
    if (rename(tmp, path) == 0)
        goto done;
    e = errno;
    if ((e == EEXIST || e == ENOTEMPTY || e == ENOTDIR || e == EISDIR) &&
        !(flags & RR_WRITE_NOREPLACE)) {
        /* one step: path names the new tree, tmp the old one (a symbolic link is swapped, never
         * followed) */
        if (renameat2(AT_FDCWD, tmp, AT_FDCWD, path, RENAME_EXCHANGE) == 0) {
            rr_tempdir_remove(tmp);
            goto done;
        }
        e = errno;
        if (e == EINVAL || e == ENOSYS) {
            /* no exchange on this file system: move the old tree onto an empty directory of our
             * own (a rename may replace only that), then the new one into place */
            char old[1100];
            if (rr_tempdir_make(path, old, sizeof old, NULL) == RR_OK) {
                if (rename(path, old) == 0) {
                    if (rename(tmp, path) == 0) {
                        rr_tempdir_remove(old);
                        goto done;
                    }
                    e = errno;
                    (void)rename(old, path);
                } else {
                    e = errno;
                }
                rr_tempdir_remove(old);
            }
        }
    }
    rr_tempdir_remove(tmp);
    struct stat sb;
    if ((e == EEXIST || e == ENOTEMPTY || e == ENOTDIR || e == EISDIR) && lstat(path, &sb) == 0) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL,
                    "exists (and is not an empty directory); use --force to replace it");
        return RR_EEXIST;
    }
    rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot put the directory in place: %s", strerror(e));
    return RR_EIO;
done : {
    char dir[1100];
    rr_path_dirname(path, dir, sizeof dir);
    int dfd = flags & RR_WRITE_NOSYNC ? -1 : open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)fsync(dfd);
        close(dfd);
    }
}
    return RR_OK;
}

int rr_write_atomic_ex(const char *path, int flags, rr_write_fn fn, void *user, rr_diag *d) {
    RR_ASSERT(path && fn);
    rr_wfile w;
    int st = rr_wfile_open(&w, path, flags, d);
    if (st != RR_OK)
        return st;
    errno = 0;
    st = fn(w.f, user);
    if (st != RR_OK) {
        int e = errno;
        if (d && !d->file[0] && !d->msg[0]) {
            if (st == RR_EIO && ferror(w.f))
                rr_diag_set(d, path, 0, NULL, NULL, NULL, "writing failed: %s",
                            rr_wfile_strerror(e));
            else
                rr_diag_set(d, path, 0, NULL, NULL, NULL, "writing failed: %s", rr_strerror(st));
        }
        rr_wfile_abort(&w);
        return st;
    }
    return rr_wfile_commit(&w, d);
}

int rr_write_atomic(const char *path, rr_write_fn fn, void *user, rr_diag *d) {
    return rr_write_atomic_ex(path, RR_WRITE_REPLACE, fn, user, d);
}

int rr_mkdirs(const char *path, rr_diag *d) {
    RR_ASSERT(path);
    char buf[1024];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf) {
        rr_diag_set(d, path, 0, NULL, "a directory path", n ? "a path too long" : "\"\"", NULL);
        return RR_EINVAL;
    }
    memcpy(buf, path, n + 1);
    /* create each prefix ending before a '/', then the whole path */
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0) {
            int e = errno;
            struct stat sb;
            if (e != EEXIST || stat(buf, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
                rr_diag_set(d, buf, 0, NULL, NULL, NULL, "cannot create directory: %s",
                            e == EEXIST ? "a file of that name exists" : strerror(e));
                return RR_EIO;
            }
        }
        buf[i] = c;
    }
    return RR_OK;
}

int rr_file_sha256(const char *path, char hex[65], rr_diag *d) {
    RR_ASSERT(path && hex);
    hex[0] = '\0';
    int ost = RR_EIO;
    FILE *f = rr_fopen_regular(path, &ost, d); /* a FIFO never blocks */
    if (!f)
        return ost;
    struct sha256_ctx ctx;
    sha256_init(&ctx);
    unsigned char buf[65536];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, f)) > 0)
        sha256_update(&ctx, got, buf);
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "read error");
        return RR_EIO;
    }
    unsigned char dig[SHA256_DIGEST_SIZE];
    sha256_digest(&ctx, sizeof dig, dig);
    rr_sha256_hex(dig, hex);
    return RR_OK;
}

void rr_sha256_hex(const unsigned char digest[32], char hex[65]) {
    static const char hx[] = "0123456789abcdef";
    for (int i = 0; i < 32; i++) {
        hex[2 * i] = hx[digest[i] >> 4];
        hex[2 * i + 1] = hx[digest[i] & 15];
    }
    hex[64] = '\0';
}
