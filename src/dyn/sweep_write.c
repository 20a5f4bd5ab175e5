/* sweep_write.c: the files of a parameter sweep: sweep.csv and sweep.png (a map of the
 * largest real part for two axes, curves for one). */
#include <stdio.h>
#include <stdlib.h>

#include "dyn_impl.h"
#include "squeal/sq_plot.h"

static sq_status write_csv(sq_ctx *ctx, const char *dir, const sq_dyn_sweep_options *opt,
                           const sq_dyn_sweep_result *r)
{
    const char *names[9];
    size_t nc = 0;
    names[nc++] = opt->axis[0].path;
    if (r->naxis == 2)
        names[nc++] = opt->axis[1].path;
    names[nc++] = "max_real_1_s";
    names[nc++] = "frequency_hz";
    names[nc++] = "stable";
    if (r->simulated) {
        names[nc++] = "classification";
        names[nc++] = "amplitude_m";
        names[nc++] = "period_s";
    }
    double *data = sq_calloc(ctx, r->npoint * nc + 1, sizeof *data);
    if (!data)
        return SQ_ERR_NOMEM;
    for (size_t p = 0; p < r->npoint; p++) {
        double *row = data + p * nc;
        size_t k = 0;
        row[k++] = r->value0[p / r->n1];
        if (r->naxis == 2)
            row[k++] = r->value1[p % r->n1];
        row[k++] = r->max_real[p];
        row[k++] = r->frequency_hz[p];
        row[k++] = r->stable[p];
        if (r->simulated) {
            row[k++] = r->classification[p];
            row[k++] = r->amplitude[p];
            row[k++] = r->period_s[p];
        }
    }
    sq_status s = sq_csv_write_in(ctx, dir, "sweep.csv", r->npoint, nc, names, data,
                                  "parameter sweep; stable: 1 yes, 0 no, -1 no equilibrium; "
                                  "classification: 0 steady_sliding, 1 limit_cycle, 2 divergent, "
                                  "3 unsettled, -1 failed");
    free(data);
    return s;
}

static sq_status plot(sq_ctx *ctx, const char *dir, const sq_dyn_sweep_options *opt,
                      const sq_dyn_sweep_result *r)
{
    char title[256];
    char *path; /* sweep.png: the plot module adds sweep.svg on request */
    sq_status s = sq_output_path(ctx, dir, "sweep.png", &path);
    if (s != SQ_OK)
        return s;
    if (r->naxis == 2 && r->n0 > 1 && r->n1 > 1) {
        snprintf(title, sizeof title, "Largest real part of the eigenvalues (1/s)");
        sq_plot_axes ax = {title, opt->axis[0].path, opt->axis[1].path, 0, 0, 800, 650};
        s = sq_plot_map(ctx, path, &ax, r->value0, r->n0, r->value1, r->n1, r->max_real,
                        "max real part (1/s)");
    } else {
        sq_plot_series ser[2] = {
            {r->value0, r->max_real, r->n0, "max real part (1/s)", SQ_PLOT_LINE_POINTS, 1, 0},
            {r->value0, r->amplitude, r->n0, "limit-cycle amplitude (m)", SQ_PLOT_LINE_POINTS,
             3, 0}};
        snprintf(title, sizeof title, "Stability over %s", opt->axis[0].path);
        sq_plot_axes ax = {title, opt->axis[0].path, "max real part (1/s) / amplitude (m)", 0, 0,
                           800, 600};
        s = sq_plot_xy(ctx, path, &ax, ser, r->simulated ? 2 : 1);
    }
    free(path);
    return s;
}

sq_status sq_dyn_sweep_write(sq_ctx *ctx, const char *dir, const sq_dyn_sweep_options *opt,
                             const sq_dyn_sweep_result *result)
{
    sq_status s = write_csv(ctx, dir, opt, result);
    if (s == SQ_OK)
        s = plot(ctx, dir, opt, result);
    return s;
}
