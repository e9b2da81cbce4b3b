/* test_safe_write.c - the one safe-write helper (rr_wfile_*, rr_write_atomic_ex): temp names that
 * cannot be guessed or hijacked by a planted symlink, no-replace commits that lose no race,
 * streaming through a descriptor another process writes, errno text on failure. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rollreplay/rr_io.h"
#include "rr_test.h"

static char dir[512];

static const char *at(const char *name) {
    static char buf[4][768];
    static int k = 0;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static int write_text(FILE *f, void *user) {
    return fputs((const char *)user, f) >= 0 ? RR_OK : RR_EIO;
}

static char *slurp(const char *p) {
    static char buf[4096];
    FILE *f = fopen(p, "rb");
    if (!f)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static int entries(void) {
    DIR *dp = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (dp && (e = readdir(dp)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    if (dp)
        closedir(dp);
    return n;
}

/* the old helper wrote "<path>.tmp.<pid>" with fopen("wb"), following a symlink planted there */
static void test_planted_symlink(void) {
    char victim[800];
    snprintf(victim, sizeof victim, "%s", at("victim.txt"));
    FILE *f = fopen(victim, "w");
    fputs("precious\n", f);
    fclose(f);
    char planted[900];
    snprintf(planted, sizeof planted, "%s.tmp.%ld", at("out.txt"), (long)getpid());
    RR_CHECK(symlink(victim, planted) == 0);
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_write_atomic(at("out.txt"), write_text, "new\n", &d) == RR_OK);
    RR_CHECK(!strcmp(slurp(victim), "precious\n"));
    RR_CHECK(!strcmp(slurp(at("out.txt")), "new\n"));
    unlink(planted);
    /* a symlink at the target itself is replaced, its target left alone */
    RR_CHECK(symlink(victim, at("link.txt")) == 0);
    RR_CHECK(rr_write_atomic(at("link.txt"), write_text, "x\n", &d) == RR_OK);
    struct stat sb;
    RR_CHECK(lstat(at("link.txt"), &sb) == 0 && S_ISREG(sb.st_mode));
    RR_CHECK(!strcmp(slurp(victim), "precious\n"));
    unlink(at("link.txt"));
    unlink(at("out.txt"));
    unlink(victim);
    RR_CHECK(entries() == 0);
}

static void test_temp_names(void) {
    rr_wfile a, b;
    RR_CHECK(rr_wfile_open(&a, at("same.txt"), 0, NULL) == RR_OK);
    RR_CHECK(rr_wfile_open(&b, at("same.txt"), 0, NULL) == RR_OK);
    /* random, different each time, hidden, in the target's directory, never the pid pattern */
    RR_CHECK(strcmp(a.tmp, b.tmp) != 0);
    RR_CHECK(!strncmp(a.tmp, at(".same.txt."), strlen(at(".same.txt."))));
    RR_CHECK(strstr(a.tmp, ".tmp.") == NULL);
    /* the name says whose it is (a later run removes a dead writer's leftovers) */
    {
        char name[256];
        long pid = 0;
        const char *base = strrchr(a.tmp, '/') + 1;
        RR_CHECK(rr_wfile_temp_parse(base, name, sizeof name, &pid) == 1);
        RR_CHECK(!strcmp(name, "same.txt") && pid == (long)getpid());
        RR_CHECK(rr_wfile_temp_parse(".a.b.12.0123456789abcdef.tmp", name, sizeof name, &pid) &&
                 !strcmp(name, "a.b") && pid == 12);
        RR_CHECK(!rr_wfile_temp_parse("same.txt", name, sizeof name, &pid));
        RR_CHECK(!rr_wfile_temp_parse(".x.0123456789abcdef.tmp", name, sizeof name, &pid));
        RR_CHECK(!rr_wfile_temp_parse(".x.12.0123456789ABCDEF.tmp", name, sizeof name, &pid));
        RR_CHECK(!rr_wfile_temp_parse("..12.0123456789abcdef.tmp", name, sizeof name, &pid));
        RR_CHECK(!rr_wfile_temp_parse("x.tmp.12", name, sizeof name, &pid));
    }
    struct stat sb;
    RR_CHECK(lstat(a.tmp, &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_nlink == 1);
    fputs("a", a.f);
    fputs("b", b.f);
    RR_CHECK(rr_wfile_commit(&a, NULL) == RR_OK);
    RR_CHECK(!strcmp(slurp(at("same.txt")), "a"));
    rr_wfile_abort(&b);
    RR_CHECK(!strcmp(slurp(at("same.txt")), "a"));
    unlink(at("same.txt"));
    RR_CHECK(entries() == 0);
    /* a missing directory names the path and the errno text */
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_wfile_open(&a, at("nodir/x.txt"), 0, &d) == RR_ENOTFOUND);
    RR_CHECK_MSG(strstr(d.msg, "No such file or directory") != NULL, "%s", d.msg);
    RR_CHECK(a.f == NULL);
}

static void test_noreplace(void) {
    rr_diag d;
    rr_diag_clear(&d);
    char p[800];
    snprintf(p, sizeof p, "%s", at("keep.txt"));
    RR_CHECK(rr_write_atomic_ex(p, RR_WRITE_NOREPLACE, write_text, "one", &d) == RR_OK);
    rr_diag_clear(&d);
    RR_CHECK(rr_write_atomic_ex(p, RR_WRITE_NOREPLACE, write_text, "two", &d) == RR_EEXIST);
    RR_CHECK_MSG(strstr(d.msg, "--force") != NULL, "%s", d.msg);
    RR_CHECK(!strcmp(slurp(p), "one"));
    /* a target that appears while we write is not overwritten either */
    unlink(p);
    rr_wfile w;
    RR_CHECK(rr_wfile_open(&w, p, RR_WRITE_NOREPLACE, NULL) == RR_OK);
    fputs("late", w.f);
    FILE *f = fopen(p, "w");
    fputs("first", f);
    fclose(f);
    RR_CHECK(rr_wfile_commit(&w, &d) == RR_EEXIST);
    RR_CHECK(!strcmp(slurp(p), "first"));
    unlink(p);
    RR_CHECK(entries() == 0);
}

/* the streaming variant: another process writes the descriptor (as ffmpeg does) */
static void test_stream_child(void) {
    rr_wfile w;
    RR_CHECK(rr_wfile_open(&w, at("child.bin"), 0, NULL) == RR_OK);
    pid_t pid = fork();
    if (pid == 0) {
        const char msg[] = "from the child\n";
        _exit(write(w.fd, msg, sizeof msg - 1) == (ssize_t)(sizeof msg - 1) ? 0 : 1);
    }
    int ws = 0;
    RR_CHECK(pid > 0 && waitpid(pid, &ws, 0) == pid && WIFEXITED(ws) && !WEXITSTATUS(ws));
    RR_CHECK(access(at("child.bin"), F_OK) != 0); /* nothing at the target until commit */
    RR_CHECK(rr_wfile_commit(&w, NULL) == RR_OK);
    RR_CHECK(!strcmp(slurp(at("child.bin")), "from the child\n"));
    unlink(at("child.bin"));
    RR_CHECK(entries() == 0);
}

/* a failed write says why with the errno text */
static void test_errno_text(void) {
    if (access("/dev/full", W_OK) != 0)
        return;
    rr_wfile w;
    RR_CHECK(rr_wfile_open(&w, at("full.txt"), 0, NULL) == RR_OK);
    /* point the stream at /dev/full: the fsync path must report ENOSPC */
    int full = open("/dev/full", O_WRONLY);
    RR_CHECK(full >= 0 && dup2(full, w.fd) == w.fd);
    close(full);
    for (int i = 0; i < 100000; i++)
        fputs("0123456789", w.f);
    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_wfile_commit(&w, &d) == RR_EIO);
    RR_CHECK_MSG(strstr(d.msg, "No space left on device") != NULL, "%s", d.msg);
    RR_CHECK(access(at("full.txt"), F_OK) != 0);
    RR_CHECK(entries() == 0);
}

/* a directory written as a whole (compare's report): a hidden random name that the temp parser
 * reads back; nothing planted at a guessable name is followed, reused or removed; an existing
 * directory is replaced in one step only when asked; a symbolic link in the way is replaced,
 * its target untouched; no temp is left behind */
static void put(const char *path, const char *text) {
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static void test_tempdir(void) {
    char rep[800], tmp[1100], name[512];
    snprintf(rep, sizeof rep, "%s", at("report"));
    /* what the old code used: "report.tmp.<pid>" (removed recursively, then created) and
     * "report.old.<pid>"; plant a directory with a file in one and a symlink in the other */
    char old_tmp[900], old_old[900], keep[1000];
    snprintf(old_tmp, sizeof old_tmp, "%s.tmp.%ld", rep, (long)getpid());
    snprintf(old_old, sizeof old_old, "%s.old.%ld", rep, (long)getpid());
    RR_CHECK(mkdir(old_tmp, 0777) == 0);
    snprintf(keep, sizeof keep, "%s/keep.txt", old_tmp);
    put(keep, "mine\n");
    RR_CHECK(mkdir(at("victim"), 0777) == 0);
    put(at("victim/precious.txt"), "precious\n");
    RR_CHECK(symlink("victim", old_old) == 0);

    rr_diag d;
    rr_diag_clear(&d);
    RR_CHECK(rr_tempdir_make(rep, tmp, sizeof tmp, &d) == RR_OK);
    const char *b = strrchr(tmp, '/') + 1;
    long pid = 0;
    RR_CHECK(rr_wfile_temp_parse(b, name, sizeof name, &pid) == 1 && !strcmp(name, "report") &&
             pid == (long)getpid());
    struct stat sb;
    RR_CHECK(lstat(tmp, &sb) == 0 && S_ISDIR(sb.st_mode));
    char f1[1200];
    snprintf(f1, sizeof f1, "%s/report.json", tmp);
    put(f1, "one\n");
    RR_CHECK(rr_tempdir_commit(tmp, rep, RR_WRITE_NOREPLACE, &d) == RR_OK);
    RR_CHECK(!strcmp(slurp(at("report/report.json")), "one\n"));

    /* a second report: refused without replace (temp removed), swapped in with it */
    char tmp2[1100];
    RR_CHECK(rr_tempdir_make(rep, tmp2, sizeof tmp2, &d) == RR_OK);
    RR_CHECK(strcmp(tmp, tmp2) != 0);
    snprintf(f1, sizeof f1, "%s/report.json", tmp2);
    put(f1, "two\n");
    rr_diag_clear(&d);
    RR_CHECK(rr_tempdir_commit(tmp2, rep, RR_WRITE_NOREPLACE, &d) == RR_EEXIST);
    RR_CHECK_MSG(strstr(d.msg, "--force") != NULL, "%s", d.msg);
    RR_CHECK(access(tmp2, F_OK) != 0);
    RR_CHECK(!strcmp(slurp(at("report/report.json")), "one\n"));
    RR_CHECK(rr_tempdir_make(rep, tmp2, sizeof tmp2, &d) == RR_OK);
    snprintf(f1, sizeof f1, "%s/report.json", tmp2);
    put(f1, "two\n");
    RR_CHECK(rr_tempdir_commit(tmp2, rep, RR_WRITE_REPLACE, &d) == RR_OK);
    RR_CHECK(!strcmp(slurp(at("report/report.json")), "two\n"));

    /* a symlink at the report's name: replaced by the new directory, its target untouched */
    char lnk[800];
    snprintf(lnk, sizeof lnk, "%s", at("linked"));
    RR_CHECK(symlink("victim", lnk) == 0);
    RR_CHECK(rr_tempdir_make(lnk, tmp2, sizeof tmp2, &d) == RR_OK);
    RR_CHECK(rr_tempdir_commit(tmp2, lnk, RR_WRITE_NOREPLACE, &d) == RR_EEXIST);
    RR_CHECK(rr_tempdir_make(lnk, tmp2, sizeof tmp2, &d) == RR_OK);
    RR_CHECK(rr_tempdir_commit(tmp2, lnk, RR_WRITE_REPLACE, &d) == RR_OK);
    RR_CHECK(lstat(lnk, &sb) == 0 && S_ISDIR(sb.st_mode));
    RR_CHECK(!strcmp(slurp(at("victim/precious.txt")), "precious\n"));

    /* the planted entries are as they were, and no temp is left */
    RR_CHECK(!strcmp(slurp(keep), "mine\n"));
    RR_CHECK(lstat(old_old, &sb) == 0 && S_ISLNK(sb.st_mode));
    DIR *dp = opendir(dir);
    struct dirent *e;
    int temps = 0;
    while (dp && (e = readdir(dp)))
        temps += rr_wfile_temp_parse(e->d_name, name, sizeof name, &pid);
    if (dp)
        closedir(dp);
    RR_CHECK(temps == 0);
    /* a temp removed as a tree, without following a link inside it */
    RR_CHECK(rr_tempdir_make(rep, tmp2, sizeof tmp2, &d) == RR_OK);
    snprintf(f1, sizeof f1, "%s/v", tmp2);
    RR_CHECK(symlink("../victim", f1) == 0);
    rr_tempdir_remove(tmp2);
    RR_CHECK(access(tmp2, F_OK) != 0);
    RR_CHECK(!strcmp(slurp(at("victim/precious.txt")), "precious\n"));
    /* tidy up for the next test's entries() count */
    rr_tempdir_remove(rep);
    rr_tempdir_remove(lnk);
    rr_tempdir_remove(old_tmp);
    rr_tempdir_remove(at("victim"));
    unlink(old_old);
    RR_CHECK(entries() == 0);
}

int main(void) {
    const char *base = getenv("RR_BUILD_DIR");
    snprintf(dir, sizeof dir, "%s/test_safe_write.%ld", base ? base : "/tmp", (long)getpid());
    if (rr_mkdirs(dir, NULL) != RR_OK)
        return EXIT_FAILURE;
    RR_RUN(test_planted_symlink);
    RR_RUN(test_temp_names);
    RR_RUN(test_noreplace);
    RR_RUN(test_stream_child);
    RR_RUN(test_errno_text);
    RR_RUN(test_tempdir);
    if (!rr_test_failures)
        rmdir(dir);
    return RR_TEST_RESULT();
}
