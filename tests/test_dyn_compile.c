/* test_dyn_compile.c: the compiled sliding equations (src/dyn/compile*.c) against the
 * generic evaluation of the same model (src/dyn/dyn_impl.h), step for step: the same RK4
 * arithmetic, so the states agree to rounding (1e-12 of their size) on models with every
 * kind of term the compiler writes out; models it cannot compile fall back to the generic
 * code and give identical numbers; divergence is reported by both.  The compiled path's own
 * accuracy against closed forms (RK4 order, energy, stick-slip period) is in test_dyn.c,
 * whose rk4 runs go through it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sq_test.h"
#include "dyn_test_model.h"
#include "squeal/sq_dyn.h"

static int compiled_messages;

static void on_log(sq_log_level level, const char *message, void *user)
{
    (void)level;
    (void)user;
    if (strstr(message, "compiled the model") || strstr(message, "compiled model"))
        compiled_messages++;
}

/* The thesis four-dof model with transverse supports (examples/dyn-thesis-4dof-supported.ini). */
static const char *thesis =
    "[dof x1]\nmass = 1\n[dof y1]\nmass = 1.5\n[dof x2]\nmass = 1\n[dof y2]\nmass = 2\n"
    "[spring k1]\ndofs = x1\nstiffness = 1\n[spring k2]\ndofs = x2\nstiffness = 1\n"
    "[spring kT]\ndofs = y1 y2\nstiffness = 1\n[spring kT_cubic]\ndofs = y1 y2\ncubic = 1\n"
    "[spring ky1]\ndofs = y1\nstiffness = 1\n[spring ky2]\ndofs = y2\nstiffness = 1\n"
    "[damper c1]\ndofs = x1\ndamping = 0.1\n[damper c2]\ndofs = x2\ndamping = 0.1\n"
    "[damper cT]\ndofs = y1 y2\ndamping = 0.5\n[damper cy1]\ndofs = y1\ndamping = 0.5\n"
    "[damper cy2]\ndofs = y2\ndamping = 0.5\n[force N_static]\ndof = y1\nvalue = 1\n"
    "[friction pad_disc]\nslider = x1\ncounter = x2\nspeed = 1\nnormal_preload = 1\n"
    "normal_elements = kT cT\nlaw = linear_slope\nmu_s = 0.01\nbeta = 0.1\n"
    "[simulate]\nduration = 1\nmethod = rk4\ntime_step = 0.01\ninitial = x1=0.01\n";

/* Two contacts, a Stribeck law, a cubic spring to ground and a cubic normal element. */
static const char *two_contacts =
    "[dof a]\nmass = 0.5\n[dof b]\nmass = 2\n[dof n]\nmass = 1\n"
    "[spring ka]\ndofs = a\nstiffness = 40\ncubic = 5\n[spring kab]\ndofs = a b\nstiffness = 7\n"
    "[spring kb]\ndofs = b\nstiffness = 30\n[spring kn]\ndofs = n\nstiffness = 20\ncubic = 50\n"
    "[damper ca]\ndofs = a\ndamping = 0.3\n[damper cb]\ndofs = b\ndamping = 0.2\n"
    "[damper cn]\ndofs = n\ndamping = 0.4\n"
    "[friction fa]\nslider = a\nspeed = 2\nnormal_preload = 3\nnormal_elements = kn -cn\n"
    "law = stribeck\nmu_s = 0.6\nmu_k = 0.3\nstribeck_velocity = 0.5\n"
    "[friction fb]\nslider = b\ncounter = a\nspeed = 3\nnormal_preload = 2\n"
    "law = linear_slope\nmu_s = 0.4\nbeta = 0.05\n"
    "[simulate]\nduration = 1\nmethod = rk4\ntime_step = 1e-3\ninitial = a=0.01 n=-0.02 b'=0.1\n";

/* A force history (table): not compiled. */
static const char *table_force =
    "[dof x]\nmass = 1\n[spring k]\ndofs = x\nstiffness = 9\n[damper c]\ndofs = x\ndamping = 0.1\n"
    "[force push]\ndof = x\ntable = push.csv\n"
    "[simulate]\nduration = 1\nmethod = rk4\ntime_step = 1e-3\ninitial = x=0.1\n";

/* Negative effective damping (beta N > c): the state grows without bound. */
static const char *runaway =
    "[dof x]\nmass = 1\n[spring k]\ndofs = x\nstiffness = 1\n[damper c]\ndofs = x\n"
    "damping = 0.01\n[friction belt]\nslider = x\nspeed = 1e9\nnormal_preload = 1\n"
    "law = linear_slope\nmu_s = 0\nbeta = 5\n"
    "[simulate]\nduration = 1\nmethod = rk4\ntime_step = 0.05\n";

/* RK4 from the model's initial state, compiled (off = 0) or generic (off = 1). */
static sq_status run(sq_ctx *ctx, sq_dyn_model *m, int off, double h, size_t steps, double *x,
                     double *v)
{
    memcpy(x, m->x0, m->ndof * sizeof *x);
    memcpy(v, m->v0, m->ndof * sizeof *v);
    m->compile_off = off;
    return sq_dyn_rk4_run(ctx, m, x, v, h, steps);
}

/* Compiled and generic states after `steps` steps agree to rtol of the state's size. */
static void compare(sq_ctx *ctx, const char *name, const char *text, size_t steps, int compiles)
{
    sq_dyn_model *m = model_from(ctx, text);
    SQ_CHECK(m != NULL, name);
    if (!m)
        return;
    double xc[8], vc[8], xg[8], vg[8];
    int before = compiled_messages;
    SQ_CHECK_STATUS(run(ctx, m, 0, m->time_step, steps, xc, vc), SQ_OK, ctx);
    SQ_CHECK((compiled_messages > before) == compiles,
             compiles ? "the model was compiled" : "the model was left to the generic code");
    SQ_CHECK_STATUS(run(ctx, m, 1, m->time_step, steps, xg, vg), SQ_OK, ctx);
    double big = 0, diff = 0;
    for (size_t i = 0; i < m->ndof; i++) {
        big = fmax(big, fmax(fabs(xg[i]), fabs(vg[i])));
        diff = fmax(diff, fmax(fabs(xc[i] - xg[i]), fabs(vc[i] - vg[i])));
    }
    printf("%s: %zu steps, |compiled - generic| = %.3g of a state of %.3g\n", name, steps, diff,
           big);
    SQ_CHECK(big > 1e-6, "the state moved");
    if (compiles)
        SQ_CHECK(diff <= 1e-12 * big, "compiled = generic to rounding (same RK4 arithmetic)");
    else
        SQ_CHECK(diff == 0, "a model the compiler leaves gives the generic numbers exactly");
    sq_dyn_model_free(m);
}

static void test_runaway(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, runaway);
    if (!m)
        return;
    double x[1], v[1];
    for (int off = 0; off < 2; off++) {
        sq_status st = run(ctx, m, off, m->time_step, 200000, x, v);
        SQ_CHECK(st == SQ_ERR_UNSTABLE, off ? "generic: divergence reported"
                                            : "compiled: divergence reported");
        SQ_CHECK(strstr(sq_ctx_last_error(ctx), "left") != NULL, sq_ctx_last_error(ctx));
    }
    sq_dyn_model_free(m);
}

int main(void)
{
    char dir[] = "/tmp/squeal-compile-XXXXXX";
    if (!mkdtemp(dir))
        SQ_TEST_SKIP("no temporary directory");
    setenv("SQUEAL_CACHE_DIR", dir, 1);
    const char *cc = getenv("SQUEAL_CC");
    if (cc && !strcmp(cc, "none"))
        SQ_TEST_SKIP("SQUEAL_CC=none: compilation is off");
    if (system("command -v ${SQUEAL_CC:-cc} >/dev/null 2>&1") != 0)
        SQ_TEST_SKIP("no C compiler on PATH");
    sq_ctx *ctx = sq_ctx_create();
    sq_ctx_set_log(ctx, on_log, NULL);
    compare(ctx, "thesis four-dof", thesis, 5000, 1);
    compare(ctx, "two contacts, stribeck, cubic normal", two_contacts, 3000, 1);
    /* the table force's file is written next to nothing: push.csv is resolved from the
     * working directory, so write it there */
    FILE *f = fopen("push.csv", "w");
    if (f) {
        fputs("time_s,force_n\n0,0\n0.5,1\n1,0\n", f);
        fclose(f);
        compare(ctx, "table force", table_force, 900, 0);
        remove("push.csv");
    }
    test_runaway(ctx);
    sq_ctx_free(ctx);
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    SQ_TEST_DONE();
}
