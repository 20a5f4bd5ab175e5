/* rk4.c: the fixed-step classical Runge-Kutta scheme (Hairer, Norsett & Wanner, Solving
 * ODEs I, sec. II.1; the thesis's eq. 4.13 with its stage typos corrected), with the
 * contacts' stick/slip/separation modes switched at step boundaries. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_shared.h"
#include "dyn_compile.h"

/* One classical RK4 step (Hairer et al., Table 1.2) from y = [x, v] at t, with the first
 * stage's accelerations A1 = a(t, y) given in w.  The displacement slopes of the stages
 * are the stage velocities themselves, read in place instead of copied into slope
 * vectors (the same arithmetic, one store and reload less on the serial path).  n and
 * all_slip are constants in the callers. */
DYN_INLINE int rk4_step(dyn_sys *S, double t, double h, double *restrict y,
                        const unsigned char *mode, const signed char *dir, double *restrict w,
                        const int n, const int all_slip)
{
    const int n1 = n + 1;
    double *A1 = w, *A2 = w + n1, *A3 = w + 2 * n1, *A4 = w + 3 * n1;
    double *s2 = w + 4 * n1, *s3 = s2 + 2 * n1, *s4 = s3 + 2 * n1;
    double *x = y, *v = y + n1;
    const double hh = 0.5 * h, h6 = h / 6.0;
    int bad = 0;
    for (int i = 0; i < n1; i++) {
        s2[i] = x[i] + hh * v[i];
        s2[n1 + i] = v[i] + hh * A1[i];
    }
    bad |= dyn_accel_n(S, t + hh, s2, mode, dir, A2, n, all_slip);
    for (int i = 0; i < n1; i++) {
        s3[i] = x[i] + hh * s2[n1 + i];
        s3[n1 + i] = v[i] + hh * A2[i];
    }
    bad |= dyn_accel_n(S, t + hh, s3, mode, dir, A3, n, all_slip);
    for (int i = 0; i < n1; i++) {
        s4[i] = x[i] + h * s3[n1 + i];
        s4[n1 + i] = v[i] + h * A3[i];
    }
    bad |= dyn_accel_n(S, t + h, s4, mode, dir, A4, n, all_slip);
    for (int i = 0; i < n1; i++) {
        x[i] += h6 * (v[i] + 2.0 * (s2[n1 + i] + s3[n1 + i]) + s4[n1 + i]);
        v[i] += h6 * (A1[i] + 2.0 * (A2[i] + A3[i]) + A4[i]);
    }
    return bad;
}

/* Contact i must change mode at the start of a step, judged from k1 = f(t, y) (already
 * evaluated, so the check costs no extra evaluation). */
DYN_INLINE int trigger(const dyn_sys *S, int i, const double *y, const unsigned char *mode,
                       const signed char *dir)
{
    const double N = S->N[i];
    if (mode[i] == SQ_DYN_SLIP)
        return !(N > 0) || dyn_vr(S, i, y) * dir[i] <= 0;
    if (mode[i] == SQ_DYN_STICK)
        return !(N > 0) || fabs(S->lambda[i]) > S->c[i].mu_s * N;
    return N > 0;
}

/* Mode changes at the start of a step.  Returns 1 when a mode changed. */
static int switch_modes(sq_ctx *ctx, dyn_sys *S, double t, double *y, unsigned char *mode,
                        signed char *dir, double *a, sq_dyn_simulate_result *r, int *fail)
{
    int changed = 0;
    for (int i = 0; i < S->nc; i++) {
        if (!trigger(S, i, y, mode, dir))
            continue;
        int from = mode[i];
        mode[i] = (unsigned char)dyn_transition(S, t, y, mode, dir, i, a);
        if (mode[i] != from) {
            changed = 1;
            if (r && dyn_add_event(ctx, r, t, i, from, mode[i], y[S->c[i].s]) != SQ_OK)
                *fail = 1;
        } else if (mode[i] == SQ_DYN_SLIP) {
            changed = 1; /* reversed direction */
        }
    }
    return changed;
}

static int all_slipping(const dyn_sys *S, const unsigned char *mode)
{
    for (int i = 0; i < S->nc; i++)
        if (mode[i] != SQ_DYN_SLIP)
            return 0;
    return 1;
}

static int blown_up(const double *y, int ny) { return !(sq_max_abs(y, (size_t)ny) < DYN_BLOWUP); }

/* The state left DYN_BLOWUP after nt - 1 steps, at t: an error for a bare run, a recorded
 * run stops there (nt samples) and is classified divergent. */
static sq_status left_bound(sq_ctx *ctx, sq_dyn_simulate_result *r, size_t nt, double t)
{
    if (!r)
        return sq_error(ctx, SQ_ERR_UNSTABLE, "the state left %g at t = %g s", DYN_BLOWUP, t);
    r->nt = nt;
    r->stopped = 1;
    return SQ_OK;
}

/* Steps k.. of an all-slip stretch by the compiled model (compile.c): returns the step at
 * which a contact must change mode, nsteps, or (with *blowup set) the number of steps
 * after which the state left DYN_BLOWUP.  A recorded run goes one step at a time, checked
 * and recorded as rk4_steps does; w (nc) takes the slip directions. */
static size_t compiled_steps(dyn_sys *S, const dyn_compiled *K, double *y, double h, size_t k,
                             size_t nsteps, sq_dyn_simulate_result *r, const unsigned char *mode,
                             const signed char *dir, double *w, int *blowup)
{
    const int ny = 2 * (S->n + 1);
    for (int i = 0; i < S->nc; i++)
        w[i] = dir[i];
    if (!r) {
        size_t end = (size_t)K->fn(K->src.p, y, h, (long)k, (long)nsteps, w);
        *blowup = end > k && blown_up(y, ny);
        return end;
    }
    while (k < nsteps) {
        const double t = (double)k * h;
        if ((size_t)K->fn(K->src.p, y, h, (long)k, (long)k + 1, w) == k)
            return k;
        if (blown_up(y, ny)) {
            *blowup = 1;
            return k + 1;
        }
        dyn_record(S, r, ++k, t + h, y, mode);
    }
    return k;
}

/* The stepping loop for a model of n dofs.  Always inline with a constant n from
 * rk4_loop's dispatch, so each small model size gets its own unrolled copy; while every
 * contact slips (the common case, and all of steady sliding) the stages skip the stick
 * and separation branches. */
DYN_INLINE sq_status rk4_steps(sq_ctx *ctx, dyn_sys *S, double *y, double h, size_t nsteps,
                               sq_dyn_simulate_result *r, unsigned char *mode, signed char *dir,
                               double *w, const dyn_compiled *K, const int n)
{
    const int ny = 2 * (n + 1);
    double *A1 = w, *a = w + 11 * (n + 1); /* after rk4_step's stages */
    int fail = 0, slipping = all_slipping(S, mode);
    for (size_t k = 0; k < nsteps; k++) {
        if (slipping && K->fn) {
            int blowup = 0;
            k = compiled_steps(S, K, y, h, k, nsteps, r, mode, dir, w + 12 * (n + 1), &blowup);
            if (blowup)
                return left_bound(ctx, r, k, (double)k * h);
            if (k >= nsteps)
                break;
        }
        const double t = (double)k * h;
        int bad = slipping ? dyn_accel_n(S, t, y, mode, dir, A1, n, 1)
                           : dyn_accel_n(S, t, y, mode, dir, A1, n, 0);
        int any = 0;
        for (int i = 0; i < S->nc; i++)
            any |= trigger(S, i, y, mode, dir);
        if (any && switch_modes(ctx, S, t, y, mode, dir, a, r, &fail)) {
            slipping = all_slipping(S, mode);
            bad |= dyn_accel_n(S, t, y, mode, dir, A1, n, 0);
        }
        bad |= slipping ? rk4_step(S, t, h, y, mode, dir, w, n, 1)
                        : rk4_step(S, t, h, y, mode, dir, w, n, 0);
        if (bad || fail)
            return fail ? SQ_ERR_NOMEM
                        : sq_error(ctx, SQ_ERR_SINGULAR,
                                   "stuck contacts form a singular constraint at t = %g s", t);
        if (((k & 63) == 63 || r) && blown_up(y, ny))
            return left_bound(ctx, r, k + 1, t + h);
        if (r)
            dyn_record(S, r, k + 1, t + h, y, mode);
    }
    return SQ_OK;
}

static sq_status rk4_loop(sq_ctx *ctx, dyn_sys *S, double *y, double h, size_t nsteps,
                          sq_dyn_simulate_result *r, int compile)
{
    dyn_compiled K;
    dyn_compile(ctx, S, compile, &K);
    const int n1 = S->n + 1;
    /* rk4_step's stages, then the slip directions of compiled_steps */
    double *w = sq_calloc(ctx, (size_t)n1 * 12 + (size_t)S->nc + 1, sizeof *w);
    unsigned char *mode = sq_calloc(ctx, (size_t)S->nc + 1, 1);
    signed char *dir = sq_calloc(ctx, (size_t)S->nc + 1, 1);
    sq_status st = SQ_ERR_NOMEM;
    if (w && mode && dir) {
        dyn_initial_modes(S, 0, y, mode, dir, w + 11 * n1);
        if (r)
            dyn_record(S, r, 0, 0, y, mode);
        /* constant n for the small models this module is for; any other size runs the
         * same code with n read at run time */
#define DYN_RK4_CASE(N) case N: st = rk4_steps(ctx, S, y, h, nsteps, r, mode, dir, w, &K, N); break;
        switch (S->n) { /* up to DYN_NFIXED */
            DYN_RK4_CASE(1) DYN_RK4_CASE(2) DYN_RK4_CASE(3) DYN_RK4_CASE(4)
            DYN_RK4_CASE(5) DYN_RK4_CASE(6) DYN_RK4_CASE(7) DYN_RK4_CASE(8)
        default:
            st = rk4_steps(ctx, S, y, h, nsteps, r, mode, dir, w, &K, S->n);
        }
#undef DYN_RK4_CASE
    }
    free(w);
    free(mode);
    free(dir);
    dyn_compiled_clear(&K);
    return st;
}

sq_status dyn_run_rk4(sq_ctx *ctx, dyn_sys *S, const sq_dyn_model *m, sq_dyn_simulate_result *r)
{
    const int n1 = S->n + 1;
    double *y = sq_calloc(ctx, 2 * (size_t)n1, sizeof *y);
    if (!y)
        return SQ_ERR_NOMEM;
    memcpy(y, m->x0, m->ndof * sizeof *y);
    memcpy(y + n1, m->v0, m->ndof * sizeof *y);
    sq_status st = rk4_loop(ctx, S, y, m->time_step, r->nt - 1, r, !m->compile_off);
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
    st = rk4_loop(ctx, &S, y, h, nsteps, NULL, !m->compile_off);
    memcpy(x, y, m->ndof * sizeof *y);
    memcpy(v, y + n1, m->ndof * sizeof *y);
    free(y);
    dyn_sys_free(&S);
    return st;
}
