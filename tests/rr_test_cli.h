/* rr_test_cli.h - what the tests that run the rollreplay program (or another command) share: a
 * fresh work directory under the build directory, a command's exit status, its stderr captured,
 * and a whole file read back. Header-only like rr_test.h. */
#ifndef RR_TEST_CLI_H
#define RR_TEST_CLI_H

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

/* Exit status of a shell command; -1 when it did not exit (a signal) or could not start. */
static inline int rr_test_sh(const char *cmd) {
    int st = system(cmd);
    return st != -1 && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* rr_test_sh of a printf-style command line (at most 16 KiB). */
static inline int rr_test_shf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
static inline int rr_test_shf(const char *fmt, ...) {
    char cmd[16384];
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    if (k < 0 || (size_t)k >= sizeof cmd) {
        fprintf(stderr, "rr_test_shf: command line too long\n");
        return -1;
    }
    return rr_test_sh(cmd);
}

/* A whole file, NUL-terminated (*len: its bytes, without the NUL); NULL when it cannot be read.
 * The caller frees it. Nullable: len. */
static inline char *rr_test_slurp(const char *path, size_t *len) {
    if (len)
        *len = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *b = NULL;
    long n = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
    if (n >= 0 && fseek(f, 0, SEEK_SET) == 0 && (b = malloc((size_t)n + 1)) != NULL) {
        if (fread(b, 1, (size_t)n, f) == (size_t)n) {
            b[n] = '\0';
            if (len)
                *len = (size_t)n;
        } else {
            free(b);
            b = NULL;
        }
    }
    fclose(f);
    return b;
}

/* rr_test_slurp of DIR/NAME. */
static inline char *rr_test_slurp_in(const char *dir, const char *name, size_t *len) {
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return rr_test_slurp(p, len);
}

/* Runs cmd with its stderr into errpath, then reads that back into err (n bytes at most, NUL
 * terminated; "" when there was none). Returns the exit status as rr_test_sh. */
static inline int rr_test_run_err(const char *cmd, const char *errpath, char *err, size_t n) {
    char full[16384];
    snprintf(full, sizeof full, "%s 2>'%s'", cmd, errpath);
    int st = rr_test_sh(full);
    err[0] = '\0';
    FILE *f = fopen(errpath, "r");
    if (f) {
        size_t k = fread(err, 1, n - 1, f);
        err[k] = '\0';
        fclose(f);
    }
    return st;
}

/* dir = $RR_BUILD_DIR/name (./name without it), removed and made again, empty. Returns 0, or -1
 * when it cannot be made. */
static inline int rr_test_workdir(const char *name, char *dir, size_t n) {
    const char *b = getenv("RR_BUILD_DIR");
    snprintf(dir, n, "%s/%s", b ? b : ".", name);
    return rr_test_shf("rm -rf '%s' && mkdir -p '%s'", dir, dir) == 0 ? 0 : -1;
}

#endif
