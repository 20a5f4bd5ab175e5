/* test_sparse_alloc.c: every error path of the sparse module frees what it allocated (DESIGN.md
 * convention 5): each allocation in turn is made to fail over the triplet assembler, the
 * triplet constructor, a Matrix Market read (a symmetric 2 x 2 file), y = A x and both
 * eigensolver paths (ARPACK with the block ordering, dense LAPACK); only SQ_OK or
 * SQ_ERR_NOMEM may come back, and the run that succeeds gives the numbers of a run without a
 * failing allocator.  ctest also runs it under valgrind (leaks fail). */
#include <cblas.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "squeal/sq_sparse.h"
#include "sq_test.h"

/* A fixed-fixed bar of N nodes (linear elements, unit properties): K and M assembled by the
 * builder in upper storage; lowest 3 eigenvalues (method) and the M-norm of the ones vector
 * in out[0..3]; the sum of the file's matrix (both triangles) in out[4]. */
static sq_status run(sq_ctx *ctx, const char *mtx, size_t N, sq_sparse_eigen_method method,
                     double out[5])
{
    sq_sparse_builder *bk = NULL, *bm = NULL;
    sq_sparse *K = NULL, *M = NULL, *A = NULL;
    sq_sparse_eigen_result r;
    memset(&r, 0, sizeof r);
    double h = 1.0 / (double)(N + 1), *x = NULL, *y = NULL;
    sq_status st = sq_sparse_builder_create(ctx, N, N, &bk);
    if (st == SQ_OK)
        st = sq_sparse_builder_create(ctx, N, N, &bm);
    for (long e = 0; st == SQ_OK && e <= (long)N; e++) {
        long idx[2] = {e - 1, e < (long)N ? e : -1}; /* the end nodes are fixed (-1) */
        for (int p = 0; p < 2; p++)
            for (int q = 0; q < 2; q++)
                if (idx[p] <= idx[q] || idx[q] < 0) {
                    sq_sparse_builder_add(bk, idx[p], idx[q], p == q ? 1 / h : -1 / h);
                    sq_sparse_builder_add(bm, idx[p], idx[q], p == q ? h / 3 : h / 6);
                }
    }
    if (st == SQ_OK)
        st = sq_sparse_builder_finish(ctx, bk, SQ_SPARSE_UPPER, &K);
    if (st == SQ_OK)
        st = sq_sparse_builder_finish(ctx, bm, SQ_SPARSE_UPPER, &M);
    if (st == SQ_OK) {
        sq_sparse_eigen_options opt;
        sq_sparse_eigen_defaults(&opt);
        opt.count = 3;
        opt.method = method;
        st = sq_sparse_eigen_solve(ctx, K, M, &opt, &r);
    }
    for (int i = 0; st == SQ_OK && i < 3; i++)
        out[i] = r.omega2[i];
    x = sq_calloc(ctx, N, sizeof *x);
    y = sq_calloc(ctx, N, sizeof *y);
    if (st == SQ_OK && (!x || !y))
        st = SQ_ERR_NOMEM;
    if (st == SQ_OK) {
        for (size_t i = 0; i < N; i++)
            x[i] = 1;
        st = sq_sparse_mul(ctx, M, x, y);
        out[3] = 0;
        for (size_t i = 0; i < N; i++)
            out[3] += y[i];
    }
    if (st == SQ_OK)
        st = sq_sparse_read(ctx, mtx, "mass matrix", &A);
    if (st == SQ_OK) {
        double one[2] = {1, 1}, a[2];
        st = sq_sparse_mul(ctx, A, one, a);
        out[4] = a[0] + a[1];
    }
    free(x);
    free(y);
    sq_sparse_eigen_result_free(&r);
    sq_sparse_builder_free(bk);
    sq_sparse_builder_free(bm);
    sq_sparse_free(K);
    sq_sparse_free(M);
    sq_sparse_free(A);
    return st;
}

int main(void)
{
    /* One thread everywhere: valgrind serialises threads; memory is what is tested. */
    omp_set_num_threads(1);
    openblas_set_num_threads(1);
    char mtx[] = "/tmp/sq_sparse_alloc_XXXXXX";
    int fd = mkstemp(mtx);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    SQ_CHECK(f != NULL, "temporary Matrix Market file");
    if (!f)
        SQ_TEST_DONE();
    fputs("%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 2\n2 1 -1\n2 2 3\n", f);
    fclose(f);
    sq_ctx *ctx = sq_ctx_create();
    sq_ctx_set_threads(ctx, 1);
    const size_t sizes[2] = {600, 40};
    const sq_sparse_eigen_method methods[2] = {SQ_SPARSE_EIGEN_ARPACK, SQ_SPARSE_EIGEN_DENSE};
    for (int v = 0; v < 2; v++) {
        double ref[5], got[5];
        sq_ctx_fail_alloc_after(ctx, -1);
        SQ_CHECK_STATUS(run(ctx, mtx, sizes[v], methods[v], ref), SQ_OK, ctx);
        int failures = 0, done = 0;
        for (long k = 0; !done && k < 400; k++) {
            sq_ctx_fail_alloc_after(ctx, k);
            sq_status st = run(ctx, mtx, sizes[v], methods[v], got);
            SQ_CHECK(st == SQ_OK || st == SQ_ERR_NOMEM, "only success or out of memory");
            if (st != SQ_OK && st != SQ_ERR_NOMEM)
                fprintf(stderr, "k = %ld: status %d: %s\n", k, (int)st, sq_ctx_last_error(ctx));
            failures += st == SQ_ERR_NOMEM;
            if (st != SQ_ERR_NOMEM) {
                done = 1;
                for (int i = 0; i < 5; i++)
                    SQ_CHECK_REL(got[i], ref[i], 1e-12, "the run without a failing allocator");
            }
        }
        sq_ctx_fail_alloc_after(ctx, -1);
        printf("%s: %d allocation failures handled before success\n", v ? "dense" : "arpack",
               failures);
        SQ_CHECK(done && failures > 8, "allocations failed (every stage), then succeeded");
    }
    remove(mtx);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
