/* test_dyn_fail_alloc.c: the dyn module's failure paths free what they hold and refuse
 * oversized requests before allocating: a CVODE failure (SUNDIALS mallocs its flag's name),
 * an axis parsed again while it holds a path, and a duration / time_step beyond the steps
 * bound, also with every allocation failing.  ctest also runs it under valgrind, which
 * fails on any leak. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dyn_test_model.h"
#include "sq_test.h"

static const char *belt =
    "[dof m]\nmass = 1\n[spring k]\ndofs = m\nstiffness = 1\n[damper c]\ndofs = m\n"
    "damping = 0.05\n[friction belt]\nslider = m\nspeed = 0.3\nnormal_preload = 1\n"
    "law = stribeck\nmu_s = 0.4\nmu_k = 0.25\nstribeck_velocity = 0.1\n"
    "[simulate]\nduration = 1\ntime_step = 0.01\n";

/* CVODE cannot meet rtol = atol = 1e-300: a numerical failure, reported with CVODE's
 * reason, whatever allocation fails first. */
static void test_cvode_failure(sq_ctx *ctx, sq_dyn_model *m)
{
    m->method = SQ_DYN_ADAPTIVE;
    m->rtol = m->atol = 1e-300;
    sq_dyn_simulate_result r;
    SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, m, NULL, &r), SQ_ERR_NOCONV, ctx);
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), "CV_") != NULL, "the failure names CVODE's flag");
    sq_dyn_simulate_result_free(&r);
    long k = 0;
    for (sq_status s = SQ_ERR_NOMEM; s == SQ_ERR_NOMEM && k < 200; k++) {
        sq_ctx_fail_alloc_after(ctx, k);
        s = sq_dyn_simulate_run(ctx, m, NULL, &r);
        SQ_CHECK(s == SQ_ERR_NOMEM || s == SQ_ERR_NOCONV, "out of memory or CVODE's failure");
        sq_dyn_simulate_result_free(&r);
    }
    sq_ctx_fail_alloc_after(ctx, -1);
    SQ_CHECK(k > 1 && k < 200, "allocations failed in turn, then CVODE's failure");
    m->rtol = 1e-8;
    m->atol = 1e-10;
}

/* Parsing into an axis that holds a path frees that path (valgrind checks it). */
static void test_axis_reparse(sq_ctx *ctx)
{
    sq_dyn_axis axis = {0};
    SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "friction belt.beta=0:1:3", &axis), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "damper c.damping=0:1:4", &axis), SQ_OK, ctx);
    SQ_CHECK(axis.path && strcmp(axis.path, "damper c.damping") == 0 && axis.count == 4,
             "the second parse's axis");
    SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "no equals sign", &axis), SQ_ERR_USAGE, ctx);
    SQ_CHECK(axis.path == NULL, "a failed parse leaves a cleared axis");
    sq_dyn_axis_clear(&axis);
}

/* duration / time_step beyond the steps bound: SQ_ERR_INPUT naming both keys, the steps
 * and the bound, before any allocation (so also when every allocation fails). */
static void test_steps_bound(sq_ctx *ctx, sq_dyn_model *m)
{
    static const double cases[][2] = {{1, 1e-300}, {1e9, 1e-6}, {1e300, 1e-300}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        m->duration = cases[i][0];
        m->time_step = cases[i][1];
        for (int failing = 0; failing < 2; failing++) {
            sq_ctx_fail_alloc_after(ctx, failing ? 0 : -1);
            sq_dyn_simulate_result r;
            SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, m, NULL, &r), SQ_ERR_INPUT, ctx);
            const char *e = sq_ctx_last_error(ctx);
            SQ_CHECK(strstr(e, "duration") && strstr(e, "time_step") && strstr(e, "steps") &&
                         strstr(e, "at most 10000000"),
                     "the message names both keys, the steps and the bound");
            sq_dyn_simulate_result_free(&r);
        }
        sq_ctx_fail_alloc_after(ctx, -1);
    }
    m->duration = 1e5; /* exactly the bound: accepted by the check */
    m->time_step = 0.01;
    SQ_CHECK_STATUS(sq_dyn_check(ctx, m), SQ_OK, ctx);
    m->duration = 1;
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_dyn_model *m = model_from(ctx, belt);
    SQ_CHECK(m != NULL, "model loads");
    if (m) {
        test_cvode_failure(ctx, m);
        test_steps_bound(ctx, m);
    }
    test_axis_reparse(ctx);
    sq_dyn_model_free(m);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
