/* element.c: 8-node trilinear and 20-node serendipity isoparametric hexahedra for isotropic
 * linear elasticity, stiffness and consistent mass by full Gauss-Legendre integration
 * (Zienkiewicz, Taylor and Zhu, The Finite Element Method, 7th ed., 2013, sec. 6.5 and
 * 16.2; node order and integration as CalculiX C3D8/C3D20, ccx manual sec. 6.2). */
#include <math.h>
#include <string.h>

#include "fem_impl.h"

void sq_fem_shape(int nn, const double xi[3], double *N, double (*dN)[3])
{
    for (int a = 0; a < nn; a++) {
        const signed char *c = sq_mesh_hex_nodes()[a];
        double s[3], ds[3]; /* the 1-D factor in each direction and its derivative */
        if (nn == 8) {
            for (int k = 0; k < 3; k++) {
                s[k] = 0.5 * (1 + c[k] * xi[k]);
                ds[k] = 0.5 * c[k];
            }
            N[a] = s[0] * s[1] * s[2];
            dN[a][0] = ds[0] * s[1] * s[2];
            dN[a][1] = s[0] * ds[1] * s[2];
            dN[a][2] = s[0] * s[1] * ds[2];
            continue;
        }
        int zero = -1;
        for (int k = 0; k < 3; k++) {
            if (c[k] == 0) {
                zero = k;
                s[k] = 1 - xi[k] * xi[k];
                ds[k] = -2 * xi[k];
            } else {
                s[k] = 1 + c[k] * xi[k];
                ds[k] = c[k];
            }
        }
        if (zero < 0) { /* corner: (1/8) prod(1 + c xi) (sum c xi - 2) */
            double t = c[0] * xi[0] + c[1] * xi[1] + c[2] * xi[2] - 2;
            double p = s[0] * s[1] * s[2];
            N[a] = 0.125 * p * t;
            dN[a][0] = 0.125 * (ds[0] * s[1] * s[2] * t + p * c[0]);
            dN[a][1] = 0.125 * (s[0] * ds[1] * s[2] * t + p * c[1]);
            dN[a][2] = 0.125 * (s[0] * s[1] * ds[2] * t + p * c[2]);
        } else {        /* mid-side: (1/4) (1 - xi_k^2) prod_{other} (1 + c xi) */
            N[a] = 0.25 * s[0] * s[1] * s[2];
            dN[a][0] = 0.25 * ds[0] * s[1] * s[2];
            dN[a][1] = 0.25 * s[0] * ds[1] * s[2];
            dN[a][2] = 0.25 * s[0] * s[1] * ds[2];
        }
    }
}

/* Gauss-Legendre points and weights on [-1, 1]. */
static int gauss_rule(int nn, const double **pt, const double **wt)
{
    static const double p2[2] = {-0.57735026918962576451, 0.57735026918962576451};
    static const double w2[2] = {1, 1};
    static const double p3[3] = {-0.77459666924148337704, 0, 0.77459666924148337704};
    static const double w3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    *pt = nn == 8 ? p2 : p3;
    *wt = nn == 8 ? w2 : w3;
    return nn == 8 ? 2 : 3;
}

void sq_fem_rule_init(int nn, sq_fem_rule *r)
{
    const double *pt, *wt;
    int ng = gauss_rule(nn, &pt, &wt);
    r->nn = nn;
    r->ng = ng * ng * ng;
    int g = 0;
    for (int gi = 0; gi < ng; gi++)
        for (int gj = 0; gj < ng; gj++)
            for (int gk = 0; gk < ng; gk++, g++) {
                double xi[3] = {pt[gi], pt[gj], pt[gk]};
                sq_fem_shape(nn, xi, r->N[g], r->dN[g]);
                r->w[g] = wt[gi] * wt[gj] * wt[gk];
            }
}

/* Upper triangle of C = sum_g x_g x_g' (C[p * n + q], p <= q) for rows x_g = X + g ld of
 * length n: the symmetric rank-ng update, vectorised along the rows.  Most of an element's
 * time: a clone for AVX2 + FMA (4 doubles a step instead of SSE2's 2), picked at load time,
 * takes a third off the 20-node element; other CPUs run the default build. */
__attribute__((target_clones("arch=x86-64-v3", "default"))) static void
gram_upper(const double *X, int ld, int ng, int n, double *C)
{
    memset(C, 0, sizeof(double) * (size_t)(n * n));
    for (int g = 0; g < ng; g++) {
        const double *xg = X + (size_t)g * (size_t)ld;
        for (int p = 0; p < n; p++) {
            double xp = xg[p], *cp = C + p * n;
#pragma omp simd
            for (int q = p; q < n; q++)
                cp[q] += xp * xg[q];
        }
    }
}

/* Stiffness from C[(a,k),(b,l)] = sum_g w_g G_ak G_bl (G = dN/dx at point g):
 * K_(ai)(bj) = lambda C_(ai)(bj) + mu C_(aj)(bi) + mu delta_ij sum_k C_(ak)(bk), so the
 * Gauss loop is one symmetric rank-ng update instead of nine products per node pair.
 * Mass likewise: the node mass Mn_ab = sum_g w_g rho N_a N_b, M_(ai)(bj) = delta_ij Mn_ab. */
int sq_fem_element_rule(const sq_fem_rule *r, const double *xyz, const sq_material *mat,
                        double *Ke, double *Mn, double *bad_det)
{
    int nn = r->nn, nd = 3 * nn;
    double E = mat->youngs_modulus, nu = mat->poisson_ratio, rho = mat->density;
    double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    double X[27][60], Y[27][20]; /* sqrt(w) G and sqrt(w rho) N, point by point */
    for (int g = 0; g < r->ng; g++) {
        const double(*dN)[3] = r->dN[g];
        double J[3][3] = {{0}}; /* J[k][l] = d x_l / d xi_k */
        for (int a = 0; a < nn; a++)
            for (int k = 0; k < 3; k++)
                for (int l = 0; l < 3; l++)
                    J[k][l] += dN[a][k] * xyz[3 * a + l];
        double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                     J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                     J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        if (!(det > 0)) {
            *bad_det = det;
            return -1;
        }
        double inv[3][3] = {
            {(J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det,
             (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det,
             (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det},
            {(J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det,
             (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det,
             (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det},
            {(J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det,
             (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det,
             (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det}};
        double s = sqrt(r->w[g] * det), sm = sqrt(r->w[g] * det * rho);
        /* G_a = dN_a/dx = J^-1 dN_a/dxi (inv[l][k] = d xi_k / d x_l) */
        for (int a = 0; a < nn; a++) {
            for (int l = 0; l < 3; l++)
                X[g][3 * a + l] = s * (inv[l][0] * dN[a][0] + inv[l][1] * dN[a][1] +
                                       inv[l][2] * dN[a][2]);
            Y[g][a] = sm * r->N[g][a];
        }
    }
    if (Ke) {
        double C[60 * 60]; /* upper triangle, C[p * nd + q] for p <= q */
        gram_upper(&X[0][0], 60, r->ng, nd, C);
#define CC(p, q) ((p) <= (q) ? C[(p) * nd + (q)] : C[(q) * nd + (p)])
        for (int b = 0; b < nn; b++)
            for (int a = 0; a <= b; a++) {
                double tr = CC(3 * a, 3 * b) + CC(3 * a + 1, 3 * b + 1) + CC(3 * a + 2, 3 * b + 2);
                for (int j = 0; j < 3; j++)
                    for (int i = 0; i < 3; i++) {
                        double v = lam * CC(3 * a + i, 3 * b + j) + mu * CC(3 * a + j, 3 * b + i);
                        if (i == j)
                            v += mu * tr;
                        Ke[(size_t)(3 * a + i) + (size_t)(3 * b + j) * nd] = v;
                        Ke[(size_t)(3 * b + j) + (size_t)(3 * a + i) * nd] = v;
                    }
            }
#undef CC
    }
    if (Mn) {
        gram_upper(&Y[0][0], 20, r->ng, nn, Mn);
        for (int b = 0; b < nn; b++) /* symmetric: lower from upper */
            for (int a = b + 1; a < nn; a++)
                Mn[a * nn + b] = Mn[b * nn + a];
    }
    return 0;
}

sq_status sq_fem_element(sq_ctx *ctx, int nn, const double *xyz, const sq_material *mat,
                         double *Ke, double *Me)
{
    if (nn != 8 && nn != 20)
        return sq_error(ctx, SQ_ERR_INPUT, "fem: element with %d nodes (want 8 or 20)", nn);
    sq_fem_rule rule;
    sq_fem_rule_init(nn, &rule);
    double det = 0, Mn[20 * 20];
    if (sq_fem_element_rule(&rule, xyz, mat, Ke, Me ? Mn : NULL, &det) != 0)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "fem: element Jacobian %g <= 0 (inverted or degenerate element)", det);
    if (Me) {
        int nd = 3 * nn;
        memset(Me, 0, sizeof(double) * (size_t)(nd * nd));
        for (int b = 0; b < nn; b++)
            for (int a = 0; a < nn; a++)
                for (int i = 0; i < 3; i++)
                    Me[(size_t)(3 * a + i) + (size_t)(3 * b + i) * nd] = Mn[a + b * nn];
    }
    return SQ_OK;
}
