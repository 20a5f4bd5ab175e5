/* cmd_modes.c: "squeal modes": natural modes of the rotor by the exact plate solution
 * (analytic), finite differences (fd) or finite elements (fe). */
#include <math.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "squeal/sq_core.h"
#include "squeal/sq_plot.h"

/* The fd and fe methods live in cli/modes_fd.c and cli/modes_fe.c. */
int sq_modes_run_fd(sq_cli *cli);
int sq_modes_run_fe(sq_cli *cli);

/* Mode shapes W(r) cos(n theta) of the first modes on the disc, one panel each. */
static int plot_shapes(sq_cli *cli, const sq_disc *disc, const sq_plate_modes *modes)
{
    enum { NR = 40, NT = 96, MAXP = 9 };
    size_t np = modes->count < MAXP ? modes->count : MAXP;
    if (np == 0)
        return 0;
    char *path = sq_cli_out_path(cli, "mode_shapes.png");
    double *field = calloc(np * NR * NT, sizeof *field);
    sq_plot_annulus_panel panels[MAXP];
    char titles[MAXP][64];
    if (!path || !field) {
        free(path);
        free(field);
        return sq_cli_fail(cli, path ? SQ_ERR_NOMEM : SQ_ERR_IO);
    }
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
    sq_status s = sq_plot_annulus_grid(cli->ctx, path, disc->inner_radius, disc->outer_radius, NR,
                                       NT, panels, np);
    free(field);
    free(path);
    return sq_cli_fail(cli, s);
}

/* Radial shapes W(r) of every mode (unit maximum) on 101 radii: radial_shapes.csv. */
static int write_radial_shapes(sq_cli *cli, const sq_disc *disc, const sq_plate_modes *modes)
{
    enum { NR = 101 };
    size_t ncols = modes->count + 1;
    char *path = sq_cli_out_path(cli, "radial_shapes.csv");
    double *data = calloc(NR * ncols, sizeof *data);
    char **names = calloc(ncols, sizeof *names);
    int code = !path ? sq_cli_fail(cli, SQ_ERR_IO) : (!data || !names) ? sq_cli_fail(cli, SQ_ERR_NOMEM) : 0;
    for (size_t j = 0; !code && j < ncols; j++) {
        char name[64];
        if (j == 0)
            snprintf(name, sizeof name, "radius_m");
        else
            snprintf(name, sizeof name, "mode_%zu_n%d_s%d", j, modes->modes[j - 1].nodal_diameters,
                     modes->modes[j - 1].nodal_circles);
        names[j] = sq_strdup(cli->ctx, name);
        if (!names[j])
            code = sq_cli_fail(cli, SQ_ERR_NOMEM);
    }
    for (int i = 0; !code && i < NR; i++) {
        double r = disc->inner_radius + (disc->outer_radius - disc->inner_radius) * i / (NR - 1);
        data[i * ncols] = r;
        for (size_t j = 1; j < ncols; j++)
            data[i * ncols + j] = sq_plate_mode_shape(&modes->modes[j - 1], disc, r);
    }
    if (!code) {
        sq_table t = {NR, ncols, (const char *const *)names, data};
        code = sq_cli_fail(cli, sq_csv_write(cli->ctx, path, &t,
                                             "radial mode shapes W(r), unit maximum; w = W(r) cos(n theta)"));
    }
    for (size_t j = 0; names && j < ncols; j++)
        free(names[j]);
    free(names);
    free(data);
    free(path);
    return code;
}

int sq_cli_mode_range(sq_cli *cli, size_t *count_out, double *fmax_hz)
{
    long count = (long)*count_out;
    double fmax = *fmax_hz;
    if (sq_cli_opt_long(cli, "count", 1, 100000, &count) < 0 ||
        sq_cli_opt_real(cli, "fmax", 1e-6, 1e12, &fmax) < 0)
        return 2;
    if (sq_cli_opt(cli, "fmax") && !sq_cli_opt(cli, "count"))
        count = 0;
    *count_out = (size_t)count;
    *fmax_hz = fmax;
    return 0;
}

static int run_analytic(sq_cli *cli)
{
    sq_disc disc;
    sq_disc_load(cli->cfg, &disc);
    int code = sq_cli_finish_config(cli);
    if (code)
        return code;
    sq_plate_options opt;
    sq_plate_defaults(&opt);
    if ((code = sq_cli_mode_range(cli, &opt.count, &opt.fmax_hz)))
        return code;
    sq_plate_modes modes;
    sq_status s = sq_plate_modes_exact(cli->ctx, &disc, &opt, &modes);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    char title[512];
    int solid = disc.inner_radius == 0;
    snprintf(title, sizeof title,
             "Exact modes of a%s Kirchhoff plate (%s%s%s outer edge)\n"
             "b = %g m, a = %g m, h = %g m, E = %g Pa, nu = %g, rho = %g kg/m^3",
             solid ? " solid" : "n annular", solid ? "" : sq_edge_names[disc.inner_edge],
             solid ? "" : " inner edge, ", sq_edge_names[disc.outer_edge], disc.inner_radius,
             disc.outer_radius, disc.thickness, disc.material.youngs_modulus,
             disc.material.poisson_ratio, disc.material.density);
    code = sq_cli_report_plate_modes(cli, "analytic", title, &modes);
    if (!code && cli->out_dir)
        code = write_radial_shapes(cli, &disc, &modes);
    if (!code && cli->out_dir)
        code = plot_shapes(cli, &disc, &modes);
    sq_plate_modes_free(&modes);
    return code;
}

/* The FE solve allocates and frees blocks of several MB over and over (CHOLMOD's permuted
 * transposes, K - sigma M, the factor): from the heap and kept there after free (glibc
 * mallopt(3)), a block is faulted in once rather than mapped, faulted page by page and
 * unmapped each time.  Up to glibc's 32 MB cap; bigger blocks are mapped as before.  The
 * program owns its process, so this is the CLI's to set, not the library's. */
static void keep_freed_memory(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

static int run(sq_cli *cli)
{
    const char *method = sq_cli_opt(cli, "method");
    if (!method)
        method = "analytic";
    int code = sq_cli_load_config(cli, cli->args[0]);
    if (code)
        return code;
    /* method dispatch */
    if (strcmp(method, "fe") == 0) {
        keep_freed_memory();
        return sq_modes_run_fe(cli);
    }
    if (strcmp(method, "fd") == 0)
        return sq_modes_run_fd(cli);
    if (strcmp(method, "analytic") == 0)
        return run_analytic(cli);
    return sq_cli_usage_error(cli, "--method %s: accepted: analytic | fd | fe", method);
}

static const sq_cli_option options[] = {
    {"method", 1, 0, "analytic (exact Bessel solution, default) | fd | fe"},
    {"count", 1, 0, "number of modes (default 10; n > 0 pairs count once)"},
    {"fmax", 1, 0, "all modes up to this frequency, Hz"},
    {"vtk", 1, 0, "fe: write the mesh and mode shapes to this .vtu file"},
    {"export-inp", 1, 0, "fe: write the model as a CalculiX/Abaqus input deck"},
    {NULL, 0, 0, NULL},
};

const sq_cli_command sq_cmd_modes = {
    "modes",
    "natural frequencies and mode shapes of the rotor",
    "CONFIG [--method analytic|fd|fe] [--count N] [--fmax HZ] [--json] [--out DIR]",
    "Reads [disc] and [material] (and [grid] for fd, [mesh] for fe).  --out writes\n"
    "modes.csv (frequency_hz, nodal_diameters, nodal_circles, lambda2), modes.json and, for\n"
    "the analytic method, radial_shapes.csv (radius_m, W of each mode) and mode_shapes.png.",
    options,
    1,
    1,
    run,
};
