/* cvode.c: error-controlled integration (SUNDIALS CVODE, Adams-Moulton with Newton) with
 * root finding at every stick, slip and separation transition: each phase is integrated
 * with its own smooth equations, so stick phases are exact and nothing chatters
 * (event-driven scheme of Pfeiffer & Glocker 1996, ch. 7; CVODE guide sec. 2.4). */
#include <cvode/cvode.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "dyn_impl.h"

typedef struct {
    dyn_sys *S;
    unsigned char *mode;
    signed char *dir;
    double *a;
    int bad;
    char why[256]; /* CVODE's last error message, kept for ours (the library never prints) */
} cv_data;

static void keep_error(int code, const char *module, const char *function, char *msg, void *user)
{
    (void)code;
    (void)module;
    (void)function;
    cv_data *d = user;
    snprintf(d->why, sizeof d->why, "%s", msg ? msg : "");
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user)
{
    cv_data *d = user;
    const int n1 = d->S->n + 1;
    const double *y = N_VGetArrayPointer(yv);
    double *dy = N_VGetArrayPointer(ydot);
    memcpy(dy, y + n1, (size_t)n1 * sizeof *dy);
    if (dyn_accel(d->S, t, y, d->mode, d->dir, dy + n1) != 0) {
        d->bad = 1;
        return -1;
    }
    return 0;
}

/* Two switching functions per contact, positive while its mode holds. */
static int roots(sunrealtype t, N_Vector yv, sunrealtype *g, void *user)
{
    cv_data *d = user;
    dyn_sys *S = d->S;
    const double *y = N_VGetArrayPointer(yv);
    if (dyn_accel(S, t, y, d->mode, d->dir, d->a) != 0) {
        d->bad = 1;
        return -1;
    }
    for (int i = 0; i < S->nc; i++) {
        const double N = S->N[i];
        switch (d->mode[i]) {
        case SQ_DYN_SLIP:
            g[2 * i] = dyn_vr(S, i, y) * d->dir[i];
            g[2 * i + 1] = N;
            break;
        case SQ_DYN_STICK:
            g[2 * i] = S->c[i].mu_s * N - fabs(S->lambda[i]);
            g[2 * i + 1] = N;
            break;
        default:
            g[2 * i] = -N;
            g[2 * i + 1] = 1;
            break;
        }
    }
    return 0;
}

sq_status dyn_run_cvode(sq_ctx *ctx, dyn_sys *S, const sq_dyn_model *m, sq_dyn_simulate_result *r)
{
    const int n1 = S->n + 1, ny = 2 * n1, nc = S->nc;
    sq_status st = SQ_OK;
    SUNContext sc = NULL;
    N_Vector yv = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *cv = NULL;
    cv_data d = {S, NULL, NULL, NULL, 0, ""};
    d.mode = sq_calloc(ctx, (size_t)nc + 1, 1);
    d.dir = sq_calloc(ctx, (size_t)nc + 1, 1);
    d.a = sq_calloc(ctx, (size_t)n1, sizeof *d.a);
    int *found = sq_calloc(ctx, 2 * (size_t)nc + 1, sizeof *found);
    if (!d.mode || !d.dir || !d.a || !found) {
        st = SQ_ERR_NOMEM;
        goto done;
    }
    if (SUNContext_Create(NULL, &sc) != 0 || !(yv = N_VNew_Serial(ny, sc)) ||
        !(A = SUNDenseMatrix(ny, ny, sc)) || !(LS = SUNLinSol_Dense(yv, A, sc)) ||
        !(cv = CVodeCreate(CV_ADAMS, sc))) {
        st = sq_error(ctx, SQ_ERR_LIBRARY, "CVODE: could not create the integrator");
        goto done;
    }
    double *y = N_VGetArrayPointer(yv);
    memset(y, 0, (size_t)ny * sizeof *y);
    memcpy(y, m->x0, m->ndof * sizeof *y);
    memcpy(y + n1, m->v0, m->ndof * sizeof *y);
    dyn_initial_modes(S, 0, y, d.mode, d.dir, d.a);
    if (CVodeInit(cv, rhs, 0.0, yv) || CVodeSStolerances(cv, m->rtol, m->atol) ||
        CVodeSetUserData(cv, &d) || CVodeSetErrHandlerFn(cv, keep_error, &d) ||
        CVodeSetLinearSolver(cv, LS, A) ||
        CVodeSetMaxNumSteps(cv, 1000000) || (nc && CVodeRootInit(cv, 2 * nc, roots)) ||
        CVodeSetMaxStep(cv, m->time_step)) {
        st = sq_error(ctx, SQ_ERR_LIBRARY, "CVODE: could not set up the integrator");
        goto done;
    }
    dyn_record(S, r, 0, 0, y, d.mode);
    double t = 0;
    long nsteps_total = 0, nevent_limit = 100000 + 4 * (long)(r->nt - 1);
    for (size_t k = 1; k < r->nt; k++) {
        const double tout = (double)k * m->time_step;
        while (t < tout) {
            int flag = CVode(cv, tout, yv, &t, CV_NORMAL);
            if (flag < 0 || d.bad) {
                /* SUNDIALS 6 mallocs the flag's name: the caller frees it */
                char *name = d.bad ? NULL : CVodeGetReturnFlagName(flag);
                st = sq_error(ctx, d.bad ? SQ_ERR_SINGULAR : SQ_ERR_NOCONV,
                              "CVODE failed at t = %g s (%s%s%s)", t,
                              d.bad ? "singular stick constraint" : name ? name : "?",
                              d.why[0] && !d.bad ? ": " : "", d.bad ? "" : d.why);
                free(name);
                goto done;
            }
            if (flag != CV_ROOT_RETURN)
                continue;
            CVodeGetRootInfo(cv, found);
            for (int i = 0; i < nc; i++) {
                if (!found[2 * i] && !found[2 * i + 1])
                    continue;
                int from = d.mode[i];
                d.mode[i] = (unsigned char)dyn_transition(S, t, y, d.mode, d.dir, i, d.a);
                if (d.mode[i] != from &&
                    (st = dyn_add_event(ctx, r, t, i, from, d.mode[i], y[S->c[i].s])) != SQ_OK)
                    goto done;
            }
            if ((long)r->nevent > nevent_limit) {
                st = sq_error(ctx, SQ_ERR_NOCONV,
                              "more than %ld stick-slip transitions before t = %g s: the contact "
                              "switches without end (Zeno behaviour)", nevent_limit, t);
                goto done;
            }
            long ns = 0;
            CVodeGetNumSteps(cv, &ns);
            nsteps_total += ns; /* ReInit restarts CVODE's counters */
            if (CVodeReInit(cv, t, yv) != CV_SUCCESS) {
                st = sq_error(ctx, SQ_ERR_LIBRARY, "CVODE: reinitialisation failed at t = %g s", t);
                goto done;
            }
        }
        dyn_record(S, r, k, tout, y, d.mode);
        double big = 0;
        for (int i = 0; i < ny; i++)
            big = fmax(big, fabs(y[i]));
        if (!(big < DYN_BLOWUP)) {
            r->nt = k + 1;
            r->stopped = 1;
            break;
        }
    }
    long ns = 0;
    CVodeGetNumSteps(cv, &ns);
    nsteps_total += ns;
    r->steps = (size_t)nsteps_total;
done:
    CVodeFree(&cv);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(yv);
    SUNContext_Free(&sc);
    free(d.mode);
    free(d.dir);
    free(d.a);
    free(found);
    return st;
}
