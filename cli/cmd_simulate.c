/* cmd_simulate.c: "squeal simulate": time integration of a lumped friction model through
 * stick and slip, with time histories, phase portraits, spectrum and classification. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_cli.h"
#include "squeal/sq_core.h"
#include "squeal/sq_plot.h"

/* Load CONFIG into a model (shared by simulate, stability and sweep).  Returns an exit code. */
int sq_cli_dyn_load(sq_cli *cli, sq_dyn_model **model)
{
    *model = NULL;
    int code = sq_cli_load_config(cli, cli->args[0]);
    if (code)
        return code;
    sq_status s = sq_dyn_load(cli->ctx, cli->cfg, model);
    code = sq_cli_finish_config(cli);
    if (code || s != SQ_OK) {
        sq_dyn_model_free(*model);
        *model = NULL;
        return code ? code : sq_cli_fail(cli, s);
    }
    return 0;
}

/* A CSV table being filled: column names built from dof/contact names, then written. */
typedef struct {
    size_t rows, cols;
    char **names;
    double *data;
} table_buf;

static int tb_init(table_buf *t, size_t rows, size_t cols)
{
    t->rows = rows;
    t->cols = cols;
    t->names = calloc(cols, sizeof *t->names);
    t->data = calloc(rows * cols + 1, sizeof *t->data);
    return t->names && t->data ? 0 : -1;
}

static int tb_name(table_buf *t, size_t col, const char *name, const char *suffix)
{
    size_t len = strlen(name) + strlen(suffix) + 1;
    t->names[col] = malloc(len);
    if (!t->names[col])
        return -1;
    snprintf(t->names[col], len, "%s%s", name, suffix);
    return 0;
}

/* Write (when every name was built) and free. */
static sq_status tb_write(sq_cli *cli, table_buf *t, const char *file, const char *comment)
{
    char *path = sq_cli_out_path(cli, file);
    int ok = path && t->names && t->data;
    for (size_t j = 0; ok && j < t->cols; j++)
        ok = t->names[j] != NULL;
    sq_status s = SQ_ERR_NOMEM;
    if (ok) {
        sq_table tab = {t->rows, t->cols, (const char *const *)t->names, t->data};
        s = sq_csv_write(cli->ctx, path, &tab, comment);
    }
    for (size_t j = 0; t->names && j < t->cols; j++)
        free(t->names[j]);
    free(t->names);
    free(t->data);
    free(path);
    return s;
}

static sq_status write_history(sq_cli *cli, const sq_dyn_model *m, const sq_dyn_result *r)
{
    const size_t n = r->ndof, nc = r->ncontact;
    table_buf t;
    if (tb_init(&t, r->nt, 1 + 2 * n + 2 * nc) == 0) {
        tb_name(&t, 0, "time", "_s");
        for (size_t j = 0; j < n; j++) {
            tb_name(&t, 1 + j, m->dofs[j].name, "_m");
            tb_name(&t, 1 + n + j, m->dofs[j].name, "_velocity_m_s");
        }
        for (size_t c = 0; c < nc; c++) {
            tb_name(&t, 1 + 2 * n + c, m->frictions[c].name, "_normal_n");
            tb_name(&t, 1 + 2 * n + nc + c, m->frictions[c].name, "_mode");
        }
        for (size_t i = 0; i < r->nt; i++) {
            double *row = t.data + i * t.cols;
            row[0] = r->t[i];
            for (size_t j = 0; j < n; j++) {
                row[1 + j] = r->x[i * n + j];
                row[1 + n + j] = r->v[i * n + j];
            }
            for (size_t c = 0; c < nc; c++) {
                row[1 + 2 * n + c] = r->normal[i * nc + c];
                row[1 + 2 * n + nc + c] = r->mode[i * nc + c];
            }
        }
    }
    return tb_write(cli, &t, "time_history.csv",
                    "time history; *_mode: 0 slip, 1 stick, 2 separated");
}

static sq_status write_events(sq_cli *cli, const sq_dyn_result *r)
{
    static const char *const head[] = {"time_s", "contact", "from_mode", "to_mode",
                                       "slider_displacement_m"};
    double *data = calloc(r->nevent * 5 + 1, sizeof *data);
    char *path = sq_cli_out_path(cli, "events.csv");
    sq_status s = SQ_ERR_NOMEM;
    if (data && path) {
        for (size_t i = 0; i < r->nevent; i++) {
            const sq_dyn_event *e = &r->events[i];
            double *row = data + 5 * i;
            row[0] = e->t;
            row[1] = e->contact;
            row[2] = e->from;
            row[3] = e->to;
            row[4] = e->x_slider;
        }
        sq_table t = {r->nevent, 5, head, data};
        s = sq_csv_write(cli->ctx, path, &t,
                         "stick-slip transitions; contact = friction index in file order; "
                         "modes: 0 slip, 1 stick, 2 separated");
    }
    free(data);
    free(path);
    return s;
}

static sq_status write_spectrum(sq_cli *cli, const sq_dyn_model *m, const sq_dyn_result *r)
{
    const size_t n = r->ndof;
    table_buf t;
    if (tb_init(&t, r->nfreq, n + 1) == 0) {
        tb_name(&t, 0, "frequency", "_hz");
        for (size_t j = 0; j < n; j++)
            tb_name(&t, 1 + j, m->dofs[j].name, "_amplitude_m");
        for (size_t k = 0; k < r->nfreq; k++) {
            t.data[k * t.cols] = r->freq[k];
            for (size_t j = 0; j < n; j++)
                t.data[k * t.cols + 1 + j] = r->spectrum[k * n + j];
        }
    }
    return tb_write(cli, &t, "spectrum.csv", "Hann-windowed amplitude spectrum of the analysed part");
}

static sq_status plot_all(sq_cli *cli, const sq_dyn_model *m, const sq_dyn_result *r)
{
    const size_t n = r->ndof, nt = r->nt;
    const char *ext = "png"; /* --svg: the plot module adds .svg copies */
    double *col = calloc(nt * 2 * n + 1, sizeof *col);
    sq_plot_series *ser = calloc(n + 1, sizeof *ser);
    char (*labels)[96] = calloc(n + 1, sizeof *labels);
    char name[256];
    sq_status s = SQ_ERR_NOMEM;
    if (!col || !ser || !labels)
        goto done;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < nt; i++) {
            col[j * nt + i] = r->x[i * n + j];
            col[(n + j) * nt + i] = r->v[i * n + j];
        }
    for (size_t j = 0; j < n; j++) {
        snprintf(labels[j], sizeof labels[j], "%s (m)", m->dofs[j].name);
        ser[j] = (sq_plot_series){r->t, col + j * nt, nt, labels[j], SQ_PLOT_LINE, 0, 0};
    }
    snprintf(name, sizeof name, "time_history.%s", ext);
    char *path = sq_cli_out_path(cli, name);
    sq_plot_axes ax = {"Time histories", "time (s)", "displacement (m)", 0, 0, 900,
                       (int)(200 * (n < 2 ? 2 : n))};
    s = path ? sq_plot_panels(cli->ctx, path, &ax, ser, n) : SQ_ERR_IO;
    free(path);
    for (size_t j = 0; s == SQ_OK && j < n; j++) {
        if (!m->phase[j])
            continue;
        size_t i0 = (size_t)((1 - m->settle_fraction) * (double)(nt - 1));
        sq_plot_series ph[2] = {
            {col + j * nt, col + (n + j) * nt, nt, "whole run", SQ_PLOT_LINE, 15, 0},
            {col + j * nt + i0, col + (n + j) * nt + i0, nt - i0, "analysed part", SQ_PLOT_LINE,
             2, 0}};
        char title[160], xl[128], yl[128];
        snprintf(title, sizeof title, "Phase portrait of %s", m->dofs[j].name);
        snprintf(xl, sizeof xl, "%s (m)", m->dofs[j].name);
        snprintf(yl, sizeof yl, "%s velocity (m/s)", m->dofs[j].name);
        snprintf(name, sizeof name, "phase_%s.%s", m->dofs[j].name, ext);
        sq_plot_axes pa = {title, xl, yl, 0, 0, 700, 600};
        path = sq_cli_out_path(cli, name);
        s = path ? sq_plot_xy(cli->ctx, path, &pa, ph, 2) : SQ_ERR_IO;
        free(path);
    }
    if (s == SQ_OK && r->nfreq > 1) {
        for (size_t j = 0; j < n; j++) {
            for (size_t k = 0; k < r->nfreq; k++)
                col[j * nt + k] = r->spectrum[k * n + j];
            ser[j] = (sq_plot_series){r->freq + 1, col + j * nt + 1, r->nfreq - 1, labels[j],
                                      SQ_PLOT_LINE, 0, 0};
        }
        snprintf(name, sizeof name, "spectrum.%s", ext);
        path = sq_cli_out_path(cli, name);
        sq_plot_axes sa = {"Spectrum of the analysed part", "frequency (Hz)", "amplitude (m)", 0,
                           0, 900, 600};
        s = path ? sq_plot_xy(cli->ctx, path, &sa, ser, n) : SQ_ERR_IO;
        free(path);
    }
done:
    free(col);
    free(ser);
    free(labels);
    return s;
}

static int report(sq_cli *cli, const sq_dyn_model *m, const sq_dyn_result *r)
{
    if (cli->json) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddStringToObject(doc, "classification", sq_dyn_class_name(r->classification));
        sq_cli_json_number(doc, "period_s", r->period_s);
        sq_cli_json_number(doc, "dominant_frequency_hz", r->dominant_frequency_hz);
        sq_cli_json_number(doc, "stick_fraction", r->stick_fraction);
        cJSON *amp = cJSON_AddObjectToObject(doc, "amplitude");
        cJSON *off = cJSON_AddObjectToObject(doc, "offset");
        for (size_t j = 0; j < r->ndof; j++) {
            sq_cli_json_number(amp, m->dofs[j].name, r->amplitude[j]);
            sq_cli_json_number(off, m->dofs[j].name, r->offset[j]);
        }
        cJSON_AddStringToObject(doc, "method", m->method == SQ_DYN_RK4 ? "rk4" : "adaptive");
        cJSON_AddNumberToObject(doc, "steps", (double)r->steps);
        cJSON_AddNumberToObject(doc, "events", (double)r->nevent);
        cJSON_AddNumberToObject(doc, "duration_s", r->t[r->nt - 1]);
        return sq_cli_print_json(cli, doc);
    }
    if (!sq_cli_human(cli))
        return 0;
    printf("Simulation of %zu dofs, %zu friction contacts, %s, %g s (%zu steps, %zu transitions)\n",
           m->ndof, m->nfriction, m->method == SQ_DYN_RK4 ? "fixed-step RK4" : "adaptive CVODE",
           r->t[r->nt - 1], r->steps, r->nevent);
    printf("classification         %s\n", sq_dyn_class_name(r->classification));
    printf("period                 %.6g s\n", r->period_s);
    printf("dominant frequency     %.6g Hz\n", r->dominant_frequency_hz);
    printf("stick fraction         %.4f\n", r->stick_fraction);
    printf("%-12s %16s %16s\n", "dof", "amplitude_m", "offset_m");
    for (size_t j = 0; j < r->ndof; j++)
        printf("%-12s %16.8g %16.8g\n", m->dofs[j].name, r->amplitude[j], r->offset[j]);
    return 0;
}

static int run(sq_cli *cli)
{
    sq_dyn_model *m = NULL;
    int code = sq_cli_dyn_load(cli, &m);
    if (code)
        return code;
    sq_dyn_result *r = NULL;
    sq_status s = sq_dyn_simulate(cli->ctx, m, NULL, &r);
    if (s == SQ_OK && cli->out_dir) {
        s = write_history(cli, m, r);
        if (s == SQ_OK)
            s = write_events(cli, r);
        if (s == SQ_OK)
            s = write_spectrum(cli, m, r);
        if (s == SQ_OK)
            s = plot_all(cli, m, r);
    }
    code = s == SQ_OK ? report(cli, m, r) : sq_cli_fail(cli, s);
    sq_dyn_result_free(r);
    sq_dyn_model_free(m);
    return code;
}

static const sq_cli_option options[] = {{NULL, 0, 0, NULL}};

const sq_cli_command sq_cmd_simulate = {
    "simulate",
    "time integration of a lumped friction model through stick and slip",
    "CONFIG [--json] [--out DIR] [--svg]",
    "Reads [dof], [spring], [damper], [force], [friction] and [simulate] sections\n"
    "(docs/dyn.md).  Prints the classification of the long-time behaviour\n"
    "(steady_sliding, limit_cycle with period, divergent, unsettled), the dominant\n"
    "frequency, the stick fraction and the amplitude of every dof.  --out writes\n"
    "time_history.csv (time_s, <dof>_m, <dof>_velocity_m_s, <contact>_normal_n,\n"
    "<contact>_mode), events.csv, spectrum.csv, time_history.png, phase_<dof>.png and\n"
    "spectrum.png.",
    options,
    1,
    1,
    run,
};
