/* builder.c: sq_sparse_builder, the one triplet (COO) assembler: entries appended as the
 * elements, contact faces or springs produce them, the matrix formed once at the end with
 * duplicates summed (sq_sparse_from_triplets). */
#include <stdlib.h>
#include <string.h>

#include "sparse_shared.h"

struct sq_sparse_builder {
    sq_ctx *ctx;         /* for the list's allocations */
    size_t nrow, ncol;
    size_t n, cap;
    void *block;         /* one allocation: i (cap ints), j (cap ints), x (cap doubles) */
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
    if (b)
        free(b->block);
    free(b);
}

/* Room for nc triplets (nc a multiple of 2, so the doubles stay aligned); the old list is
 * kept on failure. */
static int grow(sq_sparse_builder *b, size_t nc)
{
    char *block = sq_calloc(b->ctx, nc, 2 * sizeof(int) + sizeof(double));
    if (!block)
        return 0;
    int *i = (int *)block, *j = i + nc;
    double *x = (double *)(j + nc);
    if (b->n) {
        memcpy(i, b->i, b->n * sizeof *i);
        memcpy(j, b->j, b->n * sizeof *j);
        memcpy(x, b->x, b->n * sizeof *x);
    }
    free(b->block);
    b->block = block;
    b->i = i;
    b->j = j;
    b->x = x;
    b->cap = nc;
    return 1;
}

sq_status sq_sparse_builder_add(sq_sparse_builder *b, long i, long j, double x)
{
    if (b->failed)
        return SQ_ERR_NOMEM;
    if (i < 0 || j < 0 || x == 0)
        return SQ_OK; /* a constrained DOF (-1) takes no entry */
    if (b->n == b->cap && !grow(b, b->cap ? 2 * b->cap : 4096)) {
        b->failed = 1;
        return SQ_ERR_NOMEM;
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
