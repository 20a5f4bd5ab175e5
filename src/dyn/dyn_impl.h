/* dyn_impl.h: the compiled form of a lumped friction model (flat index arrays) and the
 * private helpers shared by the integrators, the stability analysis and the sweep. */
#ifndef SQ_DYN_IMPL_H
#define SQ_DYN_IMPL_H

#include <math.h>
#include <stddef.h>

#include "squeal/sq_dyn.h"

/* An element force entering a normal load: sign * (k d + k3 d^3 + c d'), d = u_a - u_b. */
typedef struct {
    int a, b;
    double k, k3, c, sign;
} dyn_term;

/* One friction contact. */
typedef struct {
    int s, c;              /* slider, counter (n = ground slot for a rigid belt) */
    double speed, preload;
    int nterm;
    dyn_term *term;
    sq_dyn_law law;
    double mu_s, mu_k, beta, v_s;
    size_t ntab;
    const double *tv, *tmu;
} dyn_contact;

/* State layout: y = [x_0 .. x_{n-1}, 0, v_0 .. v_{n-1}, 0]: slot n of x and of v is the
 * ground, kept at zero (its inverse mass is 0), so elements to ground need no branch.
 * The linear springs and dampers are compiled into dense M^-1 K and M^-1 C (a matrix-vector
 * product has no scattered updates); only cubic springs stay an element loop. */
typedef struct {
    int n, n3, ntf, nc;
    double *AK, *AC;       /* n x n: M^-1 K and M^-1 C, row-major */
    double *a0;            /* n + 1: M^-1 times the constant forces */
    int *ca, *cb;          /* cubic springs */
    double *ck3;
    int *tfd;              /* table forces */
    const sq_dyn_force **tf;
    double *invm;          /* n + 1, invm[n] = 0 */
    dyn_contact *c;
    /* workspace (one system per thread) */
    double *N;             /* nc normal loads of the last evaluation */
    double *lambda;        /* nc stick forces of the last evaluation */
    int *stuck;            /* nc indices of stuck contacts */
    double *G, *r;         /* nc x nc constraint matrix and right-hand side */
    int *ipiv;
    void *mem;             /* one block for everything above */
} dyn_sys;

/* Normal load of contact i at state y. */
static inline double dyn_normal(const dyn_contact *c, const double *y, int n)
{
    const double *x = y, *v = y + n + 1;
    double N = c->preload;
    for (int q = 0; q < c->nterm; q++) {
        const dyn_term *t = &c->term[q];
        const double d = x[t->a] - x[t->b];
        N += t->sign * (d * (t->k + t->k3 * d * d) + t->c * (v[t->a] - v[t->b]));
    }
    return N;
}

/* Build / free the compiled system. */
sq_status dyn_sys_build(sq_ctx *ctx, const sq_dyn_model *m, dyn_sys *S);
void dyn_sys_free(dyn_sys *S);

/* Stick forces of the stuck contacts S->stuck[0..nstuck) added to a; 0 or -1 (singular). */
int dyn_constrain(dyn_sys *S, double *a, int nstuck);

/* Piecewise linear interpolation, held constant beyond the ends (GSL's interpolators refuse
 * to extrapolate, and a friction table or force history must be held past its last row). */
static inline double dyn_interp(const double *x, const double *y, size_t n, double t)
{
    if (t <= x[0])
        return y[0];
    if (t >= x[n - 1])
        return y[n - 1];
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (x[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    double w = (t - x[lo]) / (x[hi] - x[lo]);
    return y[lo] + w * (y[hi] - y[lo]);
}

/* Friction coefficient mu(v_r) of a contact's law (signed v_r: linear_slope is not even). */
static inline double dyn_mu(const dyn_contact *c, double vr)
{
    switch (c->law) {
    case SQ_DYN_LAW_COULOMB:
        return c->mu_k;
    case SQ_DYN_LAW_LINEAR_SLOPE:
        /* signed v_r, as the thesis writes it (sec. 4.1.1): (mu_s - beta v_r) N sgn(v_r) */
        return c->mu_s - c->beta * vr;
    case SQ_DYN_LAW_STRIBECK:
        return c->mu_k + (c->mu_s - c->mu_k) * exp(-fabs(vr) / c->v_s);
    case SQ_DYN_LAW_TABLE:
        return dyn_interp(c->tv, c->tmu, c->ntab, fabs(vr));
    }
    return 0;
}

/* Accelerations a (n + 1) for state y at time t with contact modes mode[] and slip
 * directions dir[] (+1/-1).  Fills S->N and, for stuck contacts, S->lambda.
 * Returns 0, or -1 when the stuck contacts' constraint matrix is singular.  Inline: it is
 * the integrators' inner loop. */
static inline int dyn_accel(dyn_sys *S, double t, const double *y, const unsigned char *mode,
              const signed char *dir, double *a)
{
    const int n = S->n;
    const double *x = y, *v = y + n + 1, *im = S->invm;
    for (int i = 0; i < n; i++) {
        const double *k = S->AK + i * n, *c = S->AC + i * n;
        double s = S->a0[i];
        for (int j = 0; j < n; j++)
            s -= k[j] * x[j] + c[j] * v[j];
        a[i] = s;
    }
    a[n] = 0;
    for (int i = 0; i < S->ntf; i++)
        a[S->tfd[i]] += im[S->tfd[i]] * dyn_interp(S->tf[i]->t, S->tf[i]->f, S->tf[i]->ntable, t);
    for (int i = 0; i < S->n3; i++) {
        const int ia = S->ca[i], ib = S->cb[i];
        const double d = x[ia] - x[ib];
        const double f = S->ck3[i] * d * d * d;
        a[ia] -= f * im[ia];
        a[ib] += f * im[ib];
    }
    int nstuck = 0;
    for (int i = 0; i < S->nc; i++) {
        const dyn_contact *c = &S->c[i];
        const double N = dyn_normal(c, y, n);
        S->N[i] = N;
        S->lambda[i] = 0;
        if (mode[i] == SQ_DYN_SLIP) {
            const double vr = c->speed + v[c->c] - v[c->s];
            const double ff = dyn_mu(c, vr) * (N > 0 ? N : 0) * dir[i];
            a[c->s] += ff * im[c->s];
            a[c->c] -= ff * im[c->c];
        } else if (mode[i] == SQ_DYN_STICK) {
            S->stuck[nstuck++] = i;
        }
    }
    a[n] = 0;
    return nstuck ? dyn_constrain(S, a, nstuck) : 0;
}

/* Relative sliding speed v_r = speed + v_counter - v_slider of contact i. */
static inline double dyn_vr(const dyn_sys *S, int i, const double *y)
{
    const dyn_contact *c = &S->c[i];
    const double *v = y + S->n + 1;
    return c->speed + v[c->c] - v[c->s];
}

/* Impulse between slider and counter that makes v_r of contact i exactly zero. */
void dyn_project_stick(const dyn_sys *S, int i, double *y);

/* The stick force contact i would need (with the other contacts as in mode[]) and its
 * normal load: sets *lambda, *normal; returns 0 or -1 (singular constraint). */
int dyn_stick_force(dyn_sys *S, double t, const double *y, unsigned char *mode,
                    const signed char *dir, int i, double *lambda, double *normal, double *a);

/* New mode of contact i after a transition point (v_r reached zero, stick limit hit,
 * normal load crossed zero); sets dir[i] and projects y.  Returns the new mode. */
sq_dyn_contact_mode dyn_transition(dyn_sys *S, double t, double *y, unsigned char *mode,
                                   signed char *dir, int i, double *a);

/* Initial modes from the initial state. */
void dyn_initial_modes(dyn_sys *S, double t, double *y, unsigned char *mode, signed char *dir,
                       double *a);

/* Integrators fill r->t/x/v/normal/mode (nt samples) and r->events. */
sq_status dyn_run_rk4(sq_ctx *ctx, dyn_sys *S, const sq_dyn_model *m, sq_dyn_result *r);
sq_status dyn_run_cvode(sq_ctx *ctx, dyn_sys *S, const sq_dyn_model *m, sq_dyn_result *r);

/* Result helpers used by both integrators. */
sq_status dyn_result_alloc(sq_ctx *ctx, sq_dyn_result *r, size_t ndof, size_t ncontact,
                           size_t nt);
void dyn_record(const dyn_sys *S, sq_dyn_result *r, size_t k, double t, const double *y,
                const unsigned char *mode);
sq_status dyn_add_event(sq_ctx *ctx, sq_dyn_result *r, double t, int contact, int from, int to,
                        double x_slider);

/* Long-time analysis: classification, period, amplitudes, spectrum (FFTW). */
sq_status dyn_analyse(sq_ctx *ctx, const sq_dyn_model *m, sq_dyn_result *r, int spectrum);

/* A state is far beyond any physical response: stop and call it divergent. */
#define DYN_BLOWUP 1e12

#endif
