/* builder.c: sq_sparse_builder, the one triplet (COO) assembler: entries appended as the
 * elements, contact faces or springs produce them, the matrix formed once at the end with
 * duplicates summed (sq_sparse_from_triplets). */
#include <stdlib.h>
#include <string.h>

#include "sparse_shared.h"

struct sq_sparse_builder {
    sq_ctx *ctx;         /* for the lists' allocations */
    size_t nrow, ncol;
    size_t n, cap;
    int *i, *j;
    double *x;
    int failed;          /* an allocation failed: every later call says so */
};

sq_status sq_sparse_builder_create(sq_ctx *ctx, size_t nrow, size_t ncol,
                                   sq_sparse_builder **out)
{
    *out = sq_calloc(ctx, 1, sizeof **out);
    if (!*out)
        return SQ_ERR_NOMEM;
    (*out)->ctx = ctx;
    (*out)->nrow = nrow;
    (*out)->ncol = ncol;
    return SQ_OK;
}

void sq_sparse_builder_free(sq_sparse_builder *b)
{
    if (!b)
        return;
    free(b->i);
    free(b->j);
    free(b->x);
    free(b);
}

/* Grow one array of the list to nc entries of size bytes; the old array is kept on failure. */
static int grow(sq_ctx *ctx, void **a, size_t n, size_t nc, size_t size)
{
    void *b = sq_calloc(ctx, nc, size);
    if (!b)
        return 0;
    if (n)
        memcpy(b, *a, n * size);
    free(*a);
    *a = b;
    return 1;
}

sq_status sq_sparse_builder_add(sq_sparse_builder *b, long i, long j, double x)
{
    if (b->failed)
        return SQ_ERR_NOMEM;
    if (i < 0 || j < 0 || x == 0)
        return SQ_OK; /* a constrained DOF (-1) takes no entry */
    if (b->n == b->cap) {
        size_t nc = b->cap ? 2 * b->cap : 4096;
        if (!grow(b->ctx, (void **)&b->i, b->n, nc, sizeof *b->i) ||
            !grow(b->ctx, (void **)&b->j, b->n, nc, sizeof *b->j) ||
            !grow(b->ctx, (void **)&b->x, b->n, nc, sizeof *b->x)) {
            b->failed = 1;
            return SQ_ERR_NOMEM;
        }
        b->cap = nc;
    }
    b->i[b->n] = (int)i;
    b->j[b->n] = (int)j;
    b->x[b->n++] = x;
    return SQ_OK;
}

size_t sq_sparse_builder_count(const sq_sparse_builder *b) { return b->n; }

sq_status sq_sparse_builder_finish(sq_ctx *ctx, const sq_sparse_builder *b,
                                   sq_sparse_storage storage, sq_sparse **out)
{
    *out = NULL;
    if (b->failed)
        return sq_error(ctx, SQ_ERR_NOMEM, "sparse: out of memory assembling %zu entries",
                        b->n);
    return sq_sparse_from_triplets(ctx, b->nrow, b->ncol, b->n, b->i, b->j, b->x, storage,
                                   out);
}
