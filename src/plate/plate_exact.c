/* plate_exact.c: exact natural modes of an annular (or solid) Kirchhoff plate: roots of the
 * boundary determinant in lambda = k a for each number of nodal diameters n (Leissa,
 * NASA SP-160, 1969, sec. 2.2 and 2.3; Vogel and Skinner, J. Appl. Mech. 32, 1965). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_shared.h"
#include "plate_impl.h"

void sq_plate_result_free(sq_plate_result *m)
{
    if (!m)
        return;
    free(m->modes);
    free(m->rigid);
    memset(m, 0, sizeof *m);
}

typedef struct {
    const sq_disc *disc;
    int n;
    int size;       /* 4 for an annulus, 2 for a solid disc */
    int failed;     /* a Bessel function overflowed */
} det_problem;

/* Boundary matrix at lambda, columns scaled to unit max-norm (positive, continuous
 * scale factors: they move no root).  scale[j] receives each column's factor. */
static int boundary_matrix(const det_problem *p, double lambda, double m[16], double scale[4])
{
    const sq_disc *d = p->disc;
    double a = d->outer_radius, b = d->inner_radius, nu = d->material.poisson_ratio;
    double k = lambda / a, z[4], dz[4];
    double rows[4][4];
    if (p->size == 4) {
        if (!sq_plate_basis(p->n, k, b, a, b, z, dz))
            return 0;
        sq_plate_edge_rows(d->inner_edge, p->n, k, b, a, nu, z, dz, rows[0], rows[1]);
        if (!sq_plate_basis(p->n, k, a, a, b, z, dz))
            return 0;
        sq_plate_edge_rows(d->outer_edge, p->n, k, a, a, nu, z, dz, rows[2], rows[3]);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                m[i * 4 + j] = rows[i][j];
    } else {
        if (!sq_plate_basis(p->n, k, a, a, 0, z, dz))
            return 0;
        sq_plate_edge_rows(d->outer_edge, p->n, k, a, a, nu, z, dz, rows[0], rows[1]);
        /* Solid disc: W = A J_n + C I_n (Y_n and K_n are singular at r = 0). */
        m[0] = rows[0][0];
        m[1] = rows[0][2];
        m[2] = rows[1][0];
        m[3] = rows[1][2];
    }
    int s = p->size;
    for (int j = 0; j < s; j++) {
        double mx = 0;
        for (int i = 0; i < s; i++)
            mx = fmax(mx, fabs(m[i * s + j]));
        scale[j] = mx > 0 ? 1 / mx : 1;
        for (int i = 0; i < s; i++)
            m[i * s + j] *= scale[j];
    }
    return 1;
}

static double det_at(double lambda, void *user)
{
    det_problem *p = user;
    double m[16], scale[4];
    if (!boundary_matrix(p, lambda, m, scale)) {
        p->failed = 1;
        return NAN;
    }
    int s = p->size;
    if (s == 2)
        return m[0] * m[3] - m[1] * m[2];
    gsl_matrix_view A = gsl_matrix_view_array(m, 4, 4);
    gsl_permutation *perm = gsl_permutation_alloc(4);
    int signum;
    gsl_linalg_LU_decomp(&A.matrix, perm, &signum);
    double det = gsl_linalg_LU_det(&A.matrix, signum);
    gsl_permutation_free(perm);
    return det;
}

/* Brent's method to full double precision on a bracket with a sign change. */
static int refine_root(det_problem *p, double lo, double hi, double *root)
{
    gsl_function f = {det_at, p};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s)
        return 0;
    gsl_root_fsolver_set(s, &f, lo, hi);
    int status = GSL_CONTINUE;
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
        gsl_root_fsolver_iterate(s);
        double l = gsl_root_fsolver_x_lower(s), h = gsl_root_fsolver_x_upper(s);
        status = gsl_root_test_interval(l, h, 0, 4 * GSL_DBL_EPSILON);
    }
    *root = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    return status == GSL_SUCCESS && !p->failed;
}

/* Null vector of the boundary matrix at a root (SVD), in the unscaled basis.  Returns
 * the ratio smallest / largest singular value: ~1e-15 at a root, O(1) at a pole. */
static double null_vector(det_problem *p, double lambda, double coef[4])
{
    double m[16], scale[4], v[16], sv[4], work[4];
    if (!boundary_matrix(p, lambda, m, scale))
        return INFINITY;
    int s = p->size;
    gsl_matrix_view A = gsl_matrix_view_array(m, s, s);
    gsl_matrix_view V = gsl_matrix_view_array(v, s, s);
    gsl_vector_view S = gsl_vector_view_array(sv, s), W = gsl_vector_view_array(work, s);
    gsl_linalg_SV_decomp(&A.matrix, &V.matrix, &S.vector, &W.vector);
    double c[4] = {0, 0, 0, 0};
    for (int i = 0; i < s; i++)
        c[i] = gsl_matrix_get(&V.matrix, i, s - 1) * scale[i];
    if (s == 4) {
        memcpy(coef, c, sizeof c);
    } else {
        coef[0] = c[0];
        coef[1] = 0;
        coef[2] = c[1];
        coef[3] = 0;
    }
    return sv[0] > 0 ? sv[s - 1] / sv[0] : INFINITY;
}

/* W(r) from coefficients of the scaled basis used by the boundary matrix. */
static double shape_value(const sq_plate_mode *mode, const sq_disc *d, double r)
{
    double z[4], dz[4];
    if (!sq_plate_basis(mode->nodal_diameters, mode->k, r > 0 ? r : 1e-300, d->outer_radius,
                        d->inner_radius, z, dz))
        return NAN;
    double w = 0;
    for (int i = 0; i < 4; i++)
        w += mode->coef[i] * z[i];
    return w;
}

double sq_plate_mode_shape(const sq_plate_mode *mode, const sq_disc *d, double r)
{
    return shape_value(mode, d, r);
}

#define SQ_SHAPE_SAMPLES 4001

/* Normalise W to unit maximum (positive extreme) and count its nodal circles: sign
 * changes strictly inside (b, a), ignoring the edge values of a clamped/supported edge. */
static sq_status normalise_and_count(sq_ctx *ctx, sq_plate_mode *mode, const sq_disc *d)
{
    double b = d->inner_radius, a = d->outer_radius, big = 0;
    double *vals = sq_malloc(ctx, SQ_SHAPE_SAMPLES, sizeof *vals);
    if (!vals)
        return SQ_ERR_NOMEM;
    for (int i = 0; i < SQ_SHAPE_SAMPLES; i++) {
        double r = b + (a - b) * i / (SQ_SHAPE_SAMPLES - 1);
        vals[i] = shape_value(mode, d, r);
        if (fabs(vals[i]) > fabs(big))
            big = vals[i];
    }
    double f = big != 0 ? 1 / big : 1;
    for (int i = 0; i < 4; i++)
        mode->coef[i] *= f;
    for (int i = 1; i < SQ_SHAPE_SAMPLES - 1; i++)
        vals[i] *= f; /* unit maximum */
    /* inside the edges: a clamped or simply supported edge is a node */
    mode->nodal_circles = sq_sign_changes(vals + 1, SQ_SHAPE_SAMPLES - 2, 1e-9);
    free(vals);
    return SQ_OK;
}

/* Shapes of the first `count` modes of a list, normalised and labelled. */
static sq_status normalise_all(sq_ctx *ctx, sq_plate_mode *modes, size_t count, const sq_disc *d)
{
    sq_status s = SQ_OK;
    for (size_t i = 0; i < count && s == SQ_OK; i++)
        s = normalise_and_count(ctx, &modes[i], d);
    return s;
}

typedef struct {
    sq_ctx *ctx;    /* allocates the list */
    sq_plate_mode *modes;
    size_t count, cap;
} mode_list;

static int push_mode(mode_list *l, const sq_plate_mode *m)
{
    if (l->count == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 32;
        sq_plate_mode *p = sq_realloc(l->ctx, l->modes, cap, sizeof *p);
        if (!p)
            return 0;
        l->modes = p;
        l->cap = cap;
    }
    l->modes[l->count++] = *m;
    return 1;
}

static int accept_root(det_problem *p, double lambda, mode_list *out)
{
    /* The same root reached from two brackets (a sign change and a |det| minimum). */
    for (size_t i = out->count; i-- > 0 && out->modes[i].nodal_diameters == p->n;)
        if (fabs(out->modes[i].k * p->disc->outer_radius - lambda) <= 1e-9 * lambda)
            return 1;
    sq_plate_mode m;
    memset(&m, 0, sizeof m);
    m.nodal_diameters = p->n;
    m.multiplicity = p->n == 0 ? 1 : 2;
    m.k = lambda / p->disc->outer_radius;
    m.lambda2 = lambda * lambda;
    m.frequency_hz = sq_disc_frequency_hz(p->disc, m.lambda2);
    double ratio = null_vector(p, lambda, m.coef);
    if (!(ratio < 1e-7))
        return 1; /* a pole or a spurious sign change: not a mode */
    return push_mode(out, &m); /* shapes are normalised once the list is final */
}

/* Golden-section search for a minimum of |det| in [lo, hi] (for two close roots that
 * leave no sign change between the samples). */
static double min_abs_det(det_problem *p, double lo, double hi, double *at)
{
    const double g = 0.5 * (sqrt(5.0) - 1);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = fabs(det_at(x1, p)), f2 = fabs(det_at(x2, p));
    for (int it = 0; it < 60; it++) {
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = fabs(det_at(x1, p));
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = fabs(det_at(x2, p));
        }
    }
    *at = f1 < f2 ? x1 : x2;
    return det_at(*at, p);
}

/* Every root of the determinant for one n in (lam_lo, lam_hi]. */
static sq_status roots_for_n(sq_ctx *ctx, det_problem *p, double lam_lo, double lam_hi,
                             mode_list *out)
{
    const sq_disc *d = p->disc;
    double width = d->outer_radius / (d->outer_radius - d->inner_radius);
    double step = fmin(0.05, 0.01 * SQ_PI * width); /* ~100 samples per root spacing */
    double x0 = lam_lo, f0 = det_at(x0, p);
    double xm = x0, fm = f0; /* previous sample, for local minima of |det| */
    for (double x1 = x0 + step; x0 < lam_hi; x1 += step) {
        double f1 = det_at(x1, p);
        if (p->failed)
            return sq_error(ctx, SQ_ERR_NOCONV,
                            "Bessel functions overflow for n = %d at lambda = %g: the inner radius "
                            "is too small for this frequency range", p->n, x1);
        double root;
        if (f0 == 0 || (f0 < 0) != (f1 < 0)) {
            if (f0 != 0 && !refine_root(p, x0, x1, &root))
                return sq_error(ctx, SQ_ERR_NOCONV, "root refinement failed for n = %d near lambda = %g",
                                p->n, x0);
            if (f0 == 0)
                root = x0;
            if (root > lam_lo && root <= lam_hi && !accept_root(p, root, out))
                return sq_error(ctx, SQ_ERR_NOMEM, "out of memory");
        } else if (x0 > lam_lo && (fm < 0) == (f0 < 0) && fabs(f0) < fabs(fm) &&
                   fabs(f0) < fabs(f1)) {
            /* |det| has a local minimum at x0 without a sign change: look for a root pair. */
            double at, fmin_ = min_abs_det(p, xm, x1, &at);
            if ((fmin_ < 0) != (f0 < 0) && fmin_ != 0) {
                if (refine_root(p, xm, at, &root) && root <= lam_hi && !accept_root(p, root, out))
                    return sq_error(ctx, SQ_ERR_NOMEM, "out of memory");
                if (refine_root(p, at, x1, &root) && root <= lam_hi && !accept_root(p, root, out))
                    return sq_error(ctx, SQ_ERR_NOMEM, "out of memory");
            }
        }
        xm = x0;
        fm = f0;
        x0 = x1;
        f0 = f1;
    }
    return SQ_OK;
}

static int by_frequency(const void *a, const void *b)
{
    const sq_plate_mode *x = a, *y = b;
    if (x->frequency_hz != y->frequency_hz)
        return x->frequency_hz < y->frequency_hz ? -1 : 1;
    return x->nodal_diameters - y->nodal_diameters;
}

/* Rigid-body motions of a plate free on every edge: translation (n = 0) and tilt (n = 1). */
static sq_status rigid_modes(sq_ctx *ctx, const sq_disc *d, sq_plate_result *out)
{
    int free_plate = d->outer_edge == SQ_EDGE_FREE &&
                     (d->inner_radius == 0 || d->inner_edge == SQ_EDGE_FREE);
    if (!free_plate)
        return SQ_OK;
    out->rigid = sq_calloc(ctx, 2, sizeof *out->rigid);
    if (!out->rigid)
        return SQ_ERR_NOMEM;
    out->rigid_count = 2;
    out->rigid[0].multiplicity = 1;
    out->rigid[1].nodal_diameters = 1;
    out->rigid[1].multiplicity = 2;
    return SQ_OK;
}

/* All modes with lambda <= lam_max, over n = 0 .. until two n in a row have none. */
static sq_status collect(sq_ctx *ctx, const sq_disc *d, int max_n, double lam_max, mode_list *l)
{
    int empty_run = 0;
    for (int n = 0; n <= max_n && empty_run < 2; n++) {
        det_problem p = {d, n, d->inner_radius > 0 ? 4 : 2, 0};
        size_t before = l->count;
        sq_status s = roots_for_n(ctx, &p, 0.05, lam_max, l);
        if (s != SQ_OK)
            return s;
        empty_run = (l->count == before && n >= 2) ? empty_run + 1 : 0;
    }
    return SQ_OK;
}

/* A result for the disc, zeroed, with GSL's abort-on-error handler off. */
static void result_init(sq_plate_result *out, const sq_disc *d)
{
    memset(out, 0, sizeof *out);
    out->disc = *d;
    out->has_shapes = 1;
    sq_gsl_errors_off(); /* the library reports errors; GSL must not abort */
}

sq_status sq_plate_run(sq_ctx *ctx, const sq_disc *d, const sq_plate_options *opt,
                       sq_plate_result *out)
{
    result_init(out, d);
    if (opt->count == 0 && !(opt->fmax_hz > 0))
        return sq_error(ctx, SQ_ERR_INPUT, "give a mode count or a maximum frequency");
    double lam_max = opt->fmax_hz > 0 ? sqrt(sq_disc_lambda2(d, opt->fmax_hz)) : 6.0;
    mode_list l = {ctx, NULL, 0, 0};
    sq_status s = SQ_OK;
    for (;;) {
        l.count = 0;
        if ((s = collect(ctx, d, opt->max_diameters, lam_max, &l)) != SQ_OK)
            break;
        if (opt->fmax_hz > 0 || l.count >= opt->count)
            break;
        if (lam_max > 400) {
            s = sq_error(ctx, SQ_ERR_NOCONV, "found only %zu of %zu modes below lambda = %g",
                         l.count, opt->count, lam_max);
            break;
        }
        lam_max *= 1.5;
    }
    if (s == SQ_OK) {
        qsort(l.modes, l.count, sizeof *l.modes, by_frequency);
        if (opt->count > 0 && l.count > opt->count)
            l.count = opt->count;
        s = normalise_all(ctx, l.modes, l.count, d);
    }
    out->modes = l.modes;
    out->count = l.count;
    if (s == SQ_OK)
        s = rigid_modes(ctx, d, out);
    if (s != SQ_OK)
        sq_plate_result_free(out);
    return s;
}

sq_status sq_plate_modes_of_order(sq_ctx *ctx, const sq_disc *d, int n, size_t count,
                                  sq_plate_result *out)
{
    result_init(out, d);
    mode_list l = {ctx, NULL, 0, 0};
    det_problem p = {d, n, d->inner_radius > 0 ? 4 : 2, 0};
    double lo = 0.05, hi = 8.0 + n;
    sq_status s = SQ_OK;
    while (l.count < count && s == SQ_OK) {
        s = roots_for_n(ctx, &p, lo, hi, &l);
        if (s == SQ_OK && hi > 400)
            s = sq_error(ctx, SQ_ERR_NOCONV, "found only %zu modes with n = %d", l.count, n);
        lo = hi;
        hi *= 1.5;
    }
    out->modes = l.modes;
    out->count = count;
    if (s == SQ_OK)
        s = normalise_all(ctx, l.modes, count, d);
    if (s != SQ_OK)
        sq_plate_result_free(out);
    return s;
}

void sq_plate_mode_residuals(const sq_plate_mode *mode, const sq_disc *d, double res[4])
{
    double a = d->outer_radius, b = d->inner_radius, nu = d->material.poisson_ratio;
    double z[4], dz[4], r0[4], r1[4];
    for (int edge = 0; edge < 2; edge++) {
        double r = edge == 0 ? b : a;
        if (edge == 0 && b == 0) {
            res[0] = res[1] = 0;
            continue;
        }
        sq_plate_basis(mode->nodal_diameters, mode->k, r, a, b, z, dz);
        sq_plate_edge_rows(edge == 0 ? d->inner_edge : d->outer_edge, mode->nodal_diameters,
                           mode->k, r, a, nu, z, dz, r0, r1);
        double s0 = 0, s1 = 0, m0 = 0, m1 = 0;
        for (int i = 0; i < 4; i++) {
            s0 += mode->coef[i] * r0[i];
            s1 += mode->coef[i] * r1[i];
            m0 += fabs(mode->coef[i] * r0[i]);
            m1 += fabs(mode->coef[i] * r1[i]);
        }
        res[2 * edge] = m0 > 0 ? fabs(s0) / m0 : 0;
        res[2 * edge + 1] = m1 > 0 ? fabs(s1) / m1 : 0;
    }
}
