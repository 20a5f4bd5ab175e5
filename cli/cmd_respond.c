/* cmd_respond.c: "squeal respond": forced transient response of the finite-difference plate to
 * point loads at nodes ([transient], [load NAME], [probe NAME]; docs/fd.md), with the static
 * solution when every load is constant. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "squeal/sq_fd.h"
#include "squeal/sq_core.h"
#include "squeal/sq_plot.h"

#define DEG (180 / SQ_PI)
#define MAXPEAKS 8

typedef struct {
    sq_cli *cli;
    sq_fd_model *m;
    sq_fd_problem p;
    sq_fd_response r;
    double *stat;       /* static field over unknowns, or NULL */
    size_t nf;          /* spectrum length */
    double *freq, *amp; /* nf, nprobes x nf */
    size_t npk[64];
    double pkf[64][MAXPEAKS], pka[64][MAXPEAKS];
} job;

static void where(const sq_fd_model *m, size_t i, size_t j, char *buf, size_t size)
{
    snprintf(buf, size, "node %zu (i = %zu, j = %zu: r = %.5g m, theta = %.4g deg)",
             sq_fd_node_number(m, i, j), i, j, m->r[i], (double)j * m->dtheta * DEG);
}

static int write_response_csv(job *jb)
{
    sq_fd_response *r = &jb->r;
    size_t nc = 1 + r->nprobes;
    const char **hdr = calloc(nc, sizeof *hdr);
    char (*names)[96] = calloc(nc, sizeof *names);
    double *data = calloc(r->nsamples * nc, sizeof *data);
    char *path = sq_cli_out_path(jb->cli, "response.csv");
    sq_status s = (!hdr || !names || !data) ? SQ_ERR_NOMEM : (!path ? SQ_ERR_IO : SQ_OK);
    if (s == SQ_OK) {
        hdr[0] = "time_s";
        for (size_t k = 0; k < r->nprobes; k++) {
            snprintf(names[k + 1], sizeof names[0], "%s_m", jb->p.probes[k].name);
            hdr[k + 1] = names[k + 1];
        }
        for (size_t t = 0; t < r->nsamples; t++) {
            data[t * nc] = r->time[t];
            for (size_t k = 0; k < r->nprobes; k++)
                data[t * nc + 1 + k] = r->probe[k * r->nsamples + t];
        }
        sq_table tab = {r->nsamples, nc, hdr, data};
        char comment[256];
        snprintf(comment, sizeof comment,
                 "transverse deflection w at each probe node, m; time step %g s (dt_max %g s)",
                 r->dt, r->dt_max);
        s = sq_csv_write(jb->cli->ctx, path, &tab, comment);
    }
    free(hdr);
    free(names);
    free(data);
    free(path);
    return sq_cli_fail(jb->cli, s);
}

static int write_spectrum_csv(job *jb)
{
    size_t np = jb->r.nprobes, nc = 1 + np;
    const char **hdr = calloc(nc, sizeof *hdr);
    char (*names)[96] = calloc(nc, sizeof *names);
    double *data = calloc(jb->nf * nc, sizeof *data);
    char *comment = calloc(np * MAXPEAKS * 96 + 256, 1);
    char *path = sq_cli_out_path(jb->cli, "spectrum.csv");
    sq_status s = (!hdr || !names || !data || !comment) ? SQ_ERR_NOMEM : (!path ? SQ_ERR_IO : SQ_OK);
    if (s == SQ_OK) {
        size_t len = (size_t)sprintf(comment, "one-sided amplitude spectrum (FFTW, Hann window, "
                                              "mean removed), m; peaks:");
        hdr[0] = "frequency_hz";
        for (size_t k = 0; k < np; k++) {
            snprintf(names[k + 1], sizeof names[0], "%s_amplitude_m", jb->p.probes[k].name);
            hdr[k + 1] = names[k + 1];
            for (size_t q = 0; q < jb->npk[k]; q++)
                len += (size_t)sprintf(comment + len, "\npeak %s %.6g Hz %.6g m",
                                       jb->p.probes[k].name, jb->pkf[k][q], jb->pka[k][q]);
        }
        for (size_t f = 0; f < jb->nf; f++) {
            data[f * nc] = jb->freq[f];
            for (size_t k = 0; k < np; k++)
                data[f * nc + 1 + k] = jb->amp[k * jb->nf + f];
        }
        sq_table tab = {jb->nf, nc, hdr, data};
        s = sq_csv_write(jb->cli->ctx, path, &tab, comment);
    }
    free(hdr);
    free(names);
    free(data);
    free(comment);
    free(path);
    return sq_cli_fail(jb->cli, s);
}

/* Time histories and spectra, one panel per probe. */
static int write_plots(job *jb)
{
    sq_cli *cli = jb->cli;
    size_t np = jb->r.nprobes;
    sq_plot_series *ts = calloc(np ? np : 1, sizeof *ts), *fs = calloc(np ? np : 1, sizeof *fs);
    sq_status s = (!ts || !fs) ? SQ_ERR_NOMEM : SQ_OK;
    for (size_t k = 0; k < np && s == SQ_OK; k++) {
        ts[k] = (sq_plot_series){jb->r.time, jb->r.probe + k * jb->r.nsamples, jb->r.nsamples,
                                 jb->p.probes[k].name, SQ_PLOT_LINE, 0, 0};
        fs[k] = (sq_plot_series){jb->freq + 1, jb->amp + k * jb->nf + 1, jb->nf - 1,
                                 jb->p.probes[k].name, SQ_PLOT_LINE, 0, 0};
    }
    const char *ext = "png"; /* --svg: the plot module adds .svg copies */
    char name[64];
    if (s == SQ_OK && np) {
        snprintf(name, sizeof name, "response.%s", ext);
        char *path = sq_cli_out_path(cli, name);
        sq_plot_axes ax = {"FD plate: deflection at the probes", "time (s)", "w (m)", 0, 0, 0, 0};
        s = path ? sq_plot_panels(cli->ctx, path, &ax, ts, np) : SQ_ERR_IO;
        free(path);
    }
    if (s == SQ_OK && np && jb->nf > 1) {
        snprintf(name, sizeof name, "spectrum.%s", ext);
        char *path = sq_cli_out_path(cli, name);
        sq_plot_axes ax = {"FD plate: amplitude spectrum at the probes", "frequency (Hz)",
                           "amplitude (m)", 0, 1, 0, 0};
        s = path ? sq_plot_panels(cli->ctx, path, &ax, fs, np) : SQ_ERR_IO;
        free(path);
    }
    free(ts);
    free(fs);
    /* deflection snapshots on the disc, up to nine panels */
    size_t ns = jb->r.nsnap < 9 ? jb->r.nsnap : 9, field = jb->m->nr * jb->m->nt;
    if (s == SQ_OK && ns) {
        sq_plot_annulus_panel panels[9];
        char titles[9][64];
        for (size_t q = 0; q < ns; q++) {
            size_t idx = jb->r.nsnap <= 9 ? q : q * (jb->r.nsnap - 1) / (ns - 1 ? ns - 1 : 1);
            snprintf(titles[q], sizeof titles[q], "t = %.4g s", jb->r.snap_time[idx]);
            panels[q] = (sq_plot_annulus_panel){titles[q], jb->r.snap + idx * field};
        }
        snprintf(name, sizeof name, "snapshots.%s", ext);
        char *path = sq_cli_out_path(cli, name);
        s = path ? sq_plot_annulus_grid(cli->ctx, path, jb->m->disc.inner_radius,
                                        jb->m->disc.outer_radius, jb->m->nr, jb->m->nt, panels, ns)
                 : SQ_ERR_IO;
        free(path);
    }
    return sq_cli_fail(cli, s);
}

/* VTK series field_NNNN.vtu and the ParaView collection response.pvd. */
static int write_vtk(job *jb)
{
    sq_cli *cli = jb->cli;
    size_t field = jb->m->nr * jb->m->nt;
    double scale = jb->r.max_abs > 0 ? 0.1 * jb->m->disc.outer_radius / jb->r.max_abs : 0;
    sq_status s = SQ_OK;
    for (size_t q = 0; q < jb->r.nsnap && s == SQ_OK; q++) {
        char name[64];
        snprintf(name, sizeof name, "field_%04zu.vtu", q);
        char *path = sq_cli_out_path(cli, name);
        s = path ? sq_fd_write_vtu(cli->ctx, jb->m, path, jb->r.snap + q * field, scale) : SQ_ERR_IO;
        free(path);
    }
    if (s == SQ_OK && jb->r.nsnap) {
        char *path = sq_cli_out_path(cli, "response.pvd");
        sq_output o;
        s = path ? sq_output_open(cli->ctx, path, &o) : SQ_ERR_IO;
        if (s == SQ_OK) {
            fprintf(o.fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                          "<Collection>\n");
            for (size_t q = 0; q < jb->r.nsnap; q++)
                fprintf(o.fp, "<DataSet timestep=\"%.9g\" file=\"field_%04zu.vtu\"/>\n",
                        jb->r.snap_time[q], q);
            fprintf(o.fp, "</Collection>\n</VTKFile>\n");
            s = sq_output_commit(cli->ctx, &o);
        }
        free(path);
    }
    return sq_cli_fail(cli, s);
}

static int write_static(job *jb)
{
    sq_cli *cli = jb->cli;
    size_t nr = jb->m->nr, nt = jb->m->nt;
    double *field = calloc(nr * nt, sizeof *field), *data = calloc(nr * nt * 3, sizeof *data);
    char *path = sq_cli_out_path(cli, "static.csv");
    sq_status s = (!field || !data) ? SQ_ERR_NOMEM : (!path ? SQ_ERR_IO : SQ_OK);
    if (s == SQ_OK) {
        sq_fd_expand(jb->m, jb->stat, field);
        for (size_t k = 0; k < nr * nt; k++) {
            data[3 * k] = jb->m->r[k / nt];
            data[3 * k + 1] = (double)(k % nt) * jb->m->dtheta * DEG;
            data[3 * k + 2] = field[k];
        }
        static const char *const hdr[] = {"radius_m", "angle_deg", "deflection_m"};
        sq_table tab = {nr * nt, 3, hdr, data};
        s = sq_csv_write(cli->ctx, path, &tab, "static deflection D A w = p under the constant loads");
    }
    if (s == SQ_OK) {
        char *png = sq_cli_out_path(cli, "static.png");
        s = png ? sq_plot_annulus(cli->ctx, png, "static deflection (m)", jb->m->disc.inner_radius,
                                  jb->m->disc.outer_radius, nr, nt, field)
                : SQ_ERR_IO;
        free(png);
    }
    free(field);
    free(data);
    free(path);
    return sq_cli_fail(cli, s);
}

static int spectra(job *jb)
{
    size_t np = jb->r.nprobes, n = jb->r.nsamples;
    if (np > 64)
        np = jb->r.nprobes = 64; /* more probes than 64 are not reported */
    jb->nf = n >= 4 ? n / 2 + 1 : 0;
    if (!jb->nf)
        return 0;
    jb->freq = calloc(jb->nf, sizeof *jb->freq);
    jb->amp = calloc(jb->nf * (np ? np : 1), sizeof *jb->amp);
    if (!jb->freq || !jb->amp)
        return sq_cli_fail(jb->cli, SQ_ERR_NOMEM);
    double ds = jb->r.time[1] - jb->r.time[0];
    for (size_t k = 0; k < np; k++) {
        sq_status s = sq_fd_spectrum(jb->cli->ctx, jb->r.probe + k * n, n, ds, jb->freq,
                                     jb->amp + k * jb->nf);
        if (s != SQ_OK)
            return sq_cli_fail(jb->cli, s);
        jb->npk[k] = sq_fd_peaks(jb->freq, jb->amp + k * jb->nf, jb->nf, 0.05, MAXPEAKS,
                                 jb->pkf[k], jb->pka[k]);
    }
    return 0;
}

static void report(job *jb)
{
    sq_cli *cli = jb->cli;
    sq_fd_model *m = jb->m;
    char buf[160];
    if (sq_cli_human(cli)) {
        printf("FD plate response: grid %zu x %zu, %s, dt = %.4g s (dt_max = 2/omega_max = %.4g s), "
               "%zu steps, damping %g N s/m^3\n",
               m->nr, m->nt, sq_fd_method_names[jb->p.transient.method], jb->r.dt, jb->r.dt_max,
               jb->r.steps, jb->p.transient.damping);
        for (size_t k = 0; k < jb->p.nloads; k++) {
            const sq_fd_load *l = &jb->p.loads[k];
            where(m, l->i, l->j, buf, sizeof buf);
            printf("load %-10s %s %g N at r = %g m, %g deg -> %s\n", l->name,
                   sq_fd_history_names[l->history], l->magnitude, l->radius, l->angle * DEG, buf);
        }
        for (size_t k = 0; k < jb->r.nprobes; k++) {
            const sq_fd_probe *p = &jb->p.probes[k];
            where(m, p->i, p->j, buf, sizeof buf);
            double mx = 0;
            for (size_t t = 0; t < jb->r.nsamples; t++)
                mx = fmax(mx, fabs(jb->r.probe[k * jb->r.nsamples + t]));
            printf("probe %-10s at r = %g m, %g deg -> %s: max |w| = %.4g m, final w = %.4g m",
                   p->name, p->radius, p->angle * DEG, buf, mx,
                   jb->r.nsamples ? jb->r.probe[k * jb->r.nsamples + jb->r.nsamples - 1] : 0.0);
            if (jb->stat)
                printf(", static w = %.4g m", p->unknown >= 0 ? jb->stat[p->unknown] : 0.0);
            printf("\n  spectrum peaks (Hz):");
            for (size_t q = 0; q < jb->npk[k]; q++)
                printf(" %.1f", jb->pkf[k][q]);
            printf("\n");
        }
    }
    if (!cli->json)
        return;
    cJSON *doc = cJSON_CreateObject();
    cJSON_AddStringToObject(doc, "method", "fd");
    cJSON_AddStringToObject(doc, "integrator", sq_fd_method_names[jb->p.transient.method]);
    cJSON_AddNumberToObject(doc, "radial_nodes", (double)m->nr);
    cJSON_AddNumberToObject(doc, "circumferential_nodes", (double)m->nt);
    sq_cli_json_number(doc, "time_step_s", jb->r.dt);
    sq_cli_json_number(doc, "dt_max_s", jb->r.dt_max);
    cJSON_AddNumberToObject(doc, "steps", (double)jb->r.steps);
    sq_cli_json_number(doc, "max_abs_deflection_m", jb->r.max_abs);
    cJSON *loads = cJSON_AddArrayToObject(doc, "loads");
    for (size_t k = 0; k < jb->p.nloads; k++) {
        const sq_fd_load *l = &jb->p.loads[k];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", l->name);
        cJSON_AddNumberToObject(o, "node", (double)sq_fd_node_number(m, l->i, l->j));
        sq_cli_json_number(o, "radius_m", m->r[l->i]);
        sq_cli_json_number(o, "angle_deg", (double)l->j * m->dtheta * DEG);
        cJSON_AddItemToArray(loads, o);
    }
    cJSON *probes = cJSON_AddArrayToObject(doc, "probes");
    for (size_t k = 0; k < jb->r.nprobes; k++) {
        const sq_fd_probe *p = &jb->p.probes[k];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", p->name);
        cJSON_AddNumberToObject(o, "node", (double)sq_fd_node_number(m, p->i, p->j));
        sq_cli_json_number(o, "radius_m", m->r[p->i]);
        sq_cli_json_number(o, "angle_deg", (double)p->j * m->dtheta * DEG);
        sq_cli_json_number(o, "final_m",
                           jb->r.nsamples ? jb->r.probe[k * jb->r.nsamples + jb->r.nsamples - 1] : 0);
        if (jb->stat)
            sq_cli_json_number(o, "static_m", p->unknown >= 0 ? jb->stat[p->unknown] : 0.0);
        cJSON *pk = cJSON_AddArrayToObject(o, "peaks");
        for (size_t q = 0; q < jb->npk[k]; q++) {
            cJSON *e = cJSON_CreateObject();
            sq_cli_json_number(e, "frequency_hz", jb->pkf[k][q]);
            sq_cli_json_number(e, "amplitude_m", jb->pka[k][q]);
            cJSON_AddItemToArray(pk, e);
        }
        cJSON_AddItemToArray(probes, o);
    }
    sq_cli_print_json(cli, doc);
}

static int run_job(job *jb)
{
    sq_cli *cli = jb->cli;
    double om, dt;
    size_t steps;
    sq_status s = sq_fd_omega_max(cli->ctx, jb->m, &om);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    /* refuse an unstable explicit step before anything is written */
    if ((s = sq_fd_choose_step(cli->ctx, &jb->p.transient, 2 / om, &dt, &steps)) != SQ_OK)
        return sq_cli_fail(cli, s);
    if (sq_fd_problem_is_static(&jb->p)) {
        double *press = calloc(jb->m->n, sizeof *press);
        jb->stat = calloc(jb->m->n, sizeof *jb->stat);
        if (!press || !jb->stat) {
            free(press);
            return sq_cli_fail(cli, SQ_ERR_NOMEM);
        }
        sq_fd_problem_pressure(jb->m, &jb->p, 0, press);
        s = sq_fd_static(cli->ctx, jb->m, press, jb->stat);
        free(press);
        if (s != SQ_OK)
            return sq_cli_fail(cli, s);
    }
    if ((s = sq_fd_respond(cli->ctx, jb->m, &jb->p, om, &jb->r)) != SQ_OK)
        return sq_cli_fail(cli, s);
    int code = spectra(jb);
    if (!code && cli->out_dir) {
        if (!(code = write_response_csv(jb)) && jb->nf)
            code = write_spectrum_csv(jb);
        if (!code)
            code = write_plots(jb);
        if (!code)
            code = write_vtk(jb);
        if (!code && jb->stat)
            code = write_static(jb);
    }
    if (!code)
        report(jb);
    return code;
}

static int run(sq_cli *cli)
{
    int code = sq_cli_load_config(cli, cli->args[0]);
    if (code)
        return code;
    job jb;
    memset(&jb, 0, sizeof jb);
    jb.cli = cli;
    sq_disc disc;
    sq_fd_grid grid;
    sq_disc_load(cli->cfg, &disc);
    sq_fd_grid_load(cli->cfg, &grid);
    sq_status s = SQ_OK;
    if (sq_config_problem_count(cli->cfg) == 0 &&
        (s = sq_fd_create(cli->ctx, &disc, &grid, &jb.m)) != SQ_OK)
        return sq_cli_fail(cli, s);
    if (jb.m && (s = sq_fd_problem_load(cli->ctx, cli->cfg, jb.m, &jb.p)) != SQ_OK) {
        sq_fd_free(jb.m);
        return sq_cli_fail(cli, s);
    }
    if (jb.m && jb.p.nloads == 0)
        sq_config_problem(cli->cfg, "transient", NULL,
                          "respond needs at least one [load NAME] section");
    code = sq_cli_finish_config(cli);
    if (!code)
        code = run_job(&jb);
    sq_fd_response_free(&jb.r);
    sq_fd_problem_free(&jb.p);
    sq_fd_free(jb.m);
    free(jb.stat);
    free(jb.freq);
    free(jb.amp);
    return code;
}

static const sq_cli_option options[] = {{NULL, 0, 0, NULL}};

const sq_cli_command sq_cmd_respond = {
    "respond",
    "forced transient response of the finite-difference plate to point loads",
    "CONFIG [--out DIR]",
    "Integrates rho h w_tt + c w_t + D lap^2 lap^2 w = p on the polar grid of [grid] from rest\n"
    "under the [load NAME] point forces (snapped to the nearest node) and records the [probe\n"
    "NAME] deflections.  [transient] method = central_difference (explicit; a time_step above\n"
    "the stability limit dt_max = 2/omega_max of the discrete operator is refused) or newmark\n"
    "(average acceleration, any step).  With only constant loads the static solution is\n"
    "reported too.  --out DIR writes response.csv, spectrum.csv (FFT, peaks), response.png,\n"
    "spectrum.png, snapshots.png, field_NNNN.vtu + response.pvd (ParaView) and, for constant\n"
    "loads, static.csv and static.png.",
    options,
    1,
    1,
    run,
};
