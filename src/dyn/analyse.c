/* analyse.c: long-time behaviour of a simulated run: steady sliding, limit cycle (period
 * from mean-level crossings, amplitudes, stick fraction), divergence; spectrum with FFTW
 * (Hann window, one-sided amplitude; Harris, Proc. IEEE 66, 1978). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_shared.h"
#include "dyn_impl.h"

/* Period from upward crossings of the mean: the smallest k (crossings per period, for
 * signals crossing several times per cycle) whose k-step intervals all agree. */
static sq_status crossing_period(sq_ctx *ctx, const double *t, const double *x, size_t stride,
                                 size_t i0, size_t i1, double mean, double dt, double *out)
{
    size_t cap = i1 - i0, nc = 0;
    *out = NAN;
    double *c = sq_calloc(ctx, cap + 1, sizeof *c);
    if (!c)
        return SQ_ERR_NOMEM;
    for (size_t i = i0 + 1; i < i1; i++) {
        double a = x[(i - 1) * stride] - mean, b = x[i * stride] - mean;
        if (a < 0 && b >= 0)
            c[nc++] = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
    }
    double period = NAN;
    for (size_t k = 1; k <= 8 && nc >= 2 * k + 1; k++) {
        size_t m = (nc - 1) / k; /* whole periods covered */
        double T = (c[m * k] - c[0]) / (double)m, worst = 0;
        for (size_t i = 0; i + k < nc; i++)
            worst = fmax(worst, fabs(c[i + k] - c[i] - T));
        if (worst <= 0.01 * T + 2 * dt) {
            period = T;
            break;
        }
    }
    free(c);
    *out = period;
    return SQ_OK;
}

/* Largest 2^a 3^b 5^c <= n: FFTW is fastest on such lengths. */
static size_t smooth_size(size_t n)
{
    for (size_t L = n; L > 1; L--) {
        size_t q = L;
        while (q % 2 == 0)
            q /= 2;
        while (q % 3 == 0)
            q /= 3;
        while (q % 5 == 0)
            q /= 5;
        if (q == 1)
            return L;
    }
    return 1;
}

/* Hann-windowed one-sided amplitude spectrum (core's sq_spectrum_hann) of every dof about
 * its offset over the last samples of [i0, i1) (a smooth FFT length). */
static sq_status spectrum(sq_ctx *ctx, sq_dyn_simulate_result *r, size_t i0, size_t i1, double dt)
{
    const size_t L = smooth_size(i1 - i0), n = r->ndof, nf = L / 2 + 1;
    i0 = i1 - L;
    if (L < 4)
        return SQ_OK; /* too short a history for a spectrum: none (nfreq = 0) */
    r->freq = sq_calloc(ctx, nf, sizeof *r->freq);
    r->spectrum = sq_calloc(ctx, nf * n, sizeof *r->spectrum);
    double *amp = sq_calloc(ctx, nf, sizeof *amp);
    sq_status st = r->freq && r->spectrum && amp ? SQ_OK : SQ_ERR_NOMEM;
    if (st == SQ_OK)
        r->nfreq = nf;
    for (size_t j = 0; j < n && st == SQ_OK; j++) {
        st = sq_spectrum_hann(ctx, r->x + i0 * n + j, L, n, r->offset[j], dt, r->freq, amp);
        for (size_t k = 0; k < nf && st == SQ_OK; k++)
            r->spectrum[k * n + j] = amp[k];
    }
    free(amp);
    return st;
}

/* Peak of dof j's spectrum (above DC), refined by a parabola through three bins. */
static double dominant(const sq_dyn_simulate_result *r, size_t j)
{
    const size_t n = r->ndof;
    size_t best = 0;
    for (size_t k = 1; k < r->nfreq; k++)
        if (best == 0 || r->spectrum[k * n + j] > r->spectrum[best * n + j])
            best = k;
    if (best == 0)
        return NAN;
    double f = r->freq[best];
    if (best + 1 < r->nfreq) {
        double a = r->spectrum[(best - 1) * n + j], b = r->spectrum[best * n + j],
               c = r->spectrum[(best + 1) * n + j];
        double den = a - 2 * b + c;
        if (den < 0)
            f += 0.5 * (a - c) / den * (r->freq[1] - r->freq[0]);
    }
    return f;
}

/* Fraction of samples [i0, i1) with some contact stuck. */
static double stick_fraction(const sq_dyn_simulate_result *r, size_t i0, size_t i1)
{
    size_t stuck = 0;
    for (size_t i = i0; i < i1; i++) {
        int any = 0;
        for (size_t c = 0; c < r->ncontact; c++)
            any |= r->mode[i * r->ncontact + c] == SQ_DYN_STICK;
        stuck += (size_t)any;
    }
    return i1 > i0 ? (double)stuck / (double)(i1 - i0) : 0;
}

typedef struct {
    double amp, mean, mid, peak; /* half range, mean, mid-range, largest |x| */
} window_stats;

static window_stats stats(const double *x, size_t stride, size_t i0, size_t i1)
{
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (size_t i = i0; i < i1; i++) {
        double v = x[i * stride];
        lo = fmin(lo, v);
        hi = fmax(hi, v);
        sum += v;
    }
    return (window_stats){0.5 * (hi - lo), sum / (double)(i1 - i0), 0.5 * (hi + lo),
                          fmax(fabs(lo), fabs(hi))};
}

sq_status dyn_analyse(sq_ctx *ctx, const sq_dyn_model *m, sq_dyn_simulate_result *r, int want_spectrum)
{
    const size_t n = r->ndof, nt = r->nt;
    const double dt = m->time_step;
    size_t i0 = (size_t)ceil((1 - m->settle_fraction) * (double)(nt - 1));
    if (i0 + 8 > nt)
        i0 = nt > 8 ? nt - 8 : 0;
    const size_t mid = (i0 + nt) / 2;
    int finite = 1;
    for (size_t i = 0; i < nt * n; i++)
        finite &= isfinite(r->x[i]) && isfinite(r->v[i]);
    for (size_t j = 0; j < n; j++) {
        window_stats w = stats(r->x + j, n, i0, nt);
        r->amplitude[j] = w.amp;
        r->offset[j] = w.mean;
    }
    r->stick_fraction = stick_fraction(r, i0, nt);
    if (r->stopped || !finite || nt < 16) {
        r->classification = r->stopped || !finite ? SQ_DYN_DIVERGENT : SQ_DYN_UNSETTLED;
        return SQ_OK;
    }
    /* scale: the largest displacement of the whole run of a classified dof */
    double scale = 0, amax = 0;
    size_t ref = 0;
    for (size_t j = 0; j < n; j++) {
        if (!m->classify[j])
            continue;
        scale = fmax(scale, stats(r->x + j, n, 0, nt).peak);
        if (r->amplitude[j] >= amax) {
            amax = r->amplitude[j];
            ref = j;
        }
    }
    const double tol = 1e-6 * scale + 1e-300;
    int steady = 1, stationary = 1, grows = 0;
    for (size_t j = 0; j < n; j++) {
        if (!m->classify[j])
            continue;
        window_stats a = stats(r->x + j, n, i0, mid), b = stats(r->x + j, n, mid, nt);
        /* mid-range, not mean: a window holding a fraction of a period shifts the mean */
        steady &= b.amp <= tol && fabs(b.mid - a.mid) <= tol;
        double s = fmax(fmax(b.amp, fabs(b.mid)), tol);
        stationary &= fabs(b.amp - a.amp) <= 0.02 * fmax(b.amp, tol) &&
                      fabs(b.mid - a.mid) <= 0.02 * s;
        grows |= b.peak > 2 * a.peak && b.peak > 1e3 * tol;
    }
    if (want_spectrum) {
        sq_status st = spectrum(ctx, r, i0, nt, dt);
        if (st != SQ_OK)
            return st;
        if (!steady)
            r->dominant_frequency_hz = dominant(r, ref);
    }
    if (steady) {
        r->classification = SQ_DYN_STEADY_SLIDING;
        return SQ_OK;
    }
    if (stationary) {
        window_stats w = stats(r->x + ref, n, i0, nt);
        sq_status st = crossing_period(ctx, r->t, r->x + ref, n, i0, nt, w.mid, dt, &r->period_s);
        if (st != SQ_OK)
            return st;
        r->classification = isfinite(r->period_s) ? SQ_DYN_LIMIT_CYCLE : SQ_DYN_UNSETTLED;
        if (isfinite(r->period_s)) {
            /* over whole periods only, so a partial cycle does not bias the fraction */
            double span = floor((r->t[nt - 1] - r->t[i0]) / r->period_s) * r->period_s;
            size_t k0 = nt - 1 - (size_t)floor(span / dt + 0.5);
            r->stick_fraction = stick_fraction(r, k0, nt - 1);
        }
        return SQ_OK;
    }
    r->classification = grows ? SQ_DYN_DIVERGENT : SQ_DYN_UNSETTLED;
    return SQ_OK;
}
