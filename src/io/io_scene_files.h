/* io_scene_files.h - the input-file cache of rr_scene (rr_scene_files, rr_scene.h) as the scene
 * loader, the input hash and the summary writer use it; private to src/io. */
#ifndef RR_IO_SCENE_FILES_H
#define RR_IO_SCENE_FILES_H

#include <stddef.h>

#include "rollreplay/rr_scene.h"

/* Largest .tir file read: 4 MiB. */
#define IO_TIR_MAX_BYTES ((size_t)4 << 20)

/* Parses .tir text (n bytes, not modified) as rr_tir_load parses the file path names. */
int io_tir_parse_text(const char *path, const char *text, size_t n, rr_tyre_params *p, rr_diag *d);

/* The bytes of a YAML file as io_yaml_read reads and checks them, read once: *text (NUL-
 * terminated) belongs to the cache and lives as long as it. Errors as io_yaml_read (nothing is
 * cached then). */
int io_files_yaml(rr_scene_files *fc, const char *path, const char *what, const char **text,
                  size_t *len, rr_diag *d);
/* The .tir file at path, parsed once (rr_tir_load's checks and errors): a copy into p. */
int io_files_tir(rr_scene_files *fc, const char *path, rr_tyre_params *p, rr_diag *d);
/* What the scene loader made of a file read as source kind src (0..2): NULL until kept. The
 * pointer stays valid (and unchanged) until the cache is destroyed. */
const void *io_files_flat(rr_scene_files *fc, const char *path, int src);
/* Keeps blob as path's for src (freed with free_fn by rr_scene_files_destroy); when one is kept
 * already (another thread was first) blob is freed now. */
void io_files_flat_keep(rr_scene_files *fc, const char *path, int src, void *blob,
                        void (*free_fn)(void *));
/* SHA-256 of a file: of the bytes the cache read (or reads now, once); without a cache (fc
 * NULL) rr_file_sha256. */
int io_files_sha256(rr_scene_files *fc, const char *path, char hex[65], rr_diag *d);

#endif
