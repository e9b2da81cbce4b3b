/* io_yaml.c - the one libfyaml set-up of src/io (io_yaml.h). */
#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libfyaml.h>

#include "io_yaml.h"
#include "rollreplay/rr_parse.h"

int io_yaml_read(const char *path, const char *what, char **text, size_t *len, rr_diag *d) {
    *text = NULL;
    if (len)
        *len = 0;
    struct stat sb;
    if (stat(path, &sb) != 0) {
        int e = errno;
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot open: %s", strerror(e));
        return e == ENOENT ? RR_ENOTFOUND : RR_EIO;
    }
    if (S_ISDIR(sb.st_mode)) {
        rr_diag_set(d, path, 0, NULL, what, "a directory", NULL);
        return RR_EIO;
    }
    if (!S_ISREG(sb.st_mode)) /* a FIFO's size is 0: it is not "an empty file" */
        return rr_text_load(path, RR_TEXT_MAX_BYTES, text, len, d);
    if (sb.st_size == 0) {
        rr_diag_set(d, path, 0, NULL, "a YAML mapping", "an empty file", NULL);
        return RR_EPARSE;
    }
    size_t n = 0;
    int st = rr_text_load(path, RR_TEXT_MAX_BYTES, text, &n, d);
    if (st == RR_OK && len)
        *len = n;
    return st;
}

struct fy_diag *io_yaml_quiet(struct fy_parse_cfg *cfg) {
    struct fy_diag_cfg dc;
    fy_diag_cfg_default(&dc);
    dc.fp = NULL;
    dc.output_fn = NULL;
    struct fy_diag *diag = fy_diag_create(&dc);
    if (!diag)
        return NULL;
    fy_diag_set_collect_errors(diag, true);
    memset(cfg, 0, sizeof *cfg);
    cfg->flags = FYPCF_QUIET | FYPCF_COLLECT_DIAG;
    cfg->diag = diag;
    return diag;
}

/* The first explicit mapping key indicator in block context: a line whose first token, after
 * its indentation and any "- " sequence entries, is '?' followed by a blank or the line's end.
 * Returns its 1-based line and column, or 0. (A literal block scalar whose text has such a line
 * is refused too: rollreplay's files have none.) */
static int explicit_key(const char *t, size_t n, int *line, int *col) {
    int ln = 1;
    for (size_t i = 0; i < n; ln++) {
        size_t s = i;
        for (;;) {
            while (i < n && t[i] == ' ')
                i++;
            if (i + 1 < n && t[i] == '-' && (t[i + 1] == ' ' || t[i + 1] == '\t')) {
                i++;
                while (i < n && (t[i] == ' ' || t[i] == '\t'))
                    i++;
                continue;
            }
            break;
        }
        if (i < n && t[i] == '?' &&
            (i + 1 == n || t[i + 1] == ' ' || t[i + 1] == '\t' || t[i + 1] == '\r' ||
             t[i + 1] == '\n')) {
            *line = ln;
            *col = (int)(i - s) + 1;
            return 1;
        }
        while (i < n && t[i] != '\n')
            i++;
        i++;
    }
    return 0;
}

int rr_yaml_build(const char *text, size_t len, struct fy_document **out, rr_yaml_error *e) {
    *out = NULL;
    if (e) {
        e->line = 0;
        e->from_libfyaml = 0;
        e->msg[0] = '\0';
    }
    int kl, kc;
    if (explicit_key(text, len, &kl, &kc)) {
        if (e) {
            e->line = kl;
            snprintf(e->msg, sizeof e->msg,
                     "an explicit mapping key ('? ' at column %d) is not used in rollreplay's "
                     "files: write `key: value`",
                     kc);
        }
        return RR_EPARSE;
    }
    struct fy_parse_cfg cfg;
    struct fy_diag *diag = io_yaml_quiet(&cfg);
    if (!diag)
        return RR_ENOMEM;
    struct fy_document *fyd = fy_document_build_from_string(&cfg, text, len);
    void *it = NULL;
    struct fy_diag_error *de = fy_diag_errors_iterate(diag, &it);
    int st = RR_OK;
    if (!fyd || de) {
        if (e) {
            e->line = de ? de->line : 0;
            e->from_libfyaml = 1;
            snprintf(e->msg, sizeof e->msg, "%s", de && de->msg ? de->msg : "");
        }
        if (fyd)
            fy_document_destroy(fyd); /* libfyaml may return a partial document */
        fyd = NULL;
        st = RR_EPARSE;
    }
    fy_diag_destroy(diag);
    *out = fyd;
    return st;
}

int io_yaml_root_mapping(struct fy_document *fyd, const char *file, rr_diag *d) {
    struct fy_node *root = fyd ? fy_document_root(fyd) : NULL;
    if (root && fy_node_is_mapping(root))
        return RR_OK;
    rr_diag_set(d, file, io_yaml_line(root, 0), NULL, "a YAML mapping",
                root ? io_yaml_kind(root) : "an empty document", NULL);
    return RR_EPARSE;
}

int io_yaml_line(struct fy_node *n, int fallback) {
    if (!n)
        return fallback;
    if (fy_node_is_scalar(n)) {
        struct fy_token *t = fy_node_get_scalar_token(n);
        const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
        return m ? m->line + 1 : fallback;
    }
    void *it = NULL;
    if (fy_node_is_mapping(n)) {
        struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
        return p ? io_yaml_line(fy_node_pair_key(p), fallback) : fallback;
    }
    struct fy_node *item = fy_node_sequence_iterate(n, &it);
    return item ? io_yaml_line(item, fallback) : fallback;
}

const char *io_yaml_kind(struct fy_node *n) {
    if (!n)
        return "nothing";
    if (fy_node_is_mapping(n))
        return "a mapping";
    if (fy_node_is_sequence(n))
        return "a list";
    return "a scalar";
}

int io_yaml_text(struct fy_node *n, char *buf, size_t cap) {
    size_t len = 0;
    const char *t = n && fy_node_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
    if (cap)
        buf[0] = '\0';
    if (!t)
        return RR_EPARSE;
    if (len >= cap)
        return RR_ERANGE;
    memcpy(buf, t, len);
    buf[len] = '\0';
    return RR_OK;
}

int io_yaml_is_null(struct fy_node *n) {
    if (!n)
        return 1;
    if (!fy_node_is_scalar(n) || fy_node_get_style(n) != FYNS_PLAIN)
        return 0;
    size_t len = 0;
    const char *t = fy_node_get_scalar(n, &len);
    if (len == 0 || (len == 1 && t[0] == '~'))
        return 1;
    return len == 4 && (!strncmp(t, "null", 4) || !strncmp(t, "Null", 4) || !strncmp(t, "NULL", 4));
}
