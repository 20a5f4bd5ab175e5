/* fd_impl.h: private helpers of the polar finite-difference plate (fd_*.c). */
#ifndef SQ_FD_IMPL_H
#define SQ_FD_IMPL_H

#include "squeal/sq_fd.h"

#ifndef M_PI /* strict C11 does not define it */
#define M_PI 3.14159265358979323846
#endif

/* Radial stencils with coefficients polynomial in s, the symbol of the theta second
 * difference: builds model->radial[0..2] from the ghost-node boundary conditions. */
sq_status sq_fd_build_radial(sq_ctx *ctx, sq_fd_model *model);

/* Symbol of T = delta_theta^2 / dtheta^2 for harmonic n: -4 sin^2(n dtheta / 2) / dtheta^2. */
double sq_fd_symbol(const sq_fd_model *model, int n);
/* Radial block B_n = sum_p s^p radial[p] (nu x nu, row-major) for the symbol s. */
void sq_fd_block(const sq_fd_model *model, double s, double *block);

/* One ring of y = A x: yr[j] = (A x)_(i0 + iu, j), j < nt. */
void sq_fd_apply_row(const sq_fd_model *m, const double *restrict x, size_t iu,
                     double *restrict yr);

/* Sparse LU of alpha I + beta A (UMFPACK), for the static and the Newmark solves. */
typedef struct sq_fd_lu sq_fd_lu;
sq_status sq_fd_lu_create(sq_ctx *ctx, const sq_fd_model *model, double alpha, double beta,
                          sq_fd_lu **out);
/* Solve (alpha I + beta A) x = b. */
sq_status sq_fd_lu_solve(sq_ctx *ctx, sq_fd_lu *lu, const double *b, double *x);
void sq_fd_lu_free(sq_fd_lu *lu);

#endif
