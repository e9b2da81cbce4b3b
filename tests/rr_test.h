/* rr_test.h - a tiny test harness: RR_CHECK, RR_CHECK_NEAR (prints both values), RR_TEST_MAIN. */
#ifndef RR_TEST_H
#define RR_TEST_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int rr_test_failures = 0;
static int rr_test_checks = 0;

#define RR_CHECK(cond)                                                                             \
    do {                                                                                           \
        rr_test_checks++;                                                                          \
        if (!(cond)) {                                                                             \
            rr_test_failures++;                                                                    \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);               \
        }                                                                                          \
    } while (0)

#define RR_CHECK_MSG(cond, ...)                                                                    \
    do {                                                                                           \
        rr_test_checks++;                                                                          \
        if (!(cond)) {                                                                             \
            rr_test_failures++;                                                                    \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
        }                                                                                          \
    } while (0)

/* |a - b| <= abs_tol + rel_tol * |b| */
#define RR_CHECK_NEAR(a, b, abs_tol, rel_tol)                                                      \
    do {                                                                                           \
        double rr_a_ = (double)(a), rr_b_ = (double)(b);                                           \
        rr_test_checks++;                                                                          \
        if (!(fabs(rr_a_ - rr_b_) <= (abs_tol) + (rel_tol)*fabs(rr_b_))) {                         \
            rr_test_failures++;                                                                    \
            fprintf(stderr, "%s:%d: %s = %.12g, expected %s = %.12g (abs %g, rel %g)\n", __FILE__, \
                    __LINE__, #a, rr_a_, #b, rr_b_, (double)(abs_tol), (double)(rel_tol));         \
        }                                                                                          \
    } while (0)

#define RR_RUN(fn)                                                                                 \
    do {                                                                                           \
        int rr_before_ = rr_test_failures;                                                         \
        fn();                                                                                      \
        fprintf(stderr, "%s %s\n", rr_test_failures == rr_before_ ? "ok  " : "FAIL", #fn);         \
    } while (0)

#define RR_TEST_RESULT()                                                                           \
    (fprintf(stderr, "%d checks, %d failed\n", rr_test_checks, rr_test_failures),                  \
     rr_test_failures ? EXIT_FAILURE : EXIT_SUCCESS)

/* Path of a file under the source tree (tests run with the source root as working directory). */
static inline const char *rr_test_src(const char *rel) {
    static char buf[4][1024];
    static int k = 0;
    const char *root = getenv("RR_SOURCE_DIR");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", root ? root : ".", rel);
    return buf[k];
}

/* A document generated from a table (docs/scene-format.md, docs/trajectory-format.md, ...):
 * `write` produces it; the copy in the source tree must be byte-identical (RR_UPDATE_DOCS=1
 * rewrites it first). Returns the generated text for further checks (free it), or NULL. */
static inline char *rr_test_generated_doc(const char *rel, int (*write)(FILE *), const char *test) {
    char *gen = NULL;
    size_t glen = 0;
    FILE *m = open_memstream(&gen, &glen);
    RR_CHECK(m && write(m) == 0);
    if (m)
        fclose(m);
    if (!gen)
        return NULL;
    const char *path = rr_test_src(rel);
    if (getenv("RR_UPDATE_DOCS")) {
        FILE *f = fopen(path, "wb");
        RR_CHECK(f && fwrite(gen, 1, glen, f) == glen);
        if (f)
            fclose(f);
        fprintf(stderr, "rewrote %s\n", path);
    }
    FILE *f = fopen(path, "rb");
    RR_CHECK_MSG(f != NULL, "%s missing: run %s with RR_UPDATE_DOCS=1", path, test);
    if (f) {
        char *doc = calloc(1, glen + 2);
        size_t got = doc ? fread(doc, 1, glen + 1, f) : 0;
        fclose(f);
        RR_CHECK_MSG(got == glen && !memcmp(doc, gen, glen),
                     "%s is stale (it is generated): run %s with RR_UPDATE_DOCS=1", rel, test);
        free(doc);
    }
    return gen;
}

#endif
