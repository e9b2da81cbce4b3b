/* render_mesh_child.c - mesh files are untrusted input: assimp reads them in a child process
 * with resource limits, and the triangles come back over a pipe.
 *
 * Some files crash assimp (a null node in PreTransformVertices, reads past a buffer in the RAW
 * importer) or make it grow without bound (invalid/OutOfMemory.off of assimp's test models took
 * 12 GB in a minute); no post-processing flag catches all of them. So the import runs in a forked
 * child:
 *   - RLIMIT_AS: the parent's address space at fork time plus mo->import_mem_mib (so the limit
 *     means "what the import may add", also under ASan, whose shadow is reserved up front);
 *   - RLIMIT_CPU: mo->import_cpu_s (SIGXCPU), the hard limit a second later (SIGKILL);
 *   - a wall-clock limit in the parent (3 x CPU + 10 s: a file that blocks, like a FIFO, on a
 * loaded machine), after which the child is killed;
 *   - RLIMIT_CORE 0 and RLIMIT_FSIZE 0 (a crash leaves no core file, the import writes nothing),
 *     stdin/stdout on /dev/null, stderr into a pipe whose last line goes into the message, every
 *     other descriptor closed, default signal dispositions.
 * The reply is a header (magic, status, counts, metadata, the child's rr_diag) and the arrays of
 * mesh_raw. The parent trusts none of it: counts are bounded by the memory limit, every index
 * must name a vertex and every position be finite.
 *
 * fork() without exec: the child runs only this import and _exit()s. The renderer's context
 * may already have threads (llvmpipe); the child does not touch GL, and glibc keeps malloc
 * usable across fork. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "render_assimp.h"
#include "render_mesh.h"

#define REPLY_MAGIC 0x31525252u /* "RRR1" */

typedef struct reply_hdr {
    uint32_t magic;
    int32_t status;
    int64_t nverts, ntris;
    int32_t meta_up, meta_front;
    double meta_unit;
    rr_diag diag;
} reply_hdr;

static int write_all(int fd, const void *p, size_t n) {
    const char *c = p;
    while (n > 0) {
        ssize_t k = write(fd, c, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        c += k;
        n -= (size_t)k;
    }
    return 0;
}

/* the address space of this process, bytes (/proc/self/statm: size in pages); 0 if unknown */
static unsigned long long vm_bytes(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    if (!f)
        return 0;
    if (fscanf(f, "%llu", &pages) != 1)
        pages = 0;
    fclose(f);
    long ps = sysconf(_SC_PAGESIZE);
    return pages * (unsigned long long)(ps > 0 ? ps : 4096);
}

static void set_limit(int res, rlim_t soft, rlim_t hard) {
    struct rlimit rl = {soft, hard};
    (void)setrlimit(res, &rl);
}

/* the child: limits, import, reply, _exit; never returns */
static void child_main(int rfd, int efd, const char *path, const char *what,
                       unsigned long long as_bytes, int cpu_s) {
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXCPU, SIGCHLD, SIGALRM};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        signal(sigs[i], SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    int nul = open("/dev/null", O_RDWR);
    if (nul < 0 || dup2(nul, 0) < 0 || dup2(nul, 1) < 0 || dup2(efd, 2) < 0 || dup2(rfd, 3) < 0)
        _exit(126);
    /* descriptors 4 and up (the parent's outputs, locks, pipes to ffmpeg) are not the import's */
    if (close_range(4, ~0U, 0) != 0)
        for (int fd = 4; fd < 1024; fd++)
            (void)close(fd);
    set_limit(RLIMIT_CORE, 0, 0);
    set_limit(RLIMIT_FSIZE, 0, 0);
    set_limit(RLIMIT_CPU, (rlim_t)cpu_s, (rlim_t)cpu_s + 1);
    if (as_bytes > 0)
        set_limit(RLIMIT_AS, (rlim_t)as_bytes, (rlim_t)as_bytes);

    mesh_raw raw;
    reply_hdr h;
    memset(&h, 0, sizeof h);
    h.magic = REPLY_MAGIC;
    h.status = render_mesh_import_here(path, what, &raw, &h.diag);
    if (h.status == RR_OK) {
        h.nverts = raw.nverts;
        h.ntris = raw.ntris;
        h.meta_up = raw.meta_up;
        h.meta_front = raw.meta_front;
        h.meta_unit = raw.meta_unit;
    }
    size_t nv = (size_t)h.nverts, nt = (size_t)h.ntris;
    if (write_all(3, &h, sizeof h) ||
        (h.status == RR_OK &&
         (write_all(3, raw.vert, nv * 9 * sizeof(float)) || write_all(3, raw.has_normal, nv) ||
          write_all(3, raw.has_colour, nv) || write_all(3, raw.index, nt * 3 * sizeof(unsigned)))))
        _exit(125);
    _exit(0);
}

/* the last non-empty line of the child's stderr, without control characters */
static void last_line(const char *buf, size_t n, char *out, size_t on) {
    while (n > 0 && (buf[n - 1] == '\n' || buf[n - 1] == '\r' || buf[n - 1] == ' '))
        n--;
    size_t a = n;
    while (a > 0 && buf[a - 1] != '\n')
        a--;
    size_t k = 0;
    for (size_t i = a; i < n && k + 1 < on; i++)
        out[k++] = (unsigned char)buf[i] < 0x20 || buf[i] == 0x7f ? ' ' : buf[i];
    out[k] = '\0';
}

static int said_out_of_memory(const char *err) {
    return strstr(err, "bad_alloc") || strstr(err, "out of memory") ||
           strstr(err, "out-of-memory") || strstr(err, "Cannot allocate memory") ||
           strstr(err, "allocation-size-too-big");
}

static const char *sig_name(int sig, char *buf, size_t n) {
    const char *abbrev = sigabbrev_np(sig);
    const char *desc = strsignal(sig);
    snprintf(buf, n, "signal %d (SIG%s, %s)", sig, abbrev ? abbrev : "?", desc ? desc : "?");
    return buf;
}

/* checks the reply and moves it into raw */
static int take_reply(const char *path, const char *what, const unsigned char *buf, size_t n,
                      size_t cap, mesh_raw *raw, rr_diag *d) {
    reply_hdr h;
    memcpy(&h, buf, sizeof h);
    if (h.status != RR_OK) {
        if (d) {
            *d = h.diag;
            d->file[sizeof d->file - 1] = d->key[sizeof d->key - 1] = '\0';
            d->expected[sizeof d->expected - 1] = d->found[sizeof d->found - 1] = '\0';
            d->msg[sizeof d->msg - 1] = '\0';
        }
        return h.status > 0 && h.status <= RR_EINTERRUPTED ? h.status : RR_EPARSE;
    }
    size_t per_v = 9 * sizeof(float) + 2, per_t = 3 * sizeof(unsigned);
    if (h.nverts <= 0 || h.ntris <= 0 || h.nverts > INT_MAX / 9 || h.ntris > INT_MAX / 3 ||
        (size_t)h.nverts > cap / per_v || (size_t)h.ntris > cap / per_t ||
        n != sizeof h + (size_t)h.nverts * per_v + (size_t)h.ntris * per_t) {
        rr_diag_set(d, path, 0, what, "a mesh from the importer", "a reply that does not add up",
                    "%lld vertices, %lld triangles in %zu bytes", (long long)h.nverts,
                    (long long)h.ntris, n);
        return RR_EPARSE;
    }
    size_t nv = (size_t)h.nverts, nt = (size_t)h.ntris;
    raw->vert = malloc(nv * 9 * sizeof(float));
    raw->has_normal = malloc(nv);
    raw->has_colour = malloc(nv);
    raw->index = malloc(nt * 3 * sizeof(unsigned));
    if (!raw->vert || !raw->has_normal || !raw->has_colour || !raw->index) {
        render_mesh_raw_free(raw);
        return RR_ENOMEM;
    }
    const unsigned char *p = buf + sizeof h;
    memcpy(raw->vert, p, nv * 9 * sizeof(float));
    p += nv * 9 * sizeof(float);
    memcpy(raw->has_normal, p, nv);
    memcpy(raw->has_colour, p + nv, nv);
    memcpy(raw->index, p + 2 * nv, nt * 3 * sizeof(unsigned));
    for (size_t i = 0; i < nt * 3; i++)
        if (raw->index[i] >= nv) {
            rr_diag_set(d, path, 0, what, "triangles that index its vertices",
                        "an index past the last vertex", "triangle %zu", i / 3);
            render_mesh_raw_free(raw);
            return RR_EPARSE;
        }
    for (size_t i = 0; i < nv; i++) {
        const float *v = raw->vert + i * 9;
        if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2])) {
            rr_diag_set(d, path, 0, what, "finite vertex positions",
                        "a position that is not finite", "vertex %zu", i);
            render_mesh_raw_free(raw);
            return RR_EPARSE;
        }
    }
    raw->nverts = (long)nv;
    raw->ntris = (long)nt;
    raw->meta_up = h.meta_up >= -1 && h.meta_up <= 5 ? h.meta_up : -1;
    raw->meta_front = h.meta_front >= -1 && h.meta_front <= 5 ? h.meta_front : -1;
    raw->meta_unit = isfinite(h.meta_unit) && h.meta_unit > 0 ? h.meta_unit : 0;
    return RR_OK;
}

int render_mesh_import(const char *path, const char *what, const rr_mesh_opts *mo, mesh_raw *raw,
                       rr_diag *d) {
    memset(raw, 0, sizeof *raw);
    raw->meta_up = raw->meta_front = -1;
    if (mo && mo->import_in_process)
        return render_mesh_import_here(path, what, raw, d);
    if (!path || !*path || access(path, R_OK) != 0) {
        rr_diag_set(d, path, 0, what, "a readable mesh file", "no such file", NULL);
        return RR_ENOTFOUND;
    }
    /* libassimp is opened here, in the parent, once (render_assimp.c): every child inherits it
     * and its address-space limit counts it as the parent's */
    int lst = render_assimp_load(d);
    if (lst != RR_OK)
        return lst;
    int mib = mo && mo->import_mem_mib > 0 ? mo->import_mem_mib : RR_MESH_IMPORT_MIB;
    int cpu_s = mo && mo->import_cpu_s > 0 ? mo->import_cpu_s : RR_MESH_IMPORT_CPU_S;
    double wall_s = 3.0 * cpu_s + 10.0;
    size_t cap = (size_t)mib << 20;
    unsigned long long vm = vm_bytes();
    unsigned long long as_bytes = vm > 0 ? vm + ((unsigned long long)mib << 20) : 0;

    int rp[2], ep[2];
    if (pipe2(rp, O_CLOEXEC) != 0) {
        rr_diag_set(d, path, 0, what, NULL, NULL, "pipe: %s", strerror(errno));
        return RR_EIO;
    }
    if (pipe2(ep, O_CLOEXEC) != 0) {
        rr_diag_set(d, path, 0, what, NULL, NULL, "pipe: %s", strerror(errno));
        close(rp[0]);
        close(rp[1]);
        return RR_EIO;
    }
    pid_t pid = fork();
    if (pid < 0) {
        rr_diag_set(d, path, 0, what, NULL, NULL, "fork: %s", strerror(errno));
        close(rp[0]);
        close(rp[1]);
        close(ep[0]);
        close(ep[1]);
        return RR_EIO;
    }
    if (pid == 0)
        child_main(rp[1], ep[1], path, what, as_bytes, cpu_s);
    close(rp[1]);
    close(ep[1]);

    /* read the reply and the child's stderr until both close, the reply outgrows the memory
     * limit, or the wall clock runs out */
    unsigned char *buf = NULL;
    size_t n = 0, cap_buf = 0;
    char err[4096];
    size_t en = 0;
    int over = 0, timed_out = 0, st = RR_OK;
    double deadline = rr_clock_s() + wall_s;
    struct pollfd pf[2] = {{rp[0], POLLIN, 0}, {ep[0], POLLIN, 0}};
    while (pf[0].fd >= 0 || pf[1].fd >= 0) {
        double left = deadline - rr_clock_s();
        if (left <= 0) {
            timed_out = 1;
            break;
        }
        int r = poll(pf, 2, (int)(left * 1000.0) + 1);
        if (r < 0 && errno == EINTR)
            continue;
        if (r < 0) {
            st = RR_EIO;
            break;
        }
        if (pf[0].fd >= 0 && pf[0].revents) {
            if (n == cap_buf) {
                size_t nc = cap_buf ? 2 * cap_buf : 65536;
                unsigned char *nb = nc <= cap + sizeof(reply_hdr) + 65536 ? realloc(buf, nc) : NULL;
                if (!nb) {
                    over = 1;
                    break;
                }
                buf = nb;
                cap_buf = nc;
            }
            ssize_t k = read(rp[0], buf + n, cap_buf - n);
            if (k > 0)
                n += (size_t)k;
            else if (k == 0 || errno != EINTR) {
                close(rp[0]);
                pf[0].fd = -1;
            }
        }
        if (pf[1].fd >= 0 && pf[1].revents) {
            char tmp[1024];
            ssize_t k = read(ep[0], tmp, sizeof tmp);
            if (k > 0) {
                /* keep the last sizeof err bytes */
                size_t kk = (size_t)k;
                if (en + kk > sizeof err) {
                    size_t drop = en + kk - sizeof err;
                    if (drop > en)
                        drop = en;
                    memmove(err, err + drop, en - drop);
                    en -= drop;
                }
                memcpy(err + en, tmp + (kk > sizeof err ? kk - sizeof err : 0),
                       kk > sizeof err ? sizeof err : kk);
                en += kk > sizeof err ? sizeof err : kk;
            } else if (k == 0 || errno != EINTR) {
                close(ep[0]);
                pf[1].fd = -1;
            }
        }
    }
    if (pf[0].fd >= 0 || pf[1].fd >= 0)
        kill(pid, SIGKILL);
    if (pf[0].fd >= 0)
        close(pf[0].fd);
    if (pf[1].fd >= 0)
        close(pf[1].fd);
    int ws = 0;
    while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
        ;
    char said[256], sig[96], text[sizeof err + 1];
    memcpy(text, err, en);
    text[en] = '\0';
    last_line(err, en, said, sizeof said);
    char tail[300] = "";
    if (said[0])
        snprintf(tail, sizeof tail, "; it said: %s", said);

    if (st == RR_EIO)
        rr_diag_set(d, path, 0, what, NULL, NULL, "poll: %s", strerror(errno));
    else if (timed_out)
        rr_diag_set(d, path, 0, what, "an import within the wall-clock limit",
                    "an importer still running",
                    "stopped after %.0f s (limits: %d CPU s, wall "
                    "3 x CPU + 10 s)%s",
                    wall_s, cpu_s, tail);
    else if (over)
        rr_diag_set(d, path, 0, what, "a mesh within the import memory limit", "a larger reply",
                    "over %d MiB%s", mib, tail);
    else if (WIFSIGNALED(ws) && (WTERMSIG(ws) == SIGINT || WTERMSIG(ws) == SIGTERM)) {
        rr_diag_set(d, path, 0, what, NULL, NULL, "import stopped by %s",
                    sig_name(WTERMSIG(ws), sig, sizeof sig));
        st = RR_EINTERRUPTED;
    } else if (WIFSIGNALED(ws) && (WTERMSIG(ws) == SIGXCPU || WTERMSIG(ws) == SIGKILL))
        rr_diag_set(d, path, 0, what, "an import within the CPU time limit",
                    "an importer that ran past it", "%s after %d CPU s (--mesh-cpu)%s",
                    sig_name(WTERMSIG(ws), sig, sizeof sig), cpu_s, tail);
    else if (WIFSIGNALED(ws) && said_out_of_memory(text))
        rr_diag_set(d, path, 0, what, "an import within the address-space limit",
                    "an importer out of memory", "%s at %d MiB (--mesh-memory)%s",
                    sig_name(WTERMSIG(ws), sig, sizeof sig), mib, tail);
    else if (WIFSIGNALED(ws))
        rr_diag_set(d, path, 0, what, "a mesh file assimp can read", "a crash of the importer",
                    "%s%s", sig_name(WTERMSIG(ws), sig, sizeof sig), tail);
    else if (!WIFEXITED(ws) || WEXITSTATUS(ws) != 0 || n < sizeof(reply_hdr) ||
             ((const reply_hdr *)(const void *)buf)->magic != REPLY_MAGIC) {
        int oom = said_out_of_memory(text);
        rr_diag_set(d, path, 0, what,
                    oom ? "an import within the address-space limit"
                        : "a mesh file assimp can read",
                    oom ? "an importer out of memory" : "an importer that gave no result",
                    "exit status %d%s%s", WIFEXITED(ws) ? WEXITSTATUS(ws) : -1,
                    oom ? " at the limit" : "", tail);
    } else {
        st = take_reply(path, what, buf, n, cap, raw, d);
        if (st != RR_OK && d && said_out_of_memory(d->msg)) {
            /* assimp caught its own std::bad_alloc at the RLIMIT_AS limit */
            char m[sizeof d->msg];
            snprintf(m, sizeof m, "%.400s at the limit of %d MiB (--mesh-memory)", d->msg, mib);
            rr_diag_set(d, path, 0, what, "an import within the address-space limit",
                        "an importer out of memory", "%s", m);
        }
        free(buf);
        return st;
    }
    free(buf);
    return st == RR_EINTERRUPTED ? st : st == RR_EIO ? RR_EIO : RR_EPARSE;
}
