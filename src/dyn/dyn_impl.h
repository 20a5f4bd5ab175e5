/* dyn_impl.h: the compiled form of a lumped friction model (flat index arrays) and the
 * private helpers shared by the integrators, the stability analysis and the sweep. */
#ifndef SQ_DYN_IMPL_H
#define SQ_DYN_IMPL_H

#include "squeal/sq_dyn.h"

/* One friction contact, with element forces addressed by index into dyn_sys.ef. */
typedef struct {
    int s, c;              /* slider, counter (n = ground slot for a rigid belt) */
    double speed, preload;
    int nterm;
    int *term;             /* indices into ef (springs first, then dampers) */
    double *tsign;
    sq_dyn_law law;
    double mu_s, mu_k, beta, v_s;
    size_t ntab;
    const double *tv, *tmu;
} dyn_contact;

/* State layout: y = [x_0 .. x_{n-1}, 0, v_0 .. v_{n-1}, 0]: slot n of x and of v is the
 * ground, kept at zero (its inverse mass is 0), so elements to ground need no branch. */
typedef struct {
    int n, ns, nd, nf, ntf, nc;
    int *sa, *sb;          /* springs */
    double *sk, *sk3;
    int *da, *db;          /* dampers */
    double *dc;
    int *fd;               /* constant forces */
    double *fv;
    int *tfd;              /* table forces */
    const sq_dyn_force **tf;
    double *invm;          /* n + 1, invm[n] = 0 */
    dyn_contact *c;
    /* workspace (one system per thread) */
    double *F;             /* n + 1 forces */
    double *ef;            /* ns + nd element forces */
    double *N;             /* nc normal loads of the last evaluation */
    double *lambda;        /* nc stick forces of the last evaluation */
    int *stuck;            /* nc indices of stuck contacts */
    double *G, *r;         /* nc x nc constraint matrix and right-hand side */
    int *ipiv;
    void *mem;             /* one block for everything above */
} dyn_sys;

/* Build / free the compiled system. */
sq_status dyn_sys_build(sq_ctx *ctx, const sq_dyn_model *m, dyn_sys *S);
void dyn_sys_free(dyn_sys *S);

/* Friction coefficient mu(v_r) of a contact's law (signed v_r: linear_slope is not even). */
double dyn_mu(const dyn_contact *c, double vr);

/* Accelerations a (n + 1) for state y at time t with contact modes mode[] and slip
 * directions dir[] (+1/-1).  Fills S->N and, for stuck contacts, S->lambda.
 * Returns 0, or -1 when the stuck contacts' constraint matrix is singular. */
int dyn_accel(dyn_sys *S, double t, const double *y, const unsigned char *mode,
              const signed char *dir, double *a);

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
