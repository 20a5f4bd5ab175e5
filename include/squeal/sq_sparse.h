/* sq_sparse.h: the sparse module: generalized symmetric sparse eigenproblems K x = lambda M x, the lowest modes
 * or a frequency band, by ARPACK shift-invert Lanczos (mode 3, Lehoucq, Sorensen and Yang,
 * ARPACK Users' Guide, SIAM 1998, sec. 3.2.3) on a CHOLMOD factorisation of K - sigma M,
 * with a dense LAPACK (dsygvd) path for small problems. */
#ifndef SQ_SPARSE_H
#define SQ_SPARSE_H

#include <stddef.h>

#include "sq_core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* CHOLMOD's matrix types (cholmod.h), declared so that this header compiles alone. */
typedef struct cholmod_sparse_struct cholmod_sparse;
typedef struct cholmod_common_struct cholmod_common;

/* Which algorithm sq_sparse_eigen_solve uses. */
typedef enum {
    SQ_SPARSE_EIGEN_AUTO,   /* dense when n <= 400 or when nearly all pairs are wanted, else ARPACK */
    SQ_SPARSE_EIGEN_ARPACK, /* always ARPACK shift-invert (needs count + 2 <= n) */
    SQ_SPARSE_EIGEN_DENSE   /* always LAPACK dsygvd on dense copies (n up to a few thousand) */
} sq_sparse_eigen_method;

typedef struct {
    size_t count;       /* the `count` eigenvalues nearest to sigma (with sigma at or below the
                           spectrum: the lowest `count`); ignored in band mode */
    double sigma;       /* shift, in lambda units (rad^2/s^2); NAN (default) = automatic:
                           -1e-9 max_i K_ii / M_ii, just below a positive semi-definite
                           spectrum, so that free-free (singular K) problems factorise */
    double fmin_hz;     /* band mode (fmax_hz > 0): every pair with fmin <= f <= fmax, */
    double fmax_hz;     /* f = sqrt(max(lambda, 0)) / (2 pi) in Hz; fmax_hz = 0: count mode */
    double tol;         /* ARPACK relative accuracy of the Ritz values; 0 = machine precision.
                           Default 1e-12 */
    int max_iterations; /* ARPACK implicit restarts (default 1000) */
    sq_sparse_eigen_method method; /* default SQ_SPARSE_EIGEN_AUTO */
} sq_sparse_eigen_options;

void sq_sparse_eigen_defaults(sq_sparse_eigen_options *opt);

typedef struct {
    size_t n;          /* order of K and M */
    size_t count;      /* pairs returned (converged ones only) */
    double *omega2;    /* eigenvalues lambda = omega^2, ascending (count) */
    double *vectors;   /* n x count, column-major, M-orthonormal: x_i' M x_j = delta_ij */
    double *residual;  /* ||K x - lambda M x||_2 / ||K x||_2 per pair; for a zero-frequency
                          (rigid-body) pair, whose ||K x|| vanishes, the denominator is
                          ||K||_1 ||x||_2 */
    size_t converged;  /* pairs ARPACK reported converged (= count on success) */
} sq_sparse_eigen_result;

/* Solve K x = lambda M x for symmetric K and positive definite M.  K and M are real
 * CHOLMOD matrices with int indices (cholmod_start, not cholmod_l_start), stored as upper
 * (stype > 0), lower (stype < 0) or full (stype = 0, both triangles, assumed symmetric)
 * and not modified.  cc's settings are restored on return; nothing is printed.
 * Errors: SQ_ERR_INPUT (shapes, types, count >= n), SQ_ERR_SINGULAR (K - sigma M cannot be
 * factorised), SQ_ERR_NOCONV (ARPACK stopped before every wanted pair converged: out holds
 * the `converged` pairs it has), SQ_ERR_LIBRARY, SQ_ERR_NOMEM.
 * out is zeroed first; free it with sq_sparse_eigen_result_free whatever the status. */
sq_status sq_sparse_eigen_solve(sq_ctx *ctx, cholmod_sparse *K, cholmod_sparse *M, cholmod_common *cc,
                         const sq_sparse_eigen_options *opt, sq_sparse_eigen_result *out);
void sq_sparse_eigen_result_free(sq_sparse_eigen_result *r);

/* Process-wide: CHOLMOD's (SuiteSparse's) allocations of 4 MB and more are advised onto
 * transparent huge pages (Linux; elsewhere nothing changes).  Fewer page faults and TLB
 * misses in large factorisations; blocks are still malloc's.  Call once at program start,
 * before any CHOLMOD call (squeal's CLI does); never while CHOLMOD runs on another thread. */
void sq_sparse_use_huge_pages(void);

#ifdef __cplusplus
}
#endif
#endif
