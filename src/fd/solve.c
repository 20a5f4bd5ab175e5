/* solve.c: sparse LU (UMFPACK) of alpha I + beta A for the static plate D A w = p and
 * the Newmark step; the static problem itself. */
#include <stdlib.h>
#include <umfpack.h>

#include "fd_impl.h"

struct sq_fd_lu {
    sq_fd_csr m;    /* alpha I + beta A by rows = its transpose by columns */
    void *numeric;  /* UMFPACK factors of the transpose */
};

void sq_fd_lu_free(sq_fd_lu *lu)
{
    if (!lu)
        return;
    if (lu->numeric)
        umfpack_di_free_numeric(&lu->numeric);
    sq_fd_csr_free(&lu->m);
    free(lu);
}

sq_status sq_fd_lu_create(sq_ctx *ctx, const sq_fd_model *model, double alpha, double beta,
                          sq_fd_lu **out)
{
    *out = NULL;
    sq_fd_lu *lu = sq_calloc(ctx, 1, sizeof *lu);
    if (!lu)
        return SQ_ERR_NOMEM;
    sq_status st = sq_fd_assemble(ctx, model, &lu->m);
    if (st != SQ_OK) {
        free(lu);
        return st;
    }
    sq_fd_csr *a = &lu->m;
    for (int r = 0; r < a->n; r++)
        for (int k = a->rowptr[r]; k < a->rowptr[r + 1]; k++)
            a->val[k] = beta * a->val[k] + (a->col[k] == r ? alpha : 0.0);
    /* UMFPACK reads the rows as columns, i.e. factors the transpose; solves use UMFPACK_At */
    void *symbolic = NULL;
    int status = umfpack_di_symbolic(a->n, a->n, a->rowptr, a->col, a->val, &symbolic, NULL, NULL);
    if (status == UMFPACK_OK)
        status = umfpack_di_numeric(a->rowptr, a->col, a->val, symbolic, &lu->numeric, NULL, NULL);
    if (symbolic)
        umfpack_di_free_symbolic(&symbolic);
    if (status != UMFPACK_OK) {
        sq_fd_lu_free(lu);
        return sq_error(ctx, status == UMFPACK_WARNING_singular_matrix ? SQ_ERR_SINGULAR
                                                                       : SQ_ERR_LIBRARY,
                        "fd: UMFPACK factorisation of the plate operator failed (status %d)%s",
                        status,
                        status == UMFPACK_WARNING_singular_matrix
                            ? ": singular (a free-free plate has no static solution)"
                            : "");
    }
    *out = lu;
    return SQ_OK;
}

sq_status sq_fd_lu_solve(sq_ctx *ctx, sq_fd_lu *lu, const double *b, double *x)
{
    int status = umfpack_di_solve(UMFPACK_At, lu->m.rowptr, lu->m.col, lu->m.val, x, b,
                                  lu->numeric, NULL, NULL);
    if (status != UMFPACK_OK)
        return sq_error(ctx, SQ_ERR_LIBRARY, "fd: UMFPACK solve failed (status %d)", status);
    return SQ_OK;
}

sq_status sq_fd_static(sq_ctx *ctx, const sq_fd_model *model, const double *pressure, double *w)
{
    sq_fd_lu *lu = NULL;
    sq_status st = sq_fd_lu_create(ctx, model, 0.0, model->rigidity, &lu);
    if (st == SQ_OK)
        st = sq_fd_lu_solve(ctx, lu, pressure, w);
    sq_fd_lu_free(lu);
    return st;
}
