/* io_table.c - a sweep's results.csv read back (rr_table): "# key = value" lines, the header,
 * the rows, every cell kept as its text. libcsv parses the rows after rr_text_check has passed
 * the whole file; line numbers count the comment lines, so errors point at the file's own line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <csv.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

typedef struct reader {
    rr_table *t;
    const char *path;
    rr_diag *d;
    int line, status;
    char **fields; /* the record being read */
    int nf, capf;
    int capcells;
} reader;

static char *dup_n(const char *s, size_t n) {
    char *p = malloc(n + 1);
    if (p) {
        memcpy(p, s, n);
        p[n] = '\0';
    }
    return p;
}

static void on_field(void *s, size_t len, void *user) {
    reader *r = user;
    if (r->status != RR_OK)
        return;
    if (r->nf == r->capf) {
        int cap = r->capf ? 2 * r->capf : 32;
        char **f = realloc(r->fields, (size_t)cap * sizeof *f);
        if (!f) {
            r->status = RR_ENOMEM;
            return;
        }
        r->fields = f;
        r->capf = cap;
    }
    if (!(r->fields[r->nf] = dup_n(s ? s : "", s ? len : 0)))
        r->status = RR_ENOMEM;
    else
        r->nf++;
}

static void drop_fields(reader *r) {
    for (int i = 0; i < r->nf; i++)
        free(r->fields[i]);
    r->nf = 0;
}

static void on_record(int c, void *user) {
    (void)c;
    reader *r = user;
    rr_table *t = r->t;
    if (r->status != RR_OK) {
        drop_fields(r);
        return;
    }
    if (!t->col) { /* the header */
        t->col = r->fields;
        t->ncols = r->nf;
        r->fields = NULL;
        r->nf = r->capf = 0;
        return;
    }
    if (r->nf != t->ncols) {
        rr_diag_set(r->d, r->path, r->line, NULL, NULL, NULL,
                    "a row of %d cells (the header has %d)", r->nf, t->ncols);
        r->status = RR_EPARSE;
        drop_fields(r);
        return;
    }
    if ((t->nrows + 1) * t->ncols > r->capcells) {
        int cap = r->capcells ? 2 * r->capcells : 64 * t->ncols;
        char **c2 = realloc(t->cell, (size_t)cap * sizeof *c2);
        if (!c2) {
            r->status = RR_ENOMEM;
            drop_fields(r);
            return;
        }
        t->cell = c2;
        r->capcells = cap;
    }
    memcpy(t->cell + (size_t)t->nrows * (size_t)t->ncols, r->fields,
           (size_t)t->ncols * sizeof *r->fields);
    t->nrows++;
    r->nf = 0;
}

/* "# key = value" */
static int meta_line(rr_table *t, const char *s, size_t n) {
    const char *eq = memchr(s, '=', n);
    if (!eq)
        return RR_OK; /* a plain comment */
    const char *k0 = s + 1, *k1 = eq, *v0 = eq + 1, *v1 = s + n;
    while (k0 < k1 && (*k0 == ' ' || *k0 == '\t'))
        k0++;
    while (k1 > k0 && (k1[-1] == ' ' || k1[-1] == '\t'))
        k1--;
    while (v0 < v1 && (*v0 == ' ' || *v0 == '\t'))
        v0++;
    while (v1 > v0 && (v1[-1] == ' ' || v1[-1] == '\t' || v1[-1] == '\r'))
        v1--;
    char **k = realloc(t->meta_key, (size_t)(t->n_meta + 1) * sizeof *k);
    if (!k)
        return RR_ENOMEM;
    t->meta_key = k;
    char **v = realloc(t->meta_val, (size_t)(t->n_meta + 1) * sizeof *v);
    if (!v)
        return RR_ENOMEM;
    t->meta_val = v;
    t->meta_key[t->n_meta] = dup_n(k0, (size_t)(k1 - k0));
    t->meta_val[t->n_meta] = dup_n(v0, (size_t)(v1 - v0));
    if (!t->meta_key[t->n_meta] || !t->meta_val[t->n_meta]) {
        free(t->meta_key[t->n_meta]);
        free(t->meta_val[t->n_meta]);
        return RR_ENOMEM;
    }
    t->n_meta++;
    return RR_OK;
}

int rr_table_read(const char *path, rr_table *t, rr_diag *d) {
    RR_ASSERT(path && t);
    memset(t, 0, sizeof *t);
    char *buf = NULL;
    size_t len = 0;
    int st = rr_text_load(path, RR_TEXT_MAX_BYTES, &buf, &len, d);
    if (st != RR_OK)
        return st;
    struct csv_parser csv;
    if (csv_init(&csv, CSV_APPEND_NULL) != 0) {
        free(buf);
        return RR_ENOMEM;
    }
    reader r = {t, path, d, 0, RR_OK, NULL, 0, 0, 0};
    size_t pos = 0;
    while (st == RR_OK && pos < len) {
        size_t e = pos;
        while (e < len && buf[e] != '\n')
            e++;
        size_t n = e - pos + (e < len ? 1 : 0); /* with its newline */
        r.line++;
        const char *s = buf + pos;
        if (!t->col && n > 0 && s[0] == '#') {
            st = meta_line(t, s, e - pos);
        } else if (!(e - pos == 0 || (e - pos == 1 && s[0] == '\r'))) {
            if (csv_parse(&csv, s, n, on_field, on_record, &r) != n) {
                rr_diag_set(d, path, r.line, NULL, NULL, NULL, "CSV: %s",
                            csv_strerror(csv_error(&csv)));
                st = RR_EPARSE;
            }
            if (st == RR_OK && e == len) /* a last line without newline */
                csv_fini(&csv, on_field, on_record, &r);
            if (st == RR_OK)
                st = r.status;
        }
        pos += n;
    }
    if (st == RR_OK) {
        csv_fini(&csv, on_field, on_record, &r);
        st = r.status;
    }
    if (st == RR_OK && !t->col) {
        rr_diag_set(d, path, r.line, NULL, "a header line", "end of file", NULL);
        st = RR_EPARSE;
    }
    if (st == RR_OK) {
        int h = rr_table_find(t, "input_hash"), s = rr_table_find(t, "status");
        t->key_col = h >= 0 ? h + 1 : 0;
        t->n_keys = h >= 0 && s > h ? s - h - 1 : 0;
    }
    drop_fields(&r);
    free(r.fields);
    csv_free(&csv);
    free(buf);
    if (st != RR_OK)
        rr_table_free(t);
    return st;
}

void rr_table_free(rr_table *t) {
    if (!t)
        return;
    for (int i = 0; i < t->n_meta; i++) {
        free(t->meta_key[i]);
        free(t->meta_val[i]);
    }
    free(t->meta_key);
    free(t->meta_val);
    for (int i = 0; i < t->ncols; i++)
        free(t->col[i]);
    free(t->col);
    for (long i = 0; i < (long)t->nrows * t->ncols; i++)
        free(t->cell[i]);
    free(t->cell);
    memset(t, 0, sizeof *t);
}

int rr_table_find(const rr_table *t, const char *name) {
    for (int i = 0; i < t->ncols; i++)
        if (!strcmp(t->col[i], name))
            return i;
    return -1;
}

const char *rr_table_meta(const rr_table *t, const char *key) {
    for (int i = 0; i < t->n_meta; i++)
        if (!strcmp(t->meta_key[i], key))
            return t->meta_val[i];
    return NULL;
}

const char *rr_table_text(const rr_table *t, int r, int c) {
    if (r < 0 || r >= t->nrows || c < 0 || c >= t->ncols)
        return "";
    return t->cell[(size_t)r * (size_t)t->ncols + (size_t)c];
}

double rr_table_num(const rr_table *t, int r, int c) {
    double v;
    return rr_parse_double(rr_table_text(t, r, c), -HUGE_VAL, HUGE_VAL, &v) == RR_OK ? v : NAN;
}
