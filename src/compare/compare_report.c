/* compare_report.c - the comparison written down: DIFFDIR/report.json for machines (json-c) and
 * DIFFDIR/index.html for people (plain stdio, every interpolated string escaped). Both written
 * atomically; non-finite numbers are JSON null. Frames are listed worst first.
 */
#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_compare.h"
#include "rollreplay/rr_io.h"

static const char *kind_name(int k) {
    return k == RR_COMPARE_RUNS ? "run" : k == RR_COMPARE_FRAMES ? "frames" : "images";
}

static const char *frame_status_name(int s) {
    switch (s) {
    case RR_FRAME_SAME:
        return "same";
    case RR_FRAME_DIFFERENT:
        return "different";
    case RR_FRAME_ONLY_A:
        return "only in A";
    case RR_FRAME_ONLY_B:
        return "only in B";
    default:
        return "error";
    }
}

const char *rr_compare_verdict(int kind, const rr_traj_diff *traj, const rr_frameset_diff *fs,
                               int exit_status) {
    int fdiff = fs && (fs->n_different || fs->n_only_a || fs->n_only_b);
    if (exit_status == 2 || (fs && fs->n_error))
        return "error";
    if (kind == RR_COMPARE_RUNS && traj && traj->differs)
        return fdiff || !fs ? "physics changed" : "physics changed (frames within tolerance)";
    if (fdiff)
        return kind == RR_COMPARE_RUNS     ? "drawing changed"
               : kind == RR_COMPARE_IMAGES ? "images differ"
                                           : "frames differ";
    return "within tolerance";
}

/* ---------------------------------------------------------------- JSON */
static json_object *jnum(double v) {
    if (!isfinite(v))
        return NULL;
    char buf[64];
    snprintf(buf, sizeof buf, "%.9g", v);
    return json_object_new_double_s(v, buf);
}

static void add(json_object *o, const char *k, json_object *v) { json_object_object_add(o, k, v); }

static json_object *jrect(const rr_rect *r) {
    json_object *a = json_object_new_array();
    json_object_array_add(a, json_object_new_int(r->x));
    json_object_array_add(a, json_object_new_int(r->y));
    json_object_array_add(a, json_object_new_int(r->w));
    json_object_array_add(a, json_object_new_int(r->h));
    return a;
}

static void stem_of(const char *name, char *out, size_t n) {
    snprintf(out, n, "%s", name);
    size_t k = strlen(out);
    if (k > 4 && (strcmp(out + k - 4, ".png") == 0 || strcmp(out + k - 4, ".PNG") == 0))
        out[k - 4] = '\0';
}

static json_object *json_stats(const rr_image_stats *s) {
    json_object *o = json_object_new_object();
    add(o, "width", json_object_new_int(s->w));
    add(o, "height", json_object_new_int(s->h));
    add(o, "diff_pixels", json_object_new_int64(s->n_diff));
    add(o, "diff_ratio", jnum(s->diff_ratio));
    add(o, "aa_pixels", json_object_new_int64(s->n_aa));
    add(o, "changed_pixels", json_object_new_int64(s->n_changed));
    add(o, "masked_pixels", json_object_new_int64(s->n_masked));
    add(o, "max_delta", jnum(s->max_delta));
    add(o, "max_channel_diff", json_object_new_int(s->max_channel_diff));
    add(o, "mse", jnum(s->mse));
    add(o, "psnr_db", jnum(s->psnr));
    add(o, "ssim", jnum(s->ssim));
    add(o, "bbox", jrect(&s->bbox));
    add(o, "pass", json_object_new_boolean(s->pass));
    return o;
}

static json_object *json_traj(const rr_traj_diff *t) {
    json_object *o = json_object_new_object();
    add(o, "differs", json_object_new_boolean(t->differs));
    add(o, "rows_a", json_object_new_int(t->rows_a));
    add(o, "rows_b", json_object_new_int(t->rows_b));
    add(o, "t_end_a", jnum(t->t_end_a));
    add(o, "t_end_b", jnum(t->t_end_b));
    add(o, "model_rows_a", json_object_new_int(t->model_rows_a));
    add(o, "model_rows_b", json_object_new_int(t->model_rows_b));
    add(o, "t_continuation_a", jnum(t->t_cont_a));
    add(o, "t_continuation_b", jnum(t->t_cont_b));
    add(o, "t0", jnum(t->t0));
    add(o, "t1", jnum(t->t1));
    add(o, "resampled", json_object_new_boolean(t->resampled));
    add(o, "span_differs", json_object_new_boolean(t->span_differs));
    add(o, "channels_compared", json_object_new_int(t->n_compared));
    add(o, "channels_over", json_object_new_int(t->n_over));
    add(o, "worst_channel",
        t->worst >= 0 ? json_object_new_string(rr_channel_name(t->worst)) : NULL);
    json_object *chs = json_object_new_array();
    static const char *const states[] = {"skipped", "compared", "only in A", "only in B"};
    for (int c = 0; c < RR_TRAJ_NCH; c++) {
        const rr_traj_channel_diff *cd = &t->ch[c];
        if (cd->state == 0)
            continue;
        json_object *e = json_object_new_object();
        add(e, "name", json_object_new_string(rr_channel_name(c)));
        add(e, "unit", json_object_new_string(rr_channel_unit(c)));
        add(e, "state", json_object_new_string(states[cd->state]));
        add(e, "max_abs", jnum(cd->max_abs));
        add(e, "t_max", jnum(cd->t_max));
        add(e, "peak_b", jnum(cd->peak_b));
        add(e, "max_rel", jnum(cd->max_rel));
        add(e, "limit", jnum(cd->limit));
        add(e, "nan_mismatches", json_object_new_int(cd->n_nan));
        add(e, "over", json_object_new_boolean(cd->over));
        json_object_array_add(chs, e);
    }
    add(o, "channels", chs);
    return o;
}

static json_object *json_frames(const rr_frameset_diff *fs, const int *order) {
    json_object *o = json_object_new_object();
    add(o, "count", json_object_new_int(fs->n));
    add(o, "same", json_object_new_int(fs->n_same));
    add(o, "different", json_object_new_int(fs->n_different));
    add(o, "only_a", json_object_new_int(fs->n_only_a));
    add(o, "only_b", json_object_new_int(fs->n_only_b));
    add(o, "errors", json_object_new_int(fs->n_error));
    add(o, "total_diff_pixels", json_object_new_int64(fs->total_diff_pixels));
    add(o, "min_ssim", jnum(fs->min_ssim));
    add(o, "min_psnr_db", jnum(fs->min_psnr));
    json_object *list = json_object_new_array();
    for (int k = 0; k < fs->n; k++) {
        const rr_frame_result *f = &fs->frames[order[k]];
        json_object *e = json_object_new_object();
        add(e, "name", json_object_new_string(f->name));
        add(e, "status", json_object_new_string(frame_status_name(f->status)));
        if (f->status == RR_FRAME_SAME || f->status == RR_FRAME_DIFFERENT)
            add(e, "stats", json_stats(&f->st));
        if (f->status == RR_FRAME_ERROR)
            add(e, "error", json_object_new_string(f->error_msg));
        if (f->has_images) {
            char stem[256], p[300];
            stem_of(f->name, stem, sizeof stem);
            json_object *im = json_object_new_object();
            snprintf(p, sizeof p, "img/%s.a.png", stem);
            add(im, "a", json_object_new_string(p));
            snprintf(p, sizeof p, "img/%s.b.png", stem);
            add(im, "b", json_object_new_string(p));
            snprintf(p, sizeof p, "img/%s.diff.png", stem);
            add(im, "diff", json_object_new_string(p));
            add(e, "images", im);
        }
        json_object_array_add(list, e);
    }
    add(o, "frames", list);
    return o;
}

static json_object *json_report(const rr_compare_report *r, const int *order) {
    json_object *o = json_object_new_object();
    add(o, "format", json_object_new_string("rollreplay-compare"));
    add(o, "format_version", json_object_new_int(1));
    add(o, "program_version", json_object_new_string(rr_version()));
    add(o, "kind", json_object_new_string(kind_name(r->kind)));
    add(o, "a", json_object_new_string(r->a ? r->a : ""));
    add(o, "b", json_object_new_string(r->b ? r->b : ""));
    add(o, "verdict", json_object_new_string(r->verdict ? r->verdict : ""));
    add(o, "exit_status", json_object_new_int(r->exit_status));
    if (r->opts) {
        json_object *op = json_object_new_object();
        add(op, "threshold", jnum(r->opts->threshold));
        add(op, "include_aa", json_object_new_boolean(r->opts->include_aa));
        add(op, "allow_size_mismatch", json_object_new_boolean(r->opts->allow_size_mismatch));
        add(op, "max_diff_pixels",
            r->opts->max_diff_pixels >= 0 ? json_object_new_int64(r->opts->max_diff_pixels) : NULL);
        add(op, "max_diff_ratio",
            r->opts->max_diff_ratio >= 0 ? jnum(r->opts->max_diff_ratio) : NULL);
        json_object *m = json_object_new_array();
        for (int k = 0; k < r->opts->n_masks; k++)
            json_object_array_add(m, jrect(&r->opts->masks[k]));
        add(op, "masks", m);
        add(op, "mask_image", json_object_new_boolean(r->opts->mask_image != NULL));
        add(o, "options", op);
    }
    if (r->traj)
        add(o, "trajectory", json_traj(r->traj));
    if (r->frames)
        add(o, "frames", json_frames(r->frames, order));
    return o;
}

static int write_json_cb(FILE *f, void *user) {
    const char *s = json_object_to_json_string_ext(
        user, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED | JSON_C_TO_STRING_NOSLASHESCAPE);
    if (!s || fputs(s, f) == EOF || fputc('\n', f) == EOF)
        return RR_EIO;
    return RR_OK;
}

/* ---------------------------------------------------------------- HTML */
static void esc(FILE *f, const char *s) {
    for (; s && *s; s++) {
        switch (*s) {
        case '&':
            fputs("&amp;", f);
            break;
        case '<':
            fputs("&lt;", f);
            break;
        case '>':
            fputs("&gt;", f);
            break;
        case '"':
            fputs("&quot;", f);
            break;
        case '\'':
            fputs("&#39;", f);
            break;
        default:
            fputc(*s, f);
        }
    }
}

/* a path inside href/src: escape for HTML and percent-encode what a URL cannot hold */
static void esc_url(FILE *f, const char *s) {
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c <= ' ' || c >= 0x7f || c == '%' || c == '#' || c == '?' || c == '"' || c == '\'' ||
            c == '<' || c == '>' || c == '&')
            fprintf(f, "%%%02X", c);
        else
            fputc(c, f);
    }
}

static void num(FILE *f, const char *fmt, double v) {
    if (isfinite(v))
        fprintf(f, fmt, v);
    else
        fputs(v > 0 ? "&infin;" : "&ndash;", f);
}

typedef struct html_ctx {
    const rr_compare_report *r;
    const int *order;
} html_ctx;

static int write_html_cb(FILE *f, void *user) {
    const html_ctx *h = user;
    const rr_compare_report *r = h->r;
    fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>rollreplay "
          "compare: ",
          f);
    esc(f, r->verdict);
    fputs("</title>\n<style>body{font:14px sans-serif;margin:1.5em}table{border-collapse:collapse}"
          "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}td.l,th.l{text-align:left}"
          "tr.bad td{background:#fee}img{max-width:32vw;image-rendering:pixelated;"
          "border:1px solid #888}.v{font-size:1.3em;font-weight:bold}</style></head><body>\n",
          f);
    fputs("<h1>rollreplay compare</h1>\n<p>A (reference): <code>", f);
    esc(f, r->a);
    fputs("</code><br>B (candidate): <code>", f);
    esc(f, r->b);
    fprintf(f, "</code></p>\n<p class=\"v\">%s: ", kind_name(r->kind));
    esc(f, r->verdict);
    fprintf(f, " (exit status %d)</p>\n", r->exit_status);
    if (r->opts) {
        fprintf(f, "<p>threshold %g, anti-aliasing %s, gate: ", r->opts->threshold,
                r->opts->include_aa ? "counted" : "ignored");
        if (r->opts->max_diff_pixels < 0 && r->opts->max_diff_ratio < 0)
            fputs("no differing pixel", f);
        if (r->opts->max_diff_pixels >= 0)
            fprintf(f, "at most %lld pixels ", r->opts->max_diff_pixels);
        if (r->opts->max_diff_ratio >= 0)
            fprintf(f, "at most %g of the pixels", r->opts->max_diff_ratio);
        fprintf(f, ", %d mask rectangle(s)%s</p>\n", r->opts->n_masks,
                r->opts->mask_image ? " and a mask image" : "");
    }
    if (r->traj) {
        const rr_traj_diff *t = r->traj;
        fprintf(f, "<h2>Trajectory: %s</h2>\n<p>%d rows in A, %d in B; compared over t = ",
                t->differs ? "changed" : "within tolerance", t->rows_a, t->rows_b);
        num(f, "%g", t->t0);
        fputs(" .. ", f);
        num(f, "%g", t->t1);
        fprintf(f, " s%s%s; %d channels compared, %d out of tolerance.</p>\n",
                t->resampled ? ", B interpolated at A's times" : "",
                t->span_differs ? ", <b>end times differ</b>" : "", t->n_compared, t->n_over);
        if (isfinite(t->t_cont_a) || isfinite(t->t_cont_b)) {
            fputs("<p>Not compared: the roll-plane continuation (not the 9-DOF model)", f);
            if (isfinite(t->t_cont_a))
                fprintf(f, ", A from %.6g s", t->t_cont_a);
            if (isfinite(t->t_cont_b))
                fprintf(f, ", B from %.6g s", t->t_cont_b);
            fputs(".</p>\n", f);
        }
        fputs("<table><tr><th class=\"l\">channel</th><th>max |A&minus;B|</th><th>at t (s)</th>"
              "<th>peak |B|</th><th>relative</th><th>limit</th><th class=\"l\">state</th></tr>\n",
              f);
        for (int pass = 0; pass < 2; pass++)
            for (int c = 0; c < RR_TRAJ_NCH; c++) {
                const rr_traj_channel_diff *cd = &t->ch[c];
                if (cd->state == 0 || cd->over != (pass == 0))
                    continue;
                fprintf(f, "<tr%s><td class=\"l\">%s (%s)</td><td>",
                        cd->over ? " class=\"bad\"" : "", rr_channel_name(c), rr_channel_unit(c));
                num(f, "%.4g", cd->max_abs);
                fputs("</td><td>", f);
                num(f, "%.4g", cd->t_max);
                fputs("</td><td>", f);
                num(f, "%.4g", cd->peak_b);
                fputs("</td><td>", f);
                num(f, "%.3g", cd->max_rel);
                fputs("</td><td>", f);
                num(f, "%.3g", cd->limit);
                fprintf(f, "</td><td class=\"l\">%s%s</td></tr>\n",
                        cd->state == 1   ? (cd->over ? "over" : "ok")
                        : cd->state == 2 ? "only in A"
                                         : "only in B",
                        cd->n_nan ? ", NaN mismatch" : "");
            }
        fputs("</table>\n", f);
    }
    if (r->frames) {
        const rr_frameset_diff *fs = r->frames;
        fprintf(f,
                "<h2>Frames</h2>\n<p>%d frames: %d within tolerance, %d different, %d only in "
                "A, %d only in B, %d errors; %lld differing pixels in all.</p>\n",
                fs->n, fs->n_same, fs->n_different, fs->n_only_a, fs->n_only_b, fs->n_error,
                fs->total_diff_pixels);
        fputs("<table><tr><th class=\"l\">frame</th><th class=\"l\">status</th><th>diff px</th>"
              "<th>ratio</th><th>AA px</th><th>max &Delta;</th><th>PSNR dB</th><th>SSIM</th>"
              "<th>A</th><th>B</th><th>diff</th></tr>\n",
              f);
        for (int k = 0; k < fs->n; k++) {
            const rr_frame_result *fr = &fs->frames[h->order[k]];
            int ok = fr->status == RR_FRAME_SAME;
            fprintf(f, "<tr%s><td class=\"l\">", ok ? "" : " class=\"bad\"");
            esc(f, fr->name);
            fprintf(f, "</td><td class=\"l\">%s", frame_status_name(fr->status));
            if (fr->status == RR_FRAME_ERROR) {
                fputs(": ", f);
                esc(f, fr->error_msg);
            }
            fputs("</td>", f);
            if (fr->status == RR_FRAME_SAME || fr->status == RR_FRAME_DIFFERENT) {
                fprintf(f, "<td>%lld</td><td>%.3g</td><td>%lld</td><td>%.3f</td><td>",
                        fr->st.n_diff, fr->st.diff_ratio, fr->st.n_aa, fr->st.max_delta);
                num(f, "%.2f", fr->st.psnr);
                fprintf(f, "</td><td>%.5f</td>", fr->st.ssim);
            } else {
                fputs("<td></td><td></td><td></td><td></td><td></td><td></td>", f);
            }
            if (fr->has_images) {
                char stem[256];
                stem_of(fr->name, stem, sizeof stem);
                static const char *const sfx[] = {"a", "b", "diff"};
                for (int s = 0; s < 3; s++) {
                    fputs("<td><a href=\"img/", f);
                    esc_url(f, stem);
                    fprintf(f, ".%s.png\"><img loading=\"lazy\" alt=\"%s\" src=\"img/", sfx[s],
                            sfx[s]);
                    esc_url(f, stem);
                    fprintf(f, ".%s.png\"></a></td>", sfx[s]);
                }
            } else {
                fputs("<td></td><td></td><td></td>", f);
            }
            fputs("</tr>\n", f);
        }
        fputs("</table>\n<p>Diff images: red = counted difference, yellow = anti-aliasing (not "
              "counted), blue tint = masked, grey = faded copy of A.</p>\n",
              f);
    }
    fputs("</body></html>\n", f);
    return ferror(f) ? RR_EIO : RR_OK;
}

int rr_compare_report_write(const char *diffdir, const rr_compare_report *r, rr_diag *d) {
    int rc = rr_mkdirs(diffdir, d);
    if (rc != RR_OK)
        return rc;
    int n = r->frames ? r->frames->n : 0;
    int *order = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    if (!order)
        return RR_ENOMEM;
    if (r->frames)
        rr_frameset_order_worst_first(r->frames, order);
    char path[4200];
    json_object *j = json_report(r, order);
    snprintf(path, sizeof path, "%s/report.json", diffdir);
    rc = j ? rr_write_atomic(path, write_json_cb, j, d) : RR_ENOMEM;
    json_object_put(j);
    if (rc == RR_OK) {
        html_ctx h = {r, order};
        snprintf(path, sizeof path, "%s/index.html", diffdir);
        rc = rr_write_atomic(path, write_html_cb, &h, d);
    }
    free(order);
    return rc;
}
