/* sweep_slurm.c - a sweep as Slurm jobs: DIR/slurm/sweep.sbatch, a job array whose task i runs
 * this sweep's shard i of N with --resume (so a retried or requeued task only finishes what is
 * missing), and DIR/slurm/merge.sbatch, which writes results.csv; rr_sweep_submit_slurm submits
 * them with sbatch (the merge after the array: --dependency=afterok). Slurm does the scheduling,
 * retries and node placement; rollreplay only makes the work shardable, resumable and mergeable.
 * Paths in the scripts are absolute and single-quoted for the shell. */
/* realpath is XSI */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <limits.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_sweep.h"
#include "sweep_internal.h"

extern char **environ;

/* absolute form of path (the file need not exist: its directory must) */
static int absolute(const char *path, char *out, size_t n, rr_diag *d) {
    char dir[PATH_MAX], real[PATH_MAX];
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    if (slash)
        snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    else
        snprintf(dir, sizeof dir, ".");
    if (!realpath(dir, real)) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "cannot resolve: %s", strerror(errno));
        return RR_EIO;
    }
    int w =
        !strcmp(real, "/") ? snprintf(out, n, "/%s", base) : snprintf(out, n, "%s/%s", real, base);
    if (w < 0 || (size_t)w >= n) {
        rr_diag_set(d, path, 0, NULL, NULL, NULL, "path too long");
        return RR_EINVAL;
    }
    return RR_OK;
}

/* 'text' for the shell: ' becomes '\'' */
static void quoted(FILE *f, const char *s) {
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'')
            fputs("'\\''", f);
        else
            fputc(*s, f);
    }
    fputc('\'', f);
}

typedef struct script {
    const rr_sweep *sw;
    const rr_sweep_slurm_opts *o;
    char exe[PATH_MAX], sweep[PATH_MAX], dir[PATH_MAX], cwd[PATH_MAX];
    int merge;
} script;

static const char *keep_name(rr_sweep_keep k) {
    return k == RR_SWEEP_KEEP_TRAJECTORIES ? "trajectories"
           : k == RR_SWEEP_KEEP_FAILED     ? "failed"
                                           : "none";
}

static int write_script(FILE *f, void *user) {
    const script *s = user;
    const rr_sweep_slurm_opts *o = s->o;
    fprintf(f, "#!/bin/bash\n");
    fprintf(f, "# written by rollreplay sweep --slurm: %s of sweep %s (%d cases)\n",
            s->merge ? "the merge job" : "the job array", s->sw->spec->name, s->sw->ncases);
    fprintf(f, "#SBATCH --job-name=rr-%s-%s\n", s->merge ? "merge" : "sweep", s->sw->spec->name);
    if (s->merge) {
        fprintf(f, "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n");
        fprintf(f, "#SBATCH --output=%s/slurm/merge_%%j.out\n", s->dir);
    } else {
        fprintf(f, "#SBATCH --array=0-%d\n", o->ntasks - 1);
        fprintf(f, "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=%d\n", o->cpus_per_task);
        fprintf(f, "#SBATCH --output=%s/slurm/sweep_%%A_%%a.out\n", s->dir);
    }
    fprintf(f, "#SBATCH --chdir=%s\n", s->cwd);
    if (o->partition && o->partition[0])
        fprintf(f, "#SBATCH --partition=%s\n", o->partition);
    if (o->time_limit && o->time_limit[0])
        fprintf(f, "#SBATCH --time=%s\n", o->time_limit);
    fprintf(f, "set -euo pipefail\n");
    fputs("exec ", f);
    quoted(f, s->exe);
    if (s->merge) {
        fputs(" sweep merge ", f);
        quoted(f, s->dir);
        fputc('\n', f);
    } else {
        fputs(" sweep ", f);
        quoted(f, s->sweep);
        fputs(" -o ", f);
        quoted(f, s->dir);
        fprintf(f, " --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --keep %s", keep_name(o->keep));
        rr_budget def;
        rr_budget_default(&def);
        if (o->budget && o->budget->max_samples != def.max_samples)
            fprintf(f, " --max-samples %ld", o->budget->max_samples);
        if (o->budget && o->budget->max_memory != def.max_memory)
            fprintf(f, " --max-memory %.17g", o->budget->max_memory);
        fputs(" \\\n", f);
        fputs("    --shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\" --resume --quiet\n", f);
    }
    return ferror(f) ? RR_EIO : RR_OK;
}

int rr_sweep_write_slurm(const rr_sweep *sw, const rr_sweep_slurm_opts *o, rr_diag *d) {
    RR_ASSERT(sw && o && o->exe && o->sweep_path && o->dir && o->ntasks >= 1);
    script *s = calloc(1, sizeof *s);
    if (!s)
        return RR_ENOMEM;
    s->sw = sw;
    s->o = o;
    char sub[PATH_MAX + 8], path[PATH_MAX + 32];
    int st = rr_mkdirs(o->dir, d);
    if (!st && !realpath(o->dir, s->dir)) {
        rr_diag_set(d, o->dir, 0, NULL, NULL, NULL, "cannot resolve: %s", strerror(errno));
        st = RR_EIO;
    }
    if (!st)
        st = absolute(o->exe, s->exe, sizeof s->exe, d);
    if (!st)
        st = absolute(o->sweep_path, s->sweep, sizeof s->sweep, d);
    if (!st && !getcwd(s->cwd, sizeof s->cwd)) {
        rr_diag_set(d, ".", 0, NULL, NULL, NULL, "getcwd: %s", strerror(errno));
        st = RR_EIO;
    }
    if (!st) {
        snprintf(sub, sizeof sub, "%s/slurm", s->dir);
        st = rr_mkdirs(sub, d);
    }
    if (!st) {
        snprintf(path, sizeof path, "%s/sweep.sbatch", sub);
        st = rr_write_atomic(path, write_script, s, d);
    }
    if (!st) {
        s->merge = 1;
        snprintf(path, sizeof path, "%s/merge.sbatch", sub);
        st = rr_write_atomic(path, write_script, s, d);
    }
    free(s);
    return st;
}

/* runs sbatch --parsable [--dependency=...] FILE; the job id (before any ';cluster') into id */
static int sbatch(const char *file, const char *dependency, char *id, size_t n, rr_diag *d) {
    int out[2];
    if (pipe(out) != 0) {
        rr_diag_set(d, file, 0, NULL, NULL, NULL, "pipe: %s", strerror(errno));
        return RR_EIO;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_adddup2(&fa, out[1], 2);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    char dep[128];
    char *argv[5];
    int a = 0;
    argv[a++] = "sbatch";
    argv[a++] = "--parsable";
    if (dependency) {
        snprintf(dep, sizeof dep, "--dependency=afterok:%s", dependency);
        argv[a++] = dep;
    }
    argv[a++] = (char *)file;
    argv[a] = NULL;
    pid_t pid;
    int rc = posix_spawnp(&pid, "sbatch", &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(out[1]);
    if (rc != 0) {
        close(out[0]);
        rr_diag_set(d, file, 0, NULL, NULL, NULL, "cannot run sbatch: %s", strerror(rc));
        return RR_EIO;
    }
    char buf[2048];
    size_t len = 0;
    ssize_t got;
    while ((got = read(out[0], buf + len, sizeof buf - 1 - len)) > 0 && len < sizeof buf - 1)
        len += (size_t)got;
    close(out[0]);
    buf[len] = '\0';
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    while (len && (buf[len - 1] == '\n' || buf[len - 1] == '\r'))
        buf[--len] = '\0';
    size_t idlen = strspn(buf, "0123456789");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || idlen == 0 ||
        (buf[idlen] && buf[idlen] != ';')) {
        rr_diag_set(d, file, 0, NULL, NULL, NULL, "sbatch failed: %s", len ? buf : "(no output)");
        return RR_EIO;
    }
    snprintf(id, n, "%.*s", (int)idlen, buf);
    return RR_OK;
}

int rr_sweep_submit_slurm(const char *dir, char *array_id, size_t na, char *merge_id, size_t nm,
                          rr_diag *d) {
    RR_ASSERT(dir && array_id && merge_id);
    char path[PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/slurm/sweep.sbatch", dir);
    int st = sbatch(path, NULL, array_id, na, d);
    if (st)
        return st;
    snprintf(path, sizeof path, "%s/slurm/merge.sbatch", dir);
    return sbatch(path, array_id, merge_id, nm, d);
}
