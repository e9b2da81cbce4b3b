/* cmd_frames.c - "rollreplay frames DIR --check | --video FILE": argument parsing only. The
 * check and the assembly of a frames directory rendered in parts (--frames, --shard, --slurm)
 * is rr_replay_frames_check (rr_replay.h). */
#ifdef RR_HAVE_REPLAY
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "rollreplay/rr_replay.h"

static void usage(FILE *f) {
    fprintf(f, "usage: rollreplay frames DIR --check [--video FILE [--crf N] [--codec C] "
               "[--preset P] [--force]] [--quiet]\n\n"
               "Checks a frames directory of rollreplay render / run (DIR/frames/, DIR/journal/):\n"
               "every frame index once, each in a finished part, none still being drawn, every\n"
               "frame's size and SHA-256 as its record says. Then writes DIR/frames.csv and\n"
               "DIR/frames.json (\"complete\": true): shards merged give the same bytes as one\n"
               "process. Exit 0: complete; 2: incomplete or damaged (the reason is printed).\n"
               "  --check             check and assemble (the default)\n"
               "  --video FILE        also encode the frames into FILE (.mp4, .webm, .gif);\n"
               "                      an existing FILE is refused before any check\n"
               "  --force             overwrite an existing --video FILE\n"
               "  --crf N             video quality (default 20; lower is better)\n"
               "  --codec NAME        ffmpeg encoder (default libx264 / libvpx-vp9 / gif)\n"
               "  --preset NAME       x264 preset (default veryfast)\n"
               "  --quiet             no summary line\n");
}

int cmd_frames(int argc, char **argv) {
    const char *dir = NULL, *video = NULL;
    int quiet = 0, force = 0;
    rr_video_opts vo;
    rr_video_opts_default(&vo);
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(o, "--check")) {
            /* the default */
        } else if (!strcmp(o, "--video") || !strcmp(o, "--crf") || !strcmp(o, "--codec") ||
                   !strcmp(o, "--preset")) {
            if (!v)
                return rr_cli_bad_value("frames", o, NULL, "a value");
            i++;
            rr_video_format f;
            if (!strcmp(o, "--video")) {
                if (rr_video_format_from_path(v, &f))
                    return rr_cli_bad_value("frames", o, v,
                                            "a file name ending in .mp4, .webm or .gif");
                video = v;
            } else if (!strcmp(o, "--crf")) {
                if (rr_parse_int(v, 0, 63, &vo.crf) != RR_OK)
                    return rr_cli_bad_value("frames", o, v, "an integer 0..63");
            } else if (!strcmp(o, "--codec")) {
                vo.codec = v;
            } else {
                vo.preset = v;
            }
        } else if (!strcmp(o, "--quiet")) {
            quiet = 1;
        } else if (!strcmp(o, "--force")) {
            force = 1;
        } else if (o[0] == '-' && o[1]) {
            fprintf(stderr, "rollreplay: frames: unknown option '%s'\n", o);
            usage(stderr);
            return 2;
        } else if (!dir) {
            dir = o;
        } else {
            fprintf(stderr, "rollreplay: frames: unexpected argument '%s'\n", o);
            return 2;
        }
    }
    if (!dir) {
        usage(stderr);
        return 2;
    }
    rr_cli_catch_signals();
    rr_replay_check_result res;
    rr_diag d;
    rr_diag_clear(&d);
    int st = rr_replay_frames_check(dir, video, &vo, force, &rr_cli_stop, &res, &d);
    if (st == RR_EINTERRUPTED) {
        fprintf(stderr, "rollreplay: frames: interrupted; nothing was written\n");
        return rr_cli_stop_status();
    }
    if (st) {
        rr_cli_error("frames", st, &d);
        return 2;
    }
    if (!quiet) {
        printf("%ld frames complete (%d part%s, every SHA-256 as recorded, %.2f s): %s, %s\n",
               res.count, res.parts, res.parts == 1 ? "" : "s", res.verify_s, res.json_path,
               res.csv_path);
        if (video)
            printf("video %s (%.2f s)\n", video, res.video_s);
    }
    return 0;
}
#else
typedef int rr_cmd_frames_unused; /* ISO C: a translation unit is not empty */
#endif
