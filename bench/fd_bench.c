/* fd_bench.c: node updates per second of the explicit FD plate scheme (sq_fd_respond, central
 * difference) against the memory-bandwidth bound measured by a copy loop in the same run.
 * A node update streams w^n and w^(n-1) in and w^(n+1) out: 24 bytes at best, so the bound
 * is (copy bandwidth in bytes/s) / 24.  Build and run: bench/fd_bench.sh. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_fd.h"

static double copy_bandwidth(size_t n, int reps)
{
    double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    for (size_t k = 0; k < n; k++)
        a[k] = (double)k, b[k] = 0;
    double best = 0;
    for (int r = 0; r < reps; r++) {
        double t0 = omp_get_wtime();
#pragma omp parallel for schedule(static)
        for (size_t k = 0; k < n; k++)
            b[k] = a[k];
        double t = omp_get_wtime() - t0;
        double bw = 2.0 * (double)n * sizeof(double) / t; /* read + write */
        if (bw > best)
            best = bw;
        a[r % n] = b[(r + 1) % n]; /* keep the copies alive */
    }
    free(a);
    free(b);
    return best;
}

int main(int argc, char **argv)
{
    size_t nr = argc > 1 ? (size_t)atol(argv[1]) : 101, nt = argc > 2 ? (size_t)atol(argv[2]) : 8192;
    size_t steps = argc > 3 ? (size_t)atol(argv[3]) : 200;
    sq_ctx *ctx = sq_ctx_create();
    sq_disc d = {0.045, 0.133, 0.012, SQ_EDGE_CLAMPED, SQ_EDGE_FREE, {1.2e11, 0.211, 7200}};
    sq_fd_grid g = {nr, nt};
    sq_fd_model *m = NULL;
    if (sq_fd_create(ctx, &d, &g, &m) != SQ_OK) {
        fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
        return 1;
    }
    sq_fd_load l = {0};
    sq_fd_probe p = {0};
    l.history = SQ_FD_HALF_SINE;
    l.magnitude = 5e-4;
    sq_fd_nearest(m, 0.12, 0.5, &l.i, &l.j, &l.unknown);
    sq_fd_nearest(m, 0.133, 0, &p.i, &p.j, &p.unknown);
    sq_fd_problem pb = {0};
    sq_fd_transient_defaults(&pb.transient);
    pb.loads = &l;
    pb.nloads = 1;
    pb.probes = &p;
    pb.nprobes = 1;
    pb.transient.snapshots = 0;
    /* the stability limit needs every Fourier block; a rough omega (any stable step will
     * do for timing) comes from the finest spacing: omega ~ sqrt(D/rho h) (2/h)^2 * 2 */
    double h = m->dr < m->r[0] * m->dtheta ? m->dr : m->r[0] * m->dtheta;
    double om = sqrt(m->rigidity / m->mass) * 16 / (h * h);
    pb.transient.time_step = 1.0 / om;
    pb.transient.duration = (double)steps * pb.transient.time_step;
    l.width = 20 * pb.transient.time_step;
    sq_fd_response r;
    double t0 = omp_get_wtime();
    sq_status st = sq_fd_respond(ctx, m, &pb, om, &r);
    double t = omp_get_wtime() - t0;
    if (st != SQ_OK) {
        fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
        return 1;
    }
    double upd = (double)m->n * (double)r.steps / t;
    double bw = copy_bandwidth(m->n * 4 > 16000000 ? m->n * 4 : 16000000, 10);
    double bound = bw / 24.0;
    printf("grid %zu x %zu (%zu unknowns, %.1f MB per field), %zu steps, %d threads\n", nr, nt,
           m->n, (double)m->n * 8 / 1e6, r.steps, omp_get_max_threads());
    printf("explicit scheme: %.3g node updates/s (%.3f s)\n", upd, t);
    printf("copy loop: %.3g bytes/s -> bound %.3g node updates/s (24 B each)\n", bw, bound);
    printf("ratio bound / achieved: %.2f\n", bound / upd);
    sq_fd_response_free(&r);
    sq_fd_free(m);
    sq_ctx_free(ctx);
    return 0;
}
