/* threads.c: the library's thread policy for BLAS and OpenMP: how many threads the
 * factorisation and the Lanczos solves get, and the single-threaded BLAS of CEA's sweep.  BLAS
 * (OpenBLAS) threads pay off on large supernodes only; CHOLMOD's own OpenMP loops (zeroing
 * and scattering into each supernode, CHOLMOD 3 t_cholmod_super_numeric.c) ask for a
 * compiled-in 4 threads whatever the machine, which on two cores costs a futex wake-up and a
 * barrier per supernode.  With dynamic adjustment on, the OpenMP runtime caps a team at
 * nthreads-var (OpenMP 4.5 sec. 2.5.1, Algorithm 2.1), both being per-task settings that are
 * set here for the calling thread only and restored afterwards. */
#include <cblas.h>
#include <omp.h>

#include "sparse_impl.h"
#include "sparse_shared.h"

/* Below some 2e9 flops (a few tenths of a second on one core) waking and spinning BLAS
 * threads costs more than they save. */
#define SQ_EIGEN_THREADED_FLOPS 2e9

int sq_sparse_threads_for(sq_ctx *ctx, double flops)
{
    if (flops < SQ_EIGEN_THREADED_FLOPS)
        return 1;
    int n = sq_ctx_threads(ctx);
    return n > 0 ? n : openblas_get_num_threads();
}

void sq_sparse_threads_set_blas(sq_sparse_threads *saved, int n)
{
    saved->blas = openblas_get_num_threads();
    saved->omp = saved->dynamic = 0;
    saved->blas_only = 1;
    openblas_set_num_threads(n);
}

void sq_sparse_threads_set(sq_sparse_threads *saved, int n)
{
    saved->blas_only = 0;
    saved->blas = openblas_get_num_threads();
    saved->omp = omp_get_max_threads();
    saved->dynamic = omp_get_dynamic();
    openblas_set_num_threads(n);
    omp_set_num_threads(n);
    omp_set_dynamic(1);
}

void sq_sparse_threads_restore(const sq_sparse_threads *saved)
{
    openblas_set_num_threads(saved->blas);
    if (saved->blas_only)
        return;
    omp_set_num_threads(saved->omp);
    omp_set_dynamic(saved->dynamic);
}
