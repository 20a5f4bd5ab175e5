/* test_plot_alloc.c: every error path of the plot module frees what it allocated, leaves no
 * file behind and releases the plot lock: each allocation of an x-y plot with its SVG copy,
 * stacked panels and a colour map is made to fail in turn (CSparse Tcov style); run under
 * valgrind by ctest, which fails on any leak. */
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_plot.h"

enum { N = 5 };
static const double x[N] = {1, 2, 3, 4, 5}, y[N] = {1, 4, 9, 16, 25};

static sq_status draw(sq_ctx *ctx, const char *dir, int which)
{
    char *path = sq_path_join(ctx, dir, which == 2 ? "map.png" : "xy.png");
    if (!path)
        return SQ_ERR_NOMEM;
    sq_plot_axes axes = {"a plot", "x, m", "y, m", 0, 0, 400, 300};
    sq_plot_series s[2] = {{x, y, N, "squares", SQ_PLOT_LINE_POINTS, 0, 0},
                           {y, x, N, "roots", SQ_PLOT_LINE, 0, 0}};
    double z[N * N];
    for (int i = 0; i < N * N; i++)
        z[i] = (double)(i % 7) - 3.0;
    sq_status st = which == 0   ? sq_plot_xy(ctx, path, &axes, s, 2)
                   : which == 1 ? sq_plot_panels(ctx, path, &axes, s, 2)
                                : sq_plot_map(ctx, path, &axes, x, N, y, N, z, "z, m");
    int exists = access(path, F_OK) == 0;
    SQ_CHECK(exists == (st == SQ_OK), "a plot is written whole or not at all");
    unlink(path);
    char *svg = sq_path_join(NULL, dir, which == 2 ? "map.svg" : "xy.svg");
    unlink(svg);
    free(svg);
    free(path);
    return st;
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_ctx_set_svg_copies(ctx, 1);
    char dir[] = "/tmp/sq_plot_allocXXXXXX";
    SQ_CHECK(mkdtemp(dir) != NULL, "temporary directory");
    for (int which = 0; which < 3; which++) {
        int failures = 0, done = 0;
        for (long k = 0; !done && k < 1000; k++) {
            sq_ctx_fail_alloc_after(ctx, k);
            sq_status s = draw(ctx, dir, which);
            done = s == SQ_OK;
            SQ_CHECK(done || s == SQ_ERR_NOMEM, "only success or out of memory");
            failures += s == SQ_ERR_NOMEM;
        }
        SQ_CHECK(done && failures > 0, "allocations failed and then succeeded");
    }
    sq_ctx_fail_alloc_after(ctx, -1);
    rmdir(dir);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
