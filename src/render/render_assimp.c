/* render_assimp.c - libassimp opened on demand (render_assimp.h): dlopen at the first mesh
 * import, the C API entry points resolved with dlsym into one table that never changes after.
 * Measured here (issue 11): linking assimp made every command map libassimp, libstdc++, draco
 * and minizip and run their static initialisers at start-up, also those that draw nothing. */
#include <dlfcn.h>
#include <pthread.h>
#include <stddef.h>

#include "render_assimp.h"

#ifndef RR_ASSIMP_SONAME
#define RR_ASSIMP_SONAME "libassimp.so.5"
#endif

static rr_assimp_api api;
const rr_assimp_api *rr_ai = &api;
static pthread_mutex_t mu = PTHREAD_MUTEX_INITIALIZER;
static int loaded; /* 1 once api is complete (under mu) */

int render_assimp_load(rr_diag *d) {
    int st = RR_OK;
    pthread_mutex_lock(&mu);
    if (!loaded) {
        void *h = dlopen(RR_ASSIMP_SONAME, RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            const char *e = dlerror();
            rr_diag_set(d, NULL, 0, RR_ASSIMP_SONAME, "the assimp library installed",
                        "not loadable", "%s", e ? e : "dlopen failed");
            st = RR_ENOTFOUND;
        } else {
            rr_assimp_api a;
            const char *missing = NULL;
            /* POSIX: a dlsym result may be converted to a function pointer */
#define RR_ASSIMP_RESOLVE_(ret, name, params)                                                      \
    if (!(*(void **)(&a.name) = dlsym(h, "ai" #name)) && !missing)                                 \
        missing = "ai" #name;
            RR_ASSIMP_FUNCS(RR_ASSIMP_RESOLVE_)
#undef RR_ASSIMP_RESOLVE_
            if (missing) {
                rr_diag_set(d, NULL, 0, RR_ASSIMP_SONAME, "the assimp C API", "missing", "%s",
                            missing);
                st = RR_ENOTFOUND;
            } else {
                api = a;
                loaded = 1;
            }
        }
    }
    pthread_mutex_unlock(&mu);
    return st;
}
