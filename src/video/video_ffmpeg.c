/* video_ffmpeg.c - the ffmpeg child process: raw RGBX frames (the image's RGBA bytes, alpha
 * ignored: rgb0), top row first, on a Unix stream
 * socket as ffmpeg's stdin (send with MSG_NOSIGNAL: an ffmpeg that dies gives EPIPE, not a
 * SIGPIPE that would kill us), its stderr in an unlinked temp file that is read back on failure,
 * and the output in a temp file that we create (rr_wfile_open: O_EXCL|O_NOFOLLOW, random name)
 * and hand to ffmpeg as its descriptor 3 ("/dev/fd/3", seekable for +faststart), renamed into
 * place only when ffmpeg exits 0 (rr_wfile_commit).
 *
 * Command (H.264 case):
 *   ffmpeg -hide_banner -nostdin -loglevel error -f rawvideo -pix_fmt rgb0 -s WxH
 *          -framerate FPS -i pipe:0 -an -c:v libx264 -crf 20 -preset veryfast -threads 1
 *          -pix_fmt yuv420p -movflags +faststart -f mp4 -y TEMP
 * VP9 adds -b:v 0 (constant quality); GIF builds a palette (palettegen/paletteuse). */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_video.h"

extern char **environ;

#define MAX_ARGS 48
#define ARG_BUF 4096

struct rr_video {
    pid_t pid;
    int sock;         /* our end of ffmpeg's stdin */
    int errfd;        /* ffmpeg's stderr (unlinked temp file) */
    int w, h, ew, eh; /* frame size and the even size sent */
    rr_video_format fmt;
    unsigned char *rgb; /* one even-sized RGBX frame, for images that cannot be sent as they are */
    long frames;
    double busy_ms;
    int broken;   /* ffmpeg has gone */
    rr_wfile out; /* the temp the video goes to */
    char path[1024];
    char cmd[ARG_BUF];
};

void rr_video_opts_default(rr_video_opts *o) {
    memset(o, 0, sizeof *o);
    o->fps = 30;
    o->crf = 20;
}

static const char *ext_of(const char *path) {
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(path, '.');
    if (!dot || (slash && dot < slash))
        return "";
    return dot + 1;
}

int rr_video_format_from_path(const char *path, rr_video_format *f) {
    if (!path)
        return RR_EUNSUPPORTED;
    const char *e = ext_of(path);
    if (!strcasecmp(e, "mp4") || !strcasecmp(e, "m4v") || !strcasecmp(e, "mov"))
        *f = RR_VIDEO_MP4;
    else if (!strcasecmp(e, "webm"))
        *f = RR_VIDEO_WEBM;
    else if (!strcasecmp(e, "gif"))
        *f = RR_VIDEO_GIF;
    else
        return RR_EUNSUPPORTED;
    return RR_OK;
}

/* argv builder over one character buffer */
typedef struct argv_b {
    char *argv[MAX_ARGS + 1];
    int n;
    char buf[ARG_BUF];
    size_t used;
} argv_b;

static void arg(argv_b *a, const char *s) {
    size_t k = strlen(s) + 1;
    if (a->n >= MAX_ARGS || a->used + k > sizeof a->buf)
        return; /* cannot happen with the fixed set below; checked by the caller via n */
    memcpy(a->buf + a->used, s, k);
    a->argv[a->n++] = a->buf + a->used;
    a->argv[a->n] = NULL;
    a->used += k;
}

static void argf(argv_b *a, const char *fmt, double x) {
    char b[64];
    snprintf(b, sizeof b, fmt, x);
    arg(a, b);
}

/* the end of ffmpeg's stderr (last ~400 characters, one line) into d->msg */
static void read_stderr(int fd, char *out, size_t n) {
    out[0] = '\0';
    if (fd < 0)
        return;
    off_t end = lseek(fd, 0, SEEK_END);
    if (end <= 0)
        return;
    size_t want = n - 1 < 400 ? n - 1 : 400;
    off_t from = end > (off_t)want ? end - (off_t)want : 0;
    if (lseek(fd, from, SEEK_SET) < 0)
        return;
    ssize_t k = read(fd, out, (size_t)(end - from));
    if (k <= 0) {
        out[0] = '\0';
        return;
    }
    out[k] = '\0';
    /* trailing newlines off, inner ones to " | " would grow the text: use "; " in place */
    while (k > 0 && (out[k - 1] == '\n' || out[k - 1] == '\r'))
        out[--k] = '\0';
    for (ssize_t i = 0; i < k; i++)
        if (out[i] == '\n' || out[i] == '\r')
            out[i] = ';';
}

static void fail_diag(rr_video *v, int wstatus, rr_diag *d) {
    char tail[420], found[64];
    read_stderr(v->errfd, tail, sizeof tail);
    if (WIFEXITED(wstatus))
        snprintf(found, sizeof found, "exit status %d", WEXITSTATUS(wstatus));
    else if (WIFSIGNALED(wstatus))
        snprintf(found, sizeof found, "killed by signal %d", WTERMSIG(wstatus));
    else
        snprintf(found, sizeof found, "status %d", wstatus);
    rr_diag_set(d, v->path, 0, "ffmpeg", "exit status 0", found, "ffmpeg failed: %s",
                tail[0] ? tail : "(no message on stderr)");
}

static void free_video(rr_video *v) {
    rr_wfile_abort(&v->out);
    if (v->sock >= 0)
        close(v->sock);
    if (v->errfd >= 0)
        close(v->errfd);
    free(v->rgb);
    free(v);
}

static int wait_child(pid_t pid, int *wstatus) {
    for (;;) {
        pid_t r = waitpid(pid, wstatus, 0);
        if (r == pid)
            return 0;
        if (r < 0 && errno == EINTR)
            continue;
        return -1;
    }
}

static void set_cloexec(int fd) {
    int fl = fcntl(fd, F_GETFD);
    if (fl >= 0)
        fcntl(fd, F_SETFD, fl | FD_CLOEXEC);
}

int rr_video_open(rr_video **out, const char *path, int w, int h, const rr_video_opts *o,
                  rr_diag *d) {
    *out = NULL;
    rr_video_opts def;
    if (!o) {
        rr_video_opts_default(&def);
        o = &def;
    }
    rr_video_format fmt;
    if (rr_video_format_from_path(path, &fmt)) {
        rr_diag_set(d, path, 0, "video", ".mp4, .webm or .gif", ext_of(path ? path : ""),
                    "unknown video format");
        return RR_EUNSUPPORTED;
    }
    if (w < 2 || h < 2 || w > 16384 || h > 16384) {
        rr_diag_set(d, path, 0, "size", "2..16384 pixels a side", NULL, NULL);
        return RR_EINVAL;
    }
    if (!(o->fps > 0) || o->fps > 1000) {
        rr_diag_set(d, path, 0, "fps", "a frame rate in (0, 1000]", NULL, NULL);
        return RR_EINVAL;
    }
    if (fmt != RR_VIDEO_GIF && (o->crf < 0 || o->crf > 63)) {
        rr_diag_set(d, path, 0, "crf", "0..51 (H.264) or 0..63 (VP9)", NULL, NULL);
        return RR_EINVAL;
    }
    if (strlen(path) >= 1000) {
        rr_diag_set(d, path, 0, "video", "a path shorter than 1000 characters", NULL, NULL);
        return RR_EINVAL;
    }
    rr_video *v = calloc(1, sizeof *v);
    if (!v)
        return RR_ENOMEM;
    v->sock = v->errfd = v->out.fd = -1;
    v->pid = -1;
    v->w = w;
    v->h = h;
    v->ew = w + (w & 1);
    v->eh = h + (h & 1);
    v->fmt = fmt;
    snprintf(v->path, sizeof v->path, "%s", path);
    v->rgb = malloc((size_t)v->ew * (size_t)v->eh * 4);
    if (!v->rgb) {
        free_video(v);
        return RR_ENOMEM;
    }

    /* the command */
    const char *prog = o->ffmpeg;
    if (!prog || !*prog)
        prog = getenv("RR_FFMPEG");
    if (!prog || !*prog)
        prog = "ffmpeg";
    argv_b *a = calloc(1, sizeof *a);
    if (!a) {
        free_video(v);
        return RR_ENOMEM;
    }
    arg(a, prog);
    arg(a, "-hide_banner");
    arg(a, "-nostdin");
    arg(a, "-loglevel");
    arg(a, "error");
    arg(a, "-f");
    arg(a, "rawvideo");
    /* the image's own RGBA bytes, alpha ignored: the same video as RGB24 (md5-identical MP4
     * and GIF, framemd5-identical WebM on the default clip) without repacking every pixel */
    arg(a, "-pix_fmt");
    arg(a, "rgb0");
    arg(a, "-s");
    {
        char s[64];
        snprintf(s, sizeof s, "%dx%d", v->ew, v->eh);
        arg(a, s);
    }
    arg(a, "-framerate");
    argf(a, "%.9g", o->fps);
    arg(a, "-i");
    arg(a, "pipe:0");
    arg(a, "-an");
    const char *codec = o->codec && *o->codec  ? o->codec
                        : fmt == RR_VIDEO_MP4  ? "libx264"
                        : fmt == RR_VIDEO_WEBM ? "libvpx-vp9"
                                               : "gif";
    if (fmt == RR_VIDEO_GIF) {
        arg(a, "-filter_complex");
        arg(a, "[0:v]split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer");
        arg(a, "-c:v");
        arg(a, codec);
        arg(a, "-loop");
        arg(a, "0");
    } else {
        arg(a, "-c:v");
        arg(a, codec);
        arg(a, "-crf");
        argf(a, "%.0f", (double)o->crf);
        if (fmt == RR_VIDEO_WEBM) {
            arg(a, "-b:v");
            arg(a, "0");
            arg(a, "-row-mt");
            arg(a, "1");
        }
        /* x264 without a preset given: veryfast (RR_VIDEO_X264_PRESET), not ffmpeg's medium. At
         * CRF 20 on the default scene it makes a file of the same size for 0.4 of the CPU (the
         * encoder shares two cores with the drawing): docs/video.md, "What a video costs" */
        const char *preset = o->preset && *o->preset     ? o->preset
                             : !strcmp(codec, "libx264") ? RR_VIDEO_X264_PRESET
                                                         : NULL;
        if (preset) {
            arg(a, "-preset");
            arg(a, preset);
        }
        /* x264 on one thread: the drawing (llvmpipe's rasteriser threads) and the PNG writer
         * want the same two cores, and one x264 thread at veryfast encodes 720p at about 45
         * frames/s, faster than frames are drawn. On the default clip it took 7 % less CPU than
         * x264's own choice (3 threads here) for a file of the same size (issue 16) */
        if (!strcmp(codec, "libx264")) {
            arg(a, "-threads");
            arg(a, "1");
        }
        arg(a, "-pix_fmt");
        arg(a, "yuv420p");
        if (fmt == RR_VIDEO_MP4) {
            arg(a, "-movflags");
            arg(a, "+faststart");
        }
    }
    arg(a, "-f");
    arg(a, fmt == RR_VIDEO_MP4 ? "mp4" : fmt == RR_VIDEO_WEBM ? "webm" : "gif");
    arg(a, "-y");
    arg(a, "/dev/fd/3");
    for (int i = 0; i < a->n; i++) {
        size_t k = strlen(v->cmd);
        snprintf(v->cmd + k, sizeof v->cmd - k, "%s%s", i ? " " : "", a->argv[i]);
    }

    int st = rr_wfile_open(&v->out, path, RR_WRITE_REPLACE, d);
    if (st != RR_OK) {
        free(a);
        free_video(v);
        return st;
    }
    st = RR_EIO;
    int sv[2] = {-1, -1};
    posix_spawn_file_actions_t fa;
    int fa_ok = 0;
    char errname[] = "/tmp/rr_ffmpeg_err_XXXXXX";
    const char *tmpdir = getenv("TMPDIR");
    char errpath[1024];
    snprintf(errpath, sizeof errpath, "%s/rr_ffmpeg_err_XXXXXX",
             tmpdir && *tmpdir ? tmpdir : "/tmp");
    v->errfd = mkstemp(errpath);
    if (v->errfd < 0) {
        v->errfd = mkstemp(errname);
        snprintf(errpath, sizeof errpath, "%s", errname);
    }
    if (v->errfd < 0) {
        rr_diag_set(d, errpath, 0, NULL, NULL, NULL, "cannot create a file for ffmpeg's stderr: %s",
                    strerror(errno));
        goto fail;
    }
    unlink(errpath);
    set_cloexec(v->errfd);
    if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "socketpair: %s", strerror(errno));
        goto fail;
    }
    set_cloexec(sv[0]);
    set_cloexec(sv[1]);
    if (posix_spawn_file_actions_init(&fa) != 0)
        goto fail;
    fa_ok = 1;
    /* dup2 clears close-on-exec on the target descriptors */
    if (posix_spawn_file_actions_adddup2(&fa, sv[1], 0) ||
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0) ||
        posix_spawn_file_actions_adddup2(&fa, v->errfd, 2) ||
        posix_spawn_file_actions_adddup2(&fa, v->out.fd, 3))
        goto fail;
    /* its own process group: a Ctrl-C on the terminal reaches only us, and we stop ffmpeg
     * (rr_video_abort) after the frame being written, instead of ffmpeg dying mid-frame */
    posix_spawnattr_t attr;
    int attr_ok = posix_spawnattr_init(&attr) == 0;
    if (attr_ok && (posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP) ||
                    posix_spawnattr_setpgroup(&attr, 0))) {
        posix_spawnattr_destroy(&attr);
        attr_ok = 0;
    }
    pid_t pid;
    int e = posix_spawnp(&pid, prog, &fa, attr_ok ? &attr : NULL, a->argv, environ);
    if (attr_ok)
        posix_spawnattr_destroy(&attr);
    if (e != 0) {
        if (e == ENOENT) {
            rr_diag_set(d, NULL, 0, "ffmpeg", "the ffmpeg program", "not found",
                        "'%s' is not installed or not on PATH: install the Debian package "
                        "'ffmpeg' (apt-get install ffmpeg), or set RR_FFMPEG",
                        prog);
            st = RR_ENOTFOUND;
        } else {
            rr_diag_set(d, NULL, 0, "ffmpeg", NULL, NULL, "cannot start '%s': %s", prog,
                        strerror(e));
        }
        goto fail;
    }
    v->pid = pid;
    close(sv[1]);
    sv[1] = -1;
    v->sock = sv[0];
    sv[0] = -1;
    posix_spawn_file_actions_destroy(&fa);
    free(a);
    *out = v;
    return RR_OK;
fail:
    if (fa_ok)
        posix_spawn_file_actions_destroy(&fa);
    if (sv[0] >= 0)
        close(sv[0]);
    if (sv[1] >= 0)
        close(sv[1]);
    free(a);
    free_video(v);
    return st;
}

/* RGBA top-first into the even-sized buffer: rows packed, odd sizes padded by repeating the
 * last column and row */
static void to_even(const rr_video *v, const rr_image *img, unsigned char *dst) {
    size_t drow = (size_t)v->ew * 4;
    for (int y = 0; y < v->h; y++) {
        unsigned char *o = dst + (size_t)y * drow;
        memcpy(o, img->rgba + (size_t)y * (size_t)img->stride, (size_t)v->w * 4);
        if (v->ew != v->w)
            memcpy(o + 4 * (size_t)v->w, o + 4 * (size_t)(v->w - 1), 4);
    }
    if (v->eh != v->h)
        memcpy(dst + (size_t)v->h * drow, dst + (size_t)(v->h - 1) * drow, drow);
}

static int send_all(int fd, const unsigned char *p, size_t n) {
    while (n > 0) {
        ssize_t k = send(fd, p, n, MSG_NOSIGNAL);
        if (k < 0) {
            if (errno == EINTR)
                continue;
            return -1;
        }
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

int rr_video_write(rr_video *v, const rr_image *img, rr_diag *d) {
    if (!v || !img || !img->rgba || img->w != v->w || img->h != v->h)
        return RR_EINVAL;
    if (v->broken)
        return RR_EIO;
    double t0 = rr_clock_ms();
    const unsigned char *p = img->rgba; /* even-sized and packed: sent as it is */
    if (v->ew != v->w || v->eh != v->h || img->stride != 4 * img->w) {
        to_even(v, img, v->rgb);
        p = v->rgb;
    }
    if (send_all(v->sock, p, (size_t)v->ew * (size_t)v->eh * 4) != 0) {
        /* ffmpeg closed its input: collect it and say why */
        v->broken = 1;
        close(v->sock);
        v->sock = -1;
        int ws = 0;
        if (wait_child(v->pid, &ws) == 0)
            v->pid = -1;
        fail_diag(v, ws, d);
        v->busy_ms += rr_clock_ms() - t0;
        return RR_EIO;
    }
    v->frames++;
    v->busy_ms += rr_clock_ms() - t0;
    return RR_OK;
}

void rr_video_end_input(rr_video *v) {
    if (v && v->sock >= 0) {
        close(v->sock);
        v->sock = -1;
    }
}

int rr_video_close(rr_video *v, rr_diag *d) {
    if (!v)
        return RR_OK;
    int st = RR_OK;
    double t0 = rr_clock_ms();
    rr_video_end_input(v);
    int ws = 0;
    if (v->pid > 0) {
        if (wait_child(v->pid, &ws) != 0) {
            rr_diag_set(d, v->path, 0, "ffmpeg", NULL, NULL, "waitpid: %s", strerror(errno));
            st = RR_EIO;
        } else if (!WIFEXITED(ws) || WEXITSTATUS(ws) != 0) {
            fail_diag(v, ws, d);
            st = RR_EIO;
        }
        v->pid = -1;
    } else if (v->broken) {
        st = RR_EIO; /* d was filled when the pipe broke */
    }
    if (st == RR_OK && v->frames == 0) {
        rr_diag_set(d, v->path, 0, "frames", "at least one frame", "0", "empty video");
        st = RR_EIO;
    }
    if (st == RR_OK)
        st = rr_wfile_commit(&v->out, d);
    else
        rr_wfile_abort(&v->out);
    v->busy_ms += rr_clock_ms() - t0;
    free_video(v);
    return st;
}

void rr_video_abort(rr_video *v) {
    if (!v)
        return;
    if (v->sock >= 0) {
        close(v->sock);
        v->sock = -1;
    }
    if (v->pid > 0) {
        kill(v->pid, SIGTERM);
        int ws;
        wait_child(v->pid, &ws);
    }
    rr_wfile_abort(&v->out);
    free_video(v);
}

long rr_video_frames(const rr_video *v) { return v ? v->frames : 0; }
double rr_video_busy_ms(const rr_video *v) { return v ? v->busy_ms : 0.0; }
const char *rr_video_command(const rr_video *v) { return v ? v->cmd : ""; }
const char *rr_video_temp_path(const rr_video *v) { return v ? v->out.tmp : ""; }
