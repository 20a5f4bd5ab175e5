/* test_sparse_eigen.c: sq_sparse_eigen_solve against closed-form spectra of linear bar elements.
 * Reference: the fixed-fixed and free-free discrete bar with consistent mass has
 * lambda_k = (6 / h^2) (1 - cos t_k) / (2 + cos t_k) (c = 1), t_k = k pi / (N + 1) for N
 * interior nodes (fixed-fixed) and t_k = k pi / (N - 1), k = 0.., for N nodes (free-free):
 * the Fourier modes sin(i t_k) / cos(i t_k) diagonalise both tridiagonal Toeplitz matrices
 * (Hughes, The Finite Element Method, 2000, sec. 9.2 and 7.7). */
#include <math.h>
#include <stdlib.h>

#include "squeal/sq_sparse.h"
#include "sq_test.h"

#define PI 3.14159265358979323846

/* Bar of N nodes on unit length elements h: stiffness (EA/h)[1 -1; -1 1], mass
 * (rho A h / 6)[2 1; 1 2] with E = A = rho = 1.  fixed: drop the two end nodes (N interior
 * nodes).  stype 1 = upper, -1 = lower, 0 = full. */
static void bar(sq_ctx *ctx, size_t N, int fixed, int stype, double h, sq_sparse **K,
                sq_sparse **M)
{
    size_t cap = 4 * N + 4, nk = 0;
    int *ti = malloc(cap * sizeof *ti), *tj = malloc(cap * sizeof *tj);
    double *tk = malloc(cap * sizeof *tk), *tm = malloc(cap * sizeof *tm);
    size_t nel = fixed ? N + 1 : N - 1;
    for (size_t e = 0; e < nel; e++) {
        long a = fixed ? (long)e - 1 : (long)e, b = a + 1; /* node numbers, -1/N dropped */
        long idx[2] = {a, b};
        double ke[2][2] = {{1 / h, -1 / h}, {-1 / h, 1 / h}};
        double me[2][2] = {{h / 3, h / 6}, {h / 6, h / 3}};
        for (int p = 0; p < 2; p++)
            for (int q = 0; q < 2; q++) {
                long i = idx[p], j = idx[q];
                if (i < 0 || j < 0 || i >= (long)N || j >= (long)N)
                    continue;
                if ((stype > 0 && i > j) || (stype < 0 && i < j))
                    continue;
                ti[nk] = (int)i, tj[nk] = (int)j, tk[nk] = ke[p][q], tm[nk++] = me[p][q];
            }
    }
    sq_sparse_from_triplets(ctx, N, N, nk, ti, tj, tk, (sq_sparse_storage)stype, K);
    sq_sparse_from_triplets(ctx, N, N, nk, ti, tj, tm, (sq_sparse_storage)stype, M);
    free(ti);
    free(tj);
    free(tk);
    free(tm);
}

static double exact(size_t k, size_t N, int fixed, double h)
{
    double t = fixed ? (double)(k + 1) * PI / (double)(N + 1) : (double)k * PI / (double)(N - 1);
    return 6 / (h * h) * (1 - cos(t)) / (2 + cos(t));
}

static void check_lowest(sq_ctx *ctx, size_t N, int fixed, int stype,
                         sq_sparse_eigen_method method, size_t count)
{
    double h = 1.0 / (double)(fixed ? N + 1 : N - 1);
    sq_sparse *K, *M;
    bar(ctx, N, fixed, stype, h, &K, &M);
    sq_sparse_eigen_options opt;
    sq_sparse_eigen_defaults(&opt);
    opt.count = count;
    opt.method = method;
    sq_sparse_eigen_result r;
    SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_OK, ctx);
    SQ_CHECK(r.count == count && r.converged == count, "all requested pairs");
    for (size_t k = 0; k < r.count; k++) {
        double want = exact(k, N, fixed, h);
        if (want < 1e-12)
            SQ_CHECK_ABS(r.omega2[k], 0, 1e-8, "free-free rigid mode lambda = 0");
        else
            SQ_CHECK_REL(r.omega2[k], want, 1e-9, "closed-form discrete bar spectrum");
        SQ_CHECK(r.residual[k] < 1e-8, "small residual ||Kx - lambda Mx|| / ||Kx||");
    }
    /* M-orthonormality: x_0' M x_0 = 1 and x_0' M x_1 = 0 (definition). */
    if (r.count >= 2) {
        double *x0 = r.vectors, *x1 = r.vectors + N;
        double *X = malloc(N * sizeof *X), *Y = malloc(N * sizeof *Y);
        for (size_t i = 0; i < N; i++)
            X[i] = x0[i];
        sq_sparse_mul(ctx, M, X, Y);
        double m00 = 0, m01 = 0;
        for (size_t i = 0; i < N; i++) {
            m00 += x0[i] * Y[i];
            m01 += x1[i] * Y[i];
        }
        SQ_CHECK_REL(m00, 1, 1e-10, "M-normalised vectors");
        SQ_CHECK_ABS(m01, 0, 1e-9, "M-orthogonal vectors");
        free(X);
        free(Y);
    }
    sq_sparse_eigen_result_free(&r);
    sq_sparse_free(K);
    sq_sparse_free(M);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();

    /* ARPACK shift-invert on a supernodal LL' factorisation, every storage form. */
    check_lowest(ctx, 2000, 1, 1, SQ_SPARSE_EIGEN_ARPACK, 12);
    check_lowest(ctx, 2000, 1, -1, SQ_SPARSE_EIGEN_ARPACK, 12);
    check_lowest(ctx, 600, 1, 0, SQ_SPARSE_EIGEN_AUTO, 8);
    /* Free-free: singular K, automatic negative shift, one zero eigenvalue. */
    check_lowest(ctx, 1500, 0, 1, SQ_SPARSE_EIGEN_ARPACK, 6);
    /* The dense path, including every eigenvalue of a small problem. */
    check_lowest(ctx, 60, 1, 1, SQ_SPARSE_EIGEN_DENSE, 60);
    check_lowest(ctx, 60, 0, -1, SQ_SPARSE_EIGEN_AUTO, 10);

    /* A shift inside the spectrum (indefinite K - sigma M, LDL'): the six nearest pairs. */
    {
        size_t N = 2000;
        double h = 1.0 / (double)(N + 1);
        sq_sparse *K, *M;
        bar(ctx, N, 1, 1, h, &K, &M);
        sq_sparse_eigen_options opt;
        sq_sparse_eigen_defaults(&opt);
        opt.method = SQ_SPARSE_EIGEN_ARPACK;
        opt.count = 6;
        opt.sigma = 0.5 * (exact(100, N, 1, h) + exact(101, N, 1, h));
        sq_sparse_eigen_result r;
        SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_OK, ctx);
        SQ_CHECK(r.count == 6, "six pairs");
        for (size_t k = 0; k < r.count; k++)
            SQ_CHECK_REL(r.omega2[k], exact(98 + k, N, 1, h), 1e-9, "closed-form bar spectrum");
        sq_sparse_eigen_result_free(&r);
        sq_sparse_free(K);
        sq_sparse_free(M);
    }

    /* Band mode: every lambda in [f(lo), f(hi)]; the count follows from the closed form. */
    for (int method = SQ_SPARSE_EIGEN_ARPACK; method <= SQ_SPARSE_EIGEN_DENSE; method++) {
        size_t N = method == SQ_SPARSE_EIGEN_ARPACK ? 1200 : 200;
        double h = 1.0 / (double)(N + 1);
        sq_sparse *K, *M;
        bar(ctx, N, 1, 1, h, &K, &M);
        sq_sparse_eigen_options opt;
        sq_sparse_eigen_defaults(&opt);
        opt.method = (sq_sparse_eigen_method)method;
        opt.fmin_hz = sqrt(exact(4, N, 1, h)) / (2 * PI) * 0.999;  /* from the 5th */
        opt.fmax_hz = sqrt(exact(40, N, 1, h)) / (2 * PI) * 1.001; /* to the 41st */
        sq_sparse_eigen_result r;
        SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_OK, ctx);
        SQ_CHECK(r.count == 37, "band holds modes 5..41 of the closed form");
        for (size_t k = 0; k < r.count; k++)
            SQ_CHECK_REL(r.omega2[k], exact(k + 4, N, 1, h), 1e-9, "closed-form bar spectrum");
        sq_sparse_eigen_result_free(&r);

        /* Bad input: more pairs than unknowns; a band upside down. */
        opt.fmax_hz = 0;
        opt.count = N + 1;
        SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_ERR_INPUT, ctx);
        sq_sparse_eigen_result_free(&r);
        opt.count = 5;
        opt.fmin_hz = 10;
        opt.fmax_hz = 5;
        SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_ERR_INPUT, ctx);
        sq_sparse_eigen_result_free(&r);
        sq_sparse_free(K);
        sq_sparse_free(M);
    }

    /* Non-convergence is reported with the converged count, never hidden (a shift above the
     * spectrum: an indefinite, LDL'-factorised K - sigma M and a slowly converging cluster). */
    {
        size_t N = 3000;
        double h = 1.0 / (double)(N + 1);
        sq_sparse *K, *M;
        bar(ctx, N, 1, 1, h, &K, &M);
        sq_sparse_eigen_options opt;
        sq_sparse_eigen_defaults(&opt);
        opt.method = SQ_SPARSE_EIGEN_ARPACK;
        opt.count = 20;
        opt.sigma = 12.5 / (h * h); /* above the clustered top of the spectrum (12 / h^2) */
        opt.max_iterations = 1;
        opt.tol = 1e-15;
        sq_sparse_eigen_result r;
        SQ_CHECK_STATUS(sq_sparse_eigen_solve(ctx, K, M, &opt, &r), SQ_ERR_NOCONV, ctx);
        SQ_CHECK(r.converged < 20 && r.count == r.converged, "converged count reported");
        printf("non-convergence case: %zu of 20 converged\n", r.converged);
        for (size_t k = 0; k < r.count; k++)
            SQ_CHECK(r.residual[k] < 1e-6, "the pairs returned are converged ones");
        sq_sparse_eigen_result_free(&r);
        /* A shift on an eigenvalue: K - sigma M singular. */
        sq_sparse_eigen_defaults(&opt);
        opt.method = SQ_SPARSE_EIGEN_ARPACK;
        opt.count = 3;
        opt.sigma = 0;
        sq_sparse_free(K);
        sq_sparse_free(M);
        bar(ctx, N, 0, 1, 1.0 / (double)(N - 1), &K, &M); /* free-free: K singular */
        sq_status st = sq_sparse_eigen_solve(ctx, K, M, &opt, &r);
        /* Rounding may leave the zero pivot tiny but nonzero: then the rigid mode must come
         * out at lambda = 0 all the same. */
        if (st == SQ_OK)
            SQ_CHECK_ABS(r.omega2[0], 0, 1e-6, "rigid mode at sigma = 0");
        else
            SQ_CHECK_STATUS(st, SQ_ERR_SINGULAR, ctx);
        sq_sparse_eigen_result_free(&r);
        sq_sparse_free(K);
        sq_sparse_free(M);
    }
    sq_sparse_eigen_result_free(NULL);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
