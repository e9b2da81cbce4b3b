/* replay_slurm.c - a render spread over a Slurm cluster: an sbatch array of N frame shards
 * (each `rollreplay ... --shard $SLURM_ARRAY_TASK_ID/N --resume`: a task that is run again
 * continues where it stopped) and an assemble job that runs after every shard succeeded
 * (`rollreplay frames DIR --check`, with the video when asked for). The scripts go to
 * DIR/slurm/; submitting runs sbatch (Debian package slurm-wlm) twice, the second with
 * --dependency=afterok on the array. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "replay_internal.h"
#include "rollreplay/rr_io.h"
#include "rollreplay/rr_replay.h"

extern char **environ;

/* a word for sh, single-quoted where it needs to be */
static void put_word(FILE *f, const char *w) {
    if (*w && !strpbrk(w, " \t\n'\"\\$`*?[]{}();&|<>~#!")) {
        fputs(w, f);
        return;
    }
    fputc('\'', f);
    for (const char *p = w; *p; p++) {
        if (*p == '\'')
            fputs("'\\''", f);
        else
            fputc(*p, f);
    }
    fputc('\'', f);
}

typedef struct script {
    const rr_replay_slurm *s;
    int which; /* 0 render array, 1 assemble */
    char cwd[PATH_MAX], logdir[1200];
} script;

static int write_script(FILE *f, void *user) {
    const script *sc = user;
    const rr_replay_slurm *s = sc->s;
    fputs("#!/bin/sh\n", f);
    if (sc->which == 0) {
        fprintf(f, "# rollreplay: frame shards of %s (one task per shard)\n", s->outdir);
        fprintf(f, "#SBATCH --job-name=rollreplay-frames\n#SBATCH --array=0-%d\n", s->n - 1);
        fprintf(f, "#SBATCH --output=%s/shard_%%a.log\n", sc->logdir);
    } else {
        fprintf(f, "# rollreplay: check the frames of %s, write frames.json%s\n", s->outdir,
                s->video ? " and the video" : "");
        fprintf(f, "#SBATCH --job-name=rollreplay-assemble\n");
        fprintf(f, "#SBATCH --output=%s/assemble.log\n", sc->logdir);
    }
    if (s->partition && s->partition[0])
        fprintf(f, "#SBATCH --partition=%s\n", s->partition);
    if (s->time_limit && s->time_limit[0])
        fprintf(f, "#SBATCH --time=%s\n", s->time_limit);
    fputs("#SBATCH --ntasks=1\n#SBATCH --chdir=", f);
    put_word(f, sc->cwd);
    fputs("\nexec", f);
    if (sc->which == 0) {
        for (int i = 0; i < s->argc; i++) {
            fputc(' ', f);
            put_word(f, s->argv[i]);
        }
        fprintf(f, " --shard \"$SLURM_ARRAY_TASK_ID/%d\" --resume --quiet\n", s->n);
    } else {
        fputc(' ', f);
        put_word(f, s->argv[0]);
        fputs(" frames ", f);
        put_word(f, s->outdir);
        fputs(" --check", f);
        if (s->video) {
            fputs(" --video ", f);
            put_word(f, s->video);
            if (s->force)
                fputs(" --force", f);
            for (int i = 0; i < s->n_video_args; i++) {
                fputc(' ', f);
                put_word(f, s->video_args[i]);
            }
        }
        fputc('\n', f);
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

int rr_replay_slurm_write(const rr_replay_slurm *s, rr_replay_slurm_result *res, rr_diag *d) {
    RR_ASSERT(s && s->outdir && s->argv && s->argc > 0 && res);
    memset(res, 0, sizeof *res);
    if (s->n < 1 || s->n > 10000) {
        rr_diag_set(d, NULL, 0, "--slurm", "1..10000 shards", NULL, NULL);
        return RR_EINVAL;
    }
    /* one line of #SBATCH each: no newline or shell-active text may get into the script */
    const char *words[2] = {s->partition, s->time_limit},
               *keys[2] = {"--partition", "--time-limit"};
    for (int k = 0; k < 2; k++)
        if (words[k] && (!words[k][0] || strpbrk(words[k], " \t\n\r'\"\\$`;&|<>"))) {
            rr_diag_set(d, NULL, 0, keys[k],
                        k ? "a Slurm time (e.g. 00:30:00)" : "a partition name", words[k], NULL);
            return RR_EINVAL;
        }
    int st = rr_replay_video_free(s->video, s->force, d); /* not after every shard ran */
    if (st)
        return st;
    script sc;
    memset(&sc, 0, sizeof sc);
    sc.s = s;
    if (!getcwd(sc.cwd, sizeof sc.cwd)) {
        rr_diag_set(d, NULL, 0, NULL, NULL, NULL, "cannot read the working directory: %s",
                    strerror(errno));
        return RR_EIO;
    }
    snprintf(sc.logdir, sizeof sc.logdir, "%.1000s/slurm", s->outdir);
    st = rr_mkdirs(sc.logdir, d);
    if (st)
        return st;
    snprintf(res->array_script, sizeof res->array_script, "%.1050s/frames.sbatch", sc.logdir);
    snprintf(res->assemble_script, sizeof res->assemble_script, "%.1050s/assemble.sbatch",
             sc.logdir);
    sc.which = 0;
    if ((st = rr_write_atomic(res->array_script, write_script, &sc, d)))
        return st;
    sc.which = 1;
    if ((st = rr_write_atomic(res->assemble_script, write_script, &sc, d)))
        return st;
    chmod(res->array_script, 0755);
    chmod(res->assemble_script, 0755);
    return RR_OK;
}

/* runs sbatch --parsable with args; the job id (before any ';cluster') into id */
static int sbatch(const char *const *args, char *id, size_t n, rr_diag *d) {
    int out[2];
    if (pipe(out) != 0)
        return RR_EIO;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    pid_t pid;
    const char *argv[16];
    int k = 0;
    argv[k++] = "sbatch";
    argv[k++] = "--parsable";
    for (int i = 0; args[i] && k < 15; i++)
        argv[k++] = args[i];
    argv[k] = NULL;
    int e = posix_spawnp(&pid, "sbatch", &fa, NULL, (char *const *)argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(out[1]);
    if (e) {
        close(out[0]);
        rr_diag_set(d, NULL, 0, "sbatch", "the sbatch program", "not found",
                    "cannot run sbatch: %s (install the Debian package slurm-wlm, or submit "
                    "the scripts yourself)",
                    strerror(e));
        return e == ENOENT ? RR_ENOTFOUND : RR_EIO;
    }
    char buf[256];
    ssize_t got = 0, r;
    while ((r = read(out[0], buf + got, sizeof buf - 1 - (size_t)got)) > 0)
        got += r;
    close(out[0]);
    buf[got > 0 ? got : 0] = '\0';
    int ws = 0;
    while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
        ;
    buf[strcspn(buf, ";\n")] = '\0';
    if (!WIFEXITED(ws) || WEXITSTATUS(ws) != 0 || !buf[0]) {
        rr_diag_set(d, NULL, 0, "sbatch", NULL, NULL, "sbatch %s failed (exit %d)",
                    args[0] ? args[0] : "", WIFEXITED(ws) ? WEXITSTATUS(ws) : -1);
        return RR_EIO;
    }
    snprintf(id, n, "%.60s", buf);
    return RR_OK;
}

int rr_replay_slurm_submit(rr_replay_slurm_result *res, rr_diag *d) {
    RR_ASSERT(res);
    const char *a1[] = {res->array_script, NULL};
    int st = sbatch(a1, res->array_job, sizeof res->array_job, d);
    if (st)
        return st;
    char dep[128];
    snprintf(dep, sizeof dep, "--dependency=afterok:%s", res->array_job);
    const char *a2[] = {dep, res->assemble_script, NULL};
    return sbatch(a2, res->assemble_job, sizeof res->assemble_job, d);
}
