/* modes_fe.c: "squeal modes --method fe": finite-element modes of the rotor (library: fem),
 * reported as a table, JSON, modes.csv, mode-shape PNGs, a .vtu and a CalculiX deck. */
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "squeal/sq_fem.h"
#include "squeal/sq_sparse.h"
#include "squeal/sq_core.h"
#include "squeal/sq_plot.h"

static cJSON *mode_json(const sq_fem_mode *m)
{
    cJSON *o = cJSON_CreateObject();
    sq_cli_json_number(o, "frequency_hz", m->frequency_hz);
    cJSON_AddStringToObject(o, "family", sq_fem_family_names[m->family]);
    cJSON_AddNumberToObject(o, "nodal_diameters", m->nodal_diameters);
    cJSON_AddNumberToObject(o, "nodal_circles", m->nodal_circles);
    sq_cli_json_number(o, "residual", m->residual);
    return o;
}

static int write_csv(sq_cli *cli, const sq_fem_modes *modes)
{
    char *path = sq_cli_out_path(cli, "modes.csv");
    if (!path)
        return sq_cli_fail(cli, SQ_ERR_IO);
    static const char *const header[] = {"mode", "frequency_hz", "family", "nodal_diameters",
                                         "nodal_circles", "residual"};
    double *data = calloc(modes->count ? modes->count * 6 : 1, sizeof *data);
    if (!data) {
        free(path);
        return sq_cli_fail(cli, SQ_ERR_NOMEM);
    }
    for (size_t i = 0; i < modes->count; i++) {
        const sq_fem_mode *m = &modes->modes[i];
        double row[6] = {(double)(i + 1), m->frequency_hz, m->family, m->nodal_diameters,
                         m->nodal_circles, m->residual};
        for (int j = 0; j < 6; j++)
            data[i * 6 + j] = row[j];
    }
    sq_table t = {modes->count, 6, header, data};
    sq_status s = sq_csv_write(cli->ctx, path, &t,
                               "finite-element modes; family 0 = out_of_plane, 1 = "
                               "in_plane_radial, 2 = in_plane_tangential; each double pair "
                               "listed twice; residual = ||K x - lambda M x|| / ||K x||");
    free(data);
    free(path);
    return sq_cli_fail(cli, s);
}

/* Contours of the axial displacement of the out-of-plane modes: one PNG each
 * (mode_NN.png) and the first nine side by side (mode_shapes.png). */
static int plot_shapes(sq_cli *cli, const sq_mesh *mesh, const sq_fem_modes *modes)
{
    enum { MAXP = 9 };
    size_t per = mesh->ring_nr * mesh->ring_nt, nr = 0, nt = 0, np = 0;
    double *field = calloc((modes->count ? modes->count : 1) * per, sizeof *field);
    sq_plot_annulus_panel panels[MAXP];
    char titles[MAXP][96], title[96], name[32];
    if (!field)
        return sq_cli_fail(cli, SQ_ERR_NOMEM);
    const char *ext = "png"; /* --svg: the plot module adds .svg copies */
    sq_status s = SQ_OK;
    double r0 = mesh->ring_r[0], r1 = mesh->ring_r[mesh->ring_nr - 1];
    for (size_t k = 0; k < modes->count && s == SQ_OK; k++) {
        const sq_fem_mode *m = &modes->modes[k];
        if (m->family != SQ_FEM_OUT_OF_PLANE)
            continue;
        double *v = field + k * per;
        sq_fem_ring_field(mesh, modes->shapes + k * 3 * modes->nnodes, &nr, &nt, v);
        snprintf(title, sizeof title, "mode %zu: %.1f Hz  (n, s) = (%d, %d)", k + 1,
                 m->frequency_hz, m->nodal_diameters, m->nodal_circles);
        snprintf(name, sizeof name, "mode_%02zu.%s", k + 1, ext);
        char *path = sq_cli_out_path(cli, name);
        s = path ? sq_plot_annulus(cli->ctx, path, title, r0, r1, nr, nt, v) : SQ_ERR_IO;
        free(path);
        if (np < MAXP) {
            snprintf(titles[np], sizeof titles[np], "%.1f Hz (%d, %d)", m->frequency_hz,
                     m->nodal_diameters, m->nodal_circles);
            panels[np].title = titles[np];
            panels[np].value = v;
            np++;
        }
    }
    if (s == SQ_OK && np > 0) {
        snprintf(name, sizeof name, "mode_shapes.%s", ext);
        char *path = sq_cli_out_path(cli, name);
        s = path ? sq_plot_annulus_grid(cli->ctx, path, r0, r1, nr, nt, panels, np) : SQ_ERR_IO;
        free(path);
    }
    free(field);
    return sq_cli_fail(cli, s);
}

static void print_table(const sq_mesh_rotor *model, const sq_mesh *mesh,
                        const sq_fem_modes *modes)
{
    const sq_disc *d = &model->disc;
    printf("Finite-element modes of the %s (%zu C3D%d elements, %zu nodes, %zu DOFs)\n",
           model->hat.enabled ? "hat-section rotor" : "annular disc", mesh->nelems,
           mesh->nodes_per_elem, mesh->nnodes, modes->dofs);
    printf("b = %g m, a = %g m, h = %g m, E = %g Pa, nu = %g, rho = %g kg/m^3\n\n",
           d->inner_radius, d->outer_radius, d->thickness, d->material.youngs_modulus,
           d->material.poisson_ratio, d->material.density);
    printf("%5s %14s %-20s %4s %4s %10s\n", "mode", "frequency_hz", "family", "n", "s",
           "residual");
    for (size_t i = 0; i < modes->count; i++) {
        const sq_fem_mode *m = &modes->modes[i];
        printf("%5zu %14.2f %-20s %4d %4d %10.2e\n", i + 1, m->frequency_hz,
               sq_fem_family_names[m->family], m->nodal_diameters, m->nodal_circles,
               m->residual);
    }
    for (size_t i = 0; i < modes->rigid_count; i++)
        printf("rigid-body mode %zu: %.3g Hz (residual %.1e)\n", i + 1,
               modes->rigid[i].frequency_hz, modes->rigid[i].residual);
    printf("\nn = nodal diameters, s = nodal circles; both modes of each double pair are "
           "listed.\n");
}

int sq_modes_run_fe(sq_cli *cli)
{
    sq_mesh_rotor model;
    sq_mesh_rotor_load(cli->cfg, &model);
    int code = sq_cli_finish_config(cli);
    if (code)
        return code;
    sq_fem_options opt;
    sq_fem_defaults(&opt);
    if ((code = sq_cli_mode_range(cli, &opt.count, &opt.fmax_hz)))
        return code;
    sq_sparse_use_huge_pages(); /* before the first CHOLMOD call of this process */
    sq_mesh mesh;
    sq_status s = sq_mesh_rotor_build(cli->ctx, &model, &mesh);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    sq_fem_modes modes;
    s = sq_fem_modes_solve(cli->ctx, &mesh, &model.disc.material, &opt, &modes);
    if (s != SQ_OK) {
        sq_mesh_free(&mesh);
        code = sq_cli_fail(cli, s);
        sq_fem_modes_free(&modes);
        return code;
    }
    /* Every result is in hand: now the files. */
    const char *inp = sq_cli_opt(cli, "export-inp"), *vtk = sq_cli_opt(cli, "vtk");
    if (inp)
        s = sq_fem_write_inp(cli->ctx, inp, &mesh, &model.disc.material,
                             modes.count ? modes.count : 1);
    if (s == SQ_OK && vtk)
        s = sq_fem_write_vtu(cli->ctx, vtk, &mesh, &modes);
    code = sq_cli_fail(cli, s);
    if (!code && cli->out_dir)
        code = write_csv(cli, &modes);
    if (!code && cli->out_dir)
        code = plot_shapes(cli, &mesh, &modes);
    if (!code && cli->json) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddStringToObject(doc, "method", "fe");
        cJSON_AddStringToObject(doc, "geometry", model.hat.enabled ? "hat" : "annulus");
        cJSON_AddStringToObject(doc, "element", mesh.nodes_per_elem == 20 ? "C3D20" : "C3D8");
        cJSON_AddNumberToObject(doc, "nodes", (double)mesh.nnodes);
        cJSON_AddNumberToObject(doc, "elements", (double)mesh.nelems);
        cJSON_AddNumberToObject(doc, "dofs", (double)modes.dofs);
        cJSON *list = cJSON_AddArrayToObject(doc, "modes");
        for (size_t i = 0; i < modes.count; i++)
            cJSON_AddItemToArray(list, mode_json(&modes.modes[i]));
        cJSON *rigid = cJSON_AddArrayToObject(doc, "rigid_body_modes");
        for (size_t i = 0; i < modes.rigid_count; i++)
            cJSON_AddItemToArray(rigid, mode_json(&modes.rigid[i]));
        code = sq_cli_print_json(cli, doc);
    } else if (!code && sq_cli_human(cli)) {
        print_table(&model, &mesh, &modes);
    }
    sq_fem_modes_free(&modes);
    sq_mesh_free(&mesh);
    return code;
}
