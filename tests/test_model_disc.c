/* test_model_disc.c: the disc loader starts from sq_disc_defaults: [disc] and [material]
 * present but empty give exactly the defaults (every missing required key recorded). */
#include "sq_test.h"
#include "squeal/sq_model.h"

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "empty.ini", "[disc]\n[material]\n", &cfg), SQ_OK,
                    ctx);
    sq_disc want, got;
    sq_disc_defaults(&want);
    memset(&got, 0xff, sizeof got);
    sq_disc_load(cfg, &got);
    SQ_CHECK(got.inner_radius == want.inner_radius, "inner_radius");
    SQ_CHECK(got.outer_radius == want.outer_radius, "outer_radius");
    SQ_CHECK(got.thickness == want.thickness, "thickness");
    SQ_CHECK(got.inner_edge == want.inner_edge && want.inner_edge == SQ_EDGE_CLAMPED, "inner_edge");
    SQ_CHECK(got.outer_edge == want.outer_edge && want.outer_edge == SQ_EDGE_FREE, "outer_edge");
    SQ_CHECK(got.material.youngs_modulus == want.material.youngs_modulus, "youngs_modulus");
    SQ_CHECK(got.material.poisson_ratio == want.material.poisson_ratio, "poisson_ratio");
    SQ_CHECK(got.material.density == want.material.density, "density");
    /* outer_radius, thickness and the three material keys are required; inner_radius too */
    SQ_CHECK(sq_config_problem_count(cfg) == 6, "every required key is reported missing");
    sq_config_free(cfg);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
