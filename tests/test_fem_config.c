/* test_fem_config.c: sq_fem_config starts from the defaults: a config with an empty [mesh]
 * gives exactly sq_fem_defaults and sq_mesh_rotor_defaults' mesh (the [disc] it lacks is
 * the rotor loader's problem, tested in test_mesh_config.c). */
#include <string.h>

#include "squeal/sq_fem.h"
#include "sq_test.h"

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "empty-fem", "[mesh]\n", &cfg), SQ_OK, ctx);
    sq_mesh_rotor model, rotor_defaults;
    sq_fem_options got, want;
    memset(&got, 0xff, sizeof got);
    sq_fem_config(cfg, &model, &got);
    sq_config_free(cfg);
    sq_fem_defaults(&want);
    SQ_CHECK(got.count == want.count && got.fmin_hz == want.fmin_hz &&
                 got.fmax_hz == want.fmax_hz && got.tol == want.tol,
             "options field by field = sq_fem_defaults");
    SQ_CHECK(memcmp(&got, &want, sizeof want) == 0, "options = sq_fem_defaults");
    sq_mesh_rotor_defaults(&rotor_defaults);
    SQ_CHECK(memcmp(&model.mesh, &rotor_defaults.mesh, sizeof model.mesh) == 0,
             "[mesh] = sq_mesh_defaults");
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
