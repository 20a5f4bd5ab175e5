/* cmd_sweep.c: "squeal sweep": stability (and simulated behaviour) of a lumped friction
 * model over one or two parameters, as CSV and a PNG map. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_mpi.h"
#include "dyn_cli.h"
#include "squeal/sq_core.h"

static int report(sq_cli *cli, const sq_dyn_sweep_options *spec, const sq_dyn_sweep_result *r)
{
    size_t unstable = 0;
    for (size_t p = 0; p < r->npoint; p++)
        unstable += r->stable[p] == 0;
    if (cli->json) {
        cJSON *doc = cJSON_CreateObject();
        cJSON *axes = cJSON_AddArrayToObject(doc, "axes");
        for (size_t a = 0; a < r->naxis; a++)
            cJSON_AddItemToArray(axes, cJSON_CreateString(spec->axis[a].path));
        cJSON_AddNumberToObject(doc, "points", (double)r->npoint);
        cJSON_AddNumberToObject(doc, "unstable", (double)unstable);
        cJSON_AddNumberToObject(doc, "failed", (double)r->nfailed);
        cJSON *pts = cJSON_AddArrayToObject(doc, "results");
        for (size_t p = 0; p < r->npoint; p++) {
            cJSON *o = cJSON_CreateObject();
            sq_cli_json_number(o, spec->axis[0].path, r->value0[p / r->n1]);
            if (r->naxis == 2)
                sq_cli_json_number(o, spec->axis[1].path, r->value1[p % r->n1]);
            sq_cli_json_number(o, "max_real", r->max_real[p]);
            sq_cli_json_number(o, "frequency_hz", r->frequency_hz[p]);
            if (r->stable[p] >= 0)
                cJSON_AddBoolToObject(o, "stable", r->stable[p]);
            else
                cJSON_AddNullToObject(o, "stable");
            if (r->simulated) {
                if (r->classification[p] >= 0)
                    cJSON_AddStringToObject(o, "classification",
                                            sq_dyn_class_name((sq_dyn_class)r->classification[p]));
                else
                    cJSON_AddNullToObject(o, "classification");
                sq_cli_json_number(o, "amplitude", r->amplitude[p]);
                sq_cli_json_number(o, "period_s", r->period_s[p]);
            }
            cJSON_AddItemToArray(pts, o);
        }
        return sq_cli_print_json(cli, doc);
    }
    if (!sq_cli_human(cli))
        return 0;
    printf("Sweep of %zu points: %zu unstable, %zu without verdict\n", r->npoint, unstable,
           r->nfailed);
    if (r->naxis == 1 && r->npoint <= 200) {
        printf("%24s %16s %14s %8s%s\n", spec->axis[0].path, "max_real_1_s", "frequency_hz",
               "stable", r->simulated ? "  classification   amplitude_m" : "");
        for (size_t p = 0; p < r->npoint; p++) {
            printf("%24.8g %16.8g %14.6g %8s", r->value0[p], r->max_real[p], r->frequency_hz[p],
                   r->stable[p] < 0 ? "-" : r->stable[p] ? "yes" : "no");
            if (r->simulated)
                printf("  %-16s %12.6g",
                       r->classification[p] < 0
                           ? "failed"
                           : sq_dyn_class_name((sq_dyn_class)r->classification[p]),
                       r->amplitude[p]);
            printf("\n");
        }
    }
    return 0;
}

static int run(sq_cli *cli)
{
    sq_dyn_sweep_options spec;
    sq_dyn_sweep_defaults(&spec);
    int code = 0;
    const char *v;
    for (int i = 0; (v = sq_cli_opt_nth(cli, "vary", i)); i++) {
        if (i >= 2) {
            code = sq_cli_usage_error(cli, "--vary: at most two parameters");
            goto done;
        }
        sq_status s = sq_dyn_axis_parse(cli->ctx, v, &spec.axis[i]);
        if (s != SQ_OK) {
            char detail[1024];
            snprintf(detail, sizeof detail, "%s", sq_ctx_last_error(cli->ctx));
            code = sq_cli_fail(cli, sq_error(cli->ctx, s, "--vary %s", detail));
            goto done;
        }
        spec.naxis = (size_t)i + 1;
    }
    if (spec.naxis == 0)
        return sq_cli_usage_error(cli, "give --vary section.key=START:STOP:COUNT (once or twice)");
    spec.simulate = sq_cli_opt(cli, "simulate") != NULL;
    sq_dyn_model *m = NULL;
    if ((code = sq_cli_dyn_load(cli, &m)))
        goto done;
    /* under mpirun (squeal-mpi) every process takes a block of the points */
    const size_t np = spec.axis[0].count * (spec.naxis == 2 ? spec.axis[1].count : 1);
    const int nproc = sq_cli_mpi_size();
    if ((size_t)nproc > np) {
        sq_dyn_model_free(m);
        code = sq_cli_usage_error(cli, "%d processes for %zu sweep points: run at most %zu",
                                  nproc, np, np);
        goto done;
    }
    if (nproc > 1)
        sq_cli_mpi_share(np, &spec.first, &spec.count);
    sq_dyn_sweep_result res, *r = &res;
    sq_status s = sq_dyn_sweep_run(cli->ctx, m, &spec, r);
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", s == SQ_OK ? "" : sq_ctx_last_error(cli->ctx));
    sq_status all = sq_cli_mpi_gather_sweep(r, s, msg, sizeof msg);
    if (all != SQ_OK && s == SQ_OK)
        s = sq_error(cli->ctx, all, "%s", msg); /* another process failed */
    if (sq_cli_mpi_rank() > 0) { /* rank 0 reports and writes */
        sq_dyn_sweep_result_free(r);
        sq_dyn_model_free(m);
        code = s == SQ_OK ? 0 : sq_cli_fail(cli, s);
        goto done;
    }
    if (s == SQ_OK && cli->out_dir)
        s = sq_dyn_sweep_write(cli->ctx, cli->out_dir, &spec, r);
    code = s == SQ_OK ? report(cli, &spec, r) : sq_cli_fail(cli, s);
    sq_dyn_sweep_result_free(r);
    sq_dyn_model_free(m);
done:
    sq_dyn_axis_clear(&spec.axis[0]);
    sq_dyn_axis_clear(&spec.axis[1]);
    return code;
}

static const sq_cli_option options[] = {
    {"vary", 1, 1, "section.key=START:STOP:COUNT, e.g. \"friction pad.beta=0:0.2:41\" (once or twice)"},
    {"simulate", 0, 0, "also simulate every point: classification and limit-cycle amplitude (m)"},
    {NULL, 0, 0, NULL},
};

const sq_cli_command sq_cmd_sweep = {
    "sweep",
    "stability map of a lumped friction model over one or two parameters",
    "CONFIG --vary section.key=START:STOP:COUNT [--vary ...] [--simulate] [--out DIR]",
    "At every grid point: the largest real part of the eigenvalues of steady sliding\n"
    "(1/s), its frequency and the verdict; with --simulate also the classification\n"
    "and the amplitude.  Points run in parallel (--threads N); results do not depend\n"
    "on the thread count.  --out writes sweep.csv and sweep.png (a map for two\n"
    "parameters).",
    options,
    1,
    1,
    run,
};
