/* rk4.c: the fixed-step classical Runge-Kutta scheme (Hairer, Norsett & Wanner, Solving
 * ODEs I, sec. II.1; the thesis's eq. 4.13 with its stage typos corrected), with the
 * contacts' stick/slip/separation modes switched at step boundaries. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_impl.h"

/* dy = f(t, y) in the layout of dyn_impl.h. */
static inline int deriv(dyn_sys *S, double t, const double *y, const unsigned char *mode,
                        const signed char *dir, double *dy)
{
    const int n1 = S->n + 1;
    memcpy(dy, y + n1, (size_t)n1 * sizeof *dy);
    return dyn_accel(S, t, y, mode, dir, dy + n1);
}

/* Mode changes at the start of a step, decided from k1 = f(t, y) (already evaluated, so
 * the check costs no extra evaluation).  Returns 1 when a mode changed. */
static int switch_modes(sq_ctx *ctx, dyn_sys *S, double t, double *y, unsigned char *mode,
                        signed char *dir, double *a, sq_dyn_result *r, int *fail)
{
    int changed = 0;
    for (int i = 0; i < S->nc; i++) {
        const dyn_contact *c = &S->c[i];
        const double N = S->N[i];
        int trigger;
        if (mode[i] == SQ_DYN_SLIP)
            trigger = !(N > 0) || dyn_vr(S, i, y) * dir[i] <= 0;
        else if (mode[i] == SQ_DYN_STICK)
            trigger = !(N > 0) || fabs(S->lambda[i]) > c->mu_s * N;
        else
            trigger = N > 0;
        if (!trigger)
            continue;
        int from = mode[i];
        mode[i] = (unsigned char)dyn_transition(S, t, y, mode, dir, i, a);
        if (mode[i] != from) {
            changed = 1;
            if (r && dyn_add_event(ctx, r, t, i, from, mode[i], y[c->s]) != SQ_OK)
                *fail = 1;
        } else if (mode[i] == SQ_DYN_SLIP) {
            changed = 1; /* reversed direction */
        }
    }
    return changed;
}

static sq_status rk4_loop(sq_ctx *ctx, dyn_sys *S, double *y, double h, size_t nsteps,
                          sq_dyn_result *r)
{
    const int n1 = S->n + 1, ny = 2 * n1;
    double *w = sq_calloc(ctx, (size_t)ny * 6 + 1, sizeof *w);
    unsigned char *mode = sq_calloc(ctx, (size_t)S->nc + 1, 1);
    signed char *dir = sq_calloc(ctx, (size_t)S->nc + 1, 1);
    sq_status st = SQ_OK;
    if (!w || !mode || !dir) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    double *k1 = w, *k2 = w + ny, *k3 = w + 2 * ny, *k4 = w + 3 * ny, *tmp = w + 4 * ny;
    double *a = w + 5 * ny;
    dyn_initial_modes(S, 0, y, mode, dir, a);
    if (r)
        dyn_record(S, r, 0, 0, y, mode);
    int fail = 0;
    for (size_t k = 0; k < nsteps; k++) {
        const double t = (double)k * h;
        int bad = deriv(S, t, y, mode, dir, k1);
        if (S->nc && switch_modes(ctx, S, t, y, mode, dir, a, r, &fail))
            bad |= deriv(S, t, y, mode, dir, k1);
        for (int i = 0; i < ny; i++)
            tmp[i] = y[i] + 0.5 * h * k1[i];
        bad |= deriv(S, t + 0.5 * h, tmp, mode, dir, k2);
        for (int i = 0; i < ny; i++)
            tmp[i] = y[i] + 0.5 * h * k2[i];
        bad |= deriv(S, t + 0.5 * h, tmp, mode, dir, k3);
        for (int i = 0; i < ny; i++)
            tmp[i] = y[i] + h * k3[i];
        bad |= deriv(S, t + h, tmp, mode, dir, k4);
        for (int i = 0; i < ny; i++)
            y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        if (bad || fail) {
            st = fail ? SQ_ERR_NOMEM
                      : sq_error(ctx, SQ_ERR_SINGULAR, "stuck contacts form a singular constraint at t = %g s", t);
            goto done;
        }
        if ((k & 63) == 63 || r) {
            double big = 0;
            for (int i = 0; i < ny; i++)
                big = fmax(big, fabs(y[i]));
            if (!(big < DYN_BLOWUP)) {
                if (!r) {
                    st = sq_error(ctx, SQ_ERR_UNSTABLE, "the state left %g at t = %g s",
                                  DYN_BLOWUP, t + h);
                    goto done;
                }
                r->nt = k + 1;
                r->stopped = 1;
                goto done;
            }
        }
        if (r)
            dyn_record(S, r, k + 1, t + h, y, mode);
    }
done:
    free(w);
    free(mode);
    free(dir);
    return st;
}

sq_status dyn_run_rk4(sq_ctx *ctx, dyn_sys *S, const sq_dyn_model *m, sq_dyn_result *r)
{
    const int n1 = S->n + 1;
    double *y = sq_calloc(ctx, 2 * (size_t)n1, sizeof *y);
    if (!y)
        return SQ_ERR_NOMEM;
    memcpy(y, m->x0, m->ndof * sizeof *y);
    memcpy(y + n1, m->v0, m->ndof * sizeof *y);
    sq_status st = rk4_loop(ctx, S, y, m->time_step, r->nt - 1, r);
    r->steps = r->nt - 1;
    free(y);
    return st;
}

sq_status sq_dyn_rk4_run(sq_ctx *ctx, const sq_dyn_model *m, double *x, double *v, double h,
                         size_t nsteps)
{
    dyn_sys S;
    sq_status st = dyn_sys_build(ctx, m, &S);
    if (st != SQ_OK)
        return st;
    const int n1 = S.n + 1;
    double *y = sq_calloc(ctx, 2 * (size_t)n1, sizeof *y);
    if (!y) {
        dyn_sys_free(&S);
        return SQ_ERR_NOMEM;
    }
    memcpy(y, x, m->ndof * sizeof *y);
    memcpy(y + n1, v, m->ndof * sizeof *y);
    st = rk4_loop(ctx, &S, y, h, nsteps, NULL);
    memcpy(x, y, m->ndof * sizeof *y);
    memcpy(v, y + n1, m->ndof * sizeof *y);
    free(y);
    dyn_sys_free(&S);
    return st;
}
