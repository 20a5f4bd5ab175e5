/* cmd_frf.c: "squeal frf": FRFs (H1/H2) and coherence from a hammer-test recording, averaged
 * over its impacts; writes UFF 58, CSV and magnitude/phase/coherence plots. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "squeal/sq_ema.h"
#include "squeal/sq_core.h"

/* [frf] keys into options; input file name into *input. */
static void load_options(sq_config *cfg, sq_ema_frf_options *o, const char **input,
                         const char *def_input)
{
    const char *sec = "frf";
    sq_config_accept_section(cfg, sec);
    sq_config_string(cfg, sec, "input", input, def_input == NULL, def_input);
    sq_config_real(cfg, sec, "trigger", &o->trigger, (sq_real_spec){0, 0.1, 0, 1, 1, 1, ""});
    sq_config_real(cfg, sec, "pretrigger_s", &o->pretrigger_s, SQ_NONNEGATIVE_OR(0.005, "s"));
    sq_config_real(cfg, sec, "block_s", &o->block_s, SQ_NONNEGATIVE_OR(0, "s"));
    sq_config_real(cfg, sec, "force_window_s", &o->force_window_s, SQ_NONNEGATIVE_OR(0, "s"));
    sq_config_real(cfg, sec, "exp_tau_s", &o->exp_tau_s, SQ_NONNEGATIVE_OR(0, "s"));
    sq_config_real(cfg, sec, "double_hit_s", &o->double_hit_s, SQ_NONNEGATIVE_OR(0.01, "s"));
    sq_config_real(cfg, sec, "double_hit_level", &o->double_hit_level,
                   (sq_real_spec){0, 0.05, 0, 1, 1, 1, ""});
    sq_config_real(cfg, sec, "overload", &o->overload, (sq_real_spec){0, 0.999, 0, 1, 1, 0, ""});
    long ns = o->overload_samples;
    sq_config_int(cfg, sec, "overload_samples", &ns, 0, 3, 1, 1000);
    o->overload_samples = (int)ns;
    sq_config_real(cfg, sec, "force_range_n", &o->force_range_n, SQ_NONNEGATIVE_OR(0, "N"));
    sq_config_real(cfg, sec, "fmax_hz", &o->fmax, SQ_NONNEGATIVE_OR(0, "Hz"));
    static const char *const est[] = {"h1", "h2", NULL};
    int e = 0;
    sq_config_choice(cfg, sec, "estimator", &e, 0, 0, est);
    o->estimator = (sq_ema_estimator)e;
}

static void set_function(sq_uff_function *fn, const sq_ema_frf_result *r, size_t c,
                         const char *name, int coherence)
{
    sq_uff_function_init(fn);
    fn->func_type = coherence ? SQ_UFF_COHERENCE : SQ_UFF_FRF;
    fn->is_complex = !coherence;
    fn->resp_node = r->frf.resp_node[c];
    fn->resp_dir = r->frf.resp_dir[c];
    fn->ref_node = 0;
    fn->ref_dir = 3;
    snprintf(fn->id[0], sizeof fn->id[0], "%s %s", coherence ? "coherence" : "FRF", name);
    snprintf(fn->id[1], sizeof fn->id[1], "squeal frf, %zu impacts averaged", r->nused);
    if (r->frf.exp_tau > 0)
        snprintf(fn->id[3], sizeof fn->id[3], "exponential window tau_s=%.9g", r->frf.exp_tau);
    fn->x0 = r->frf.freq[0];
    fn->dx = r->frf.freq[1] - r->frf.freq[0];
    fn->axis[0] = (sq_uff_axis){18, 0, 0, 0, "Frequency", "Hz"};
    static const int num[] = {8, 11, 12};
    fn->axis[1] = (sq_uff_axis){coherence ? 0 : num[r->frf.quantity], 0, 0, 0, "Response", "SI"};
    fn->axis[2] = (sq_uff_axis){coherence ? 0 : 13, 0, 0, 0, "Force", "N"};
}

static int write_outputs(sq_cli *cli, const sq_ema_frf_result *r, const sq_ema_hammer *rec,
                         const char *est)
{
    sq_ctx *ctx = cli->ctx;
    size_t nc = r->frf.nch, nf = r->frf.nf;
    sq_uff_file u = {0};
    u.nfunctions = 2 * nc;
    u.functions = calloc(2 * nc, sizeof *u.functions);
    size_t ncol = 1 + 5 * nc;
    double *d = calloc(nf * ncol, sizeof *d);
    char **hdr = calloc(ncol, sizeof *hdr);
    sq_status st = (!u.functions || !d || !hdr) ? SQ_ERR_NOMEM : SQ_OK;
    for (size_t c = 0; !st && c < nc; c++)
        for (int coh = 0; coh < 2; coh++) {
            sq_uff_function *fn = &u.functions[2 * c + (size_t)coh];
            set_function(fn, r, c, rec->resp_names[c], coh);
            if ((st = sq_uff_function_alloc(ctx, fn, nf)))
                break;
            for (size_t k = 0; k < nf; k++) {
                fn->x[k] = r->frf.freq[k];
                fn->y[k] = coh ? r->coherence[c * nf + k] : r->frf.h[c * nf + k];
            }
        }
    static const char *const part[] = {"per_n_re", "per_n_im", "per_n_mag", "phase_deg", "coherence"};
    if (!st && !(hdr[0] = strdup("frequency_hz")))
        st = SQ_ERR_NOMEM;
    for (size_t c = 0; !st && c < nc; c++)
        for (int j = 0; j < 5; j++) {
            size_t len = strlen(rec->resp_names[c]) + 16;
            char *h = malloc(len);
            if (!h) {
                st = SQ_ERR_NOMEM;
                break;
            }
            snprintf(h, len, "%s_%s", rec->resp_names[c], part[j]);
            hdr[1 + 5 * c + (size_t)j] = h;
        }
    for (size_t k = 0; !st && k < nf; k++) {
        double *row = d + k * ncol;
        row[0] = r->frf.freq[k];
        for (size_t c = 0; c < nc; c++) {
            double complex h = r->frf.h[c * nf + k];
            double v[5] = {creal(h), cimag(h), cabs(h), carg(h) * 180 / SQ_PI,
                           r->coherence[c * nf + k]};
            memcpy(row + 1 + 5 * c, v, sizeof v);
        }
    }
    char comment[160];
    snprintf(comment, sizeof comment, "squeal frf: %s estimate, %zu of %zu impacts, block %zu "
             "samples%s", est, r->nused, r->nimpacts, r->block,
             r->frf.exp_tau > 0 ? ", exponential window (see exp_tau in the UFF)" : "");
    char *path = NULL;
    if (!st && (path = sq_cli_out_path(cli, "frf.csv"))) {
        sq_table t = {nf, ncol, (const char *const *)hdr, d};
        st = sq_csv_write(ctx, path, &t, comment);
    } else if (!st) {
        st = SQ_ERR_IO;
    }
    free(path);
    path = st ? NULL : sq_cli_out_path(cli, "frf.uff");
    if (!st)
        st = path ? sq_uff_write(ctx, path, &u, 0) : SQ_ERR_IO;
    free(path);
    path = st ? NULL : sq_cli_out_path(cli, "frf");
    if (!st)
        st = path ? sq_ema_plot_frf(ctx, path, &r->frf, r->coherence) : SQ_ERR_IO;
    free(path);
    /* impacts.csv */
    static const char *const ih[] = {"time_s", "peak_n", "double_hit", "overload", "used"};
    double *id = calloc(5 * r->nimpacts + 1, sizeof *id);
    if (!st && !id)
        st = SQ_ERR_NOMEM;
    for (size_t i = 0; !st && i < r->nimpacts; i++) {
        const sq_ema_impact *p = &r->impacts[i];
        double v[5] = {p->time_s, p->peak_n, p->double_hit, p->overload, p->used};
        memcpy(id + 5 * i, v, sizeof v);
    }
    path = st ? NULL : sq_cli_out_path(cli, "impacts.csv");
    if (!st) {
        sq_table t = {r->nimpacts, 5, ih, id};
        st = path ? sq_csv_write(ctx, path, &t, "impacts found in the force signal") : SQ_ERR_IO;
    }
    free(path);
    free(id);
    for (size_t j = 0; hdr && j < ncol; j++)
        free(hdr[j]);
    free(hdr);
    free(d);
    sq_uff_file_free(&u);
    return sq_cli_fail(cli, st);
}

static int run(sq_cli *cli)
{
    const char *arg = cli->args[0];
    size_t len = strlen(arg);
    int csv = len > 4 && strcmp(arg + len - 4, ".csv") == 0;
    int code;
    if (csv) {
        cli->cfg = sq_config_create_empty(cli->ctx, "--set");
        if (!cli->cfg)
            return sq_cli_fail(cli, SQ_ERR_NOMEM);
        for (int i = 0; i < cli->nsets; i++) {
            sq_status s = sq_config_set(cli->ctx, cli->cfg, cli->sets[i]);
            if (s)
                return sq_cli_fail(cli, s);
        }
    } else if ((code = sq_cli_load_config(cli, arg))) {
        return code;
    }
    sq_ema_frf_options opt;
    sq_ema_frf_defaults(&opt);
    const char *input = NULL;
    load_options(cli->cfg, &opt, &input, csv ? arg : NULL);
    if ((code = sq_cli_finish_config(cli)))
        return code;
    char *in = (!csv && input[0] != '/') ? sq_path_join(cli->ctx, sq_config_dir(cli->cfg), input) : strdup(input);
    if (!in)
        return sq_cli_fail(cli, SQ_ERR_NOMEM);
    sq_ema_hammer rec;
    sq_ema_frf_result r;
    sq_status st = sq_ema_hammer_read(cli->ctx, in, &rec);
    free(in);
    if (st)
        return sq_cli_fail(cli, st);
    st = sq_ema_frf_estimate(cli->ctx, &rec, &opt, &r);
    if (st) {
        sq_ema_hammer_free(&rec);
        return sq_cli_fail(cli, st);
    }
    code = cli->out_dir ? write_outputs(cli, &r, &rec, opt.estimator ? "H2" : "H1") : 0;
    if (!code && cli->json) {
        cJSON *doc = cJSON_CreateObject();
        cJSON_AddStringToObject(doc, "estimator", opt.estimator == SQ_EMA_H2 ? "H2" : "H1");
        sq_cli_json_number(doc, "block_samples", (double)r.block);
        sq_cli_json_number(doc, "frequency_step_hz", r.frf.freq[1] - r.frf.freq[0]);
        sq_cli_json_number(doc, "exp_window_tau_s", opt.exp_tau_s);
        cJSON *imp = cJSON_AddArrayToObject(doc, "impacts");
        for (size_t i = 0; i < r.nimpacts; i++) {
            cJSON *o = cJSON_CreateObject();
            sq_cli_json_number(o, "time_s", r.impacts[i].time_s);
            sq_cli_json_number(o, "peak_n", r.impacts[i].peak_n);
            cJSON_AddBoolToObject(o, "double_hit", r.impacts[i].double_hit);
            cJSON_AddBoolToObject(o, "overload", r.impacts[i].overload);
            cJSON_AddBoolToObject(o, "used", r.impacts[i].used);
            cJSON_AddItemToArray(imp, o);
        }
        code = sq_cli_print_json(cli, doc);
    } else if (!code && sq_cli_human(cli)) {
        printf("%zu impacts, %zu averaged; block %zu samples (df = %.4g Hz); %s\n\n", r.nimpacts,
               r.nused, r.block, r.frf.freq[1] - r.frf.freq[0], opt.estimator ? "H2" : "H1");
        printf("%5s %10s %10s %s\n", "hit", "time_s", "peak_n", "status");
        for (size_t i = 0; i < r.nimpacts; i++)
            printf("%5zu %10.4f %10.4g %s\n", i + 1, r.impacts[i].time_s, r.impacts[i].peak_n,
                   r.impacts[i].used         ? "used"
                   : r.impacts[i].double_hit ? "rejected: double hit"
                   : r.impacts[i].overload   ? "rejected: overload"
                                             : "skipped: block past the record end");
    }
    sq_ema_frf_result_free(&r);
    sq_ema_hammer_free(&rec);
    return code;
}

static const sq_cli_option options[] = {{NULL, 0, 0, NULL}};

const sq_cli_command sq_cmd_frf = {
    "frf",
    "FRFs (H1/H2) and coherence from hammer-test time data, averaged over impacts",
    "CONFIG.ini|DATA.csv [--set frf.KEY=VALUE] [--json] [--out DIR]",
    "DATA.csv holds time_s, force_n and one column per response (the unit suffix _m, _m_s,\n"
    "_m_s2 decides receptance, mobility or accelerance).  Impacts are found where the force\n"
    "crosses frf.trigger of its maximum; double hits and clipped channels are rejected.  The\n"
    "[frf] keys (input, trigger, pretrigger_s, block_s, force_window_s, exp_tau_s,\n"
    "double_hit_s, double_hit_level, overload, overload_samples, force_range_n, fmax_hz,\n"
    "estimator = h1|h2) are documented in docs/ema.md.  --out writes frf.uff (58), frf.csv,\n"
    "impacts.csv and frf_magnitude.png, frf_phase.png, frf_coherence.png.",
    options,
    1,
    1,
    run,
};
