/* render_assimp.h - the assimp C API entry points the mesh import calls (internal), through a
 * table. Nothing links libassimp: render_assimp_load() opens it (dlopen of RR_ASSIMP_SONAME) at
 * the first mesh import and resolves the functions below, so a command that imports no mesh --
 * simulate, sweep, figures, compare, --version -- never loads assimp (nor its C++ runtime, draco
 * and minizip). Include after the assimp headers: the #defines below turn the calls into calls
 * through the table. A function the import starts to use goes into RR_ASSIMP_FUNCS (and a
 * #define). */
#ifndef RR_RENDER_ASSIMP_H
#define RR_RENDER_ASSIMP_H

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/scene.h>

#include "rollreplay/rr_common.h"

/* X(return type, name without the ai prefix, parameter list) */
#define RR_ASSIMP_FUNCS(X)                                                                         \
    X(const struct aiScene *, ImportFile, (const char *, unsigned int))                            \
    X(void, ReleaseImport, (const struct aiScene *))                                               \
    X(const char *, GetErrorString, (void))                                                        \
    X(enum aiReturn, GetMaterialString,                                                            \
      (const struct aiMaterial *, const char *, unsigned int, unsigned int, struct aiString *))    \
    X(enum aiReturn, GetMaterialColor,                                                             \
      (const struct aiMaterial *, const char *, unsigned int, unsigned int, struct aiColor4D *))

typedef struct rr_assimp_api {
#define RR_ASSIMP_FIELD_(ret, name, params) ret(*name) params;
    RR_ASSIMP_FUNCS(RR_ASSIMP_FIELD_)
#undef RR_ASSIMP_FIELD_
} rr_assimp_api;

/* Opens libassimp and resolves the table (once per process, thread-safe); later calls return
 * at once. Returns RR_OK or RR_ENOTFOUND with the soname and dlerror's text in d. Nullable: d. */
int render_assimp_load(rr_diag *d);
/* the table, valid after render_assimp_load returned RR_OK */
extern const rr_assimp_api *rr_ai;

#define aiImportFile (rr_ai->ImportFile)
#define aiReleaseImport (rr_ai->ReleaseImport)
#define aiGetErrorString (rr_ai->GetErrorString)
#define aiGetMaterialString (rr_ai->GetMaterialString)
#define aiGetMaterialColor (rr_ai->GetMaterialColor)

#endif
