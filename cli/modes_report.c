/* modes_report.c: the table and JSON of a list of plate modes (analytic and FD); the library
 * writes their CSV files (sq_plate_write). */
#include <stdio.h>

#include "cli.h"
#include "squeal/sq_core.h"

static cJSON *mode_json(const sq_plate_mode *m)
{
    cJSON *o = cJSON_CreateObject();
    sq_cli_json_number(o, "frequency_hz", m->frequency_hz);
    cJSON_AddNumberToObject(o, "nodal_diameters", m->nodal_diameters);
    cJSON_AddNumberToObject(o, "nodal_circles", m->nodal_circles);
    sq_cli_json_number(o, "lambda2", m->lambda2);
    cJSON_AddNumberToObject(o, "multiplicity", m->multiplicity);
    return o;
}

int sq_cli_report_plate_modes(sq_cli *cli, const char *method, const char *title,
                              const sq_plate_result *modes)
{
    if (cli->json || cli->out_dir) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddStringToObject(doc, "method", method);
        cJSON *list = cJSON_AddArrayToObject(doc, "modes");
        for (size_t i = 0; i < modes->count; i++)
            cJSON_AddItemToArray(list, mode_json(&modes->modes[i]));
        cJSON *rigid = cJSON_AddArrayToObject(doc, "rigid_body_modes");
        for (size_t i = 0; i < modes->rigid_count; i++)
            cJSON_AddItemToArray(rigid, mode_json(&modes->rigid[i]));
        int code = sq_cli_emit_json(cli, doc, "modes.json");
        if (code || cli->json)
            return code;
    }
    if (!sq_cli_human(cli))
        return 0;
    printf("%s\n\n", title);
    printf("%5s %14s %4s %4s %12s %5s\n", "mode", "frequency_hz", "n", "s", "lambda2", "mult");
    for (size_t i = 0; i < modes->count; i++) {
        const sq_plate_mode *m = &modes->modes[i];
        printf("%5zu %14.2f %4d %4d %12.5f %5d\n", i + 1, m->frequency_hz, m->nodal_diameters,
               m->nodal_circles, m->lambda2, m->multiplicity);
    }
    for (size_t i = 0; i < modes->rigid_count; i++)
        printf("rigid-body mode: n = %d (%s), multiplicity %d, 0 Hz\n",
               modes->rigid[i].nodal_diameters,
               modes->rigid[i].nodal_diameters == 0 ? "translation" : "tilt",
               modes->rigid[i].multiplicity);
    printf("\nn = nodal diameters, s = nodal circles; n > 0 modes are double (mult 2).\n");
    return 0;
}
