/* test_tir.c - the .tir reader: the four shipped files, edge cases of the format, and every file
 * in tests/data/bad/tir/ failing with the right status, line and key. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_scene.h"
#include "rr_test.h"

static double get(const rr_tyre_params *p, const char *key) {
    double v = -12345.0;
    RR_CHECK_MSG(rr_tyre_param_get(p, key, &v) == RR_OK, "param %s", key);
    return v;
}

static int is_zeroed(const rr_tyre_params *p) {
    static const rr_tyre_params zero;
    return memcmp(p, &zero, sizeof zero) == 0;
}

static void test_shipped_files(void) {
    rr_tyre_params p;
    rr_diag d;
    char msg[1024];

    /* PacejkaBook_Defaults: MF 6.1, symmetric round numbers */
    int st = rr_tir_load(rr_test_src("tests/data/tyres/PacejkaBook_Defaults.tir"), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 61 && p.mf_version == 61 && p.side == +1);
    RR_CHECK_NEAR(p.FNOMIN, 4000.0, 0, 0);
    RR_CHECK_NEAR(p.UNLOADED_RADIUS, 0.3135, 0, 0);
    RR_CHECK_NEAR(p.PKY1, -15.0, 0, 0);
    RR_CHECK_NEAR(p.PKY4, 2.0, 0, 0);
    RR_CHECK_NEAR(p.PKY6, -1.0, 0, 0);
    RR_CHECK_NEAR(p.PDY2, -0.05, 0, 0);
    RR_CHECK_NEAR(p.QDZ8, -0.05, 0, 0);
    RR_CHECK_NEAR(p.NOMPRES, 220000.0, 0, 0);
    RR_CHECK_NEAR(p.INFLPRES, 220000.0, 0, 0);
    RR_CHECK_NEAR(p.LONGVL, 16.7, 0, 0);
    RR_CHECK(p.present[RR_TP_PKY7] && p.present[RR_TP_LKZC]);
    RR_CHECK(!p.present[RR_TP_LGAY] && p.LGAY == 1.0); /* MF 5.2 factor, absent: 1 */
    RR_CHECK(!p.present[RR_TP_LMUV] && p.LMUV == 0.0);
    RR_CHECK(strstr(p.source, "PacejkaBook_Defaults.tir") != NULL);

    /* ExternData sample: MF 6.1 with pressure terms, 'Left' */
    st = rr_tir_load(rr_test_src("tests/data/tyres/ExternData_sample_MF61_205_60R15.tir"), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 61 && p.mf_version == 61 && p.side == +1);
    RR_CHECK_NEAR(p.PPY1, -0.6255, 0, 0);
    RR_CHECK_NEAR(p.PKY7, -0.23303, 0, 0);
    RR_CHECK_NEAR(p.NOMPRES, 200000.0, 0, 0);
    RR_CHECK_NEAR(p.QBZ9, 34.5, 0, 0);

    /* mf_185_80R14: PAC2002 without FITTYP, 'LEFT', 1.75e+005, a {table} after [SHAPE] */
    st = rr_tir_load(rr_test_src("tests/data/tyres/mf_185_80R14.tir"), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 6 && p.mf_version == 52 && p.side == +1);
    RR_CHECK_NEAR(p.VERTICAL_STIFFNESS, 175000.0, 0, 0);
    RR_CHECK_NEAR(p.FNOMIN, 3800.0, 0, 0);
    RR_CHECK_NEAR(p.PEY3, 41.465, 0, 0);
    RR_CHECK_NEAR(p.PEY4, 665.25, 0, 0);
    RR_CHECK_NEAR(p.PVY4, -0.033117, 0, 0);
    RR_CHECK_NEAR(p.QDZ6, -0.0073867, 0, 0);
    RR_CHECK(!p.present[RR_TP_PKY4] && p.PKY4 == 0.0); /* MF 5.2: not needed */
    RR_CHECK(!p.present[RR_TP_LKYC] && p.LKYC == 1.0);
    RR_CHECK(!p.present[RR_TP_NOMPRES] && p.NOMPRES == 0.0 && p.INFLPRES == 0.0);

    /* Sedan: CRLF, no [MDI_HEADER], PAC2002, LFZO 0.81 */
    st = rr_tir_load(rr_test_src("tests/data/tyres/Sedan_Pac02Tire.tir"), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 6 && p.mf_version == 52 && p.side == +1);
    RR_CHECK_NEAR(p.LFZO, 0.81, 0, 0);
    RR_CHECK_NEAR(p.FNOMIN, 4850.0, 0, 0);
    RR_CHECK_NEAR(p.VERTICAL_STIFFNESS, 280835.2941, 0, 0);
    RR_CHECK_NEAR(p.PEY4, -760.14, 0, 0);
    RR_CHECK_NEAR(get(&p, "QHZ4"), 0.059083, 0, 0);
    RR_CHECK(!p.present[RR_TP_QBZ10] && p.QBZ10 == 0.0); /* absent here: standard zero */
    RR_CHECK(!p.present[RR_TP_PPY1]);
}

/* Writes text to a file in the build tree and returns its path. */
static const char *write_tmp(const char *name, const char *text) {
    static char path[1024];
    const char *dir = getenv("RR_BUILD_DIR");
    snprintf(path, sizeof path, "%s/%s", dir ? dir : ".", name);
    FILE *f = fopen(path, "wb");
    RR_CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

static void test_format_edges(void) {
    /* lower-case keys, tabs, bare string values, '!' and '$' comments, a table block containing
     * '=' signs, mixed LF / CRLF, FITTYP 62, TYRESIDE right, unknown keys with strings */
    const char *text = "\xEF\xBB\xBF[MDI_HEADER]\r\n"
                       "FILE_TYPE = 'tir'\r\n"
                       "! a bang comment\n"
                       "\t[model]   $ lower-case section\n"
                       "fittyp\t=\t62   $ MF 6.2 -> 6.1 equations\n"
                       "TyreSide = RIGHT\n"
                       "USE_MODE = 14\n"
                       "COMMENT_KEY = some_bare_word\n"
                       "[SHAPE]\n"
                       "{radial width = table header}\n"
                       " 1.0    0.0\n"
                       " 0.9    1.0 = not a key\n"
                       "[DIMENSION]\n"
                       "  unloaded_radius = 3.1e-1\n"
                       "[VERTICAL]\n"
                       "FNOMIN = +4.0E3\r\n"
                       "[OPERATING_CONDITIONS]\n"
                       "NOMPRES = 2e5\n"
                       "[UNITS]\n"
                       "MASS = 'kg'\n"
                       "[INERTIA]\n"
                       "MASS = 9.3\n"
                       "[LATERAL_COEFFICIENTS]\n"
                       "PCY1 = 1.3\nPDY1 = 1\nPEY1 = -0.0\nPKY1 = -15\nPKY2 = 2\nPKY4 = 2\n"
                       "[ALIGNING_COEFFICIENTS]\n"
                       "QBZ1 = 10\nQCZ1 = 1.1\nQDZ1 = .12";
    rr_tyre_params p;
    rr_diag d;
    char msg[1024];
    int st = rr_tir_load(write_tmp("test_tir_edges.tir", text), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 62 && p.mf_version == 61 && p.side == -1);
    RR_CHECK_NEAR(p.UNLOADED_RADIUS, 0.31, 0, 0);
    RR_CHECK_NEAR(p.FNOMIN, 4000.0, 0, 0);
    RR_CHECK_NEAR(p.QDZ1, 0.12, 0, 0);
    RR_CHECK_NEAR(p.INFLPRES, 200000.0, 0, 0); /* absent: = NOMPRES */
    RR_CHECK(!p.present[RR_TP_INFLPRES] && p.present[RR_TP_NOMPRES]);

    /* TYRESIDE absent -> left; FITTYP 21 -> MF 5.2 (PKY4 not needed) */
    const char *text2 = "FITTYP = 21\nUNLOADED_RADIUS = 0.3\nFNOMIN = 3000\nPCY1 = 1.3\n"
                        "PDY1 = 1\nPEY1 = 0\nPKY1 = -15\nPKY2 = 2\nQBZ1 = 10\nQCZ1 = 1.1\n"
                        "QDZ1 = 0.1\n";
    st = rr_tir_load(write_tmp("test_tir_mf52.tir", text2), &p, &d);
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(st == RR_OK, "%s", msg);
    RR_CHECK(p.fittyp == 21 && p.mf_version == 52 && p.side == +1);
}

typedef struct bad_case {
    const char *file;
    int status;
    int line;
    const char *key;
} bad_case;

static void test_bad_files(void) {
    static const bad_case cases[] = {
        {"missing_pcy1.tir", RR_EPARSE, 0, "PCY1"},
        {"missing_pky4_mf61.tir", RR_EPARSE, 0, "PKY4"},
        {"missing_fnomin.tir", RR_EPARSE, 0, "FNOMIN"},
        {"bad_number.tir", RR_EPARSE, 11, "PDY1"},
        {"bad_number_suffix.tir", RR_EPARSE, 14, "PKY2"},
        {"nan_value.tir", RR_EPARSE, 13, "PKY1"},
        {"inf_value.tir", RR_EPARSE, 17, "QBZ1"},
        {"overflow_value.tir", RR_EPARSE, 19, "QDZ1"},
        {"no_equals.tir", RR_EPARSE, 12, ""},
        {"missing_value.tir", RR_EPARSE, 12, "PEY1"},
        {"duplicate_key.tir", RR_EPARSE, 12, "PDY1"},
        {"duplicate_across_sections.tir", RR_EPARSE, 22, "PCY1"},
        {"unknown_fittyp.tir", RR_EPARSE, 3, "FITTYP"},
        {"fittyp_not_integer.tir", RR_EPARSE, 3, "FITTYP"},
        {"no_fittyp.tir", RR_EPARSE, 0, "FITTYP"},
        {"bad_tyreside.tir", RR_EPARSE, 4, "TYRESIDE"},
        {"unterminated_string.tir", RR_EPARSE, 4, "TYRESIDE"},
        {"unterminated_section.tir", RR_EPARSE, 7, ""},
        {"bad_key.tir", RR_EPARSE, 12, ""},
        {"fnomin_zero.tir", RR_ERANGE, 8, "FNOMIN"},
        {"lfzo_negative.tir", RR_ERANGE, 22, "LFZO"},
        {"unknown_key_bad_number.tir", RR_EPARSE, 8, "VERTICAL_DAMPING"},
        {"empty.tir", RR_EPARSE, 0, ""},
        {"comments_only.tir", RR_EPARSE, 0, ""},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const bad_case *c = &cases[i];
        char rel[256], msg[1024];
        snprintf(rel, sizeof rel, "tests/data/bad/tir/%s", c->file);
        rr_tyre_params p;
        memset(&p, 0xAB, sizeof p);
        rr_diag d;
        int st = rr_tir_load(rr_test_src(rel), &p, &d);
        rr_diag_format(&d, msg, sizeof msg);
        fprintf(stderr, "  %-32s -> %s\n", c->file, msg);
        RR_CHECK_MSG(st == c->status, "%s: status %d (%s), expected %d", c->file, st,
                     rr_strerror(st), c->status);
        RR_CHECK_MSG(d.line == c->line, "%s: line %d, expected %d", c->file, d.line, c->line);
        RR_CHECK_MSG(strcmp(d.key, c->key) == 0, "%s: key '%s', expected '%s'", c->file, d.key,
                     c->key);
        RR_CHECK_MSG(strstr(d.file, c->file) != NULL, "%s: diag file '%s'", c->file, d.file);
        RR_CHECK_MSG(d.msg[0] != '\0' && (d.expected[0] != '\0'), "%s: no explanation", c->file);
        RR_CHECK_MSG(is_zeroed(&p), "%s: params not zeroed on failure", c->file);
    }
}

static void test_io_errors(void) {
    rr_tyre_params p;
    rr_diag d;
    memset(&p, 0xAB, sizeof p);
    int st = rr_tir_load(rr_test_src("tests/data/bad/tir"), &p, &d); /* a directory */
    RR_CHECK(st == RR_EIO);
    RR_CHECK(strcmp(d.found, "a directory") == 0);
    RR_CHECK(is_zeroed(&p));
    memset(&p, 0xAB, sizeof p);
    st = rr_tir_load(rr_test_src("tests/data/bad/tir/no_such_file.tir"), &p, &d);
    RR_CHECK(st == RR_EIO);
    RR_CHECK(strstr(d.file, "no_such_file.tir") != NULL);
    RR_CHECK(is_zeroed(&p));
    /* a NULL diag is allowed */
    st = rr_tir_load(rr_test_src("tests/data/bad/tir/nan_value.tir"), &p, NULL);
    RR_CHECK(st == RR_EPARSE && is_zeroed(&p));
}

int main(void) {
    RR_RUN(test_shipped_files);
    RR_RUN(test_format_edges);
    RR_RUN(test_bad_files);
    RR_RUN(test_io_errors);
    return RR_TEST_RESULT();
}
