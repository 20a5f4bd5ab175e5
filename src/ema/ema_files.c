/* ema_files.c: what the ema module's write functions share: output paths and column names. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ema_impl.h"

char *ema_out_path(sq_ctx *ctx, const char *dir, const char *name)
{
    if (sq_make_dirs(ctx, dir) != SQ_OK)
        return NULL;
    return sq_path_join(dir, name);
}

char *ema_join(sq_ctx *ctx, const char *a, const char *sep, const char *b)
{
    size_t n = strlen(a) + strlen(sep) + strlen(b) + 1;
    char *p = sq_malloc(ctx, n, 1);
    if (p)
        snprintf(p, n, "%s%s%s", a, sep, b);
    return p;
}

sq_status ema_write_table(sq_ctx *ctx, const char *dir, const char *name, size_t rows,
                          size_t cols, const char *const *head, const double *data,
                          const char *comment)
{
    char *path = ema_out_path(ctx, dir, name);
    sq_table t = {rows, cols, head, data};
    sq_status st = path ? sq_csv_write(ctx, path, &t, comment) : SQ_ERR_IO;
    free(path);
    return st;
}

void ema_free_names(char **names, size_t n)
{
    for (size_t j = 0; names && j < n; j++)
        free(names[j]);
    free(names);
}
