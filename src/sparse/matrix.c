/* matrix.c: sq_sparse, a real CHOLMOD compressed-column matrix behind an opaque handle:
 * built from triplets (cholmod_triplet_to_sparse, duplicates summed) or read from Matrix
 * Market (cholmod_read_sparse), its size, y = A x (cholmod_sdmult) and free. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sparse_shared.h"

void sq_sparse_common_start(cholmod_common *cc)
{
    cholmod_start(cc);
    cc->print = 0; /* the library never prints; errors come back through cc->status */
    cc->error_handler = NULL;
}

sq_status sq_sparse_wrap(sq_ctx *ctx, cholmod_sparse **A, cholmod_common *cc, sq_sparse **out)
{
    *out = NULL;
    if (!*A)
        return SQ_ERR_NOMEM;
    sq_sparse *S = sq_calloc(ctx, 1, sizeof *S);
    if (!S) {
        cholmod_free_sparse(A, cc);
        return SQ_ERR_NOMEM;
    }
    S->A = *A;
    *A = NULL;
    *out = S;
    return SQ_OK;
}

void sq_sparse_free(sq_sparse *S)
{
    if (!S)
        return;
    /* Any common frees a CHOLMOD matrix: the blocks are SuiteSparse_config's. */
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    cholmod_free_sparse(&S->A, &cc);
    cholmod_finish(&cc);
    free(S);
}

sq_status sq_sparse_from_triplets(sq_ctx *ctx, size_t nrow, size_t ncol, size_t nnz,
                                  const int *row, const int *col, const double *x,
                                  sq_sparse_storage storage, sq_sparse **out)
{
    *out = NULL;
    for (size_t k = 0; k < nnz; k++)
        if (row[k] < 0 || (size_t)row[k] >= nrow || col[k] < 0 || (size_t)col[k] >= ncol)
            return sq_error(ctx, SQ_ERR_INPUT,
                            "sparse: triplet %zu at (%d, %d) lies outside the %zu x %zu matrix",
                            k, row[k], col[k], nrow, ncol);
    if (storage != SQ_SPARSE_GENERAL && nrow != ncol)
        return sq_error(ctx, SQ_ERR_INPUT, "sparse: a %zu x %zu matrix cannot be symmetric",
                        nrow, ncol);
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    cholmod_triplet *T =
        cholmod_allocate_triplet(nrow, ncol, nnz ? nnz : 1, (int)storage, CHOLMOD_REAL, &cc);
    cholmod_sparse *A = NULL;
    if (T) {
        memcpy(T->i, row, nnz * sizeof(int));
        memcpy(T->j, col, nnz * sizeof(int));
        memcpy(T->x, x, nnz * sizeof(double));
        T->nnz = nnz;
        A = cholmod_triplet_to_sparse(T, nnz, &cc);
        cholmod_free_triplet(&T, &cc);
    }
    sq_status st = sq_sparse_wrap(ctx, &A, &cc, out);
    cholmod_finish(&cc);
    if (st != SQ_OK)
        return sq_error(ctx, st, "sparse: out of memory for a %zu x %zu matrix of %zu entries",
                        nrow, ncol, nnz);
    return SQ_OK;
}

sq_status sq_sparse_read(sq_ctx *ctx, const char *path, const char *what, sq_sparse **out)
{
    *out = NULL;
    if (!what)
        what = "matrix";
    FILE *f = fopen(path, "r");
    if (!f)
        return sq_error(ctx, SQ_ERR_IO, "%s: cannot open %s: %s", path, what, strerror(errno));
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    cholmod_sparse *A = cholmod_read_sparse(f, &cc);
    fclose(f);
    sq_status st = SQ_OK;
    if (!A)
        st = sq_error(ctx, SQ_ERR_INPUT,
                      "%s: not a readable Matrix Market sparse matrix (%s; CHOLMOD status %d)",
                      path, what, cc.status);
    else if (A->xtype != CHOLMOD_REAL)
        st = sq_error(ctx, SQ_ERR_INPUT, "%s: the %s must be real (not pattern or complex)",
                      path, what);
    else
        st = sq_sparse_wrap(ctx, &A, &cc, out);
    cholmod_free_sparse(&A, &cc);
    cholmod_finish(&cc);
    if (st == SQ_ERR_NOMEM)
        return sq_error(ctx, st, "%s: out of memory reading the %s", path, what);
    return st;
}

size_t sq_sparse_rows(const sq_sparse *S) { return S->A->nrow; }
size_t sq_sparse_cols(const sq_sparse *S) { return S->A->ncol; }

size_t sq_sparse_nnz(const sq_sparse *S)
{
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    size_t nz = (size_t)cholmod_nnz(S->A, &cc);
    cholmod_finish(&cc);
    return nz;
}

sq_sparse_storage sq_sparse_storage_of(const sq_sparse *S)
{
    return S->A->stype > 0 ? SQ_SPARSE_UPPER : S->A->stype < 0 ? SQ_SPARSE_LOWER
                                                                : SQ_SPARSE_GENERAL;
}

sq_status sq_sparse_mul(sq_ctx *ctx, const sq_sparse *S, const double *x, double *y)
{
    cholmod_sparse *A = S->A;
    cholmod_dense X, Y;
    memset(&X, 0, sizeof X);
    X.ncol = 1;
    X.xtype = CHOLMOD_REAL;
    X.dtype = CHOLMOD_DOUBLE;
    Y = X;
    X.nrow = X.nzmax = X.d = A->ncol;
    X.x = (double *)x;
    Y.nrow = Y.nzmax = Y.d = A->nrow;
    Y.x = y;
    double one[2] = {1, 0}, zero[2] = {0, 0};
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    int ok = cholmod_sdmult(A, 0, one, zero, &X, &Y, &cc);
    cholmod_finish(&cc);
    return ok ? SQ_OK : sq_error(ctx, SQ_ERR_NOMEM, "sparse: y = A x failed (CHOLMOD)");
}
