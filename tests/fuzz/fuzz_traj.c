/* fuzz_traj.c - the trajectory CSV reader: rr_traj_read (the project's own files) and
 * rr_traj_import with the reader's sniffing (delimiter, units row) and no map, as render reads
 * another tool's file. */
#include "fuzz_util.h"
#include "rollreplay/rr_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    const char *path = rr_fuzz_write("", ".csv", data, size);
    rr_traj tr;
    rr_diag d;
    unsigned char missing[RR_TRAJ_NCH];
    rr_diag_clear(&d);
    if (rr_traj_read(path, &tr, missing, &d) == RR_OK)
        rr_traj_free(&tr);
    rr_import_map m;
    rr_import_map_init(&m);
    rr_import_report rep;
    rr_diag_clear(&d);
    if (rr_traj_import(path, &m, &tr, &rep, &d) == RR_OK)
        rr_traj_free(&tr);
    return 0;
}
