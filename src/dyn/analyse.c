/* analyse.c: long-time behaviour of a simulated run: steady sliding, limit cycle (period
 * from mean-level crossings, amplitudes, stick fraction), divergence; spectrum with FFTW
 * (Hann window, one-sided amplitude; Harris, Proc. IEEE 66, 1978). */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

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

/* Hann-windowed one-sided amplitude spectrum of every dof over the last samples of
 * [i0, i1) (a smooth FFT length). */
static sq_status spectrum(sq_ctx *ctx, sq_dyn_result *r, size_t i0, size_t i1, double dt)
{
    const size_t L = smooth_size(i1 - i0), n = r->ndof, nf = L / 2 + 1;
    i0 = i1 - L;
    double *in = fftw_malloc(L * sizeof *in);
    fftw_complex *outc = fftw_malloc(nf * sizeof *outc);
    r->freq = sq_calloc(ctx, nf, sizeof *r->freq);
    r->spectrum = sq_calloc(ctx, nf * n, sizeof *r->spectrum);
    fftw_plan plan = NULL;
    if (in && outc) {
        /* the FFTW planner is not thread-safe; execution of a plan is */
#pragma omp critical(sq_fftw_planner)
        plan = fftw_plan_dft_r2c_1d((int)L, in, outc, FFTW_ESTIMATE);
    }
    sq_status st = SQ_OK;
    if (!in || !outc || !r->freq || !r->spectrum || !plan) {
        st = sq_error(ctx, SQ_ERR_NOMEM, "out of memory for the spectrum");
        goto done;
    }
    r->nfreq = nf;
    double wsum = 0;
    for (size_t i = 0; i < L; i++)
        wsum += 0.5 - 0.5 * cos(2 * SQ_PI * (double)i / (double)L);
    for (size_t k = 0; k < nf; k++)
        r->freq[k] = (double)k / ((double)L * dt);
    for (size_t j = 0; j < n; j++) {
        for (size_t i = 0; i < L; i++) {
            double w = 0.5 - 0.5 * cos(2 * SQ_PI * (double)i / (double)L);
            in[i] = w * (r->x[(i0 + i) * n + j] - r->offset[j]);
        }
        fftw_execute(plan);
        for (size_t k = 0; k < nf; k++)
            r->spectrum[k * n + j] = (k ? 2 : 1) * hypot(outc[k][0], outc[k][1]) / wsum;
    }
done:
    if (plan) {
#pragma omp critical(sq_fftw_planner)
        fftw_destroy_plan(plan);
    }
    fftw_free(in);
    fftw_free(outc);
    return st;
}

/* Peak of dof j's spectrum (above DC), refined by a parabola through three bins. */
static double dominant(const sq_dyn_result *r, size_t j)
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
static double stick_fraction(const sq_dyn_result *r, size_t i0, size_t i1)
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

sq_status dyn_analyse(sq_ctx *ctx, const sq_dyn_model *m, sq_dyn_result *r, int want_spectrum)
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
