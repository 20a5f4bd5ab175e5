/* test_sparse_matrix.c: the sparse matrix type against hand-computed products: triplets with
 * duplicates summed, triangular storage acting as the whole symmetric matrix, the triplet
 * assembler dropping constrained (-1) entries, a Matrix Market file read as stored, bad
 * input refused. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "squeal/sq_sparse.h"
#include "sq_test.h"

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    /* A = [4 -1 0; -1 4 -1; 0 -1 4] given as its upper triangle, the (0,0) entry in two
     * halves and (1,0) as the mirror of (0,1). */
    const int ri[] = {0, 0, 1, 1, 1, 2}, ci[] = {0, 0, 0, 1, 2, 2};
    const double xv[] = {3, 1, -1, 4, -1, 4};
    sq_sparse *A = NULL;
    SQ_CHECK_STATUS(sq_sparse_from_triplets(ctx, 3, 3, 6, ri, ci, xv, SQ_SPARSE_UPPER, &A),
                    SQ_OK, ctx);
    SQ_CHECK(sq_sparse_rows(A) == 3 && sq_sparse_cols(A) == 3, "3 x 3");
    SQ_CHECK(sq_sparse_nnz(A) == 5, "duplicates summed: 5 entries in the upper triangle");
    SQ_CHECK(sq_sparse_storage_of(A) == SQ_SPARSE_UPPER, "upper storage kept");
    double x[3] = {1, 2, 3}, y[3];
    SQ_CHECK_STATUS(sq_sparse_mul(ctx, A, x, y), SQ_OK, ctx);
    SQ_CHECK_ABS(y[0], 2, 1e-15, "A x by hand: 4 - 2");
    SQ_CHECK_ABS(y[1], 4, 1e-15, "A x by hand: -1 + 8 - 3");
    SQ_CHECK_ABS(y[2], 10, 1e-15, "A x by hand: -2 + 12");
    sq_sparse_free(A);

    /* The assembler: a 2 x 3 general matrix; -1 rows/columns and zeros dropped. */
    sq_sparse_builder *b = NULL;
    SQ_CHECK_STATUS(sq_sparse_builder_create(ctx, 2, 3, &b), SQ_OK, ctx);
    sq_sparse_builder_add(b, 0, 2, 5);
    sq_sparse_builder_add(b, -1, 1, 7);
    sq_sparse_builder_add(b, 1, -1, 7);
    sq_sparse_builder_add(b, 1, 0, 0);
    sq_sparse_builder_add(b, 1, 1, 2);
    sq_sparse_builder_add(b, 0, 2, 1);
    SQ_CHECK(sq_sparse_builder_count(b) == 3, "three triplets kept");
    SQ_CHECK_STATUS(sq_sparse_builder_finish(ctx, b, SQ_SPARSE_GENERAL, &A), SQ_OK, ctx);
    sq_sparse_builder_free(b);
    SQ_CHECK(sq_sparse_nnz(A) == 2, "two entries once summed");
    SQ_CHECK_STATUS(sq_sparse_mul(ctx, A, x, y), SQ_OK, ctx);
    SQ_CHECK_ABS(y[0], 18, 1e-15, "row 0: 6 x3");
    SQ_CHECK_ABS(y[1], 4, 1e-15, "row 1: 2 x2");
    sq_sparse_free(A);

    /* Matrix Market, symmetric: one triangle stored, the product that of the whole. */
    char path[] = "/tmp/sq_sparse_matrix_XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    SQ_CHECK(f != NULL, "temporary file");
    if (f) {
        fputs("%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 2\n2 1 -1\n2 2 3\n",
              f);
        fclose(f);
        SQ_CHECK_STATUS(sq_sparse_read(ctx, path, "test matrix", &A), SQ_OK, ctx);
        SQ_CHECK(sq_sparse_storage_of(A) != SQ_SPARSE_GENERAL, "a symmetric file: one triangle");
        double u[2] = {1, 1}, v[2];
        SQ_CHECK_STATUS(sq_sparse_mul(ctx, A, u, v), SQ_OK, ctx);
        SQ_CHECK_ABS(v[0], 1, 1e-15, "[2 -1; -1 3] [1; 1], row 0");
        SQ_CHECK_ABS(v[1], 2, 1e-15, "[2 -1; -1 3] [1; 1], row 1");
        sq_sparse_free(A);
        remove(path);
    }
    SQ_CHECK_STATUS(sq_sparse_read(ctx, "/nonexistent/x.mtx", NULL, &A), SQ_ERR_IO, ctx);
    SQ_CHECK(A == NULL, "nothing returned on failure");
    const int bad[] = {3};
    SQ_CHECK_STATUS(sq_sparse_from_triplets(ctx, 3, 3, 1, bad, bad, xv, SQ_SPARSE_GENERAL, &A),
                    SQ_ERR_INPUT, ctx);
    SQ_CHECK_STATUS(sq_sparse_from_triplets(ctx, 2, 3, 0, ri, ci, xv, SQ_SPARSE_UPPER, &A),
                    SQ_ERR_INPUT, ctx);
    sq_sparse_free(NULL);
    sq_sparse_builder_free(NULL);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
