/* replay_opts.c - the one set of replay defaults, the scene's render section on top of them, and
 * frame times. */
#include <stdio.h>
#include <string.h>

#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"
#include "rollreplay/rr_scene.h"

void rr_replay_opts_default(rr_replay_opts *o) {
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 720;
    o->fps = 30;
    o->slowmo = 1;
    o->camera = RR_CAM_CHASE;
    o->inset = 1;
    o->inset_camera = RR_REPLAY_INSET_AUTO;
    o->msaa = 4;
    o->shadows = 1;
    o->lod_px = RR_RENDER_LOD_PX;
    o->hud = 1;
    o->angles = -1;
    o->png = 1;
    o->png_level = 1;
    o->keyframes = 1;
    o->mesh_max_triangles = 12000;
    o->wheels = 1;
    o->frame_first = o->frame_last = -1;
    rr_video_opts_default(&o->video_opts);
    rr_budget_default(&o->budget);
}

double rr_replay_memory_estimate(int w, int h, int msaa) {
    return 128.0 * 1048576.0 + (double)w * (double)h * (24.0 + 7.0 * (double)msaa);
}

int rr_replay_budget_check(const rr_replay_opts *o, int w, int h, long long count, rr_diag *d) {
    RR_ASSERT(o);
    int st = rr_budget_check_pixels(&o->budget, w, h, d);
    if (!st) {
        char how[96];
        snprintf(how, sizeof how, "frames of %dx%d with %d-sample antialiasing", w, h, o->msaa);
        st = rr_budget_check_memory(&o->budget, rr_replay_memory_estimate(w, h, o->msaa),
                                    "the render", how, d);
    }
    if (!st && count >= 0)
        st = rr_budget_check_frames(&o->budget, count, NULL, d);
    return st;
}

rr_camera_kind rr_replay_inset_camera_for(rr_camera_kind main) {
    return main == RR_CAM_SIDE ? RR_CAM_CHASE : RR_CAM_SIDE;
}

rr_camera_kind rr_replay_inset_camera(const rr_replay_opts *o) {
    return o->inset_camera == RR_REPLAY_INSET_AUTO ? rr_replay_inset_camera_for(o->camera)
                                                   : o->inset_camera;
}

int rr_replay_opts_apply_scene(rr_replay_opts *o, const rr_scene *sc, unsigned given, rr_diag *d) {
    RR_ASSERT(o && sc);
    if (!(given & RR_REPLAY_GIVEN_SIZE) && sc->render.width >= 16 && sc->render.height >= 16) {
        o->width = sc->render.width;
        o->height = sc->render.height;
    }
    if (!(given & RR_REPLAY_GIVEN_FPS) && sc->render.fps > 0)
        o->fps = sc->render.fps;
    if (!(given & RR_REPLAY_GIVEN_SLOWMO) && sc->render.slowmo > 0)
        o->slowmo = sc->render.slowmo;
    if (!(given & RR_REPLAY_GIVEN_CAMERA) && sc->render.camera[0] &&
        rr_camera_parse(sc->render.camera, &o->camera)) {
        rr_diag_set(d, sc->path, 0, "render.camera", "a camera name", sc->render.camera, NULL);
        return RR_EINVAL;
    }
    if (!(given & RR_REPLAY_GIVEN_INSET)) {
        if (!sc->render.inset_camera[0] || !strcmp(sc->render.inset_camera, "none")) {
            o->inset = 0;
        } else if (!strcmp(sc->render.inset_camera, "auto")) {
            o->inset = 1;
            o->inset_camera = RR_REPLAY_INSET_AUTO;
        } else if (rr_camera_parse(sc->render.inset_camera, &o->inset_camera)) {
            rr_diag_set(d, sc->path, 0, "render.inset_camera", "a camera name",
                        sc->render.inset_camera, NULL);
            return RR_EINVAL;
        } else {
            o->inset = 1;
        }
    }
    if (!(given & RR_REPLAY_GIVEN_PNG_LEVEL))
        o->png_level = sc->render.png_level;
    if (!(given & RR_REPLAY_GIVEN_MSAA))
        o->msaa = sc->render.msaa;
    if (!(given & RR_REPLAY_GIVEN_SHADOWS))
        o->shadows = sc->render.shadows;
    if (!(given & RR_REPLAY_GIVEN_ANGLES))
        o->angles = sc->render.angles_deg != 0;
    if (!(given & RR_REPLAY_GIVEN_BODY_MESH) && sc->render.body_mesh[0])
        o->body_mesh = sc->render.body_mesh;
    if (!(given & RR_REPLAY_GIVEN_WHEEL_MESH) && sc->render.wheel_mesh[0])
        o->wheel_mesh = sc->render.wheel_mesh;
    if (!(given & RR_REPLAY_GIVEN_MESH_AXES) && sc->render.mesh_axes[0])
        o->mesh_axes = sc->render.mesh_axes;
    if (!(given & RR_REPLAY_GIVEN_MESH_UNITS) && sc->render.mesh_units[0])
        o->mesh_units = sc->render.mesh_units;
    if (!(given & RR_REPLAY_GIVEN_MESH_PLACEMENT))
        o->mesh_placement = sc->render.mesh_placement;
    if (!(given & RR_REPLAY_GIVEN_MESH_BUDGET))
        o->mesh_max_triangles = sc->render.mesh_max_triangles;
    if (!(given & RR_REPLAY_GIVEN_BODY_COLOR) && sc->render.body_color[0])
        o->body_color = sc->render.body_color;
    if (!(given & RR_REPLAY_GIVEN_WHEELS))
        o->wheels = sc->render.wheels;
    return RR_OK;
}

double rr_replay_frame_time(double t_start, double t_end, double fps, double slowmo, long j) {
    double t = rr_view_frame_time(t_start, fps, slowmo, j);
    return t > t_end ? t_end : t;
}
