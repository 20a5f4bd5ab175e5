/* sq_config.h: INI configuration (libinih) with typed, validated getters.
 *
 * Usage: sq_config_load() reads a file; --set overrides go through sq_config_set();
 * each module's loader then asks for its keys with the typed getters, which record
 * every problem (wrong type, out of range, missing) instead of stopping at the first;
 * sq_config_finish() adds unknown sections and keys (with a "did you mean") and
 * returns SQ_ERR_INPUT with all messages in the context's error detail. */
#ifndef SQ_CONFIG_H
#define SQ_CONFIG_H

#include <math.h>
#include "sq_core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sq_config sq_config;

/* Read an INI file.  Syntax errors are fatal (SQ_ERR_INPUT, "file:line: ..."). */
sq_status sq_config_load(sq_ctx *ctx, const char *path, sq_config **out);
/* Parse INI text held in memory; `name` is used in messages in place of a file name. */
sq_status sq_config_parse_string(sq_ctx *ctx, const char *name, const char *text, sq_config **out);
/* An empty configuration (all values then come from --set or defaults). */
sq_config *sq_config_create_empty(const char *name);
void sq_config_free(sq_config *cfg);

/* Override "section.key=value" (the CLI's --set).  The section may hold spaces
 * ("load hammer.radius=0.1").  Returns SQ_ERR_USAGE when the text has no '.' or '='. */
sq_status sq_config_set(sq_ctx *ctx, sq_config *cfg, const char *assignment);

/* Name of the file (or "--set") for messages. */
const char *sq_config_path(const sq_config *cfg);
/* Directory of the config file, for resolving relative file names in values ("" = cwd). */
const char *sq_config_dir(const sq_config *cfg);

/* Sections "TYPE NAME" (e.g. [load hammer]) of one type, in file order.
 * Calling these marks the sections as known. */
size_t sq_config_count(sq_config *cfg, const char *type);
/* Full section name ("load hammer") of the i-th section of that type, or NULL. */
const char *sq_config_section(sq_config *cfg, const char *type, size_t i);
/* The NAME part of a "TYPE NAME" section. */
const char *sq_config_section_label(const char *section);
/* Whether a section exists; marks it as known. */
int sq_config_has_section(sq_config *cfg, const char *section);
/* Mark a section as known even if no key of it is read (for optional sections). */
void sq_config_accept_section(sq_config *cfg, const char *section);

/* Range of a real value.  lo/hi of -INFINITY/INFINITY mean unbounded.
 * `unit` appears in messages ("m", "Pa", "" when dimensionless). */
typedef struct {
    int required;      /* 1: missing key is an error; 0: *out = def when missing */
    double def;        /* default when not required */
    double lo, hi;     /* accepted range */
    int lo_open;       /* 1: value must be > lo (else >= lo) */
    int hi_open;       /* 1: value must be < hi (else <= hi) */
    const char *unit;  /* unit for messages */
} sq_real_spec;

/* Getters return 1 when the key is present and valid, 0 when absent (default
 * stored) and -1 on a problem (recorded; *out holds the default). */
int sq_config_real(sq_config *cfg, const char *section, const char *key, double *out,
                   sq_real_spec spec);
int sq_config_int(sq_config *cfg, const char *section, const char *key, long *out,
                  int required, long def, long lo, long hi);
/* One of `choices` (NULL-terminated); *out is its index. */
int sq_config_choice(sq_config *cfg, const char *section, const char *key, int *out,
                     int required, int def, const char *const *choices);
int sq_config_bool(sq_config *cfg, const char *section, const char *key, int *out,
                   int required, int def);
/* Raw string value (owned by cfg); *out = def when absent. */
int sq_config_string(sq_config *cfg, const char *section, const char *key, const char **out,
                     int required, const char *def);

/* Line of a key's value (0 for --set or when absent), and of a section header. */
int sq_config_line(const sq_config *cfg, const char *section, const char *key);
/* Record a problem found by a module's own check ("inner_radius must be < outer_radius");
 * printed as "file:line: message" with the line of section.key. */
void sq_config_problem(sq_config *cfg, const char *section, const char *key, const char *fmt,
                       ...) __attribute__((format(printf, 4, 5)));

/* Number of problems recorded so far. */
size_t sq_config_problem_count(const sq_config *cfg);
/* Report unknown sections and keys, then return SQ_OK when no problem was recorded,
 * else SQ_ERR_INPUT with every problem (one per line) in the context's error detail. */
sq_status sq_config_finish(sq_ctx *ctx, sq_config *cfg);

/* Common ranges. */
#define SQ_POSITIVE(unit_) ((sq_real_spec){1, 0, 0, INFINITY, 1, 0, unit_})
#define SQ_POSITIVE_OR(def_, unit_) ((sq_real_spec){0, def_, 0, INFINITY, 1, 0, unit_})
#define SQ_NONNEGATIVE_OR(def_, unit_) ((sq_real_spec){0, def_, 0, INFINITY, 0, 0, unit_})
#define SQ_ANY_OR(def_, unit_) ((sq_real_spec){0, def_, -INFINITY, INFINITY, 0, 0, unit_})
#define SQ_ANY(unit_) ((sq_real_spec){1, 0, -INFINITY, INFINITY, 0, 0, unit_})

#ifdef __cplusplus
}
#endif
#endif
