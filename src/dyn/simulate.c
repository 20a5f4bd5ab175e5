/* simulate.c: the simulation entry point: compile the model, run the chosen integrator,
 * analyse the long-time part; result storage shared by both integrators. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_impl.h"

const char *sq_dyn_class_name(sq_dyn_class c)
{
    static const char *const names[] = {"steady_sliding", "limit_cycle", "divergent", "unsettled"};
    return (unsigned)c < 4 ? names[c] : "unknown";
}

const char *sq_dyn_mode_name(sq_dyn_contact_mode m)
{
    static const char *const names[] = {"slip", "stick", "separated"};
    return (unsigned)m < 3 ? names[m] : "unknown";
}

void sq_dyn_simulate_defaults(sq_dyn_simulate_options *opt)
{
    *opt = (sq_dyn_simulate_options){.analyse = 1, .keep_history = 1, .spectrum = 1};
}

void sq_dyn_simulate_result_free(sq_dyn_simulate_result *r)
{
    if (!r)
        return;
    SQ_FREE_ALL(r->t, r->x, r->v, r->normal, r->mode, r->events, r->amplitude, r->offset, r->freq,
                r->spectrum);
    memset(r, 0, sizeof *r);
}

sq_status dyn_result_alloc(sq_ctx *ctx, sq_dyn_simulate_result *r, size_t ndof, size_t nc, size_t nt)
{
    r->ndof = ndof;
    r->ncontact = nc;
    r->nt = nt;
    r->t = sq_calloc(ctx, nt, sizeof *r->t);
    r->x = sq_calloc(ctx, nt * ndof, sizeof *r->x);
    r->v = sq_calloc(ctx, nt * ndof, sizeof *r->v);
    r->normal = sq_calloc(ctx, nt * nc + 1, sizeof *r->normal);
    r->mode = sq_calloc(ctx, nt * nc + 1, 1);
    r->amplitude = sq_calloc(ctx, ndof, sizeof *r->amplitude);
    r->offset = sq_calloc(ctx, ndof, sizeof *r->offset);
    if (!r->t || !r->x || !r->v || !r->normal || !r->mode || !r->amplitude || !r->offset)
        return SQ_ERR_NOMEM;
    r->period_s = r->dominant_frequency_hz = NAN;
    return SQ_OK;
}

void dyn_record(const dyn_sys *S, sq_dyn_simulate_result *r, size_t k, double t, const double *y,
                const unsigned char *mode)
{
    const size_t n = r->ndof, nc = r->ncontact;
    r->t[k] = t;
    memcpy(r->x + k * n, y, n * sizeof *y);
    memcpy(r->v + k * n, y + n + 1, n * sizeof *y);
    for (size_t i = 0; i < nc; i++) {
        r->normal[k * nc + i] = dyn_normal(S, (int)i, y);
        r->mode[k * nc + i] = mode[i];
    }
}

sq_status dyn_add_event(sq_ctx *ctx, sq_dyn_simulate_result *r, double t, int contact, int from, int to,
                        double x_slider)
{
    if (r->nevent >= 16 && (r->nevent & (r->nevent - 1)) == 0) { /* grow at powers of two */
        sq_dyn_event *e = sq_calloc(ctx, 2 * r->nevent, sizeof *e);
        if (!e)
            return sq_error(ctx, SQ_ERR_NOMEM, "out of memory recording events");
        memcpy(e, r->events, r->nevent * sizeof *e);
        free(r->events);
        r->events = e;
    } else if (!r->events && !(r->events = sq_calloc(ctx, 16, sizeof *r->events))) {
        return sq_error(ctx, SQ_ERR_NOMEM, "out of memory recording events");
    }
    r->events[r->nevent++] = (sq_dyn_event){t, contact, (sq_dyn_contact_mode)from,
                                            (sq_dyn_contact_mode)to, x_slider};
    return SQ_OK;
}

sq_status sq_dyn_simulate_run(sq_ctx *ctx, const sq_dyn_model *m,
                              const sq_dyn_simulate_options *opt, sq_dyn_simulate_result *r)
{
    memset(r, 0, sizeof *r);
    sq_dyn_simulate_options o;
    if (opt)
        o = *opt;
    else
        sq_dyn_simulate_defaults(&o);
    if (!isfinite(m->duration))
        return sq_error(ctx, SQ_ERR_INPUT,
                        "%s: no [simulate] section: give [simulate] duration (s) to simulate",
                        "model");
    sq_status st = sq_dyn_check(ctx, m);
    if (st != SQ_OK)
        return st;
    dyn_sys S;
    if ((st = dyn_sys_build(ctx, m, &S)) != SQ_OK)
        return st;
    size_t nt = (size_t)dyn_steps(m->duration, m->time_step) + 1; /* bounded by sq_dyn_check */
    if ((st = dyn_result_alloc(ctx, r, m->ndof, m->nfriction, nt)) != SQ_OK)
        goto fail;
    char names[256];
    size_t nuns = 0;
    if ((st = sq_dyn_unsupported(ctx, m, names, sizeof names, &nuns)) != SQ_OK)
        goto fail;
    r->unsupported = nuns > 0;
    if (r->unsupported)
        sq_log(ctx, SQ_LOG_WARNING,
               "dof(s) %s have no spring to ground and carry a net force: they drift for ever "
               "(the thesis's eqs. 4.6 and 4.8); give them ground springs for a steady state",
               names);
    st = m->method == SQ_DYN_RK4 ? dyn_run_rk4(ctx, &S, m, r) : dyn_run_cvode(ctx, &S, m, r);
    if (st != SQ_OK)
        goto fail;
    if (o.analyse && (st = dyn_analyse(ctx, m, r, o.spectrum)) != SQ_OK)
        goto fail;
    if (!o.keep_history) {
        free(r->x);
        free(r->v);
        free(r->normal);
        free(r->mode);
        r->x = r->v = r->normal = NULL;
        r->mode = NULL;
    }
    dyn_sys_free(&S);
    return SQ_OK;
fail:
    dyn_sys_free(&S);
    sq_dyn_simulate_result_free(r);
    return st;
}
