/* replay_import.c - a trajectory from another tool read for a replay (docs/import.md): the file
 * through the import map, then the vehicle from --vehicle or the scene and its speed from the
 * scene when one is given, else from the file's metadata or speed column, else the defaults
 * (rr_view names those). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_scene.h"
#include "rollreplay/rr_sim.h"

/* drops a metadata entry (the vehicle file's default u0 must not pass for the file's speed) */
static void meta_drop(rr_traj *tr, const char *key) {
    for (int i = 0; i < tr->nmeta; i++)
        if (!strcmp(tr->meta[i].key, key)) {
            memmove(&tr->meta[i], &tr->meta[i + 1],
                    (size_t)(tr->nmeta - i - 1) * sizeof tr->meta[0]);
            tr->nmeta--;
            return;
        }
}

int rr_replay_vehicle_load(const char *path, const struct rr_scene *sc, struct rr_scene *out,
                           rr_diag *d) {
    RR_ASSERT(path && out);
    char tyre[1024];
    if (sc && sc->tyre_path[0])
        snprintf(tyre, sizeof tyre, "%s", sc->tyre_path);
    else if (rr_render_find_asset("tyres/PacejkaBook_Defaults.tir", tyre, sizeof tyre) != RR_OK) {
        rr_diag_set(d, "assets/tyres/PacejkaBook_Defaults.tir", 0, "--vehicle",
                    "the default tyre (for a vehicle file's tyre_radius 0)", "not found", NULL);
        return RR_ENOTFOUND;
    }
    return rr_scene_load_vehicle(path, tyre, out, d);
}

int rr_replay_import_read(const char *path, const rr_import_map *map, const struct rr_scene *sc,
                          const struct rr_scene *veh, rr_traj *tr, rr_replay_import *imp,
                          rr_diag *d) {
    RR_ASSERT(path && tr && imp);
    memset(imp, 0, sizeof *imp);
    imp->map = map;
    int st = rr_traj_import(path, map, tr, &imp->rep, d);
    if (st)
        return st;
    const struct rr_scene *vs = veh ? veh : sc;
    if (vs) {
        /* the vehicle from the vehicle file or the scene; its speed only from a scene */
        char file_u0[64] = "";
        const char *u = rr_traj_meta_get(tr, "u0");
        int had_u0 = u != NULL;
        if (u)
            snprintf(file_u0, sizeof file_u0, "%s", u);
        if ((st = rr_traj_set_vehicle_meta(tr, &vs->model)) ||
            (sc && (st = rr_traj_meta_put_num(tr, RR_META_u0, sc->model.u0))) ||
            (!sc && had_u0 && (st = rr_traj_meta_set(tr, "u0", file_u0)))) {
            rr_diag_set(d, path, 0, NULL, NULL, NULL, "too many metadata entries");
            rr_traj_free(tr);
            return st;
        }
        if (!sc && !had_u0)
            meta_drop(tr, "u0");
        if (veh)
            snprintf(imp->vehicle_source, sizeof imp->vehicle_source, "vehicle file %.500s",
                     veh->path);
        else
            snprintf(imp->vehicle_source, sizeof imp->vehicle_source, "scene %.200s (%.300s)",
                     sc->name, sc->path);
        if (sc) {
            snprintf(imp->speed_source, sizeof imp->speed_source, "scene %.200s: %.1f km/h",
                     sc->name, 3.6 * sc->model.u0);
            return RR_OK;
        }
    }
    double geom;
    int has_geom =
        rr_traj_meta_get_num(tr, RR_META_a, &geom) || rr_traj_meta_get_num(tr, RR_META_tf, &geom);
    if (!vs)
        snprintf(imp->vehicle_source, sizeof imp->vehicle_source, "%s",
                 has_geom ? "trajectory metadata" : "defaults (paper vehicle)");
    const rr_import_report *rep = &imp->rep;
    double u0;
    if (rep->has_speed)
        snprintf(imp->speed_source, sizeof imp->speed_source,
                 "column %.63s: mean %.1f km/h (%.1f..%.1f)", rep->speed_column,
                 3.6 * rep->speed_mean, 3.6 * rep->speed_min, 3.6 * rep->speed_max);
    else if (rr_traj_meta_get_num(tr, RR_META_u0, &u0) && u0 > 0)
        snprintf(imp->speed_source, sizeof imp->speed_source, "trajectory metadata: %.1f km/h",
                 3.6 * u0);
    else
        snprintf(imp->speed_source, sizeof imp->speed_source, "assumed");
    return RR_OK;
}
