/* test_sweep.c - sweep files into case lists (rr_sweep_create): full factorial, ranges, zip,
 * explicit cases, Latin hypercube (counts, order, values, seed stability, one row per stratum),
 * the SplitMix64 known answers, bad files rejected with file:line and key, input hashes, the
 * input-file cache (rr_scene_files). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rollreplay/rr_sweep.h"
#include "rr_test.h"

static rr_sweep *load(const char *rel) {
    rr_sweep *sw = NULL;
    rr_diag d;
    int st = rr_sweep_create(rr_test_src(rel), &sw, &d);
    if (st) {
        char buf[1024];
        rr_diag_format(&d, buf, sizeof buf);
        fprintf(stderr, "%s: %s\n", rel, buf);
    }
    RR_CHECK(st == RR_OK);
    return sw;
}

/* the overrides of case i joined by spaces */
static const char *ovs(const rr_sweep *sw, int i) {
    static char buf[1024];
    size_t k = 0;
    buf[0] = '\0';
    for (int j = 0; j < sw->cases[i].nov; j++)
        k += (size_t)snprintf(buf + k, sizeof buf - k, "%s%s", j ? " " : "", sw->cases[i].ov[j]);
    return buf;
}

#define CHECK_OV(sw, i, text)                                                                      \
    RR_CHECK_MSG(!strcmp(ovs(sw, i), text), "case %d: '%s', expected '%s'", i, ovs(sw, i), text)

static void test_splitmix64(void) {
    /* Vigna's splitmix64.c from seed 1234567 (also java.util.SplittableRandom's mix) */
    uint64_t s = 1234567;
    RR_CHECK(rr_splitmix64_next(&s) == 6457827717110365317ull);
    RR_CHECK(rr_splitmix64_next(&s) == 3203168211198807973ull);
    RR_CHECK(rr_splitmix64_next(&s) == 9817491932198370423ull);
    s = 0;
    double u = rr_splitmix64_unit(&s);
    RR_CHECK(u >= 0 && u < 1);
}

static void test_factorial(void) {
    rr_sweep *sw = load("tests/data/sweep/good/factorial.yaml");
    if (!sw)
        return;
    RR_CHECK(sw->ncases == 6);
    RR_CHECK(sw->ncols == 2 && !strcmp(sw->col[0], "vehicle.ks_scale") &&
             !strcmp(sw->col[1], "speed_kmh"));
    /* the first key slowest, as nested loops in the order written */
    CHECK_OV(sw, 0, "vehicle.ks_scale=0.6 speed_kmh=60");
    CHECK_OV(sw, 1, "vehicle.ks_scale=0.6 speed_kmh=70");
    CHECK_OV(sw, 2, "vehicle.ks_scale=0.6 speed_kmh=80");
    CHECK_OV(sw, 3, "vehicle.ks_scale=1.0 speed_kmh=60");
    CHECK_OV(sw, 5, "vehicle.ks_scale=1.0 speed_kmh=80");
    RR_CHECK(!strcmp(sw->spec->name, "factorial"));
    RR_CHECK(sw->nmetrics > 0); /* the default columns */
    rr_sweep_destroy(sw);
}

static void test_ranges(void) {
    rr_sweep *sw = load("tests/data/sweep/good/ranges.yaml");
    if (!sw)
        return;
    RR_CHECK(sw->ncases == 5 * 4 * 3);
    RR_CHECK(!strcmp(sw->spec->name, "ranges")); /* the file stem */
    /* {from 0, to 1, n 5}: 0, 0.25, ..., 1; {0, 0.3, step 0.1}: ends at 0.3 exactly */
    CHECK_OV(sw, 0, "vehicle.hs=0 vehicle.cs_scale=0 maneuver.amplitude_deg=300");
    CHECK_OV(sw, 1, "vehicle.hs=0 vehicle.cs_scale=0 maneuver.amplitude_deg=250");
    CHECK_OV(sw, 2, "vehicle.hs=0 vehicle.cs_scale=0 maneuver.amplitude_deg=200");
    CHECK_OV(sw, 3, "vehicle.hs=0 vehicle.cs_scale=0.1 maneuver.amplitude_deg=300");
    CHECK_OV(sw, 11, "vehicle.hs=0 vehicle.cs_scale=0.3 maneuver.amplitude_deg=200");
    CHECK_OV(sw, 12, "vehicle.hs=0.25 vehicle.cs_scale=0 maneuver.amplitude_deg=300");
    CHECK_OV(sw, 59, "vehicle.hs=1 vehicle.cs_scale=0.3 maneuver.amplitude_deg=200");
    rr_sweep_destroy(sw);
}

static void test_zip_cases(void) {
    rr_sweep *sw = load("tests/data/sweep/good/zip.yaml");
    if (sw) {
        RR_CHECK(sw->ncases == 3);
        CHECK_OV(sw, 0, "vehicle.hs=0.4 vehicle.hra=0.2");
        CHECK_OV(sw, 2, "vehicle.hs=0.6 vehicle.hra=0.1");
        rr_sweep_destroy(sw);
    }
    sw = load("tests/data/sweep/good/cases.yaml");
    if (sw) {
        RR_CHECK(sw->ncases == 6);
        RR_CHECK(sw->ncols == 3 && !strcmp(sw->col[1], "vehicle.ks_scale") &&
                 !strcmp(sw->col[2], "model.type"));
        CHECK_OV(sw, 0, "speed_kmh=60 vehicle.ks_scale=0.6");
        CHECK_OV(sw, 1, "speed_kmh=60 vehicle.ks_scale=1.4 model.type=3dof");
        CHECK_OV(sw, 2, "speed_kmh=60 model.type=9dof");
        CHECK_OV(sw, 5, "speed_kmh=70 model.type=9dof");
        /* a case that leaves a key out keeps the base value: no cell */
        RR_CHECK(sw->cases[0].value[2] == NULL && sw->cases[2].value[1] == NULL);
        rr_sweep_destroy(sw);
    }
}

static void test_sample(void) {
    rr_sweep *a = load("tests/data/sweep/good/sample.yaml");
    rr_sweep *b = load("tests/data/sweep/good/sample.yaml");
    rr_sweep *c = load("tests/data/sweep/good/sample_seed8.yaml");
    if (!a || !b || !c)
        goto out;
    RR_CHECK(a->ncases == 10 && a->ncols == 2);
    int same = 1, differ = 0;
    for (int i = 0; i < 10; i++) {
        char ta[1024];
        snprintf(ta, sizeof ta, "%s", ovs(a, i)); /* ovs() returns one static buffer */
        same &= !strcmp(ta, ovs(b, i));
        differ |= strcmp(ta, ovs(c, i)) != 0;
    }
    /* seed 7's first case, as drawn on the machine that wrote this test: stable across builds */
    CHECK_OV(a, 0, "vehicle.hs=0.5523942419225334 speed_kmh=61.607380628467624");
    RR_CHECK_MSG(same, "the same seed gives the same cases");
    RR_CHECK_MSG(differ, "another seed gives other cases");
    /* Latin hypercube: each of the n strata of each key holds exactly one case */
    const double lo[2] = {0.3, 50}, hi[2] = {0.6, 90};
    for (int k = 0; k < 2; k++) {
        int count[10] = {0};
        for (int i = 0; i < 10; i++) {
            double x = strtod(a->cases[i].value[k], NULL);
            RR_CHECK(x >= lo[k] && x < hi[k]);
            int s = (int)floor((x - lo[k]) / (hi[k] - lo[k]) * 10);
            if (s >= 0 && s < 10)
                count[s]++;
        }
        for (int s = 0; s < 10; s++)
            RR_CHECK_MSG(count[s] == 1, "key %d stratum %d holds %d cases", k, s, count[s]);
    }
out:
    rr_sweep_destroy(a);
    rr_sweep_destroy(b);
    rr_sweep_destroy(c);
}

typedef struct bad_case {
    const char *file;
    int line;
    const char *key;
    const char *text; /* in the message */
} bad_case;

static void test_bad_files(void) {
    static const bad_case cases[] = {
        {"unknown_key.yaml", 4, "vray", "unknown key"},
        {"empty_list.yaml", 4, "vary.speed_kmh", "empty list"},
        {"step_zero.yaml", 3, "vary.speed_kmh.step", "other than 0"},
        {"set_unknown.yaml", 4, "vehicle.ks_scaling", "--set accepts"},
        {"zip_lengths.yaml", 4, "zip.vehicle.hra", "2 values"},
        {"twice.yaml", 6, "speed_kmh", "already varied at line 3"},
        {"metric.yaml", 4, "metrics", "max_roll"},
        {"no_base.yaml", 0, "base", "base scene"},
        {"criterion.yaml", 7, "search.criterion", "tips_over"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char rel[256], msg[1024];
        snprintf(rel, sizeof rel, "tests/data/sweep/bad/%s", cases[i].file);
        rr_sweep *sw = NULL;
        rr_diag d;
        int st = rr_sweep_create(rr_test_src(rel), &sw, &d);
        rr_diag_format(&d, msg, sizeof msg);
        RR_CHECK_MSG(st != RR_OK && sw == NULL, "%s loads", cases[i].file);
        RR_CHECK_MSG(d.line == cases[i].line, "%s: line %d, expected %d (%s)", cases[i].file,
                     d.line, cases[i].line, msg);
        RR_CHECK_MSG(!strcmp(d.key, cases[i].key), "%s: key '%s', expected '%s'", cases[i].file,
                     d.key, cases[i].key);
        RR_CHECK_MSG(strstr(msg, cases[i].text) && strstr(msg, cases[i].file), "%s: '%s'",
                     cases[i].file, msg);
        rr_sweep_destroy(sw);
    }
    /* a value the scene loader rejects: the sweep file's line of that value, found when the
     * cases are loaded (rr_sweep_hash_cases) */
    rr_sweep *sw = load("tests/data/sweep/bad/bad_value.yaml");
    if (sw) {
        rr_diag d;
        char msg[1024];
        int st = rr_sweep_hash_cases(sw, 2, &d);
        rr_diag_format(&d, msg, sizeof msg);
        RR_CHECK(st == RR_ERANGE);
        RR_CHECK_MSG(d.line == 4 && !strcmp(d.key, "vehicle.ks_scale") && strstr(msg, "case 1") &&
                         strstr(msg, "bad_value.yaml"),
                     "%s", msg);
        rr_sweep_destroy(sw);
    }
}

static void test_hashes(void) {
    rr_sweep *sw = load("tests/data/sweep/good/cases.yaml");
    if (!sw)
        return;
    rr_diag d;
    RR_CHECK(rr_sweep_hash_cases(sw, 2, &d) == RR_OK);
    for (int i = 0; i < sw->ncases; i++)
        RR_CHECK(strlen(sw->cases[i].hash) == 64);
    /* distinct settings, distinct hashes; one thread gives the same hashes as two */
    RR_CHECK(strcmp(sw->cases[0].hash, sw->cases[1].hash) != 0);
    RR_CHECK(strcmp(sw->cases[0].hash, sw->cases[3].hash) != 0);
    char h0[65];
    memcpy(h0, sw->cases[4].hash, 65);
    RR_CHECK(rr_sweep_hash_cases(sw, 1, &d) == RR_OK);
    RR_CHECK(!strcmp(h0, sw->cases[4].hash));
    /* "9dof" is the base scene's model: the same resolved scene as no override at all */
    rr_scene *sc = calloc(1, sizeof *sc);
    char hb[65];
    RR_CHECK(rr_scene_load(rr_test_src("tests/data/sweep/short.yaml"), NULL, 0, sc, &d) == RR_OK);
    const char *set60 = "speed_kmh=60";
    rr_scene_free(sc);
    RR_CHECK(rr_scene_load(rr_test_src("tests/data/sweep/short.yaml"), &set60, 1, sc, &d) == RR_OK);
    RR_CHECK(rr_scene_input_hash(sc, NULL, hb, &d) == RR_OK);
    RR_CHECK_MSG(!strcmp(hb, sw->cases[2].hash), "speed_kmh=60 model.type=9dof hashes as "
                                                 "speed_kmh=60 alone");
    rr_scene_free(sc);
    free(sc);
    rr_sweep_destroy(sw);
}

/* rr_scene_files: a scene loaded through the cache hashes as one loaded without it; the cache
 * keeps the bytes it read (a file changed on disk later does not move a cached load's hash, a new
 * cache sees the change); a file that fails is not kept (the same error each time). */
static void copy_file(const char *from, const char *to) {
    FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
    RR_CHECK(a && b);
    char buf[4096];
    size_t n;
    while (a && b && (n = fread(buf, 1, sizeof buf, a)) > 0)
        fwrite(buf, 1, n, b);
    if (a)
        fclose(a);
    if (b)
        fclose(b);
}

static void hash_of(rr_scene_files *fc, const char *scene, const char *ov, char hex[65], int *st) {
    rr_scene *sc = calloc(1, sizeof *sc);
    rr_diag d;
    const char *ovs1[1] = {ov};
    *st = fc ? rr_scene_load_cached(fc, scene, ovs1, ov ? 1 : 0, sc, &d)
             : rr_scene_load(scene, ovs1, ov ? 1 : 0, sc, &d);
    hex[0] = '\0';
    if (*st == RR_OK) {
        RR_CHECK(sc->files == fc);
        RR_CHECK(rr_scene_input_hash(sc, NULL, hex, &d) == RR_OK);
    }
    rr_scene_free(sc);
    free(sc);
}

static void test_files_cache(void) {
    char dir[] = "/tmp/test_sweep_cache.XXXXXX";
    RR_CHECK(mkdtemp(dir) != NULL);
    char tir[256], veh[256], scene[256];
    snprintf(tir, sizeof tir, "%s/t.tir", dir);
    snprintf(veh, sizeof veh, "%s/v.yaml", dir);
    snprintf(scene, sizeof scene, "%s/s.yaml", dir);
    copy_file(rr_test_src("assets/tyres/PacejkaBook_Defaults.tir"), tir);
    copy_file(rr_test_src("scenes/vehicles/paper_a1.yaml"), veh);
    FILE *f = fopen(scene, "w");
    RR_CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f, "vehicle:\n  file: v.yaml\n  ks_scale: 0.6\ntyre: t.tir\nspeed_kmh: 75\n"
               "simulation:\n  duration_s: 1\n");
    fclose(f);
    rr_scene_files *fc = rr_scene_files_create();
    RR_CHECK(fc != NULL);
    char h_plain[65], h_c1[65], h_c2[65], h_ov[65], h_ovc[65];
    int st;
    hash_of(NULL, scene, NULL, h_plain, &st);
    RR_CHECK(st == RR_OK);
    hash_of(fc, scene, NULL, h_c1, &st);
    RR_CHECK(st == RR_OK);
    hash_of(fc, scene, NULL, h_c2, &st); /* from the cache: no file read, no .tir parse */
    RR_CHECK(st == RR_OK);
    RR_CHECK(!strcmp(h_plain, h_c1) && !strcmp(h_c1, h_c2));
    hash_of(NULL, scene, "vehicle.hs=0.5", h_ov, &st);
    hash_of(fc, scene, "vehicle.hs=0.5", h_ovc, &st);
    RR_CHECK(!strcmp(h_ov, h_ovc) && strcmp(h_ov, h_plain) != 0);
    /* the .tir changes on disk: the cache keeps what it read */
    f = fopen(tir, "a");
    RR_CHECK(f != NULL);
    if (f) {
        fprintf(f, "$ a comment appended\n");
        fclose(f);
    }
    char h_new[65], h_cached[65], h_fresh[65];
    hash_of(NULL, scene, NULL, h_new, &st);
    RR_CHECK(st == RR_OK && strcmp(h_new, h_plain) != 0);
    hash_of(fc, scene, NULL, h_cached, &st);
    RR_CHECK(st == RR_OK && !strcmp(h_cached, h_plain));
    rr_scene_files *fc2 = rr_scene_files_create();
    hash_of(fc2, scene, NULL, h_fresh, &st);
    RR_CHECK(st == RR_OK && !strcmp(h_fresh, h_new));
    /* a missing .tir: an error every time, nothing kept */
    char ov[300];
    snprintf(ov, sizeof ov, "tyre.file=%s/missing.tir", dir);
    hash_of(fc, scene, ov, h_c1, &st);
    RR_CHECK(st == RR_ENOTFOUND);
    hash_of(fc, scene, ov, h_c1, &st);
    RR_CHECK(st == RR_ENOTFOUND);
    rr_scene_files_destroy(fc);
    rr_scene_files_destroy(fc2);
    rr_scene_files_destroy(NULL);
    unlink(tir);
    unlink(veh);
    unlink(scene);
    rmdir(dir);
}

int main(void) {
    RR_RUN(test_splitmix64);
    RR_RUN(test_factorial);
    RR_RUN(test_ranges);
    RR_RUN(test_zip_cases);
    RR_RUN(test_sample);
    RR_RUN(test_bad_files);
    RR_RUN(test_hashes);
    RR_RUN(test_files_cache);
    return RR_TEST_RESULT();
}
