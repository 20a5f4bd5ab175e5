/* cmd_fit.c: "squeal fit": the equivalent plate (thickness or Young's modulus) whose exact
 * frequencies best match measured ones, with the deviation table of each pair. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "squeal/sq_core.h"

static int report(sq_cli *cli, const sq_plate_fit_result *r)
{
    int thickness = r->parameter == SQ_PLATE_FIT_THICKNESS;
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
            const sq_plate_fit_pair *p = &r->pairs[i];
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
        const sq_plate_fit_pair *p = &r->pairs[i];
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
    int which = -1;
    for (int k = 0; param && sq_plate_fit_parameter_names[k]; k++)
        if (strcmp(param, sq_plate_fit_parameter_names[k]) == 0)
            which = k;
    if (param && which < 0)
        return sq_cli_usage_error(cli, "--parameter %s: accepted: thickness | youngs_modulus", param);
    int code = sq_cli_load_config(cli, cli->args[0]);
    if (code)
        return code;
    sq_disc disc;
    sq_plate_fit_options opt;
    sq_disc_load(cli->cfg, &disc);
    sq_plate_fit_config(cli->cfg, &opt);
    sq_plate_options modes; /* the [modes] of a file shared with "modes" is checked, not used */
    sq_plate_config(cli->cfg, &modes);
    if ((code = sq_cli_finish_config(cli)))
        return code;
    if (param)
        opt.parameter = (sq_plate_fit_parameter)which;
    sq_plate_measured *meas;
    size_t n;
    sq_status s = sq_plate_measured_load(cli->ctx, measured, &meas, &n);
    if (s != SQ_OK)
        return sq_cli_fail(cli, s);
    sq_plate_fit_result r;
    s = sq_plate_fit_run(cli->ctx, &disc, &opt, meas, n, measured, &r);
    free(meas);
    if (s == SQ_OK && cli->out_dir)
        s = sq_plate_fit_write(cli->ctx, cli->out_dir, &r);
    code = s == SQ_OK ? report(cli, &r) : sq_cli_fail(cli, s);
    sq_plate_fit_result_free(&r);
    return code;
}

static const sq_cli_option options[] = {
    {"measured", 1, 0, "CSV of measured frequencies: frequency_hz[,nodal_diameters,nodal_circles]"},
    {"parameter", 1, 0, "thickness (default) | youngs_modulus; overrides [fit] parameter"},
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
