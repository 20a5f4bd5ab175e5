/* test_ema_fit.c: LSCF poles, automatic selection and LSFD shapes on synthetic FRFs built
 * from known modes (exact modal superposition, Ewins "Modal Testing" eq. 2.85) with noise. */
#include <complex.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "sq_test.h"
#include "squeal/sq_ema.h"
#include "squeal/sq_core.h"

#define NM 3
#define NCH 5
static const double F[NM] = {100.0, 230.0, 410.0};   /* Hz */
static const double Z[NM] = {0.010, 0.015, 0.008};
static double shape(int m, int c) { return cos((m + 1) * M_PI * (c + 0.5) / NCH); }

/* Receptance (p = 0) or accelerance (p = 2) of mass-normalised real modes. */
static void make_frf(sq_ema_frf *frf, int p, double noise, unsigned long seed)
{
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    for (size_t k = 0; k < frf->nf; k++)
        frf->freq[k] = 40.0 + 0.25 * (double)k;
    for (int c = 0; c < NCH; c++) {
        double peak = 0;
        for (size_t k = 0; k < frf->nf; k++) {
            double w = 2 * M_PI * frf->freq[k];
            double complex h = 0;
            for (int m = 0; m < NM; m++) {
                double wn = 2 * M_PI * F[m];
                h += shape(m, c) * shape(m, 0) / (wn * wn - w * w + 2 * I * Z[m] * wn * w);
            }
            for (int i = 0; i < p; i++)
                h *= I * w;
            frf->h[c * frf->nf + k] = h;
            peak = fmax(peak, cabs(h));
        }
        for (size_t k = 0; k < frf->nf; k++)
            frf->h[c * frf->nf + k] += noise * peak *
                (gsl_ran_gaussian(rng, 1.0) + I * gsl_ran_gaussian(rng, 1.0)) / sqrt(2.0);
        frf->resp_node[c] = frf->dof_node[c] = c + 1;
        frf->resp_dir[c] = frf->dof_dir[c] = 3;
        frf->ref_node[c] = 1;
        frf->ref_dir[c] = 3;
    }
    frf->quantity = (sq_ema_quantity)p;
    gsl_rng_free(rng);
}

static void check_fit(sq_ctx *ctx, int p, double noise)
{
    sq_ema_frf frf;
    SQ_CHECK_STATUS(sq_ema_frf_alloc(ctx, &frf, 1841, NCH), SQ_OK, ctx); /* 40..500 Hz */
    make_frf(&frf, p, noise, 7);
    sq_ema_lscf_options opt;
    sq_ema_lscf_defaults(&opt);
    opt.order_max = 30;
    sq_ema_stab stab;
    SQ_CHECK_STATUS(sq_ema_lscf(ctx, &frf, &opt, &stab), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_ema_select_auto(ctx, &opt, &stab), SQ_OK, ctx);
    SQ_CHECK(stab.nsel == NM, "automatic selection finds exactly the three modes");
    if (stab.nsel == NM) {
        sq_ema_modal modal;
        SQ_CHECK_STATUS(sq_ema_lsfd(ctx, &frf, stab.sel, stab.nsel, &modal), SQ_OK, ctx);
        for (int m = 0; m < NM; m++) {
            /* Reference: the modes the FRFs were built from. */
            SQ_CHECK_REL(stab.sel[m].freq_hz, F[m], 1e-3, "synthetic mode frequency (0.1%)");
            SQ_CHECK_REL(stab.sel[m].zeta, Z[m], 0.05, "synthetic mode damping (5%)");
            double complex truth[NCH];
            for (int c = 0; c < NCH; c++)
                truth[c] = shape(m, c);
            double mac = sq_mac(modal.modes[m].shape, truth, NCH);
            SQ_CHECK(mac > 0.99, "LSFD shape MAC against the true shape > 0.99");
            /* Real modes: MPC = 1 exactly without noise (Pappa 1993). */
            SQ_CHECK(modal.modes[m].mpc > 0.99, "real normal mode has MPC near 1");
            printf("p=%d mode %d: f %.4f Hz zeta %.5f MAC %.5f MPC %.4f\n", p, m,
                   stab.sel[m].freq_hz, stab.sel[m].zeta, mac, modal.modes[m].mpc);
        }
        /* Residues of the noise-free driving point: r = phi_3^2 / (2 i w_d) (Ewins eq. 2.85). */
        if (noise == 0) {
            for (int m = 0; m < NM; m++) {
                double wn = 2 * M_PI * F[m], wd = wn * sqrt(1 - Z[m] * Z[m]);
                double complex want = shape(m, 0) * shape(m, 0) / (2 * I * wd);
                SQ_CHECK_REL(cabs(modal.modes[m].residue[0]), cabs(want), 1e-3,
                             "driving-point residue phi^2 / (2 i w_d)");
            }
            for (int c = 0; c < NCH; c++)
                SQ_CHECK(modal.fit_error[c] < 1e-3, "noise-free synthesis matches");
        }
        sq_ema_modal_free(&modal);
    }
    sq_ema_stab_free(&stab);
    sq_ema_frf_free(&frf);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    check_fit(ctx, 0, 0.0);
    check_fit(ctx, 0, 0.002);
    check_fit(ctx, 2, 0.002);
    /* An order the data cannot support is refused as bad input. */
    sq_ema_frf frf;
    sq_ema_frf_alloc(ctx, &frf, 20, NCH);
    make_frf(&frf, 0, 0.0, 1);
    sq_ema_lscf_options opt;
    sq_ema_lscf_defaults(&opt);
    opt.order_max = 40;
    sq_ema_stab stab;
    SQ_CHECK_STATUS(sq_ema_lscf(ctx, &frf, &opt, &stab), SQ_ERR_INPUT, ctx);
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), "exceeds") != NULL, "message says the order exceeds");
    sq_ema_frf_free(&frf);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
