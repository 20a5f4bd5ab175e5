/* test_plate_config.c: the config readers of the plate's analyses and of the FD plate start
 * from their defaults: [modes], [fit], [grid] and [transient] present but empty give exactly
 * sq_plate_defaults, sq_plate_fit_defaults, sq_fd_modes_defaults, sq_fd_grid_defaults and
 * sq_fd_respond_defaults. */
// modules: fd
#include "sq_test.h"
#include "squeal/sq_fd.h"
#include "squeal/sq_plate.h"

/* The options config_fn reads from cfg equal those defaults_fn writes, byte for byte (both
 * zeroed first, so that padding compares equal). */
#define SQ_CHECK_DEFAULTS(type, defaults_fn, config_fn, cfg, what)                             \
    do {                                                                                     \
        type want_, got_;                                                                    \
        memset(&want_, 0, sizeof want_), memset(&got_, 0, sizeof got_);                      \
        defaults_fn(&want_), config_fn(cfg, &got_);                                          \
        SQ_CHECK(memcmp(&want_, &got_, sizeof want_) == 0, what);                            \
    } while (0)

static sq_config *parse(sq_ctx *ctx, const char *text)
{
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "test.ini", text, &cfg), SQ_OK, ctx);
    return cfg;
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_config *cfg = parse(ctx, "[modes]\n[fit]\n[grid]\n[transient]\n");
    SQ_CHECK_DEFAULTS(sq_plate_options, sq_plate_defaults, sq_plate_config, cfg,
                      "empty [modes] gives sq_plate_defaults");
    SQ_CHECK_DEFAULTS(sq_plate_fit_options, sq_plate_fit_defaults, sq_plate_fit_config, cfg,
                      "empty [fit] gives sq_plate_fit_defaults");
    SQ_CHECK_DEFAULTS(sq_fd_modes_options, sq_fd_modes_defaults, sq_fd_modes_config, cfg,
                      "empty [modes] gives sq_fd_modes_defaults");
    SQ_CHECK_DEFAULTS(sq_fd_grid, sq_fd_grid_defaults, sq_fd_grid_load, cfg,
                      "empty [grid] gives sq_fd_grid_defaults");
    SQ_CHECK_DEFAULTS(sq_fd_respond_options, sq_fd_respond_defaults, sq_fd_respond_config, cfg,
                      "empty [transient] gives sq_fd_respond_defaults");
    SQ_CHECK(sq_config_problem_count(cfg) == 0, "no problem");
    SQ_CHECK_STATUS(sq_config_finish(ctx, cfg), SQ_OK, ctx);
    sq_config_free(cfg);

    /* fmax_hz alone asks for every mode up to it; both keys give the lowest count of those */
    cfg = parse(ctx, "[modes]\nfmax_hz = 3000\nmax_diameters = 12\n[fit]\nparameter = youngs_modulus\n");
    sq_plate_options got;
    sq_plate_fit_options fgot;
    sq_plate_config(cfg, &got);
    SQ_CHECK(got.count == 0 && got.fmax_hz == 3000 && got.max_diameters == 12, "fmax_hz alone");
    sq_plate_fit_config(cfg, &fgot);
    SQ_CHECK(fgot.parameter == SQ_PLATE_FIT_YOUNGS_MODULUS, "parameter = youngs_modulus");
    sq_config_free(cfg);
    cfg = parse(ctx, "[modes]\ncount = 4\nfmax_hz = 3000\n");
    sq_plate_config(cfg, &got);
    SQ_CHECK(got.count == 4 && got.fmax_hz == 3000, "count and fmax_hz");
    sq_config_free(cfg);
    cfg = parse(ctx, "[modes]\ncount = 0\n");
    sq_plate_config(cfg, &got);
    SQ_CHECK(sq_config_problem_count(cfg) == 1, "count = 0 without fmax_hz is refused");
    sq_config_free(cfg);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
