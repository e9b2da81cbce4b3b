/* io_traj.c - trajectory CSV (SPEC 6): "# key = value" metadata, a header of name_unit columns
 * from the RR_TRAJ_CHANNELS X-macro, then one row per sample. The writer prints %.9g through
 * rr_write_atomic; the reader takes the records from libcsv, line by line so that errors name the
 * physical line, and accepts any subset of known columns in any order (t required). */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <csv.h>

#include "io_import.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_parse.h"

/* ---------------------------------------------------------------- writer */
static int write_traj(FILE *f, void *user) {
    const rr_traj *tr = user;
    fprintf(f, "# rollreplay trajectory\n# format = %d\n", RR_TRAJ_FORMAT_VERSION);
    for (int i = 0; i < tr->nmeta; i++) {
        if (strcmp(tr->meta[i].key, "format") == 0)
            continue;
        fprintf(f, "# %s = %s\n", tr->meta[i].key, tr->meta[i].value);
    }
    int first = 1;
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (!tr->present[c] || !tr->col[c])
            continue;
        fprintf(f, "%s%s_%s", first ? "" : ",", rr_channel_name(c), rr_channel_unit(c));
        first = 0;
    }
    fputc('\n', f);
    for (int i = 0; i < tr->nrows; i++) {
        first = 1;
        for (int c = 0; c < RR_TRAJ_NCH; c++) {
            if (!tr->present[c] || !tr->col[c])
                continue;
            fprintf(f, first ? "%.9g" : ",%.9g", tr->col[c][i]);
            first = 0;
        }
        fputc('\n', f);
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

int rr_traj_write(const char *path, const rr_traj *tr, rr_diag *d) {
    RR_ASSERT(path && tr);
    if (!tr->present[RR_CH_t] || !tr->col[RR_CH_t]) {
        rr_diag_set(d, path, 0, "t_s", "a time channel", "none", NULL);
        return RR_EINVAL;
    }
    return rr_write_atomic(path, write_traj, (void *)tr, d);
}

/* ---------------------------------------------------------------- reader */
#define MAX_COLS 256
#define FIELD_MAX 128

typedef struct reader {
    const char *path;
    const rr_import_map *map; /* nullable */
    rr_import_report *rep;
    rr_traj *tr;
    rr_diag *d;
    int line;    /* physical line being parsed */
    int records; /* records seen: 1 header, then units row / data */
    int header_line;
    int data_row;        /* data rows accepted */
    int resolved;        /* columns resolved to channels */
    int ncols;           /* header columns */
    int nf;              /* fields in the current record */
    int tcol;            /* column of the time channel */
    int colch[MAX_COLS]; /* channel of each column, -1 = ignored, RR_IMPORT_SPEED */
    double colscale[MAX_COLS];
    char colname[MAX_COLS][64];
    char colunit[MAX_COLS][32]; /* from the units row */
    char field[MAX_COLS][FIELD_MAX];
    int field_long[MAX_COLS];
    double row[RR_TRAJ_NCH];
    double speed_sum;
    long speed_n;
    int status;
} reader;

static void fail(reader *r, int st, const char *key, const char *expected, const char *found,
                 const char *msg) {
    if (r->status != RR_OK)
        return;
    r->status = st;
    rr_diag_set(r->d, r->path, r->line, key, expected, found, "%s", msg ? msg : "");
}

static void append(char *buf, size_t n, const char *sep, const char *item) {
    size_t k = strlen(buf);
    if (k + 1 < n)
        snprintf(buf + k, n - k, "%s%s", k ? sep : "", item);
}

static void on_field(void *s, size_t len, void *user) {
    reader *r = user;
    if (r->status != RR_OK)
        return;
    int k = r->nf++;
    if (k >= MAX_COLS) {
        if (k == MAX_COLS)
            fail(r, RR_EUNSUPPORTED, NULL, "at most 256 columns", NULL, NULL);
        return;
    }
    size_t n = len < FIELD_MAX - 1 ? len : FIELD_MAX - 1;
    memcpy(r->field[k], s ? s : "", s ? n : 0);
    r->field[k][s ? n : 0] = '\0';
    r->field_long[k] = len >= FIELD_MAX - 1;
}

/* a cell as a number, with the map's decimal point (rr_parse_double: the whole cell, blanks
 * around it allowed); RR_OK (NAN for "nan"), RR_EPARSE or RR_ENONFINITE (inf, overflow) */
static int cell_number(const reader *r, int k, double *out) {
    char buf[FIELD_MAX];
    snprintf(buf, sizeof buf, "%s", r->field[k]);
    if (r->map && r->map->decimal == ',')
        for (char *p = buf; *p; p++)
            if (*p == ',')
                *p = '.';
    char *a = buf;
    while (*a == ' ' || *a == '\t')
        a++;
    size_t n = strlen(a);
    while (n > 0 && (a[n - 1] == ' ' || a[n - 1] == '\t'))
        a[--n] = '\0';
    if (r->field_long[k])
        return RR_EPARSE;
    int st = rr_parse_double(a, -DBL_MAX, DBL_MAX, out);
    /* "nan" is the trajectory's "not defined here" (after a tip-over, rr_traj.h); infinities
     * and overflow never are */
    if (st == RR_ENONFINITE && (!strcmp(a, "nan") || !strcmp(a, "NaN"))) {
        *out = NAN;
        return RR_OK;
    }
    return st == RR_ERANGE ? RR_ENONFINITE : st;
}

/* "[deg]", "(m/s)", " g " -> "deg", "m/s", "g" */
static void clean_unit(const char *in, char *out, size_t n) {
    snprintf(out, n, "%s", in);
    char *a = out;
    while (*a == ' ' || *a == '\t' || *a == '[' || *a == '(')
        a++;
    size_t len = strlen(a);
    while (len > 0 &&
           (a[len - 1] == ' ' || a[len - 1] == '\t' || a[len - 1] == ']' || a[len - 1] == ')'))
        len--;
    memmove(out, a, len);
    out[len] = '\0';
}

static const rr_import_col *map_entry(const reader *r, const char *name) {
    if (!r->map)
        return NULL;
    for (int i = 0; i < r->map->ncols; i++)
        if (!strcmp(r->map->col[i].source, name))
            return &r->map->col[i];
    return NULL;
}

/* the channel and unit of column k: the map, the project's names, the suffix style, a bare
 * channel name; -1 = not understood */
static int column_channel(const reader *r, int k, const char **unit, int *neg, int *mapped) {
    const char *name = r->colname[k];
    const rr_import_col *e = map_entry(r, name);
    *neg = 0;
    *mapped = 0;
    *unit = r->colunit[k][0] ? r->colunit[k] : NULL;
    if (e) {
        *mapped = 1;
        *neg = e->neg;
        if (e->unit[0])
            *unit = e->unit;
        return e->channel;
    }
    int ch = rr_channel_find(name);
    if (ch >= 0) {
        if (strcmp(name, rr_channel_name(ch)) != 0)
            *unit = rr_channel_unit(ch); /* "phi_rad": the name says the unit */
        return ch;
    }
    const char *us = strrchr(name, '_');
    if (us && us > name && io_import_is_suffix(us + 1)) {
        char base[64];
        snprintf(base, sizeof base, "%.*s", (int)(us - name), name);
        ch = io_import_channel(base);
        if ((ch >= 0 || ch == RR_IMPORT_SPEED) && rr_import_unit_scale(ch, us + 1, NULL) == RR_OK) {
            *unit = us + 1;
            return ch;
        }
        return -1;
    }
    ch = io_import_channel(name);
    return ch == RR_IMPORT_IGNORE ? -1 : ch;
}

static void resolve_columns(reader *r) {
    rr_import_report *rep = r->rep;
    r->tcol = -1;
    for (int k = 0; k < r->ncols && r->status == RR_OK; k++) {
        const char *unit;
        int neg, mapped;
        int ch = column_channel(r, k, &unit, &neg, &mapped);
        r->colch[k] = -1;
        if (ch == RR_IMPORT_IGNORE)
            continue;
        if (ch == -1) {
            append(rep->ignored, sizeof rep->ignored, ", ", r->colname[k]);
            continue;
        }
        const char *u = unit ? unit : (ch == RR_IMPORT_SPEED ? "m/s" : rr_channel_unit(ch));
        double scale = 1.0;
        int st = rr_import_unit_scale(ch, u, &scale);
        if (st) {
            char exp[300];
            io_import_unit_expected(ch, exp, sizeof exp);
            fail(r, st == RR_ENOTFOUND ? RR_ENOTFOUND : RR_EPARSE, r->colname[k], exp, u,
                 st == RR_ENOTFOUND ? "unknown unit" : "a unit of another kind");
            return;
        }
        if (neg)
            scale = -scale;
        if (r->map && r->map->sae && ch >= 0 && rr_import_sae_flips(ch))
            scale = -scale;
        for (int j = 0; j < k; j++)
            if (r->colch[j] == ch) {
                char found[160];
                snprintf(found, sizeof found, "%s and %s", r->colname[j], r->colname[k]);
                fail(r, RR_EPARSE, r->colname[k], "each channel from one column", found,
                     "two columns give the same channel");
                return;
            }
        r->colch[k] = ch;
        r->colscale[k] = scale;
        if (ch == RR_CH_t)
            r->tcol = k;
        char item[200];
        snprintf(item, sizeof item, "%s -> %s [%s%s%s]", r->colname[k],
                 ch == RR_IMPORT_SPEED ? "speed" : rr_channel_name(ch), u,
                 (scale < 0) ? ", sign flipped" : "", mapped ? ", map" : "");
        append(rep->columns, sizeof rep->columns, "; ", item);
        if (ch == RR_IMPORT_SPEED)
            snprintf(rep->speed_column, sizeof rep->speed_column, "%s", r->colname[k]);
    }
    if (r->status != RR_OK)
        return;
    if (r->tcol < 0) {
        fail(r, RR_EPARSE, "t_s", "a header with a time column (t_s, or mapped: --map NAME=t)",
             r->colname[0], NULL);
        return;
    }
    if (r->map)
        for (int i = 0; i < r->map->ncols; i++) {
            int found = 0;
            for (int k = 0; k < r->ncols && !found; k++)
                found = !strcmp(r->colname[k], r->map->col[i].source);
            if (!found)
                append(rep->unmatched, sizeof rep->unmatched, ", ", r->map->col[i].source);
        }
    rr_traj *tr = r->tr;
    if (rr_traj_reserve(tr, 1024) != RR_OK) {
        fail(r, RR_ENOMEM, NULL, NULL, NULL, NULL);
        return;
    }
    for (int k = 0; k < r->ncols; k++)
        if (r->colch[k] >= 0) {
            if (rr_traj_add_channel(tr, r->colch[k]) != RR_OK) {
                fail(r, RR_ENOMEM, NULL, NULL, NULL, NULL);
                return;
            }
            rep->given[r->colch[k]] = 1;
        }
    r->resolved = 1;
}

static void data_record(reader *r) {
    for (int k = 0; k < r->ncols; k++) {
        int ch = r->colch[k];
        if (ch == -1)
            continue;
        double v = 0;
        int st = cell_number(r, k, &v);
        if (st != RR_OK) {
            char found[160], col[32];
            snprintf(found, sizeof found, "\"%s\"", r->field[k]);
            snprintf(col, sizeof col, "column %d", k + 1);
            fail(r, st, r->colname[k], st == RR_EPARSE ? "a number" : "a finite number", found,
                 col);
            return;
        }
        v *= r->colscale[k];
        if (ch == RR_IMPORT_SPEED) {
            rr_import_report *rep = r->rep;
            if (r->speed_n == 0 || v < rep->speed_min)
                rep->speed_min = v;
            if (r->speed_n == 0 || v > rep->speed_max)
                rep->speed_max = v;
            r->speed_sum += v;
            r->speed_n++;
        } else {
            r->row[ch] = v;
        }
    }
    rr_traj *tr = r->tr;
    double t = r->row[RR_CH_t];
    if (!isfinite(t) || (tr->nrows > 0 && !(t > tr->col[RR_CH_t][tr->nrows - 1]))) {
        char got[160], msg[96];
        if (tr->nrows > 0)
            snprintf(got, sizeof got, "%.9g after %.9g", t, tr->col[RR_CH_t][tr->nrows - 1]);
        else
            snprintf(got, sizeof got, "%.9g", t);
        snprintf(msg, sizeof msg, "data row %d", r->data_row + 1);
        fail(r, RR_EPARSE, r->colname[r->tcol], "strictly increasing time", got, msg);
        return;
    }
    rr_budget b;
    rr_budget_default(&b);
    if (r->map && r->map->max_rows > 0)
        b.max_rows = r->map->max_rows;
    if (rr_budget_check_rows(&b, (long long)tr->nrows + 1, r->path, r->line, r->d)) {
        r->status = RR_ERANGE;
        return;
    }
    if (tr->nrows >= tr->cap && rr_traj_reserve(tr, 2 * tr->cap) != RR_OK) {
        fail(r, RR_ENOMEM, NULL, NULL, NULL, NULL);
        return;
    }
    (void)rr_traj_append(tr, r->row);
    r->data_row++;
    for (int ch = 0; ch < RR_TRAJ_NCH; ch++)
        r->row[ch] = NAN;
}

static void on_record(int c, void *user) {
    reader *r = user;
    (void)c;
    if (r->status != RR_OK)
        return;
    int nf = r->nf;
    r->nf = 0;
    r->records++;
    if (r->records == 1) {
        r->ncols = nf;
        r->header_line = r->line;
        for (int k = 0; k < nf; k++) {
            snprintf(r->colname[k], sizeof r->colname[k], "%.63s", r->field[k]);
            r->colunit[k][0] = '\0';
        }
        return;
    }
    if (nf != r->ncols) {
        char exp[64], got[64];
        snprintf(exp, sizeof exp, "%d fields", r->ncols);
        snprintf(got, sizeof got, "%d", nf);
        fail(r, RR_EPARSE, NULL, exp, got, NULL);
        return;
    }
    if (r->records == 2) {
        /* a units row: asked for, or sniffed from a time cell that is not a number */
        int units = r->map ? r->map->units_row : -1;
        if (units < 0) {
            units = 0;
            int tk = -1;
            for (int k = 0; k < r->ncols && tk < 0; k++) {
                const char *u;
                int neg, mapped;
                if (column_channel(r, k, &u, &neg, &mapped) == RR_CH_t)
                    tk = k;
            }
            double v;
            units = tk >= 0 && cell_number(r, tk, &v) != RR_OK && r->field[tk][0] != '\0';
        }
        if (units) {
            for (int k = 0; k < r->ncols; k++)
                clean_unit(r->field[k], r->colunit[k], sizeof r->colunit[k]);
            r->rep->units_row = 1;
            resolve_columns(r);
            return;
        }
        /* errors of the columns name the header line */
        int here = r->line;
        r->line = r->header_line;
        resolve_columns(r);
        r->line = here;
        if (r->status != RR_OK)
            return;
    }
    data_record(r);
}

/* "# key = value" -> metadata; lines without '=' are comments */
static int meta_line(reader *r, char *s) {
    s++; /* '#' */
    char *eq = strchr(s, '=');
    if (!eq)
        return RR_OK;
    char *k0 = s, *k1 = eq, *v0 = eq + 1, *v1 = eq + strlen(eq);
    while (k0 < k1 && (*k0 == ' ' || *k0 == '\t'))
        k0++;
    while (k1 > k0 && (k1[-1] == ' ' || k1[-1] == '\t'))
        k1--;
    while (*v0 == ' ' || *v0 == '\t')
        v0++;
    while (v1 > v0 && (v1[-1] == ' ' || v1[-1] == '\t' || v1[-1] == '\n' || v1[-1] == '\r'))
        v1--;
    *k1 = '\0';
    *v1 = '\0';
    if (!*k0)
        return RR_OK;
    if (strcmp(k0, "format") == 0) {
        char *end = NULL;
        long fmt = strtol(v0, &end, 10);
        if (end == v0 || *end || fmt < 1 || fmt > RR_TRAJ_FORMAT_VERSION) {
            char exp[32];
            snprintf(exp, sizeof exp, "format 1..%d", RR_TRAJ_FORMAT_VERSION);
            rr_diag_set(r->d, r->path, r->line, "format", exp, v0, NULL);
            return RR_EUNSUPPORTED;
        }
    }
    if (rr_traj_meta_set(r->tr, k0, v0) != RR_OK) {
        rr_diag_set(r->d, r->path, r->line, k0, NULL, NULL, "too many metadata entries (max %d)",
                    RR_TRAJ_MAX_META);
        return RR_ERANGE;
    }
    return RR_OK;
}

/* the delimiter of a header line: the most frequent of ';', tab and ',' outside quotes (',' not
 * when it is the decimal point) */
static char sniff_delimiter(const char *line, char decimal) {
    int n[3] = {0, 0, 0}, q = 0;
    const char cand[3] = {';', '\t', ','};
    for (const char *p = line; *p; p++) {
        if (*p == '"')
            q = !q;
        for (int i = 0; i < 3 && !q; i++)
            n[i] += *p == cand[i];
    }
    if (decimal == ',')
        n[2] = 0;
    int best = 2;
    for (int i = 0; i < 2; i++)
        if (n[i] > n[best])
            best = i;
    return n[best] > 0 ? cand[best] : (decimal == ',' ? ';' : ',');
}

int rr_traj_import(const char *path, const rr_import_map *m, rr_traj *tr, rr_import_report *rep,
                   rr_diag *d) {
    RR_ASSERT(path && tr);
    rr_traj_init_empty(tr);
    rr_import_report rep_local;
    if (!rep)
        rep = &rep_local;
    memset(rep, 0, sizeof *rep);
    /* a scene where a trajectory goes: said so, not "line 6: expected 1 fields, got 6" */
    size_t plen = strlen(path);
    if ((plen > 5 && !strcmp(path + plen - 5, ".yaml")) ||
        (plen > 4 && !strcmp(path + plen - 4, ".yml"))) {
        rr_diag_set(d, path, 0, NULL, "a trajectory (CSV, as `rollreplay simulate` writes)",
                    "a YAML file", "a scene is simulated and rendered by `rollreplay run`");
        return RR_EPARSE;
    }
    int ost = RR_EIO;
    FILE *f = rr_fopen_regular(path, &ost, d); /* a FIFO never blocks */
    if (!f)
        return ost;
    reader *r = calloc(1, sizeof *r);
    struct csv_parser csv;
    if (!r || csv_init(&csv, CSV_APPEND_NULL) != 0) {
        free(r);
        fclose(f);
        return RR_ENOMEM;
    }
    r->path = path;
    r->map = m;
    r->rep = rep;
    r->tr = tr;
    r->d = d;
    for (int ch = 0; ch < RR_TRAJ_NCH; ch++)
        r->row[ch] = NAN;
    const char comment = m ? m->comment : '#';
    const char decimal = m ? m->decimal : '.';
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int st = RR_OK;
    while (st == RR_OK && (len = getline(&line, &cap, f)) >= 0) {
        r->line++;
        /* text only (rr_parse.h): a byte that is not UTF-8 is an error at its line and column */
        int bad_col = 0;
        const char *why = NULL;
        if (rr_utf8_check(line, (size_t)len, NULL, &bad_col, &why) != RR_OK) {
            char found[96];
            snprintf(found, sizeof found, "%s at column %d", why, bad_col);
            rr_diag_set(d, path, r->line, NULL, "UTF-8 text", found, NULL);
            st = RR_EPARSE;
            break;
        }
        /* blank lines and comments carry no record */
        size_t i = 0;
        while (i < (size_t)len && (line[i] == ' ' || line[i] == '\t'))
            i++;
        if (i == (size_t)len || line[i] == '\n' || line[i] == '\r')
            continue;
        if (line[i] == '#' || line[i] == comment) {
            if (r->records == 0 && line[i] == '#')
                st = meta_line(r, line + i);
            continue;
        }
        if (r->records == 0) {
            char delim = m && m->delimiter ? m->delimiter : sniff_delimiter(line + i, decimal);
            csv_set_delim(&csv, (unsigned char)delim);
            rep->delimiter = delim;
        }
        if (csv_parse(&csv, line, (size_t)len, on_field, on_record, r) != (size_t)len) {
            rr_diag_set(d, path, r->line, NULL, NULL, NULL, "CSV: %s",
                        csv_strerror(csv_error(&csv)));
            st = RR_EPARSE;
        }
        /* a last line without newline still ends its record */
        if (st == RR_OK && r->status == RR_OK && line[len - 1] != '\n')
            csv_fini(&csv, on_field, on_record, r);
        if (st == RR_OK)
            st = r->status;
    }
    if (st == RR_OK && ferror(f)) {
        rr_diag_set(d, path, r->line, NULL, NULL, NULL, "read error");
        st = RR_EIO;
    }
    if (st == RR_OK && r->records == 0) {
        rr_diag_set(d, path, r->line, "t_s", "a header line", "end of file", NULL);
        st = RR_EPARSE;
    }
    if (st == RR_OK && !r->resolved) {
        r->line = r->header_line;
        resolve_columns(r); /* a header and no rows */
        st = r->status;
    }
    if (st == RR_OK && r->speed_n > 0) {
        rep->has_speed = 1;
        rep->speed_mean = r->speed_sum / (double)r->speed_n;
        if (rr_traj_meta_put_num(tr, RR_META_u0, rep->speed_mean) != RR_OK) {
            rr_diag_set(d, path, 0, "u0", NULL, NULL, "too many metadata entries");
            st = RR_ERANGE;
        }
    }
    if (st == RR_OK && d) {
        rr_diag_clear(d);
        if (rep->ignored[0])
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "ignored columns: %s", rep->ignored);
    }
    free(line);
    csv_free(&csv);
    free(r);
    fclose(f);
    if (st != RR_OK)
        rr_traj_free(tr);
    return st;
}

int rr_traj_read(const char *path, rr_traj *tr, unsigned char missing[RR_TRAJ_NCH], rr_diag *d) {
    int st = rr_traj_import(path, NULL, tr, NULL, d);
    if (st == RR_OK && missing)
        for (int ch = 0; ch < RR_TRAJ_NCH; ch++)
            missing[ch] = !tr->present[ch];
    return st;
}

/* ---------------------------------------------------------------- reference */
int rr_traj_doc_write(FILE *f) {
    RR_ASSERT(f);
    fprintf(f,
            "# Trajectory file format\n\n"
            "<!-- Generated from RR_TRAJ_CHANNELS and RR_TRAJ_META_KEYS in "
            "include/rollreplay/rr_traj.h by\n     rr_traj_doc_write(); test_io checks that it "
            "is up to date (RR_UPDATE_DOCS=1 rewrites it). -->\n\n"
            "A trajectory is a CSV file (read with libcsv): `# key = value` metadata lines "
            "first, then a\nheader whose names carry units (`t_s,swa_rad,phi_rad,...`), then "
            "one row per sample. Format\nversion %d. Values are SI (radians, ISO 8855 axes: "
            "`rr_common.h`). A trajectory from elsewhere\nmay hold any subset of the channels "
            "in any order (`t` is required) and any metadata; what it lacks\nis derived where "
            "the physics allows (x, y and psi from v and r, ...) or takes the metadata\n"
            "default below.\n\n"
            "## Channels\n\n"
            "| column | name | unit | description |\n| --- | --- | --- | --- |\n",
            RR_TRAJ_FORMAT_VERSION);
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        fprintf(f, "| `%s_%s` | %s | %s | %s |\n", rr_channel_name(c), rr_channel_unit(c),
                rr_channel_name(c), rr_channel_unit(c), rr_channel_doc(c));
    fprintf(f, "\nFlag channels (`lift1`..`lift4`, `spun`) are 0 or 1 and are sampled as steps, "
               "not interpolated.\n\n"
               "## Metadata\n\n"
               "`rollreplay simulate` writes every key below; a reader that finds a key missing "
               "takes the\ndefault (\"none\": nothing is assumed; the geometry defaults are the "
               "paper's Table A1 vehicle).\n\n"
               "| key | type | unit | default | description |\n| --- | --- | --- | --- | --- |\n");
    static const char *const type_names[] = {"number", "integer", "text"};
    for (int k = 0; k < RR_TRAJ_NMETA; k++) {
        char def[64];
        rr_meta_type ty = rr_meta_type_of(k);
        if (ty == RR_META_STR) {
            const char *ds = rr_meta_default_str(k);
            snprintf(def, sizeof def, ds && ds[0] ? "`%s`" : "none", ds);
        } else {
            double dn = rr_meta_default_num(k);
            if (isfinite(dn))
                snprintf(def, sizeof def, "%.9g", dn);
            else
                snprintf(def, sizeof def, "none");
        }
        const char *u = rr_meta_unit(k);
        fprintf(f, "| `%s` | %s | %s | %s | %s |\n", rr_meta_name(k), type_names[ty],
                ty == RR_META_STR || !strcmp(u, "1") ? "" : u, def, rr_meta_doc(k));
    }
    return ferror(f) ? RR_EIO : RR_OK;
}
