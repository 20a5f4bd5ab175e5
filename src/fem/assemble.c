/* assemble.c: global stiffness and mass over the free DOFs in CHOLMOD's compressed-column
 * upper triangle, the pattern built from the node graph first so that element matrices are
 * scattered in place (no triplet copy: half the memory of a triplet assembly).  Fixed DOFs
 * are simply not numbered, which eliminates the homogeneous constraints exactly. */
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "fem_impl.h"

void sq_fem_system_free(sq_fem_system *sys, cholmod_common *cc)
{
    if (!sys)
        return;
    free(sys->dof);
    if (cc) {
        cholmod_free_sparse(&sys->K, cc);
        cholmod_free_sparse(&sys->M, cc);
    }
    memset(sys, 0, sizeof *sys);
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

/* Position of row i in column j (rows sorted), or -1. */
static long find_row(const int *Ap, const int *Ai, int j, int i)
{
    long lo = Ap[j], hi = Ap[j + 1] - 1;
    while (lo <= hi) {
        long mid = (lo + hi) / 2;
        if (Ai[mid] < i)
            lo = mid + 1;
        else if (Ai[mid] > i)
            hi = mid - 1;
        else
            return mid;
    }
    return -1;
}

sq_status sq_fem_assemble(sq_ctx *ctx, const sq_fem_mesh *mesh, const sq_material *mat,
                          cholmod_common *cc, sq_fem_system *out)
{
    memset(out, 0, sizeof *out);
    size_t nn = mesh->nnodes, ne = mesh->nelems;
    int npe = mesh->nodes_per_elem;
    sq_status st = SQ_OK;
    int *n2e_p = sq_calloc(ctx, nn + 1, sizeof(int));
    int *n2e = sq_calloc(ctx, ne * (size_t)npe + 1, sizeof(int));
    int *adj_p = sq_calloc(ctx, nn + 1, sizeof(int));
    int *mark = sq_calloc(ctx, nn, sizeof(int));
    int *adj = NULL;
    out->dof = sq_calloc(ctx, 3 * nn, sizeof(int));
    if (!n2e_p || !n2e || !adj_p || !mark || !out->dof) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    size_t ndof = 0;
    for (size_t n = 0; n < nn; n++)
        for (int c = 0; c < 3; c++)
            out->dof[3 * n + (size_t)c] = mesh->fixed[n] ? -1 : (int)ndof++;
    out->ndof = ndof;
    if (ndof == 0) {
        st = sq_error(ctx, SQ_ERR_INPUT, "fem: every node is fixed: no free DOF");
        goto done;
    }
    /* Node -> elements. */
    for (size_t e = 0; e < ne; e++)
        for (int a = 0; a < npe; a++)
            n2e_p[mesh->conn[e * (size_t)npe + (size_t)a] + 1]++;
    for (size_t n = 0; n < nn; n++)
        n2e_p[n + 1] += n2e_p[n];
    {
        int *fill = mark; /* reused as a cursor, reset below */
        for (size_t n = 0; n < nn; n++)
            fill[n] = n2e_p[n];
        for (size_t e = 0; e < ne; e++)
            for (int a = 0; a < npe; a++)
                n2e[fill[mesh->conn[e * (size_t)npe + (size_t)a]]++] = (int)e;
        for (size_t n = 0; n < nn; n++)
            mark[n] = -1;
    }
    /* Node B's neighbours A <= B (the upper triangle), counted then listed. */
    for (int pass = 0; pass < 2; pass++) {
        for (size_t B = 0; B < nn; B++) {
            int cnt = 0;
            for (int k = n2e_p[B]; k < n2e_p[B + 1]; k++) {
                const int *en = mesh->conn + (size_t)n2e[k] * (size_t)npe;
                for (int a = 0; a < npe; a++) {
                    int A = en[a];
                    if (A <= (int)B && mark[A] != (int)B) {
                        mark[A] = (int)B;
                        if (pass)
                            adj[adj_p[B] + cnt] = A;
                        cnt++;
                    }
                }
            }
            if (!pass)
                adj_p[B + 1] = cnt;
            else
                qsort(adj + adj_p[B], (size_t)cnt, sizeof(int), cmp_int);
        }
        if (!pass) {
            for (size_t n = 0; n < nn; n++)
                adj_p[n + 1] += adj_p[n];
            adj = sq_calloc(ctx, (size_t)adj_p[nn] + 1, sizeof(int));
            if (!adj) {
                st = SQ_ERR_NOMEM;
                goto done;
            }
            for (size_t n = 0; n < nn; n++)
                mark[n] = -1;
        }
    }
    /* Column pattern: column (B, cb) holds rows (A, ca) with A < B, or A = B and ca <= cb. */
    size_t nnz = 0;
    for (size_t B = 0; B < nn; B++)
        for (int cb = 0; cb < 3; cb++) {
            if (out->dof[3 * B + (size_t)cb] < 0)
                continue;
            for (int k = adj_p[B]; k < adj_p[B + 1]; k++)
                for (int ca = 0; ca < 3; ca++)
                    if (out->dof[3 * (size_t)adj[k] + (size_t)ca] >= 0 &&
                        ((size_t)adj[k] < B || ca <= cb))
                        nnz++;
        }
    if (nnz > (size_t)2147483000) {
        st = sq_error(ctx, SQ_ERR_INPUT, "fem: %zu matrix entries exceed CHOLMOD's int indices",
                      nnz);
        goto done;
    }
    out->K = cholmod_allocate_sparse(ndof, ndof, nnz, 1, 1, 1, CHOLMOD_REAL, cc);
    if (!out->K) {
        st = sq_error(ctx, SQ_ERR_NOMEM, "fem: no memory for a %zu-DOF stiffness matrix", ndof);
        goto done;
    }
    {
        int *Ap = out->K->p, *Ai = out->K->i;
        size_t pos = 0;
        Ap[0] = 0;
        for (size_t B = 0; B < nn; B++)
            for (int cb = 0; cb < 3; cb++) {
                int j = out->dof[3 * B + (size_t)cb];
                if (j < 0)
                    continue;
                for (int k = adj_p[B]; k < adj_p[B + 1]; k++)
                    for (int ca = 0; ca < 3; ca++) {
                        int i = out->dof[3 * (size_t)adj[k] + (size_t)ca];
                        if (i >= 0 && ((size_t)adj[k] < B || ca <= cb))
                            Ai[pos++] = i;
                    }
                Ap[j + 1] = (int)pos;
            }
        memset(out->K->x, 0, nnz * sizeof(double));
    }
    out->M = cholmod_copy_sparse(out->K, cc);
    if (!out->M) {
        st = sq_error(ctx, SQ_ERR_NOMEM, "fem: no memory for a %zu-DOF mass matrix", ndof);
        goto done;
    }
    {
        const int *Ap = out->K->p, *Ai = out->K->i;
        double *Kx = out->K->x, *Mx = out->M->x;
        int bad = 0;
        long bad_elem = -1;
        size_t nd = 3 * (size_t)npe;
        int nthreads = sq_ctx_threads(ctx) > 0 ? sq_ctx_threads(ctx) : omp_get_max_threads();
#pragma omp parallel num_threads(nthreads)
        {
            double *Ke = malloc(nd * nd * sizeof(double)), *Me = malloc(nd * nd * sizeof(double));
            double xe[60];
            int dofs[60];
            if (!Ke || !Me) {
#pragma omp atomic write
                bad = 2;
            }
#pragma omp for schedule(dynamic, 32)
            for (long e = 0; e < (long)ne; e++) {
                if (!Ke || !Me || bad)
                    continue;
                const int *en = mesh->conn + (size_t)e * (size_t)npe;
                for (int a = 0; a < npe; a++)
                    for (int c = 0; c < 3; c++) {
                        xe[3 * a + c] = mesh->xyz[3 * (size_t)en[a] + (size_t)c];
                        dofs[3 * a + c] = out->dof[3 * (size_t)en[a] + (size_t)c];
                    }
                if (sq_fem_element(NULL, npe, xe, mat, Ke, Me) != SQ_OK) {
#pragma omp critical(sq_fem_bad)
                    {
                        bad = 1;
                        bad_elem = e;
                    }
                    continue;
                }
                for (size_t q = 0; q < nd; q++) {
                    int j = dofs[q];
                    if (j < 0)
                        continue;
                    for (size_t p = 0; p < nd; p++) {
                        int i = dofs[p];
                        if (i < 0 || i > j)
                            continue;
                        long at = find_row(Ap, Ai, j, i);
#pragma omp atomic
                        Kx[at] += Ke[p + q * nd];
#pragma omp atomic
                        Mx[at] += Me[p + q * nd];
                    }
                }
            }
            free(Ke);
            free(Me);
        }
        if (bad == 2)
            st = sq_error(ctx, SQ_ERR_NOMEM, "fem: no memory for element matrices");
        else if (bad)
            st = sq_error(ctx, SQ_ERR_INPUT,
                          "fem: element %ld has a non-positive Jacobian (inverted or "
                          "degenerate)",
                          bad_elem + 1);
    }
done:
    free(n2e_p);
    free(n2e);
    free(adj_p);
    free(adj);
    free(mark);
    if (st != SQ_OK)
        sq_fem_system_free(out, cc);
    return st;
}
