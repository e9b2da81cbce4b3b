/* io_scene_files.c - rr_scene_files: the files scenes read, each read, checked and hashed once
 * and, for .tir files, parsed once (rr_scene.h). A list of entries keyed by path under one mutex;
 * an entry's bytes, hash and tyre never change once set, so the pointers handed out stay valid
 * until rr_scene_files_destroy. A file that fails to read or parse leaves no entry: the next load
 * reads it again and reports the same error. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <nettle/sha2.h>

#include "io_scene_files.h"
#include "io_yaml.h"
#include "rollreplay/rr_parse.h"

typedef struct fentry {
    char *path;
    char *text; /* NULL until read (an entry made for its hash only has none) */
    size_t len;
    char sha[65]; /* "" until known */
    rr_tyre_params *tyre;
    void *flat[3]; /* the scene loader's flattened assignments per source kind */
    void (*flat_free[3])(void *);
    struct fentry *next;
} fentry;

struct rr_scene_files {
    pthread_mutex_t lock;
    fentry *head;
};

rr_scene_files *rr_scene_files_create(void) {
    rr_scene_files *fc = calloc(1, sizeof *fc);
    if (fc && pthread_mutex_init(&fc->lock, NULL) != 0) {
        free(fc);
        fc = NULL;
    }
    return fc;
}

void rr_scene_files_destroy(rr_scene_files *fc) {
    if (!fc)
        return;
    for (fentry *e = fc->head, *n; e; e = n) {
        n = e->next;
        free(e->path);
        free(e->text);
        free(e->tyre);
        for (int k = 0; k < 3; k++)
            if (e->flat[k])
                e->flat_free[k](e->flat[k]);
        free(e);
    }
    pthread_mutex_destroy(&fc->lock);
    free(fc);
}

/* the entry of path, made when there is none (NULL: out of memory); under the lock */
static fentry *entry(rr_scene_files *fc, const char *path) {
    for (fentry *e = fc->head; e; e = e->next)
        if (!strcmp(e->path, path))
            return e;
    fentry *e = calloc(1, sizeof *e);
    if (!e || !(e->path = strdup(path))) {
        free(e);
        return NULL;
    }
    e->next = fc->head;
    fc->head = e;
    return e;
}

static void sha_hex(const char *text, size_t len, char hex[65]) {
    struct sha256_ctx h;
    sha256_init(&h);
    sha256_update(&h, len, (const uint8_t *)text);
    unsigned char dig[SHA256_DIGEST_SIZE];
    sha256_digest(&h, sizeof dig, dig);
    rr_sha256_hex(dig, hex);
}

/* keeps text (read from path) as e's bytes; the hash is of these bytes */
static void keep_text(fentry *e, char *text, size_t len) {
    e->text = text;
    e->len = len;
    sha_hex(text, len, e->sha);
}

int io_files_yaml(rr_scene_files *fc, const char *path, const char *what, const char **text,
                  size_t *len, rr_diag *d) {
    pthread_mutex_lock(&fc->lock);
    fentry *e = entry(fc, path);
    int st = e ? RR_OK : RR_ENOMEM;
    if (st == RR_OK && !e->text) {
        char *t = NULL;
        size_t n = 0;
        st = io_yaml_read(path, what, &t, &n, d);
        if (st == RR_OK)
            keep_text(e, t, n);
    }
    if (st == RR_OK) {
        *text = e->text;
        *len = e->len;
    }
    pthread_mutex_unlock(&fc->lock);
    return st;
}

int io_files_tir(rr_scene_files *fc, const char *path, rr_tyre_params *p, rr_diag *d) {
    rr_diag_clear(d);
    pthread_mutex_lock(&fc->lock);
    fentry *e = entry(fc, path);
    int st = e ? RR_OK : RR_ENOMEM;
    if (st == RR_OK && !e->tyre) {
        if (!e->text) {
            char *t = NULL;
            size_t n = 0;
            st = rr_text_load(path, IO_TIR_MAX_BYTES, &t, &n, d);
            if (st == RR_ENOTFOUND)
                st = RR_EIO; /* as rr_tir_load */
            if (st == RR_OK)
                keep_text(e, t, n);
        }
        rr_tyre_params *tp = st == RR_OK ? malloc(sizeof *tp) : NULL;
        if (st == RR_OK && !tp)
            st = RR_ENOMEM;
        if (st == RR_OK && (st = io_tir_parse_text(path, e->text, e->len, tp, d)) == RR_OK)
            e->tyre = tp;
        else
            free(tp);
    }
    if (st == RR_OK)
        *p = *e->tyre;
    else
        memset(p, 0, sizeof *p);
    pthread_mutex_unlock(&fc->lock);
    return st;
}

const void *io_files_flat(rr_scene_files *fc, const char *path, int src) {
    if (src < 0 || src > 2)
        return NULL;
    pthread_mutex_lock(&fc->lock);
    const void *f = NULL;
    for (fentry *e = fc->head; e && !f; e = e->next)
        if (!strcmp(e->path, path))
            f = e->flat[src];
    pthread_mutex_unlock(&fc->lock);
    return f;
}

void io_files_flat_keep(rr_scene_files *fc, const char *path, int src, void *blob,
                        void (*free_fn)(void *)) {
    pthread_mutex_lock(&fc->lock);
    fentry *e = src >= 0 && src <= 2 ? entry(fc, path) : NULL;
    if (e && !e->flat[src] && e->text) {
        e->flat[src] = blob;
        e->flat_free[src] = free_fn;
        blob = NULL;
    }
    pthread_mutex_unlock(&fc->lock);
    if (blob)
        free_fn(blob);
}

int io_files_sha256(rr_scene_files *fc, const char *path, char hex[65], rr_diag *d) {
    if (!fc)
        return rr_file_sha256(path, hex, d);
    pthread_mutex_lock(&fc->lock);
    fentry *e = entry(fc, path);
    int st = e ? RR_OK : RR_ENOMEM;
    if (st == RR_OK && !e->sha[0])
        st = rr_file_sha256(path, e->sha, d);
    if (st == RR_OK)
        memcpy(hex, e->sha, 65);
    else
        hex[0] = '\0';
    pthread_mutex_unlock(&fc->lock);
    return st;
}
