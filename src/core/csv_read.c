/* csv_read.c: reading CSV tables of numbers with a header line (measured frequencies,
 * force tables, hammer-test time data). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_core.h"

void sq_csv_free(sq_csv *csv)
{
    if (!csv)
        return;
    for (size_t j = 0; csv->header && j < csv->ncols; j++)
        free(csv->header[j]);
    free(csv->header);
    free(csv->data);
    free(csv->line);
    memset(csv, 0, sizeof *csv);
}

int sq_csv_column(const sq_csv *csv, const char *name)
{
    for (size_t j = 0; j < csv->ncols; j++)
        if (strcmp(csv->header[j], name) == 0)
            return (int)j;
    return -1;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    char *e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1]))
        *--e = '\0';
    return s;
}

static int blank_or_comment(const char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    return *s == '\0' || *s == '#';
}

/* Read one whole line (any length) into *buf; returns 0 at end of file. */
static int read_line(FILE *fp, char **buf, size_t *cap)
{
    return getline(buf, cap, fp) > 0;
}

sq_status sq_csv_read(sq_ctx *ctx, const char *path, sq_csv *out)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "r");
    if (!fp)
        return sq_error(ctx, SQ_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    char *buf = NULL;
    size_t cap = 0, rows_cap = 0;
    int lineno = 0;
    sq_status s = SQ_OK;
    while (read_line(fp, &buf, &cap)) {
        lineno++;
        if (blank_or_comment(buf))
            continue;
        if (!out->header) {
            size_t n = 1;
            for (char *c = buf; *c; c++)
                n += *c == ',';
            out->header = sq_calloc(ctx, n, sizeof(char *));
            if (!out->header) {
                s = SQ_ERR_NOMEM;
                break;
            }
            char *save = NULL;
            for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                out->header[out->ncols] = sq_strdup(ctx, trim(tok));
                if (!out->header[out->ncols++]) {
                    s = SQ_ERR_NOMEM;
                    break;
                }
            }
            if (s != SQ_OK)
                break;
            continue;
        }
        if (out->nrows == rows_cap) {
            rows_cap = rows_cap ? 2 * rows_cap : 64;
            double *d = sq_realloc(ctx, out->data, rows_cap * out->ncols, sizeof(double));
            int *l = d ? sq_realloc(ctx, out->line, rows_cap, sizeof(int)) : NULL;
            if (d)
                out->data = d;
            if (l)
                out->line = l;
            if (!d || !l) {
                s = SQ_ERR_NOMEM;
                break;
            }
        }
        double *row = out->data + out->nrows * out->ncols;
        size_t col = 0;
        char *p = buf;
        for (;;) {
            char *comma = strchr(p, ',');
            if (comma)
                *comma = '\0';
            char *cell = trim(p);
            if (col >= out->ncols) {
                s = sq_error(ctx, SQ_ERR_INPUT, "%s:%d: more values than the %zu columns of the header",
                             path, lineno, out->ncols);
                break;
            }
            if (*cell == '\0') {
                row[col] = NAN;
            } else {
                char *end;
                errno = 0;
                row[col] = strtod(cell, &end);
                if (*end || !isfinite(row[col])) {
                    s = sq_error(ctx, SQ_ERR_INPUT, "%s:%d: column '%s': '%s' is not a number", path,
                                 lineno, out->header[col], cell);
                    break;
                }
            }
            col++;
            if (!comma)
                break;
            p = comma + 1;
        }
        if (s != SQ_OK)
            break;
        for (; col < out->ncols; col++)
            row[col] = NAN;
        out->line[out->nrows++] = lineno;
    }
    free(buf);
    fclose(fp);
    if (s == SQ_OK && !out->header)
        s = sq_error(ctx, SQ_ERR_INPUT, "%s: empty file (expected a header line)", path);
    if (s != SQ_OK)
        sq_csv_free(out);
    return s;
}
