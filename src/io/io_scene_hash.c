/* io_scene_hash.c - the input hash of a loaded scene (rr_scene_input_hash): a canonical text of
 * the resolved scene, one "key=value" line per entry of the scene key table in table order, fed to
 * SHA-256 (nettle) together with the bytes of every file the simulation reads. Sweeps name their
 * cases by it (cases/<hash>/) and resume only what still hashes the same. */
#include <stdio.h>
#include <string.h>

#include <nettle/sha2.h>

#include "io_scene_files.h"
#include "io_scene_keys.h"
#include "rollreplay/rr_scene.h"

static void put(struct sha256_ctx *h, const char *s) {
    sha256_update(h, strlen(s), (const uint8_t *)s);
}

/* a file the simulation reads: its SHA-256 stands for it ("" when there is none) */
static int put_file(struct sha256_ctx *h, rr_scene_files *fc, const char *key, const char *path,
                    rr_diag *d) {
    char hex[65] = "";
    if (path[0]) {
        int st = io_files_sha256(fc, path, hex, d);
        if (st != RR_OK)
            return st;
    }
    char line[256];
    snprintf(line, sizeof line, "%s=sha256:%s\n", key, hex);
    put(h, line);
    return RR_OK;
}

int rr_scene_input_hash(const rr_scene *sc, const char *extra, char hex[65], rr_diag *d) {
    RR_ASSERT(sc && hex);
    hex[0] = '\0';
    struct sha256_ctx h;
    sha256_init(&h);
    char line[1400];
    snprintf(line, sizeof line, "rollreplay %s input hash v1\n", rr_version());
    put(&h, line);
    int nk = 0;
    const rr_scene_key *keys = rr_scene_keys(&nk);
    const char *base = (const char *)sc;
    for (int i = 0; i < nk; i++) {
        const rr_scene_key *k = &keys[i];
        const void *p = base + k->off;
        int st = RR_OK;
        switch (k->type) {
        case RR_KT_NUM:
            snprintf(line, sizeof line, "%s=%a\n", k->key, *(const double *)p);
            break;
        case RR_KT_NUM4: {
            const double *v = p;
            snprintf(line, sizeof line, "%s=%a,%a,%a,%a\n", k->key, v[0], v[1], v[2], v[3]);
            break;
        }
        case RR_KT_INT:
        case RR_KT_BOOL:
        case RR_KT_ENUM:
            snprintf(line, sizeof line, "%s=%d\n", k->key, *(const int *)p);
            break;
        case RR_KT_STR:
        case RR_KT_NAME:
        case RR_KT_STRENUM:
            snprintf(line, sizeof line, "%s=%s\n", k->key, (const char *)p);
            break;
        case RR_KT_PATH:
            /* the simulation's inputs by content; render assets by name (not read to simulate) */
            if (!strcmp(k->key, "vehicle.file") || !strcmp(k->key, "tyre.file") ||
                !strcmp(k->key, "tyre.rear_file") || !strcmp(k->key, "maneuver.table")) {
                st = put_file(&h, sc->files, k->key, (const char *)p, d);
                if (st != RR_OK)
                    return st;
                continue;
            }
            snprintf(line, sizeof line, "%s=%s\n", k->key, (const char *)p);
            break;
        case RR_KT_SIZE:
            snprintf(line, sizeof line, "%s=%dx%d\n", k->key, sc->render.width, sc->render.height);
            break;
        case RR_KT_SCALING:
            for (int j = 0; j < sc->n_tyre_overrides; j++) {
                snprintf(line, sizeof line, "tyre.scaling.%s=%a\n", sc->tyre_overrides[j].key,
                         sc->tyre_overrides[j].value);
                put(&h, line);
            }
            continue;
        }
        put(&h, line);
    }
    if (extra)
        put(&h, extra);
    unsigned char dig[SHA256_DIGEST_SIZE];
    sha256_digest(&h, sizeof dig, dig);
    rr_sha256_hex(dig, hex);
    return RR_OK;
}
