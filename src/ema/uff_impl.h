/* uff_impl.h: private line scanner of the UFF reader (whole file in memory, line numbers,
 * Fortran numbers with D exponents and fields run together). */
#ifndef SQ_UFF_IMPL_H
#define SQ_UFF_IMPL_H

#include <stddef.h>

#include "squeal/sq_ema.h"

/* The most values one dataset 58 may declare (record 7); the file must hold them too. */
#define UFF_MAX_VALUES 1000000000

typedef struct {
    const char *path;
    char *buf;        /* whole file */
    size_t size, pos; /* pos: start of the next line */
    int line;         /* number of the last line returned */
    int dataset;      /* dataset being read, for messages */
    char cur[1024];   /* last line, without end of line, NUL-terminated, truncated */
    size_t curlen;
    sq_ctx *ctx;
} uff_scan;

/* Next line into s->cur; 0 at end of file. */
int uff_next_line(uff_scan *s);
/* Whether s->cur is the "    -1" delimiter. */
int uff_is_delim(const char *line);
/* Error "path:line: dataset N: <msg>" (SQ_ERR_INPUT). */
sq_status uff_fail(uff_scan *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Parse up to max numbers from text (D exponents accepted, fields may touch); returns the
 * count, or -1 when something that is not a number is found. */
int uff_numbers(const char *text, double *out, int max);
/* The integer field `what` (e.g. "record 7: number of values") from the number v read in
 * the current line: finite, integral and within [lo, hi]; otherwise SQ_ERR_INPUT
 * "path:line: dataset N: <what> <v>: must be an integer in lo..hi".  Every integer the
 * reader takes from a parsed number goes through here. */
sq_status uff_int(uff_scan *s, double v, int lo, int hi, const char *what, int *out);
/* Integer in columns [col, col + width) of line (blank: def); returns 0 when not an integer
 * or outside int's range. */
int uff_field_int(const char *line, size_t col, size_t width, int def, int *out);
/* Copy columns [col, col + width) trimmed into dst (size width + 1). */
void uff_field_str(const char *line, size_t col, size_t width, char *dst);
/* Collect n numbers from the following lines (a dataset's data block); error when the
 * delimiter or the end of file comes first, or a line holds more than needed. */
sq_status uff_read_values(uff_scan *s, double *out, size_t n, const char *what);
/* Skip to the line after the next delimiter. */
sq_status uff_skip_dataset(uff_scan *s);
/* Expect the closing delimiter as the next line. */
sq_status uff_expect_delim(uff_scan *s);

/* Dataset readers (uff_read.c, uff_read55.c). */
sq_status uff_read58(uff_scan *s, sq_uff_file *f, const char *header);
sq_status uff_read55(uff_scan *s, sq_uff_file *f);
sq_status uff_read_nodes(uff_scan *s, sq_uff_file *f, int dataset);
sq_status uff_read164(uff_scan *s, sq_uff_file *f);

/* Fortran-style E format of v with `digits` after the point in a field of width w. */
void uff_fmt_e(char *dst, int w, int digits, double v);

#endif
