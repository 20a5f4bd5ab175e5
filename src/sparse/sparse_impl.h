/* sparse_impl.h: private pieces shared by the ARPACK and dense eigensolver paths. */
#ifndef SQ_SPARSE_IMPL_H
#define SQ_SPARSE_IMPL_H

#include <cholmod.h>

#include "squeal/sq_sparse.h"
#include "sparse_shared.h"

/* What the caller wants, in lambda units. */
typedef struct {
    int band;          /* 1: every lambda in [lo, hi]; 0: the `count` nearest to sigma */
    double lo, hi;     /* band limits, rad^2/s^2 */
    size_t count;
    double sigma;      /* resolved shift */
} sq_sparse_eigen_want;

/* Dense LAPACK dsygvd path; fills out->omega2/vectors (ascending), not the residuals. */
sq_status sq_sparse_eigen_dense(sq_ctx *ctx, cholmod_sparse *K, cholmod_sparse *M,
                         const sq_sparse_eigen_want *want, sq_sparse_eigen_result *out);

/* Allocate out's arrays for `count` pairs of order n (vectors left zero). */
sq_status sq_sparse_eigen_result_alloc(sq_ctx *ctx, size_t n, size_t count, sq_sparse_eigen_result *out);

/* Sx = K - sigma M on K's pattern (both upper, packed, sorted).  Returns 0 (Sx partly
 * written) when M has an entry outside K's pattern. */
int sq_sparse_eigen_shift_on_pattern(const cholmod_sparse *K, const cholmod_sparse *M, double sigma,
                              double *Sx);
/* A fill-reducing ordering of the upper, packed, sorted A by nested dissection of the
 * quotient graph of its column blocks; *perm = NULL (CHOLMOD chooses) when A has no such
 * blocks or the dissection fails.  SQ_ERR_NOMEM when an array cannot be allocated. */
sq_status sq_sparse_eigen_block_ordering(sq_ctx *ctx, const cholmod_sparse *A, cholmod_common *cc,
                                  int **perm);

/* The value of A(i, j) convention: visit every stored entry of a symmetric matrix as
 * (i, j, v) in the upper triangle (i <= j), whatever its stype.  Returns 0 on a full
 * (stype 0) matrix's lower entries, which are skipped. */
static inline int sq_sparse_eigen_upper_entry(const cholmod_sparse *A, int i, int j)
{
    if (A->stype > 0)
        return i <= j;
    if (A->stype < 0)
        return i >= j;
    return i <= j;
}

#endif
