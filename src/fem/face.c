/* face.c: quadrilateral faces of the hexahedra (4-node bilinear, 8-node serendipity; Hughes,
 * The Finite Element Method, 2000, sec. 3.2 and 3.7): shape functions and the face matrix
 * int N_a N_b dA by 3x3 Gauss, for contact patches, distributed springs and tractions. */
#include <math.h>
#include <string.h>

#include "fem_impl.h"

void sq_fem_quad_shape(int nf, double u, double v, double *N, double *Nu, double *Nv)
{
    const signed char(*quad_nat)[2] = sq_mesh_quad_nodes();
    for (int a = 0; a < nf; a++) {
        double ua = quad_nat[a][0], va = quad_nat[a][1];
        if (nf == 4) {
            N[a] = 0.25 * (1 + u * ua) * (1 + v * va);
            Nu[a] = 0.25 * ua * (1 + v * va);
            Nv[a] = 0.25 * va * (1 + u * ua);
        } else if (a < 4) {
            N[a] = 0.25 * (1 + u * ua) * (1 + v * va) * (u * ua + v * va - 1);
            Nu[a] = 0.25 * ua * (1 + v * va) * (2 * u * ua + v * va);
            Nv[a] = 0.25 * va * (1 + u * ua) * (u * ua + 2 * v * va);
        } else if (ua == 0) {
            N[a] = 0.5 * (1 - u * u) * (1 + v * va);
            Nu[a] = -u * (1 + v * va);
            Nv[a] = 0.5 * va * (1 - u * u);
        } else {
            N[a] = 0.5 * (1 + u * ua) * (1 - v * v);
            Nu[a] = 0.5 * ua * (1 - v * v);
            Nv[a] = -v * (1 + u * ua);
        }
    }
}

double sq_fem_face_matrix(int nf, const double *X, double *S)
{
    static const double g[3] = {-0.774596669241483377, 0, 0.774596669241483377};
    static const double w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double N[8], Nu[8], Nv[8], area = 0;
    memset(S, 0, (size_t)(nf * nf) * sizeof *S);
    for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) {
            sq_fem_quad_shape(nf, g[p], g[q], N, Nu, Nv);
            double du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
            for (int a = 0; a < nf; a++)
                for (int c = 0; c < 3; c++) {
                    du[c] += Nu[a] * X[3 * a + c];
                    dv[c] += Nv[a] * X[3 * a + c];
                }
            double nx = du[1] * dv[2] - du[2] * dv[1], ny = du[2] * dv[0] - du[0] * dv[2],
                   nz = du[0] * dv[1] - du[1] * dv[0];
            double dA = sqrt(nx * nx + ny * ny + nz * nz) * w[p] * w[q];
            area += dA;
            for (int a = 0; a < nf; a++)
                for (int b = 0; b < nf; b++)
                    S[a + b * nf] += N[a] * N[b] * dA;
        }
    return area;
}
