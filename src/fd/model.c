/* model.c: the polar grid, the discrete plate operator (its stencil weights and the CSR
 * matrix; the matrix-free product is in fd_kernel.c), node look-up; the Kronecker structure
 * A = sum_p radial[p] (x) T^p is explained in docs/theory-fd.md. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"

void sq_fd_grid_defaults(sq_fd_grid *grid)
{
    grid->radial_nodes = 21;
    grid->circumferential_nodes = 64;
}

void sq_fd_grid_load(sq_config *cfg, sq_fd_grid *grid)
{
    sq_fd_grid_defaults(grid);
    long nr = (long)grid->radial_nodes, nt = (long)grid->circumferential_nodes;
    sq_config_accept_section(cfg, "grid");
    sq_config_int(cfg, "grid", "radial_nodes", &nr, 0, nr, 5, 2000);
    sq_config_int(cfg, "grid", "circumferential_nodes", &nt, 0, nt, 3, 8192);
    grid->radial_nodes = (size_t)nr;
    grid->circumferential_nodes = (size_t)nt;
}

double sq_fd_symbol(const sq_fd_model *m, int n)
{
    double h = sin(0.5 * n * m->dtheta);
    return -4 * h * h / (m->dtheta * m->dtheta);
}

void sq_fd_block(const sq_fd_model *m, double s, double *block)
{
    size_t nn = m->nu * m->nu;
    for (size_t k = 0; k < nn; k++)
        block[k] = m->radial[0][k] + s * (m->radial[1][k] + s * m->radial[2][k]);
}

/* Combined 5 x 5 stencil of each unknown ring from the radial matrices and the theta
 * stencils of T^0, T^1 = [1 -2 1] / dth^2 and T^2 = [1 -4 6 -4 1] / dth^4. */
static void build_weights(sq_fd_model *m)
{
    double h2 = 1 / (m->dtheta * m->dtheta);
    double t[3][5] = {{0, 0, 1, 0, 0},
                      {0, h2, -2 * h2, h2, 0},
                      {h2 * h2, -4 * h2 * h2, 6 * h2 * h2, -4 * h2 * h2, h2 * h2}};
    size_t nu = m->nu;
    for (size_t iu = 0; iu < nu; iu++)
        for (int di = -2; di <= 2; di++) {
            long ku = (long)iu + di;
            double *w = m->weight + (iu * 5 + (size_t)(di + 2)) * 5;
            for (int dj = 0; dj < 5; dj++) {
                w[dj] = 0;
                if (ku < 0 || ku >= (long)nu)
                    continue;
                for (int p = 0; p < 3; p++)
                    w[dj] += m->radial[p][iu * nu + (size_t)ku] * t[p][dj];
            }
        }
}

sq_status sq_fd_create(sq_ctx *ctx, const sq_disc *disc, const sq_fd_grid *grid,
                       sq_fd_model **out)
{
    *out = NULL;
    double b = disc->inner_radius, a = disc->outer_radius;
    if (!(b > 0))
        return sq_error(ctx, SQ_ERR_INPUT,
                        "fd: the polar finite-difference grid needs an annulus (inner_radius > 0):"
                        " its 1/r terms are singular at the centre of a solid disc");
    if (!(a > b) || grid->radial_nodes < 5 || grid->circumferential_nodes < 3)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "fd: need outer_radius > inner_radius, radial_nodes >= 5 and "
                        "circumferential_nodes >= 3 (got %zu x %zu)",
                        grid->radial_nodes, grid->circumferential_nodes);
    double dr = (a - b) / (double)(grid->radial_nodes - 1);
    sq_fd_model *m = sq_calloc(ctx, 1, sizeof *m);
    if (!m)
        return SQ_ERR_NOMEM;
    m->disc = *disc;
    m->nr = grid->radial_nodes;
    m->nt = grid->circumferential_nodes;
    m->dr = dr;
    m->dtheta = 2 * SQ_PI / (double)m->nt;
    m->i0 = disc->inner_edge == SQ_EDGE_FREE ? 0 : 1;
    m->i1 = disc->outer_edge == SQ_EDGE_FREE ? m->nr - 1 : m->nr - 2;
    m->nu = m->i1 - m->i0 + 1;
    m->n = m->nu * m->nt;
    m->rigidity = sq_disc_rigidity(disc);
    m->mass = disc->material.density * disc->thickness;
    m->r = sq_calloc(ctx, m->nr, sizeof *m->r);
    m->area = sq_calloc(ctx, m->nu, sizeof *m->area);
    m->weight = sq_calloc(ctx, m->nu * 25, sizeof *m->weight);
    for (int p = 0; p < 3; p++)
        m->radial[p] = sq_calloc(ctx, m->nu * m->nu, sizeof(double));
    if (!m->r || !m->area || !m->weight || !m->radial[0] || !m->radial[1] || !m->radial[2]) {
        sq_fd_free(m);
        return SQ_ERR_NOMEM;
    }
    for (size_t i = 0; i < m->nr; i++)
        m->r[i] = b + (double)i * dr;
    for (size_t iu = 0; iu < m->nu; iu++) {
        size_t i = m->i0 + iu;
        int edge = (i == 0 || i == m->nr - 1); /* only free edges carry unknowns */
        m->area[iu] = m->r[i] * dr * m->dtheta * (edge ? 0.5 : 1.0);
    }
    sq_status st = sq_fd_build_radial(ctx, m);
    if (st != SQ_OK) {
        sq_fd_free(m);
        return st;
    }
    build_weights(m);
    *out = m;
    return SQ_OK;
}

void sq_fd_free(sq_fd_model *m)
{
    if (!m)
        return;
    free(m->r);
    free(m->area);
    free(m->weight);
    for (int p = 0; p < 3; p++)
        free(m->radial[p]);
    free(m);
}

sq_status sq_fd_assemble(sq_ctx *ctx, const sq_fd_model *m, sq_fd_csr *out)
{
    memset(out, 0, sizeof *out);
    size_t n = m->n, nt = m->nt, nu = m->nu;
    size_t cap = n * 25;
    out->n = (int)n;
    out->rowptr = sq_calloc(ctx, n + 1, sizeof(int));
    out->col = sq_calloc(ctx, cap, sizeof(int));
    out->val = sq_calloc(ctx, cap, sizeof(double));
    double *acc = sq_calloc(ctx, n, sizeof(double));
    char *mark = sq_calloc(ctx, n, 1);
    if (!out->rowptr || !out->col || !out->val || !acc || !mark) {
        free(acc);
        free(mark);
        sq_fd_csr_free(out);
        return SQ_ERR_NOMEM;
    }
    size_t nnz = 0;
    for (size_t iu = 0; iu < nu; iu++)
        for (size_t j = 0; j < nt; j++) {
            size_t row = iu * nt + j, start = nnz;
            int cols[25], nc = 0;
            for (int di = -2; di <= 2; di++) {
                long ku = (long)iu + di;
                if (ku < 0 || ku >= (long)nu)
                    continue;
                for (int dj = -2; dj <= 2; dj++) {
                    double v = m->weight[(iu * 5 + (size_t)(di + 2)) * 5 + (size_t)(dj + 2)];
                    if (v == 0)
                        continue;
                    size_t jj = (size_t)((((long)j + dj) % (long)nt + (long)nt) % (long)nt);
                    size_t col = (size_t)ku * nt + jj;
                    if (!mark[col]) { /* a small nt wraps several offsets onto one node */
                        mark[col] = 1;
                        cols[nc++] = (int)col;
                    }
                    acc[col] += v;
                }
            }
            /* insertion sort: at most 25 columns */
            for (int a = 1; a < nc; a++)
                for (int b = a; b > 0 && cols[b - 1] > cols[b]; b--) {
                    int t = cols[b];
                    cols[b] = cols[b - 1];
                    cols[b - 1] = t;
                }
            for (int a = 0; a < nc; a++) {
                out->col[nnz] = cols[a];
                out->val[nnz++] = acc[cols[a]];
                acc[cols[a]] = 0;
                mark[cols[a]] = 0;
            }
            out->rowptr[row] = (int)start;
        }
    out->rowptr[n] = (int)nnz;
    free(acc);
    free(mark);
    return SQ_OK;
}

void sq_fd_csr_free(sq_fd_csr *csr)
{
    if (!csr)
        return;
    free(csr->rowptr);
    free(csr->col);
    free(csr->val);
    memset(csr, 0, sizeof *csr);
}

void sq_fd_nearest(const sq_fd_model *m, double radius, double angle, size_t *i, size_t *j,
                   long *unknown)
{
    double fi = (radius - m->disc.inner_radius) / m->dr;
    long ii = lround(fi);
    if (ii < 0)
        ii = 0;
    if (ii > (long)m->nr - 1)
        ii = (long)m->nr - 1;
    double fj = angle / m->dtheta;
    long jj = lround(fj) % (long)m->nt;
    if (jj < 0)
        jj += (long)m->nt;
    *i = (size_t)ii;
    *j = (size_t)jj;
    if ((size_t)ii < m->i0 || (size_t)ii > m->i1)
        *unknown = -1;
    else
        *unknown = (long)(((size_t)ii - m->i0) * m->nt + (size_t)jj);
}

size_t sq_fd_node_number(const sq_fd_model *m, size_t i, size_t j)
{
    return 1 + j * m->nr + i;
}

void sq_fd_expand(const sq_fd_model *m, const double *u, double *field)
{
    for (size_t i = 0; i < m->nr; i++)
        for (size_t j = 0; j < m->nt; j++)
            field[i * m->nt + j] =
                (i < m->i0 || i > m->i1) ? 0.0 : u[(i - m->i0) * m->nt + j];
}
