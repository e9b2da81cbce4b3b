/* status.c - status strings, diagnostics, images, version, assertion failure. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_common.h"

#ifndef RR_VERSION_STRING
#define RR_VERSION_STRING "0.0.0"
#endif

/* both from the one table, RR_STATUS_CODES (rr_common.h) */
#define RR_STATUS_TEXT_(name, text) [name] = text,
#define RR_STATUS_NAME_(name, text) [name] = #name,
static const char *const status_text[RR_STATUS_COUNT] = {RR_STATUS_CODES(RR_STATUS_TEXT_)};
static const char *const status_name[RR_STATUS_COUNT] = {RR_STATUS_CODES(RR_STATUS_NAME_)};
#undef RR_STATUS_TEXT_
#undef RR_STATUS_NAME_

const char *rr_strerror(int status) {
    return status >= 0 && status < RR_STATUS_COUNT ? status_text[status] : "unknown error";
}

const char *rr_status_name(int status) {
    return status >= 0 && status < RR_STATUS_COUNT ? status_name[status] : NULL;
}

const char *rr_version(void) { return RR_VERSION_STRING; }

void rr_diag_clear(rr_diag *d) {
    if (d)
        memset(d, 0, sizeof *d);
}

static void copy_str(char *dst, size_t n, const char *src) {
    if (!src) {
        dst[0] = '\0';
        return;
    }
    snprintf(dst, n, "%s", src);
}

void rr_diag_set(rr_diag *d, const char *file, int line, const char *key, const char *expected,
                 const char *found, const char *msg_fmt, ...) {
    if (!d)
        return;
    copy_str(d->file, sizeof d->file, file);
    d->line = line;
    copy_str(d->key, sizeof d->key, key);
    copy_str(d->expected, sizeof d->expected, expected);
    copy_str(d->found, sizeof d->found, found);
    d->msg[0] = '\0';
    if (msg_fmt) {
        va_list ap;
        va_start(ap, msg_fmt);
        vsnprintf(d->msg, sizeof d->msg, msg_fmt, ap);
        va_end(ap);
    }
}

int rr_diag_format(const rr_diag *d, char *buf, size_t n) {
    size_t k = 0;
    if (!buf || n == 0)
        return 0;
    buf[0] = '\0';
#define APPEND(...)                                                                                \
    do {                                                                                           \
        if (k < n) {                                                                               \
            int w_ = snprintf(buf + k, n - k, __VA_ARGS__);                                        \
            if (w_ > 0)                                                                            \
                k += (size_t)w_;                                                                   \
        }                                                                                          \
    } while (0)
    if (d->file[0]) {
        APPEND("%s", d->file);
        if (d->line > 0)
            APPEND(":%d", d->line);
        APPEND(": ");
    }
    if (d->key[0])
        APPEND("%s: ", d->key);
    if (d->expected[0]) {
        APPEND("expected %s", d->expected);
        if (d->found[0])
            APPEND(", got %s", d->found);
        if (d->msg[0])
            APPEND(": ");
    } else if (d->found[0]) {
        APPEND("got %s", d->found);
        if (d->msg[0])
            APPEND(": ");
    }
    if (d->msg[0])
        APPEND("%s", d->msg);
#undef APPEND
    /* drop a trailing ": " when nothing followed */
    if (k >= 2 && k < n && buf[k - 2] == ':' && buf[k - 1] == ' ')
        buf[k - 2] = '\0';
    return (int)(k < n ? k : n - 1);
}

int rr_image_init(rr_image *img, int w, int h) {
    memset(img, 0, sizeof *img);
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        return RR_EINVAL;
    img->rgba = calloc((size_t)w * (size_t)h, 4);
    if (!img->rgba)
        return RR_ENOMEM;
    img->w = w;
    img->h = h;
    img->stride = 4 * w;
    return RR_OK;
}

void rr_image_free(rr_image *img) {
    if (!img)
        return;
    free(img->rgba);
    memset(img, 0, sizeof *img);
}

void rr_assert_fail(const char *expr, const char *file, int line) {
    fprintf(stderr, "rollreplay: assertion failed: %s (%s:%d)\n", expr, file, line);
    abort();
}
