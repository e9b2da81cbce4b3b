/* replay_render.c - one run replayed: what the trajectory lacks is derived or named, the ghost
 * run (if any) is sampled at the same times, each frame drawn by the painter goes to the frame
 * sequence (PNG and / or video on the writer thread) with its row in frames.csv, then the
 * key-frame sheet and, last, frames.json (what was rendered, from what, by which GL). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <json-c/json.h>

#include "replay_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"

/* channels the picture or the HUD uses */
static const int used_channels[] = {
    RR_CH_x,    RR_CH_y,    RR_CH_psi,   RR_CH_phi,    RR_CH_theta,  RR_CH_zs,     RR_CH_zu1,
    RR_CH_zu2,  RR_CH_zu3,  RR_CH_zu4,   RR_CH_delta1, RR_CH_delta2, RR_CH_delta3, RR_CH_delta4,
    RR_CH_swa,  RR_CH_ay,   RR_CH_r,     RR_CH_beta,   RR_CH_rcf,    RR_CH_gap1,   RR_CH_gap2,
    RR_CH_gap3, RR_CH_gap4, RR_CH_lift1, RR_CH_lift2,  RR_CH_lift3,  RR_CH_lift4,  RR_CH_spun};
#define N_USED ((int)(sizeof used_channels / sizeof used_channels[0]))

static void list_append(char *buf, size_t n, const char *item) {
    size_t k = strlen(buf);
    snprintf(buf + k, n - k, "%s%s", k ? ", " : "", item);
}

static void notice(const rr_replay_opts *o, const char *fmt, const char *a, const char *b) {
    if (!o->notice)
        return;
    char msg[2048];
    snprintf(msg, sizeof msg, fmt, a, b);
    o->notice(msg, o->notice_user);
}

/* legend text of a run: its model where the two runs' models differ, else its scene */
static void run_label(const rr_view_vehicle *vv, const rr_view_vehicle *other, char *buf,
                      size_t n) {
    /* the model as the HUD names it ("9-DOF") */
    if (vv->model[0] && strcmp(vv->model, other->model) != 0)
        snprintf(buf, n, "%s", rr_view_model_label(vv->model));
    else if (vv->scene[0])
        snprintf(buf, n, "%s", vv->scene);
    else
        snprintf(buf, n, "%s", vv->model[0] ? rr_view_model_label(vv->model) : "run");
}

static double children_cpu_s(void) {
    struct rusage ru;
    if (getrusage(RUSAGE_CHILDREN, &ru) != 0)
        return 0.0;
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

/* ---------------------------------------------------------------- frames.json */
static json_object *channel_list(const unsigned char *mask) {
    json_object *arr = json_object_new_array();
    for (int c = 0; c < RR_TRAJ_NCH; c++)
        if (mask[c])
            json_object_array_add(arr, json_object_new_string(rr_channel_name(c)));
    return arr;
}

typedef struct manifest_in {
    const rr_replay_opts *o;
    const rr_replay_source *src;
    const rr_view *view;
    const rr_render_info *info;
    int hud;
    long count;
    double t0, t1;
    const char *keyframes; /* "" none */
    const unsigned char *given, *missing, *derived;
    const char *ghost_sha, *body_sha, *wheel_sha; /* "" when none */
    const char *main_label, *ghost_label;         /* the legend ("" without a ghost) */
} manifest_in;

/* "a, b, c" -> ["a", "b", "c"] */
static json_object *name_list(const char *list) {
    json_object *arr = json_object_new_array();
    char buf[1100];
    snprintf(buf, sizeof buf, "%s", list);
    char *save = NULL;
    for (char *p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
        while (*p == ' ')
            p++;
        if (*p)
            json_object_array_add(arr, json_object_new_string(p));
    }
    return arr;
}

/* what was read from another tool's file and where the vehicle and speed came from */
static json_object *import_record(const rr_replay_import *imp) {
    const rr_import_report *ir = &imp->rep;
    json_object *im = json_object_new_object();
    json_object_object_add(im, "vehicle_source", json_object_new_string(imp->vehicle_source));
    json_object_object_add(im, "speed_source", json_object_new_string(imp->speed_source));
    json_object_object_add(im, "map", json_object_new_string(imp->map ? imp->map->origin : ""));
    json_object_object_add(im, "axes",
                           json_object_new_string(imp->map && imp->map->sae ? "sae" : "iso"));
    char dl[8] = {ir->delimiter, '\0'};
    if (ir->delimiter == '\t')
        snprintf(dl, sizeof dl, "tab");
    json_object_object_add(im, "delimiter", json_object_new_string(dl));
    json_object_object_add(im, "units_row", json_object_new_boolean(ir->units_row));
    json_object_object_add(im, "columns", json_object_new_string(ir->columns));
    json_object_object_add(im, "ignored", name_list(ir->ignored));
    json_object_object_add(im, "unmatched_map_entries", name_list(ir->unmatched));
    return im;
}

static json_object *manifest(const manifest_in *m) {
    const rr_replay_opts *o = m->o;
    const rr_render_info *info = m->info;
    json_object *root = json_object_new_object();
    json_object_object_add(root, "format", json_object_new_int(1));
    json_object_object_add(root, "program", json_object_new_string("rollreplay"));
    json_object_object_add(root, "version", json_object_new_string(rr_version()));
    json_object_object_add(root, "frames",
                           o->png ? json_object_new_string("frames/frame_%06d.png") : NULL);
    json_object_object_add(root, "frames_csv", json_object_new_string("frames.csv"));
    json_object_object_add(root, "video", o->video ? json_object_new_string(o->video) : NULL);
    json_object_object_add(root, "keyframes",
                           m->keyframes[0] ? json_object_new_string("keyframes.png") : NULL);
    json_object_object_add(root, "ghost",
                           o->ghost_path ? json_object_new_string(o->ghost_path) : NULL);
    json_object_object_add(root, "fps", json_object_new_double(o->fps));
    json_object_object_add(root, "count", json_object_new_int64(m->count));
    json_object_object_add(root, "width", json_object_new_int(o->width));
    json_object_object_add(root, "height", json_object_new_int(o->height));
    json_object_object_add(root, "t_start", json_object_new_double(m->t0));
    json_object_object_add(root, "t_end", json_object_new_double(m->t1));
    json_object_object_add(root, "slowmo", json_object_new_double(o->slowmo));
    json_object_object_add(root, "scene", json_object_new_string(m->view->veh.scene));
    json_object_object_add(root, "angles",
                           json_object_new_string(rr_angle_unit(m->view->veh.angles_deg)));
    json_object_object_add(root, "trajectory", json_object_new_string(m->src->traj_label));
    json_object_object_add(root, "trajectory_sha256",
                           json_object_new_string(m->src->traj_sha256 ? m->src->traj_sha256 : ""));
    json_object_object_add(
        root, "scene_sha256",
        json_object_new_string(m->src->scene_sha256 ? m->src->scene_sha256 : ""));
    json_object_object_add(
        root, "scene_inputs_sha256",
        json_object_new_string(m->src->scene_inputs_sha256 ? m->src->scene_inputs_sha256 : ""));
    json_object *ov = json_object_new_array();
    for (int i = 0; i < m->src->n_scene_overrides; i++)
        json_object_array_add(ov, json_object_new_string(m->src->scene_overrides[i]));
    json_object_object_add(root, "scene_overrides", ov);
    json_object_object_add(root, "ghost_sha256", json_object_new_string(m->ghost_sha));
    json_object *ren = json_object_new_object();
    json_object_object_add(ren, "backend", json_object_new_string(info->backend));
    json_object_object_add(ren, "device", json_object_new_string(info->device));
    json_object_object_add(ren, "profile", json_object_new_string(info->profile));
    json_object_object_add(ren, "GL_VENDOR", json_object_new_string(info->gl_vendor));
    json_object_object_add(ren, "GL_RENDERER", json_object_new_string(info->gl_renderer));
    json_object_object_add(ren, "GL_VERSION", json_object_new_string(info->gl_version));
    json_object_object_add(ren, "GL_SHADING_LANGUAGE_VERSION",
                           json_object_new_string(info->glsl_version));
    json_object_object_add(ren, "mesa_version", json_object_new_string(info->mesa_version));
    const char *gd = getenv("GALLIUM_DRIVER");
    json_object_object_add(ren, "GALLIUM_DRIVER", json_object_new_string(gd ? gd : ""));
    json_object_object_add(root, "renderer", ren);
    json_object *op = json_object_new_object();
    json_object_object_add(op, "camera", json_object_new_string(rr_camera_name(o->camera)));
    json_object_object_add(op, "inset",
                           json_object_new_string(info->inset_label[0]
                                                      ? rr_camera_name(rr_replay_inset_camera(o))
                                                      : "none"));
    json_object_object_add(op, "msaa", json_object_new_int(info->samples));
    json_object_object_add(op, "shadows", json_object_new_boolean(o->shadows));
    json_object_object_add(op, "lod_px", json_object_new_double(info->lod_px));
    json_object_object_add(op, "png_level", json_object_new_int(o->png_level));
    json_object_object_add(op, "hud", json_object_new_boolean(m->hud));
    json_object_object_add(op, "body_mesh", json_object_new_string(info->body_mesh));
    json_object_object_add(op, "wheel_mesh", json_object_new_string(info->wheel_mesh));
    json_object_object_add(op, "body_triangles", json_object_new_int(info->body_triangles));
    json_object_object_add(op, "body_triangles_file",
                           json_object_new_int(info->body_report.triangles_file));
    json_object_object_add(op, "body_mesh_axes", json_object_new_string(info->body_report.axes));
    json_object_object_add(op, "body_mesh_axes_why", json_object_new_string(info->body_report.why));
    json_object_object_add(op, "body_mesh_warning",
                           json_object_new_string(info->body_report.warning));
    json_object_object_add(op, "mesh_placement",
                           json_object_new_string(o->mesh_placement ? "own" : "fit"));
    json_object_object_add(op, "wheels", json_object_new_boolean(o->wheels));
    json_object_object_add(op, "wheel_triangles", json_object_new_int(info->wheel_triangles));
    json_object_object_add(op, "body_mesh_sha256", json_object_new_string(m->body_sha));
    json_object_object_add(op, "wheel_mesh_sha256", json_object_new_string(m->wheel_sha));
    json_object_object_add(op, "main_label", json_object_new_string(m->main_label));
    json_object_object_add(op, "ghost_label", json_object_new_string(m->ghost_label));
    json_object_object_add(root, "options", op);
    json_object_object_add(root, "channels_given", channel_list(m->given));
    json_object_object_add(root, "channels_missing", channel_list(m->missing));
    json_object_object_add(root, "channels_derived", channel_list(m->derived));
    /* assumed: what the picture uses that neither the data nor a scene gave */
    json_object *as = json_object_new_array();
    if (m->view->veh.speed_assumed)
        json_object_array_add(as, json_object_new_string("speed"));
    json_object_object_add(root, "channels_assumed", as);
    json_object_object_add(root, "speed_mps", json_object_new_double(m->view->veh.u0));
    if (m->src->import)
        json_object_object_add(root, "import", import_record(m->src->import));
    json_object_object_add(root, "metadata_defaulted",
                           json_object_new_string(m->view->veh.defaulted));
    return root;
}

/* ---------------------------------------------------------------- key frames */
static int draw_key(double t, rr_image *img, void *user) {
    return rr_replay_painter_draw(user, t, img, NULL);
}

/* the contact sheet, drawn by the range that holds frame 0: each event at its time (none when
 * key frames are off, the range starts later or no event happened) */
static int key_sheet(const rr_replay_source *src, const rr_replay_opts *o, const rr_view *view,
                     rr_replay_painter *painter, rr_keyframe *keys, int n_events, const char *label,
                     double t0, double t1, long first, rr_replay_result *res, rr_diag *d) {
    if (!(o->keyframes && first == 0 && n_events))
        return RR_OK;
    double tk = rr_clock_s();
    rr_sheet_opts so;
    rr_sheet_opts_default(&so);
    char title[300];
    const char *ml = rr_view_model_label(view->veh.model); /* "9-DOF", as the HUD */
    snprintf(title, sizeof title, "%.200s  %.60s", view->veh.scene[0] ? view->veh.scene : label,
             ml ? ml : "");
    so.title = title;
    so.t0 = t0;
    so.t1 = t1;
    snprintf(res->keyframes, sizeof res->keyframes, "%.1080s/keyframes.png", src->outdir);
    int st = rr_keysheet_make(res->keyframes, view, o->width, o->height, draw_key, painter, &so,
                              keys, &res->n_keys, d);
    if (st)
        return st;
    if (!res->n_keys)
        res->keyframes[0] = '\0';
    res->keys_ms = 1e3 * (rr_clock_s() - tk);
    return RR_OK;
}

/* ---------------------------------------------------------------- the replay */
#define FAIL(w)                                                                                    \
    do {                                                                                           \
        res->what = (w);                                                                           \
        goto done;                                                                                 \
    } while (0)

int rr_replay_render(rr_traj *tr, const rr_replay_source *src, const rr_replay_opts *o,
                     rr_replay_result *res, rr_diag *d) {
    RR_ASSERT(tr && src && src->outdir && src->traj_label && o && res);
    memset(res, 0, sizeof *res);
    res->width = o->width;
    res->height = o->height;
    /* the children's CPU is counted from here: a process that a shell exec'd into (bash -c
     * 'build && rollreplay run ...') starts with the shell's earlier children in the total */
    const double children_cpu0 = children_cpu_s();
    const char *label = src->traj_label;
    int st;
    if (o->video && (o->shard_count > 0 || o->frame_first >= 0 || o->frame_last >= 0)) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "a video needs every frame: render the shards without --video, then "
                    "rollreplay frames DIR --video FILE");
        return RR_EINVAL;
    }
    if (tr->nrows < 1) { /* a header only: said so, not "invalid argument" */
        rr_diag_set(d, label, 0, NULL, "at least one data row after the header", "none",
                    "a header only, nothing to replay");
        res->what = NULL;
        return RR_EPARSE;
    }
    {
        /* "nan" is the trajectory's "not defined here" (rr_traj.h): a warning naming every used
         * channel with such values and the times, left out for the roll-plane continuation rows
         * (rr_traj_model_rows), where the simulator writes nan by design; such samples draw as 0
         * (docs/video.md). inf is refused by the reader. */
        char nan_s[1024];
        int n_nan_ch = rr_traj_nan_report(tr, used_channels, N_USED, nan_s, sizeof nan_s);
        if (n_nan_ch)
            notice(o, "%s: warning: not-a-number values (nan), drawn as 0 (at rest): %s", label,
                   nan_s);
    }
    /* what the trajectory lacks: derive what can be derived, name the rest */
    unsigned char had[RR_TRAJ_NCH], derived[RR_TRAJ_NCH], missing[RR_TRAJ_NCH];
    memcpy(had, tr->present, sizeof had);
    if ((st = rr_traj_derive_missing(tr, 0.0, derived))) {
        rr_diag_set(d, label, 0, NULL, NULL, NULL, "%s", rr_strerror(st));
        res->what = label;
        return st;
    }
    char unavailable[1024] = "", derived_s[512] = "";
    memset(missing, 0, sizeof missing);
    for (int k = 0; k < N_USED; k++) {
        int c = used_channels[k];
        if (derived[c])
            list_append(derived_s, sizeof derived_s, rr_channel_name(c));
        else if (!had[c]) {
            missing[c] = 1;
            list_append(unavailable, sizeof unavailable, rr_channel_name(c));
        }
    }
    char hud_unavail[1100] = "";
    double u0_meta;
    if (!(rr_traj_meta_get_num(tr, RR_META_u0, &u0_meta) && u0_meta > 0))
        notice(o,
               "%s: warning: no forward speed given (no scene, speed column or '# u0 = ...'): the "
               "HUD shows an assumed speed; x, y and beta are not derived from it%s",
               label, "");
    if (unavailable[0])
        snprintf(hud_unavail, sizeof hud_unavail, "not in the trajectory: %s", unavailable);
    if (derived_s[0])
        notice(o, "%s: derived from other channels: %s", label, derived_s);
    if (unavailable[0])
        notice(o, "%s: not available (shown as n/a or at rest): %s", label, unavailable);

    rr_view view;
    if ((st = rr_view_init(&view, tr, d))) {
        res->what = label;
        return st;
    }
    if (src->scene_name && *src->scene_name)
        snprintf(view.veh.scene, sizeof view.veh.scene, "%s", src->scene_name);
    if (o->angles >= 0)
        view.veh.angles_deg = o->angles;
    if (view.veh.defaulted[0])
        notice(o, "%s: metadata missing, paper vehicle values used: %s", label, view.veh.defaulted);
    double t0 = view.t0, t1 = view.t1;
    if (o->time_set) {
        t0 = fmax(o->t_start, view.t0);
        t1 = fmin(o->t_end, view.t1);
        if (t1 < t0) {
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                        "--time %g:%g lies outside the trajectory (%g..%g s)", o->t_start, o->t_end,
                        view.t0, view.t1);
            rr_view_free(&view);
            return RR_ERANGE;
        }
    }
    long count = rr_view_frame_count(t0, t1, o->fps, o->slowmo);
    res->count = count;
    /* the budgets, before the renderer, the meshes or a file (the 1e12 s trajectory stops here) */
    char span[200];
    snprintf(span, sizeof span, "%.100s: t = %g..%g s at %g fps (slow motion %g)", label, t0, t1,
             o->fps, o->slowmo);
    if ((st = rr_replay_budget_check(o, o->width, o->height, -1, d)) ||
        (st = rr_budget_check_frames(&o->budget, count, span, d))) {
        rr_view_free(&view);
        return st;
    }
    /* the frames this process draws: all, a range or a shard */
    long first = 0, last = count - 1;
    if (o->shard_count > 0) {
        if (o->shard_index < 0 || o->shard_index >= o->shard_count) {
            rr_diag_set(d, NULL, 0, "--shard", "I/N with 0 <= I < N", NULL, NULL);
            rr_view_free(&view);
            return RR_EINVAL;
        }
        first = (long)((long long)o->shard_index * count / o->shard_count);
        last = (long)((long long)(o->shard_index + 1) * count / o->shard_count) - 1;
    } else if (o->frame_first >= 0 || o->frame_last >= 0) {
        first = o->frame_first >= 0 ? o->frame_first : 0;
        last = o->frame_last >= 0 && o->frame_last < count ? o->frame_last : count - 1;
    }
    if (first > last || first >= count) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                    "no frames to draw: frames %ld..%ld of a render of %ld frames (0..%ld)", first,
                    last, count, count - 1);
        rr_view_free(&view);
        return RR_ERANGE;
    }
    res->first = first;
    res->last = last;
    res->partial = !(first == 0 && last == count - 1);

    {
        /* what this render writes, refused where it exists (before the renderer starts) */
        const char *whole[] = {"frames.json", "frames.csv", "keyframes.png", NULL};
        const char *part0[] = {"keyframes.png", NULL};
        const char *const *names = !res->partial                ? whole
                                   : first == 0 && o->keyframes ? part0
                                                                : NULL;
        if ((st = rr_replay_outputs_free(src->outdir, o, names, d))) {
            rr_view_free(&view);
            return st;
        }
    }
    rr_replay_painter *painter = NULL;
    rr_replay_seq *seq = NULL;
    rr_frames_csv *fcsv = NULL;
    json_object *root = NULL;
    rr_traj gtr;
    rr_view gview;
    int have_gtr = 0, have_gview = 0;
    char main_label[128] = "", ghost_label[128] = "";
    char ghost_sha[65] = "", body_sha[65] = "", wheel_sha[65] = "";
    st = RR_EINVAL;
    if (o->ghost_path) {
        /* the ghost: another run's trajectory, sampled at the same times */
        unsigned char gderived[RR_TRAJ_NCH];
        char gpath[1100];
        struct stat gs;
        if (stat(o->ghost_path, &gs) == 0 && S_ISDIR(gs.st_mode))
            snprintf(gpath, sizeof gpath, "%.1000s/trajectory.csv", o->ghost_path);
        else
            snprintf(gpath, sizeof gpath, "%.1000s", o->ghost_path);
        if ((st = rr_traj_read(gpath, &gtr, NULL, d)))
            FAIL("cannot read the ghost trajectory");
        have_gtr = 1;
        if ((st = rr_file_sha256(gpath, ghost_sha, d)))
            FAIL("cannot read the ghost trajectory");
        if ((st = rr_traj_derive_missing(&gtr, 0.0, gderived)) ||
            (st = rr_view_init(&gview, &gtr, d)))
            FAIL(o->ghost_path);
        have_gview = 1;
        run_label(&view.veh, &gview.veh, main_label, sizeof main_label);
        run_label(&gview.veh, &view.veh, ghost_label, sizeof ghost_label);
        if (o->main_label)
            snprintf(main_label, sizeof main_label, "%s", o->main_label);
        if (o->ghost_label)
            snprintf(ghost_label, sizeof ghost_label, "%s", o->ghost_label);
    }
    if ((st = rr_replay_painter_create(&painter, o, &view, have_gview ? &gview : NULL, main_label,
                                       ghost_label, hud_unavail[0] ? hud_unavail : NULL, d)))
        FAIL("renderer");
    const rr_render_info *info = rr_renderer_info(rr_replay_painter_renderer(painter));
    /* one line per mesh: what was read, how it was placed and why */
    notice(o, "%s%s", info->body_report.line, "");
    if (info->body_report.warning[0])
        notice(o, "warning: %s%s", info->body_report.warning, "");
    if (o->wheels)
        notice(o, "%s%s", info->wheel_report.line, "");
    if (o->msaa > 0 && info->samples != o->msaa) {
        /* the driver gave another sample count than asked for: say so (frames.json records the
         * real one) */
        char want[16], got[16];
        snprintf(want, sizeof want, "%d", o->msaa);
        snprintf(got, sizeof got, "%d", info->samples);
        notice(o, "--msaa %s: the GL driver uses %s samples (recorded in frames.json)", want, got);
    }
    /* the meshes as loaded: a changed file is a changed render */
    if (info->body_mesh[0] && rr_file_sha256(info->body_mesh, body_sha, NULL))
        body_sha[0] = '\0';
    if (info->wheel_mesh[0] && rr_file_sha256(info->wheel_mesh, wheel_sha, NULL))
        wheel_sha[0] = '\0';
    /* frames.json's content, known before the first frame: the journal's description */
    rr_keyframe keys[RR_KEY_COUNT];
    int n_found = o->keyframes ? rr_keyframes_find(&view, keys) : 0, n_events = 0;
    for (int k = 0; k < n_found; k++) /* the sheet shows the events inside [t0, t1] */
        n_events += keys[k].t >= t0 - 1e-9 && keys[k].t <= t1 + 1e-9;
    manifest_in mi = {o,
                      src,
                      &view,
                      info,
                      rr_replay_painter_hud(painter) != NULL,
                      count,
                      t0,
                      t1,
                      n_events ? "keyframes.png" : "",
                      had,
                      missing,
                      derived,
                      ghost_sha,
                      body_sha,
                      wheel_sha,
                      main_label,
                      ghost_label};
    root = manifest(&mi);
    rr_replay_seq_spec spec = {count, first, last,
                               json_object_to_json_string_ext(root, JSON_C_TO_STRING_PLAIN)};
    if ((st = rr_replay_seq_open(&seq, src->outdir, o->width, o->height, &spec, o,
                                 info->gl_renderer, info->gl_version, d)))
        FAIL(st == RR_EEXIST || st == RR_EINVAL ? NULL : "cannot write the frames");
    snprintf(res->frame_dir, sizeof res->frame_dir, "%s", rr_replay_seq_frame_dir(seq));
    res->reused = rr_replay_seq_reused(seq);
    res->redrawn = rr_replay_seq_redrawn(seq);
    snprintf(res->json_path, sizeof res->json_path, "%.1080s/frames.json", src->outdir);
    if (!res->partial && o->png) {
        /* until the last frame: what is being rendered, not complete */
        json_object_object_add(root, "complete", json_object_new_boolean(0));
        json_object_object_add(root, "done", json_object_new_int64(rr_replay_seq_done(seq)));
        if ((st = rj_write_json(res->json_path, root, d)))
            FAIL("cannot write frames.json");
    }
    {
        /* the range's frames.csv rows (whole render without PNGs: frames.csv itself) */
        char cpath[1200];
        if (o->png)
            rj_part_path(cpath, sizeof cpath, src->outdir, first, last, "csv");
        else
            snprintf(cpath, sizeof cpath, "%.1100s/frames.csv", src->outdir);
        if ((st = rr_frames_csv_open(&fcsv, cpath, have_gview, d)))
            FAIL("cannot write frames.csv");
    }
    for (long j = first; j <= last; j++) {
        if (o->stop && *o->stop)
            break;
        double t = rr_replay_frame_time(t0, t1, o->fps, o->slowmo, j);
        if (rr_replay_seq_have(seq, j)) {
            rr_replay_painter_sample(painter, t);
            if ((st = rr_replay_seq_keep(seq, j, d)))
                FAIL("cannot read a kept frame");
        } else {
            rr_image *img = rr_replay_seq_acquire(seq);
            double td = rr_clock_s();
            if ((st = rr_replay_painter_draw(painter, t, img, d)))
                FAIL(NULL);
            res->draw_ms += 1e3 * (rr_clock_s() - td);
            if ((st = rr_replay_seq_submit(seq, j, d))) {
                if (o->stop && *o->stop)
                    break; /* ffmpeg got the signal too */
                FAIL("cannot write a frame");
            }
        }
        if ((st = rr_frames_csv_row(fcsv, j, (double)j / o->fps, rr_replay_painter_frame(painter),
                                    rr_replay_painter_ghost_frame(painter))))
            FAIL("cannot write frames.csv");
    }
    if (!(o->stop && *o->stop)) {
        /* every frame written and ffmpeg's input ended: it finishes the file (x264's delayed
         * frames, the index) while the key frames are drawn */
        st = rr_replay_seq_end_frames(seq, d);
        if (st && !(o->stop && *o->stop))
            FAIL("cannot write the frames");
    }
    if (!(o->stop && *o->stop)) {
        rr_frames_csv *fc = fcsv;
        fcsv = NULL;
        if ((st = rr_frames_csv_close(fc, d)))
            FAIL("cannot write frames.csv");
        if ((st = key_sheet(src, o, &view, painter, keys, n_events, label, t0, t1, first, res, d)))
            FAIL("cannot write the key frames");
        st = rr_replay_seq_finish(seq, &res->seq, d);
        if (st && !(o->stop && *o->stop))
            FAIL("cannot write the frames");
        if (!st && o->stop && *o->stop && o->video)
            unlink(o->video); /* stopped while ffmpeg finished: the video goes with the rest */
    }
    if (o->stop && *o->stop) {
        /* interrupted: the frame being written is finished and recorded, ffmpeg stopped, this
         * process's temporaries removed; frames.json says how far it got */
        rr_replay_seq_stop(seq);
        res->done = rr_replay_seq_done(seq);
        res->interrupted = 1;
        if (!res->partial && o->png) {
            json_object_object_add(root, "done", json_object_new_int64(res->done));
            rj_write_json(res->json_path, root, NULL);
        }
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "interrupted after %ld/%ld frames", res->done,
                    last - first + 1);
        st = RR_EINTERRUPTED;
        res->what = NULL;
        goto done;
    }
    res->done = rr_replay_seq_done(seq);
    /* the whole render: frames.csv and frames.json from the journal, as frames --check makes
     * them from shards (same bytes) */
    if (!res->partial) {
        if (o->png) {
            rr_replay_check_result cr;
            memset(&cr, 0, sizeof cr);
            if ((st = rj_assemble(src->outdir, 0, first, NULL, NULL, NULL, &cr, d)))
                FAIL("cannot assemble the frames");
        } else if ((st = rj_write_json(res->json_path, root, d))) {
            FAIL("cannot write frames.json");
        }
    } else {
        res->json_path[0] = '\0';
    }
    res->children_cpu_s = children_cpu_s() - children_cpu0;
    st = RR_OK;
done:
    rr_replay_seq_destroy(seq);
    rr_frames_csv_abort(fcsv);
    rr_replay_painter_destroy(painter);
    if (have_gview)
        rr_view_free(&gview);
    if (have_gtr)
        rr_traj_free(&gtr);
    if (root)
        json_object_put(root);
    rr_view_free(&view);
    return st;
}

int rr_replay_frames_check(const char *dir, const char *video, const rr_video_opts *vo, int force,
                           const volatile sig_atomic_t *stop, rr_replay_check_result *res,
                           rr_diag *d) {
    RR_ASSERT(dir && res);
    memset(res, 0, sizeof *res);
    int st = rr_replay_video_free(video, force, d); /* before anything is checked or hashed */
    if (st)
        return st;
    return rj_assemble(dir, 1, -1, video, vo, stop, res, d);
}

void rr_replay_release_fonts(void) { rr_video_release_fonts(); }
