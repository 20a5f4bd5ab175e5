/* modes_fd.c: "squeal modes CONFIG --method fd": eigenvalues of the polar finite-difference
 * plate operator on the [grid] of the config, reported like the analytic modes. */
#include <stdio.h>

#include "cli.h"
#include "squeal/sq_fd.h"

int sq_modes_run_fd(sq_cli *cli)
{
    sq_disc disc;
    sq_fd_grid grid;
    sq_fd_modes_options opt;
    sq_disc_load(cli->cfg, &disc);
    sq_fd_grid_load(cli->cfg, &grid);
    sq_fd_modes_config(cli->cfg, &opt);
    sq_plate_fit_options fit; /* the [fit] of a file shared with "fit" is checked, not used */
    sq_plate_fit_config(cli->cfg, &fit);
    sq_fd_model *m = NULL;
    sq_status s = SQ_OK;
    if (sq_config_problem_count(cli->cfg) == 0 &&
        (s = sq_fd_create(cli->ctx, &disc, &grid, &m)) != SQ_OK) {
        if (s == SQ_ERR_INPUT && !(disc.inner_radius > 0))
            sq_error_append(cli->ctx, "use --method analytic or fe for a solid disc");
        return sq_cli_fail(cli, s);
    }
    /* the [transient], [load] and [probe] sections of a respond file are checked, not used */
    sq_fd_problem unused;
    if (m && (s = sq_fd_problem_load(cli->ctx, cli->cfg, m, &unused)) != SQ_OK) {
        sq_fd_free(m);
        return sq_cli_fail(cli, s);
    }
    if (m)
        sq_fd_problem_free(&unused);
    int code = sq_cli_finish_config(cli);
    if (!code)
        code = sq_cli_mode_range(cli, &opt.count, &opt.fmax_hz);
    if (code) {
        sq_fd_free(m);
        return code;
    }
    sq_fd_modes_result modes;
    s = sq_fd_modes_run(cli->ctx, m, &opt, &modes);
    if (s == SQ_OK && cli->out_dir)
        s = sq_fd_modes_write(cli->ctx, cli->out_dir, &modes);
    if (s != SQ_OK) {
        sq_fd_modes_result_free(&modes);
        sq_fd_free(m);
        return sq_cli_fail(cli, s);
    }
    char title[512];
    snprintf(title, sizeof title,
             "Finite-difference modes (polar grid %zu x %zu, dr = %.4g m, dtheta = %.4g deg) of "
             "an annular Kirchhoff plate (%s inner edge, %s outer edge)\n"
             "b = %g m, a = %g m, h = %g m, E = %g Pa, nu = %g, rho = %g kg/m^3",
             m->nr, m->nt, m->dr, m->dtheta * 180 / SQ_PI,
             sq_edge_names[disc.inner_edge], sq_edge_names[disc.outer_edge], disc.inner_radius,
             disc.outer_radius, disc.thickness, disc.material.youngs_modulus,
             disc.material.poisson_ratio, disc.material.density);
    code = sq_cli_report_plate_modes(cli, "fd", title, &modes);
    sq_fd_modes_result_free(&modes);
    sq_fd_free(m);
    return code;
}
