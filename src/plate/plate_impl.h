/* plate_impl.h: the exact annular-plate solution's building blocks, shared by the root
 * search, the mode shapes and the residual checks. */
#ifndef SQ_PLATE_IMPL_H
#define SQ_PLATE_IMPL_H

#include "squeal/sq_plate.h"

/* The four radial basis functions J_n, Y_n, I_n, K_n of k r and their r-derivatives,
 * each multiplied by a column scale (I by exp(-k a), K by exp(k b)) that keeps the
 * boundary matrix well scaled.  Returns 0 when a Bessel function overflows. */
int sq_plate_basis(int n, double k, double r, double a, double b, double z[4], double dz[4]);

/* The two boundary functionals of an edge (clamped: W, a W'; simply supported: W, a^2 M;
 * free: a^2 M, a^3 V, with M and V divided by -D) applied to each basis function. */
void sq_plate_edge_rows(sq_edge edge, int n, double k, double r, double a, double nu,
                        const double z[4], const double dz[4], double row0[4], double row1[4]);

#endif
