/* io_scene_keys.h - the one table of scene keys (private to rr_io): name, type, where it goes,
 * range, unit, default and description. It drives the scene parser, --set overrides, the
 * unknown-key errors and docs/scene-format.md (rr_scene_doc_write). */
#ifndef RR_IO_SCENE_KEYS_H
#define RR_IO_SCENE_KEYS_H

#include <stddef.h>

#include "rollreplay/rr_scene.h"

typedef enum rr_ktype {
    RR_KT_NUM,     /* double, stored as value * scale */
    RR_KT_INT,     /* int */
    RR_KT_BOOL,    /* int 0/1 from true/false */
    RR_KT_STR,     /* char[size] */
    RR_KT_NAME,    /* char[size], [A-Za-z0-9_./-], no "..", no leading "/" */
    RR_KT_PATH,    /* char[size], resolved against the scene's directory */
    RR_KT_ENUM,    /* int (or enum) from a list of names */
    RR_KT_STRENUM, /* char[size] from a list of names ("none" stores "") */
    RR_KT_NUM4,    /* double[4] from a number or a list of 4 numbers */
    RR_KT_SIZE,    /* "WxH" into render.width / render.height */
    RR_KT_SCALING  /* tyre.scaling.<NAME>: a number per Magic Formula coefficient */
} rr_ktype;

typedef struct rr_kenum {
    const char *name;
    int value;
} rr_kenum;

/* range flags */
#define RR_KR_NONE 0u
#define RR_KR_GT 1u /* value > lo */
#define RR_KR_GE 2u /* value >= lo */
#define RR_KR_LE 4u /* value <= hi */
#define RR_KR_LT 8u /* value < hi */

typedef struct rr_scene_key {
    const char *key; /* full dotted path, e.g. "vehicle.ks_scale" */
    rr_ktype type;
    size_t off;     /* offsetof(rr_scene, ...) */
    size_t size;    /* string buffer size */
    double scale;   /* SI = value * scale (deg -> rad, km/h -> m/s); 0 means 1 */
    unsigned range; /* RR_KR_* */
    double lo, hi;
    const rr_kenum *enums; /* NULL-terminated list for ENUM / STRENUM */
    const char *unit;      /* unit of the value as written in the file ("" = none) */
    const char *deflt;     /* default as written in the file (documentation; checked by a test) */
    const char *doc;
} rr_scene_key;

/* The table and its length. */
const rr_scene_key *rr_scene_keys(int *n);
/* Sections (mappings) that hold keys, in document order. */
const char *const *rr_scene_sections(int *n);

#endif
