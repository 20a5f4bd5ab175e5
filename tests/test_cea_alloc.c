/* test_cea_alloc.c: every error path of the CEA frees what it allocated (DESIGN.md
 * convention 5, CSparse Tcov style): each sq_calloc in turn is made to fail over the
 * [matrices] path (the two-DOF example examples/cea-2dof read from its Matrix Market files),
 * a 3-step friction sweep with tracking, critical-mu bisection and the zoom of the onset, and
 * the CSV tables (reduced and full space), and over the disc-pad model builder; only SQ_OK
 * or SQ_ERR_NOMEM may come back.  ctest also runs it under valgrind (leaks fail). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sq_test.h"
#include "squeal/sq_cea.h"
#include "squeal/sq_core.h"

/* One whole analysis as `squeal cea` does it: config, system, options, run, tables. */
static sq_status analyse(sq_ctx *ctx, const char *text, const char *outdir, double *mu_c,
                         size_t *nmerges)
{
    sq_config *cfg = NULL;
    sq_status st = sq_config_parse_string(ctx, "cea-2dof", text, &cfg);
    if (st != SQ_OK)
        return st;
    sq_cea_system *sys = NULL;
    double nominal = 0.5;
    st = sq_cea_config_system(ctx, cfg, &sys, &nominal);
    sq_cea_options opt;
    sq_cea_config(cfg, nominal, &opt);
    if (st == SQ_OK)
        st = sq_config_finish(ctx, cfg);
    sq_config_free(cfg);
    *mu_c = NAN;
    if (st == SQ_OK) {
        sq_cea_result r;
        st = sq_cea_run(ctx, sys, &opt, &r);
        if (st == SQ_OK)
            st = sq_cea_write_tables(ctx, outdir, &r);
        if (st == SQ_OK) {
            *mu_c = r.critical_mu;
            *nmerges = r.nmerges;
        }
        sq_cea_result_free(&r);
    }
    sq_cea_system_free(sys);
    return st;
}

/* The disc-pad model builder (disc mesh and assembly, pad meshes, contact, supports, the
 * system's geometry): a coarse linear-element rotor with two pads. */
static sq_status build_discpad(sq_ctx *ctx, size_t *n)
{
    static const char text[] =
        "[disc]\ninner_radius = 0.045\nouter_radius = 0.133\nthickness = 0.012\n"
        "[material]\nyoungs_modulus = 1.2e11\npoisson_ratio = 0.211\ndensity = 7200\n"
        "[mesh]\nradial_elements = 1\ncircumferential_elements = 8\n"
        "thickness_elements = 1\norder = 1\n"
        "[pad inner]\narc_deg = 45\nangle_deg = 22.5\ninner_radius = 0.045\n"
        "[pad outer]\narc_deg = 45\nangle_deg = 22.5\ninner_radius = 0.045\n"
        "[material lining]\nyoungs_modulus = 5e9\npoisson_ratio = 0.25\ndensity = 2500\n"
        "[support]\ncaliper_damping = 10\n";
    sq_config *cfg = NULL;
    sq_status st = sq_config_parse_string(ctx, "discpad", text, &cfg);
    if (st != SQ_OK)
        return st;
    sq_cea_system *sys = NULL;
    double nominal;
    st = sq_cea_config_system(ctx, cfg, &sys, &nominal);
    if (st == SQ_OK)
        st = sq_config_finish(ctx, cfg);
    sq_config_free(cfg);
    *n = sys ? sys->n : 0;
    sq_cea_system_free(sys);
    return st;
}

/* One attempt of the code under test: its status. */
typedef struct {
    const char *text, *outdir; /* analyse */
    double mu_c;
    size_t nmerges, n;
    int discpad;               /* 1: build_discpad instead */
} attempt;

static sq_status try_once(sq_ctx *ctx, attempt *a)
{
    return a->discpad ? build_discpad(ctx, &a->n)
                      : analyse(ctx, a->text, a->outdir, &a->mu_c, &a->nmerges);
}

/* Fail the k-th sq_calloc, k = 0, 1, ..., until the attempt succeeds; the failures seen, or
 * -1 when it never succeeded or returned anything but SQ_OK / SQ_ERR_NOMEM. */
static int fail_each(sq_ctx *ctx, attempt *a, const char *what)
{
    int nomem = 0, ok = 0;
    for (long k = 0; k < 5000; k++) {
        sq_ctx_fail_alloc_after(ctx, k);
        sq_status st = try_once(ctx, a);
        SQ_CHECK(st == SQ_OK || st == SQ_ERR_NOMEM, "only success or out of memory");
        if (st != SQ_OK && st != SQ_ERR_NOMEM)
            fprintf(stderr, "%s: k = %ld: status %d: %s\n", what, k, (int)st,
                    sq_ctx_last_error(ctx));
        nomem += st == SQ_ERR_NOMEM;
        if (st != SQ_ERR_NOMEM) {
            ok = st == SQ_OK;
            break;
        }
    }
    sq_ctx_fail_alloc_after(ctx, -1);
    printf("%s: %d allocation failures handled before success\n", what, nomem);
    return ok ? nomem : -1;
}

int main(void)
{
    /* The source tree: $SQ_SOURCE_DIR (ctest), else this file's own directory's parent
     * (the memcheck run has no environment; CMake compiles with absolute paths). */
    char src[900];
    const char *env = getenv("SQ_SOURCE_DIR");
    snprintf(src, sizeof src, "%s", env ? env : __FILE__);
    if (!env) {
        char *cut = strstr(src, "/tests/test_cea_alloc.c");
        if (!cut)
            SQ_TEST_SKIP("cannot locate the source tree (set SQ_SOURCE_DIR)");
        *cut = '\0';
    }
    /* mu = 0, 0.5, 1: the onset mu_c = 0.4 lies in the first interval and is bisected (to
     * 1e-3, and zoomed with 3 points: the same code paths as finer ones, fewer allocations,
     * so the test stays quick under valgrind).  Twice: the reduced solver, and the full
     * space, which for 2 DOFs is the dense QZ path (Arnoldi needs 2 more Ritz values than
     * it seeks, and past the merge all four eigenvalues have the same modulus). */
    static const char *const methods[] = {"", "method = full\nmodes = 2\n"};
    char outdir[] = "/tmp/sq_cea_alloc_XXXXXX";
    SQ_CHECK(mkdtemp(outdir) != NULL, "temporary directory");
    sq_ctx *ctx = sq_ctx_create();
    for (int v = 0; v < 2; v++) {
        char text[4096];
        snprintf(text, sizeof text,
                 "[matrices]\nmass = %s/examples/cea-2dof/M.mtx\n"
                 "stiffness = %s/examples/cea-2dof/K.mtx\n"
                 "friction_stiffness = %s/examples/cea-2dof/F.mtx\n"
                 "[cea]\nmu_start = 0\nmu_stop = 1\nmu_count = 3\nmu_rtol = 1e-3\n"
                 "merge_points = 3\n%s",
                 src, src, src, methods[v]);
        attempt at = {text, outdir, NAN, 0, 0, 0};
        int nomem = fail_each(ctx, &at, v ? "full" : "reduced");
        SQ_CHECK(nomem > 20, "allocations failed (sweep and bisection reached) and then succeeded");
        /* The surviving run still answers: mu_c = ((k11-k22)^2 + 4 k12 k21) / (4 k21 k3) =
         * 0.4 for the example's k11 = 4e6, k22 = 6e6, k12 = k21 = 1e6, k3 = 5e6 (issue 5). */
        SQ_CHECK_REL(at.mu_c, 0.4, 1e-3, "two-DOF closed-form critical friction (bisection to 1e-3)");
        SQ_CHECK(at.nmerges == 1, "the onset was zoomed (its allocations were failed too)");
        const char *names[] = {"cea_modes.csv", "cea_steps.csv", "cea_critical.csv",
                               "cea_merge.csv", "cea_basis.csv"};
        for (size_t i = 0; i < (v ? 4u : 5u); i++) { /* no basis table for the full space */
            char path[1200];
            snprintf(path, sizeof path, "%s/%s", outdir, names[i]);
            SQ_CHECK(remove(path) == 0, "table written by the successful run");
        }
    }
    /* The disc-pad builder, each allocation failing in turn. */
    attempt dp = {NULL, NULL, NAN, 0, 0, 1};
    SQ_CHECK(fail_each(ctx, &dp, "disc-pad builder") > 10 && dp.n == 168,
             "disc-pad builder: allocations failed, then it built the 168-DOF model");
    remove(outdir);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
