/* spectrum.c: amplitude spectrum of a probe history (FFTW r2c, Hann window with its
 * coherent gain 1/2 undone) and its peaks, refined by a parabola through the log amplitudes
 * (Smith, Spectral Audio Signal Processing, 2011, "Quadratic interpolation of spectral peaks"). */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>

#include "fd_impl.h"

sq_status sq_fd_spectrum(sq_ctx *ctx, const double *x, size_t n, double dt, double *freq,
                         double *amplitude)
{
    if (n < 4)
        return sq_error(ctx, SQ_ERR_INPUT, "fd: a spectrum needs at least 4 samples (got %zu)", n);
    size_t nf = n / 2 + 1;
    double *in = fftw_malloc(n * sizeof *in);
    fftw_complex *outc = fftw_malloc(nf * sizeof *outc);
    if (!in || !outc) {
        fftw_free(in);
        fftw_free(outc);
        return sq_error(ctx, SQ_ERR_NOMEM, "fd: out of memory for a %zu-point FFT", n);
    }
    /* FFTW_ESTIMATE plans without overwriting the input, so fill it afterwards */
    fftw_plan plan = fftw_plan_dft_r2c_1d((int)n, in, outc, FFTW_ESTIMATE);
    double mean = 0;
    for (size_t k = 0; k < n; k++)
        mean += x[k];
    mean /= (double)n;
    for (size_t k = 0; k < n; k++) {
        double hann = 0.5 - 0.5 * cos(2 * SQ_PI * (double)k / (double)n);
        in[k] = (x[k] - mean) * hann;
    }
    fftw_execute(plan);
    for (size_t k = 0; k < nf; k++) {
        double re = outc[k][0], im = outc[k][1];
        /* one-sided amplitude of a sinusoid: 2 |X| / n, times 2 for the Hann coherent gain */
        double scale = (k == 0 || 2 * k == n) ? 2.0 : 4.0;
        amplitude[k] = scale * sqrt(re * re + im * im) / (double)n;
        freq[k] = (double)k / ((double)n * dt);
    }
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(outc);
    return SQ_OK;
}

size_t sq_fd_peaks(const double *freq, const double *amp, size_t nf, double rel, size_t max,
                   double *peak_f, double *peak_a)
{
    double big = 0;
    for (size_t k = 1; k < nf; k++)
        big = fmax(big, amp[k]);
    size_t np = 0;
    for (size_t k = 2; k + 1 < nf; k++) {
        if (!(amp[k] > amp[k - 1] && amp[k] >= amp[k + 1] && amp[k] >= rel * big && amp[k] > 0))
            continue;
        double f, a;
        if (amp[k - 1] > 0 && amp[k + 1] > 0) {
            double l = log(amp[k - 1]), c = log(amp[k]), r = log(amp[k + 1]);
            double den = l - 2 * c + r;
            double d = den != 0 ? 0.5 * (l - r) / den : 0;
            f = freq[k] + d * (freq[k + 1] - freq[k]);
            a = exp(c - 0.25 * (l - r) * d);
        } else {
            f = freq[k];
            a = amp[k];
        }
        /* keep the `max` largest, sorted by descending amplitude */
        size_t pos = np < max ? np : max;
        while (pos > 0 && peak_a[pos - 1] < a) {
            if (pos < max) {
                peak_a[pos] = peak_a[pos - 1];
                peak_f[pos] = peak_f[pos - 1];
            }
            pos--;
        }
        if (pos < max) {
            peak_a[pos] = a;
            peak_f[pos] = f;
            if (np < max)
                np++;
        }
    }
    return np;
}
