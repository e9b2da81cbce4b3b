/* rr_parse.h - input hygiene at the edges: UTF-8 text validation and full-string number parsing.
 *
 * One home for both rules (issue 14): every text input (scene and vehicle YAML, --set values,
 * .tir files, trajectory and table CSV) is checked with rr_text_check before any parser sees it,
 * and every number read from a file or an option goes through rr_parse_double / rr_parse_long,
 * which take the whole string (no trailing junk), refuse overflow and check a range.
 *
 * Accepted text: well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF),
 * no NUL and no C0 control characters other than TAB, LF and CR, and no DEL. A UTF-8 byte order
 * mark at the very start is accepted.
 */
#ifndef RR_PARSE_H
#define RR_PARSE_H

#include <stddef.h>
#include <stdio.h>

#include "rr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Checks n bytes of text. Returns RR_OK, or RR_EPARSE with the 1-based line and column (in
 * characters) of the first offending byte in *line / *col and a short reason ("not UTF-8",
 * "a NUL byte", "a control character") in *why. Nullable: line, col, why. */
int rr_utf8_check(const char *buf, size_t n, int *line, int *col, const char **why);

/* rr_utf8_check filling d: "file:line: expected UTF-8 text, got <why> (byte 0xNN) at column C".
 * Never copies the text itself into d (only the offending byte's value). Nullable: d. */
int rr_text_check(const char *file, const char *buf, size_t n, rr_diag *d);

/* Reads a whole regular file (at most max_bytes) into a NUL-terminated heap buffer and checks it
 * with rr_text_check. Returns RR_OK (caller frees *out), RR_ENOTFOUND / RR_EIO with the errno text
 * in d, RR_ERANGE for a file over max_bytes, RR_EPARSE for bad text. On failure *out is NULL. */
int rr_text_load(const char *path, size_t max_bytes, char **out, size_t *len, rr_diag *d);

/* Opens path for reading when it is a regular file: the open itself does not wait (O_NONBLOCK,
 * so a FIFO without a writer or a device never blocks: the read of a FIFO named like an input
 * hung compare, render and figures for ever), then fstat must say a regular file, then reads
 * block again. Returns the stream ("rb"; the caller fcloses it), or NULL with *status set to
 * RR_ENOTFOUND / RR_EIO and d naming the file and, for anything but a regular file, what it is
 * ("expected a regular file, got a FIFO"). Nullable: status, d. */
FILE *rr_fopen_regular(const char *path, int *status, rr_diag *d);

/* Largest text input accepted by rr_text_load callers (scenes, .tir, tables): 64 MiB. */
#define RR_TEXT_MAX_BYTES ((size_t)64 << 20)

/* Parses the whole of s as a finite decimal number (strtod syntax without hex floats, infinity
 * or nan; no leading or trailing space) and checks lo <= x <= hi.
 * Returns RR_OK, RR_EPARSE (empty, not a number or trailing characters), RR_ENONFINITE ("nan",
 * "inf"), RR_ERANGE (overflow, or outside [lo, hi]). *out is written only on RR_OK. */
int rr_parse_double(const char *s, double lo, double hi, double *out);

/* 1 when s is a whole decimal number: [+-] digits [. digits] [e [+-] digits] (or .digits), and
 * nothing else (no spaces, hex, inf, nan, 1_000, 1:20). The syntax rr_parse_double accepts, and
 * the one YAML reads as the same number in a plain scalar (the scene loader's --set fast path). */
int rr_parse_is_decimal(const char *s);

/* Parses the whole of s as a base-10 integer (optional sign, digits only) in [lo, hi].
 * Returns RR_OK, RR_EPARSE or RR_ERANGE (overflow or outside the range). *out only on RR_OK. */
int rr_parse_long(const char *s, long lo, long hi, long *out);

/* rr_parse_long for int results. */
int rr_parse_int(const char *s, int lo, int hi, int *out);

/* Parses "WxH" (two rr_parse_int integers joined by 'x'), each in [lo, hi].
 * Returns RR_OK, RR_EPARSE or RR_ERANGE; *w, *h only on RR_OK. */
int rr_parse_size(const char *s, int lo, int hi, int *w, int *h);

/* Parses exactly n numbers separated by sep ("0:120" with ':', "2/8" with '/', "10,20,64,48"
 * with ',', "6.4x4" with 'x'), each the whole of its piece by rr_parse_long / rr_parse_double in
 * [lo, hi]. Returns RR_OK, RR_EPARSE (another count, an empty piece, junk), RR_ENONFINITE (a
 * double piece "nan"/"inf") or RR_ERANGE; out[0..n-1] only on RR_OK. 1 <= n <= 8. */
int rr_parse_longs(const char *s, char sep, int n, long lo, long hi, long *out);
int rr_parse_doubles(const char *s, char sep, int n, double lo, double hi, double *out);

#ifdef __cplusplus
}
#endif
#endif
