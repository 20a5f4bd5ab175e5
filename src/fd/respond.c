/* respond.c: the respond analysis of the FD plate: the time step, the static solution under
 * constant loads, the transient (transient.c), then each probe's spectrum and peaks. */
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"

void sq_fd_respond_result_free(sq_fd_respond_result *r)
{
    if (!r)
        return;
    SQ_FREE_ALL(r->time, r->probe, r->snap_time, r->snap, r->freq, r->amplitude, r->npeaks,
                r->peak_hz, r->peak_m, r->static_w);
    memset(r, 0, sizeof *r);
}

/* D A w = p under the loads at t = 0 (all constant), into a new array over the unknowns. */
static sq_status static_solution(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p,
                                 double **out)
{
    double *press = sq_calloc(ctx, m->n, sizeof *press), *w = sq_calloc(ctx, m->n, sizeof *w);
    sq_status s = press && w ? SQ_OK : SQ_ERR_NOMEM;
    if (s == SQ_OK) {
        sq_fd_problem_pressure(m, p, 0, press);
        s = sq_fd_static(ctx, m, press, w);
    }
    free(press);
    if (s != SQ_OK) {
        free(w);
        w = NULL;
    }
    *out = w;
    return s;
}

/* Amplitude spectrum and peaks of every probe history (none below 4 samples: then every
 * probe has 0 peaks). */
static sq_status spectra(sq_ctx *ctx, sq_fd_respond_result *r)
{
    size_t np = r->nprobes, n = r->nsamples, nf = n >= 4 ? n / 2 + 1 : 0, slots = np ? np : 1;
    r->npeaks = sq_calloc(ctx, slots, sizeof *r->npeaks);
    r->peak_hz = sq_calloc(ctx, slots * SQ_FD_MAX_PEAKS, sizeof *r->peak_hz);
    r->peak_m = sq_calloc(ctx, slots * SQ_FD_MAX_PEAKS, sizeof *r->peak_m);
    if (!r->npeaks || !r->peak_hz || !r->peak_m)
        return SQ_ERR_NOMEM;
    if (!nf)
        return SQ_OK;
    r->freq = sq_calloc(ctx, nf, sizeof *r->freq);
    r->amplitude = sq_calloc(ctx, nf * slots, sizeof *r->amplitude);
    if (!r->freq || !r->amplitude)
        return SQ_ERR_NOMEM;
    r->nfreq = nf;
    double ds = r->time[1] - r->time[0];
    for (size_t k = 0; k < np; k++) {
        sq_status s = sq_fd_spectrum(ctx, r->probe + k * n, n, ds, r->freq, r->amplitude + k * nf);
        if (s != SQ_OK)
            return s;
        r->npeaks[k] = sq_fd_peaks(r->freq, r->amplitude + k * nf, nf, 0.05, SQ_FD_MAX_PEAKS,
                                   r->peak_hz + k * SQ_FD_MAX_PEAKS,
                                   r->peak_m + k * SQ_FD_MAX_PEAKS);
    }
    return SQ_OK;
}

sq_status sq_fd_respond_levels(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p,
                               double omega_max, size_t levels, sq_fd_respond_result *out)
{
    memset(out, 0, sizeof *out);
    out->model = m;
    out->problem = p;
    sq_status st = SQ_OK;
    if (!(omega_max > 0))
        st = sq_fd_omega_max(ctx, m, &omega_max);
    if (st == SQ_OK) {
        out->dt_max = 2 / omega_max;
        st = sq_fd_choose_step(ctx, &p->transient, out->dt_max, &out->dt, &out->steps);
    }
    /* an unstable explicit step is refused before the static solve */
    if (st == SQ_OK && sq_fd_problem_is_static(p))
        st = static_solution(ctx, m, p, &out->static_w);
    if (st == SQ_OK)
        st = sq_fd_transient(ctx, m, p, levels, out);
    if (st == SQ_OK)
        st = spectra(ctx, out);
    if (st != SQ_OK)
        sq_fd_respond_result_free(out);
    return st;
}

sq_status sq_fd_respond_run(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p,
                            double omega_max, sq_fd_respond_result *out)
{
    return sq_fd_respond_levels(ctx, m, p, omega_max, 0, out);
}
