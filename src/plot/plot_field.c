/* plot_field.c: filled-contour plots of fields: a mode shape on the annulus (polar grid
 * mapped through PLplot's 2-D coordinate transform) and a regular x-y colour map. */
#include <math.h>
#include <plplot/plplot.h>
#include <stdlib.h>

#include "plot_impl.h"

#define SQ_PLOT_LEVELS 21

/* Blue - white - red colour map, symmetric fields read naturally. */
static void diverging_colormap(void)
{
    PLFLT pos[3] = {0, 0.5, 1}, r[3] = {0.1, 1, 0.8}, g[3] = {0.2, 1, 0.1}, b[3] = {0.8, 1, 0.1};
    plscmap1l(1, 3, pos, r, g, b, NULL);
}

static void levels(double lo, double hi, PLFLT *clevel)
{
    if (!(hi > lo)) {
        lo -= 1;
        hi += 1;
    }
    for (int i = 0; i < SQ_PLOT_LEVELS; i++)
        clevel[i] = lo + (hi - lo) * i / (SQ_PLOT_LEVELS - 1);
}

static void draw_colorbar(const PLFLT *clevel, const char *label)
{
    PLINT n_values = SQ_PLOT_LEVELS;
    const PLFLT *values[1] = {clevel};
    PLINT label_opts[1] = {PL_COLORBAR_LABEL_RIGHT}; /* along the bar: never off the page */
    const char *labels[1] = {label ? label : ""};
    const char *axis_opts[1] = {"bcvtm"};
    PLFLT ticks[1] = {0};
    PLINT sub_ticks[1] = {0};
    PLFLT w, h;
    plcol0(15);
    plcolorbar(&w, &h, PL_COLORBAR_SHADE | PL_COLORBAR_SHADE_LABEL, PL_POSITION_RIGHT, 0.02, 0,
               0.03, 0.8, 0, 15, 1, 0, 0, 0, 0, 1, label_opts, labels, 1, axis_opts, ticks,
               sub_ticks, &n_values, (const PLFLT *const *)values);
}

static void annulus_panel(double r_inner, double r_outer, size_t nr, size_t ntheta,
                          const double *value, const char *title, PLFLT **z, PLcGrid2 *grid)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < nr * ntheta; i++) {
        lo = fmin(lo, value[i]);
        hi = fmax(hi, value[i]);
    }
    double m = fmax(fabs(lo), fabs(hi));
    PLFLT clevel[SQ_PLOT_LEVELS];
    levels(-m, m, clevel);
    for (size_t i = 0; i < nr; i++) {
        double r = nr > 1 ? r_inner + (r_outer - r_inner) * i / (nr - 1) : r_outer;
        for (size_t j = 0; j <= ntheta; j++) {
            double t = 2 * SQ_PI * j / ntheta;
            grid->xg[i][j] = r * cos(t);
            grid->yg[i][j] = r * sin(t);
            z[i][j] = value[i * ntheta + (j % ntheta)];
        }
    }
    plcol0(15);
    plenv(-r_outer, r_outer, -r_outer, r_outer, 1, -2);
    pllab("", "", title ? title : "");
    plshades((const PLFLT *const *)z, (PLINT)nr, (PLINT)ntheta + 1, NULL, -r_outer, r_outer,
             -r_outer, r_outer, clevel, SQ_PLOT_LEVELS, 0, 0, 0, plfill, 0, pltr2, grid);
    /* Edges of the annulus. */
    PLFLT cx[181], cy[181];
    for (int pass = 0; pass < 2; pass++) {
        double r = pass ? r_outer : r_inner;
        if (r <= 0)
            continue;
        for (int k = 0; k <= 180; k++) {
            cx[k] = r * cos(2 * SQ_PI * k / 180);
            cy[k] = r * sin(2 * SQ_PI * k / 180);
        }
        plcol0(15);
        plline(181, cx, cy);
    }
}

static sq_status annulus_once(sq_ctx *ctx, const char *path, double r_inner, double r_outer,
                              size_t nr, size_t ntheta, const sq_plot_annulus_panel *panels,
                              size_t npanels)
{
    if (nr < 2 || ntheta < 3 || npanels == 0)
        return sq_error(ctx, SQ_ERR_INTERNAL, "annulus plot needs nr >= 2, ntheta >= 3, a panel");
    int cols = npanels < 3 ? (int)npanels : 3;
    int rows = (int)((npanels + cols - 1) / cols);
    sq_output tmp;
    sq_status s = sq_plot_begin(ctx, path, 330 * cols, 330 * rows, cols, rows, &tmp);
    if (s != SQ_OK)
        return s;
    diverging_colormap();
    PLFLT **z, **xg, **yg;
    plAlloc2dGrid(&z, (PLINT)nr, (PLINT)ntheta + 1);
    plAlloc2dGrid(&xg, (PLINT)nr, (PLINT)ntheta + 1);
    plAlloc2dGrid(&yg, (PLINT)nr, (PLINT)ntheta + 1);
    PLcGrid2 grid = {xg, yg, NULL, (PLINT)nr, (PLINT)ntheta + 1};
    for (size_t k = 0; k < npanels; k++)
        annulus_panel(r_inner, r_outer, nr, ntheta, panels[k].value, panels[k].title, z, &grid);
    plFree2dGrid(z, (PLINT)nr, (PLINT)ntheta + 1);
    plFree2dGrid(xg, (PLINT)nr, (PLINT)ntheta + 1);
    plFree2dGrid(yg, (PLINT)nr, (PLINT)ntheta + 1);
    return sq_plot_end(ctx, &tmp, SQ_OK);
}

sq_status sq_plot_annulus_grid(sq_ctx *ctx, const char *path, double r_inner, double r_outer,
                               size_t nr, size_t ntheta, const sq_plot_annulus_panel *panels,
                               size_t npanels)
{
    SQ_PLOT_WITH_TWIN(ctx, path,
                      annulus_once(ctx, P, r_inner, r_outer, nr, ntheta, panels, npanels));
}

sq_status sq_plot_annulus(sq_ctx *ctx, const char *path, const char *title, double r_inner,
                          double r_outer, size_t nr, size_t ntheta, const double *value)
{
    sq_plot_annulus_panel p = {title, value};
    return sq_plot_annulus_grid(ctx, path, r_inner, r_outer, nr, ntheta, &p, 1);
}

static sq_status map_once(sq_ctx *ctx, const char *path, const sq_plot_axes *axes,
                          const double *x, size_t nx, const double *y, size_t ny, const double *z,
                          const char *zlabel)
{
    if (nx < 2 || ny < 2)
        return sq_error(ctx, SQ_ERR_INTERNAL, "colour map needs at least 2 x 2 points");
    sq_output tmp;
    sq_status s = sq_plot_begin(ctx, path, axes->width, axes->height, 1, 1, &tmp);
    if (s != SQ_OK)
        return s;
    PLFLT **zz;
    plAlloc2dGrid(&zz, (PLINT)nx, (PLINT)ny);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < nx; i++)
        for (size_t j = 0; j < ny; j++) {
            double v = z[i * ny + j];
            zz[i][j] = isfinite(v) ? v : 0;
            if (isfinite(v)) {
                lo = fmin(lo, v);
                hi = fmax(hi, v);
            }
        }
    /* a field that changes sign (a stability map's real part) is drawn symmetric about
     * zero, so that the diverging map's white is zero, and gets its zero contour */
    const int sign_change = lo < 0 && hi > 0;
    if (sign_change) {
        hi = fmax(-lo, hi);
        lo = -hi;
    }
    PLFLT clevel[SQ_PLOT_LEVELS];
    levels(isfinite(lo) ? lo : 0, isfinite(hi) ? hi : 1, clevel);
    PLFLT *xv = sq_malloc(ctx, nx, sizeof(PLFLT));
    PLFLT *yv = xv ? sq_malloc(ctx, ny, sizeof(PLFLT)) : NULL;
    if (!xv || !yv) {
        free(xv);
        plFree2dGrid(zz, (PLINT)nx, (PLINT)ny);
        return sq_plot_end(ctx, &tmp, SQ_ERR_NOMEM);
    }
    for (size_t i = 0; i < nx; i++)
        xv[i] = x[i];
    for (size_t j = 0; j < ny; j++)
        yv[j] = y[j];
    PLcGrid grid = {xv, yv, NULL, (PLINT)nx, (PLINT)ny, 0};
    diverging_colormap();
    plcol0(15);
    pladv(0);
    plvpor(0.1, 0.8, 0.12, 0.9);
    plwind(x[0], x[nx - 1], y[0], y[ny - 1]);
    plshades((const PLFLT *const *)zz, (PLINT)nx, (PLINT)ny, NULL, x[0], x[nx - 1], y[0],
             y[ny - 1], clevel, SQ_PLOT_LEVELS, 0, 0, 0, plfill, 1, pltr1, &grid);
    plcol0(15);
    if (sign_change) {
        PLFLT zero[1] = {0};
        plwidth(2);
        plcont((const PLFLT *const *)zz, (PLINT)nx, (PLINT)ny, 1, (PLINT)nx, 1, (PLINT)ny, zero,
               1, pltr1, &grid);
        plwidth(1);
    }
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab(axes->xlabel ? axes->xlabel : "", axes->ylabel ? axes->ylabel : "",
          axes->title ? axes->title : "");
    draw_colorbar(clevel, zlabel);
    free(xv);
    free(yv);
    plFree2dGrid(zz, (PLINT)nx, (PLINT)ny);
    return sq_plot_end(ctx, &tmp, SQ_OK);
}

sq_status sq_plot_map(sq_ctx *ctx, const char *path, const sq_plot_axes *axes, const double *x,
                      size_t nx, const double *y, size_t ny, const double *z, const char *zlabel)
{
    SQ_PLOT_WITH_TWIN(ctx, path, map_once(ctx, P, axes, x, nx, y, ny, z, zlabel));
}
