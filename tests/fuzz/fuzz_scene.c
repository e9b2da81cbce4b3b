/* fuzz_scene.c - the scene loader with --set overrides (rr_scene_load): the input up to its
 * first NUL byte is the scene file (written as DIR/a/b/c/input.yaml, so the shipped scenes'
 * relative tyre and vehicle paths resolve), each NUL-separated piece after it one override
 * ("speed_kmh=80"), at most RR_SCENE_MAX_OVERRIDES. */
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "rollreplay/rr_scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    const uint8_t *nul = memchr(data, 0, size);
    size_t scene_n = nul ? (size_t)(nul - data) : size;
    const char *path = rr_fuzz_write("a/b/c", ".yaml", data, scene_n);
    char *rest = NULL;
    const char *ov[RR_SCENE_MAX_OVERRIDES];
    int n_ov = 0;
    if (nul) {
        size_t rn = size - scene_n - 1;
        rest = malloc(rn + 1);
        if (!rest)
            return 0;
        memcpy(rest, nul + 1, rn);
        rest[rn] = '\0';
        for (size_t i = 0; i <= rn && n_ov < RR_SCENE_MAX_OVERRIDES;) {
            ov[n_ov++] = rest + i;
            i += strlen(rest + i) + 1;
        }
    }
    rr_scene sc;
    rr_diag d;
    rr_diag_clear(&d);
    if (rr_scene_load(path, ov, n_ov, &sc, &d) == RR_OK)
        rr_scene_free(&sc);
    free(rest);
    return 0;
}
