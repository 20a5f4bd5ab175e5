/* write.c: the plate module's output files: modes.csv, radial_shapes.csv and mode_shapes.png
 * of a modes result, fit.csv of an equivalent-plate fit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_plate.h"
#include "squeal/sq_plot.h"

static sq_status write_modes_csv(sq_ctx *ctx, const char *dir, const sq_plate_result *modes)
{
    static const char *const header[] = {"mode", "frequency_hz", "nodal_diameters",
                                         "nodal_circles", "lambda2", "multiplicity"};
    double *data = sq_calloc(ctx, modes->count ? modes->count * 6 : 1, sizeof *data);
    if (!data)
        return SQ_ERR_NOMEM;
    for (size_t i = 0; i < modes->count; i++) {
        const sq_plate_mode *m = &modes->modes[i];
        double row[6] = {(double)(i + 1), m->frequency_hz, m->nodal_diameters, m->nodal_circles,
                         m->lambda2, m->multiplicity};
        memcpy(data + 6 * i, row, sizeof row);
    }
    sq_status s = sq_csv_write_in(ctx, dir, "modes.csv", modes->count, 6, header, data,
                              "natural modes; lambda2 = omega a^2 sqrt(rho h / D); modes with "
                              "nodal diameters > 0 are double (sine and cosine), listed once");
    free(data);
    return s;
}

/* Radial shapes W(r) of every mode (unit maximum) on 101 radii. */
static sq_status write_radial_shapes(sq_ctx *ctx, const char *dir, const sq_plate_result *modes)
{
    enum { NR = 101 };
    const sq_disc *disc = &modes->disc;
    size_t ncols = modes->count + 1;
    double *data = sq_calloc(ctx, NR * ncols, sizeof *data);
    char(*names)[64] = sq_calloc(ctx, ncols, sizeof *names);
    const char **header = sq_calloc(ctx, ncols, sizeof *header);
    sq_status s = data && names && header ? SQ_OK : SQ_ERR_NOMEM;
    for (size_t j = 0; s == SQ_OK && j < ncols; j++) {
        if (j == 0)
            snprintf(names[j], sizeof names[j], "radius_m");
        else
            snprintf(names[j], sizeof names[j], "mode_%zu_n%d_s%d", j,
                     modes->modes[j - 1].nodal_diameters, modes->modes[j - 1].nodal_circles);
        header[j] = names[j];
    }
    for (int i = 0; s == SQ_OK && i < NR; i++) {
        double r = disc->inner_radius + (disc->outer_radius - disc->inner_radius) * i / (NR - 1);
        data[i * ncols] = r;
        for (size_t j = 1; j < ncols; j++)
            data[i * ncols + j] = sq_plate_mode_shape(&modes->modes[j - 1], disc, r);
    }
    if (s == SQ_OK)
        s = sq_csv_write_in(ctx, dir, "radial_shapes.csv", NR, ncols, header, data,
                        "radial mode shapes W(r), unit maximum; w = W(r) cos(n theta)");
    free(header);
    free(names);
    free(data);
    return s;
}

/* Mode shapes W(r) cos(n theta) of the first modes on the disc, one panel each. */
static sq_status plot_shapes(sq_ctx *ctx, const char *dir, const sq_plate_result *modes)
{
    enum { NR = 40, NT = 96, MAXP = 9 };
    const sq_disc *disc = &modes->disc;
    size_t np = modes->count < MAXP ? modes->count : MAXP;
    if (np == 0)
        return SQ_OK;
    double *field = sq_calloc(ctx, np * NR * NT, sizeof *field);
    char *path = field ? sq_path_join(ctx, dir, "mode_shapes.png") : NULL;
    if (!path) {
        free(field);
        return SQ_ERR_NOMEM;
    }
    sq_plot_annulus_panel panels[MAXP];
    char titles[MAXP][64];
    for (size_t p = 0; p < np; p++) {
        const sq_plate_mode *m = &modes->modes[p];
        for (int i = 0; i < NR; i++) {
            double r = disc->inner_radius + (disc->outer_radius - disc->inner_radius) * i / (NR - 1);
            double w = sq_plate_mode_shape(m, disc, r);
            for (int j = 0; j < NT; j++)
                field[(p * NR + i) * NT + j] = w * cos(m->nodal_diameters * 2 * SQ_PI * j / NT);
        }
        snprintf(titles[p], sizeof titles[p], "%.1f Hz  (n, s) = (%d, %d)", m->frequency_hz,
                 m->nodal_diameters, m->nodal_circles);
        panels[p].title = titles[p];
        panels[p].value = field + p * NR * NT;
    }
    sq_status s = sq_plot_annulus_grid(ctx, path, disc->inner_radius, disc->outer_radius, NR, NT,
                                       panels, np);
    free(field);
    free(path);
    return s;
}

sq_status sq_plate_write(sq_ctx *ctx, const char *dir, const sq_plate_result *modes)
{
    sq_status s = sq_make_dirs(ctx, dir);
    s = s == SQ_OK ? write_modes_csv(ctx, dir, modes) : s;
    if (s == SQ_OK && modes->has_shapes && (s = write_radial_shapes(ctx, dir, modes)) == SQ_OK)
        s = plot_shapes(ctx, dir, modes);
    return s;
}

sq_status sq_plate_fit_write(sq_ctx *ctx, const char *dir, const sq_plate_fit_result *r)
{
    static const char *const header[] = {"measured_hz", "model_hz", "nodal_diameters",
                                         "nodal_circles", "deviation_percent"};
    sq_status s = sq_make_dirs(ctx, dir);
    if (s != SQ_OK)
        return s;
    double *data = sq_calloc(ctx, r->npairs * 5 + 1, sizeof *data);
    if (!data)
        return SQ_ERR_NOMEM;
    for (size_t i = 0; i < r->npairs; i++) {
        const sq_plate_fit_pair *p = &r->pairs[i];
        double row[5] = {p->measured_hz, p->model.frequency_hz, p->model.nodal_diameters,
                         p->model.nodal_circles, p->deviation_percent};
        memcpy(data + 5 * i, row, sizeof row);
    }
    char comment[160];
    int thickness = r->parameter == SQ_PLATE_FIT_THICKNESS;
    snprintf(comment, sizeof comment, "equivalent plate: %s = %.8g %s; rms deviation %.4f %%",
             sq_plate_fit_parameter_names[r->parameter], r->fitted_value, thickness ? "m" : "Pa",
             r->rms_percent);
    s = sq_csv_write_in(ctx, dir, "fit.csv", r->npairs, 5, header, data, comment);
    free(data);
    return s;
}
