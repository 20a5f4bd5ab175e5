/* hammer_read.c: reading a hammer-test recording (CSV: time_s, force_n, responses). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_core.h"
#include "ema_impl.h"

void sq_ema_hammer_free(sq_ema_hammer *rec)
{
    if (!rec)
        return;
    free(rec->force);
    free(rec->resp);
    for (size_t c = 0; rec->resp_names && c < rec->nresp; c++)
        free(rec->resp_names[c]);
    free(rec->resp_names);
    memset(rec, 0, sizeof *rec);
}

sq_status sq_ema_hammer_read(sq_ctx *ctx, const char *path, sq_ema_hammer *out)
{
    memset(out, 0, sizeof *out);
    sq_csv csv;
    sq_status st = sq_csv_read(ctx, path, &csv);
    if (st)
        return st;
    int ct = sq_csv_column(&csv, "time_s"), cf = sq_csv_column(&csv, "force_n");
    if (ct < 0 || cf < 0) {
        st = sq_error(ctx, SQ_ERR_INPUT, "%s:1: missing column %s: a hammer test needs time_s, "
                      "force_n and at least one response column", path,
                      ct < 0 ? "time_s" : "force_n");
        goto done;
    }
    if (csv.ncols < 3) {
        st = sq_error(ctx, SQ_ERR_INPUT, "%s:1: no response column after time_s and force_n", path);
        goto done;
    }
    if (csv.nrows < 16) {
        st = sq_error(ctx, SQ_ERR_INPUT, "%s: %zu samples: need at least 16", path, csv.nrows);
        goto done;
    }
    for (size_t i = 0; i < csv.nrows; i++)
        for (size_t j = 0; j < csv.ncols; j++)
            if (!isfinite(csv.data[i * csv.ncols + j])) {
                st = sq_error(ctx, SQ_ERR_INPUT, "%s:%d: column %s: empty or not a finite number",
                              path, csv.line[i], csv.header[j]);
                goto done;
            }
    const double *d = csv.data;
    size_t nc = csv.ncols, n = csv.nrows;
    double dt = (d[(n - 1) * nc + (size_t)ct] - d[(size_t)ct]) / (double)(n - 1);
    if (!(dt > 0)) {
        st = sq_error(ctx, SQ_ERR_INPUT, "%s: time_s must increase", path);
        goto done;
    }
    for (size_t i = 1; i < n; i++) {
        double t = d[i * nc + (size_t)ct], tp = d[(i - 1) * nc + (size_t)ct];
        if (!(t > tp) || fabs(t - d[(size_t)ct] - (double)i * dt) > 0.01 * dt) {
            st = sq_error(ctx, SQ_ERR_INPUT, "%s:%d: time_s %g is not on the uniform sampling "
                          "grid (dt = %g s) or does not increase", path, csv.line[i], t, dt);
            goto done;
        }
    }
    out->n = n;
    out->dt = dt;
    out->nresp = nc - 2;
    out->force = sq_calloc(ctx, n, sizeof *out->force);
    out->resp = sq_calloc(ctx, n * out->nresp, sizeof *out->resp);
    out->resp_names = sq_calloc(ctx, out->nresp, sizeof *out->resp_names);
    if (!out->force || !out->resp || !out->resp_names) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    size_t c = 0;
    for (size_t j = 0; j < nc; j++) {
        if ((int)j == ct || (int)j == cf)
            continue;
        out->resp_names[c] = ema_strdup(ctx, csv.header[j]);
        if (!out->resp_names[c]) {
            st = sq_error(ctx, SQ_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (size_t i = 0; i < n; i++)
            out->resp[c * n + i] = d[i * nc + j];
        c++;
    }
    for (size_t i = 0; i < n; i++)
        out->force[i] = d[i * nc + (size_t)cf];
done:
    sq_csv_free(&csv);
    if (st)
        sq_ema_hammer_free(out);
    return st;
}
