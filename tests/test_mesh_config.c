/* test_mesh_config.c: the rotor's config loader starts from sq_mesh_rotor_defaults: an empty
 * [mesh] section gives exactly the defaults (the convention of DESIGN.md: a default is
 * written once, in the _defaults function). */
#include <string.h>

#include "squeal/sq_mesh.h"
#include "sq_test.h"

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    static const char text[] =
        "[disc]\ninner_radius = 0.045\nouter_radius = 0.133\nthickness = 0.012\n"
        "[material]\nyoungs_modulus = 1.2e11\npoisson_ratio = 0.211\ndensity = 7200\n"
        "[mesh]\n";
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "empty-mesh", text, &cfg), SQ_OK, ctx);
    sq_mesh_rotor got, want;
    sq_mesh_rotor_config(cfg, &got);
    SQ_CHECK_STATUS(sq_config_finish(ctx, cfg), SQ_OK, ctx);
    sq_config_free(cfg);
    sq_mesh_rotor_defaults(&want);
    SQ_CHECK(got.mesh.radial_elements == want.mesh.radial_elements, "radial_elements default");
    SQ_CHECK(got.mesh.circumferential_elements == want.mesh.circumferential_elements,
             "circumferential_elements default");
    SQ_CHECK(got.mesh.thickness_elements == want.mesh.thickness_elements,
             "thickness_elements default");
    SQ_CHECK(got.mesh.order == want.mesh.order, "order default");
    SQ_CHECK(memcmp(&got.mesh, &want.mesh, sizeof want.mesh) == 0, "[mesh] = sq_mesh_defaults");
    SQ_CHECK(memcmp(&got.hat, &want.hat, sizeof want.hat) == 0, "no [hat]: the hat's defaults");
    sq_mesh_options mo;
    sq_mesh_defaults(&mo);
    SQ_CHECK(memcmp(&mo, &want.mesh, sizeof mo) == 0, "the rotor's mesh is sq_mesh_defaults");
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
