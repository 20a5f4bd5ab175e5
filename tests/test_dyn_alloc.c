/* test_dyn_alloc.c: every error path of the dyn module frees what it allocated: each
 * sq_calloc in turn is made to fail (CSparse Tcov style) over loading a model from an
 * in-memory config, simulating it (rk4 and adaptive), its stability and a 2 x 2 sweep;
 * only success or SQ_ERR_NOMEM may come back.  ctest also runs it under valgrind. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

/* Two dofs on a belt and on each other: every kind of element, a tabulated force and law,
 * normal elements, initial state and the [simulate] lists, so the loader's every
 * allocation runs. */
static const char *model_fmt =
    "[dof pad]\nmass = 1\n[dof disc]\nmass = 2\n"
    "[spring kp]\ndofs = pad\nstiffness = 1\ncubic = 0.5\n[spring kd]\ndofs = disc\nstiffness = 2\n"
    "[spring kc]\ndofs = pad disc\nstiffness = 0.5\n"
    "[damper cp]\ndofs = pad\ndamping = 0.1\n[damper cd]\ndofs = disc\ndamping = 0.1\n"
    "[force push]\ndof = pad\nvalue = 0.2\n[force ramp]\ndof = disc\ntable = %s\n"
    "[friction pad_disc]\nslider = pad\ncounter = disc\nspeed = 1\nnormal_preload = 1\n"
    "normal_elements = kc -cd\nlaw = linear_slope\nmu_s = 0.4\nbeta = 0.05\n"
    "[friction belt]\nslider = disc\nspeed = 0.5\nnormal_preload = 0.5\nlaw = table\n"
    "table = %s\n"
    "[simulate]\nduration = 0.3\ntime_step = 0.01\ninitial = pad=0.01 disc'=0.1\n"
    "classify = pad disc\nphase = pad\n";

static char text[2048];

/* Load the model; on failure nothing leaks and the status is returned. */
static sq_status load(sq_ctx *ctx, sq_dyn_model **m)
{
    sq_config *cfg = NULL;
    *m = NULL;
    sq_status s = sq_config_parse_string(ctx, "alloc.ini", text, &cfg);
    if (s == SQ_OK) {
        s = sq_dyn_model_create(ctx, cfg, m);
        if (s == SQ_OK && sq_config_finish(ctx, cfg) != SQ_OK) {
            fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
            s = SQ_ERR_INPUT;
        }
    }
    sq_config_free(cfg);
    if (s != SQ_OK) {
        sq_dyn_model_free(*m);
        *m = NULL;
    }
    return s;
}

typedef enum { STAGE_LOAD, STAGE_RK4, STAGE_ADAPTIVE, STAGE_STABILITY, STAGE_SWEEP } stage;

static sq_status run(sq_ctx *ctx, stage what, sq_dyn_model *m)
{
    sq_status s = SQ_OK;
    switch (what) {
    case STAGE_LOAD: {
        sq_dyn_model *loaded = NULL;
        s = load(ctx, &loaded);
        sq_dyn_model *copy = NULL;
        if (s == SQ_OK)
            s = sq_dyn_model_copy(ctx, loaded, &copy);
        sq_dyn_model_free(copy);
        sq_dyn_model_free(loaded);
        break;
    }
    case STAGE_RK4:
    case STAGE_ADAPTIVE: {
        m->method = what == STAGE_RK4 ? SQ_DYN_RK4 : SQ_DYN_ADAPTIVE;
        sq_dyn_simulate_result r_r = {0}, *r = &r_r;
        s = sq_dyn_simulate_run(ctx, m, NULL, r);
        sq_dyn_simulate_result_free(r);
        break;
    }
    case STAGE_STABILITY: {
        sq_dyn_stability_result r_r = {0}, *r = &r_r;
        s = sq_dyn_stability_run(ctx, m, NULL, r);
        sq_dyn_stability_result_free(r);
        break;
    }
    case STAGE_SWEEP: {
        sq_dyn_sweep_options spec = {0};
        spec.naxis = 2;
        spec.simulate = 1;
        m->method = SQ_DYN_ADAPTIVE;
        s = sq_dyn_axis_parse(ctx, "friction pad_disc.beta=0:0.1:2", &spec.axis[0]);
        if (s == SQ_OK)
            s = sq_dyn_axis_parse(ctx, "damper cp.damping=0.1:0.2:2", &spec.axis[1]);
        sq_dyn_sweep_result r_r = {0}, *r = &r_r;
        if (s == SQ_OK)
            s = sq_dyn_sweep_run(ctx, m, &spec, r);
        if (s == SQ_OK && r->nfailed)
            s = SQ_ERR_INTERNAL; /* every point of this model has an equilibrium and a run */
        sq_dyn_sweep_result_free(r);
        sq_dyn_axis_clear(&spec.axis[0]);
        sq_dyn_axis_clear(&spec.axis[1]);
        break;
    }
    }
    return s;
}

int main(void)
{
    char dir[64] = "/tmp/sq_dyn_alloc_XXXXXX", force[128], mu[128];
    if (!mkdtemp(dir))
        return 1;
    snprintf(force, sizeof force, "%s/force.csv", dir);
    snprintf(mu, sizeof mu, "%s/mu.csv", dir);
    FILE *f = fopen(force, "w");
    if (f) {
        fputs("time_s,force_n\n0,0\n0.2,0.1\n", f);
        fclose(f);
    }
    f = fopen(mu, "w");
    if (f) {
        fputs("velocity_m_s,mu\n0,0.5\n1,0.3\n", f);
        fclose(f);
    }
    snprintf(text, sizeof text, model_fmt, force, mu);

    sq_ctx *ctx = sq_ctx_create();
    sq_ctx_set_threads(ctx, 1); /* one thread: the sweep's allocations are the caller's */
    sq_dyn_model *m = NULL;
    SQ_CHECK_STATUS(load(ctx, &m), SQ_OK, ctx);
    static const char *const names[] = {"load", "simulate rk4", "simulate adaptive",
                                        "stability", "sweep"};
    for (int what = STAGE_LOAD; m && what <= STAGE_SWEEP; what++) {
        long failures = 0, k = 0;
        sq_status s = SQ_ERR_NOMEM;
        for (; s == SQ_ERR_NOMEM && k < 5000; k++) {
            sq_ctx_fail_alloc_after(ctx, k);
            s = run(ctx, (stage)what, m);
            if (s != SQ_OK && s != SQ_ERR_NOMEM)
                fprintf(stderr, "%s, allocation %ld: %s\n", names[what], k, sq_ctx_last_error(ctx));
            SQ_CHECK(s == SQ_OK || s == SQ_ERR_NOMEM, "only success or out of memory");
            failures += s == SQ_ERR_NOMEM;
        }
        sq_ctx_fail_alloc_after(ctx, -1);
        printf("%s: %ld allocations made to fail\n", names[what], failures);
        SQ_CHECK(failures > 0 && s == SQ_OK, "allocations failed, then the call succeeded");
    }
    sq_dyn_model_free(m);
    sq_ctx_free(ctx);
    remove(force);
    remove(mu);
    rmdir(dir);
    SQ_TEST_DONE();
}
