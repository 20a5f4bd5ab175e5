/* test_ema_write.c: the ema module's entry points around the runs: sq_ema_*_config on a
 * config with the sections present but empty gives exactly sq_ema_*_defaults (and [frf]
 * keys override only themselves), and the write functions (CSV, UFF and plots) under a
 * failing allocator return only success or SQ_ERR_NOMEM and, once they succeed, leave
 * every file.  (Not a *_alloc test: the plot libraries' font caches would read as leaks
 * under valgrind.) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sq_test.h"
#include "ema_test_data.h"
#include "squeal/sq_core.h"
#include "squeal/sq_ema.h"

/* config(cfg) equals defaults(), field by field (both structs zeroed first: padding). */
#define SAME_AS_DEFAULTS(type, defaults, config, what)                                         \
    do {                                                                                       \
        type want_, got_;                                                                      \
        memset(&want_, 0, sizeof want_);                                                       \
        memset(&got_, 0, sizeof got_);                                                         \
        defaults(&want_);                                                                      \
        config(cfg, &got_);                                                                    \
        SQ_CHECK(memcmp(&want_, &got_, sizeof want_) == 0, what ": empty section gives the defaults"); \
    } while (0)

static void test_config(sq_ctx *ctx)
{
    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "empty.ini", "[frf]\n", &cfg),
                    SQ_OK, ctx);
    if (!cfg)
        return;
    SAME_AS_DEFAULTS(sq_ema_frf_options, sq_ema_frf_defaults, sq_ema_frf_config, "frf");
    SQ_CHECK(sq_config_finish(ctx, cfg) == SQ_OK, "an empty [frf] is accepted");
    sq_config_free(cfg);

    /* a key present overrides that key only */
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "set.ini", "[frf]\ntrigger = 0.2\nestimator = h2\n",
                                           &cfg),
                    SQ_OK, ctx);
    if (!cfg)
        return;
    sq_ema_frf_options fd, fc;
    memset(&fd, 0, sizeof fd);
    memset(&fc, 0, sizeof fc);
    sq_ema_frf_defaults(&fd);
    sq_ema_frf_config(cfg, &fc);
    SQ_CHECK(fc.trigger == 0.2 && fc.estimator == SQ_EMA_H2, "the keys given are read");
    fc.trigger = fd.trigger;
    fc.estimator = fd.estimator;
    SQ_CHECK(memcmp(&fd, &fc, sizeof fd) == 0, "the other keys keep their defaults");
    SQ_CHECK(sq_config_finish(ctx, cfg) == SQ_OK, "trigger and estimator accepted");
    sq_config_free(cfg);
}


typedef struct {
    const sq_ema_hammer *rec;
    const sq_ema_frf_result *r;
} frf_data;

typedef struct {
    const sq_ema_mode_set *test, *an;
    const sq_ema_correlate_result *c;
} correlate_data;

static sq_status write_frf(sq_ctx *ctx, const char *dir, const void *data)
{
    const frf_data *d = data;
    return sq_ema_frf_write(ctx, dir, d->rec, d->r);
}

static sq_status write_fit(sq_ctx *ctx, const char *dir, const void *data)
{
    return sq_ema_fit_write(ctx, dir, data);
}

static sq_status write_correlate(sq_ctx *ctx, const char *dir, const void *data)
{
    const correlate_data *d = data;
    return sq_ema_correlate_write(ctx, dir, d->test, d->an, d->c, 2);
}

static void test_write(sq_ctx *ctx)
{
    char dir[64] = "/tmp/sq_ema_write_XXXXXX", out[96], csv[96], an_path[96], te_path[96];
    if (!mkdtemp(dir))
        return;
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(csv, sizeof csv, "%s/hammer.csv", dir);
    snprintf(an_path, sizeof an_path, "%s/analysis.json", dir);
    snprintf(te_path, sizeof te_path, "%s/test.csv", dir);
    ema_test_write_recording(csv);
    ema_test_write_text(an_path, ema_test_analysis_json);
    ema_test_write_text(te_path, ema_test_test_csv);

    sq_ema_hammer rec;
    sq_ema_frf_result fr;
    sq_uff_file uff;
    sq_ema_fit_result fit;
    sq_ema_mode_set an, te;
    sq_ema_correlate_result c[2];
    memset(&fr, 0, sizeof fr);
    memset(&uff, 0, sizeof uff);
    memset(&fit, 0, sizeof fit);
    memset(c, 0, sizeof c);
    SQ_CHECK_STATUS(sq_ema_hammer_read(ctx, csv, &rec), SQ_OK, ctx);
    sq_ema_frf_options fopt;
    sq_ema_frf_defaults(&fopt);
    SQ_CHECK_STATUS(sq_ema_frf_run(ctx, &rec, &fopt, &fr), SQ_OK, ctx);
    if (sq_test_failures == 0) {
        static const char *const files[] = {"frf.csv", "frf.uff", "impacts.csv",
                                            "frf_magnitude.png", "frf_phase.png",
                                            "frf_coherence.png"};
        frf_data d = {&rec, &fr};
        sq_test_fail_until_written(ctx, "frf write", write_frf, out, &d, files, 6);
    }
    SQ_CHECK_STATUS(ema_test_to_uff(ctx, &fr.frf, &uff), SQ_OK, ctx);
    sq_ema_fit_options opt;
    sq_ema_fit_defaults(&opt);
    opt.fmin = 10;
    opt.fmax = 200;
    opt.lscf.order_max = 16;
    SQ_CHECK_STATUS(sq_ema_fit_run(ctx, &uff, &opt, &fit), SQ_OK, ctx);
    if (sq_test_failures == 0) {
        static const char *const files[] = {"modes.csv", "shapes.csv", "poles.csv",
                                            "stabilisation.png", "synthesis.png", "shapes.uff"};
        sq_test_fail_until_written(ctx, "fit write (lscf)", write_fit, out, &fit, files, 6);
    }
    sq_ema_fit_result_free(&fit);
    opt.method = SQ_EMA_FIT_PEAK;
    SQ_CHECK_STATUS(sq_ema_fit_run(ctx, &uff, &opt, &fit), SQ_OK, ctx);
    if (sq_test_failures == 0) {
        static const char *const files[] = {"modes.csv"};
        sq_test_fail_until_written(ctx, "fit write (peak)", write_fit, out, &fit, files, 1);
    }
    SQ_CHECK_STATUS(sq_ema_modes_read(ctx, an_path, &an), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_ema_modes_read(ctx, te_path, &te), SQ_OK, ctx);
    const sq_ema_mode_set analyses[2] = {an, an};
    SQ_CHECK_STATUS(sq_ema_correlate_run(ctx, &an, &an, NULL, &c[0]), SQ_OK, ctx);
    SQ_CHECK(c[0].pairing == SQ_EMA_PAIR_MAC, "shapes on both sides: paired by MAC");
    if (sq_test_failures == 0) {
        SQ_CHECK_STATUS(sq_ema_correlate_run(ctx, &an, &an, NULL, &c[1]), SQ_OK, ctx);
        static const char *const files[] = {"correlation.csv", "mac_fe.csv", "mac_fe.png"};
        correlate_data d = {&an, analyses, c};
        sq_test_fail_until_written(ctx, "correlate write", write_correlate, out, &d, files, 3);
    }
    sq_ema_correlate_result_free(&c[0]);
    sq_ema_correlate_result_free(&c[1]);
    SQ_CHECK_STATUS(sq_ema_correlate_run(ctx, &an, &te, NULL, &c[0]), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_ema_correlate_run(ctx, &an, &te, NULL, &c[1]), SQ_OK, ctx);
    if (sq_test_failures == 0) {
        static const char *const files[] = {"correlation.csv"};
        correlate_data d = {&te, analyses, c};
        sq_test_fail_until_written(ctx, "correlate write (by frequency)", write_correlate, out, &d,
                           files, 1);
    }
    sq_ema_correlate_result_free(&c[0]);
    sq_ema_correlate_result_free(&c[1]);
    sq_ema_mode_set_free(&an);
    sq_ema_mode_set_free(&te);
    sq_ema_fit_result_free(&fit);
    sq_uff_file_free(&uff);
    sq_ema_frf_result_free(&fr);
    sq_ema_hammer_free(&rec);
    remove(csv);
    remove(an_path);
    remove(te_path);
    rmdir(out);
    rmdir(dir);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    test_config(ctx);
    test_write(ctx);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
