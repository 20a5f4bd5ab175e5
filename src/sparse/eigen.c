/* eigen.c: sq_sparse_eigen_solve: ARPACK dsaupd/dseupd in shift-invert mode 3 (ARPACK Users'
 * Guide, Lehoucq, Sorensen and Yang, SIAM 1998, sec. 3.2.3 and 4.2) with OP =
 * (K - sigma M)^-1 M applied through one CHOLMOD factorisation (supernodal LL', or
 * simplicial LDL' when the shift makes K - sigma M indefinite), then residual checks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <arpack.h>

#include "sparse_impl.h"


void sq_sparse_eigen_defaults(sq_sparse_eigen_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->count = 10;
    opt->sigma = NAN;
    opt->fmin_hz = 0;
    opt->fmax_hz = 0;
    opt->tol = 1e-12;
    opt->max_iterations = 1000;
    opt->method = SQ_SPARSE_EIGEN_AUTO;
}

void sq_sparse_eigen_result_free(sq_sparse_eigen_result *r)
{
    if (!r)
        return;
    free(r->omega2);
    free(r->vectors);
    free(r->residual);
    memset(r, 0, sizeof *r);
}

sq_status sq_sparse_eigen_result_alloc(sq_ctx *ctx, size_t n, size_t count, sq_sparse_eigen_result *out)
{
    out->n = n;
    out->count = count;
    size_t c = count ? count : 1;
    out->omega2 = sq_calloc(ctx, c, sizeof(double));
    out->vectors = sq_calloc(ctx, n * c, sizeof(double));
    out->residual = sq_calloc(ctx, c, sizeof(double));
    if (!out->omega2 || !out->vectors || !out->residual)
        return SQ_ERR_NOMEM;
    return SQ_OK;
}

/* Just below a positive semi-definite spectrum: a small fraction of the largest diagonal
 * ratio, which bounds the order of the highest eigenvalue from below (Rayleigh quotient
 * of a unit vector).  Far below the lowest elastic mode, yet well clear of the rounding
 * (about 1e-16 lambda_max) that leaves rigid-body eigenvalues not exactly zero. */
static sq_status auto_shift(sq_ctx *ctx, const cholmod_sparse *K, const cholmod_sparse *M,
                            double *sigma)
{
    size_t n = K->nrow;
    double *dk = sq_calloc(ctx, n, sizeof *dk), *dm = sq_calloc(ctx, n, sizeof *dm);
    double best = 0;
    sq_status st = SQ_OK;
    if (!dk || !dm) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    const cholmod_sparse *A[2] = {K, M};
    double *d[2] = {dk, dm};
    for (int a = 0; a < 2; a++) {
        const int *Ap = A[a]->p, *Ai = A[a]->i, *Anz = A[a]->nz;
        const double *Ax = A[a]->x;
        for (size_t j = 0; j < n; j++) {
            int end = A[a]->packed ? Ap[j + 1] : Ap[j] + Anz[j];
            for (int k = Ap[j]; k < end; k++)
                if ((size_t)Ai[k] == j)
                    d[a][j] += Ax[k];
        }
    }
    for (size_t j = 0; j < n; j++)
        if (dm[j] > 0 && dk[j] / dm[j] > best)
            best = dk[j] / dm[j];
    *sigma = -1e-9 * (best > 0 ? best : 1.0);
done:
    free(dk);
    free(dm);
    return st;
}

/* A CHOLMOD dense header over caller memory (no copy). */
static cholmod_dense dense_view(double *x, size_t n)
{
    cholmod_dense d;
    memset(&d, 0, sizeof d);
    d.nrow = n;
    d.ncol = 1;
    d.nzmax = n;
    d.d = n;
    d.x = x;
    d.xtype = CHOLMOD_REAL;
    d.dtype = CHOLMOD_DOUBLE;
    return d;
}

/* Upper-triangle (stype 1) form of A: A itself when already upper, else a new copy. */
static cholmod_sparse *upper_of(cholmod_sparse *A, cholmod_common *cc, int *owned)
{
    *owned = 0;
    if (A->stype > 0)
        return A;
    *owned = 1;
    return cholmod_copy(A, 1, 1, cc);
}

/* Symbolic analysis with the given ordering (NULL: CHOLMOD's default strategy). */
static cholmod_factor *analyze(cholmod_sparse *S, int *perm, cholmod_common *cc)
{
    if (!perm)
        return cholmod_analyze(S, cc);
    int nm = cc->nmethods, ord = cc->method[0].ordering, po = cc->postorder;
    cc->nmethods = 1;
    cc->method[0].ordering = CHOLMOD_GIVEN;
    cc->postorder = 1; /* an equivalent reordering: same fill, bigger supernodes */
    cholmod_factor *L = cholmod_analyze_p(S, perm, NULL, 0, cc);
    cc->nmethods = nm;
    cc->method[0].ordering = ord;
    cc->postorder = po;
    return L;
}

/* Factorise S = K - sigma M (upper).  LL' first; LDL' when S is indefinite. */
static sq_status factorise(sq_ctx *ctx, cholmod_sparse *S, int *perm, cholmod_common *cc,
                           double sigma, cholmod_factor **Lout)
{
    cholmod_factor *L = analyze(S, perm, cc);
    if (!L)
        return sq_error(ctx, cc->status == CHOLMOD_OUT_OF_MEMORY ? SQ_ERR_NOMEM : SQ_ERR_LIBRARY,
                        "eigen: CHOLMOD analyze failed (status %d)", cc->status);
    sq_sparse_threads saved;
    sq_sparse_threads_set(&saved, sq_sparse_threads_for(ctx, cc->fl));
    cholmod_factorize(S, L, cc);
    sq_sparse_threads_restore(&saved);
    if (cc->status == CHOLMOD_NOT_POSDEF || L->minor < L->n) {
        /* An indefinite shift (sigma inside the spectrum): LDL' without pivoting works for
         * these matrices unless sigma hits an eigenvalue. */
        cholmod_free_factor(&L, cc);
        int sn = cc->supernodal, fl = cc->final_ll;
        cc->supernodal = CHOLMOD_SIMPLICIAL;
        cc->final_ll = 0;
        L = analyze(S, perm, cc);
        if (L)
            cholmod_factorize(S, L, cc);
        cc->supernodal = sn;
        cc->final_ll = fl;
        if (!L || cc->status != CHOLMOD_OK || L->minor < L->n) {
            cholmod_free_factor(&L, cc);
            return sq_error(ctx, SQ_ERR_SINGULAR,
                            "eigen: K - sigma M is singular for sigma = %g (a shift on an "
                            "eigenvalue, or a mechanism the constraints do not remove)",
                            sigma);
        }
    } else if (cc->status != CHOLMOD_OK) {
        cholmod_free_factor(&L, cc);
        return sq_error(ctx, cc->status == CHOLMOD_OUT_OF_MEMORY ? SQ_ERR_NOMEM : SQ_ERR_LIBRARY,
                        "eigen: CHOLMOD factorisation failed (status %d)", cc->status);
    }
    *Lout = L;
    return SQ_OK;
}

/* Factor of K - sigma M: formed on K's pattern when M's lies inside it (finite elements),
 * else by cholmod_add; ordered on the DOF-block graph when there is one. */
static sq_status shifted_factor(sq_ctx *ctx, cholmod_sparse *Ku, cholmod_sparse *Mu,
                                double sigma, cholmod_common *cc, cholmod_factor **L)
{
    size_t nnz = (size_t)((int *)Ku->p)[Ku->ncol];
    double *Sx = sq_calloc(ctx, nnz ? nnz : 1, sizeof(double));
    if (!Sx)
        return SQ_ERR_NOMEM;
    cholmod_sparse view = *Ku, *S = &view, *added = NULL;
    view.x = Sx;
    if (!sq_sparse_eigen_shift_on_pattern(Ku, Mu, sigma, Sx)) {
        free(Sx);
        Sx = NULL;
        double alpha[2] = {1, 0}, beta[2] = {-sigma, 0};
        S = added = cholmod_add(Ku, Mu, alpha, beta, 1, 1, cc);
        if (!S)
            return sq_error(ctx, SQ_ERR_NOMEM, "eigen: cannot form K - sigma M (status %d)",
                            cc->status);
    }
    int *perm = NULL;
    sq_status st = sq_sparse_eigen_block_ordering(ctx, S, cc, &perm);
    if (st == SQ_OK)
        st = factorise(ctx, S, perm, cc, sigma, L);
    free(perm);
    free(Sx);
    cholmod_free_sparse(&added, cc);
    return st;
}

/* One ARPACK run for nev pairs nearest sigma.  Fills out (ascending, converged only). */
static sq_status arpack_run(sq_ctx *ctx, cholmod_sparse *Mu, cholmod_factor *L,
                            cholmod_common *cc, size_t nev, double sigma, double tol,
                            int maxit, sq_sparse_eigen_result *out)
{
    size_t n = Mu->nrow;
    size_t ncv = 2 * nev + 8;
    if (ncv > n)
        ncv = n;
    int lworkl = (int)(ncv * (ncv + 8));
    double *resid = sq_calloc(ctx, n, sizeof(double));
    double *v = sq_calloc(ctx, n * ncv, sizeof(double));
    double *workd = sq_calloc(ctx, 3 * n, sizeof(double));
    double *workl = sq_calloc(ctx, (size_t)lworkl, sizeof(double));
    double *d = sq_calloc(ctx, ncv, sizeof(double));
    double *z = sq_calloc(ctx, n * nev, sizeof(double));
    int *select = sq_calloc(ctx, ncv, sizeof(int));
    double *tmp = sq_calloc(ctx, n, sizeof(double));
    cholmod_dense *X = NULL, *Y = NULL, *E = NULL;
    sq_status st = SQ_OK;
    if (!resid || !v || !workd || !workl || !d || !z || !select || !tmp) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    int iparam[11] = {0}, ipntr[11] = {0};
    iparam[0] = 1;      /* exact shifts */
    iparam[2] = maxit;
    iparam[6] = 3;      /* shift-invert */
    int ido = 0, info = 0;
    double one[2] = {1, 0}, zero[2] = {0, 0};
    cholmod_dense bview = dense_view(tmp, n);
    for (;;) {
        dsaupd_c(&ido, "G", (int)n, "LM", (int)nev, tol, resid, (int)ncv, v, (int)n, iparam,
                 ipntr, workd, workl, lworkl, &info);
        if (ido == -1 || ido == 1) {
            double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
            cholmod_dense xv = dense_view(x, n);
            if (ido == -1) { /* y = S^-1 M x */
                cholmod_sdmult(Mu, 0, one, zero, &xv, &bview, cc);
            } else {         /* M x is given in workd[ipntr[2]] */
                memcpy(tmp, workd + ipntr[2] - 1, n * sizeof(double));
            }
            if (!cholmod_solve2(CHOLMOD_A, L, &bview, NULL, &X, NULL, &Y, &E, cc)) {
                st = sq_error(ctx, SQ_ERR_LIBRARY, "eigen: CHOLMOD solve failed (status %d)",
                              cc->status);
                goto done;
            }
            memcpy(y, X->x, n * sizeof(double));
        } else if (ido == 2) {
            cholmod_dense xv = dense_view(workd + ipntr[0] - 1, n);
            cholmod_dense yv = dense_view(workd + ipntr[1] - 1, n);
            cholmod_sdmult(Mu, 0, one, zero, &xv, &yv, cc);
        } else {
            break;
        }
    }
    size_t nconv = iparam[4] > 0 ? (size_t)iparam[4] : 0;
    if (nconv > nev)
        nconv = nev;
    if (info < 0 || (info != 0 && info != 1)) {
        st = sq_error(ctx, info == 3 ? SQ_ERR_NOCONV : SQ_ERR_LIBRARY,
                      "eigen: ARPACK dsaupd info %d (n %zu, nev %zu, ncv %zu)", info, n, nev,
                      ncv);
        goto done;
    }
    if (nconv > 0) {
        int einfo = 0;
        dseupd_c(1, "A", select, d, z, (int)n, sigma, "G", (int)n, "LM", (int)nev, tol, resid,
                 (int)ncv, v, (int)n, iparam, ipntr, workd, workl, lworkl, &einfo);
        if (einfo != 0) {
            st = sq_error(ctx, SQ_ERR_LIBRARY, "eigen: ARPACK dseupd info %d", einfo);
            goto done;
        }
    }
    st = sq_sparse_eigen_result_alloc(ctx, n, nconv, out);
    if (st != SQ_OK)
        goto done;
    /* Ascending order (dseupd's order depends on the mode). */
    for (size_t k = 0; k < nconv; k++) {
        size_t best = k;
        for (size_t m = k + 1; m < nconv; m++)
            if (d[m] < d[best])
                best = m;
        double t = d[k];
        d[k] = d[best];
        d[best] = t;
        if (best != k)
            for (size_t i = 0; i < n; i++) {
                double zt = z[i + k * n];
                z[i + k * n] = z[i + best * n];
                z[i + best * n] = zt;
            }
        out->omega2[k] = d[k];
    }
    memcpy(out->vectors, z, n * nconv * sizeof(double));
    out->converged = nconv;
    if (info == 1 || nconv < nev)
        st = sq_error(ctx, SQ_ERR_NOCONV,
                      "eigen: ARPACK converged %zu of %zu eigenpairs in %d restarts "
                      "(raise max_iterations or loosen tol)",
                      nconv, nev, iparam[2]);
done:
    cholmod_free_dense(&X, cc);
    cholmod_free_dense(&Y, cc);
    cholmod_free_dense(&E, cc);
    SQ_FREE_ALL(resid, v, workd, workl, d, z, select, tmp);
    return st;
}

/* M-normalise each vector and compute its residual against the caller's K and M.  The
 * products take the vectors a block at a time: CHOLMOD's sdmult reads the matrix once per
 * four columns, not once per vector. */
enum { FINISH_BLOCK = 8 };
static sq_status finish_pairs(sq_ctx *ctx, cholmod_sparse *K, cholmod_sparse *M,
                              cholmod_common *cc, sq_sparse_eigen_result *out)
{
    size_t n = out->n;
    double *kx = sq_calloc(ctx, n * FINISH_BLOCK, sizeof(double));
    double *mx = sq_calloc(ctx, n * FINISH_BLOCK, sizeof(double));
    if (!kx || !mx) {
        free(kx);
        free(mx);
        return SQ_ERR_NOMEM;
    }
    double knorm = cholmod_norm_sparse(K, 1, cc);
    double one[2] = {1, 0}, zero[2] = {0, 0};
    for (size_t k0 = 0; k0 < out->count; k0 += FINISH_BLOCK) {
        size_t nb = out->count - k0 < FINISH_BLOCK ? out->count - k0 : FINISH_BLOCK;
        cholmod_dense xv = dense_view(out->vectors + k0 * n, n), mv = dense_view(mx, n);
        cholmod_dense kv = dense_view(kx, n);
        xv.ncol = mv.ncol = kv.ncol = nb;
        xv.nzmax = mv.nzmax = kv.nzmax = n * nb;
        cholmod_sdmult(M, 0, one, zero, &xv, &mv, cc);
        cholmod_sdmult(K, 0, one, zero, &xv, &kv, cc);
        for (size_t b = 0; b < nb; b++) {
            size_t k = k0 + b;
            double *x = out->vectors + k * n, *xm = mx + b * n, *xk = kx + b * n;
            double xmx = 0;
            for (size_t i = 0; i < n; i++)
                xmx += x[i] * xm[i];
            double s = xmx > 0 ? 1 / sqrt(xmx) : 1;
            double big = 0;
            size_t ibig = 0;
            for (size_t i = 0; i < n; i++)
                if (fabs(x[i]) > big) {
                    big = fabs(x[i]);
                    ibig = i;
                }
            /* A reproducible sign: the largest component positive. */
            if (x[ibig] < 0)
                s = -s;
            double lam = out->omega2[k], rr = 0, kk = 0, xx = 0;
            for (size_t i = 0; i < n; i++) {
                x[i] *= s;
                double xki = xk[i] * s, r = xki - lam * xm[i] * s;
                rr += r * r;
                kk += xki * xki;
                xx += x[i] * x[i];
            }
            double den = sqrt(kk);
            if (den < 1e-8 * knorm * sqrt(xx)) /* a zero-frequency pair */
                den = knorm * sqrt(xx);
            out->residual[k] = den > 0 ? sqrt(rr) / den : sqrt(rr);
        }
    }
    free(kx);
    free(mx);
    return SQ_OK;
}

static sq_status check_matrix(sq_ctx *ctx, const cholmod_sparse *A, const char *name, size_t n)
{
    if (!A)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: %s is NULL", name);
    if (A->nrow != n || A->ncol != n)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: %s is %zu x %zu, want %zu x %zu", name,
                        A->nrow, A->ncol, n, n);
    if (A->xtype != CHOLMOD_REAL || A->dtype != CHOLMOD_DOUBLE || A->itype != CHOLMOD_INT)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "eigen: %s must be real double with int indices (cholmod_start)", name);
    return SQ_OK;
}

sq_status sq_sparse_eigen_solve(sq_ctx *ctx, const sq_sparse *K, const sq_sparse *M,
                                const sq_sparse_eigen_options *opt, sq_sparse_eigen_result *out)
{
    if (!out)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: no result");
    memset(out, 0, sizeof *out);
    if (!K || !M)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: %s is NULL", K ? "M" : "K");
    cholmod_common cc;
    sq_sparse_common_start(&cc);
    sq_status st = sq_sparse_eigen_solve_cholmod(ctx, K->A, M->A, &cc, opt, out);
    cholmod_finish(&cc);
    return st;
}

sq_status sq_sparse_eigen_solve_cholmod(sq_ctx *ctx, cholmod_sparse *K, cholmod_sparse *M,
                                        cholmod_common *cc, const sq_sparse_eigen_options *opt,
                                        sq_sparse_eigen_result *out)
{
    if (!out)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: no result");
    memset(out, 0, sizeof *out);
    if (!K || !cc)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: K or the CHOLMOD common is NULL");
    sq_sparse_eigen_options defaults;
    if (!opt) {
        sq_sparse_eigen_defaults(&defaults);
        opt = &defaults;
    }
    size_t n = K->nrow;
    sq_status st = check_matrix(ctx, K, "K", n);
    if (st == SQ_OK)
        st = check_matrix(ctx, M, "M", n);
    if (st != SQ_OK)
        return st;
    if (n == 0)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: empty problem (0 unknowns)");
    sq_sparse_eigen_want want = {0};
    want.band = opt->fmax_hz > 0;
    if (want.band) {
        if (!(opt->fmin_hz >= 0) || !(opt->fmin_hz <= opt->fmax_hz))
            return sq_error(ctx, SQ_ERR_INPUT,
                            "eigen: band fmin_hz = %g, fmax_hz = %g: want 0 <= fmin <= fmax",
                            opt->fmin_hz, opt->fmax_hz);
        want.lo = opt->fmin_hz > 0 ? pow((2 * SQ_PI) * opt->fmin_hz, 2) : -INFINITY;
        want.hi = pow((2 * SQ_PI) * opt->fmax_hz, 2);
    } else {
        if (opt->count == 0 || opt->count > n)
            return sq_error(ctx, SQ_ERR_INPUT,
                            "eigen: %zu eigenpairs requested of a problem with %zu unknowns "
                            "(accepted 1 to %zu)",
                            opt->count, n, n);
        want.count = opt->count;
    }
    if (!(opt->tol >= 0) || opt->max_iterations < 1)
        return sq_error(ctx, SQ_ERR_INPUT, "eigen: tol = %g (want >= 0), max_iterations = %d "
                        "(want >= 1)", opt->tol, opt->max_iterations);
    want.sigma = opt->sigma;
    if (isnan(want.sigma) && (st = auto_shift(ctx, K, M, &want.sigma)) != SQ_OK)
        return st;

    int dense = opt->method == SQ_SPARSE_EIGEN_DENSE;
    if (opt->method == SQ_SPARSE_EIGEN_AUTO)
        dense = n <= 400 || (!want.band && 2 * want.count + 8 > n && n <= 4000);
    int print = cc->print;
    cc->print = 0; /* the library never prints */
    if (dense) {
        st = sq_sparse_eigen_dense(ctx, K, M, &want, out);
    } else if (!want.band && want.count + 1 >= n) {
        st = sq_error(ctx, SQ_ERR_INPUT,
                      "eigen: ARPACK computes at most n - 2 = %zu of %zu eigenpairs (asked %zu)",
                      n - 2, n, want.count);
    } else {
        int ko = 0, mo = 0;
        cholmod_sparse *Ku = upper_of(K, cc, &ko), *Mu = upper_of(M, cc, &mo);
        cholmod_factor *L = NULL;
        if (!Ku || !Mu)
            st = sq_error(ctx, SQ_ERR_NOMEM, "eigen: cannot copy K or M (status %d)",
                          cc->status);
        else
            st = shifted_factor(ctx, Ku, Mu, want.sigma, cc, &L);
        if (st == SQ_OK)
            st = sq_progress(ctx, 0.3, "eigen");
        /* One thread for the Lanczos phase: its triangular solves and vector updates are
         * memory-bound level-2 calls, which idle threads only slow down (they spin between
         * calls and take the core from the solve). */
        sq_sparse_threads saved;
        sq_sparse_threads_set(&saved, 1);
        if (st == SQ_OK && !want.band) {
            st = arpack_run(ctx, Mu, L, cc, want.count, want.sigma, opt->tol,
                            opt->max_iterations, out);
        } else if (st == SQ_OK) {
            /* Band: widen the request until the highest pair found lies above the band. */
            size_t nev = n - 2 < 20 ? n - 2 : 20;
            for (;;) {
                sq_sparse_eigen_result_free(out);
                st = arpack_run(ctx, Mu, L, cc, nev, want.sigma, opt->tol, opt->max_iterations,
                                out);
                if (st != SQ_OK || out->count == 0 || out->omega2[out->count - 1] > want.hi ||
                    nev >= n - 2)
                    break;
                nev = 2 * nev < n - 2 ? 2 * nev : n - 2;
            }
            if (st == SQ_OK) { /* keep the band only */
                size_t m = 0;
                for (size_t k = 0; k < out->count; k++)
                    if (out->omega2[k] >= want.lo && out->omega2[k] <= want.hi) {
                        out->omega2[m] = out->omega2[k];
                        memmove(out->vectors + m * n, out->vectors + k * n, n * sizeof(double));
                        m++;
                    }
                out->count = m;
                out->converged = m;
            }
        }
        sq_sparse_threads_restore(&saved);
        cholmod_free_factor(&L, cc);
        if (ko)
            cholmod_free_sparse(&Ku, cc);
        if (mo)
            cholmod_free_sparse(&Mu, cc);
    }
    cc->print = print;
    if (out->omega2 && (st == SQ_OK || st == SQ_ERR_NOCONV)) {
        sq_status fs = finish_pairs(ctx, K, M, cc, out);
        if (fs != SQ_OK)
            st = fs;
    }
    if (st == SQ_ERR_NOMEM && !*sq_ctx_last_error(ctx))
        sq_error(ctx, st, "eigen: out of memory for %zu unknowns", n);
    return st;
}
