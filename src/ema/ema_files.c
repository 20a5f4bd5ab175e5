/* ema_files.c: what the ema module's write functions share: output paths and column names. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ema_impl.h"

char *ema_join(sq_ctx *ctx, const char *a, const char *sep, const char *b)
{
    size_t n = strlen(a) + strlen(sep) + strlen(b) + 1;
    char *p = sq_malloc(ctx, n, 1);
    if (p)
        snprintf(p, n, "%s%s%s", a, sep, b);
    return p;
}

void ema_free_names(char **names, size_t n)
{
    for (size_t j = 0; names && j < n; j++)
        free(names[j]);
    free(names);
}
