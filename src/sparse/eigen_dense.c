/* eigen_dense.c: small generalized symmetric eigenproblems by LAPACK dsygvd (divide and
 * conquer on the Cholesky-reduced standard problem; LAPACK Users' Guide, sec. 2.3.5.1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "sparse_impl.h"

/* Symmetric dense copy (column-major, both triangles) of a CHOLMOD matrix. */
static void to_dense(const cholmod_sparse *A, double *D)
{
    size_t n = A->nrow;
    const int *Ap = A->p, *Ai = A->i, *Anz = A->nz;
    const double *Ax = A->x;
    for (size_t j = 0; j < n; j++) {
        int end = A->packed ? Ap[j + 1] : Ap[j] + Anz[j];
        for (int k = Ap[j]; k < end; k++) {
            int i = Ai[k];
            if (!sq_sparse_eigen_upper_entry(A, i, (int)j))
                continue;
            D[(size_t)i + j * n] = Ax[k];
            D[j + (size_t)i * n] = Ax[k];
        }
    }
}

sq_status sq_sparse_eigen_dense(sq_ctx *ctx, cholmod_sparse *K, cholmod_sparse *M,
                         const sq_sparse_eigen_want *want, sq_sparse_eigen_result *out)
{
    size_t n = K->nrow;
    double *A = sq_calloc(ctx, n * n, sizeof *A);
    double *B = sq_calloc(ctx, n * n, sizeof *B);
    double *w = sq_calloc(ctx, n, sizeof *w);
    size_t *pick = sq_calloc(ctx, n, sizeof *pick);
    sq_status st = SQ_OK;
    if (!A || !B || !w || !pick) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    to_dense(K, A);
    to_dense(M, B);
    lapack_int info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'U', (lapack_int)n, A,
                                     (lapack_int)n, B, (lapack_int)n, w);
    if (info > (lapack_int)n) {
        st = sq_error(ctx, SQ_ERR_SINGULAR,
                      "eigen: mass matrix is not positive definite (dsygvd info %d)", (int)info);
        goto done;
    }
    if (info != 0) {
        st = sq_error(ctx, info < 0 ? SQ_ERR_LIBRARY : SQ_ERR_NOCONV,
                      "eigen: LAPACK dsygvd failed (info %d)", (int)info);
        goto done;
    }
    /* w is ascending: the band is a contiguous run; the `count` nearest to sigma are a
     * window that slides from the nearest eigenvalue outwards. */
    size_t npick = 0;
    if (want->band) {
        for (size_t i = 0; i < n; i++)
            if (w[i] >= want->lo && w[i] <= want->hi)
                pick[npick++] = i;
    } else {
        size_t lo = 0;
        while (lo < n && w[lo] < want->sigma)
            lo++;
        size_t hi = lo; /* window [lo, hi) grows to count */
        while (hi - lo < want->count && (lo > 0 || hi < n)) {
            if (lo == 0 || (hi < n && w[hi] - want->sigma <= want->sigma - w[lo - 1]))
                hi++;
            else
                lo--;
        }
        for (size_t i = lo; i < hi; i++)
            pick[npick++] = i;
    }
    st = sq_sparse_eigen_result_alloc(ctx, n, npick, out);
    if (st != SQ_OK)
        goto done;
    for (size_t k = 0; k < npick; k++) {
        out->omega2[k] = w[pick[k]];
        memcpy(out->vectors + k * n, A + pick[k] * n, n * sizeof *A);
    }
    out->converged = npick;
done:
    free(A);
    free(B);
    free(w);
    free(pick);
    return st;
}
