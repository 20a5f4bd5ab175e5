/* cmd_fit.c: "squeal fit": the equivalent plate (thickness or Young's modulus) whose exact
 * frequencies best match measured ones, with the deviation table of each pair. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "squeal/sq_core.h"

static int write_pairs_csv(sq_cli *cli, const sq_fit_result *r)
{
    char *path = sq_cli_out_path(cli, "fit.csv");
    if (!path)
        return sq_cli_fail(cli, SQ_ERR_IO);
    static const char *const header[] = {"measured_hz", "model_hz", "nodal_diameters",
                                         "nodal_circles", "deviation_percent"};
    double *data = calloc(r->npairs * 5 + 1, sizeof *data);
    if (!data) {
        free(path);
        return sq_cli_fail(cli, SQ_ERR_NOMEM);
    }
    for (size_t i = 0; i < r->npairs; i++) {
        const sq_fit_pair *p = &r->pairs[i];
        double row[5] = {p->measured_hz, p->model.frequency_hz, p->model.nodal_diameters,
                         p->model.nodal_circles, p->deviation_percent};
        memcpy(data + 5 * i, row, sizeof row);
    }
    char comment[160];
    snprintf(comment, sizeof comment, "equivalent plate: %s = %.8g %s; rms deviation %.4f %%",
             r->parameter == SQ_FIT_THICKNESS ? "thickness" : "youngs_modulus", r->fitted_value,
             r->parameter == SQ_FIT_THICKNESS ? "m" : "Pa", r->rms_percent);
    sq_table t = {r->npairs, 5, header, data};
    sq_status s = sq_csv_write(cli->ctx, path, &t, comment);
    free(data);
    free(path);
    return sq_cli_fail(cli, s);
}

static int report(sq_cli *cli, const sq_fit_result *r)
{
    int thickness = r->parameter == SQ_FIT_THICKNESS;
    if (cli->json || cli->out_dir) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddStringToObject(doc, "parameter", thickness ? "thickness" : "youngs_modulus");
        sq_cli_json_number(doc, thickness ? "thickness_m" : "youngs_modulus_pa", r->fitted_value);
        sq_cli_json_number(doc, thickness ? "initial_thickness_m" : "initial_youngs_modulus_pa",
                           r->initial_value);
        cJSON_AddStringToObject(doc, "pairing", r->labelled ? "labels" : "best_order_preserving");
        sq_cli_json_number(doc, "rms_deviation_percent", r->rms_percent);
        sq_cli_json_number(doc, "objective", r->objective);
        cJSON *pairs = cJSON_AddArrayToObject(doc, "pairs");
        for (size_t i = 0; i < r->npairs; i++) {
            const sq_fit_pair *p = &r->pairs[i];
            cJSON *o = cJSON_CreateObject();
            sq_cli_json_number(o, "measured_hz", p->measured_hz);
            sq_cli_json_number(o, "model_hz", p->model.frequency_hz);
            cJSON_AddNumberToObject(o, "nodal_diameters", p->model.nodal_diameters);
            cJSON_AddNumberToObject(o, "nodal_circles", p->model.nodal_circles);
            sq_cli_json_number(o, "deviation_percent", p->deviation_percent);
            cJSON_AddItemToArray(pairs, o);
        }
        int code = sq_cli_emit_json(cli, doc, "fit.json");
        if (code || cli->json)
            return code;
    }
    if (!sq_cli_human(cli))
        return 0;
    printf("Equivalent plate fitted to %zu measured frequencies (%s pairing)\n", r->npairs,
           r->labelled ? "labelled" : "best order-preserving");
    if (thickness)
        printf("thickness: %.6g m (was %.6g m)\n\n", r->fitted_value, r->initial_value);
    else
        printf("youngs_modulus: %.6g Pa (was %.6g Pa)\n\n", r->fitted_value, r->initial_value);
    printf("%5s %12s %12s %4s %4s %12s\n", "pair", "measured_hz", "model_hz", "n", "s",
           "deviation_%");
    for (size_t i = 0; i < r->npairs; i++) {
        const sq_fit_pair *p = &r->pairs[i];
        printf("%5zu %12.1f %12.1f %4d %4d %+12.2f\n", i + 1, p->measured_hz, p->model.frequency_hz,
               p->model.nodal_diameters, p->model.nodal_circles, p->deviation_percent);
    }
    printf("\nrms deviation: %.2f %%\n", r->rms_percent);
    return 0;
}

static int run(sq_cli *cli)
{
    const char *measured = sq_cli_opt(cli, "measured");
    if (!measured)
        return sq_cli_usage_error(cli, "--measured FILE is required (CSV: frequency_hz[,nodal_diameters,nodal_circles])");
    const char *param = sq_cli_opt(cli, "parameter");
    sq_fit_parameter which = SQ_FIT_THICKNESS;
    if (param && strcmp(param, "youngs_modulus") == 0)
        which = SQ_FIT_YOUNGS_MODULUS;
    else if (param && strcmp(param, "thickness") != 0)
        return sq_cli_usage_error(cli, "--parameter %s: accepted: thickness | youngs_modulus", param);
    int code = sq_cli_load_config(cli, cli->args[0]);
    if (code)
        return code;
    sq_disc disc;
    sq_disc_load(cli->cfg, &disc);
    if ((code = sq_cli_finish_config(cli)))
        return code;
    sq_measured_mode *meas;
    size_t n;
    sq_status s = sq_measured_load(cli->ctx, measured, &meas, &n);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    sq_fit_result r;
    s = sq_plate_fit(cli->ctx, &disc, which, meas, n, measured, &r);
    free(meas);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    code = cli->out_dir ? write_pairs_csv(cli, &r) : 0;
    if (!code)
        code = report(cli, &r);
    sq_fit_result_free(&r);
    return code;
}

static const sq_cli_option options[] = {
    {"measured", 1, 0, "CSV of measured frequencies: frequency_hz[,nodal_diameters,nodal_circles]"},
    {"parameter", 1, 0, "thickness (default) | youngs_modulus"},
    {NULL, 0, 0, NULL},
};

const sq_cli_command sq_cmd_fit = {
    "fit",
    "equivalent plate fitted to measured natural frequencies",
    "CONFIG --measured FILE [--parameter thickness|youngs_modulus] [--json] [--out DIR]",
    "Minimises sum (ln f_model - ln f_measured)^2 over the parameter.  With labels each\n"
    "measured frequency pairs with that mode; without, the order-preserving assignment of\n"
    "least misfit is found and reported.  --out writes fit.csv.",
    options,
    1,
    1,
    run,
};
