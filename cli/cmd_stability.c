/* cmd_stability.c: "squeal stability": steady-sliding equilibrium of a lumped friction
 * model, eigenvalues of its linearisation and the verdict. */
#include <math.h>
#include <stdio.h>

#include "dyn_cli.h"

static int report(sq_cli *cli, const sq_dyn_model *m, const sq_dyn_stability_result *r)
{
    if (cli->json) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddBoolToObject(doc, "stable", r->stable);
        cJSON_AddBoolToObject(doc, "marginal", r->marginal);
        sq_cli_json_number(doc, "max_real", r->max_real);
        cJSON *eq = cJSON_AddObjectToObject(doc, "equilibrium");
        for (size_t j = 0; j < r->ndof; j++)
            sq_cli_json_number(eq, m->dofs[j].name, r->x_eq[j]);
        cJSON *nl = cJSON_AddObjectToObject(doc, "normal_load");
        for (size_t c = 0; c < r->ncontact; c++)
            sq_cli_json_number(nl, m->frictions[c].name, r->normal_eq[c]);
        cJSON *ev = cJSON_AddArrayToObject(doc, "eigenvalues");
        for (size_t k = 0; k < r->neig; k++) {
            cJSON *e = cJSON_CreateObject();
            sq_cli_json_number(e, "real", r->eig[k].real);
            sq_cli_json_number(e, "imag", r->eig[k].imag);
            sq_cli_json_number(e, "frequency_hz", r->eig[k].frequency_hz);
            sq_cli_json_number(e, "damping_ratio", r->eig[k].damping_ratio);
            cJSON_AddItemToArray(ev, e);
        }
        return sq_cli_print_json(cli, doc);
    }
    if (!sq_cli_human(cli))
        return 0;
    printf("Steady-sliding equilibrium\n");
    for (size_t j = 0; j < r->ndof; j++)
        printf("  %-12s %16.8g m\n", m->dofs[j].name, r->x_eq[j]);
    for (size_t c = 0; c < r->ncontact; c++)
        printf("  N(%s) %16.8g N\n", m->frictions[c].name, r->normal_eq[c]);
    printf("Eigenvalues s = sigma + i omega of the sliding equations (one per conjugate pair)\n");
    printf("%16s %16s %14s %14s\n", "real_1_s", "imag_rad_s", "frequency_hz", "damping_ratio");
    for (size_t k = 0; k < r->neig; k++)
        printf("%16.8g %16.8g %14.6g %14.6g\n", r->eig[k].real, r->eig[k].imag,
               r->eig[k].frequency_hz, r->eig[k].damping_ratio);
    printf("verdict: %s (largest real part %.6g 1/s)\n",
           r->marginal ? "marginal" : r->stable ? "stable" : "unstable", r->max_real);
    return 0;
}

static int stability(sq_cli *cli, const sq_dyn_model *m)
{
    sq_dyn_stability_result r;
    sq_status s = sq_dyn_stability_run(cli->ctx, m, NULL, &r);
    int code = s == SQ_OK ? report(cli, m, &r) : sq_cli_fail(cli, s);
    sq_dyn_stability_result_free(&r);
    return code;
}

static int run(sq_cli *cli) { return sq_cli_dyn_run(cli, stability); }

static const sq_cli_option options[] = {{NULL, 0, 0, NULL}};

const sq_cli_command sq_cmd_stability = {
    "stability",
    "linear stability of steady sliding of a lumped friction model",
    "CONFIG [--json]",
    "Solves the steady-sliding equilibrium (every contact slipping at its speed, all\n"
    "velocities zero), linearises the sliding equations there and prints the\n"
    "eigenvalues s = sigma + i omega with frequency (Hz) and damping ratio -sigma/|s|.\n"
    "Unstable when some sigma > 0.  Refuses (exit 2) a model whose unsupported dofs\n"
    "carry a net force: it has no equilibrium.",
    options,
    1,
    1,
    run,
};
