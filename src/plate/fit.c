/* fit.c: equivalent plate fitted to measured natural frequencies: least squares in
 * log-frequency over the thickness or Young's modulus.  Kirchhoff theory gives
 * f = lambda^2 / (2 pi a^2) sqrt(E h^2 / (12 rho (1 - nu^2))), so f scales as h and as
 * sqrt(E) while lambda^2 depends only on b/a, nu and the edges (Leissa, NASA SP-160, 2.2). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_core.h"
#include "squeal/sq_plate.h"

void sq_plate_fit_result_free(sq_plate_fit_result *r)
{
    if (!r)
        return;
    free(r->pairs);
    memset(r, 0, sizeof *r);
}

static int by_measured_frequency(const void *a, const void *b, void *m)
{
    const sq_plate_measured *meas = m;
    double fa = meas[*(const size_t *)a].frequency_hz, fb = meas[*(const size_t *)b].frequency_hz;
    return (fa > fb) - (fa < fb);
}

/* Indices of measured modes sorted by frequency (insertion sort: lists are short). */
static void sort_indices(const sq_plate_measured *m, size_t n, size_t *idx)
{
    for (size_t i = 0; i < n; i++)
        idx[i] = i;
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && by_measured_frequency(&idx[j - 1], &idx[j], (void *)m) > 0; j--) {
            size_t t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
}

/* Best order-preserving assignment (measured i -> model j, strictly increasing j) at a
 * fixed log-scale c, by dynamic programming.  d[i * nm + j] = ln f_i - ln g_j. */
static double assign_at_scale(const double *d, size_t n, size_t nm, double c, size_t *choice,
                              double *cost, size_t *from)
{
    for (size_t i = 0; i < n; i++) {
        /* best = min over k < j of the previous row, kept as j advances */
        double best = i == 0 ? 0 : INFINITY;
        size_t arg = 0;
        for (size_t j = 0; j < nm; j++) {
            if (i > 0 && j > 0 && cost[(i - 1) * nm + j - 1] < best) {
                best = cost[(i - 1) * nm + j - 1];
                arg = j - 1;
            }
            double e = c - d[i * nm + j];
            cost[i * nm + j] = best + e * e;
            from[i * nm + j] = arg;
        }
    }
    size_t j = 0;
    for (size_t k = 1; k < nm; k++)
        if (cost[(n - 1) * nm + k] < cost[(n - 1) * nm + j])
            j = k;
    double total = cost[(n - 1) * nm + j];
    for (size_t i = n; i-- > 0;) {
        choice[i] = j;
        j = from[i * nm + j];
    }
    return total;
}

/* Optimal log-scale for a given pairing: the mean of ln f_i - ln g_j; returns the misfit. */
static double optimal_scale(const double *d, size_t n, size_t nm, const size_t *choice, double *c)
{
    double mean = 0, ss = 0;
    for (size_t i = 0; i < n; i++)
        mean += d[i * nm + choice[i]];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++) {
        double e = d[i * nm + choice[i]] - mean;
        ss += e * e;
    }
    *c = mean;
    return ss;
}

static sq_status best_assignment(sq_ctx *ctx, const double *d, size_t n, size_t nm, size_t *choice,
                                 double *c_out)
{
    double *cost = sq_calloc(ctx, n * nm, sizeof *cost);
    size_t *from = sq_calloc(ctx, n * nm, sizeof *from), *trial = sq_calloc(ctx, n, sizeof *trial);
    if (!cost || !from || !trial) {
        free(cost);
        free(from);
        free(trial);
        return SQ_ERR_NOMEM;
    }
    double lo = INFINITY, hi = -INFINITY, best = INFINITY;
    for (size_t k = 0; k < n * nm; k++) {
        lo = fmin(lo, d[k]);
        hi = fmax(hi, d[k]);
    }
    /* Every pairing is optimal on an interval of scales: a fine scan meets each one; the
     * pairing's own optimal scale then gives its true misfit. */
    const int samples = 4000;
    for (int s = 0; s <= samples; s++) {
        double c = lo + (hi - lo) * s / samples, c_opt;
        assign_at_scale(d, n, nm, c, trial, cost, from);
        double ss = optimal_scale(d, n, nm, trial, &c_opt);
        if (ss < best - 1e-15) {
            best = ss;
            memcpy(choice, trial, n * sizeof *choice);
            *c_out = c_opt;
        }
    }
    free(cost);
    free(from);
    free(trial);
    return SQ_OK;
}

/* The model mode labelled (n, s), or an error naming the measured file's line. */
static sq_status labelled_mode(sq_ctx *ctx, const sq_disc *disc, const sq_plate_measured *m,
                               const char *source, sq_plate_mode *out)
{
    sq_plate_result modes;
    size_t want = (size_t)m->nodal_circles + 3;
    sq_status s = sq_plate_modes_of_order(ctx, disc, m->nodal_diameters, want, &modes);
    if (s != SQ_OK)
        return s;
    int found = 0;
    for (size_t i = 0; i < modes.count && !found; i++)
        if (modes.modes[i].nodal_circles == m->nodal_circles) {
            *out = modes.modes[i];
            found = 1;
        }
    sq_plate_result_free(&modes);
    if (!found)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "%s:%d: the model has no mode with nodal_diameters = %d and nodal_circles = %d "
                        "(with these edges it is a rigid-body motion or does not exist)",
                        source, m->line, m->nodal_diameters, m->nodal_circles);
    return SQ_OK;
}

static void apply_scale(sq_plate_fit_result *r, const sq_disc *disc, double log_scale)
{
    r->fitted = *disc;
    if (r->parameter == SQ_PLATE_FIT_THICKNESS) {
        r->initial_value = disc->thickness;
        r->fitted.thickness = disc->thickness * exp(log_scale);
        r->fitted_value = r->fitted.thickness;
    } else {
        r->initial_value = disc->material.youngs_modulus;
        r->fitted.material.youngs_modulus = disc->material.youngs_modulus * exp(2 * log_scale);
        r->fitted_value = r->fitted.material.youngs_modulus;
    }
}

/* The candidate list of the unlabelled pairing: a double mode (n > 0) appears twice, since
 * a real rotor's doublet often splits into two measured peaks (sine and cosine). */
static sq_plate_mode *double_modes_twice(sq_ctx *ctx, const sq_plate_result *modes, size_t *count)
{
    size_t n = 0;
    for (size_t i = 0; i < modes->count; i++)
        n += (size_t)modes->modes[i].multiplicity;
    sq_plate_mode *list = sq_calloc(ctx, n, sizeof *list);
    if (!list)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < modes->count; i++)
        for (int copy = 0; copy < modes->modes[i].multiplicity; copy++)
            list[k++] = modes->modes[i];
    *count = n;
    return list;
}

sq_status sq_plate_fit_run(sq_ctx *ctx, const sq_disc *disc, const sq_plate_fit_options *opt,
                           const sq_plate_measured *meas, size_t n, const char *source,
                           sq_plate_fit_result *out)
{
    memset(out, 0, sizeof *out);
    out->parameter = opt->parameter;
    if (n == 0)
        return sq_error(ctx, SQ_ERR_INPUT, "%s: no measured frequencies", source);
    int labelled = meas[0].nodal_diameters >= 0;
    size_t *order = sq_calloc(ctx, n, sizeof *order), *choice = sq_calloc(ctx, n, sizeof *choice);
    sq_plate_mode *model = NULL;
    double *d = NULL, c = 0;
    size_t nm = 0;
    sq_status s = order && choice ? SQ_OK : SQ_ERR_NOMEM;
    if (s == SQ_OK)
        sort_indices(meas, n, order);
    if (s == SQ_OK && labelled) {
        model = sq_calloc(ctx, n, sizeof *model);
        s = model ? SQ_OK : SQ_ERR_NOMEM;
        for (size_t i = 0; i < n && s == SQ_OK; i++) {
            s = labelled_mode(ctx, disc, &meas[order[i]], source, &model[i]);
            choice[i] = i;
        }
        nm = n;
    } else if (s == SQ_OK) {
        sq_plate_options opt;
        sq_plate_defaults(&opt);
        opt.count = n + 10;
        sq_plate_result modes;
        s = sq_plate_run(ctx, disc, &opt, &modes);
        if (s == SQ_OK) {
            model = double_modes_twice(ctx, &modes, &nm);
            sq_plate_result_free(&modes);
            if (!model)
                s = SQ_ERR_NOMEM;
            else if (nm < n)
                s = sq_error(ctx, SQ_ERR_INPUT, "%s: %zu measured frequencies but only %zu model modes",
                             source, n, nm);
        }
    }
    if (s == SQ_OK) {
        d = sq_calloc(ctx, n * nm, sizeof *d);
        s = d ? SQ_OK : SQ_ERR_NOMEM;
    }
    if (s == SQ_OK) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < nm; j++)
                d[i * nm + j] = log(meas[order[i]].frequency_hz) - log(model[j].frequency_hz);
        if (labelled)
            out->objective = optimal_scale(d, n, nm, choice, &c);
        else
            s = best_assignment(ctx, d, n, nm, choice, &c);
    }
    if (s == SQ_OK) {
        out->pairs = sq_calloc(ctx, n, sizeof *out->pairs);
        s = out->pairs ? SQ_OK : SQ_ERR_NOMEM;
    }
    if (s == SQ_OK) {
        apply_scale(out, disc, c);
        out->labelled = labelled;
        out->npairs = n;
        double ss = 0, obj = 0;
        for (size_t i = 0; i < n; i++) {
            sq_plate_fit_pair *p = &out->pairs[i];
            p->measured = order[i];
            p->model = model[choice[i]];
            p->model.frequency_hz = sq_disc_frequency_hz(&out->fitted, p->model.lambda2);
            p->measured_hz = meas[order[i]].frequency_hz;
            p->deviation_percent = 100 * (p->model.frequency_hz - p->measured_hz) / p->measured_hz;
            ss += p->deviation_percent * p->deviation_percent;
            double e = log(p->model.frequency_hz) - log(p->measured_hz);
            obj += e * e;
        }
        out->rms_percent = sqrt(ss / (double)n);
        out->objective = obj;
    }
    free(order);
    free(choice);
    free(model);
    free(d);
    if (s != SQ_OK)
        sq_plate_fit_result_free(out);
    return s;
}

/* A label cell: a non-negative integer. */
static int label_value(double v, int *out)
{
    if (!isfinite(v) || v < 0 || v != floor(v) || v > 1000)
        return 0;
    *out = (int)v;
    return 1;
}

sq_status sq_plate_measured_load(sq_ctx *ctx, const char *path, sq_plate_measured **out, size_t *count)
{
    *out = NULL;
    *count = 0;
    sq_csv csv;
    sq_status s = sq_csv_read(ctx, path, &csv);
    if (s != SQ_OK)
        return s;
    int cf = sq_csv_column(&csv, "frequency_hz"), cn = sq_csv_column(&csv, "nodal_diameters"),
        cs = sq_csv_column(&csv, "nodal_circles");
    int problems = 0;
    sq_ctx_clear_error(ctx);
    if (cf < 0) {
        sq_error_append(ctx, "%s:1: missing column 'frequency_hz' (header must be "
                             "frequency_hz[,nodal_diameters,nodal_circles])", path);
        problems++;
    }
    if ((cn < 0) != (cs < 0)) {
        sq_error_append(ctx, "%s:1: labels need both columns 'nodal_diameters' and 'nodal_circles'",
                        path);
        problems++;
    }
    if (!problems && csv.nrows == 0) {
        sq_error_append(ctx, "%s: no measured frequencies", path);
        problems++;
    }
    sq_plate_measured *m = problems ? NULL : sq_calloc(ctx, csv.nrows, sizeof *m);
    if (!problems && !m) {
        sq_csv_free(&csv);
        return SQ_ERR_NOMEM;
    }
    for (size_t i = 0; m && i < csv.nrows; i++) {
        const double *row = csv.data + i * csv.ncols;
        m[i].line = csv.line[i];
        m[i].frequency_hz = row[cf];
        m[i].nodal_diameters = m[i].nodal_circles = -1;
        if (!(row[cf] > 0)) {
            sq_error_append(ctx, "%s:%d: frequency_hz = %g is not accepted; accepted: (0, inf) Hz",
                            path, csv.line[i], row[cf]);
            problems++;
        }
        if (cn >= 0 && (!label_value(row[cn], &m[i].nodal_diameters) ||
                        !label_value(row[cs], &m[i].nodal_circles))) {
            sq_error_append(ctx, "%s:%d: nodal_diameters and nodal_circles must be integers >= 0",
                            path, csv.line[i]);
            problems++;
        }
    }
    size_t rows = csv.nrows;
    sq_csv_free(&csv);
    if (problems) {
        free(m);
        return SQ_ERR_INPUT;
    }
    *out = m;
    *count = rows;
    return SQ_OK;
}
