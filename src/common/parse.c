/* parse.c - UTF-8 text validation and full-string number parsing (rr_parse.h). */
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rollreplay/rr_parse.h"

/* length of the well-formed UTF-8 sequence at p (RFC 3629 table 3-7), 0 if ill-formed */
static size_t utf8_seq(const unsigned char *p, size_t left) {
    unsigned c = p[0];
    if (c < 0x80)
        return 1;
    size_t n;
    unsigned lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0)
            lo = 0xA0; /* overlong */
        else if (c == 0xED)
            hi = 0x9F; /* surrogates */
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0)
            lo = 0x90; /* overlong */
        else if (c == 0xF4)
            hi = 0x8F; /* above U+10FFFF */
    } else {
        return 0;
    }
    if (left < n)
        return 0;
    if (p[1] < lo || p[1] > hi)
        return 0;
    for (size_t i = 2; i < n; i++)
        if (p[i] < 0x80 || p[i] > 0xBF)
            return 0;
    return n;
}

int rr_utf8_check(const char *buf, size_t n, int *line, int *col, const char **why) {
    const unsigned char *p = (const unsigned char *)buf;
    int ln = 1, cl = 1;
    size_t i = 0;
    if (n >= 3 && p[0] == 0xEF && p[1] == 0xBB && p[2] == 0xBF)
        i = 3; /* byte order mark */
    while (i < n) {
        unsigned c = p[i];
        const char *bad = NULL;
        size_t k = 1;
        if (c == '\n') {
            ln++;
            cl = 1;
            i++;
            continue;
        }
        if (c == 0)
            bad = "a NUL byte";
        else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F)
            bad = "a control character";
        else if (c >= 0x80 && (k = utf8_seq(p + i, n - i)) == 0)
            bad = "a byte that is not UTF-8";
        if (bad) {
            if (line)
                *line = ln;
            if (col)
                *col = cl;
            if (why)
                *why = bad;
            return RR_EPARSE;
        }
        i += k;
        cl++;
    }
    return RR_OK;
}

int rr_text_check(const char *file, const char *buf, size_t n, rr_diag *d) {
    int line = 0, col = 0;
    const char *why = NULL;
    int st = rr_utf8_check(buf, n, &line, &col, &why);
    if (st == RR_OK)
        return RR_OK;
    /* find the byte again to name its value (never the text around it) */
    const unsigned char *p = (const unsigned char *)buf;
    size_t i = 0;
    int ln = 1;
    while (i < n && ln < line)
        if (p[i++] == '\n')
            ln++;
    int cl = 1;
    if (i == 0 && n >= 3 && p[0] == 0xEF && p[1] == 0xBB && p[2] == 0xBF)
        i = 3;
    while (i < n && cl < col) {
        size_t k = p[i] < 0x80 ? 1 : utf8_seq(p + i, n - i);
        i += k ? k : 1;
        cl++;
    }
    char found[64];
    snprintf(found, sizeof found, "%s (byte 0x%02X) at column %d", why, i < n ? p[i] : 0u, col);
    rr_diag_set(d, file, line, NULL, "UTF-8 text", found, NULL);
    return st;
}

/* what a file that is not a regular one is, for messages */
static const char *file_kind(mode_t m) {
    return S_ISDIR(m)                 ? "a directory"
           : S_ISFIFO(m)              ? "a FIFO"
           : S_ISCHR(m) || S_ISBLK(m) ? "a device"
           : S_ISSOCK(m)              ? "a socket"
                                      : "something else";
}

/* open(2) for reading without waiting (a FIFO), then blocking reads again */
static int open_nowait(const char *path) {
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd >= 0) {
        int fl = fcntl(fd, F_GETFL);
        if (fl >= 0)
            (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    }
    return fd;
}

/* path opened for reading (a FIFO never blocks) and checked to be a regular file: its
 * descriptor and its stat, or -1 with d filled and *status the error (RR_ENOTFOUND, RR_EIO) */
static int open_regular(const char *path, struct stat *sb, int *status, rr_diag *d) {
    int fd = open_nowait(path);
    if (fd < 0) {
        int e = errno;
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot open: %s", strerror(e));
        *status = e == ENOENT || e == ENOTDIR ? RR_ENOTFOUND : RR_EIO;
        return -1;
    }
    int fs = fstat(fd, sb);
    if (fs != 0 || !S_ISREG(sb->st_mode)) {
        if (fs != 0)
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot open: %s", strerror(errno));
        else
            rr_diag_set(d, path, 0, NULL, "a regular file", file_kind(sb->st_mode), NULL);
        close(fd);
        *status = RR_EIO;
        return -1;
    }
    return fd;
}

FILE *rr_fopen_regular(const char *path, int *status, rr_diag *d) {
    struct stat sb;
    int st = RR_EIO;
    int fd = open_regular(path, &sb, &st, d);
    if (fd < 0) {
        if (status)
            *status = st;
        return NULL;
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot open: out of memory");
        if (status)
            *status = RR_ENOMEM;
    }
    return f;
}

int rr_text_load(const char *path, size_t max_bytes, char **out, size_t *len, rr_diag *d) {
    *out = NULL;
    if (len)
        *len = 0;
    struct stat sb;
    int st = RR_EIO;
    int fd = open_regular(path, &sb, &st, d);
    if (fd < 0)
        return st;
    if ((unsigned long long)sb.st_size > max_bytes) {
        char found[64];
        snprintf(found, sizeof found, "%lld bytes", (long long)sb.st_size);
        char exp[64];
        snprintf(exp, sizeof exp, "a file of at most %zu bytes", max_bytes);
        rr_diag_set(d, path, 0, NULL, exp, found, NULL);
        close(fd);
        return RR_ERANGE;
    }
    size_t cap = (size_t)sb.st_size + 1, n = 0;
    char *buf = malloc(cap);
    if (!buf) {
        close(fd);
        return RR_ENOMEM;
    }
    for (;;) {
        if (n + 1 >= cap) {
            /* the file grew while we read it: take at most max_bytes */
            if (cap > max_bytes) {
                free(buf);
                close(fd);
                rr_diag_set(d, path, 0, NULL, NULL, NULL, "file grows while it is read");
                return RR_ERANGE;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                free(buf);
                close(fd);
                return RR_ENOMEM;
            }
            buf = nb;
            cap *= 2;
        }
        ssize_t got = read(fd, buf + n, cap - 1 - n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            int e = errno;
            free(buf);
            close(fd);
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "read error: %s", strerror(e));
            return RR_EIO;
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    close(fd);
    buf[n] = '\0';
    st = rr_text_check(path, buf, n, d);
    if (st != RR_OK) {
        free(buf);
        return st;
    }
    *out = buf;
    if (len)
        *len = n;
    return RR_OK;
}

/* strtod accepts hex floats, "inf", "nan" and leading space: take decimal syntax only */
int rr_parse_is_decimal(const char *s) {
    const char *p = s;
    if (*p == '+' || *p == '-')
        p++;
    int digits = 0;
    while (isdigit((unsigned char)*p)) {
        p++;
        digits++;
    }
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) {
            p++;
            digits++;
        }
    }
    if (!digits)
        return 0;
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-')
            p++;
        if (!isdigit((unsigned char)*p))
            return 0;
        while (isdigit((unsigned char)*p))
            p++;
    }
    return *p == '\0';
}

static int nonfinite_word(const char *s) {
    if (*s == '+' || *s == '-')
        s++;
    if (*s == '.')
        s++; /* YAML's .inf / .nan */
    char w[10];
    size_t i = 0;
    for (; s[i] && i < sizeof w - 1; i++)
        w[i] = (char)tolower((unsigned char)s[i]);
    w[i] = '\0';
    if (s[i])
        return 0;
    return !strcmp(w, "nan") || !strcmp(w, "inf") || !strcmp(w, "infinity");
}

int rr_parse_double(const char *s, double lo, double hi, double *out) {
    if (!s || !*s)
        return RR_EPARSE;
    if (!rr_parse_is_decimal(s))
        return nonfinite_word(s) ? RR_ENONFINITE : RR_EPARSE;
    char *end = NULL;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end)
        return RR_EPARSE;
    /* ERANGE on underflow returns a denormal or 0: that is a value, overflow is not */
    if ((errno == ERANGE && fabs(x) == HUGE_VAL) || !isfinite(x))
        return RR_ERANGE;
    if (!(x >= lo && x <= hi))
        return RR_ERANGE;
    *out = x;
    return RR_OK;
}

int rr_parse_long(const char *s, long lo, long hi, long *out) {
    if (!s || !*s)
        return RR_EPARSE;
    const char *p = s;
    if (*p == '+' || *p == '-')
        p++;
    if (!isdigit((unsigned char)*p))
        return RR_EPARSE;
    char *end = NULL;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end)
        return RR_EPARSE;
    if (errno == ERANGE || v < lo || v > hi)
        return RR_ERANGE;
    *out = v;
    return RR_OK;
}

int rr_parse_int(const char *s, int lo, int hi, int *out) {
    long v;
    int st = rr_parse_long(s, lo, hi, &v);
    if (st == RR_OK)
        *out = (int)v;
    return st;
}

int rr_parse_size(const char *s, int lo, int hi, int *w, int *h) {
    if (!s)
        return RR_EPARSE;
    const char *x = strchr(s, 'x');
    if (!x || x == s || strchr(x + 1, 'x'))
        return RR_EPARSE;
    char a[32];
    if ((size_t)(x - s) >= sizeof a)
        return RR_ERANGE;
    memcpy(a, s, (size_t)(x - s));
    a[x - s] = '\0';
    int ww, hh;
    int st = rr_parse_int(a, lo, hi, &ww);
    int st2 = rr_parse_int(x + 1, lo, hi, &hh);
    if (st == RR_EPARSE || st2 == RR_EPARSE)
        return RR_EPARSE;
    if (st || st2)
        return RR_ERANGE;
    *w = ww;
    *h = hh;
    return RR_OK;
}

/* the n pieces of s between seps, each copied into piece[i] (64 bytes); RR_EPARSE when the count
 * differs, RR_ERANGE when a piece is too long to be a number */
static int split(const char *s, char sep, int n, char piece[][64]) {
    if (!s || n < 1 || n > 8)
        return RR_EPARSE;
    const char *p = s;
    for (int i = 0; i < n; i++) {
        const char *q = i + 1 < n ? strchr(p, sep) : p + strlen(p);
        if (!q)
            return RR_EPARSE;
        if ((size_t)(q - p) >= 64)
            return RR_ERANGE;
        memcpy(piece[i], p, (size_t)(q - p));
        piece[i][q - p] = '\0';
        p = q + 1;
    }
    return strchr(piece[n - 1], sep) ? RR_EPARSE : RR_OK;
}

/* EPARSE before ENONFINITE before ERANGE: the worst of the pieces */
static int worse(int a, int b) {
    static const int rank[] = {RR_EPARSE, RR_ENONFINITE, RR_ERANGE};
    for (int i = 0; i < 3; i++)
        if (a == rank[i] || b == rank[i])
            return rank[i];
    return a ? a : b;
}

int rr_parse_longs(const char *s, char sep, int n, long lo, long hi, long *out) {
    char piece[8][64];
    int st = split(s, sep, n, piece);
    if (st)
        return st;
    long v[8];
    for (int i = 0; i < n; i++)
        st = worse(st, rr_parse_long(piece[i], lo, hi, &v[i]));
    if (st)
        return st;
    memcpy(out, v, sizeof *v * (size_t)n);
    return RR_OK;
}

int rr_parse_doubles(const char *s, char sep, int n, double lo, double hi, double *out) {
    char piece[8][64];
    int st = split(s, sep, n, piece);
    if (st)
        return st;
    double v[8];
    for (int i = 0; i < n; i++)
        st = worse(st, rr_parse_double(piece[i], lo, hi, &v[i]));
    if (st)
        return st;
    memcpy(out, v, sizeof *v * (size_t)n);
    return RR_OK;
}
