/* fd_transient.c: forced response of the FD plate rho h w_tt + c w_t + D A w = p(t) from
 * rest, by the explicit central difference (stable for dt <= 2 / omega_max) or Newmark's
 * average acceleration (beta = 1/4, gamma = 1/2, unconditionally stable); Hughes, The Finite
 * Element Method, 1987, sec. 9.1-9.3. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fd_impl.h"

const char *const sq_fd_history_names[] = {"constant", "step", "harmonic", "half_sine", "table",
                                           NULL};
const char *const sq_fd_method_names[] = {"central_difference", "newmark", NULL};

void sq_fd_transient_defaults(sq_fd_transient *opt)
{
    opt->duration = 0.02;
    opt->time_step = 0;
    opt->method = SQ_FD_CENTRAL_DIFFERENCE;
    opt->damping = 0;
    opt->snapshots = 8;
    opt->max_samples = 200000;
}

double sq_fd_load_force(const sq_fd_load *l, double t)
{
    double u = t - l->start;
    switch (l->history) {
    case SQ_FD_CONSTANT:
        return t >= 0 ? l->magnitude : 0;
    case SQ_FD_STEP:
        return u >= 0 ? l->magnitude : 0;
    case SQ_FD_HARMONIC:
        return u >= 0 ? l->magnitude * sin(2 * M_PI * l->frequency_hz * u) : 0;
    case SQ_FD_HALF_SINE:
        return (u >= 0 && u <= l->width) ? l->magnitude * sin(M_PI * u / l->width) : 0;
    case SQ_FD_TABLE: {
        size_t n = l->table_n;
        if (n == 0 || t < l->table_t[0] || t > l->table_t[n - 1])
            return 0;
        size_t lo = 0, hi = n - 1; /* bisection for the bracketing rows */
        while (hi - lo > 1) {
            size_t mid = (lo + hi) / 2;
            if (l->table_t[mid] <= t)
                lo = mid;
            else
                hi = mid;
        }
        double span = l->table_t[hi] - l->table_t[lo];
        double f = span > 0 ? l->table_f[lo] + (l->table_f[hi] - l->table_f[lo]) *
                                                   (t - l->table_t[lo]) / span
                            : l->table_f[lo];
        return l->magnitude * f;
    }
    }
    return 0;
}

int sq_fd_problem_is_static(const sq_fd_problem *p)
{
    if (p->nloads == 0)
        return 0;
    for (size_t k = 0; k < p->nloads; k++)
        if (p->loads[k].history != SQ_FD_CONSTANT)
            return 0;
    return 1;
}

void sq_fd_problem_pressure(const sq_fd_model *m, const sq_fd_problem *p, double t,
                            double *pressure)
{
    memset(pressure, 0, m->n * sizeof *pressure);
    for (size_t k = 0; k < p->nloads; k++) {
        const sq_fd_load *l = &p->loads[k];
        if (l->unknown >= 0)
            pressure[l->unknown] += sq_fd_load_force(l, t) / m->area[(size_t)l->unknown / m->nt];
    }
}

sq_status sq_fd_choose_step(sq_ctx *ctx, const sq_fd_transient *opt, double dt_max, double *dt,
                            size_t *steps)
{
    double T = opt->duration;
    if (opt->time_step > 0) {
        if (opt->method == SQ_FD_CENTRAL_DIFFERENCE && opt->time_step > dt_max)
            return sq_error(ctx, SQ_ERR_INPUT,
                            "[transient] time_step = %g s exceeds the stability limit of the "
                            "explicit central difference on this grid, dt_max = 2 / omega_max = "
                            "%.6g s (omega_max = %.6g rad/s, the discrete operator's highest "
                            "mode); accepted: (0, %.6g] s, or method = newmark",
                            opt->time_step, dt_max, 2 / dt_max, dt_max);
        *dt = opt->time_step;
        *steps = (size_t)ceil(T / *dt - 1e-9);
    } else {
        double target = opt->method == SQ_FD_CENTRAL_DIFFERENCE ? 0.8 * dt_max : T / 20000;
        *steps = (size_t)ceil(T / target);
        *dt = T / (double)*steps;
    }
    if (*steps == 0)
        *steps = 1;
    return SQ_OK;
}

void sq_fd_response_free(sq_fd_response *r)
{
    if (!r)
        return;
    free(r->time);
    free(r->probe);
    free(r->snap_time);
    free(r->snap);
    memset(r, 0, sizeof *r);
}

/* What is recorded along the way. */
typedef struct {
    const sq_fd_model *m;
    const sq_fd_problem *p;
    sq_fd_response *out;
    size_t stride, sample, snap_every, snap;
} recorder;

static void record(recorder *rc, size_t step, double t, const double *w)
{
    sq_fd_response *o = rc->out;
    if (step % rc->stride == 0 && rc->sample < o->nsamples) {
        o->time[rc->sample] = t;
        for (size_t k = 0; k < o->nprobes; k++) {
            long u = rc->p->probes[k].unknown;
            o->probe[k * o->nsamples + rc->sample] = u >= 0 ? w[u] : 0.0;
        }
        rc->sample++;
    }
    if (o->nsnap && step % rc->snap_every == 0 && rc->snap < o->nsnap) {
        o->snap_time[rc->snap] = t;
        sq_fd_expand(rc->m, w, o->snap + rc->snap * rc->m->nr * rc->m->nt);
        rc->snap++;
    }
}

static sq_status run_cd(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p, double dt,
                        size_t steps, recorder *rc, double *buf)
{
    size_t n = m->n;
    double *w = buf, *wo = buf + n, *pr = buf + 2 * n;
    double rho = m->mass, a = p->transient.damping * dt / (2 * rho), k = dt * dt / rho;
    const sq_fd_cd coef = {1 - a, k * m->rigidity, 1 / (1 + a)};
    /* start from rest: w^-1 = dt^2 / 2 * p(0) / rho h */
    sq_fd_problem_pressure(m, p, 0.0, pr);
    for (size_t q = 0; q < n; q++) {
        w[q] = 0;
        wo[q] = 0.5 * k * pr[q];
    }
    record(rc, 0, 0.0, w);
    double big = 0;
    for (size_t s = 0; s < steps; s++) {
        double t = (double)s * dt;
        double mx = sq_fd_cd_step(m, w, wo, &coef);
        for (size_t l = 0; l < p->nloads; l++) {
            long u = p->loads[l].unknown;
            if (u >= 0)
                wo[u] += k * sq_fd_load_force(&p->loads[l], t) /
                         m->area[(size_t)u / m->nt] / (1 + a);
        }
        double *tmp = w;
        w = wo;
        wo = tmp;
        big = fmax(big, mx);
        if (!isfinite(mx))
            return sq_error(ctx, SQ_ERR_UNSTABLE,
                            "fd: central difference overflowed at t = %g s (step %zu)", t + dt,
                            s + 1);
        record(rc, s + 1, t + dt, w);
        if ((s + 1) % (steps / 100 + 1) == 0) {
            sq_status st = sq_progress(ctx, (double)(s + 1) / (double)steps, "fd transient");
            if (st != SQ_OK)
                return st;
        }
    }
    rc->out->max_abs = big;
    return SQ_OK;
}

static sq_status run_newmark(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p,
                             double dt, size_t steps, recorder *rc, double *buf)
{
    size_t n = m->n;
    double *w = buf, *v = buf + n, *acc = buf + 2 * n, *rhs = buf + 3 * n, *aw = buf + 4 * n;
    double rho = m->mass, c = p->transient.damping, D = m->rigidity;
    const double beta = 0.25, gamma = 0.5;
    sq_fd_lu *lu = NULL;
    sq_status st = sq_fd_lu_create(ctx, m, rho + gamma * dt * c, beta * dt * dt * D, &lu);
    if (st != SQ_OK)
        return st;
    sq_fd_problem_pressure(m, p, 0.0, rhs);
    for (size_t q = 0; q < n; q++) {
        w[q] = v[q] = 0;
        acc[q] = rhs[q] / rho;
    }
    record(rc, 0, 0.0, w);
    double big = 0;
    for (size_t s = 0; s < steps && st == SQ_OK; s++) {
        double t1 = (double)(s + 1) * dt;
        for (size_t q = 0; q < n; q++) { /* predictors */
            w[q] += dt * v[q] + (0.5 - beta) * dt * dt * acc[q];
            v[q] += (1 - gamma) * dt * acc[q];
        }
        sq_fd_apply(m, w, aw);
        sq_fd_problem_pressure(m, p, t1, rhs);
        for (size_t q = 0; q < n; q++)
            rhs[q] -= c * v[q] + D * aw[q];
        st = sq_fd_lu_solve(ctx, lu, rhs, acc);
        for (size_t q = 0; q < n && st == SQ_OK; q++) {
            w[q] += beta * dt * dt * acc[q];
            v[q] += gamma * dt * acc[q];
            big = fmax(big, fabs(w[q]));
        }
        if (st == SQ_OK && !isfinite(big))
            st = sq_error(ctx, SQ_ERR_UNSTABLE, "fd: Newmark overflowed at t = %g s", t1);
        if (st == SQ_OK) {
            record(rc, s + 1, t1, w);
            if ((s + 1) % (steps / 100 + 1) == 0)
                st = sq_progress(ctx, (double)(s + 1) / (double)steps, "fd transient");
        }
    }
    sq_fd_lu_free(lu);
    rc->out->max_abs = big;
    return st;
}

sq_status sq_fd_respond(sq_ctx *ctx, const sq_fd_model *m, const sq_fd_problem *p,
                        double omega_max, sq_fd_response *out)
{
    memset(out, 0, sizeof *out);
    sq_status st = SQ_OK;
    if (!(omega_max > 0) && (st = sq_fd_omega_max(ctx, m, &omega_max)) != SQ_OK)
        return st;
    double dt;
    size_t steps;
    out->dt_max = 2 / omega_max;
    if ((st = sq_fd_choose_step(ctx, &p->transient, out->dt_max, &dt, &steps)) != SQ_OK)
        return st;
    out->dt = dt;
    out->steps = steps;
    size_t maxs = p->transient.max_samples ? p->transient.max_samples : 200000;
    recorder rc = {m, p, out, steps / maxs + 1, 0, 1, 0};
    out->nsamples = steps / rc.stride + 1;
    out->nprobes = p->nprobes;
    out->nsnap = p->transient.snapshots;
    if (out->nsnap > steps + 1)
        out->nsnap = steps + 1;
    if (out->nsnap > 1)
        rc.snap_every = steps / (out->nsnap - 1);
    if (rc.snap_every == 0)
        rc.snap_every = 1;
    size_t field = m->nr * m->nt;
    out->time = sq_calloc(ctx, out->nsamples, sizeof(double));
    out->probe = sq_calloc(ctx, out->nsamples * (out->nprobes ? out->nprobes : 1), sizeof(double));
    out->snap_time = sq_calloc(ctx, out->nsnap ? out->nsnap : 1, sizeof(double));
    out->snap = sq_calloc(ctx, (out->nsnap ? out->nsnap : 1) * field, sizeof(double));
    double *buf = sq_calloc(ctx, 5 * m->n, sizeof(double));
    if (!out->time || !out->probe || !out->snap_time || !out->snap || !buf)
        st = SQ_ERR_NOMEM;
    else if (p->transient.method == SQ_FD_CENTRAL_DIFFERENCE)
        st = run_cd(ctx, m, p, dt, steps, &rc, buf);
    else
        st = run_newmark(ctx, m, p, dt, steps, &rc, buf);
    free(buf);
    if (st == SQ_OK) {
        out->nsamples = rc.sample;
        out->nsnap = rc.snap;
    } else {
        sq_fd_response_free(out);
    }
    return st;
}
