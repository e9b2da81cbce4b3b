/* io_import.c - import maps for trajectories from other tools (rr_io.h, docs/import.md): the unit
 * table, "Source=channel[:unit][:neg]" entries, reader options and the "import:" section of a
 * YAML file (libfyaml). The CSV reading itself is io_traj.c's. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <libfyaml.h>

#include "io_import.h"
#include "io_yaml.h"
#include "rollreplay/rr_io.h"

/* ---------------------------------------------------------------- units */
/* kind is the channel unit of the X-macro (rr_traj.h); factor converts to it */
typedef struct unit_def {
    const char *name;
    const char *kind;
    double factor;
} unit_def;

#define G0 9.80665 /* standard gravity (ISO 80000-3): what tools mean by "g" */
static const unit_def units[] = {
    {"s", "s", 1.0},
    {"sec", "s", 1.0},
    {"ms", "s", 1e-3},
    {"us", "s", 1e-6},
    {"ns", "s", 1e-9},
    {"rad", "rad", 1.0},
    {"deg", "rad", RR_DEG},
    {"radps", "radps", 1.0},
    {"rad/s", "radps", 1.0},
    {"degps", "radps", RR_DEG},
    {"deg/s", "radps", RR_DEG},
    {"radps2", "radps2", 1.0},
    {"rad/s2", "radps2", 1.0},
    {"rad/s^2", "radps2", 1.0},
    {"degps2", "radps2", RR_DEG},
    {"deg/s2", "radps2", RR_DEG},
    {"deg/s^2", "radps2", RR_DEG},
    {"mps2", "mps2", 1.0},
    {"m/s2", "mps2", 1.0},
    {"m/s^2", "mps2", 1.0},
    {"m/s\xc2\xb2", "mps2", 1.0},
    {"g", "mps2", G0},
    {"mps", "mps", 1.0},
    {"m/s", "mps", 1.0},
    {"kmh", "mps", 1.0 / 3.6},
    {"km/h", "mps", 1.0 / 3.6},
    {"kph", "mps", 1.0 / 3.6},
    {"mph", "mps", 0.44704},
    {"m", "m", 1.0},
    {"mm", "m", 1e-3},
    {"n", "n", 1.0},
    {"kn", "n", 1e3},
    {"nm", "nm", 1.0},
    {"n.m", "nm", 1.0},
    {"n*m", "nm", 1.0},
    {"n-m", "nm", 1.0},
    {"m2ps2", "m2ps2", 1.0},
    {"m^2/s^2", "m2ps2", 1.0},
    {"1", "1", 1.0},
    {"-", "1", 1.0},
};
#define NUNITS ((int)(sizeof units / sizeof units[0]))

/* the suffixes the project writes itself ("phi_deg", "speed_kmh"): a subset of the table */
static const char *const suffixes[] = {"s",      "ms",   "rad", "deg", "radps", "degps", "radps2",
                                       "degps2", "mps2", "g",   "mps", "kmh",   "mph",   "m",
                                       "mm",     "n",    "kn",  "nm",  "m2ps2", "1"};

static const unit_def *find_unit(const char *u) {
    for (int i = 0; i < NUNITS; i++)
        if (strcasecmp(units[i].name, u) == 0)
            return &units[i];
    return NULL;
}

int rr_import_unit_scale(int ch, const char *unit, double *scale) {
    const char *kind = ch == RR_IMPORT_SPEED ? "mps" : rr_channel_unit(ch);
    const unit_def *u = find_unit(unit);
    if (!u)
        return RR_ENOTFOUND;
    if (strcmp(u->kind, kind) != 0)
        return RR_EINVAL;
    if (scale)
        *scale = u->factor;
    return RR_OK;
}

int io_import_is_suffix(const char *u) {
    for (size_t i = 0; i < sizeof suffixes / sizeof suffixes[0]; i++)
        if (strcasecmp(suffixes[i], u) == 0)
            return 1;
    return 0;
}

/* the units of kind k, for "expected" in messages */
static void units_of_kind(const char *kind, char *buf, size_t n) {
    buf[0] = '\0';
    for (int i = 0; i < NUNITS; i++) {
        if (strcmp(units[i].kind, kind) != 0)
            continue;
        size_t k = strlen(buf);
        snprintf(buf + k, n - k, "%s%s", k ? ", " : "", units[i].name);
    }
}

void io_import_unit_expected(int ch, char *buf, size_t n) {
    char list[200];
    units_of_kind(ch == RR_IMPORT_SPEED ? "mps" : rr_channel_unit(ch), list, sizeof list);
    snprintf(buf, n, "a unit of %s: %s", ch == RR_IMPORT_SPEED ? "speed" : rr_channel_name(ch),
             list);
}

int rr_import_sae_flips(int ch) {
    switch (ch) {
    case RR_CH_y:
    case RR_CH_psi:
    case RR_CH_v:
    case RR_CH_r:
    case RR_CH_beta:
    case RR_CH_theta:
    case RR_CH_q:
    case RR_CH_zs:
    case RR_CH_cgrise:
    case RR_CH_ay:
    case RR_CH_swa:
        return 1;
    default:
        break;
    }
    for (int w = 0; w < 4; w++)
        if (ch == RR_CH_zu1 + w || ch == RR_CH_delta1 + w || ch == RR_CH_alpha1 + w ||
            ch == RR_CH_fy1 + w || ch == RR_CH_mz1 + w)
            return 1;
    return 0;
}

/* ---------------------------------------------------------------- map entries */
void rr_import_map_init(rr_import_map *m) {
    memset(m, 0, sizeof *m);
    m->units_row = -1;
    m->decimal = '.';
    m->comment = '#';
}

static void trim(char *s) {
    char *a = s;
    while (*a && isspace((unsigned char)*a))
        a++;
    size_t n = strlen(a);
    while (n > 0 && isspace((unsigned char)a[n - 1]))
        n--;
    memmove(s, a, n);
    s[n] = '\0';
}

int io_import_channel(const char *name) {
    if (!strcmp(name, "speed") || !strcmp(name, "u0"))
        return RR_IMPORT_SPEED;
    if (!strcmp(name, "ignore"))
        return RR_IMPORT_IGNORE;
    return rr_channel_find(name);
}

int rr_import_map_add(rr_import_map *m, const char *spec, const char *origin, int line,
                      rr_diag *d) {
    RR_ASSERT(m && spec);
    const char *org = origin ? origin : "--map";
    char buf[256];
    snprintf(buf, sizeof buf, "%s", spec);
    char *eq = strrchr(buf, '=');
    if (!eq) {
        rr_diag_set(d, org, line, spec, "Source=channel[:unit][:neg]", spec, NULL);
        return RR_EPARSE;
    }
    *eq = '\0';
    char *src = buf, *rhs = eq + 1;
    trim(src);
    if (!*src || strlen(src) >= sizeof m->col[0].source) {
        rr_diag_set(d, org, line, spec, "a source column name (1..63 characters)", src, NULL);
        return RR_EPARSE;
    }
    rr_import_col c;
    memset(&c, 0, sizeof c);
    snprintf(c.source, sizeof c.source, "%s", src);
    snprintf(c.origin, sizeof c.origin, "%s", org);
    c.line = line;
    /* channel[:unit][:neg] */
    char *parts[4] = {NULL};
    int np = 0;
    for (char *p = rhs; np < 4;) {
        parts[np++] = p;
        char *colon = strchr(p, ':');
        if (!colon)
            break;
        *colon = '\0';
        p = colon + 1;
    }
    for (int i = 0; i < np; i++)
        trim(parts[i]);
    if (np > 3 || (np == 3 && strcmp(parts[2], "neg") != 0) || (np == 2 && parts[1][0] == '\0')) {
        rr_diag_set(d, org, line, c.source, "channel[:unit][:neg]", rhs, NULL);
        return RR_EPARSE;
    }
    c.channel = io_import_channel(parts[0]);
    if (c.channel == -1) {
        rr_diag_set(d, org, line, c.source, "a channel name (rr_traj.h, or speed, ignore)",
                    parts[0], NULL);
        return RR_ENOTFOUND;
    }
    for (int i = 1; i < np; i++) {
        if (!strcmp(parts[i], "neg") && i == np - 1) {
            c.neg = 1;
            continue;
        }
        if (i != 1 || !parts[i][0])
            continue;
        if (c.channel == RR_IMPORT_IGNORE) {
            rr_diag_set(d, org, line, c.source, "ignore without a unit", parts[i], NULL);
            return RR_EPARSE;
        }
        int st = rr_import_unit_scale(c.channel, parts[i], NULL);
        if (st) {
            char exp[300];
            io_import_unit_expected(c.channel, exp, sizeof exp);
            rr_diag_set(d, org, line, c.source, exp, parts[i],
                        st == RR_ENOTFOUND ? "unknown unit" : "a unit of another kind");
            return st == RR_ENOTFOUND ? RR_ENOTFOUND : RR_EPARSE;
        }
        snprintf(c.unit, sizeof c.unit, "%s", parts[i]);
    }
    for (int i = 0; i < m->ncols; i++)
        if (!strcmp(m->col[i].source, c.source)) {
            m->col[i] = c;
            return RR_OK;
        }
    if (m->ncols >= RR_IMPORT_MAX_COLS) {
        rr_diag_set(d, org, line, c.source, NULL, NULL, "at most %d map entries",
                    RR_IMPORT_MAX_COLS);
        return RR_ERANGE;
    }
    m->col[m->ncols++] = c;
    return RR_OK;
}

static int truthy(const char *v, int *out) {
    if (!strcasecmp(v, "true") || !strcasecmp(v, "yes") || !strcmp(v, "1"))
        *out = 1;
    else if (!strcasecmp(v, "false") || !strcasecmp(v, "no") || !strcmp(v, "0"))
        *out = 0;
    else if (!strcasecmp(v, "auto"))
        *out = -1;
    else
        return RR_EPARSE;
    return RR_OK;
}

int rr_import_map_option(rr_import_map *m, const char *key, const char *value, const char *origin,
                         int line, rr_diag *d) {
    const char *org = origin ? origin : "--import";
    if (!strcmp(key, "delimiter")) {
        if (!strcmp(value, ",") || !strcmp(value, ";"))
            m->delimiter = value[0];
        else if (!strcmp(value, "tab") || !strcmp(value, "\t"))
            m->delimiter = '\t';
        else if (!strcmp(value, "auto"))
            m->delimiter = 0;
        else {
            rr_diag_set(d, org, line, key, "\",\", \";\", tab or auto", value, NULL);
            return RR_EPARSE;
        }
    } else if (!strcmp(key, "units_row")) {
        if (truthy(value, &m->units_row) != RR_OK) {
            rr_diag_set(d, org, line, key, "true, false or auto", value, NULL);
            return RR_EPARSE;
        }
    } else if (!strcmp(key, "decimal")) {
        if (strcmp(value, ".") != 0 && strcmp(value, ",") != 0) {
            rr_diag_set(d, org, line, key, "\".\" or \",\"", value, NULL);
            return RR_EPARSE;
        }
        m->decimal = value[0];
    } else if (!strcmp(key, "comment")) {
        if (strlen(value) != 1 || isalnum((unsigned char)value[0]) || value[0] == ',' ||
            value[0] == ';') {
            rr_diag_set(d, org, line, key, "one punctuation character", value, NULL);
            return RR_EPARSE;
        }
        m->comment = value[0];
    } else if (!strcmp(key, "axes")) {
        if (!strcasecmp(value, "sae"))
            m->sae = 1;
        else if (!strcasecmp(value, "iso"))
            m->sae = 0;
        else {
            rr_diag_set(d, org, line, key, "iso or sae", value, NULL);
            return RR_EPARSE;
        }
    } else if (!strcmp(key, "tool")) {
        snprintf(m->tool, sizeof m->tool, "%s", value);
    } else {
        rr_diag_set(d, org, line, key,
                    "tool, delimiter, units_row, decimal, comment, axes or columns", key,
                    "unknown key");
        return RR_EPARSE;
    }
    if (m->delimiter == ',' && m->decimal == ',') {
        rr_diag_set(d, org, line, key, "a delimiter other than the decimal point", ",", NULL);
        return RR_EPARSE;
    }
    return RR_OK;
}

/* ---------------------------------------------------------------- the YAML section */
static int line_of(struct fy_node *n) { return io_yaml_line(n, 0); }

int io_import_parse_node(struct fy_node *sec, const char *file, rr_import_map *m, rr_diag *d) {
    if (!sec || !fy_node_is_mapping(sec)) {
        rr_diag_set(d, file, line_of(sec), "import", "a mapping", NULL, NULL);
        return RR_EPARSE;
    }
    void *it = NULL;
    struct fy_node_pair *p;
    int st;
    while ((p = fy_node_mapping_iterate(sec, &it))) {
        struct fy_node *kn = fy_node_pair_key(p), *vn = fy_node_pair_value(p);
        char key[64], val[256], full[80];
        if (io_yaml_text(kn, key, sizeof key) != RR_OK) {
            rr_diag_set(d, file, line_of(kn), "import", "a scalar key", NULL, NULL);
            return RR_EPARSE;
        }
        snprintf(full, sizeof full, "import.%s", key);
        if (!strcmp(key, "columns")) {
            if (!vn || !fy_node_is_mapping(vn)) {
                rr_diag_set(d, file, line_of(kn), full, "a mapping SOURCE: channel[:unit][:neg]",
                            NULL, NULL);
                return RR_EPARSE;
            }
            void *it2 = NULL;
            struct fy_node_pair *p2;
            while ((p2 = fy_node_mapping_iterate(vn, &it2))) {
                struct fy_node *k2 = fy_node_pair_key(p2), *v2 = fy_node_pair_value(p2);
                char src[64], rhs[160], spec[240];
                if (io_yaml_text(k2, src, sizeof src) != RR_OK ||
                    io_yaml_text(v2, rhs, sizeof rhs) != RR_OK) {
                    rr_diag_set(d, file, line_of(k2), full,
                                "SOURCE: \"channel[:unit][:neg]\" (scalars)", NULL, NULL);
                    return RR_EPARSE;
                }
                snprintf(spec, sizeof spec, "%s=%s", src, rhs);
                if ((st = rr_import_map_add(m, spec, file, line_of(k2), d)))
                    return st;
            }
            continue;
        }
        if (io_yaml_text(vn, val, sizeof val) != RR_OK) {
            rr_diag_set(d, file, line_of(kn), full, "a scalar", NULL, NULL);
            return RR_EPARSE;
        }
        if ((st = rr_import_map_option(m, key, val, file, line_of(vn), d)))
            return st;
    }
    snprintf(m->origin, sizeof m->origin, "%s", file);
    return RR_OK;
}

int rr_import_map_load(const char *path, rr_import_map *m, rr_diag *d) {
    RR_ASSERT(path && m);
    /* checked text only (io_yaml.h): libfyaml never sees bytes that are not UTF-8 */
    char *text = NULL;
    size_t len = 0;
    int st = io_yaml_read(path, "an import map", &text, &len, d);
    if (st != RR_OK)
        return st;
    struct fy_document *fyd = NULL;
    rr_yaml_error ye;
    if ((st = rr_yaml_build(text, len, &fyd, &ye)) != RR_OK) {
        if (st == RR_EPARSE)
            rr_diag_set(d, path, ye.line, NULL, "a YAML document", NULL, "%s",
                        ye.msg[0] ? ye.msg : "YAML syntax error");
        free(text);
        return st;
    }
    struct fy_node *root = fy_document_root(fyd);
    struct fy_node *sec = root && fy_node_is_mapping(root)
                              ? fy_node_mapping_lookup_by_string(root, "import", 6)
                              : NULL;
    if (!root || !fy_node_is_mapping(root)) {
        rr_diag_set(d, path, 1, NULL, "a YAML mapping with an import: section", NULL, NULL);
        st = RR_EPARSE;
    } else if (sec) {
        st = io_import_parse_node(sec, path, m, d);
    }
    fy_document_destroy(fyd); /* before the text it points into */
    free(text);
    return st;
}
