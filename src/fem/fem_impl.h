/* fem_impl.h: private pieces of the fem module shared between its files. */
#ifndef SQ_FEM_IMPL_H
#define SQ_FEM_IMPL_H

#include "squeal/sq_eigen.h"
#include "squeal/sq_fem.h"

#define SQ_TWO_PI 6.283185307179586476925286766559

/* Natural coordinates of the 20 nodes (the first 8 are the 8-node element's). */
const signed char (*sq_fem_natural_nodes(void))[3];
/* Shape functions N[a] and derivatives dN[a][k] = dN_a / dxi_k of an 8- or 20-node
 * hexahedron at natural coordinates xi. */
void sq_fem_shape(int nn, const double xi[3], double *N, double (*dN)[3]);

/* Visit every geometry problem of a model: key (in section) and message. */
typedef void (*sq_fem_problem_fn)(void *user, const char *section, const char *key,
                                  const char *message);
/* Returns the number of problems found. */
int sq_fem_model_problems(const sq_fem_model *model, sq_fem_problem_fn fn, void *user);

#endif
