/* sq_io.h: output files that appear whole or not at all, CSV tables, directories. */
#ifndef SQ_IO_H
#define SQ_IO_H

#include <stdio.h>
#include "sq_core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A file written under a temporary name in the same directory and renamed into
 * place by sq_output_commit; sq_output_abort (or a failed commit) removes it. */
typedef struct {
    FILE *fp;        /* write through this */
    char *path;      /* final name */
    char *tmp_path;  /* temporary name */
} sq_output;

sq_status sq_output_open(sq_ctx *ctx, const char *path, sq_output *out);
sq_status sq_output_commit(sq_ctx *ctx, sq_output *out);
void sq_output_abort(sq_output *out);

/* Create a directory and its parents (mkdir -p). */
sq_status sq_make_dirs(sq_ctx *ctx, const char *dir);
/* Join dir and name into a new string ("dir/name"); dir NULL or "" gives name. */
char *sq_path_join(const char *dir, const char *name);

/* A table of real numbers, row-major: data[row * ncols + col]. */
typedef struct {
    size_t nrows, ncols;
    const char *const *header; /* ncols column names with units, e.g. "frequency_hz" */
    const double *data;
} sq_table;

/* Write a table as CSV (header line, then rows with %.10g), atomically.
 * `comment` (may be NULL) goes first as "# ..." lines. */
sq_status sq_csv_write(sq_ctx *ctx, const char *path, const sq_table *table, const char *comment);

/* Write a JSON document (cJSON) to a file, atomically, formatted for people. */
struct cJSON;
sq_status sq_json_write(sq_ctx *ctx, const char *path, const struct cJSON *doc);

/* Read a CSV of numbers with a header line.  Lines starting with '#' are skipped.
 * Returns SQ_ERR_INPUT with "file:line: ..." for a malformed row.  *header gets
 * ncols strdup'ed names (free with sq_csv_free). */
typedef struct {
    size_t nrows, ncols;
    char **header;
    double *data;   /* row-major; NAN where a cell is empty */
    int *line;      /* file line of each row, for messages */
} sq_csv;
sq_status sq_csv_read(sq_ctx *ctx, const char *path, sq_csv *out);
void sq_csv_free(sq_csv *csv);
/* Column index by name, or -1. */
int sq_csv_column(const sq_csv *csv, const char *name);

#ifdef __cplusplus
}
#endif
#endif
