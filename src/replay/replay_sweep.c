/* replay_sweep.c - chosen cases of a sweep as one grid video (rollreplay sweep render): the grid
 * of rr_replay_grid (one time base, shared scales unless o->independent_scales, a label per
 * tile), then DIR/frames.json: grid.json's content plus the sweep (name, directory, spec SHA-256,
 * the selection) and per tile the case (index, input hash, whether it was simulated again). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "rollreplay/rr_io.h"
#include "rollreplay/rr_replay.h"

static int write_json(FILE *f, void *user) {
    const char *s = json_object_to_json_string_ext(
        user, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED | JSON_C_TO_STRING_NOSLASHESCAPE);
    return fputs(s, f) < 0 || fputc('\n', f) == EOF ? RR_EIO : RR_OK;
}

static json_object *jstr(const char *s) { return s ? json_object_new_string(s) : NULL; }

int rr_replay_sweep_grid(const rr_replay_sweep *sw, int cols, const char *outdir,
                         const rr_replay_opts *o, rr_replay_grid_result *res, rr_diag *d) {
    RR_ASSERT(sw && sw->n > 0 && sw->n <= RR_REPLAY_SWEEP_MAX && outdir && o && res);
    const char *runs[RR_REPLAY_SWEEP_MAX], *labels[RR_REPLAY_SWEEP_MAX];
    for (int k = 0; k < sw->n; k++) {
        runs[k] = sw->cases[k].trajectory;
        labels[k] = sw->cases[k].label;
    }
    int st = rr_replay_grid(runs, labels, sw->n, cols, outdir, o, res, d);
    if (st != RR_OK)
        return st;
    /* frames.json: what grid.json says, and which sweep and cases the tiles are */
    json_object *root = json_object_from_file(res->json_path);
    json_object *tiles = NULL;
    if (!root || !json_object_object_get_ex(root, "runs", &tiles) ||
        !json_object_is_type(tiles, json_type_array) ||
        json_object_array_length(tiles) != (size_t)sw->n) {
        json_object_put(root);
        rr_diag_set(d, res->json_path, 0, NULL, NULL, NULL, "grid.json does not read back");
        res->what = "cannot write frames.json";
        return RR_EIO;
    }
    json_object *s = json_object_new_object();
    json_object_object_add(s, "name", jstr(sw->name));
    json_object_object_add(s, "dir", jstr(sw->dir));
    json_object_object_add(s, "spec_sha256", jstr(sw->spec_sha256));
    json_object_object_add(s, "cases", jstr(sw->selection));
    json_object_object_add(root, "sweep", s);
    for (int k = 0; k < sw->n; k++) {
        json_object *c = json_object_new_object();
        json_object_object_add(c, "index", json_object_new_int(sw->cases[k].index));
        json_object_object_add(c, "input_hash", jstr(sw->cases[k].hash));
        json_object_object_add(c, "trajectory",
                               jstr(sw->cases[k].resimulated ? "simulated again" : "kept"));
        json_object_object_add(json_object_array_get_idx(tiles, (size_t)k), "case", c);
    }
    snprintf(res->json_path, sizeof res->json_path, "%.1080s/frames.json", outdir);
    st = rr_write_atomic(res->json_path, write_json, root, d);
    json_object_put(root);
    if (st != RR_OK)
        res->what = "cannot write frames.json";
    return st;
}
