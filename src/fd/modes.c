/* modes.c: natural modes of the finite-difference plate.  The operator is block
 * circulant in theta, so its spectrum is exactly the union over harmonics n of the spectra
 * of the radial blocks B_n = sum_p s_n^p radial[p] (docs/theory-fd.md); each small dense
 * (non-symmetric: the free-edge ghosts) block goes to LAPACK dgeev. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"

/* Eigenvalues (and right vectors when vr != NULL) of B_n; fails on complex pairs that are
 * not round-off, which a consistent discretisation of the self-adjoint plate never has. */
static sq_status block_eig(sq_ctx *ctx, const sq_fd_model *m, int n, double *work, double *wr,
                           double *wi, double *vr)
{
    size_t nu = m->nu;
    sq_fd_block(m, sq_fd_symbol(m, n), work);
    lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', vr ? 'V' : 'N', (lapack_int)nu, work,
                                    (lapack_int)nu, wr, wi, NULL, 1, vr, (lapack_int)nu);
    if (info != 0)
        return sq_error(ctx, SQ_ERR_LIBRARY, "fd: LAPACK dgeev failed (info %d) for harmonic %d",
                        (int)info, n);
    double big = 0;
    for (size_t k = 0; k < nu; k++)
        big = fmax(big, fabs(wr[k]));
    for (size_t k = 0; k < nu; k++)
        if (fabs(wi[k]) > 1e-6 * big)
            return sq_error(ctx, SQ_ERR_NOCONV,
                            "fd: harmonic %d has a complex eigenvalue %g%+gi of the discrete "
                            "operator (grid too coarse for this edge?)",
                            n, wr[k], wi[k]);
    return SQ_OK;
}

sq_status sq_fd_omega_max(sq_ctx *ctx, const sq_fd_model *m, double *omega_max)
{
    size_t nu = m->nu;
    double *work = sq_calloc(ctx, nu * nu + 2 * nu, sizeof(double));
    if (!work)
        return SQ_ERR_NOMEM;
    double *wr = work + nu * nu, *wi = wr + nu, lmax = 0;
    sq_status st = SQ_OK;
    for (int n = 0; n <= (int)(m->nt / 2) && st == SQ_OK; n++) {
        st = block_eig(ctx, m, n, work, wr, wi, NULL);
        for (size_t k = 0; st == SQ_OK && k < nu; k++)
            lmax = fmax(lmax, wr[k]);
    }
    free(work);
    *omega_max = sqrt(m->rigidity * lmax / m->mass);
    return st;
}

typedef struct {
    double lambda; /* eigenvalue of A, 1/m^4 */
    int n, s;
} cand;

static int cand_cmp(const void *a, const void *b)
{
    double x = ((const cand *)a)->lambda, y = ((const cand *)b)->lambda;
    return (x > y) - (x < y);
}

/* Sign changes of a radial vector, ignoring entries below 1e-6 of its largest. */
static int sign_changes(const double *v, size_t stride, size_t nu)
{
    double big = 0;
    for (size_t k = 0; k < nu; k++)
        big = fmax(big, fabs(v[k * stride]));
    int changes = 0, last = 0;
    for (size_t k = 0; k < nu; k++) {
        double x = v[k * stride];
        if (fabs(x) <= 1e-6 * big)
            continue;
        int sg = x > 0 ? 1 : -1;
        if (last && sg != last)
            changes++;
        last = sg;
    }
    return changes;
}

static void fill_mode(const sq_fd_model *m, const cand *c, sq_plate_mode *md)
{
    memset(md, 0, sizeof *md);
    double lam = c->lambda > 0 ? c->lambda : 0;
    double a = m->disc.outer_radius;
    md->lambda2 = a * a * sqrt(lam);
    md->frequency_hz = sqrt(m->rigidity * lam / m->mass) / (2 * SQ_PI);
    md->nodal_diameters = c->n;
    md->nodal_circles = c->s;
    md->multiplicity = (c->n == 0 || 2 * c->n == (int)m->nt) ? 1 : 2;
    md->k = sqrt(sqrt(lam));
}

void sq_fd_modes_defaults(sq_fd_modes_options *opt)
{
    sq_plate_defaults(opt);
}

void sq_fd_modes_config(sq_config *cfg, sq_fd_modes_options *opt)
{
    sq_plate_config(cfg, opt);
}

void sq_fd_modes_result_free(sq_fd_modes_result *result)
{
    sq_plate_result_free(result);
}

sq_status sq_fd_modes_write(sq_ctx *ctx, const char *dir, const sq_fd_modes_result *result)
{
    return sq_plate_write(ctx, dir, result); /* has_shapes = 0: modes.csv alone */
}

sq_status sq_fd_modes_run(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_modes_options *opt,
                          sq_fd_modes_result *out)
{
    memset(out, 0, sizeof *out);
    out->disc = m->disc;
    size_t nu = m->nu;
    int nmax = (int)(m->nt / 2);
    if (opt->max_diameters >= 0 && opt->max_diameters < nmax)
        nmax = opt->max_diameters;
    size_t ncand = (size_t)(nmax + 1) * nu;
    double *work = sq_calloc(ctx, 2 * nu * nu + 2 * nu, sizeof(double));
    cand *cs = sq_calloc(ctx, ncand, sizeof *cs);
    if (!work || !cs) {
        free(work);
        free(cs);
        return SQ_ERR_NOMEM;
    }
    double *vr = work + nu * nu, *wr = vr + nu * nu, *wi = wr + nu;
    int freefree = m->disc.inner_edge == SQ_EDGE_FREE && m->disc.outer_edge == SQ_EDGE_FREE;
    cand rigid[2];
    size_t nc = 0, nrigid = 0;
    sq_status st = SQ_OK;
    for (int n = 0; n <= nmax && st == SQ_OK; n++) {
        st = block_eig(ctx, m, n, work, wr, wi, vr);
        if (st != SQ_OK)
            break;
        size_t lowest = 0;
        for (size_t k = 1; k < nu; k++)
            if (wr[k] < wr[lowest])
                lowest = k;
        for (size_t k = 0; k < nu; k++) {
            cand c = {wr[k], n, sign_changes(vr + k, nu, nu)};
            /* a free-free plate translates (n = 0) and tilts (n = 1) without strain */
            if (freefree && n <= 1 && k == lowest)
                rigid[nrigid++] = c;
            else
                cs[nc++] = c;
        }
    }
    if (st == SQ_OK) {
        qsort(cs, nc, sizeof *cs, cand_cmp);
        size_t keep = nc;
        if (opt->fmax_hz > 0) {
            double lcut = pow(2 * SQ_PI * opt->fmax_hz, 2) * m->mass / m->rigidity;
            keep = 0;
            while (keep < nc && cs[keep].lambda <= lcut)
                keep++;
        }
        if (opt->count > 0 && opt->count < keep)
            keep = opt->count;
        out->modes = sq_calloc(ctx, keep ? keep : 1, sizeof *out->modes);
        out->rigid = sq_calloc(ctx, 2, sizeof *out->rigid);
        if (!out->modes || !out->rigid) {
            st = SQ_ERR_NOMEM;
        } else {
            for (size_t k = 0; k < keep; k++)
                fill_mode(m, &cs[k], &out->modes[k]);
            out->count = keep;
            for (size_t k = 0; k < nrigid; k++) {
                fill_mode(m, &rigid[k], &out->rigid[k]);
                out->rigid[k].frequency_hz = 0;
                out->rigid[k].lambda2 = 0;
            }
            out->rigid_count = nrigid;
        }
    }
    if (st != SQ_OK)
        sq_plate_result_free(out);
    free(work);
    free(cs);
    return st;
}
