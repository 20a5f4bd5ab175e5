/* stencil.c: the polar biharmonic lap_h(lap_h w) by central differences, with ghost nodes
 * for clamped and simply supported edges (Timoshenko & Woinowsky-Krieger, Theory of Plates and
 * Shells, 1959, sec. 62) and, with a free edge, as the Hessian of a discrete form of the plate's
 * strain energy (Leissa, Vibration of Plates, NASA SP-160, 1969, ch. 1): derivation in
 * docs/theory-fd.md.
 *
 * Every grid quantity is a linear form in the nodal deflections of one ray whose
 * coefficients are polynomials in s, the symbol of the periodic theta second difference
 * T = delta_theta^2 / dtheta^2.  Because the scheme is invariant under rotation by dtheta,
 * the 2-D operator is exactly sum_p radial[p] (x) T^p, and the theta terms of the energy
 * (twist, w_thth) are just powers of s. */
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

/* Held edge node e with outward step d (-1 inner, +1 outer): fill W at e and the ghost e + d. */
static sq_status edge(sq_ctx *ctx, ctx_t *c, form *W, long e, long d, sq_edge type)
{
    form cond;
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
    case SQ_EDGE_FREE: /* no ghosts: free edges come from the energy (energy_radial) */
        return SQ_OK;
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

/* --- Free edges: the operator from the discrete energy ---------------------------------
 *
 * With a free edge the ghost nodes of M_r = V_r = 0 leave mu A about 3% non-symmetric.
 * Instead the stiffness K = mu A is the Hessian of a discrete strain energy, symmetric by
 * construction (docs/theory-fd.md, "Free edges"):
 *
 *   U / D = 1/2 sum_k mu_k (L w)_k^2 - (1 - nu)/2 sum_edges d sum_j dth [w_r^2
 *           + 2 w_r w_thth / R + w_th^2 / R^2],
 *
 * the (1 - nu) Gauss-curvature term of the plate energy integrated to the edges (d = +1 at
 * r = a, -1 at r = b).  The free edges' conditions then come out of the variational
 * principle.  At a held edge the ring's (L w)_e is the ghost-node one and its weight is chosen
 * so that the rows there equal the ghost-node scheme's. */

/* K[p] += wt (f g^T + g f^T) / 2 over the unknowns, as polynomials in s. */
static void add_sym(sq_fd_model *m, double *K[3], double wt, const form *f, const form *g)
{
    long i0 = (long)m->i0, i1 = (long)m->i1;
    size_t nu = m->nu;
    for (int a = 0; a < WIN; a++)
        for (int b = 0; b < WIN; b++) {
            long ka = f->lo + a, kb = g->lo + b;
            if (ka < i0 || ka > i1 || kb < i0 || kb > i1)
                continue;
            for (int p = 0; p < NP; p++)
                for (int q = 0; p + q <= 2; q++) {
                    double v = 0.5 * wt * f->c[a][p] * g->c[b][q];
                    if (v == 0)
                        continue;
                    K[p + q][(size_t)(ka - i0) * nu + (size_t)(kb - i0)] += v;
                    K[p + q][(size_t)(kb - i0) * nu + (size_t)(ka - i0)] += v;
                }
        }
}

/* w_r at a free edge node e by the second-order one-sided difference (outward step d). */
static void edge_slope(ctx_t *c, const form *W, long e, long d, form *out)
{
    double g = (double)d / (2 * c->m->dr);
    form_init(out, e);
    form_add(c, out, 3 * g, &W[X(e)], 0);
    form_add(c, out, -4 * g, &W[X(e - d)], 0);
    form_add(c, out, g, &W[X(e - 2 * d)], 0);
}

/* (L w)_e at a free edge node: w_rr by the three-point difference centred one ring inside
 * (first order, but it fills only a half cell of the energy, so the energy keeps second order),
 * w_r from edge_slope, and the theta term. */
static void edge_laplacian(ctx_t *c, const form *W, long e, long d, form *out)
{
    const sq_fd_model *m = c->m;
    double h2 = m->dr * m->dr, r = rad(m, (double)e);
    form slope;
    edge_slope(c, W, e, d, &slope);
    form_init(out, e);
    form_add(c, out, 1 / h2, &W[X(e)], 0);
    form_add(c, out, -2 / h2, &W[X(e - d)], 0);
    form_add(c, out, 1 / h2, &W[X(e - 2 * d)], 0);
    form_add(c, out, 1 / r, &slope, 0);
    form_add(c, out, 1 / (r * r), &W[X(e)], 1);
}

/* The edge term of the energy at a free edge e: K -= d (1 - nu) dth [g g^T + (2/R) sym(g, s e)
 * - (1/R^2) sym(e, s e)], with g the slope form and e the unit form of the edge ring. */
static void edge_energy(ctx_t *c, sq_fd_model *m, double *K[3], const form *W, long e, long d)
{
    double R = rad(m, (double)e), f = -(double)d * (1 - m->disc.material.poisson_ratio) * m->dtheta;
    form g, u;
    edge_slope(c, W, e, d, &g);
    form_unit(&u, e);
    add_sym(m, K, f, &g, &g);
    form su;
    form_init(&su, e);
    form_add(c, &su, 1, &u, 1);
    add_sym(m, K, 2 * f / R, &g, &su);
    add_sym(m, K, -f / (R * R), &u, &su);
}

static sq_status energy_radial(sq_ctx *ctx, ctx_t *c, sq_fd_model *m, form *W)
{
    long nr = (long)m->nr;
    double dr = m->dr, dth = m->dtheta;
    size_t nu = m->nu;
    double *K[3] = {m->radial[0], m->radial[1], m->radial[2]};
    for (long k = 0; k < nr; k++) {
        int inner = k == 0, outer = k == nr - 1;
        sq_edge type = inner ? m->disc.inner_edge : m->disc.outer_edge;
        long d = inner ? -1 : 1;
        form L;
        double mu;
        if ((inner || outer) && type == SQ_EDGE_FREE) {
            edge_laplacian(c, W, k, d, &L);
            mu = rad(m, (double)k) * dr * dth / 2;
        } else if (inner || outer) {
            /* held edge: (L w)_e couples only to the ring inside, w_(e-d); the weight makes
             * mu_e L_(e,e-d) = mu_(e-d) L_(e-d,e) = r_(e-d/2) dth / dr: the ghost scheme's
             * rows */
            laplacian(c, W, k, &L);
            double le = L.c[k - d - L.lo][0];
            for (int q = 0; q < WIN; q++)
                for (int p = 0; p < NP; p++)
                    if (L.c[q][p] != 0 && (L.lo + q != k - d || p != 0))
                        return sq_error(ctx, SQ_ERR_INTERNAL,
                                        "fd: held-edge Laplacian couples beyond its neighbour");
            if (le == 0)
                return sq_error(ctx, SQ_ERR_INTERNAL, "fd: held-edge Laplacian vanishes");
            mu = rad(m, (double)k - 0.5 * (double)d) * dth / (dr * le);
        } else {
            laplacian(c, W, k, &L);
            mu = rad(m, (double)k) * dr * dth;
        }
        add_sym(m, K, mu, &L, &L);
    }
    if (m->disc.inner_edge == SQ_EDGE_FREE)
        edge_energy(c, m, K, W, 0, -1);
    if (m->disc.outer_edge == SQ_EDGE_FREE)
        edge_energy(c, m, K, W, nr - 1, 1);
    /* A = mu^-1 K, mu the nodal areas (half at a free edge), which are also the masses */
    for (int p = 0; p < 3; p++)
        for (size_t a = 0; a < nu; a++)
            for (size_t b = 0; b < nu; b++) {
                if (b + 2 < a || a + 2 < b) {
                    if (K[p][a * nu + b] != 0)
                        return sq_error(ctx, SQ_ERR_INTERNAL, "fd: energy stencil too wide");
                    continue;
                }
                K[p][a * nu + b] /= m->area[a];
            }
    return c->overflow ? sq_error(ctx, SQ_ERR_INTERNAL, "fd: a stencil outgrew its window")
                       : SQ_OK;
}

sq_status sq_fd_build_radial(sq_ctx *ctx, sq_fd_model *m)
{
    long nr = (long)m->nr;
    size_t next = m->nr + 4;
    form *W = sq_calloc(ctx, next, sizeof *W), *L = sq_calloc(ctx, next, sizeof *L);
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
    if (st == SQ_OK && (m->disc.inner_edge == SQ_EDGE_FREE || m->disc.outer_edge == SQ_EDGE_FREE)) {
        st = energy_radial(ctx, &c, m, W);
        free(W);
        free(L);
        return st;
    }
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
