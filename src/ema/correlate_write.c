/* correlate_write.c: the files of a correlation: correlation.csv (the deviation table of
 * every analysis against the test) and the MAC matrices as CSV and heat maps. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ema_impl.h"

static sq_status write_table(sq_ctx *ctx, const char *dir, const sq_ema_mode_set *test,
                             const sq_ema_mode_set *an, const sq_ema_correlate_result *c,
                             size_t na)
{
    size_t nt = test->n, ncol = 2 + 4 * na;
    double *d = sq_calloc(ctx, nt * ncol + 1, sizeof *d);
    char **hdr = sq_calloc(ctx, ncol, sizeof *hdr);
    sq_status st = (!d || !hdr) ? SQ_ERR_NOMEM : SQ_OK;
    if (!st) {
        hdr[0] = sq_strdup(ctx, "test_mode");
        hdr[1] = sq_strdup(ctx, "test_frequency_hz");
    }
    static const char *const part[] = {"frequency_hz", "deviation_percent", "mac", "doubt"};
    for (size_t a = 0; !st && a < na; a++)
        for (int j = 0; j < 4; j++)
            hdr[2 + 4 * a + (size_t)j] = ema_join(ctx, an[a].method, "_", part[j]);
    for (size_t j = 0; !st && j < ncol; j++)
        if (!hdr[j])
            st = SQ_ERR_NOMEM;
    for (size_t t = 0; !st && t < nt; t++) {
        double *row = d + t * ncol;
        row[0] = (double)t + 1;
        row[1] = test->modes[t].freq_hz;
        for (size_t a = 0; a < na; a++) {
            const sq_ema_pair *p = &c[a].pairs[t];
            row[2 + 4 * a] = p->analysis < an[a].n ? an[a].modes[p->analysis].freq_hz : NAN;
            row[3 + 4 * a] = p->deviation_pct;
            row[4 + 4 * a] = p->mac;
            row[5 + 4 * a] = p->doubt;
        }
    }
    if (!st)
        st = sq_csv_write_in(ctx, dir, "correlation.csv", nt, ncol, (const char *const *)hdr, d,
                             "deviation_percent = 100 (f_analysis - f_test) / f_test; doubt: sum "
                             "of 1 MAC low, 2 ambiguous, 4 unpaired, 8 deviation above the limit");
    ema_free_names(hdr, ncol);
    free(d);
    return st;
}

/* mac_METHOD.csv and mac_METHOD.png of one correlation paired by MAC. */
static sq_status write_mac(sq_ctx *ctx, const char *dir, const char *method,
                           const sq_ema_correlate_result *c)
{
    char name[96];
    size_t n = c->nanalysis * c->ntest;
    double *m = sq_calloc(ctx, n * 3 + 1, sizeof *m);
    if (!m)
        return SQ_ERR_NOMEM;
    for (size_t i = 0; i < c->nanalysis; i++)
        for (size_t t = 0; t < c->ntest; t++) {
            double *row = m + 3 * (i * c->ntest + t);
            row[0] = (double)i + 1;
            row[1] = (double)t + 1;
            row[2] = c->mac[i * c->ntest + t];
        }
    static const char *const mh[] = {"analysis_mode", "test_mode", "mac"};
    snprintf(name, sizeof name, "mac_%s.csv", method);
    sq_status st = sq_csv_write_in(ctx, dir, name, n, 3, mh, m, "modal assurance criterion");
    free(m);
    snprintf(name, sizeof name, "mac_%s.png", method);
    char *path = NULL;
    if (!st && !(st = sq_output_path(ctx, dir, name, &path)))
        st = sq_ema_plot_mac(ctx, path, c);
    free(path);
    return st;
}

sq_status sq_ema_correlate_write(sq_ctx *ctx, const char *dir, const sq_ema_mode_set *test,
                                 const sq_ema_mode_set *analysis,
                                 const sq_ema_correlate_result *result, size_t n)
{
    sq_status st = write_table(ctx, dir, test, analysis, result, n);
    for (size_t a = 0; !st && a < n; a++)
        if (result[a].mac)
            st = write_mac(ctx, dir, analysis[a].method, &result[a]);
    return st;
}
