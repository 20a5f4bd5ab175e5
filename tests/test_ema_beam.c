/* test_ema_beam.c: a real measurement (three accelerance FRFs of a free-free beam, from
 * ladisk/pyuff): automatic LSCF pole selection finds its resonances below 1 kHz, standing in
 * the Euler-Bernoulli free-free ratios (beta_n L)^2 / (beta_1 L)^2 with beta_1 L = 4.7300,
 * 7.8532, 10.9956, 14.1372, 17.2788, 20.4204 (Blevins, "Formulas for Natural Frequency and
 * Mode Shape", table 8-1): 1 : 2.757 : 5.404 : 8.933 : 13.344 : 18.638. */
#include "sq_test.h"
#include "squeal/sq_ema.h"

int main(void)
{
    char p[1024];
    if (!sq_test_shared("data/pyuff-beam/pyuff_meas_points_frf58.uff", p, sizeof p))
        SQ_TEST_SKIP("../shared/data/pyuff-beam/ is absent (CI keeps it beside the clone)");
    const double ratio[6] = {1.0, 2.757, 5.404, 8.933, 13.344, 18.638};
    sq_ctx *ctx = sq_ctx_create();
    sq_uff_file f;
    SQ_CHECK_STATUS(sq_uff_read(ctx, p, &f), SQ_OK, ctx);
    sq_ema_frf frf;
    SQ_CHECK_STATUS(sq_ema_frf_from_uff(ctx, &f, 1, 1000, &frf), SQ_OK, ctx);
    SQ_CHECK(frf.quantity == SQ_EMA_ACCELERANCE && frf.nch == 3, "three accelerances");
    SQ_CHECK(frf.dof_node[2] == 3, "roving hammer: shape DOFs are the reference nodes");
    sq_ema_lscf_options opt;
    sq_ema_lscf_defaults(&opt);
    opt.order_max = 40;
    sq_ema_stab stab;
    SQ_CHECK_STATUS(sq_ema_lscf(ctx, &frf, &opt, &stab), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_ema_select_auto(ctx, &opt, &stab), SQ_OK, ctx);
    SQ_CHECK(stab.nsel == 6, "six resonances below 1 kHz");
    for (size_t i = 0; i < stab.nsel && i < 6; i++) {
        printf("mode %zu: %.3f Hz, ratio %.3f (Euler-Bernoulli %.3f)\n", i + 1, stab.sel[i].freq_hz,
               stab.sel[i].freq_hz / stab.sel[0].freq_hz, ratio[i]);
        /* 1 %: a real beam departs from Euler-Bernoulli theory by shear and rotary inertia. */
        SQ_CHECK_REL(stab.sel[i].freq_hz / stab.sel[0].freq_hz, ratio[i], 0.01,
                     "free-free beam frequency ratio");
    }
    /* Peak picking sees the same resonances (1 Hz lines: within a line and a half). */
    sq_ema_sdof *pk;
    size_t np;
    SQ_CHECK_STATUS(sq_ema_peak_pick(ctx, &frf, 0.01, &pk, &np), SQ_OK, ctx);
    SQ_CHECK(np == stab.nsel, "as many peaks as LSCF modes");
    for (size_t i = 0; i < np && i < stab.nsel; i++)
        SQ_CHECK_ABS(pk[i].freq_hz, stab.sel[i].freq_hz, 1.5, "peak within 1.5 lines of LSCF");
    free(pk);
    sq_ema_modal modal;
    SQ_CHECK_STATUS(sq_ema_lsfd(ctx, &frf, stab.sel, stab.nsel, &modal), SQ_OK, ctx);
    for (size_t c = 0; c < frf.nch; c++)
        SQ_CHECK(modal.fit_error[c] < 0.2, "LSFD synthesis within 20% rms of the measurement");
    /* A lightly damped beam has real modes: MPC near 1. */
    for (size_t m = 0; m < modal.nmodes; m++)
        SQ_CHECK(modal.modes[m].mpc > 0.9, "beam mode is nearly real");
    sq_ema_modal_free(&modal);
    sq_ema_stab_free(&stab);
    sq_ema_frf_free(&frf);
    sq_uff_file_free(&f);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
