/* dyn_compile.h: the model compiler: C source for a model's all-slip RK4 stretch
 * (compile_emit.c), built with the system C compiler and loaded (compile.c). */
#ifndef SQ_DYN_COMPILE_H
#define SQ_DYN_COMPILE_H

#include <stddef.h>

#include "dyn_impl.h"

#define DYN_COMPILE_SYMBOL "squeal_slip_steps"
/* Larger models stay on the generic evaluation (their code would grow as n^2). */
#define DYN_COMPILE_MAX_DOF 32

/* Steps k .. kend - 1 of RK4 from y (rk4.c's layout) while every contact slips; returns the
 * step at which a contact must change mode (y is then that step's start), kend, or the step
 * after a state beyond DYN_BLOWUP was seen.  p: the coefficients of dyn_source. */
typedef long (*dyn_slip_fn)(const double *p, double *y, double h, long k, long kend,
                            const double *dir);

/* Generated source and its coefficient array. */
typedef struct {
    sq_ctx *ctx;        /* allocations go through it */
    char *text;
    size_t len, cap;
    double *p;
    size_t np, pcap;
    double *row;        /* scratch */
    int replay;         /* emitting stages 2-4: coef() replays stage 1's indices */
    size_t cursor;
    int fail;
} dyn_source;

/* The model can be compiled: no table forces or table friction laws, n <= the maximum. */
int dyn_compilable(const dyn_sys *S);
/* Emit the source; 0, or -1 when out of memory (src is then cleared by the caller). */
int dyn_emit(sq_ctx *ctx, const dyn_sys *S, dyn_source *src);
void dyn_source_clear(dyn_source *src);

/* A compiled model: fn and its coefficients, or fn = NULL when the generic evaluation must
 * serve (no compiler, compilation off or failed; the reason went to the context's log). */
typedef struct {
    dyn_slip_fn fn;
    dyn_source src;
} dyn_compiled;

void dyn_compile(sq_ctx *ctx, const dyn_sys *S, int enabled, dyn_compiled *out);
void dyn_compiled_clear(dyn_compiled *c);

#endif
