/* io_tir.c - TNO/ADAMS tyre property (.tir) reader for the Magic Formula parameters.
 *
 * Format accepted (as in the shipped assets/tyres files): '[SECTION]' headers; 'KEY = value'
 * lines; '$' comments (whole line or trailing, outside quotes); '!' comment lines; '{...}' table
 * blocks (a line starting with '{' opens a table; its rows, up to the next '[SECTION]', are
 * skipped); values that are numbers (strtod syntax without hex: '1.75e+005', '-0.0') or quoted
 * strings ('PAC2002', "Left"); LF or CRLF line ends; leading blanks anywhere; a UTF-8 BOM. Keys are
 * matched case-insensitively and stored under the canonical upper-case name.
 *
 * Rules: a key twice in one section, or a model coefficient twice anywhere, is an error (MASS may
 * appear in both [UNITS] and [INERTIA]). Values of keys the model does not use are checked for
 * syntax only (a number-looking value must parse; NaN/inf never pass), otherwise ignored.
 * FITTYP 6/21 -> MF 5.2, 61/62 -> MF 6.1; no FITTYP with PROPERTY_FILE_FORMAT='PAC2002' -> MF 5.2
 * (fittyp recorded as 6); no FITTYP otherwise is an error. TYRESIDE LEFT/RIGHT in any case (quoted
 * or bare); absent -> left (+1).
 * Defaults for absent keys follow RR_TYRE_PARAMS in rr_tyre.h: REQ (and REQ61 for MF 6.1) are
 * errors naming the key, ZERO -> 0, ONE -> 1; present[] records what the file gave. INFLPRES
 * absent -> NOMPRES. FNOMIN in (0, 1e6] N, UNLOADED_RADIUS in (0, 5] m, LFZO in (0, 100],
 * VERTICAL_STIFFNESS and NOMPRES 0 or up to 1e9 N/m / 1e8 Pa (RR_ERANGE naming the key).
 */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io_scene_files.h"
#include "rollreplay/rr_parse.h"
#include "rollreplay/rr_scene.h"

#define TIR_KEY_MAX 64
#define TIR_SEC_MAX 64

#define TK_ZERO 0
#define TK_REQ 1
#define TK_REQ61 2
#define TK_ONE 3
static const unsigned char kind_tab[RR_TYRE_NPARAM] = {
#define KIND_ROW_(name, kind) TK_##kind,
    RR_TYRE_PARAMS(KIND_ROW_)
#undef KIND_ROW_
};

typedef struct seen_key {
    char sec[TIR_SEC_MAX];
    char key[TIR_KEY_MAX];
} seen_key;

typedef struct tir_parser {
    const char *path;
    rr_diag *d;
    rr_tyre_params *p;
    int line_of[RR_TYRE_NPARAM];
    char section[TIR_SEC_MAX];
    int in_table;
    int n_keys;
    seen_key *seen;
    int n_seen, cap_seen;
    int fittyp_line;
    double fittyp;
    int side_line;
    char side[32];
    char format[32];
} tir_parser;

static int fail(tir_parser *tp, int status, int line, const char *key, const char *expected,
                const char *found, const char *msg) {
    rr_diag_set(tp->d, tp->path, line, key, expected, found, "%s", msg ? msg : "");
    return status;
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
static char to_upper(char c) { return (c >= 'a' && c <= 'z') ? (char)(c - 'a' + 'A') : c; }
static int is_key_char(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

static char *trim(char *s) {
    while (is_blank(*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && is_blank(s[n - 1]))
        s[--n] = '\0';
    return s;
}

static int ci_eq(const char *a, const char *b) {
    for (; *a && *b; a++, b++)
        if (to_upper(*a) != to_upper(*b))
            return 0;
    return *a == *b;
}

/* Parses a number token (rr_parse_double: the whole token, decimal syntax). Returns 0 and *v on
 * success, 1 when it is not a number, 2 when it is NaN or infinite (including overflow). */
static int parse_number(const char *tok, double *v) {
    int st = rr_parse_double(tok, -DBL_MAX, DBL_MAX, v);
    return st == RR_OK ? 0 : st == RR_EPARSE ? 1 : 2;
}

static int looks_numeric(const char *tok) {
    const char *t = tok;
    if (*t == '+' || *t == '-')
        t++;
    return (*t >= '0' && *t <= '9') || *t == '.' || ci_eq(t, "nan") || ci_eq(t, "inf") ||
           ci_eq(t, "infinity");
}

static int param_index(const char *key) {
    for (int i = 0; i < RR_TYRE_NPARAM; i++)
        if (strcmp(key, rr_tyre_param_name(i)) == 0)
            return i;
    return -1;
}

static int remember_key(tir_parser *tp, const char *key, int line) {
    for (int i = 0; i < tp->n_seen; i++)
        if (strcmp(tp->seen[i].key, key) == 0 && strcmp(tp->seen[i].sec, tp->section) == 0)
            return fail(tp, RR_EPARSE, line, key, "each key once per section", "a duplicate key",
                        "duplicate key");
    if (tp->n_seen == tp->cap_seen) {
        int cap = tp->cap_seen ? 2 * tp->cap_seen : 256;
        seen_key *s = realloc(tp->seen, (size_t)cap * sizeof *s);
        if (!s)
            return fail(tp, RR_ENOMEM, line, key, NULL, NULL, "out of memory");
        tp->seen = s;
        tp->cap_seen = cap;
    }
    snprintf(tp->seen[tp->n_seen].sec, TIR_SEC_MAX, "%s", tp->section);
    snprintf(tp->seen[tp->n_seen].key, TIR_KEY_MAX, "%s", key);
    tp->n_seen++;
    return RR_OK;
}

/* Copies at most 80 characters of s for a diagnostic. */
static const char *excerpt(const char *s, char buf[96]) {
    snprintf(buf, 96, "%.80s%s", s, strlen(s) > 80 ? "..." : "");
    return buf;
}

static int parse_line(tir_parser *tp, char *raw, int line) {
    char ex[96];
    char *s = raw;
    while (is_blank(*s))
        s++;
    if (*s == '\0' || *s == '$' || *s == '!')
        return RR_OK;
    if (*s == '[') { /* section header */
        char *close = strchr(s, ']');
        if (!close)
            return fail(tp, RR_EPARSE, line, "", "a section header '[NAME]'", "no ']'",
                        "unterminated section header");
        char *rest = trim(close + 1);
        if (*rest && *rest != '$' && *rest != '!')
            return fail(tp, RR_EPARSE, line, "", "nothing after ']'", "more text",
                        "text after section header");
        *close = '\0';
        char *name = trim(s + 1);
        size_t n = strlen(name);
        if (n == 0 || n >= TIR_SEC_MAX)
            return fail(tp, RR_EPARSE, line, "", "a section name of 1-63 characters",
                        n ? "a longer name" : "an empty name", "bad section name");
        for (size_t i = 0; i <= n; i++)
            tp->section[i] = to_upper(name[i]);
        tp->in_table = 0;
        return RR_OK;
    }
    if (*s == '{') { /* table block: skip up to the next section */
        tp->in_table = 1;
        return RR_OK;
    }
    if (tp->in_table)
        return RR_OK;

    char *eq = strchr(s, '=');
    if (!eq)
        return fail(tp, RR_EPARSE, line, "", "KEY = value", "a line without '='",
                    "line is neither a comment, a section nor KEY = value");
    *eq = '\0';
    char *key_raw = trim(s);
    char key[TIR_KEY_MAX];
    size_t kn = strlen(key_raw);
    if (kn == 0)
        return fail(tp, RR_EPARSE, line, "", "a key name before '='", "nothing", "missing key");
    if (kn >= TIR_KEY_MAX)
        return fail(tp, RR_EPARSE, line, "", "a key name of at most 63 characters", "a longer name",
                    "key too long");
    for (size_t i = 0; i <= kn; i++) {
        if (i < kn && !is_key_char(key_raw[i]))
            return fail(tp, RR_EPARSE, line, "", "a key name (letters, digits, '_')",
                        "another character", "bad key name");
        key[i] = to_upper(key_raw[i]);
    }

    /* value: quoted string or bare token, then an optional '$' comment */
    char *v = eq + 1;
    while (is_blank(*v))
        v++;
    int quoted = 0;
    char *val;
    if (*v == '\'' || *v == '"') {
        char q = *v;
        char *close = strchr(v + 1, q);
        if (!close)
            return fail(tp, RR_EPARSE, line, key, "a closing quote", excerpt(v, ex),
                        "unterminated string");
        char *rest = trim(close + 1);
        if (*rest && *rest != '$')
            return fail(tp, RR_EPARSE, line, key, "a '$' comment or nothing after the string",
                        excerpt(rest, ex), "text after string value");
        *close = '\0';
        val = v + 1;
        quoted = 1;
    } else {
        char *dollar = strchr(v, '$');
        if (dollar)
            *dollar = '\0';
        val = trim(v);
        if (*val == '\0')
            return fail(tp, RR_EPARSE, line, key, "a value after '='", "nothing", "missing value");
    }

    int st = remember_key(tp, key, line);
    if (st)
        return st;
    tp->n_keys++;

    if (strcmp(key, "TYRESIDE") == 0) {
        snprintf(tp->side, sizeof tp->side, "%s", trim(val));
        tp->side_line = line;
        return RR_OK;
    }
    if (strcmp(key, "PROPERTY_FILE_FORMAT") == 0) {
        snprintf(tp->format, sizeof tp->format, "%s", trim(val));
        return RR_OK;
    }
    int idx = param_index(key);
    int wants_number = idx >= 0 || strcmp(key, "FITTYP") == 0;
    double x = 0.0;
    int num = quoted ? 1 : parse_number(val, &x);
    if (num == 2)
        return fail(tp, RR_EPARSE, line, key, "a finite number", excerpt(val, ex),
                    "NaN or infinite value");
    if (num == 1 && (wants_number || (!quoted && looks_numeric(val))))
        return fail(tp, RR_EPARSE, line, key, "a number", excerpt(val, ex), "bad number");
    if (strcmp(key, "FITTYP") == 0) {
        tp->fittyp = x;
        tp->fittyp_line = line;
        return RR_OK;
    }
    if (idx < 0)
        return RR_OK; /* a key this model does not use */
    if (tp->p->present[idx]) {
        rr_diag_set(tp->d, tp->path, line, key, "each coefficient once", "a second definition",
                    "coefficient defined twice (first on line %d)", tp->line_of[idx]);
        return RR_EPARSE;
    }
    rr_tyre_param_set(tp->p, key, x);
    tp->line_of[idx] = line;
    return RR_OK;
}

static int finish(tir_parser *tp) {
    rr_tyre_params *p = tp->p;
    char buf[64];
    if (tp->n_keys == 0)
        return fail(tp, RR_EPARSE, 0, "", "KEY = value lines", "none", "no parameters in file");

    /* equation set */
    if (tp->fittyp_line) {
        /* range first: converting a double outside int's range (1e99) is undefined */
        int ft = tp->fittyp >= 0 && tp->fittyp <= 100 ? (int)tp->fittyp : -1;
        snprintf(buf, sizeof buf, "%.17g", tp->fittyp);
        if ((double)ft != tp->fittyp || !(ft == 6 || ft == 21 || ft == 61 || ft == 62))
            return fail(tp, RR_EPARSE, tp->fittyp_line, "FITTYP",
                        "6, 21 (MF 5.2), 61 or 62 (MF 6.1)", buf,
                        "unsupported Magic Formula version");
        p->fittyp = ft;
        p->mf_version = (ft == 6 || ft == 21) ? 52 : 61;
    } else if (ci_eq(tp->format, "PAC2002")) {
        p->fittyp = 6;
        p->mf_version = 52;
    } else {
        return fail(tp, RR_EPARSE, 0, "FITTYP", "FITTYP or PROPERTY_FILE_FORMAT = 'PAC2002'",
                    tp->format[0] ? tp->format : "neither", "Magic Formula version unknown");
    }

    /* tyre side of the fit */
    if (!tp->side_line || ci_eq(tp->side, "LEFT"))
        p->side = +1;
    else if (ci_eq(tp->side, "RIGHT"))
        p->side = -1;
    else
        return fail(tp, RR_EPARSE, tp->side_line, "TYRESIDE", "'LEFT' or 'RIGHT'", tp->side,
                    "unknown tyre side");

    /* required coefficients */
    for (int i = 0; i < RR_TYRE_NPARAM; i++) {
        int req = kind_tab[i] == TK_REQ || (kind_tab[i] == TK_REQ61 && p->mf_version == 61);
        if (req && !p->present[i])
            return fail(tp, RR_EPARSE, 0, rr_tyre_param_name(i),
                        p->mf_version == 61 ? "a value (required by the MF 6.1 equations)"
                                            : "a value (required by the MF 5.2 equations)",
                        "absent", "missing coefficient");
    }
    /* the physical ranges of the coefficients that set the scale of everything else: one table,
     * checked here so that a bad file names its key (FNOMIN = 1e308 would otherwise surface as a
     * non-finite state of the scene at t = 0) */
    static const struct {
        int i;
        double lo, hi; /* lo < x <= hi */
        const char *what;
    } ranges[] = {
        {RR_TP_FNOMIN, 0.0, 1e6, "a nominal load in (0, 1e6] N"},
        {RR_TP_UNLOADED_RADIUS, 0.0, 5.0, "a radius in (0, 5] m"},
        {RR_TP_LFZO, 0.0, 100.0, "a scale factor in (0, 100]"},
        {RR_TP_VERTICAL_STIFFNESS, -1.0, 1e9, "0 (absent) or a stiffness in (0, 1e9] N/m"},
        {RR_TP_NOMPRES, -1.0, 1e8, "0 (absent) or a pressure in (0, 1e8] Pa"},
    };
    for (size_t k = 0; k < sizeof ranges / sizeof ranges[0]; k++) {
        int i = ranges[k].i;
        double x = 0.0;
        rr_tyre_param_get(p, rr_tyre_param_name(i), &x);
        if (!(x > ranges[k].lo && x <= ranges[k].hi) || (ranges[k].lo < 0 && x < 0)) {
            snprintf(buf, sizeof buf, "%.17g", x);
            return fail(tp, RR_ERANGE, tp->line_of[i], rr_tyre_param_name(i), ranges[k].what, buf,
                        "value out of range");
        }
    }
    if (!p->present[RR_TP_INFLPRES])
        p->INFLPRES = p->NOMPRES; /* no pressure change unless the file says so */
    snprintf(p->source, sizeof p->source, "%s", tp->path);
    return RR_OK;
}

/* parses the n bytes at buf (modified in place: line ends become NULs) into p */
static int tir_parse(const char *path, char *buf, size_t n, rr_tyre_params *p, rr_diag *d) {
    memset(p, 0, sizeof *p);
    tir_parser tp;
    memset(&tp, 0, sizeof tp);
    tp.path = path;
    tp.d = d;
    rr_tyre_params tmp;
    rr_tyre_params_init(&tmp);
    tp.p = &tmp;
    int st = RR_OK;
    if (n == 0) {
        st = fail(&tp, RR_EPARSE, 0, "", "KEY = value lines", "an empty file", "empty file");
        goto done;
    }

    /* split into lines (LF or CRLF) and parse each */
    int line = 0;
    char *s = buf, *end = buf + n;
    if (n >= 3 && memcmp(buf, "\xEF\xBB\xBF", 3) == 0)
        s += 3; /* UTF-8 byte order mark */
    while (s < end && st == RR_OK) {
        char *nl = memchr(s, '\n', (size_t)(end - s));
        char *e = nl ? nl : end;
        line++;
        if (memchr(s, '\0', (size_t)(e - s))) {
            st = fail(&tp, RR_EPARSE, line, "", "text", "a NUL byte", "binary data in file");
            break;
        }
        *e = '\0';
        if (e > s && e[-1] == '\r')
            e[-1] = '\0';
        st = parse_line(&tp, s, line);
        s = e + 1;
    }
    if (st == RR_OK)
        st = finish(&tp);

done:
    free(tp.seen);
    if (st == RR_OK)
        *p = tmp;
    else
        memset(p, 0, sizeof *p);
    return st;
}

int io_tir_parse_text(const char *path, const char *text, size_t n, rr_tyre_params *p, rr_diag *d) {
    RR_ASSERT(path && p && (text || !n));
    rr_diag_clear(d);
    char *buf = malloc(n + 1);
    if (!buf) {
        memset(p, 0, sizeof *p);
        return RR_ENOMEM;
    }
    if (n)
        memcpy(buf, text, n);
    buf[n] = '\0';
    int st = tir_parse(path, buf, n, p, d);
    free(buf);
    return st;
}

int rr_tir_load(const char *path, rr_tyre_params *p, rr_diag *d) {
    RR_ASSERT(path && p);
    rr_diag_clear(d);
    memset(p, 0, sizeof *p);
    char *buf = NULL;
    size_t n = 0;
    int st = rr_text_load(path, (size_t)IO_TIR_MAX_BYTES, &buf, &n, d);
    if (st == RR_ENOTFOUND)
        st = RR_EIO; /* this reader's contract: every file-system failure is RR_EIO */
    if (st == RR_OK)
        st = tir_parse(path, buf, n, p, d);
    free(buf);
    return st;
}
