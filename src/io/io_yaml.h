/* io_yaml.h - the one libfyaml set-up of src/io, shared by the scene loader (io_scene.c), sweep
 * files (io_sweep.c) and import maps (io_import.c): YAML files read as checked text, documents
 * built with libfyaml's messages collected (never printed), and the node helpers every reader
 * needs (line, kind, scalar text, null). Not public API. */
#ifndef RR_IO_YAML_H
#define RR_IO_YAML_H

#include <stddef.h>

#include "rollreplay/rr_common.h"
#include "rollreplay/rr_io.h"

struct fy_diag;
struct fy_document;
struct fy_node;
struct fy_parse_cfg;

/* Reads a YAML file as text for rr_yaml_build (rr_io.h): a missing file is RR_ENOTFOUND and an
 * unreadable one RR_EIO ("cannot open: <errno text>"), a directory RR_EIO (expected `what`, got "a
 * directory"), an empty file RR_EPARSE (expected "a YAML mapping", got "an empty file"); then
 * rr_text_load's checks (size, UTF-8: RR_EPARSE with line and column). Each names the file in d.
 * On RR_OK the caller frees *text. Nullable: len, d. */
int io_yaml_read(const char *path, const char *what, char **text, size_t *len, rr_diag *d);

/* Fills cfg for a parser whose messages are collected in the returned diagnostic object, never
 * printed (the caller destroys it with fy_diag_destroy after the parser or document). NULL when
 * out of memory. */
struct fy_diag *io_yaml_quiet(struct fy_parse_cfg *cfg);

/* RR_OK when the document's root is a mapping, else RR_EPARSE naming file, the root's line and
 * what it is in d. Nullable: fyd (an empty document), d. */
int io_yaml_root_mapping(struct fy_document *fyd, const char *file, rr_diag *d);

/* Line of a node (1-based): a scalar's own, else that of the first scalar inside; fallback when
 * there is none. Nullable: n. */
int io_yaml_line(struct fy_node *n, int fallback);
/* "a mapping", "a list", "a scalar", or "nothing" for NULL: the found part of messages. */
const char *io_yaml_kind(struct fy_node *n);
/* A scalar's text into buf (NUL-terminated). RR_OK, RR_EPARSE (not a scalar, or NULL) or
 * RR_ERANGE (longer than cap - 1; buf then holds nothing). */
int io_yaml_text(struct fy_node *n, char *buf, size_t cap);
/* 1 when the node is YAML's null: absent, or a plain scalar "", "~", "null", "Null", "NULL". */
int io_yaml_is_null(struct fy_node *n);

#endif
