/* ema_impl.h: private helpers shared by the ema module's files. */
#ifndef SQ_EMA_IMPL_H
#define SQ_EMA_IMPL_H

#include <complex.h>
#include <stddef.h>

#include "squeal/sq_ema.h"

/* (j omega)^p, the factor from receptance to the data's quantity (p = sq_ema_quantity). */
static inline double complex ema_jw_pow(double omega, int p)
{
    double complex r = 1;
    for (int i = 0; i < p; i++)
        r *= I * omega;
    return r;
}

/* Sort doubles ascending (qsort). */
int ema_cmp_double(const void *a, const void *b);
/* Median of n values (sorts a copy in place of v). */
double ema_median(double *v, size_t n);

/* ---- the write functions' pieces (ema_files.c) ---- */
/* a sep b in a new string (sq_malloc), NULL when out of memory. */
char *ema_join(sq_ctx *ctx, const char *a, const char *sep, const char *b);
/* Frees names[0 .. n) and the array (NULL fine). */
void ema_free_names(char **names, size_t n);

#endif
