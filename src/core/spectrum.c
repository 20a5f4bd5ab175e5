/* spectrum.c: the Hann-windowed amplitude spectrum (FFTW r2c) shared by the FD plate's
 * probes and the lumped models' histories, and the lock around FFTW's planner
 * (FFTW 3 manual, sec. 5.4 "Thread safety": only fftw_execute is thread-safe). */
#include <fftw3.h>
#include <math.h>
#include <pthread.h>

#include "core_shared.h"

static pthread_mutex_t fftw_planner = PTHREAD_MUTEX_INITIALIZER;

void sq_fftw_planner_lock(void) { pthread_mutex_lock(&fftw_planner); }
void sq_fftw_planner_unlock(void) { pthread_mutex_unlock(&fftw_planner); }

sq_status sq_spectrum_hann(sq_ctx *ctx, const double *x, size_t n, size_t stride,
                           double offset, double dt, double *freq, double *amplitude)
{
    if (n < 4)
        return sq_error(ctx, SQ_ERR_INPUT, "a spectrum needs at least 4 samples (got %zu)", n);
    size_t nf = n / 2 + 1;
    double *in = fftw_malloc(n * sizeof *in);
    fftw_complex *outc = fftw_malloc(nf * sizeof *outc);
    fftw_plan plan = NULL;
    if (in && outc) {
        /* FFTW_ESTIMATE plans without overwriting the input, so fill it afterwards */
        sq_fftw_planner_lock();
        plan = fftw_plan_dft_r2c_1d((int)n, in, outc, FFTW_ESTIMATE);
        sq_fftw_planner_unlock();
    }
    if (!plan) {
        fftw_free(in);
        fftw_free(outc);
        return sq_error(ctx, SQ_ERR_NOMEM, "out of memory for a %zu-point FFT", n);
    }
    for (size_t k = 0; k < n; k++) {
        double hann = 0.5 - 0.5 * cos(2 * SQ_PI * (double)k / (double)n);
        in[k] = (x[k * stride] - offset) * hann;
    }
    fftw_execute(plan);
    for (size_t k = 0; k < nf; k++) {
        double re = outc[k][0], im = outc[k][1];
        /* one-sided amplitude of a sinusoid: 2 |X| / n, times 2 for the Hann coherent gain */
        double scale = (k == 0 || 2 * k == n) ? 2.0 : 4.0;
        amplitude[k] = scale * sqrt(re * re + im * im) / (double)n;
        freq[k] = (double)k / ((double)n * dt);
    }
    sq_fftw_planner_lock();
    fftw_destroy_plan(plan);
    sq_fftw_planner_unlock();
    fftw_free(in);
    fftw_free(outc);
    return SQ_OK;
}
