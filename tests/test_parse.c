/* test_parse.c - the input hygiene helpers (rr_parse.h): UTF-8 validation with line and column,
 * full-string number parsing with overflow and range checks, WxH sizes. */
#include <float.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_parse.h"
#include "rr_test.h"

static void test_utf8(void) {
    int line = 0, col = 0;
    const char *why = NULL;
    RR_CHECK(rr_utf8_check("a: 1\nb: 2\n", 10, NULL, NULL, NULL) == RR_OK);
    /* multi-byte characters, a BOM, tabs and CRLF are text */
    const char ok[] = "\xEF\xBB\xBFname: \xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x97\r\n\tx\n";
    RR_CHECK(rr_utf8_check(ok, sizeof ok - 1, NULL, NULL, NULL) == RR_OK);
    /* the two-byte scene that hung libfyaml (issue 14) */
    RR_CHECK(rr_utf8_check("%\xff", 2, &line, &col, &why) == RR_EPARSE);
    RR_CHECK(line == 1 && col == 2 && strstr(why, "UTF-8"));
    /* line and column (in characters) of the first bad byte */
    const char bad[] = "a: 1\nb: \xC3\xA9\xC3\n";
    RR_CHECK(rr_utf8_check(bad, sizeof bad - 1, &line, &col, &why) == RR_EPARSE);
    RR_CHECK_MSG(line == 2 && col == 5, "line %d col %d", line, col);
    /* overlong, surrogate, beyond U+10FFFF, truncated, lone continuation */
    const char *ill[] = {"\xC0\xAF",     "\xE0\x80\xAF", "\xED\xA0\x80",        "\xF4\x90\x80\x80",
                         "\xF0\x9F\x9A", "\x80",         "\xF8\x88\x80\x80\x80"};
    for (size_t i = 0; i < sizeof ill / sizeof ill[0]; i++)
        RR_CHECK_MSG(rr_utf8_check(ill[i], strlen(ill[i]), NULL, NULL, NULL) == RR_EPARSE,
                     "case %zu", i);
    /* NUL and control characters */
    RR_CHECK(rr_utf8_check("a\0b", 3, &line, &col, &why) == RR_EPARSE && col == 2 &&
             strstr(why, "NUL"));
    RR_CHECK(rr_utf8_check("a\x1b[31m", 6, NULL, NULL, &why) == RR_EPARSE &&
             strstr(why, "control"));
    /* the diagnostic names file, line, column and the byte, not the text around it */
    rr_diag d;
    rr_diag_clear(&d);
    const char secret[] = "password: hunter2\xff";
    RR_CHECK(rr_text_check("s.yaml", secret, sizeof secret - 1, &d) == RR_EPARSE);
    char msg[1024];
    rr_diag_format(&d, msg, sizeof msg);
    RR_CHECK_MSG(strstr(msg, "s.yaml:1") && strstr(msg, "0xFF") && strstr(msg, "column 18") &&
                     !strstr(msg, "hunter2"),
                 "%s", msg);
}

static void test_double(void) {
    double x = 0;
    RR_CHECK(rr_parse_double("1.5", 0, 2, &x) == RR_OK && x == 1.5);
    RR_CHECK(rr_parse_double("-2e-3", -1, 1, &x) == RR_OK && x == -2e-3);
    RR_CHECK(rr_parse_double("+7.", -10, 10, &x) == RR_OK && x == 7);
    RR_CHECK(rr_parse_double(".25", 0, 1, &x) == RR_OK && x == 0.25);
    /* the whole string: junk, spaces, empty, hex */
    x = 42;
    RR_CHECK(rr_parse_double("90abc", -1e9, 1e9, &x) == RR_EPARSE && x == 42);
    RR_CHECK(rr_parse_double(" 1", -1e9, 1e9, &x) == RR_EPARSE);
    RR_CHECK(rr_parse_double("1 ", -1e9, 1e9, &x) == RR_EPARSE);
    RR_CHECK(rr_parse_double("", -1e9, 1e9, &x) == RR_EPARSE);
    RR_CHECK(rr_parse_double("0x10", -1e9, 1e9, &x) == RR_EPARSE);
    RR_CHECK(rr_parse_double("1e", -1e9, 1e9, &x) == RR_EPARSE);
    RR_CHECK(rr_parse_double(".", -1e9, 1e9, &x) == RR_EPARSE);
    /* non-finite words and overflow */
    RR_CHECK(rr_parse_double("nan", -DBL_MAX, DBL_MAX, &x) == RR_ENONFINITE);
    RR_CHECK(rr_parse_double("-inf", -DBL_MAX, DBL_MAX, &x) == RR_ENONFINITE);
    RR_CHECK(rr_parse_double(".NaN", -DBL_MAX, DBL_MAX, &x) == RR_ENONFINITE);
    RR_CHECK(rr_parse_double("Infinity", -DBL_MAX, DBL_MAX, &x) == RR_ENONFINITE);
    RR_CHECK(rr_parse_double("1e999", -DBL_MAX, DBL_MAX, &x) == RR_ERANGE);
    RR_CHECK(rr_parse_double("-1e400", -DBL_MAX, DBL_MAX, &x) == RR_ERANGE);
    /* underflow is a (tiny) value */
    RR_CHECK(rr_parse_double("1e-400", -1, 1, &x) == RR_OK && x == 0);
    /* range */
    RR_CHECK(rr_parse_double("1e308", 0, 1e6, &x) == RR_ERANGE);
    RR_CHECK(rr_parse_double("-0.5", 0, 1, &x) == RR_ERANGE);
}

static void test_long(void) {
    long v = 0;
    int i = 0;
    RR_CHECK(rr_parse_long("123", 0, 1000, &v) == RR_OK && v == 123);
    RR_CHECK(rr_parse_long("-7", -10, 10, &v) == RR_OK && v == -7);
    RR_CHECK(rr_parse_long("12a", 0, 1000, &v) == RR_EPARSE);
    RR_CHECK(rr_parse_long(" 12", 0, 1000, &v) == RR_EPARSE);
    RR_CHECK(rr_parse_long("1.0", 0, 1000, &v) == RR_EPARSE);
    RR_CHECK(rr_parse_long("", 0, 1000, &v) == RR_EPARSE);
    RR_CHECK(rr_parse_long("99999999999999999999999", LONG_MIN, LONG_MAX, &v) == RR_ERANGE);
    /* 2^32 + 16 wrapped to 16 under sscanf %d (issue 14) */
    RR_CHECK(rr_parse_int("4294967312", 0, INT_MAX, &i) == RR_ERANGE);
    RR_CHECK(rr_parse_int("2147483648", 0, INT_MAX, &i) == RR_ERANGE);
    RR_CHECK(rr_parse_int("2147483647", 0, INT_MAX, &i) == RR_OK && i == INT_MAX);
}

static void test_size(void) {
    int w = 0, h = 0;
    RR_CHECK(rr_parse_size("160x90", 16, 8192, &w, &h) == RR_OK && w == 160 && h == 90);
    RR_CHECK(rr_parse_size("160x90abc", 16, 8192, &w, &h) == RR_EPARSE);
    RR_CHECK(rr_parse_size("4294967312x16", 16, 8192, &w, &h) == RR_ERANGE);
    RR_CHECK(rr_parse_size("160x", 16, 8192, &w, &h) == RR_EPARSE);
    RR_CHECK(rr_parse_size("x90", 16, 8192, &w, &h) == RR_EPARSE);
    RR_CHECK(rr_parse_size("160x90x2", 16, 8192, &w, &h) == RR_EPARSE);
    RR_CHECK(rr_parse_size("8x8", 16, 8192, &w, &h) == RR_ERANGE);
    RR_CHECK(rr_parse_size("160 x 90", 16, 8192, &w, &h) == RR_EPARSE);
}

/* the budgets (rr_budget.h): sizes with suffixes, and each check's bound and option named */
static void test_budget(void) {
    double b = 0;
    RR_CHECK(rr_budget_parse_bytes("4G", &b) == RR_OK && b == 4.0 * 1073741824.0);
    RR_CHECK(rr_budget_parse_bytes("512M", &b) == RR_OK && b == 512.0 * 1048576.0);
    RR_CHECK(rr_budget_parse_bytes("1.5GiB", &b) == RR_OK && b == 1.5 * 1073741824.0);
    RR_CHECK(rr_budget_parse_bytes("3000", &b) == RR_OK && b == 3000.0);
    RR_CHECK(rr_budget_parse_bytes("4Gx", &b) == RR_EPARSE);
    RR_CHECK(rr_budget_parse_bytes("0", &b) == RR_ERANGE);
    RR_CHECK(rr_budget_parse_bytes("inf", &b) != RR_OK);
    RR_CHECK(rr_budget_parse_bytes("", &b) == RR_EPARSE);
    char t[32];
    rr_budget_bytes_text(3.5 * 1073741824.0, t, sizeof t);
    RR_CHECK_MSG(!strcmp(t, "3.50 GiB"), "%s", t);
    rr_budget bu;
    rr_budget_default(&bu);
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_budget_check_frames(&bu, RR_BUDGET_FRAMES, NULL, &d) == RR_OK);
    RR_CHECK(rr_budget_check_frames(&bu, 30000000000001LL, NULL, &d) == RR_ERANGE);
    RR_CHECK_MSG(strstr(d.msg, "30000000000001 frames") && strstr(d.msg, "--max-frames"), "%s",
                 d.msg);
    RR_CHECK(rr_budget_check_pixels(&bu, 4096, 4096, &d) == RR_OK);
    RR_CHECK(rr_budget_check_pixels(&bu, 8192, 8192, &d) == RR_ERANGE);
    RR_CHECK(strstr(d.msg, "67108864 pixels") && strstr(d.msg, "--max-pixels"));
    RR_CHECK(rr_budget_check_rows(&bu, RR_BUDGET_ROWS + 1, "t.csv", 9, &d) == RR_ERANGE);
    RR_CHECK(!strcmp(d.file, "t.csv") && d.line == 9 && strstr(d.msg, "--max-rows"));
    RR_CHECK(rr_budget_check_samples(&bu, 360000001LL, "s.yaml", &d) == RR_ERANGE);
    RR_CHECK(strstr(d.msg, "360000001 output samples") && strstr(d.msg, "--max-samples"));
    RR_CHECK(rr_budget_check_memory(&bu, 160e9, "s.yaml", "x", &d) == RR_ERANGE);
    RR_CHECK_MSG(strstr(d.msg, "149 GiB") && strstr(d.msg, "4.00 GiB") &&
                     strstr(d.msg, "--max-memory"),
                 "%s", d.msg);
    bu.max_memory = 200e9;
    RR_CHECK(rr_budget_check_memory(&bu, 160e9, "s.yaml", "x", &d) == RR_OK);
}

/* the one limits table: each default, written as an option value, parses to rr_budget_default's
 * value; junk, overflow and out-of-range values are refused; docs/budgets.md is the table's */
static void test_limits(void) {
    rr_budget def, b;
    rr_budget_default(&def);
    RR_CHECK(def.mesh_mib == 2048 && def.mesh_cpu_s == 60);
    for (int k = 0; k < RR_LIMIT_COUNT; k++) {
        const rr_limit *l = rr_limit_get((rr_limit_id)k);
        RR_CHECK(l && rr_limit_find(l->option) == l);
        memset(&b, 0, sizeof b);
        RR_CHECK_MSG(rr_budget_set(&b, (rr_limit_id)k, l->def_arg) == RR_OK, "%s %s", l->option,
                     l->def_arg);
        RR_CHECK_MSG(b.max_frames == (k == RR_LIMIT_FRAMES ? def.max_frames : 0) &&
                         b.max_pixels == (k == RR_LIMIT_PIXELS ? def.max_pixels : 0) &&
                         b.max_rows == (k == RR_LIMIT_ROWS ? def.max_rows : 0) &&
                         b.max_samples == (k == RR_LIMIT_SAMPLES ? def.max_samples : 0) &&
                         b.max_memory == (k == RR_LIMIT_MEMORY ? def.max_memory : 0) &&
                         b.mesh_mib == (k == RR_LIMIT_MESH_MEMORY ? def.mesh_mib : 0) &&
                         b.mesh_cpu_s == (k == RR_LIMIT_MESH_CPU ? def.mesh_cpu_s : 0),
                     "%s: the table's default %s is not rr_budget_default's", l->option,
                     l->def_arg);
        /* a default in the docs column starts with the option's default */
        RR_CHECK_MSG(k == RR_LIMIT_MEMORY || !strncmp(l->def, l->def_arg, strlen(l->def_arg)),
                     "%s: docs say %s, default %s", l->option, l->def, l->def_arg);
        static const char *const junk[] = {"",   "1e999", "12abc", "99999999999999999999",
                                           "-5", " 7",    "0x10",  "nan"};
        for (size_t j = 0; j < sizeof junk / sizeof junk[0]; j++) {
            if (k == RR_LIMIT_MEMORY && j == 3)
                continue; /* 1e20 bytes is a size (refused only above 1e30) */
            rr_budget_default(&b);
            RR_CHECK_MSG(rr_budget_set(&b, (rr_limit_id)k, junk[j]) != RR_OK, "%s '%s' accepted",
                         l->option, junk[j]);
            RR_CHECK(!memcmp(&b, &def, sizeof b));
        }
    }
    RR_CHECK(rr_budget_set(&b, RR_LIMIT_MESH_MEMORY, "15") == RR_ERANGE);
    RR_CHECK(rr_budget_set(&b, RR_LIMIT_MESH_MEMORY, "256") == RR_OK && b.mesh_mib == 256);
    RR_CHECK(rr_budget_set(&b, RR_LIMIT_MESH_CPU, "86401") == RR_ERANGE);
    RR_CHECK(rr_budget_set(&b, RR_LIMIT_MEMORY, "8G") == RR_OK && b.max_memory == 8589934592.0);
    RR_CHECK(rr_limit_find("--max-nothing") == NULL);
    free(rr_test_generated_doc("docs/budgets.md", rr_budget_doc_write, "test_parse"));
}

/* n numbers joined by a separator, each the whole of its piece */
static void test_lists(void) {
    long l[4];
    double x[2];
    RR_CHECK(rr_parse_longs("0:120", ':', 2, 0, LONG_MAX, l) == RR_OK && l[0] == 0 && l[1] == 120);
    RR_CHECK(rr_parse_longs("10,-20,64,48", ',', 4, -100, 100, l) == RR_OK && l[1] == -20 &&
             l[3] == 48);
    RR_CHECK(rr_parse_longs("0:99999999999999999999", ':', 2, 0, LONG_MAX, l) == RR_ERANGE);
    RR_CHECK(rr_parse_longs("4294967297/2", '/', 2, 0, 10000, l) == RR_ERANGE);
    RR_CHECK(rr_parse_longs("1/2/3", '/', 2, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs("1/", '/', 2, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs("/1", '/', 2, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs("1", '/', 2, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs(" 1/2", '/', 2, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs("1,2,3", ',', 4, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_longs(NULL, ',', 1, 0, 10, l) == RR_EPARSE);
    RR_CHECK(rr_parse_doubles("6.4x4", 'x', 2, 1, 40, x) == RR_OK && x[0] == 6.4 && x[1] == 4);
    RR_CHECK(rr_parse_doubles("0x10x4", 'x', 2, 1, 40, x) == RR_EPARSE);
    RR_CHECK(rr_parse_doubles("1e999x4", 'x', 2, 1, 40, x) == RR_ERANGE);
    RR_CHECK(rr_parse_doubles("nanx4", 'x', 2, 1, 40, x) == RR_ENONFINITE);
    RR_CHECK(rr_parse_doubles("6.4x4abc", 'x', 2, 1, 40, x) == RR_EPARSE);
}

int main(void) {
    RR_RUN(test_lists);
    RR_RUN(test_limits);
    RR_RUN(test_budget);
    RR_RUN(test_utf8);
    RR_RUN(test_double);
    RR_RUN(test_long);
    RR_RUN(test_size);
    return RR_TEST_RESULT();
}
