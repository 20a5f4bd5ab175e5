/* test_cea_config.c: sq_cea_config starts from sq_cea_defaults: an empty [cea] section (with
 * the defaults' own mu_stop as the nominal friction) gives exactly the defaults, and
 * method = full alone changes the mode count to the full method's default only. */
#include <string.h>

#include "squeal/sq_cea.h"
#include "sq_test.h"

static void load(sq_ctx *ctx, const char *text, double nominal, sq_cea_options *opt)
{
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "cea", text, &cfg), SQ_OK, ctx);
    memset(opt, 0xff, sizeof *opt);
    sq_cea_config(cfg, nominal, opt);
    SQ_CHECK_STATUS(sq_config_finish(ctx, cfg), SQ_OK, ctx);
    sq_config_free(cfg);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_cea_options want, got;
    sq_cea_defaults(&want);
    load(ctx, "[cea]\n", want.mu_stop, &got);
    SQ_CHECK(got.mu_start == want.mu_start && got.mu_stop == want.mu_stop &&
                 got.mu_count == want.mu_count && got.method == want.method &&
                 got.modes == want.modes && got.basis_fmax_hz == want.basis_fmax_hz &&
                 got.fmin_hz == want.fmin_hz && got.fmax_hz == want.fmax_hz &&
                 got.shift == want.shift && got.full_dense_max == want.full_dense_max &&
                 got.mac_min == want.mac_min && got.stability_tol == want.stability_tol &&
                 got.mu_rtol == want.mu_rtol && got.refine == want.refine &&
                 got.merge_points == want.merge_points,
             "empty [cea], field by field = sq_cea_defaults");
    SQ_CHECK(memcmp(&got, &want, sizeof want) == 0, "empty [cea] = sq_cea_defaults");
    /* No [cea] section at all: the same. */
    load(ctx, "", want.mu_stop, &got);
    SQ_CHECK(memcmp(&got, &want, sizeof want) == 0, "no [cea] = sq_cea_defaults");
    /* The model's nominal friction ends the sweep unless mu_stop says otherwise. */
    load(ctx, "[cea]\n", 0.4, &got);
    SQ_CHECK(got.mu_stop == 0.4, "mu_stop defaults to the nominal friction");
    load(ctx, "[cea]\nmethod = full\n", want.mu_stop, &got);
    SQ_CHECK(got.method == SQ_CEA_FULL && got.modes == 20, "full: 20 complex modes by default");
    got.method = want.method;
    got.modes = want.modes;
    SQ_CHECK(memcmp(&got, &want, sizeof want) == 0, "method = full changes nothing else");
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
