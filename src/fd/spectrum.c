/* spectrum.c: amplitude spectrum of a probe history (core's Hann-windowed spectrum of the
 * history less its mean) and its peaks, refined by a parabola through the log amplitudes
 * (Smith, Spectral Audio Signal Processing, 2011, "Quadratic interpolation of spectral peaks"). */
#include <math.h>
#include <stdlib.h>

#include "core_shared.h"
#include "fd_impl.h"

sq_status sq_fd_spectrum(sq_ctx *ctx, const double *x, size_t n, double dt, double *freq,
                         double *amplitude)
{
    double mean = 0; /* sq_spectrum_hann refuses fewer than 4 samples */
    for (size_t k = 0; k < n; k++)
        mean += x[k];
    mean /= (double)n;
    return sq_spectrum_hann(ctx, x, n, 1, mean, dt, freq, amplitude);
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
