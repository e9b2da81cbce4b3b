/* traj.c - the trajectory contract in memory: the channel table (RR_TRAJ_CHANNELS), the
 * metadata table and its typed accessors (RR_TRAJ_META_KEYS), storage, interpolated sampling and
 * derivation of missing channels. No file I/O here (that is io_traj.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_rules.h"
#include "rollreplay/rr_traj.h"

#define NAME_(name, unit, doc) #name,
#define UNIT_(name, unit, doc) #unit,
#define DOC_(name, unit, doc) doc,
static const char *const ch_names[RR_TRAJ_NCH] = {RR_TRAJ_CHANNELS(NAME_)};
static const char *const ch_units[RR_TRAJ_NCH] = {RR_TRAJ_CHANNELS(UNIT_)};
static const char *const ch_docs[RR_TRAJ_NCH] = {RR_TRAJ_CHANNELS(DOC_)};
#undef NAME_
#undef UNIT_
#undef DOC_

const char *rr_channel_name(int ch) { return (ch >= 0 && ch < RR_TRAJ_NCH) ? ch_names[ch] : "?"; }
const char *rr_channel_unit(int ch) { return (ch >= 0 && ch < RR_TRAJ_NCH) ? ch_units[ch] : "?"; }
const char *rr_channel_doc(int ch) { return (ch >= 0 && ch < RR_TRAJ_NCH) ? ch_docs[ch] : "?"; }

int rr_channel_find(const char *name) {
    if (!name)
        return -1;
    for (int i = 0; i < RR_TRAJ_NCH; i++) {
        size_t n = strlen(ch_names[i]);
        if (strcmp(name, ch_names[i]) == 0)
            return i;
        /* header form name_unit */
        if (strncmp(name, ch_names[i], n) == 0 && name[n] == '_' &&
            strcmp(name + n + 1, ch_units[i]) == 0)
            return i;
    }
    return -1;
}

int rr_channel_is_flag(int ch) {
    return ch == RR_CH_lift1 || ch == RR_CH_lift2 || ch == RR_CH_lift3 || ch == RR_CH_lift4 ||
           ch == RR_CH_spun || ch == RR_CH_phase || ch == RR_CH_state;
}

void rr_traj_init_empty(rr_traj *tr) { memset(tr, 0, sizeof *tr); }

int rr_traj_add_channel(rr_traj *tr, int ch) {
    if (ch < 0 || ch >= RR_TRAJ_NCH)
        return RR_EINVAL;
    if (tr->col[ch]) {
        tr->present[ch] = 1;
        return RR_OK;
    }
    size_t cap = tr->cap > 0 ? (size_t)tr->cap : 1;
    tr->col[ch] = malloc(cap * sizeof(double));
    if (!tr->col[ch])
        return RR_ENOMEM;
    for (int i = 0; i < tr->nrows; i++)
        tr->col[ch][i] = NAN;
    tr->present[ch] = 1;
    return RR_OK;
}

int rr_traj_init(rr_traj *tr, int cap) {
    rr_traj_init_empty(tr);
    if (cap < 1)
        cap = 1;
    tr->cap = cap;
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (rr_traj_add_channel(tr, c) != RR_OK) {
            rr_traj_free(tr);
            return RR_ENOMEM;
        }
    }
    return RR_OK;
}

int rr_traj_reserve(rr_traj *tr, int cap) {
    if (cap <= tr->cap)
        return RR_OK;
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (!tr->col[c])
            continue;
        double *p = realloc(tr->col[c], (size_t)cap * sizeof(double));
        if (!p)
            return RR_ENOMEM;
        tr->col[c] = p;
    }
    tr->cap = cap;
    return RR_OK;
}

int rr_traj_append(rr_traj *tr, const double row[RR_TRAJ_NCH]) {
    if (tr->nrows >= tr->cap)
        return RR_ERANGE;
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        if (tr->col[c])
            tr->col[c][tr->nrows] = row[c];
    tr->nrows++;
    return RR_OK;
}

void rr_traj_free(rr_traj *tr) {
    if (!tr)
        return;
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        free(tr->col[c]);
    memset(tr, 0, sizeof *tr);
}

/* ---------------------------------------------------------------- metadata table */
typedef struct meta_def {
    const char *name, *unit, *doc;
    rr_meta_type type;
    double def_num;
    const char *def_str;
} meta_def;

#define DNUM_NUM(d) (d)
#define DNUM_INT(d) (d)
#define DNUM_STR(d) NAN
#define DSTR_NUM(d) NULL
#define DSTR_INT(d) NULL
#define DSTR_STR(d) d
#define ROW_(name, type, unit, def, doc)                                                           \
    {#name, #unit, doc, RR_META_##type, DNUM_##type(def), DSTR_##type(def)},
static const meta_def meta_defs[RR_TRAJ_NMETA] = {RR_TRAJ_META_KEYS(ROW_)};
#undef ROW_

static const meta_def *meta_def_of(int key) {
    return key >= 0 && key < RR_TRAJ_NMETA ? &meta_defs[key] : NULL;
}

const char *rr_meta_name(int key) { return meta_def_of(key) ? meta_defs[key].name : "?"; }
const char *rr_meta_unit(int key) { return meta_def_of(key) ? meta_defs[key].unit : "?"; }
const char *rr_meta_doc(int key) { return meta_def_of(key) ? meta_defs[key].doc : "?"; }
rr_meta_type rr_meta_type_of(int key) {
    return meta_def_of(key) ? meta_defs[key].type : RR_META_STR;
}
double rr_meta_default_num(int key) { return meta_def_of(key) ? meta_defs[key].def_num : NAN; }
const char *rr_meta_default_str(int key) {
    return meta_def_of(key) ? meta_defs[key].def_str : NULL;
}

int rr_meta_find(const char *name) {
    if (!name)
        return -1;
    for (int k = 0; k < RR_TRAJ_NMETA; k++)
        if (!strcmp(name, meta_defs[k].name))
            return k;
    return -1;
}

/* ---------------------------------------------------------------- metadata entries */
int rr_traj_meta_set(rr_traj *tr, const char *key, const char *value) {
    for (int i = 0; i < tr->nmeta; i++) {
        if (strcmp(tr->meta[i].key, key) == 0) {
            snprintf(tr->meta[i].value, sizeof tr->meta[i].value, "%s", value);
            return RR_OK;
        }
    }
    if (tr->nmeta >= RR_TRAJ_MAX_META)
        return RR_ERANGE;
    snprintf(tr->meta[tr->nmeta].key, sizeof tr->meta[0].key, "%s", key);
    snprintf(tr->meta[tr->nmeta].value, sizeof tr->meta[0].value, "%s", value);
    tr->nmeta++;
    return RR_OK;
}

const char *rr_traj_meta_get(const rr_traj *tr, const char *key) {
    for (int i = 0; i < tr->nmeta; i++)
        if (strcmp(tr->meta[i].key, key) == 0)
            return tr->meta[i].value;
    return NULL;
}

int rr_traj_meta_put_num(rr_traj *tr, rr_meta_key key, double value) {
    const meta_def *m = meta_def_of((int)key);
    if (!m || m->type == RR_META_STR || !isfinite(value))
        return RR_EINVAL;
    char buf[64];
    if (m->type == RR_META_INT)
        snprintf(buf, sizeof buf, "%.0f", value);
    else
        snprintf(buf, sizeof buf, "%.9g", value);
    return rr_traj_meta_set(tr, m->name, buf);
}

int rr_traj_meta_put_str(rr_traj *tr, rr_meta_key key, const char *value) {
    const meta_def *m = meta_def_of((int)key);
    if (!m || m->type != RR_META_STR || !value)
        return RR_EINVAL;
    return rr_traj_meta_set(tr, m->name, value);
}

int rr_traj_meta_get_num(const rr_traj *tr, rr_meta_key key, double *out) {
    const meta_def *m = meta_def_of((int)key);
    *out = m ? m->def_num : NAN;
    if (!m || m->type == RR_META_STR)
        return 0;
    const char *v = rr_traj_meta_get(tr, m->name);
    if (!v || !*v)
        return 0;
    char *end = NULL;
    double x = strtod(v, &end);
    while (end && (*end == ' ' || *end == '\t'))
        end++;
    if (!end || end == v || *end != '\0' || !isfinite(x))
        return 0;
    *out = x;
    return 1;
}

const char *rr_traj_meta_get_str(const rr_traj *tr, rr_meta_key key) {
    const meta_def *m = meta_def_of((int)key);
    if (!m)
        return "";
    const char *v = rr_traj_meta_get(tr, m->name);
    if (v)
        return v;
    return m->def_str ? m->def_str : "";
}

int rr_traj_angles_deg(const rr_traj *tr) {
    return strcmp(rr_traj_meta_get_str(tr, RR_META_angles), "rad") != 0;
}

int rr_traj_model_rows(const rr_traj *tr) {
    if (!tr->present[RR_CH_phase] || !tr->col[RR_CH_phase])
        return tr->nrows;
    const double *ph = tr->col[RR_CH_phase];
    for (int i = 0; i < tr->nrows; i++)
        if (ph[i] >= 0.5)
            return i;
    return tr->nrows;
}

int rr_traj_nan_report(const rr_traj *tr, const int *ch, int nch, char *out, size_t cap) {
    RR_ASSERT(tr && out && cap > 0);
    out[0] = '\0';
    const int rows = rr_traj_model_rows(tr), n = ch ? nch : RR_TRAJ_NCH;
    int found = 0;
    size_t len = 0;
    for (int k = 0; k < n; k++) {
        const int c = ch ? ch[k] : k;
        if (c < 0 || c >= RR_TRAJ_NCH || !tr->present[c] || !tr->col[c])
            continue;
        int first = -1, last = -1, cnt = 0;
        for (int i = 0; i < rows; i++)
            if (isnan(tr->col[c][i])) {
                if (first < 0)
                    first = i;
                last = i;
                cnt++;
            }
        if (!cnt)
            continue;
        const double *t = tr->present[RR_CH_t] ? tr->col[RR_CH_t] : NULL;
        int w;
        if (!t)
            w = snprintf(out + len, cap - len, "%s%s (%d rows)", found ? ", " : "",
                         rr_channel_name(c), cnt);
        else if (first == last)
            w = snprintf(out + len, cap - len, "%s%s at t = %.9g s", found ? ", " : "",
                         rr_channel_name(c), t[first]);
        else
            w = snprintf(out + len, cap - len, "%s%s at t = %.9g..%.9g s (%d rows)",
                         found ? ", " : "", rr_channel_name(c), t[first], t[last], cnt);
        found++;
        if (w > 0)
            len += (size_t)w < cap - len ? (size_t)w : cap - len - 1;
    }
    return found;
}

int rr_traj_last_row(const rr_traj *tr, double t) {
    const double *ts = tr->col[RR_CH_t];
    int lo = 0, hi = tr->nrows - 1;
    if (t < ts[0])
        return -1;
    if (t >= ts[hi])
        return hi;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (ts[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void rr_traj_sample(const rr_traj *tr, double t, double row[RR_TRAJ_NCH]) {
    const double *ts = tr->col[RR_CH_t];
    int n = tr->nrows;
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        row[c] = NAN;
    if (!ts || n < 1)
        return;
    /* the interval [i, i+1] holding t */
    int i = t <= ts[0] ? 0 : rr_traj_last_row(tr, t);
    double w = 0.0;
    if (i + 1 < n && t > ts[0]) {
        double span = ts[i + 1] - ts[i];
        w = span > 0 ? (t - ts[i]) / span : 0.0;
    }
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        if (!tr->present[c] || !tr->col[c])
            continue;
        const double *x = tr->col[c];
        if (w == 0.0 || rr_channel_is_flag(c) || i + 1 >= n)
            row[c] = x[i];
        else
            row[c] = x[i] + w * (x[i + 1] - x[i]);
    }
    row[RR_CH_t] = t < ts[0] ? ts[0] : (t > ts[n - 1] ? ts[n - 1] : t);
}

static int fill(rr_traj *tr, int ch, unsigned char *mask) {
    int st = rr_traj_add_channel(tr, ch);
    if (st == RR_OK && mask)
        mask[ch] = 1;
    return st;
}

int rr_traj_derive_missing(rr_traj *tr, double u0, unsigned char derived_mask[RR_TRAJ_NCH]) {
    int n = tr->nrows, st;
    if (derived_mask)
        memset(derived_mask, 0, RR_TRAJ_NCH);
    if (n < 1 || !tr->present[RR_CH_t])
        return RR_EINVAL;
    double meta_u0;
    if (!(u0 > 0) && rr_traj_meta_get_num(tr, RR_META_u0, &meta_u0))
        u0 = meta_u0;
    const double *t = tr->col[RR_CH_t];
    /* yaw angle from the yaw rate */
    if (!tr->present[RR_CH_psi] && tr->present[RR_CH_r]) {
        if ((st = fill(tr, RR_CH_psi, derived_mask)))
            return st;
        double *psi = tr->col[RR_CH_psi], *r = tr->col[RR_CH_r];
        psi[0] = 0.0;
        for (int i = 1; i < n; i++)
            psi[i] = psi[i - 1] + 0.5 * (r[i] + r[i - 1]) * (t[i] - t[i - 1]);
    }
    /* path from forward speed, lateral velocity and yaw (trapezoidal) */
    if (!tr->present[RR_CH_x] && !tr->present[RR_CH_y] && u0 > 0 && tr->present[RR_CH_psi]) {
        if ((st = fill(tr, RR_CH_x, derived_mask)) || (st = fill(tr, RR_CH_y, derived_mask)))
            return st;
        double *x = tr->col[RR_CH_x], *y = tr->col[RR_CH_y], *psi = tr->col[RR_CH_psi];
        const double *v = tr->present[RR_CH_v] ? tr->col[RR_CH_v] : NULL;
        x[0] = y[0] = 0.0;
        for (int i = 1; i < n; i++) {
            double dt = t[i] - t[i - 1];
            double v0 = v ? v[i - 1] : 0.0, v1 = v ? v[i] : 0.0;
            double dx0 = u0 * cos(psi[i - 1]) - v0 * sin(psi[i - 1]);
            double dx1 = u0 * cos(psi[i]) - v1 * sin(psi[i]);
            double dy0 = u0 * sin(psi[i - 1]) + v0 * cos(psi[i - 1]);
            double dy1 = u0 * sin(psi[i]) + v1 * cos(psi[i]);
            x[i] = x[i - 1] + 0.5 * (dx0 + dx1) * dt;
            y[i] = y[i - 1] + 0.5 * (dy0 + dy1) * dt;
        }
    }
    /* body slip from v */
    if (!tr->present[RR_CH_beta] && tr->present[RR_CH_v] && u0 > 0) {
        if ((st = fill(tr, RR_CH_beta, derived_mask)))
            return st;
        for (int i = 0; i < n; i++)
            tr->col[RR_CH_beta][i] = atan(tr->col[RR_CH_v][i] / u0);
    }
    /* hand-wheel angle from the front steer and the steering ratio */
    double ratio;
    if (!tr->present[RR_CH_swa] && tr->present[RR_CH_delta1] &&
        rr_traj_meta_get_num(tr, RR_META_steer_ratio, &ratio)) {
        if ((st = fill(tr, RR_CH_swa, derived_mask)))
            return st;
        for (int i = 0; i < n; i++)
            tr->col[RR_CH_swa][i] = tr->col[RR_CH_delta1][i] * ratio;
    }
    /* RCF (SPEC.md section 5, eq. 28) where the vehicle is known (tf, tr, hs, hra in the
     * metadata: the file's own, or a scene's / vehicle file's written in by the replay; never
     * the defaults): g [(tf + tr)/2 - hs |phi|] - |ay| (hs + hra + dz) - Ixx |phidd| / ms, with
     * dz the CG rise channel when given (else 0: it is second order in phi), phidd the central
     * difference of p (else the second difference of phi), and the inertia term only with Ixx
     * and ms in the metadata. */
    double tf, trk, hs, hra;
    if (!tr->present[RR_CH_rcf] && tr->present[RR_CH_phi] && tr->present[RR_CH_ay] &&
        rr_traj_meta_get_num(tr, RR_META_tf, &tf) && rr_traj_meta_get_num(tr, RR_META_tr, &trk) &&
        rr_traj_meta_get_num(tr, RR_META_hs, &hs) && rr_traj_meta_get_num(tr, RR_META_hra, &hra)) {
        if ((st = fill(tr, RR_CH_rcf, derived_mask)))
            return st;
        double ixx, ms;
        int inertia = rr_traj_meta_get_num(tr, RR_META_Ixx, &ixx) &&
                      rr_traj_meta_get_num(tr, RR_META_ms, &ms) && ms > 0;
        const double *phi = tr->col[RR_CH_phi], *ay = tr->col[RR_CH_ay];
        const double *dz = tr->present[RR_CH_cgrise] ? tr->col[RR_CH_cgrise] : NULL;
        const double *p = tr->present[RR_CH_p] ? tr->col[RR_CH_p] : NULL;
        for (int i = 0; i < n; i++) {
            double phidd = 0.0;
            if (inertia && n >= 3) {
                int a = i == 0 ? 0 : i - 1, b = i == n - 1 ? n - 1 : i + 1;
                if (p) {
                    phidd = (p[b] - p[a]) / (t[b] - t[a]);
                } else {
                    a = i < 1 ? 0 : (i > n - 2 ? n - 3 : i - 1); /* three rows about i */
                    b = a + 2;
                    int m = a + 1;
                    phidd =
                        2.0 *
                        ((phi[b] - phi[m]) / (t[b] - t[m]) - (phi[m] - phi[a]) / (t[m] - t[a])) /
                        (t[b] - t[a]);
                }
            }
            tr->col[RR_CH_rcf][i] =
                rr_rcf_eq28(tf, trk, hs, hra, inertia ? ixx : 0.0, inertia ? ms : 1.0, phi[i],
                            ay[i], dz ? dz[i] : 0.0, phidd);
        }
    }
    /* lift flags from tyre loads */
    for (int w = 0; w < 4; w++) {
        int lf = RR_CH_lift1 + w, fz = RR_CH_fz1 + w;
        if (!tr->present[lf] && tr->present[fz]) {
            if ((st = fill(tr, lf, derived_mask)))
                return st;
            for (int i = 0; i < n; i++)
                tr->col[lf][i] = tr->col[fz][i] <= 0.0 ? 1.0 : 0.0;
        }
    }
    return RR_OK;
}
