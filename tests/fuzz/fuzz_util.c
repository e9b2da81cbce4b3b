/* fuzz_util.c - the private temporary directory and input files of the fuzz targets. */
#define _GNU_SOURCE
#include "fuzz_util.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir_[512];
static char path_[700];
static pid_t owner_; /* the process that made dir_ */

/* atexit: only in the process that made the directory. The mesh target's import child (a fork,
 * render_mesh_child.c) inherits the handler; libFuzzer's crash path in that child (an assimp
 * over-read under ASan, its artifact refused by the child's RLIMIT_FSIZE 0: SIGXFSZ) ended in
 * exit() and removed the parent's directory, so the parent's next write failed. */
static void cleanup(void) {
    if (!dir_[0] || getpid() != owner_)
        return;
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir_);
    if (system(cmd) != 0)
        fprintf(stderr, "fuzz: could not remove %s\n", dir_);
}

const char *rr_fuzz_dir(void) {
    if (dir_[0])
        return dir_;
    const char *t = getenv("TMPDIR");
    snprintf(dir_, sizeof dir_, "%s/rr_fuzz.XXXXXX", t && *t ? t : "/tmp");
    if (!mkdtemp(dir_)) {
        dir_[0] = '\0';
        return NULL;
    }
    owner_ = getpid();
    atexit(cleanup);
    char p[700], q[800];
    snprintf(p, sizeof p, "%s/a/b/c", dir_);
    snprintf(q, sizeof q, "mkdir -p '%s'", p);
    if (system(q) != 0)
        return NULL;
    snprintf(p, sizeof p, "%s/assets", dir_);
    (void)symlink(RR_SOURCE_DIR "/assets", p);
    snprintf(p, sizeof p, "%s/a/b/assets", dir_);
    (void)symlink(RR_SOURCE_DIR "/assets", p);
    snprintf(p, sizeof p, "%s/a/b/c/vehicles", dir_);
    (void)symlink(RR_SOURCE_DIR "/scenes/vehicles", p);
    return dir_;
}

const char *rr_fuzz_write(const char *sub, const char *ext, const uint8_t *data, size_t size) {
    const char *d = rr_fuzz_dir();
    if (!d)
        abort();
    snprintf(path_, sizeof path_, "%s/%s%sinput%s", d, sub, *sub ? "/" : "", ext);
    int fd = open(path_, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0)
        abort();
    size_t off = 0;
    while (off < size) {
        ssize_t k = write(fd, data + off, size - off);
        if (k <= 0)
            abort();
        off += (size_t)k;
    }
    close(fd);
    return path_;
}
