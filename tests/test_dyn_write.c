/* test_dyn_write.c: the dyn module's entry points around the runs: sq_dyn_*_config on a
 * config with the sections present but empty gives exactly sq_dyn_*_defaults, and the
 * write functions (CSV and plots) under a failing allocator return only success or
 * SQ_ERR_NOMEM and, once they succeed, leave every file.  (Not a *_alloc test: the plot
 * libraries' font caches would read as leaks under valgrind.) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sq_test.h"
#include "dyn_test_model.h"
#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

static const char *model_text =
    "[dof pad]\nmass = 1\n[spring kp]\ndofs = pad\nstiffness = 1\n[damper cp]\ndofs = pad\n"
    "damping = 0.1\n[friction belt]\nslider = pad\nspeed = 0.5\nnormal_preload = 1\n"
    "law = linear_slope\nmu_s = 0.4\nbeta = 0.05\n"
    "[simulate]\nduration = 0.3\ntime_step = 0.01\nmethod = rk4\ninitial = pad=0.01\n";

static void test_defaults(sq_ctx *ctx)
{
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "empty.ini", "[simulate]\n[stability]\n[sweep]\n",
                                           &cfg),
                    SQ_OK, ctx);
    if (!cfg)
        return;
    sq_dyn_simulate_options sd, sc;
    sq_dyn_stability_options td, tc;
    sq_dyn_sweep_options wd, wc;
    memset(&sd, 0, sizeof sd);
    memset(&sc, 0xff, sizeof sc);
    memset(&td, 0, sizeof td);
    memset(&tc, 0xff, sizeof tc);
    memset(&wd, 0, sizeof wd);
    memset(&wc, 0xff, sizeof wc);
    sq_dyn_simulate_defaults(&sd);
    sq_dyn_simulate_config(cfg, &sc);
    sq_dyn_stability_defaults(&td);
    sq_dyn_stability_config(cfg, &tc);
    sq_dyn_sweep_defaults(&wd);
    sq_dyn_sweep_config(cfg, &wc);
    SQ_CHECK(memcmp(&sd, &sc, sizeof sd) == 0, "simulate: empty section gives the defaults");
    SQ_CHECK(memcmp(&td, &tc, sizeof td) == 0, "stability: empty section gives the defaults");
    SQ_CHECK(memcmp(&wd, &wc, sizeof wd) == 0, "sweep: empty section gives the defaults");
    SQ_CHECK(sd.analyse == 1 && sd.keep_history == 1 && sd.spectrum == 1 &&
                 td.max_iterations == 100 && wd.naxis == 0 && wd.simulate == 0 && wd.count == 0,
             "the documented defaults");
    sq_config_free(cfg);
}

typedef sq_status (*write_fn)(sq_ctx *ctx, const char *dir, const void *input, const void *result);

static sq_status write_simulate(sq_ctx *ctx, const char *dir, const void *m, const void *r)
{
    return sq_dyn_simulate_write(ctx, dir, m, r);
}

static sq_status write_sweep(sq_ctx *ctx, const char *dir, const void *opt, const void *r)
{
    return sq_dyn_sweep_write(ctx, dir, opt, r);
}

/* Fail allocation 0, 1, 2, ... until the write succeeds; then every file is there. */
static void fail_until_written(sq_ctx *ctx, const char *name, write_fn fn, const char *dir,
                               const void *input, const void *result,
                               const char *const *files, size_t nfile)
{
    sq_status s = SQ_ERR_NOMEM;
    long k = 0, failures = 0;
    for (; s == SQ_ERR_NOMEM && k < 1000; k++) {
        sq_ctx_fail_alloc_after(ctx, k);
        s = fn(ctx, dir, input, result);
        if (s != SQ_OK && s != SQ_ERR_NOMEM)
            fprintf(stderr, "%s, allocation %ld: %s\n", name, k, sq_ctx_last_error(ctx));
        SQ_CHECK(s == SQ_OK || s == SQ_ERR_NOMEM, "only success or out of memory");
        failures += s == SQ_ERR_NOMEM;
    }
    sq_ctx_fail_alloc_after(ctx, -1);
    printf("%s: %ld allocations made to fail\n", name, failures);
    SQ_CHECK(failures > 0 && s == SQ_OK, "allocations failed, then the write succeeded");
    for (size_t i = 0; i < nfile; i++) {
        char path[256];
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        SQ_CHECK(access(path, F_OK) == 0, files[i]);
        remove(path);
    }
}

static void test_write(sq_ctx *ctx)
{
    char dir[64] = "/tmp/sq_dyn_write_XXXXXX", out[96];
    if (!mkdtemp(dir))
        return;
    snprintf(out, sizeof out, "%s/out", dir);
    sq_dyn_model *m = model_from(ctx, model_text);
    SQ_CHECK(m != NULL, "the model loads");
    if (m) {
        sq_dyn_simulate_result r;
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, m, NULL, &r), SQ_OK, ctx);
        static const char *const sim_files[] = {"time_history.csv", "events.csv",
                                                "spectrum.csv", "time_history.png",
                                                "phase_pad.png", "spectrum.png"};
        fail_until_written(ctx, "simulate write", write_simulate, out, m, &r, sim_files, 6);
        sq_dyn_simulate_result_free(&r);
        sq_dyn_simulate_result_free(&r); /* a freed result is a zeroed one */

        sq_dyn_sweep_options opt;
        sq_dyn_sweep_defaults(&opt);
        SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "friction belt.beta=0:0.1:3", &opt.axis[0]), SQ_OK,
                        ctx);
        opt.naxis = 1;
        opt.simulate = 1;
        sq_dyn_sweep_result w;
        SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &opt, &w), SQ_OK, ctx);
        static const char *const sweep_files[] = {"sweep.csv", "sweep.png"};
        fail_until_written(ctx, "sweep write", write_sweep, out, &opt, &w, sweep_files, 2);
        sq_dyn_sweep_result_free(&w);
        sq_dyn_axis_clear(&opt.axis[0]);
    }
    sq_dyn_model_free(m);
    rmdir(out);
    rmdir(dir);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    test_defaults(ctx);
    test_write(ctx);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
