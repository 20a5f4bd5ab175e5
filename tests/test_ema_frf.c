/* test_ema_frf.c: H1/H2 estimation from simulated hammer data of a known 2-DOF system.
 * The time data are the exact response to half-sine impacts by modal superposition of
 * impulse responses (closed-form convolution), so the reference is the analytic receptance
 * H_j1(s) = sum_r phi_jr phi_1r / (s^2 + 2 zeta_r w_r s + w_r^2) (Ewins, "Modal Testing"). */
#include <complex.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "sq_test.h"
#include "squeal/sq_ema.h"

static const double FR[2] = {40.0, 95.0}, ZR[2] = {0.02, 0.015};
static const double PHI[2][2] = {{0.6, 0.8}, {0.8, -0.6}}; /* PHI[dof][mode], unit masses */
#define FS 10000.0
#define TP 0.002 /* pulse duration, s */

static double complex lambda(int r)
{
    double w = 2 * M_PI * FR[r];
    return -ZR[r] * w + I * w * sqrt(1 - ZR[r] * ZR[r]);
}

static double complex receptance(int j, double complex s)
{
    double complex h = 0;
    for (int r = 0; r < 2; r++) {
        double w = 2 * M_PI * FR[r];
        h += PHI[j][r] * PHI[0][r] / (s * s + 2 * ZR[r] * w * s + w * w);
    }
    return h;
}

/* Response of DOF j at t to the haversine F0 (1 - cos(2 pi tau / TP)) / 2, 0 <= tau <= TP,
 * at DOF 1: y = sum_r 2 Re(R_r int_0^u e^{l (t - tau)} f(tau) dtau), u = min(t, TP).  A
 * haversine rather than a half-sine: its spectrum falls as 1/f^3, so aliasing of the sampled
 * force stays below 1e-4 at FS (a real front end has an anti-aliasing filter). */
static double response(int j, double t, double f0)
{
    if (t <= 0)
        return 0;
    double b = 2 * M_PI / TP, u = t < TP ? t : TP, y = 0;
    for (int r = 0; r < 2; r++) {
        double complex l = lambda(r), res = PHI[j][r] * PHI[0][r] / (2 * I * cimag(l));
        double complex e = cexp(-l * u);
        double complex c = (e * (-l * cos(b * u) + b * sin(b * u)) + l) / (l * l + b * b);
        double complex in = cexp(l * t) * 0.5 * ((1.0 - e) / l - c);
        y += 2 * creal(res * f0 * in);
    }
    return y;
}

static double pulse(double t, double f0)
{
    return t >= 0 && t <= TP ? 0.5 * f0 * (1 - cos(2 * M_PI * t / TP)) : 0;
}

/* nhit impacts 2 s apart; extra: 1 adds a double hit to impact 2, 2 clips impact 2's force. */
static void simulate(sq_ema_hammer *rec, int nhit, double noise, int extra)
{
    size_t n = (size_t)(2.0 * nhit * FS);
    rec->n = n;
    rec->dt = 1 / FS;
    rec->nresp = 2;
    rec->force = calloc(n, sizeof(double));
    rec->resp = calloc(2 * n, sizeof(double));
    rec->resp_names = calloc(2, sizeof(char *));
    rec->resp_names[0] = strdup("x1_m");
    rec->resp_names[1] = strdup("x2_m");
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    for (int h = 0; h < nhit; h++) {
        double th = 0.1 + 2.0 * h, f0 = 100 + 10 * h;
        for (size_t i = 0; i < n; i++) {
            double t = (double)i / FS - th;
            if (t < -0.01)
                continue;
            rec->force[i] += pulse(t, f0);
            for (int j = 0; j < 2; j++)
                rec->resp[(size_t)j * n + i] += response(j, t, f0);
            if (extra == 1 && h == 1) { /* second contact 5 ms later at 40 % */
                rec->force[i] += pulse(t - 0.005, 0.4 * f0);
                for (int j = 0; j < 2; j++)
                    rec->resp[(size_t)j * n + i] += response(j, t - 0.005, 0.4 * f0);
            }
        }
    }
    if (extra == 2) { /* a 125 N range: the last (130 N) impact saturates the amplifier */
        for (size_t i = 0; i < n; i++)
            rec->force[i] = fmin(rec->force[i], 125.0);
    }
    if (noise > 0)
        for (int j = 0; j < 2; j++) {
            double rms = 0;
            for (size_t i = 0; i < n; i++)
                rms += rec->resp[(size_t)j * n + i] * rec->resp[(size_t)j * n + i];
            rms = sqrt(rms / (double)n);
            for (size_t i = 0; i < n; i++)
                rec->resp[(size_t)j * n + i] += noise * rms * gsl_ran_gaussian(rng, 1.0);
        }
    gsl_rng_free(rng);
}

/* ||H_est - H_ref|| / ||H_ref|| over 5..200 Hz, H_ref at s = i w + shift. */
static double frf_error(const sq_ema_frf *frf, const double complex *h, int j, double shift)
{
    double e = 0, r = 0;
    for (size_t k = 0; k < frf->nf; k++) {
        double f = frf->freq[k];
        if (f < 5 || f > 200)
            continue;
        double complex want = receptance(j, I * 2 * M_PI * f + shift);
        double complex d = h[(size_t)j * frf->nf + k] - want;
        e += creal(d * conj(d));
        r += creal(want * conj(want));
    }
    return sqrt(e / r);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_ema_frf_options opt;
    sq_ema_frf_defaults(&opt);
    opt.fmax = 500;
    sq_ema_hammer rec;
    sq_ema_frf_result res;

    /* Clean data: H1 = H2 = the analytic receptance; coherence 1. */
    simulate(&rec, 4, 0.0, 0);
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &opt, &res), SQ_OK, ctx);
    SQ_CHECK(res.nimpacts == 4 && res.nused == 4, "four impacts found and used");
    SQ_CHECK_REL(res.impacts[2].peak_n, 120.0, 1e-3, "simulated peak force 120 N");
    SQ_CHECK(res.frf.quantity == SQ_EMA_RECEPTANCE, "columns *_m are displacements");
    for (int j = 0; j < 2; j++) {
        SQ_CHECK(frf_error(&res.frf, res.h1, j, 0) < 5e-4, "H1 = analytic receptance");
        SQ_CHECK(frf_error(&res.frf, res.h2, j, 0) < 5e-4, "H2 = analytic receptance");
        printf("clean: H1 error %.2e  H2 error %.2e\n", frf_error(&res.frf, res.h1, j, 0),
               frf_error(&res.frf, res.h2, j, 0));
    }
    size_t k40 = (size_t)llround(40.0 * res.block / FS);
    SQ_CHECK_REL(res.coherence[k40], 1.0, 1e-9, "noise-free coherence is 1");
    sq_ema_frf_result_free(&res);

    /* Exponential window: the estimate is H(i w + 1/tau) exactly (the window multiplies both
     * signals, Fladung & Rost 1997); LSCF + the correction recover the true damping. */
    opt.exp_tau_s = 0.25;
    opt.block_s = 1.0;
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &opt, &res), SQ_OK, ctx);
    for (int j = 0; j < 2; j++)
        SQ_CHECK(frf_error(&res.frf, res.h1, j, 1.0 / opt.exp_tau_s) < 2e-3,
                 "exponential-window H1 = H(i w + 1/tau)");
    printf("exp window H1 error %.2e\n", frf_error(&res.frf, res.h1, 0, 1.0 / opt.exp_tau_s));
    sq_ema_frf band;
    sq_ema_frf_alloc(ctx, &band, 0, 0);
    {
        /* Fit 20..150 Hz of the windowed FRFs. */
        size_t k0 = 0, k1 = 0;
        while (res.frf.freq[k0] < 20)
            k0++;
        k1 = k0;
        while (res.frf.freq[k1] <= 150)
            k1++;
        sq_ema_frf_free(&band);
        sq_ema_frf_alloc(ctx, &band, k1 - k0, 2);
        for (size_t c = 0; c < 2; c++)
            for (size_t k = k0; k < k1; k++) {
                band.freq[k - k0] = res.frf.freq[k];
                band.h[c * band.nf + k - k0] = res.frf.h[c * res.frf.nf + k];
            }
        band.quantity = res.frf.quantity;
        band.exp_tau = res.frf.exp_tau;
        sq_ema_lscf_options lo;
        sq_ema_lscf_defaults(&lo);
        lo.order_max = 20;
        sq_ema_stab stab;
        SQ_CHECK_STATUS(sq_ema_lscf(ctx, &band, &lo, &stab), SQ_OK, ctx);
        SQ_CHECK_STATUS(sq_ema_select_auto(ctx, &lo, &stab), SQ_OK, ctx);
        sq_ema_modal modal;
        if (stab.nsel == 2 && sq_ema_lsfd(ctx, &band, stab.sel, 2, &modal) == SQ_OK) {
            for (int r = 0; r < 2; r++) {
                SQ_CHECK_REL(modal.modes[r].zeta, ZR[r], 0.01,
                             "damping after the exponential-window correction");
                SQ_CHECK_REL(cimag(modal.modes[r].lambda), cimag(lambda(r)), 1e-3,
                             "damped natural frequency");
                printf("exp window: zeta %.5f (windowed %.5f) want %.5f\n", modal.modes[r].zeta,
                       stab.sel[r].zeta, ZR[r]);
            }
            sq_ema_modal_free(&modal);
        } else {
            SQ_CHECK(0, "two modes selected and fitted from windowed FRFs");
        }
        sq_ema_stab_free(&stab);
    }
    sq_ema_frf_free(&band);
    sq_ema_frf_result_free(&res);
    opt.exp_tau_s = 0;
    opt.block_s = 0;
    sq_ema_hammer_free(&rec);

    /* Output noise: H1 stays unbiased (Bendat & Piersol sec. 9.1.4), coherence drops. */
    simulate(&rec, 4, 0.02, 0);
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &opt, &res), SQ_OK, ctx);
    SQ_CHECK(frf_error(&res.frf, res.h1, 0, 0) < 0.03, "H1 with output noise within 3%");
    SQ_CHECK(res.coherence[k40] > 0.99, "coherence at resonance stays near 1");
    double cmin = 1;
    for (size_t k = 1; k < res.frf.nf; k++)
        cmin = fmin(cmin, res.coherence[res.frf.nf + k]);
    SQ_CHECK(cmin < 0.9, "coherence drops where the response is weak");
    sq_ema_frf_result_free(&res);
    sq_ema_hammer_free(&rec);

    /* A double hit and a clipped impact are found and left out of the average. */
    simulate(&rec, 4, 0.0, 1);
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &opt, &res), SQ_OK, ctx);
    SQ_CHECK(res.nimpacts == 4 && res.impacts[1].double_hit && !res.impacts[0].double_hit,
             "double hit detected on impact 2 only");
    SQ_CHECK(res.nused == 3, "double hit not averaged");
    SQ_CHECK(frf_error(&res.frf, res.h1, 0, 0) < 2e-3, "H1 from the clean impacts");
    sq_ema_frf_result_free(&res);
    sq_ema_hammer_free(&rec);
    simulate(&rec, 4, 0.0, 2);
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &opt, &res), SQ_OK, ctx);
    SQ_CHECK(res.impacts[3].overload && !res.impacts[0].overload, "clipped impact flagged");
    SQ_CHECK(res.nused == 3, "overload not averaged");
    sq_ema_frf_result_free(&res);
    sq_ema_hammer_free(&rec);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
