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

/* The options of simulate, stability and sweep have no config keys (the model, the axes
 * and the call are their inputs): their defaults are the documented ones. */
static void test_defaults(void)
{
    sq_dyn_simulate_options sd;
    sq_dyn_stability_options td;
    sq_dyn_sweep_options wd;
    sq_dyn_simulate_defaults(&sd);
    sq_dyn_stability_defaults(&td);
    sq_dyn_sweep_defaults(&wd);
    SQ_CHECK(sd.analyse == 1 && sd.keep_history == 1 && sd.spectrum == 1 &&
                 td.max_iterations == 100 && wd.naxis == 0 && wd.simulate == 0 && wd.count == 0,
             "the documented defaults");
}

/* What a write needs: the input (model or sweep options) and the result. */
typedef struct {
    const void *input, *result;
} write_args;

static sq_status write_simulate(sq_ctx *ctx, const char *dir, const void *arg)
{
    const write_args *a = arg;
    return sq_dyn_simulate_write(ctx, dir, a->input, a->result);
}

static sq_status write_sweep(sq_ctx *ctx, const char *dir, const void *arg)
{
    const write_args *a = arg;
    return sq_dyn_sweep_write(ctx, dir, a->input, a->result);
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
        sq_test_fail_until_written(ctx, "simulate write", write_simulate, out,
                                   &(write_args){m, &r}, sim_files, 6);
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
        sq_test_fail_until_written(ctx, "sweep write", write_sweep, out,
                                   &(write_args){&opt, &w}, sweep_files, 2);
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
    test_defaults();
    test_write(ctx);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
