/* test_core_alloc.c: every error path of the core module frees what it allocated: each
 * allocation of a configuration read with overrides and problems, a CSV read, an atomic
 * output file and a path join is made to fail in turn (CSparse Tcov style); run under
 * valgrind by ctest, which fails on any leak. */
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_core.h"

static const char *text = "[disc]\n"
                          "inner_radius = 0.045 ; m\n"
                          "thikness = 0.012\n"
                          "[load hammer]\n"
                          "radius = -1\n";

/* Read, override, query and finish a configuration; the status of the first failure. */
static sq_status config_round(sq_ctx *ctx)
{
    sq_config *cfg;
    sq_status s = sq_config_parse_string(ctx, "rotor.ini", text, &cfg);
    if (s != SQ_OK)
        return s;
    s = sq_config_set(ctx, cfg, "disc.outer_radius=0.133");
    if (s == SQ_OK) {
        double v;
        sq_config_real(cfg, "disc", "inner_radius", &v, SQ_POSITIVE("m"));
        sq_config_real(cfg, "disc", "outer_radius", &v, SQ_POSITIVE("m"));
        sq_config_real(cfg, "disc", "thickness", &v, SQ_POSITIVE("m")); /* missing: a problem */
        sq_config_real(cfg, "load hammer", "radius", &v, SQ_POSITIVE("m")); /* out of range */
        s = sq_config_finish(ctx, cfg);
    }
    sq_config_free(cfg);
    return s;
}

static sq_status csv_round(sq_ctx *ctx, const char *path)
{
    sq_csv csv;
    sq_status s = sq_csv_read(ctx, path, &csv);
    sq_csv_free(&csv);
    return s;
}

static sq_status output_round(sq_ctx *ctx, const char *dir)
{
    char *path = sq_path_join(ctx, dir, "table.csv");
    if (!path)
        return SQ_ERR_NOMEM;
    const char *const header[] = {"frequency_hz", "amplitude_m"};
    const double data[] = {1, 2, 3, 4};
    sq_table t = {2, 2, header, data};
    sq_status s = sq_make_dirs(ctx, dir);
    if (s == SQ_OK)
        s = sq_csv_write(ctx, path, &t, "test table");
    free(path);
    return s;
}

typedef sq_status (*round_fn)(sq_ctx *ctx, const char *arg);

/* Fail the k-th allocation, k = 0, 1, ..., until the round succeeds; only SQ_ERR_NOMEM (from
 * the test allocator) may come before.  `want` is the status of the round with memory. */
static void every_failure(sq_ctx *ctx, round_fn fn, const char *arg, sq_status want,
                          const char *what)
{
    int failures = 0, done = 0;
    for (long k = 0; !done && k < 10000; k++) {
        sq_ctx_fail_alloc_after(ctx, k);
        sq_status s = fn(ctx, arg);
        done = s == want;
        SQ_CHECK(done || s == SQ_ERR_NOMEM, what);
        failures += s == SQ_ERR_NOMEM;
    }
    sq_ctx_fail_alloc_after(ctx, -1);
    SQ_CHECK(done && failures > 0, what);
}

static sq_status config_fn(sq_ctx *ctx, const char *arg) { return (void)arg, config_round(ctx); }

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    char dir[] = "/tmp/sq_core_allocXXXXXX";
    SQ_CHECK(mkdtemp(dir) != NULL, "temporary directory");
    char *csv = sq_path_join(ctx, dir, "in.csv");
    FILE *f = fopen(csv, "w");
    fputs("# comment\nfrequency_hz,nodal_diameters\n963,2\n1184,0\n,3\n", f);
    fclose(f);
    char *sub = sq_path_join(ctx, dir, "a/b");

    /* The configuration with memory has problems: SQ_ERR_INPUT, never a lost problem. */
    every_failure(ctx, config_fn, NULL, SQ_ERR_INPUT, "configuration");
    every_failure(ctx, csv_round, csv, SQ_OK, "CSV read");
    every_failure(ctx, output_round, sub, SQ_OK, "directories and an atomic CSV file");

    /* The counted product is checked for overflow. */
    SQ_CHECK(sq_malloc(ctx, (size_t)-1, 16) == NULL, "count x size overflow refused");
    SQ_CHECK(sq_realloc(ctx, NULL, (size_t)-1 / 2, 4) == NULL, "count x size overflow refused");
    SQ_CHECK(sq_make_dirs(ctx, "") == SQ_ERR_INPUT, "empty directory name refused");

    char *p = sq_path_join(ctx, sub, "table.csv");
    unlink(p);
    free(p);
    rmdir(sub);
    p = sq_path_join(ctx, dir, "a");
    rmdir(p);
    free(p);
    unlink(csv);
    rmdir(dir);
    free(csv);
    free(sub);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
