/* replay_grid.c - several runs side by side in one picture with one time base: every tile shows
 * its run at the same trajectory time (held at its last sample once it ends), one shared time
 * bar and a label per tile. Writes DIR/frames/frame_%06d.png, DIR/frames.csv (per tile: time,
 * roll, ay, RCF), DIR/grid.json and, with a video, the video (rr_video). One renderer and one HUD
 * at the tile size draw every tile: the camera is placed from each run's own view and handed over
 * as the renderer's fixed camera (rr_render_frame reads it at every frame), so tiles need no GL
 * context of their own; the path on the road and the inset view, which the renderer takes from
 * the view it was created with, are left out. The body mesh is scaled to the first run's
 * vehicle. PNG encoding and the ffmpeg pipe run on the frame sequence's writer thread. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <json-c/json.h>

#include "replay_internal.h"
#include "rollreplay/rr_hud.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_replay.h"

/* ---------------------------------------------------------------- one run */
typedef struct grid_run {
    char path[1100], sha[65], label[160];
    int label_default; /* the label is the scene name, not the caller's */
    rr_traj tr;
    int have_tr;
    rr_view view;
    int have_view;
    rr_image tile;
    rr_frame *frame;
} grid_run;

static int load_run(grid_run *g, const char *arg, const char *label, const rr_replay_opts *o,
                    const char **what, rr_diag *d) {
    struct stat sb;
    if (stat(arg, &sb) == 0 && S_ISDIR(sb.st_mode))
        snprintf(g->path, sizeof g->path, "%.1000s/trajectory.csv", arg);
    else
        snprintf(g->path, sizeof g->path, "%s", arg);
    int st = rr_traj_read(g->path, &g->tr, NULL, d);
    if (st) {
        *what = "cannot read the trajectory";
        return st;
    }
    g->have_tr = 1;
    if ((st = rr_file_sha256(g->path, g->sha, d))) {
        *what = "cannot hash the trajectory";
        return st;
    }
    unsigned char derived[RR_TRAJ_NCH];
    if ((st = rr_traj_derive_missing(&g->tr, 0.0, derived))) {
        rr_diag_set(d, g->path, 0, NULL, NULL, NULL, "%s", rr_strerror(st));
        return st;
    }
    if ((st = rr_view_init(&g->view, &g->tr, d)))
        return st;
    g->have_view = 1;
    if (label)
        snprintf(g->label, sizeof g->label, "%s", label);
    else if (g->view.veh.scene[0])
        snprintf(g->label, sizeof g->label, "%s", g->view.veh.scene); /* short: the scene */
    else
        snprintf(g->label, sizeof g->label, "%s", arg);
    g->label_default = !label && g->view.veh.scene[0];
    g->frame = malloc(sizeof *g->frame);
    if (!g->frame)
        return RR_ENOMEM;
    return rr_image_init(&g->tile, o->width, o->height);
}

static void free_run(grid_run *g) {
    rr_image_free(&g->tile);
    free(g->frame);
    if (g->have_view)
        rr_view_free(&g->view);
    if (g->have_tr)
        rr_traj_free(&g->tr);
}

/* ---------------------------------------------------------------- outputs */
typedef struct csv_job {
    const double *v; /* count x (1 + 5 n): t, then per tile t, phi, ay, rcf, state */
    long count;
    int n;
    double fps;
} csv_job;

static int write_csv(FILE *f, void *user) {
    const csv_job *c = user;
    fputs("frame,t_video_s,t_s", f);
    for (int k = 1; k <= c->n; k++)
        fprintf(f, ",tile%d_t_s,tile%d_phi_rad,tile%d_ay_mps2,tile%d_rcf_m2ps2,tile%d_state", k, k,
                k, k, k);
    fputc('\n', f);
    int stride = 1 + 5 * c->n;
    for (long j = 0; j < c->count; j++) {
        const double *r = c->v + (size_t)j * (size_t)stride;
        fprintf(f, "%ld,%.9g,%.9g", j, (double)j / c->fps, r[0]);
        for (int k = 0; k < c->n; k++) {
            const double *q = r + 1 + 5 * k;
            for (int m = 0; m < 4; m++) {
                if (isnan(q[m]))
                    fputs(",nan", f);
                else
                    fprintf(f, ",%.9g", q[m]);
            }
            fprintf(f, ",%s", rr_roll_state_name((int)q[4]));
        }
        fputc('\n', f);
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

static int write_json(FILE *f, void *user) {
    const char *s = json_object_to_json_string_ext(
        user, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED | JSON_C_TO_STRING_NOSLASHESCAPE);
    return fputs(s, f) < 0 || fputc('\n', f) == EOF ? RR_EIO : RR_OK;
}

#define FAIL(w)                                                                                    \
    do {                                                                                           \
        res->what = (w);                                                                           \
        goto done;                                                                                 \
    } while (0)

int rr_replay_grid(const char *const *run_paths, const char *const *labels_in, int n, int cols,
                   const char *outdir, const rr_replay_opts *o, rr_replay_grid_result *res,
                   rr_diag *d) {
    RR_ASSERT(run_paths && n > 0 && outdir && o && res);
    memset(res, 0, sizeof *res);
    grid_run *runs = calloc((size_t)n, sizeof *runs);
    rr_image *tiles = calloc((size_t)n, sizeof *tiles);
    const char **labels = calloc((size_t)n, sizeof *labels);
    rr_grid *grid = NULL;
    rr_renderer *r = NULL;
    rr_hud *hud = NULL;
    rr_replay_seq *seq = NULL;
    rr_camera cam; /* the renderer's fixed camera, placed per tile */
    memset(&cam, 0, sizeof cam);
    double *csv = NULL;
    json_object *root = NULL;
    int st = RR_ENOMEM;
    if (!runs || !tiles || !labels)
        goto done;
    if (cols < 1)
        cols = n <= 3 ? n : (int)ceil(sqrt((double)n));
    {
        const char *names[] = {"grid.json", "frames.csv", NULL};
        if ((st = rr_replay_outputs_free(outdir, o, names, d)))
            goto done;
    }
    for (int k = 0; k < n; k++) {
        if ((st = load_run(&runs[k], run_paths[k], labels_in ? labels_in[k] : NULL, o, &res->what,
                           d)))
            goto done;
        tiles[k] = runs[k].tile;
        labels[k] = runs[k].label;
    }
    /* default labels are the scene names; where two runs share one, the model tells them apart */
    for (int k = 0; k < n; k++) {
        int dup = 0;
        for (int j = 0; j < n; j++)
            dup |= j != k && runs[j].label_default && runs[k].label_default &&
                   !strcmp(runs[j].view.veh.scene, runs[k].view.veh.scene);
        const char *m = rr_view_model_label(runs[k].view.veh.model);
        if (dup && m) {
            char buf[sizeof runs[k].label];
            snprintf(buf, sizeof buf, "%.120s %s", runs[k].view.veh.scene, m);
            memcpy(runs[k].label, buf, sizeof buf);
        }
    }
    {
        rr_render_opts ro;
        rr_render_opts_default(&ro);
        ro.width = o->width;
        ro.height = o->height;
        ro.msaa = o->msaa;
        ro.backend = (rr_render_backend)o->backend;
        ro.shadows = o->shadows;
        ro.lod_px = o->lod_px;
        ro.camera = o->camera;
        ro.inset = 0;
        ro.draw_path = 0;
        ro.fixed_camera = &cam;
#ifdef RR_RENDER_HAVE_HUD
        if (o->hud && (st = rr_hud_create(&hud, o->width, o->height, d)))
            FAIL("HUD");
#endif
        if ((st = rr_renderer_create(&r, &ro, &runs[0].view, d)))
            FAIL("renderer");
    }
    /* one time base: the union of the spans (or the time range within it) */
    double t0 = runs[0].view.t0, t1 = runs[0].view.t1;
    for (int k = 1; k < n; k++) {
        t0 = fmin(t0, runs[k].view.t0);
        t1 = fmax(t1, runs[k].view.t1);
    }
    if (o->time_set) {
        double lo = fmax(o->t_start, t0), hi = fmin(o->t_end, t1);
        if (hi < lo) {
            rr_diag_set(d, NULL, 0, NULL, NULL, NULL,
                        "--time %g:%g lies outside the runs (%g..%g s)", o->t_start, o->t_end, t0,
                        t1);
            st = RR_ERANGE;
            FAIL("grid");
        }
        t0 = lo;
        t1 = hi;
    }
    /* shared scales: the largest |roll|, the RCF extremes and the largest static RCF of all runs,
     * so that the same value sits at the same height in every tile */
    double sc_phi = 0, sc_lo = INFINITY, sc_hi = -INFINITY;
    for (int k = 0; k < n; k++) {
        const rr_traj *tr = &runs[k].tr;
        for (int i = 0; i < tr->nrows; i++) {
            if (tr->present[RR_CH_phi] && isfinite(tr->col[RR_CH_phi][i]))
                sc_phi = fmax(sc_phi, fabs(tr->col[RR_CH_phi][i]));
            if (tr->present[RR_CH_rcf] && isfinite(tr->col[RR_CH_rcf][i])) {
                sc_lo = fmin(sc_lo, tr->col[RR_CH_rcf][i]);
                sc_hi = fmax(sc_hi, tr->col[RR_CH_rcf][i]);
            }
        }
        if (isfinite(runs[k].view.veh.rcf_static))
            sc_hi = fmax(sc_hi, runs[k].view.veh.rcf_static);
    }
    long count = rr_view_frame_count(t0, t1, o->fps, o->slowmo);
    rr_grid_layout gl;
    if ((st = rr_grid_layout_compute(n, cols, o->width, o->height, &gl)) ||
        (st = rr_grid_create(&grid, &gl)))
        FAIL("grid");
    res->count = count;
    res->width = gl.width;
    res->height = gl.height;
    if ((st = rr_replay_budget_check(o, gl.width, gl.height, count, d)))
        goto done;
    csv = calloc((size_t)count * (size_t)(1 + 5 * n), sizeof *csv);
    if (!csv) {
        st = RR_ENOMEM;
        goto done;
    }
    /* grid.json's content, known before the first frame: the journal's description (a resumed
     * grid must be the same grid: same runs, labels, sizes and times) */
    root = json_object_new_object();
    json_object_object_add(root, "format", json_object_new_int(1));
    json_object_object_add(root, "program", json_object_new_string("rollreplay"));
    json_object_object_add(root, "version", json_object_new_string(rr_version()));
    json_object_object_add(root, "frames",
                           o->png ? json_object_new_string("frames/frame_%06d.png") : NULL);
    json_object_object_add(root, "video", o->video ? json_object_new_string(o->video) : NULL);
    json_object_object_add(root, "fps", json_object_new_double(o->fps));
    json_object_object_add(root, "count", json_object_new_int64(count));
    json_object_object_add(root, "width", json_object_new_int(gl.width));
    json_object_object_add(root, "height", json_object_new_int(gl.height));
    json_object_object_add(root, "cols", json_object_new_int(gl.cols));
    json_object_object_add(root, "rows", json_object_new_int(gl.rows));
    json_object_object_add(root, "tile_width", json_object_new_int(o->width));
    json_object_object_add(root, "tile_height", json_object_new_int(o->height));
    json_object_object_add(root, "label_height", json_object_new_int(gl.label_h));
    json_object_object_add(root, "t_start", json_object_new_double(t0));
    json_object_object_add(root, "t_end", json_object_new_double(t1));
    json_object_object_add(root, "slowmo", json_object_new_double(o->slowmo));
    json_object *arr = json_object_new_array();
    for (int k = 0; k < n; k++) {
        json_object *jr = json_object_new_object();
        int x, y;
        rr_grid_tile_origin(&gl, k, &x, &y);
        json_object_object_add(jr, "trajectory", json_object_new_string(runs[k].path));
        json_object_object_add(jr, "trajectory_sha256", json_object_new_string(runs[k].sha));
        json_object_object_add(jr, "label", json_object_new_string(runs[k].label));
        json_object_object_add(jr, "scene", json_object_new_string(runs[k].view.veh.scene));
        json_object_object_add(jr, "model", json_object_new_string(runs[k].view.veh.model));
        json_object_object_add(jr, "x", json_object_new_int(x));
        json_object_object_add(jr, "y", json_object_new_int(y));
        json_object_array_add(arr, jr);
    }
    json_object_object_add(root, "runs", arr);
    json_object_object_add(
        root, "scales", json_object_new_string(o->independent_scales ? "independent" : "shared"));
    json_object_object_add(root, "msaa", json_object_new_int(o->msaa));
    json_object_object_add(root, "shadows", json_object_new_boolean(o->shadows));
    json_object_object_add(root, "lod_px", json_object_new_double(o->lod_px));
    json_object_object_add(root, "hud", json_object_new_boolean(o->hud));
    json_object_object_add(root, "camera", json_object_new_string(rr_camera_name(o->camera)));
    snprintf(res->json_path, sizeof res->json_path, "%.1080s/grid.json", outdir);
    rr_replay_seq_spec spec = {count, 0, count - 1,
                               json_object_to_json_string_ext(root, JSON_C_TO_STRING_PLAIN)};
    if ((st = rr_replay_seq_open(&seq, outdir, gl.width, gl.height, &spec, o, NULL, NULL, d)))
        FAIL(st == RR_EEXIST || st == RR_EINVAL ? NULL : "cannot write the frames");
    snprintf(res->frame_dir, sizeof res->frame_dir, "%s",
             o->png ? rr_replay_seq_frame_dir(seq) : outdir);
    res->reused = rr_replay_seq_reused(seq);
    res->redrawn = rr_replay_seq_redrawn(seq);
    if (o->png) {
        /* until the last frame: what is being drawn, not complete */
        json_object_object_add(root, "complete", json_object_new_boolean(0));
        json_object_object_add(root, "done", json_object_new_int64(rr_replay_seq_done(seq)));
        if ((st = rr_write_atomic(res->json_path, write_json, root, d)))
            FAIL("cannot write grid.json");
    }
    for (long j = 0; j < count; j++) {
        if (o->stop && *o->stop)
            break;
        double t = rr_replay_frame_time(t0, t1, o->fps, o->slowmo, j);
        double *row = csv + (size_t)j * (size_t)(1 + 5 * n);
        row[0] = t;
        const int keep = rr_replay_seq_have(seq, j);
        for (int k = 0; k < n; k++) {
            grid_run *g = &runs[k];
            rr_view_frame(&g->view, t, g->frame);
            if (keep) { /* recorded as drawn: only its frames.csv row is needed */
                double *q = row + 1 + 5 * k;
                q[0] = g->frame->t;
                q[1] = g->frame->phi;
                q[2] = g->frame->ay;
                q[3] = g->frame->rcf;
                q[4] = g->frame->state;
                continue;
            }
            rr_view_camera(&g->view, g->frame, o->camera, &cam);
            if ((st = rr_render_frame(r, g->frame, &g->tile, NULL)))
                FAIL("render");
#ifdef RR_RENDER_HAVE_HUD
            if (hud) {
                rr_hud_input in;
                rr_render_hud_input(r, &g->view, g->frame, NULL, &in);
                if (!o->independent_scales) {
                    in.scale_phi_max = sc_phi;
                    in.scale_rcf_lo = isfinite(sc_lo) ? sc_lo : NAN;
                    in.scale_rcf_hi = isfinite(sc_hi) ? sc_hi : NAN;
                }
                if ((st = rr_hud_draw(hud, &in, &g->tile)))
                    FAIL("HUD");
            }
#endif
            double *q = row + 1 + 5 * k;
            q[0] = g->frame->t;
            q[1] = g->frame->phi;
            q[2] = g->frame->ay;
            q[3] = g->frame->rcf;
            q[4] = g->frame->state;
        }
        if (keep) {
            if ((st = rr_replay_seq_keep(seq, j, d)))
                FAIL("cannot read a kept frame");
            continue;
        }
        rr_image *img = rr_replay_seq_acquire(seq);
        if ((st = rr_grid_compose(grid, tiles, labels, t, t0, t1, img)))
            FAIL("grid");
        if ((st = rr_replay_seq_submit(seq, j, d))) {
            if (o->stop && *o->stop)
                break; /* ffmpeg got the signal too */
            FAIL("cannot write a frame");
        }
    }
    rr_replay_seq_stats ss;
    memset(&ss, 0, sizeof ss);
    if (!(o->stop && *o->stop)) {
        st = rr_replay_seq_finish(seq, &ss, d);
        if (st && !(o->stop && *o->stop))
            FAIL("cannot write the frames");
        if (!st && o->stop && *o->stop && o->video)
            unlink(o->video); /* stopped while ffmpeg finished: the video goes with the rest */
    }
    if (o->stop && *o->stop) {
        /* interrupted: the frame being written is finished and recorded, ffmpeg stopped, this
         * process's temporaries removed; grid.json says how far it got */
        rr_replay_seq_stop(seq);
        res->done = rr_replay_seq_done(seq);
        res->interrupted = 1;
        if (o->png) {
            json_object_object_add(root, "done", json_object_new_int64(res->done));
            rr_write_atomic(res->json_path, write_json, root, NULL);
        }
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "interrupted after %ld/%ld frames", res->done,
                    count);
        st = RR_EINTERRUPTED;
        res->what = NULL;
        goto done;
    }
    res->done = rr_replay_seq_done(seq);
    res->wall_s = ss.wall_s;

    char path[1200];
    csv_job cj = {csv, count, n, o->fps};
    snprintf(path, sizeof path, "%.1100s/frames.csv", outdir);
    if ((st = rr_write_atomic(path, write_csv, &cj, d)))
        FAIL("cannot write frames.csv");
    json_object_object_add(root, "complete", json_object_new_boolean(1));
    json_object_object_add(root, "done", json_object_new_int64(count));
    if ((st = rr_write_atomic(res->json_path, write_json, root, d)))
        FAIL("cannot write grid.json");
    st = RR_OK;
done:
    rr_replay_seq_destroy(seq);
    rr_grid_destroy(grid);
    rr_renderer_destroy(r);
#ifdef RR_RENDER_HAVE_HUD
    rr_hud_destroy(hud);
#endif
    if (runs)
        for (int k = 0; k < n; k++)
            free_run(&runs[k]);
    free(runs);
    free(tiles);
    free(labels);
    free(csv);
    if (root)
        json_object_put(root);
    return st;
}
