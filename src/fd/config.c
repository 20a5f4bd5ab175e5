/* config.c: [transient], [load NAME] and [probe NAME] of the respond analysis (keys, units
 * and ranges: docs/fd.md); positions are snapped to the nearest grid node. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"
#include "squeal/sq_core.h"

/* Position of a load or probe: radius + angle_deg, or a node number (1 + j nr + i). */
static void position(sq_config *cfg, const sq_fd_model *m, const char *sec, double *radius,
                     double *angle, size_t *i, size_t *j, long *unknown)
{
    long node = 0;
    long nmax = (long)(m->nr * m->nt);
    int has_node = sq_config_int(cfg, sec, "node", &node, 0, 0, 1, nmax);
    double b = m->disc.inner_radius, a = m->disc.outer_radius, deg = 0;
    if (has_node == 1) {
        *i = (size_t)(node - 1) % m->nr;
        *j = (size_t)(node - 1) / m->nr;
        *radius = m->r[*i];
        *angle = (double)*j * m->dtheta;
        double dummy;
        if (sq_config_real(cfg, sec, "radius", &dummy, SQ_ANY_OR(0, "m")) == 1)
            sq_config_problem(cfg, sec, "radius", "give either node or radius/angle_deg in [%s]",
                              sec);
    } else {
        sq_config_real(cfg, sec, "radius", radius, (sq_real_spec){1, 0, b, a, 0, 0, "m"});
        sq_config_real(cfg, sec, "angle_deg", &deg, SQ_ANY_OR(0, "deg"));
        *angle = fmod(deg, 360.0) * SQ_PI / 180;
        if (*angle < 0)
            *angle += 2 * SQ_PI;
    }
    size_t ii, jj;
    sq_fd_nearest(m, *radius, *angle, &ii, &jj, unknown);
    *i = ii;
    *j = jj;
}

static char *label_dup(sq_ctx *ctx, const char *sec)
{
    const char *l = sq_config_section_label(sec);
    return sq_strdup(ctx, l ? l : sec);
}

static sq_status read_table(sq_ctx *ctx, sq_config *cfg, const char *sec, sq_fd_load *l)
{
    const char *file = NULL;
    if (sq_config_string(cfg, sec, "file", &file, 1, NULL) != 1)
        return SQ_OK;
    char *path = file[0] == '/' ? sq_strdup(ctx, file) : sq_path_join(ctx, sq_config_dir(cfg), file);
    if (!path)
        return SQ_ERR_NOMEM;
    sq_csv csv;
    sq_status st = sq_csv_read(ctx, path, &csv);
    if (st != SQ_OK) {
        sq_config_problem(cfg, sec, "file", "%s", sq_ctx_last_error(ctx));
        free(path);
        return st == SQ_ERR_NOMEM ? st : SQ_OK;
    }
    int ct = sq_csv_column(&csv, "time_s"), cf = sq_csv_column(&csv, "force_n");
    if (ct < 0 || cf < 0 || csv.nrows < 2) {
        sq_config_problem(cfg, sec, "file",
                          "%s: need columns time_s and force_n and at least two rows", path);
    } else {
        l->table_t = sq_calloc(ctx, csv.nrows, sizeof(double));
        l->table_f = sq_calloc(ctx, csv.nrows, sizeof(double));
        if (!l->table_t || !l->table_f) {
            st = SQ_ERR_NOMEM;
        } else {
            l->table_n = csv.nrows;
            for (size_t r = 0; r < csv.nrows; r++) {
                l->table_t[r] = csv.data[r * csv.ncols + (size_t)ct];
                l->table_f[r] = csv.data[r * csv.ncols + (size_t)cf];
                if (!isfinite(l->table_t[r]) || !isfinite(l->table_f[r]) ||
                    (r > 0 && !(l->table_t[r] > l->table_t[r - 1]))) {
                    sq_config_problem(cfg, sec, "file",
                                      "%s:%d: time_s must increase and every cell be a number",
                                      path, csv.line[r]);
                    break;
                }
            }
        }
    }
    sq_csv_free(&csv);
    free(path);
    return st;
}

static sq_status load_one(sq_ctx *ctx, sq_config *cfg, const sq_fd_model *m, const char *sec,
                          sq_fd_load *l)
{
    if (!(l->name = label_dup(ctx, sec)))
        return SQ_ERR_NOMEM;
    position(cfg, m, sec, &l->radius, &l->angle, &l->i, &l->j, &l->unknown);
    int h = SQ_FD_CONSTANT;
    sq_config_choice(cfg, sec, "history", &h, 0, SQ_FD_CONSTANT, sq_fd_history_names);
    l->history = (sq_fd_history)h;
    int table = l->history == SQ_FD_TABLE;
    sq_config_real(cfg, sec, "magnitude", &l->magnitude,
                   (sq_real_spec){!table, 1.0, -INFINITY, INFINITY, 0, 0, table ? "" : "N"});
    sq_config_real(cfg, sec, "start", &l->start, SQ_NONNEGATIVE_OR(0, "s"));
    if (l->history == SQ_FD_HALF_SINE)
        sq_config_real(cfg, sec, "width", &l->width, SQ_POSITIVE("s"));
    if (l->history == SQ_FD_HARMONIC)
        sq_config_real(cfg, sec, "frequency_hz", &l->frequency_hz, SQ_POSITIVE("Hz"));
    if (l->unknown < 0)
        sq_config_problem(cfg, sec, sq_config_line(cfg, sec, "node") ? "node" : "radius",
                          "[%s] snaps to node %zu (r = %g m) on the %s %s edge, where w = 0: the "
                          "load would do nothing; move it inside the plate",
                          sec, sq_fd_node_number(m, l->i, l->j), m->r[l->i],
                          sq_edge_names[l->i == 0 ? m->disc.inner_edge : m->disc.outer_edge],
                          l->i == 0 ? "inner" : "outer");
    return table ? read_table(ctx, cfg, sec, l) : SQ_OK;
}

void sq_fd_respond_config(sq_config *cfg, sq_fd_respond_options *t)
{
    sq_fd_respond_defaults(t);
    sq_config_accept_section(cfg, "transient");
    sq_config_real(cfg, "transient", "duration", &t->duration, SQ_POSITIVE_OR(t->duration, "s"));
    sq_config_real(cfg, "transient", "time_step", &t->time_step,
                   SQ_POSITIVE_OR(t->time_step, "s"));
    int method = (int)t->method;
    sq_config_choice(cfg, "transient", "method", &method, 0, method, sq_fd_method_names);
    t->method = (sq_fd_method)method;
    sq_config_real(cfg, "transient", "damping", &t->damping,
                   SQ_NONNEGATIVE_OR(t->damping, "N s/m^3"));
    long snaps = (long)t->snapshots;
    sq_config_int(cfg, "transient", "snapshots", &snaps, 0, snaps, 0, 1000);
    t->snapshots = (size_t)snaps;
    if (t->time_step > t->duration)
        sq_config_problem(cfg, "transient", "time_step",
                          "time_step = %g s is longer than duration = %g s", t->time_step,
                          t->duration);
}

sq_status sq_fd_problem_load(sq_ctx *ctx, sq_config *cfg, const sq_fd_model *m,
                             sq_fd_problem *out)
{
    memset(out, 0, sizeof *out);
    sq_fd_respond_config(cfg, &out->transient);
    size_t nl = sq_config_count(cfg, "load"), np = sq_config_count(cfg, "probe");
    out->loads = sq_calloc(ctx, nl ? nl : 1, sizeof *out->loads);
    out->probes = sq_calloc(ctx, np ? np : 1, sizeof *out->probes);
    if (!out->loads || !out->probes) {
        sq_fd_problem_free(out);
        return SQ_ERR_NOMEM;
    }
    sq_status st = SQ_OK;
    for (size_t k = 0; k < nl && st == SQ_OK; k++, out->nloads++)
        st = load_one(ctx, cfg, m, sq_config_section(cfg, "load", k), &out->loads[k]);
    for (size_t k = 0; k < np && st == SQ_OK; k++, out->nprobes++) {
        const char *sec = sq_config_section(cfg, "probe", k);
        sq_fd_probe *p = &out->probes[k];
        if (!(p->name = label_dup(ctx, sec)))
            st = SQ_ERR_NOMEM;
        else
            position(cfg, m, sec, &p->radius, &p->angle, &p->i, &p->j, &p->unknown);
    }
    if (st != SQ_OK)
        sq_fd_problem_free(out);
    return st;
}

void sq_fd_problem_free(sq_fd_problem *p)
{
    if (!p)
        return;
    for (size_t k = 0; k < p->nloads; k++) {
        free(p->loads[k].name);
        free(p->loads[k].table_t);
        free(p->loads[k].table_f);
    }
    for (size_t k = 0; k < p->nprobes; k++)
        free(p->probes[k].name);
    free(p->loads);
    free(p->probes);
    memset(p, 0, sizeof *p);
}
