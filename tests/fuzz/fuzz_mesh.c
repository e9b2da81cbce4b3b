/* fuzz_mesh.c - the mesh import path (rr_mesh_load: assimp in the limited child process, the
 * reply's checks, axes guess, simplification to the budget, flat normals, placement). The first
 * byte picks the file extension (assimp chooses its importer by it), the rest is the file.
 * The import runs in the child as in the product, so a crash inside assimp is contained and
 * reported, not a fuzzer finding; what is found is in our code. With RR_FUZZ_MESH_IN_PROCESS=1
 * in the environment under libFuzzer the import runs in this process instead (hunting assimp
 * crashes to keep as regression files: the regress driver always runs them through the child). */
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "rollreplay/rr_render.h"
#include "rollreplay/rr_view.h"

static const char *const exts[] = {".obj",  ".stl", ".ply", ".off", ".gltf", ".glb", ".raw",
                                   ".ogex", ".3ds", ".dae", ".fbx", ".x",    ".ac",  ".nff",
                                   ".smd",  ".md2", ".ase", ".lwo", ".ms3d", ".3mf"};
static int in_process;

int LLVMFuzzerInitialize(int *argc, char ***argv) {
    (void)argc;
    (void)argv;
    const char *e = getenv("RR_FUZZ_MESH_IN_PROCESS");
    in_process = e && !strcmp(e, "1");
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size < 1)
        return 0;
    const char *ext = exts[data[0] % (sizeof exts / sizeof exts[0])];
    const char *path = rr_fuzz_write("", ext, data + 1, size - 1);
    rr_view_vehicle vv;
    memset(&vv, 0, sizeof vv);
    vv.a = 1.253;
    vv.b = 1.508;
    vv.tf = vv.tr = 0.76;
    vv.tyre_radius = 0.3135;
    vv.body_length = 1.62 * (vv.a + vv.b);
    vv.ground_clearance = 0.14;
    rr_mesh_opts mo;
    rr_mesh_opts_default(&mo);
    mo.max_triangles = 200; /* small budget: the simplifier runs on small inputs too */
    mo.import_mem_mib = 512;
    mo.import_cpu_s = 5;
    mo.import_in_process = in_process;
    for (int role = 0; role < 2; role++) {
        rr_mesh m;
        rr_diag d;
        rr_diag_clear(&d);
        if (rr_mesh_load(&m, path, role ? RR_MESH_WHEEL : RR_MESH_BODY, &vv, &mo, NULL, &d) ==
            RR_OK)
            rr_mesh_free(&m);
    }
    return 0;
}
