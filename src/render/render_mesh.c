/* render_mesh.c - vehicle meshes through assimp (glTF 2.0, OBJ, STL and whatever else it reads):
 * the triangles, normals and material colours as the file holds them, with what the file says of
 * its axes and unit (render_mesh.h). Axes, placement, colour, normals and simplification are
 * render_mesh_prep.c's; render_mesh_child.c runs this in a child process with resource limits, as
 * mesh files are untrusted input. No GL here. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/metadata.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "render_assimp.h" /* after the assimp headers: calls go through the table */
#include "render_mesh.h"

void render_mesh_raw_free(mesh_raw *raw) {
    if (!raw)
        return;
    free(raw->vert);
    free(raw->has_normal);
    free(raw->has_colour);
    free(raw->index);
    memset(raw, 0, sizeof *raw);
}

/* linear base colour of a material: glTF base colour, else diffuse; 0 if it has neither (or is
 * assimp's stand-in material for files without one) */
static int material_colour(const struct aiMaterial *mat, float rgb[3]) {
    struct aiColor4D c;
    struct aiString name;
    if (!mat)
        return 0;
    /* the stand-ins importers make for faces without a material: assimp's DefaultMaterial
     * (OBJ, STL, ...) and glTF's unnamed default (white) */
    if (aiGetMaterialString(mat, AI_MATKEY_NAME, &name) != aiReturn_SUCCESS ||
        !strcmp(name.data, AI_DEFAULT_MATERIAL_NAME) || name.data[0] == '\0')
        return 0;
    if (aiGetMaterialColor(mat, AI_MATKEY_BASE_COLOR, &c) == aiReturn_SUCCESS ||
        aiGetMaterialColor(mat, AI_MATKEY_COLOR_DIFFUSE, &c) == aiReturn_SUCCESS) {
        rgb[0] = (float)c.r;
        rgb[1] = (float)c.g;
        rgb[2] = (float)c.b;
        return 1;
    }
    return 0;
}

/* a numeric metadata entry of the scene (FBX UpAxis, UnitScaleFactor, ...); 0 if absent */
static int meta_num(const struct aiScene *sc, const char *key, double *out) {
    const struct aiMetadata *md = sc->mMetaData;
    for (unsigned i = 0; md && i < md->mNumProperties; i++) {
        if (strcmp(md->mKeys[i].data, key) != 0 || !md->mValues[i].mData)
            continue;
        const void *p = md->mValues[i].mData;
        switch (md->mValues[i].mType) {
        case AI_INT32:
            *out = *(const int32_t *)p;
            return 1;
        case AI_UINT64:
            *out = (double)*(const uint64_t *)p;
            return 1;
        case AI_FLOAT:
            *out = *(const float *)p;
            return 1;
        case AI_DOUBLE:
            *out = *(const double *)p;
            return 1;
        default:
            return 0;
        }
    }
    return 0;
}

/* FBX / Collada axis metadata as an axis code (0..5), -1 if absent */
static int meta_axis(const struct aiScene *sc, const char *axis_key, const char *sign_key) {
    double axis = -1, sign = 1;
    if (!meta_num(sc, axis_key, &axis) || axis < 0 || axis > 2)
        return -1;
    (void)meta_num(sc, sign_key, &sign);
    return 2 * (int)axis + (sign < 0 ? 1 : 0);
}

int render_mesh_import_here(const char *path, const char *what, mesh_raw *raw, rr_diag *d) {
    memset(raw, 0, sizeof *raw);
    raw->meta_up = raw->meta_front = -1;
    if (!path || !*path || access(path, R_OK) != 0) {
        rr_diag_set(d, path, 0, what, "a readable mesh file", "no such file", NULL);
        return RR_ENOTFOUND;
    }
    int st = render_assimp_load(d); /* opens libassimp (once; the parent does before a fork) */
    if (st != RR_OK)
        return st;
    /* normals are not generated here: a mesh without them gets flat ones after placement. The
     * structure is validated before any other step (assimp runs it first): it turns importer
     * output that would crash PreTransformVertices (dangling node or mesh indices) into an
     * error. What no flag catches is render_mesh_child.c's. */
    const struct aiScene *sc =
        aiImportFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                               aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                               aiProcess_SortByPType);
    if (!sc) {
        rr_diag_set(d, path, 0, what, "a mesh file assimp can read", NULL, "%s",
                    aiGetErrorString());
        return RR_EPARSE;
    }
    raw->meta_up = meta_axis(sc, "UpAxis", "UpAxisSign");
    raw->meta_front = meta_axis(sc, "FrontAxis", "FrontAxisSign");
    double unit = 0;
    if (meta_num(sc, "UnitScaleFactor", &unit) && unit > 0)
        raw->meta_unit = 0.01 * unit; /* FBX: centimetres per file unit */
    /* count triangles */
    long nv = 0, nt = 0;
    for (unsigned i = 0; i < sc->mNumMeshes; i++) {
        const struct aiMesh *me = sc->mMeshes[i];
        long tris = 0;
        for (unsigned f = 0; f < me->mNumFaces; f++)
            tris += me->mFaces[f].mNumIndices == 3;
        if (tris == 0)
            continue;
        nv += me->mNumVertices;
        nt += tris;
    }
    if (nt == 0) {
        rr_diag_set(d, path, 0, what, "a mesh with triangles", "no triangles", NULL);
        aiReleaseImport(sc);
        return RR_EPARSE;
    }
    raw->vert = malloc((size_t)nv * 9 * sizeof(float));
    raw->has_normal = malloc((size_t)nv);
    raw->has_colour = malloc((size_t)nv);
    raw->index = malloc((size_t)nt * 3 * sizeof(unsigned));
    if (!raw->vert || !raw->has_normal || !raw->has_colour || !raw->index) {
        aiReleaseImport(sc);
        render_mesh_raw_free(raw);
        return RR_ENOMEM;
    }
    long v0 = 0, ti = 0;
    for (unsigned i = 0; i < sc->mNumMeshes; i++) {
        const struct aiMesh *me = sc->mMeshes[i];
        long tris = 0;
        for (unsigned f = 0; f < me->mNumFaces; f++)
            tris += me->mFaces[f].mNumIndices == 3;
        if (tris == 0)
            continue;
        float rgb[3] = {0.6f, 0.6f, 0.6f};
        int coloured = material_colour(
            me->mMaterialIndex < sc->mNumMaterials ? sc->mMaterials[me->mMaterialIndex] : NULL,
            rgb);
        for (unsigned k = 0; k < me->mNumVertices; k++) {
            float *o = raw->vert + (size_t)(v0 + k) * 9;
            const struct aiVector3D *p = &me->mVertices[k];
            o[0] = p->x;
            o[1] = p->y;
            o[2] = p->z;
            if (me->mNormals) {
                o[3] = me->mNormals[k].x;
                o[4] = me->mNormals[k].y;
                o[5] = me->mNormals[k].z;
            } else {
                o[3] = o[4] = o[5] = 0.0f;
            }
            o[6] = rgb[0];
            o[7] = rgb[1];
            o[8] = rgb[2];
            /* a zero or non-finite normal (STL files often write "facet normal 0 0 0") is
             * none at all */
            double nn = (double)o[3] * o[3] + (double)o[4] * o[4] + (double)o[5] * o[5];
            raw->has_normal[v0 + k] = me->mNormals != NULL && isfinite(nn) && nn > 1e-12;
            raw->has_colour[v0 + k] = (unsigned char)coloured;
        }
        for (unsigned f = 0; f < me->mNumFaces; f++) {
            const struct aiFace *fc = &me->mFaces[f];
            if (fc->mNumIndices != 3)
                continue;
            for (int a = 0; a < 3; a++)
                raw->index[ti * 3 + a] = (unsigned)(v0 + fc->mIndices[a]);
            ti++;
        }
        v0 += me->mNumVertices;
    }
    aiReleaseImport(sc);
    raw->nverts = nv;
    raw->ntris = nt;
    return RR_OK;
}
