/* stability.c: linear stability of steady sliding: the equilibrium of the sliding equations
 * (Newton with minimum-norm least squares by the SVD, Golub & Van Loan, Matrix Computations,
 * 4th ed., sec. 5.5), their Jacobian there (central differences, exact for the linear part
 * up to rounding), and its eigenvalues (LAPACK dgeev).  Lyapunov's indirect method; see
 * docs/theory-dyn.md. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <lapacke.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core_shared.h"
#include "dyn_impl.h"

void sq_dyn_stability_defaults(sq_dyn_stability_options *opt)
{
    opt->max_iterations = 100;
}

void sq_dyn_stability_result_free(sq_dyn_stability_result *r)
{
    if (!r)
        return;
    free(r->x_eq);
    free(r->normal_eq);
    free(r->eig);
    memset(r, 0, sizeof *r);
}

static int cmp_eig(const void *pa, const void *pb)
{
    const sq_dyn_eigen *a = pa, *b = pb;
    if (a->imag != b->imag)
        return a->imag < b->imag ? -1 : 1;
    return a->real < b->real ? 1 : a->real > b->real ? -1 : 0;
}

/* Accelerations of the sliding equations at state y (length 2(n+1)) into a (n+1). */
static int slide(dyn_sys *S, const double *y, unsigned char *mode, signed char *dir, double *a)
{
    return dyn_accel(S, 0, y, mode, dir, a);
}

/* Minimum-norm least-squares solution of the n x n system J x = b (J row-major, destroyed;
 * b replaced by x), singular values below 1e-12 of the largest taken as zero (LAPACK
 * dgelsd's rcond).  GSL's SVD (with its own reference BLAS) rather than dgelsd: dgelsd's
 * dgemm takes OpenBLAS's global buffer lock, which two sweep threads then contend for.
 * V (n x n), s, work and x (n each) are scratch.  0, or -1 when the SVD failed. */
static int min_norm_solve(int n, double *J, double *b, double *V, double *s, double *work,
                          double *x)
{
    sq_gsl_errors_off();
    gsl_matrix_view U = gsl_matrix_view_array(J, (size_t)n, (size_t)n);
    gsl_matrix_view Vm = gsl_matrix_view_array(V, (size_t)n, (size_t)n);
    gsl_vector_view sv = gsl_vector_view_array(s, (size_t)n),
                    wv = gsl_vector_view_array(work, (size_t)n),
                    bv = gsl_vector_view_array(b, (size_t)n),
                    xv = gsl_vector_view_array(x, (size_t)n);
    if (gsl_linalg_SV_decomp(&U.matrix, &Vm.matrix, &sv.vector, &wv.vector) != GSL_SUCCESS)
        return -1;
    for (int i = 1; i < n; i++) /* s is sorted, largest first */
        if (s[i] <= 1e-12 * s[0])
            s[i] = 0;
    if (gsl_linalg_SV_solve(&U.matrix, &Vm.matrix, &sv.vector, &bv.vector, &xv.vector) !=
        GSL_SUCCESS)
        return -1;
    memcpy(b, x, (size_t)n * sizeof *b);
    return 0;
}

/* The displacement scale of the difference steps: lchar or the largest |y_j|. */
static double length_scale(const double *y, int n, double lchar)
{
    double xs = lchar;
    for (int j = 0; j < n; j++)
        xs = fmax(xs, fabs(y[j]));
    return xs;
}

/* Central difference of the sliding accelerations with respect to state slot `slot` (step
 * h): column i of the n accelerations into col[i * stride].  yp, ap, am are workspace. */
static void diff_column(dyn_sys *S, const double *y, int ny, int slot, double h,
                        unsigned char *mode, signed char *dir, double *yp, double *ap,
                        double *am, double *col, int stride)
{
    memcpy(yp, y, (size_t)ny * sizeof *y);
    yp[slot] = y[slot] + h;
    slide(S, yp, mode, dir, ap);
    yp[slot] = y[slot] - h;
    slide(S, yp, mode, dir, am);
    for (int i = 0; i < S->n; i++)
        col[i * stride] = (ap[i] - am[i]) / (2 * h);
}

sq_status sq_dyn_stability_run(sq_ctx *ctx, const sq_dyn_model *m,
                               const sq_dyn_stability_options *opt, sq_dyn_stability_result *r)
{
    memset(r, 0, sizeof *r);
    sq_dyn_stability_options defaults;
    sq_dyn_stability_defaults(&defaults);
    const int max_iterations = opt ? opt->max_iterations : defaults.max_iterations;
    for (size_t i = 0; i < m->nfriction; i++)
        if (m->frictions[i].speed == 0)
            return sq_error(ctx, SQ_ERR_INPUT,
                            "friction %s: speed = 0 m/s: there is no steady sliding to linearise",
                            m->frictions[i].name);
    char names[512];
    size_t nuns = 0;
    sq_status su = sq_dyn_unsupported(ctx, m, names, sizeof names, &nuns);
    if (su != SQ_OK)
        return su;
    if (nuns > 0)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "no steady-sliding equilibrium: dof(s) %s have no spring to ground and "
                        "carry a net force, so they accelerate for ever; give them a ground "
                        "spring ([spring NAME] with dofs = one dof)", names);
    dyn_sys S;
    sq_status st = dyn_sys_build(ctx, m, &S);
    if (st != SQ_OK)
        return st;
    const int n = S.n, n1 = n + 1, ny = 2 * n1, N2 = 2 * n;
    double *w = sq_calloc(ctx, (size_t)(4 * ny + 4 * n1 + n * n + 4 * N2 * N2 + 4 * N2 + 8),
                          sizeof *w);
    unsigned char *mode = sq_calloc(ctx, (size_t)S.nc + 1, 1);
    signed char *dir = sq_calloc(ctx, (size_t)S.nc + 1, 1);
    if (!w || !mode || !dir) {
        st = SQ_ERR_NOMEM;
        goto fail;
    }
    double *y = w, *yp = y + ny, *a = yp + ny, *ap = a + n1, *am = ap + n1, *J = am + n1;
    double *rhs = J + n * n, *A = rhs + n1, *wr = A + N2 * N2, *wi = wr + N2, *sv = wi + N2;
    for (int i = 0; i < S.nc; i++) {
        mode[i] = SQ_DYN_SLIP;
        dir[i] = S.c[i].speed > 0 ? 1 : -1;
    }
    /* length scale for the difference steps: the static deflection force / stiffness */
    double fsum = 0, ksum = 0;
    for (size_t i = 0; i < m->nforce; i++)
        fsum += fabs(m->forces[i].ntable ? m->forces[i].f[0] : m->forces[i].value);
    for (size_t i = 0; i < m->nfriction; i++)
        fsum += fabs(m->frictions[i].preload);
    for (size_t i = 0; i < m->nspring; i++)
        ksum += fabs(m->springs[i].stiffness);
    const double lchar = fsum > 0 && ksum > 0 ? fsum / ksum : 1;
    double vscale = 1e-9;
    for (int i = 0; i < S.nc; i++)
        vscale = fmax(vscale, fabs(S.c[i].speed));
    /* Newton on a(x, v = 0) = 0, minimum-norm steps (rigid modes without force) */
    int converged = 0;
    for (int it = 0; it < max_iterations && !converged; it++) {
        if (slide(&S, y, mode, dir, a)) {
            st = sq_error(ctx, SQ_ERR_SINGULAR, "singular contact constraint");
            goto fail;
        }
        double xs = length_scale(y, n, lchar);
        for (int j = 0; j < n; j++)
            diff_column(&S, y, ny, j, 1e-6 * (fabs(y[j]) + xs), mode, dir, yp, ap, am, J + j, n);
        for (int i = 0; i < n; i++)
            rhs[i] = -a[i];
        /* the eigenvalue arrays are free until the Newton iteration ends */
        if (min_norm_solve(n, J, rhs, A, wr, wi, sv) != 0) {
            st = sq_error(ctx, SQ_ERR_LIBRARY, "the SVD failed in the equilibrium solve");
            goto fail;
        }
        double step = 0;
        for (int j = 0; j < n; j++) {
            y[j] += rhs[j];
            step = fmax(step, fabs(rhs[j]));
        }
        converged = step <= 1e-13 * xs || step == 0;
    }
    if (!converged) {
        st = sq_error(ctx, SQ_ERR_NOCONV, "Newton did not find the steady-sliding equilibrium in "
                                          "%d iterations", max_iterations);
        goto fail;
    }
    slide(&S, y, mode, dir, a);
    r->ndof = (size_t)n;
    r->ncontact = (size_t)S.nc;
    r->x_eq = sq_calloc(ctx, (size_t)n1, sizeof *r->x_eq);
    r->normal_eq = sq_calloc(ctx, (size_t)S.nc + 1, sizeof *r->normal_eq);
    r->eig = sq_calloc(ctx, (size_t)N2 + 1, sizeof *r->eig);
    if (!r->x_eq || !r->normal_eq || !r->eig) {
        st = SQ_ERR_NOMEM;
        goto fail;
    }
    memcpy(r->x_eq, y, (size_t)n * sizeof *y);
    memcpy(r->normal_eq, S.N, (size_t)S.nc * sizeof *S.N);
    /* first-order Jacobian A = [[0, I], [da/dx, da/dv]] */
    double xs = length_scale(y, n, lchar);
    memset(A, 0, (size_t)(N2 * N2) * sizeof *A);
    for (int j = 0; j < n; j++)
        A[j * N2 + n + j] = 1;
    for (int j = 0; j < n; j++)
        for (int part = 0; part < 2; part++) {
            int slot = part ? n1 + j : j;
            double h = part ? 1e-6 * vscale : 1e-6 * (fabs(y[j]) + xs);
            diff_column(&S, y, ny, slot, h, mode, dir, yp, ap, am, A + n * N2 + part * n + j, N2);
        }
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', N2, A, N2, wr, wi, NULL, 1, NULL, 1) != 0) {
        st = sq_error(ctx, SQ_ERR_NOCONV, "LAPACK dgeev did not converge");
        goto fail;
    }
    double smax = 0;
    r->max_real = -INFINITY;
    for (int k = 0; k < N2; k++) {
        smax = fmax(smax, hypot(wr[k], wi[k]));
        r->max_real = fmax(r->max_real, wr[k]);
        if (wi[k] < 0)
            continue;
        sq_dyn_eigen *e = &r->eig[r->neig++];
        double mod = hypot(wr[k], wi[k]);
        e->real = wr[k];
        e->imag = wi[k];
        e->frequency_hz = wi[k] / (2 * SQ_PI);
        e->damping_ratio = mod > 0 ? -wr[k] / mod : 0;
    }
    qsort(r->eig, r->neig, sizeof *r->eig, cmp_eig);
    /* rounding of the difference Jacobian: about 1e-8 of the largest |s| */
    double tol = 1e-8 * smax;
    r->marginal = fabs(r->max_real) <= tol;
    r->stable = r->max_real <= tol;
    free(w);
    free(mode);
    free(dir);
    dyn_sys_free(&S);
    return SQ_OK;
fail:
    free(w);
    free(mode);
    free(dir);
    dyn_sys_free(&S);
    sq_dyn_stability_result_free(r);
    return st;
}
