/* fd_impl.h: private helpers of the polar finite-difference plate (fd_*.c). */
#ifndef SQ_FD_IMPL_H
#define SQ_FD_IMPL_H

#include "squeal/sq_fd.h"

/* Radial stencils with coefficients polynomial in s, the symbol of the theta second
 * difference: builds model->radial[0..2] from the ghost-node boundary conditions. */
sq_status sq_fd_build_radial(sq_ctx *ctx, sq_fd_model *model);

/* Symbol of T = delta_theta^2 / dtheta^2 for harmonic n: -4 sin^2(n dtheta / 2) / dtheta^2. */
double sq_fd_symbol(const sq_fd_model *model, int n);
/* Radial block B_n = sum_p s^p radial[p] (nu x nu, row-major) for the symbol s. */
void sq_fd_block(const sq_fd_model *model, double s, double *block);

/* One ring of y = A x: yr[j] = (A x)_(i0 + iu, j), j < nt (fd_kernel.c). */
void sq_fd_apply_row(const sq_fd_model *m, const double *restrict x, size_t iu,
                     double *restrict yr);

/* Coefficients of the explicit step (1 + a) w+ = 2 w - (1 - a) w- - k D A w (+ k p, added
 * by the caller at the loaded nodes): a = c dt / (2 rho h), k = dt^2 / (rho h). */
typedef struct {
    double one_minus_a; /* 1 - a */
    double kd;          /* k D */
    double inv;         /* 1 / (1 + a) */
} sq_fd_cd;
/* One step over every unknown: w- is overwritten by w+.  Returns max |w+|, or a non-finite
 * value when the step overflowed. */
double sq_fd_cd_step(const sq_fd_model *m, const double *w, double *wold, const sq_fd_cd *k);

/* Called by the thread that made columns [j0, j1) of ring iu of w^(s0 + level) (in `field`),
 * at once: the caller adds that step's loads there and reads its probes and snapshots.  The
 * values stay until the block ends.  Threads call it at once for disjoint columns. */
typedef struct {
    void (*ring)(void *user, size_t level, size_t iu, long j0, long j1, double *field);
    void *user;
} sq_fd_hook;

/* Most steps one radial sweep of sq_fd_cd_block takes, and the bytes of both fields' rings
 * it may keep in cache (a budget under the last-level cache of one core complex). */
#define SQ_FD_MAX_LEVELS 32
#define SQ_FD_CACHE_BUDGET ((size_t)8 << 20)
/* Steps per sweep for this grid: 1 (the plain step) where both fields fit the budget. */
size_t sq_fd_cd_levels(const sq_fd_model *m);
/* `levels` steps (1 .. SQ_FD_MAX_LEVELS) from w = w^(s0), wold = w^(s0 - 1) in one sweep over
 * the rings (temporal blocking); w^(s0 + L) ends in wold for odd L, in w for even L, as if each
 * step had swapped the fields.  big[L - 1] = max |w^(s0 + L)|, or a non-finite value when that
 * step overflowed.  Each node's arithmetic is the plain step's, so the fields are equal. */
void sq_fd_cd_block(const sq_fd_model *m, double *w, double *wold, const sq_fd_cd *cd,
                    size_t levels, const sq_fd_hook *hook, double *big);

/* sq_fd_respond_run with at most `levels` steps per sweep of the explicit scheme: 0 chooses
 * (sq_fd_cd_levels), 1 steps one at a time (sq_fd_cd_step); the tests compare them. */
sq_status sq_fd_respond_levels(sq_ctx *ctx, const sq_fd_model *model,
                               const sq_fd_problem *problem, double omega_max, size_t levels,
                               sq_fd_respond_result *out);
/* The time integration of sq_fd_respond_levels (transient.c) at out->dt for out->steps steps:
 * the probe histories, the snapshots and max_abs.  What it allocated stays in out (also on
 * failure: the caller frees the result). */
sq_status sq_fd_transient(sq_ctx *ctx, const sq_fd_model *model, const sq_fd_problem *problem,
                          size_t levels, sq_fd_respond_result *out);

/* Sparse LU of alpha I + beta A (UMFPACK), for the static and the Newmark solves. */
typedef struct sq_fd_lu sq_fd_lu;
sq_status sq_fd_lu_create(sq_ctx *ctx, const sq_fd_model *model, double alpha, double beta,
                          sq_fd_lu **out);
/* Solve (alpha I + beta A) x = b. */
sq_status sq_fd_lu_solve(sq_ctx *ctx, sq_fd_lu *lu, const double *b, double *x);
void sq_fd_lu_free(sq_fd_lu *lu);

#endif
