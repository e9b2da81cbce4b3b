/* hud_fonts.c - fonts: families resolved by fontconfig to a file, rendered by cairo's FreeType
 * backend with fixed options (grey antialiasing, slight hinting, hinted metrics) so that the
 * output depends only on the font file, never on the user's fontconfig rendering settings. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include <cairo-ft.h>
#include <fontconfig/fontconfig.h>

#include "hud_internal.h"

static const struct {
    const char *family;
    int weight;
} FACES[HUD_FACE_COUNT] = {
    [HUD_FACE_SANS] = {"DejaVu Sans", FC_WEIGHT_REGULAR},
    [HUD_FACE_SANS_BOLD] = {"DejaVu Sans", FC_WEIGHT_BOLD},
    [HUD_FACE_MONO] = {"DejaVu Sans Mono", FC_WEIGHT_REGULAR},
    [HUD_FACE_MONO_BOLD] = {"DejaVu Sans Mono", FC_WEIGHT_BOLD},
};

/* resolves one face to its file; the face's pattern holds only file and index */
static int load_face(FcConfig *cfg, int k, const cairo_font_options_t *opts,
                     cairo_font_face_t **out, rr_diag *d) {
    int rc = RR_ENOTFOUND;
    FcPattern *want = NULL, *got = NULL, *file_only = NULL;
    FcChar8 *family = NULL, *file = NULL;
    int index = 0;
    FcResult res;
    char expected[128];

    *out = NULL;
    snprintf(expected, sizeof expected, "%s%s", FACES[k].family,
             FACES[k].weight == FC_WEIGHT_BOLD ? " Bold" : "");
    want = FcPatternCreate();
    if (!want)
        return RR_ENOMEM;
    FcPatternAddString(want, FC_FAMILY, (const FcChar8 *)FACES[k].family);
    FcPatternAddInteger(want, FC_WEIGHT, FACES[k].weight);
    FcPatternAddInteger(want, FC_SLANT, FC_SLANT_ROMAN);
    FcPatternAddInteger(want, FC_WIDTH, FC_WIDTH_NORMAL);
    FcConfigSubstitute(cfg, want, FcMatchPattern);
    FcDefaultSubstitute(want);
    got = FcFontMatch(cfg, want, &res);
    if (!got || res != FcResultMatch) {
        rr_diag_set(d, NULL, 0, "font", expected, "no match", "fontconfig found no font");
        goto done;
    }
    if (FcPatternGetString(got, FC_FAMILY, 0, &family) != FcResultMatch ||
        strcasecmp((const char *)family, FACES[k].family) != 0 ||
        FcPatternGetString(got, FC_FILE, 0, &file) != FcResultMatch) {
        rr_diag_set(d, NULL, 0, "font", expected, family ? (const char *)family : "",
                    "font family not installed (Debian package fonts-dejavu-core)");
        goto done;
    }
    FcPatternGetInteger(got, FC_INDEX, 0, &index);
    rc = RR_ENOMEM;
    file_only = FcPatternCreate();
    if (!file_only)
        goto done;
    FcPatternAddString(file_only, FC_FILE, file);
    FcPatternAddInteger(file_only, FC_INDEX, index);
    cairo_ft_font_options_substitute(opts, file_only);
    *out = cairo_ft_font_face_create_for_pattern(file_only);
    if (cairo_font_face_status(*out) != CAIRO_STATUS_SUCCESS) {
        cairo_font_face_destroy(*out);
        *out = NULL;
        goto done;
    }
    rc = RR_OK;
done:
    if (file_only)
        FcPatternDestroy(file_only);
    if (got)
        FcPatternDestroy(got);
    FcPatternDestroy(want);
    return rc;
}

int hud_fonts_create(rr_hud *hud, rr_diag *d) {
    cairo_matrix_t fm, ctm;
    hud->font_opts = cairo_font_options_create();
    if (cairo_font_options_status(hud->font_opts) != CAIRO_STATUS_SUCCESS)
        return RR_ENOMEM;
    cairo_font_options_set_antialias(hud->font_opts, CAIRO_ANTIALIAS_GRAY);
    cairo_font_options_set_subpixel_order(hud->font_opts, CAIRO_SUBPIXEL_ORDER_DEFAULT);
    cairo_font_options_set_hint_style(hud->font_opts, CAIRO_HINT_STYLE_SLIGHT);
    cairo_font_options_set_hint_metrics(hud->font_opts, CAIRO_HINT_METRICS_ON);
    {
        /* a private configuration, freed once the files are known: the process-wide default
         * one is never freed (and shows as a leak under LeakSanitizer) */
        FcConfig *cfg = FcInitLoadConfigAndFonts();
        int rc = RR_OK;
        if (!cfg) {
            rr_diag_set(d, NULL, 0, "font", "a fontconfig configuration", NULL,
                        "fontconfig failed to load its configuration");
            return RR_ENOTFOUND;
        }
        for (int k = 0; k < HUD_FACE_COUNT && rc == RR_OK; k++)
            rc = load_face(cfg, k, hud->font_opts, &hud->face[k], d);
        FcConfigDestroy(cfg);
        if (rc != RR_OK)
            return rc;
    }
    /* one scaled font per text style, sizes rounded to half pixels for crisp hinting */
    cairo_matrix_init_identity(&ctm);
    for (int t = 0; t < TXT_COUNT; t++) {
        const hud_text_style *ts = &hud->st->text_style[t];
        double px = floor(ts->size * hud->s * 2.0 + 0.5) / 2.0;
        if (px < 5.0)
            px = 5.0;
        cairo_matrix_init_scale(&fm, px, px);
        hud->font[t] = cairo_scaled_font_create(hud->face[ts->face], &fm, &ctm, hud->font_opts);
        if (cairo_scaled_font_status(hud->font[t]) != CAIRO_STATUS_SUCCESS)
            return RR_ENOMEM;
    }
    return RR_OK;
}

void hud_fonts_destroy(rr_hud *hud) {
    for (int t = 0; t < TXT_COUNT; t++) {
        if (hud->font[t])
            cairo_scaled_font_destroy(hud->font[t]);
        hud->font[t] = NULL;
    }
    for (int k = 0; k < HUD_FACE_COUNT; k++) {
        if (hud->face[k])
            cairo_font_face_destroy(hud->face[k]);
        hud->face[k] = NULL;
    }
    if (hud->font_opts)
        cairo_font_options_destroy(hud->font_opts);
    hud->font_opts = NULL;
}

double hud_text_width(cairo_t *cr, const rr_hud *hud, int ts, const char *str) {
    cairo_text_extents_t e;
    cairo_set_scaled_font(cr, hud->font[ts]);
    cairo_text_extents(cr, str, &e);
    return e.x_advance;
}

void hud_text(cairo_t *cr, const rr_hud *hud, int ts, double x, double y, int align, hud_rgba c,
              const char *str) {
    if (!str || !str[0])
        return;
    cairo_set_scaled_font(cr, hud->font[ts]);
    if (align != -1) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, str, &e);
        x -= align > 0 ? e.x_advance : 0.5 * e.x_advance;
    }
    /* whole-pixel origins keep hinted glyphs sharp */
    if (hud->rec) {
        hud_rec *r = hud->rec;
        if (r->n < r->max) {
            cairo_text_extents_t e;
            cairo_matrix_t fm;
            rr_hud_text *t = &r->out[r->n];
            cairo_text_extents(cr, str, &e);
            cairo_scaled_font_get_font_matrix(hud->font[ts], &fm);
            snprintf(t->str, sizeof t->str, "%s", str);
            t->size_px = fm.yy;
            t->x = floor(x + 0.5) + e.x_bearing;
            t->y = floor(y + 0.5) + e.y_bearing;
            t->w = e.width;
            t->h = e.height;
        }
        r->n++;
    }
    cairo_move_to(cr, floor(x + 0.5), floor(y + 0.5));
    hud_set_rgba(cr, c);
    cairo_show_text(cr, str);
}

void hud_text_fit(cairo_t *cr, const rr_hud *hud, int ts, const char *str, double max_w, char *buf,
                  size_t n) {
    static const char ELLIPSIS[] = "\xe2\x80\xa6";
    size_t len;
    if (n == 0)
        return;
    snprintf(buf, n, "%s", str ? str : "");
    if (hud_text_width(cr, hud, ts, buf) <= max_w)
        return;
    len = strlen(buf);
    while (len > 0) {
        /* drop one UTF-8 character, then try with the ellipsis */
        do {
            len--;
        } while (len > 0 && ((unsigned char)buf[len] & 0xC0) == 0x80);
        if (len + sizeof ELLIPSIS > n)
            continue;
        memcpy(buf + len, ELLIPSIS, sizeof ELLIPSIS);
        if (hud_text_width(cr, hud, ts, buf) <= max_w)
            return;
    }
    snprintf(buf, n, "%s", ELLIPSIS);
}
