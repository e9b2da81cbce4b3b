/* cli_common.c - error printing and terminal progress shared by the commands. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "rollreplay/rr_budget.h"
#include "rollreplay/rr_parse.h"

void rr_cli_error(const char *what, int status, const rr_diag *d) {
    char buf[2048] = "";
    if (d)
        rr_diag_format(d, buf, sizeof buf);
    if (buf[0])
        fprintf(stderr, "rollreplay: %s%s%s\n", what ? what : "", what ? ": " : "", buf);
    else
        fprintf(stderr, "rollreplay: %s%s%s\n", what ? what : "", what ? ": " : "",
                rr_strerror(status));
}

void rr_cli_progress_start(rr_cli_progress *p, const char *label, const char *unit, double total) {
    memset(p, 0, sizeof *p);
    snprintf(p->label, sizeof p->label, "%s", label);
    snprintf(p->unit, sizeof p->unit, "%s", unit);
    p->total = total > 0 ? total : 1;
    p->t_start = p->t_last_print = rr_clock_s();
    p->is_tty = isatty(fileno(stderr));
    p->last_decile = -1;
    p->active = 1;
    /* what the command printed on stdout so far comes first in a combined log */
    fflush(stdout);
}

static void print_bar(rr_cli_progress *p, double done, int final) {
    double now = rr_clock_s(), el = now - p->t_start;
    double frac = done / p->total;
    if (frac > 1)
        frac = 1;
    double rate = el > 0 ? done / el : 0;
    double eta = rate > 0 ? (p->total - done) / rate : 0;
    if (p->is_tty) {
        char bar[31];
        int fill = (int)(frac * 30 + 0.5);
        for (int i = 0; i < 30; i++)
            bar[i] = i < fill ? '#' : '-';
        bar[30] = '\0';
        fprintf(stderr, "\r%s [%s] %5.1f%%  %.1f %s/s  ETA %4.0fs ", p->label, bar, 100 * frac,
                rate, p->unit, final ? 0.0 : eta);
        if (final)
            fputc('\n', stderr);
    } else {
        if (final)
            fprintf(stderr, "%s: 100%% (%.6g/%.6g %s, %.1f %s/s, %.1fs elapsed)\n", p->label, done,
                    p->total, p->unit, rate, p->unit, el);
        else
            fprintf(stderr, "%s: %.0f%% (%.6g/%.6g %s, %.1f %s/s, %.1fs elapsed, ETA %.0fs)\n",
                    p->label, 100 * frac, done, p->total, p->unit, rate, p->unit, el, eta);
    }
    fflush(stderr);
    p->t_last_print = now;
}

void rr_cli_progress_update(rr_cli_progress *p, double done) {
    if (!p->active)
        return;
    if (p->is_tty) {
        if (rr_clock_s() - p->t_last_print >= 0.1)
            print_bar(p, done, 0);
    } else {
        /* plain lines only for work that takes a while: a log is not a progress bar */
        int dec = (int)(10.0 * done / p->total);
        if (rr_clock_s() - p->t_start < 1.0)
            return;
        if (dec > p->last_decile && dec < 10) {
            p->last_decile = dec;
            print_bar(p, done, 0);
        }
    }
}

void rr_cli_progress_finish(rr_cli_progress *p, double done) {
    if (!p->active)
        return;
    if (p->is_tty || p->last_decile >= 0)
        print_bar(p, done, 1);
    p->active = 0;
}

int rr_cli_time_range(const char *s, double *ta, double *tb) {
    char buf[128];
    if (snprintf(buf, sizeof buf, "%s", s) >= (int)sizeof buf)
        return RR_EPARSE;
    char *colon = strchr(buf, ':');
    if (!colon)
        return RR_EPARSE;
    *colon = '\0';
    double a, b;
    int st = rr_parse_double(buf, -DBL_MAX, DBL_MAX, &a);
    if (st == RR_OK)
        st = rr_parse_double(colon + 1, -DBL_MAX, DBL_MAX, &b);
    if (st == RR_OK && !(b >= a))
        st = RR_ERANGE;
    if (st == RR_OK) {
        *ta = a;
        *tb = b;
    }
    return st;
}

int rr_cli_bad_value(const char *cmd, const char *opt, const char *val, const char *expected) {
    fprintf(stderr, "rollreplay: %s%s%s: expected %s, got '%s'\n", cmd ? cmd : "", cmd ? ": " : "",
            opt, expected, val ? val : "");
    return 2;
}

int rr_cli_budget_option(int argc, char **argv, int *i, unsigned which, rr_budget *b) {
    const char *o = argv[*i];
    int id = -1;
    for (int k = 0; k < RR_LIMIT_COUNT; k++)
        if (!strcmp(o, rr_limit_get((rr_limit_id)k)->option))
            id = k;
    if (id < 0 || !((1u << id) & which))
        return -1;
    const rr_limit *l = rr_limit_get((rr_limit_id)id);
    if (*i + 1 >= argc)
        return rr_cli_bad_value(NULL, o, NULL, "a value");
    const char *v = argv[++*i];
    if (rr_budget_set(b, (rr_limit_id)id, v) != RR_OK)
        return rr_cli_bad_value(NULL, o, v, l->expected);
    return 0;
}

void rr_cli_budget_usage(FILE *f, unsigned which) {
    for (int k = 0; k < RR_LIMIT_COUNT; k++) {
        if (!((1u << k) & which))
            continue;
        const rr_limit *l = rr_limit_get((rr_limit_id)k);
        char head[40];
        snprintf(head, sizeof head, "%s %s", l->option, l->arg);
        fprintf(f, "  %-19s ", head);
        /* the help's lines, the continuations indented; the default after the last */
        const char *p = l->help;
        const char *nl;
        while ((nl = strchr(p, '\n'))) {
            fprintf(f, "%.*s\n%22s", (int)(nl - p), p, "");
            p = nl + 1;
        }
        fprintf(f, "%s%s(default %s)\n", p, *p ? " " : "", l->def_arg);
    }
}

/* ---------------------------------------------------------------- signals */
volatile sig_atomic_t rr_cli_stop;

static void on_stop_signal(int sig) { rr_cli_stop = sig; }

void rr_cli_catch_signals(void) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART; /* writes and waits go on; the loop looks at the flag */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int rr_cli_stop_status(void) { return rr_cli_stop == SIGTERM ? 143 : 130; }

void rr_cli_resume_hint(const char *cmd, int argc, char **argv, char *buf, size_t n) {
    snprintf(buf, n, "rollreplay %s", cmd);
    for (int i = 1; i < argc; i++) {
        const char *w = argv[i];
        if (!strcmp(w, "--force") || !strcmp(w, "--resume"))
            continue;
        size_t k = strlen(buf);
        if (strpbrk(w, " \t'\"$\\*?") || !*w)
            snprintf(buf + k, n - k, " '%s'", w);
        else
            snprintf(buf + k, n - k, " %s", w);
    }
    size_t k = strlen(buf);
    snprintf(buf + k, n - k, " --resume");
}
