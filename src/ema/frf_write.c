/* frf_write.c: the files of an FRF estimate: frf.csv, frf.uff (dataset 58 FRFs and
 * coherences), the magnitude/phase/coherence plots and impacts.csv. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ema_impl.h"

static void set_function(sq_uff_function *fn, const sq_ema_frf_result *r, size_t c,
                         const char *name, int coherence)
{
    sq_uff_function_init(fn);
    fn->func_type = coherence ? SQ_UFF_COHERENCE : SQ_UFF_FRF;
    fn->is_complex = !coherence;
    fn->resp_node = r->frf.resp_node[c];
    fn->resp_dir = r->frf.resp_dir[c];
    fn->ref_node = 0;
    fn->ref_dir = 3;
    snprintf(fn->id[0], sizeof fn->id[0], "%s %s", coherence ? "coherence" : "FRF", name);
    snprintf(fn->id[1], sizeof fn->id[1], "squeal frf, %zu impacts averaged", r->nused);
    if (r->frf.exp_tau > 0)
        snprintf(fn->id[3], sizeof fn->id[3], "exponential window tau_s=%.9g", r->frf.exp_tau);
    fn->x0 = r->frf.freq[0];
    fn->dx = r->frf.freq[1] - r->frf.freq[0];
    fn->axis[0] = (sq_uff_axis){18, 0, 0, 0, "Frequency", "Hz"};
    static const int num[] = {8, 11, 12};
    fn->axis[1] = (sq_uff_axis){coherence ? 0 : num[r->frf.quantity], 0, 0, 0, "Response", "SI"};
    fn->axis[2] = (sq_uff_axis){coherence ? 0 : 13, 0, 0, 0, "Force", "N"};
}

/* FRFs and coherences as UFF 58 functions, two per channel. */
static sq_status uff_functions(sq_ctx *ctx, const sq_ema_hammer *rec, const sq_ema_frf_result *r,
                               sq_uff_file *u)
{
    size_t nc = r->frf.nch, nf = r->frf.nf;
    u->functions = sq_calloc(ctx, 2 * nc, sizeof *u->functions);
    if (!u->functions)
        return SQ_ERR_NOMEM;
    u->nfunctions = 2 * nc;
    sq_status st = SQ_OK;
    for (size_t c = 0; !st && c < nc; c++)
        for (int coh = 0; coh < 2; coh++) {
            sq_uff_function *fn = &u->functions[2 * c + (size_t)coh];
            set_function(fn, r, c, rec->resp_names[c], coh);
            if ((st = sq_uff_function_alloc(ctx, fn, nf)))
                break;
            for (size_t k = 0; k < nf; k++) {
                fn->x[k] = r->frf.freq[k];
                fn->y[k] = coh ? r->coherence[c * nf + k] : r->frf.h[c * nf + k];
            }
        }
    return st;
}

static sq_status write_frf_csv(sq_ctx *ctx, const char *dir, const sq_ema_hammer *rec,
                               const sq_ema_frf_result *r)
{
    size_t nc = r->frf.nch, nf = r->frf.nf, ncol = 1 + 5 * nc;
    double *d = sq_calloc(ctx, nf * ncol, sizeof *d);
    char **hdr = sq_calloc(ctx, ncol, sizeof *hdr);
    sq_status st = (!d || !hdr) ? SQ_ERR_NOMEM : SQ_OK;
    static const char *const part[] = {"per_n_re", "per_n_im", "per_n_mag", "phase_deg", "coherence"};
    if (!st && !(hdr[0] = sq_strdup(ctx, "frequency_hz")))
        st = SQ_ERR_NOMEM;
    for (size_t c = 0; !st && c < nc; c++)
        for (int j = 0; !st && j < 5; j++)
            if (!(hdr[1 + 5 * c + (size_t)j] = ema_join(ctx, rec->resp_names[c], "_", part[j])))
                st = SQ_ERR_NOMEM;
    for (size_t k = 0; !st && k < nf; k++) {
        double *row = d + k * ncol;
        row[0] = r->frf.freq[k];
        for (size_t c = 0; c < nc; c++) {
            double complex h = r->frf.h[c * nf + k];
            double v[5] = {creal(h), cimag(h), cabs(h), carg(h) * 180 / SQ_PI,
                           r->coherence[c * nf + k]};
            memcpy(row + 1 + 5 * c, v, sizeof v);
        }
    }
    char comment[160];
    snprintf(comment, sizeof comment, "squeal frf: %s estimate, %zu of %zu impacts, block %zu "
             "samples%s", r->estimator == SQ_EMA_H2 ? "H2" : "H1", r->nused, r->nimpacts, r->block,
             r->frf.exp_tau > 0 ? ", exponential window (see exp_tau in the UFF)" : "");
    if (!st)
        st = sq_csv_write_in(ctx, dir, "frf.csv", nf, ncol, (const char *const *)hdr, d, comment);
    ema_free_names(hdr, ncol);
    free(d);
    return st;
}

static sq_status write_impacts(sq_ctx *ctx, const char *dir, const sq_ema_frf_result *r)
{
    static const char *const ih[] = {"time_s", "peak_n", "double_hit", "overload", "used"};
    double *id = sq_calloc(ctx, 5 * r->nimpacts + 1, sizeof *id);
    if (!id)
        return SQ_ERR_NOMEM;
    for (size_t i = 0; i < r->nimpacts; i++) {
        const sq_ema_impact *p = &r->impacts[i];
        double v[5] = {p->time_s, p->peak_n, p->double_hit, p->overload, p->used};
        memcpy(id + 5 * i, v, sizeof v);
    }
    sq_status st = sq_csv_write_in(ctx, dir, "impacts.csv", r->nimpacts, 5, ih, id,
                                   "impacts found in the force signal");
    free(id);
    return st;
}

sq_status sq_ema_frf_write(sq_ctx *ctx, const char *dir, const sq_ema_hammer *rec,
                           const sq_ema_frf_result *result)
{
    sq_uff_file u = {0};
    sq_status st = uff_functions(ctx, rec, result, &u);
    if (!st)
        st = write_frf_csv(ctx, dir, rec, result);
    char *path = NULL;
    if (!st && !(st = sq_output_path(ctx, dir, "frf.uff", &path)))
        st = sq_uff_write(ctx, path, &u, 0);
    free(path);
    path = NULL;
    if (!st && !(st = sq_output_path(ctx, dir, "frf", &path)))
        st = sq_ema_plot_frf(ctx, path, &result->frf, result->coherence);
    free(path);
    if (!st)
        st = write_impacts(ctx, dir, result);
    sq_uff_file_free(&u);
    return st;
}
