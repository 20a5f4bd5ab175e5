/* fd_stencil.c: the polar biharmonic lap_h(lap_h w) by central differences with ghost
 * nodes for clamped, simply supported and free edges (derivation: docs/theory-fd.md;
 * edge conditions after Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, 1959,
 * sec. 62, and Leissa, NASA SP-160, eq. 2.5-2.8).
 *
 * Every grid quantity is a linear form in the nodal deflections of one ray whose
 * coefficients are polynomials in s, the symbol of the periodic theta second difference
 * T = delta_theta^2 / dtheta^2.  Because the scheme is invariant under rotation by dtheta,
 * the 2-D operator is exactly sum_p radial[p] (x) T^p, and ghost values that depend on
 * theta neighbours (the twisting term of V_r) are just higher powers of s. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"

#define WIN 16 /* a form spans at most WIN consecutive radial indices */
#define NP 4   /* powers s^0 .. s^3 (the result must stop at s^2) */

typedef struct {
    long lo;             /* radial index of c[0] */
    double c[WIN][NP];   /* coefficient of s^p w_(lo + m) */
} form;

typedef struct {
    const sq_fd_model *m;
    int overflow;        /* a term fell outside a window (a bug, reported as internal) */
} ctx_t;

static void form_init(form *f, long center)
{
    memset(f, 0, sizeof *f);
    f->lo = center - WIN / 2;
}

/* y += a s^ds x */
static void form_add(ctx_t *c, form *y, double a, const form *x, int ds)
{
    for (int k = 0; k < WIN; k++) {
        for (int p = 0; p < NP; p++) {
            double v = x->c[k][p];
            if (v == 0)
                continue;
            long idx = x->lo + k - y->lo;
            if (idx < 0 || idx >= WIN || p + ds >= NP) {
                c->overflow = 1;
                continue;
            }
            y->c[idx][p + ds] += a * v;
        }
    }
}

static void form_unit(form *f, long k)
{
    form_init(f, k);
    f->c[k - f->lo][0] = 1;
}

/* Radius of (possibly ghost) radial index k, and of half-indices k + 1/2. */
static double rad(const sq_fd_model *m, double k)
{
    return m->disc.inner_radius + k * m->dr;
}

/* Extended index k in [-2, nr + 1] to the slot in the W and L arrays. */
#define X(k) ((size_t)((k) + 2))

/* Solve the edge condition cond = 0 (which holds w_g with a constant coefficient) for the
 * ghost w_g, storing its form in W[g]. */
static sq_status solve_ghost(sq_ctx *ctx, ctx_t *c, form *W, const form *cond, long g)
{
    double cg = cond->c[g - cond->lo][0];
    for (int p = 1; p < NP; p++)
        if (cond->c[g - cond->lo][p] != 0)
            return sq_error(ctx, SQ_ERR_INTERNAL, "fd: ghost %ld enters its condition with s", g);
    if (cg == 0)
        return sq_error(ctx, SQ_ERR_INTERNAL, "fd: ghost %ld absent from its edge condition", g);
    form gf;
    form_init(&gf, g);
    form_add(c, &gf, -1.0 / cg, cond, 0);
    gf.c[g - gf.lo][0] = 0;
    W[X(g)] = gf;
    return SQ_OK;
}

/* M_r / (-D) = w_rr + nu (w_r / r + w_thth / r^2) at edge node e. */
static void moment(ctx_t *c, const form *W, long e, form *out)
{
    const sq_fd_model *m = c->m;
    double dr = m->dr, r = rad(m, (double)e), nu = m->disc.material.poisson_ratio;
    form_init(out, e);
    form_add(c, out, 1 / (dr * dr) + nu / (2 * dr * r), &W[X(e + 1)], 0);
    form_add(c, out, -2 / (dr * dr), &W[X(e)], 0);
    form_add(c, out, 1 / (dr * dr) - nu / (2 * dr * r), &W[X(e - 1)], 0);
    form_add(c, out, nu / (r * r), &W[X(e)], 1);
}

/* V_r / (-D) = w_rrr + w_rr / r - w_r / r^2 + (2 - nu) w_rthth / r^2 - (3 - nu) w_thth / r^3
 * (Kirchhoff effective shear Q_r + (1/r) dM_rth/dth) at edge node e. */
static void shear(ctx_t *c, const form *W, long e, form *out)
{
    const sq_fd_model *m = c->m;
    double dr = m->dr, r = rad(m, (double)e), nu = m->disc.material.poisson_ratio;
    double d3 = 1 / (2 * dr * dr * dr);
    form_init(out, e);
    form_add(c, out, d3, &W[X(e + 2)], 0);
    form_add(c, out, -2 * d3, &W[X(e + 1)], 0);
    form_add(c, out, 2 * d3, &W[X(e - 1)], 0);
    form_add(c, out, -d3, &W[X(e - 2)], 0);
    form_add(c, out, 1 / (r * dr * dr), &W[X(e + 1)], 0);
    form_add(c, out, -2 / (r * dr * dr), &W[X(e)], 0);
    form_add(c, out, 1 / (r * dr * dr), &W[X(e - 1)], 0);
    form_add(c, out, -1 / (2 * dr * r * r), &W[X(e + 1)], 0);
    form_add(c, out, 1 / (2 * dr * r * r), &W[X(e - 1)], 0);
    double tw = (2 - nu) / (r * r * 2 * dr);
    form_add(c, out, tw, &W[X(e + 1)], 1);
    form_add(c, out, -tw, &W[X(e - 1)], 1);
    form_add(c, out, -(3 - nu) / (r * r * r), &W[X(e)], 1);
}

/* Edge node e with outward step d (-1 inner, +1 outer): fill W at e, e + d, e + 2d. */
static sq_status edge(sq_ctx *ctx, ctx_t *c, form *W, long e, long d, sq_edge type)
{
    form cond;
    sq_status st;
    switch (type) {
    case SQ_EDGE_CLAMPED: /* w = 0, w_r = (w_(e+1) - w_(e-1)) / 2 dr = 0 */
        form_init(&W[X(e)], e);
        W[X(e + d)] = W[X(e - d)];
        return SQ_OK;
    case SQ_EDGE_SIMPLY_SUPPORTED: /* w = 0, M_r = 0 */
        form_init(&W[X(e)], e);
        form_unit(&W[X(e + d)], e + d);
        moment(c, W, e, &cond);
        return solve_ghost(ctx, c, W, &cond, e + d);
    case SQ_EDGE_FREE: /* M_r = 0 gives the first ghost, then V_r = 0 the second */
        form_unit(&W[X(e + d)], e + d);
        moment(c, W, e, &cond);
        if ((st = solve_ghost(ctx, c, W, &cond, e + d)) != SQ_OK)
            return st;
        form_unit(&W[X(e + 2 * d)], e + 2 * d);
        shear(c, W, e, &cond);
        return solve_ghost(ctx, c, W, &cond, e + 2 * d);
    }
    return sq_error(ctx, SQ_ERR_INTERNAL, "fd: unknown edge type %d", (int)type);
}

/* Conservative polar Laplacian of the forms F at index k:
 * (1/r) d/dr (r dF/dr) + (1/r^2) d2F/dth2, with r_(k +- 1/2) at the half points. */
static void laplacian(ctx_t *c, const form *F, long k, form *out)
{
    const sq_fd_model *m = c->m;
    double dr = m->dr, r = rad(m, (double)k);
    double rp = rad(m, k + 0.5), rm = rad(m, k - 0.5);
    form_init(out, k);
    form_add(c, out, rp / (r * dr * dr), &F[X(k + 1)], 0);
    form_add(c, out, -(rp + rm) / (r * dr * dr), &F[X(k)], 0);
    form_add(c, out, rm / (r * dr * dr), &F[X(k - 1)], 0);
    form_add(c, out, 1 / (r * r), &F[X(k)], 1);
}

sq_status sq_fd_build_radial(sq_ctx *ctx, sq_fd_model *m)
{
    long nr = (long)m->nr;
    size_t next = m->nr + 4;
    form *W = calloc(next, sizeof *W), *L = calloc(next, sizeof *L);
    if (!W || !L) {
        free(W);
        free(L);
        return sq_error(ctx, SQ_ERR_NOMEM, "fd: out of memory for %zu radial stencils", next);
    }
    ctx_t c = {m, 0};
    for (long k = -2; k <= nr + 1; k++) {
        if (k >= 0 && k < nr)
            form_unit(&W[X(k)], k);
        else
            form_init(&W[X(k)], k);
    }
    sq_status st = edge(ctx, &c, W, 0, -1, m->disc.inner_edge);
    if (st == SQ_OK)
        st = edge(ctx, &c, W, nr - 1, +1, m->disc.outer_edge);
    long i0 = (long)m->i0, i1 = (long)m->i1;
    for (long k = i0 - 1; st == SQ_OK && k <= i1 + 1; k++)
        laplacian(&c, W, k, &L[X(k)]);
    size_t nu = m->nu;
    for (long i = i0; st == SQ_OK && i <= i1; i++) {
        form row;
        laplacian(&c, L, i, &row);
        for (int q = 0; q < WIN; q++) {
            long k = row.lo + q;
            for (int p = 0; p < NP; p++) {
                double v = row.c[q][p];
                if (v == 0)
                    continue;
                if (k < i0 || k > i1 || p > 2 || labs(k - i) > 2) {
                    st = sq_error(ctx, SQ_ERR_INTERNAL,
                                  "fd: stencil of row %ld reaches index %ld, power %d", i, k, p);
                    break;
                }
                m->radial[p][(size_t)(i - i0) * nu + (size_t)(k - i0)] = v;
            }
        }
    }
    if (st == SQ_OK && c.overflow)
        st = sq_error(ctx, SQ_ERR_INTERNAL, "fd: a stencil outgrew its window");
    free(W);
    free(L);
    return st;
}
