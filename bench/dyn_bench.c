/* dyn_bench.c: fixed-step RK4 on the thesis's four-dof model (with transverse ground
 * springs) four ways: squeal's file-declared model as it runs by default (compiled by the
 * model compiler, docs/theory-dyn.md) and with compile = off (the generic evaluation), GSL
 * odeiv2's rk4 stepper on a hand-written right-hand side, and a plain hand-written RK4 loop;
 * then a 100 x 100 stability sweep on 1 and 2 threads.
 * Usage: dyn_bench MODEL.ini [steps] [rounds] */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

typedef struct {
    double k1, k2, kT, kT3, ky1, ky2, c1, c2, cT, cy1, cy2, Ns, v0, mus, beta;
} par;

/* y = x1 y1 x2 y2 x1' y1' x2' y2' */
static inline void rhs4(const par *p, const double *y, double *f)
{
    double d = y[1] - y[3], dv = y[5] - y[7];
    double ft = p->kT * d + p->kT3 * d * d * d + p->cT * dv;
    double N = p->Ns + p->kT * d + p->cT * dv;
    double vr = p->v0 + y[6] - y[4];
    double ff = (p->mus - p->beta * vr) * (N > 0 ? N : 0) * (vr > 0 ? 1 : -1);
    f[0] = y[4];
    f[1] = y[5];
    f[2] = y[6];
    f[3] = y[7];
    f[4] = -p->k1 * y[0] - p->c1 * y[4] + ff;
    f[5] = p->Ns - ft - p->ky1 * y[1] - p->cy1 * y[5];
    f[6] = -p->k2 * y[2] - p->c2 * y[6] - ff;
    f[7] = ft - p->ky2 * y[3] - p->cy2 * y[7];
}

static int gsl_rhs(double t, const double *y, double *f, void *user)
{
    (void)t;
    rhs4(user, y, f);
    return GSL_SUCCESS;
}

/* Load average as /proc/loadavg gives it (empty where there is none). */
static void load_average(char *buf, size_t size)
{
    FILE *f = fopen("/proc/loadavg", "r");
    buf[0] = '\0';
    if (f) {
        if (!fgets(buf, (int)size, f))
            buf[0] = '\0';
        fclose(f);
    }
    if (!buf[0])
        snprintf(buf, size, "unknown\n");
}

/* CPU time of this thread: the time it ran, excluding time other jobs had the core. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of the whole process (all threads). */
static double process_cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: dyn_bench MODEL.ini [steps] [rounds]\n");
        return 2;
    }
    size_t steps = argc > 2 ? (size_t)atol(argv[2]) : 2000000;
    int rounds = argc > 3 ? atoi(argv[3]) : 5;
    char load[128];
    load_average(load, sizeof load);
    sq_ctx *ctx = sq_ctx_create();
    sq_config *cfg = NULL;
    sq_dyn_model *m = NULL;
    if (sq_config_load(ctx, argv[1], &cfg) != SQ_OK || sq_dyn_model_create(ctx, cfg, &m) != SQ_OK ||
        sq_config_finish(ctx, cfg) != SQ_OK || m->ndof != 4) {
        fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
        return 2;
    }
    /* the same parameters, by name, for the hand-written right-hand side */
    double *f;
#define P(path) (sq_dyn_param(ctx, m, path, &f) == SQ_OK ? *f : NAN)
    par p = {P("spring k1.stiffness"), P("spring k2.stiffness"), P("spring kT.stiffness"),
             P("spring kT_cubic.cubic"), P("spring ky1.stiffness"), P("spring ky2.stiffness"),
             P("damper c1.damping"), P("damper c2.damping"), P("damper cT.damping"),
             P("damper cy1.damping"), P("damper cy2.damping"), P("force N_static.value"),
             P("friction pad_disc.speed"), P("friction pad_disc.mu_s"),
             P("friction pad_disc.beta")};
    const double h = 0.01;
    double y0[8] = {0.01, 0, 0, 0, 0, 0, 0, 0};

    /* The three integrations alternate over several rounds and the best time of each is
     * kept: on a shared machine the best round is the one least disturbed by other jobs. */
    double best[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    double cpu[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    double x[4], v[4], yg[8], y[8];
    gsl_odeiv2_system sys = {gsl_rhs, NULL, 8, &p};
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, 8);
    for (int round = 0; round < rounds; round++) {
        /* squeal: the model compiled (as the file says: compile = auto), then generic
         * (compile = off); the first round's compiled run includes the one build */
        for (int off = 1; off >= 0; off--) {
            for (int i = 0; i < 4; i++) {
                x[i] = y0[i];
                v[i] = 0;
            }
            m->compile_off = off;
            double t0 = now(), c0 = cpu_now();
            if (sq_dyn_rk4_run(ctx, m, x, v, h, steps) != SQ_OK) {
                fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
                return 1;
            }
            best[off ? 3 : 0] = fmin(best[off ? 3 : 0], now() - t0);
            cpu[off ? 3 : 0] = fmin(cpu[off ? 3 : 0], cpu_now() - c0);
        }
        double t0, c0;

        /* GSL odeiv2 rk4 stepper */
        double err[8], t = 0;
        memcpy(yg, y0, sizeof yg);
        gsl_odeiv2_step_reset(st);
        t0 = now();
        c0 = cpu_now();
        for (size_t k = 0; k < steps; k++, t += h)
            gsl_odeiv2_step_apply(st, t, h, yg, err, NULL, NULL, &sys);
        best[1] = fmin(best[1], now() - t0);
        cpu[1] = fmin(cpu[1], cpu_now() - c0);

        /* plain loop */
        double k1[8], k2[8], k3[8], k4[8], tmp[8];
        memcpy(y, y0, sizeof y);
        t0 = now();
        c0 = cpu_now();
        for (size_t k = 0; k < steps; k++) {
            rhs4(&p, y, k1);
            for (int i = 0; i < 8; i++)
                tmp[i] = y[i] + 0.5 * h * k1[i];
            rhs4(&p, tmp, k2);
            for (int i = 0; i < 8; i++)
                tmp[i] = y[i] + 0.5 * h * k2[i];
            rhs4(&p, tmp, k3);
            for (int i = 0; i < 8; i++)
                tmp[i] = y[i] + h * k3[i];
            rhs4(&p, tmp, k4);
            for (int i = 0; i < 8; i++)
                y[i] += h / 6 * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
        }
        best[2] = fmin(best[2], now() - t0);
        cpu[2] = fmin(cpu[2], cpu_now() - c0);
    }
    gsl_odeiv2_step_free(st);
    const double ts = best[0], tg = best[1], tp = best[2];

    double dg = 0, dp = 0;
    for (int i = 0; i < 4; i++) {
        dg = fmax(dg, fabs(x[i] - yg[i]));
        dp = fmax(dp, fabs(yg[i] - y[i]));
    }
    printf("RK4, %zu steps of %g s (%g s simulated), best of %d rounds; load average %s",
           steps, h, steps * h, rounds, load);
    printf("  squeal, model compiled %9.3e steps/s (CPU time: %10.3e)\n", steps / ts, steps / cpu[0]);
    printf("  squeal, compile = off %10.3e steps/s (CPU time: %10.3e)\n", steps / best[3],
           steps / cpu[3]);
    printf("  GSL odeiv2 rk4        %10.3e steps/s (CPU time: %10.3e)\n", steps / tg, steps / cpu[1]);
    printf("  plain C loop          %10.3e steps/s (CPU time: %10.3e)\n", steps / tp, steps / cpu[2]);
    printf("  squeal / GSL = %.2f   squeal / plain = %.2f   (CPU time: %.2f, %.2f)\n", tg / ts,
           tp / ts, cpu[1] / cpu[0], cpu[2] / cpu[0]);
    printf("  compile = off: / GSL = %.2f   / plain = %.2f   (CPU time: %.2f, %.2f)\n",
           tg / best[3], tp / best[3], cpu[1] / cpu[3], cpu[2] / cpu[3]);
    printf("  final state: |squeal - GSL| = %.2e m, |GSL - plain| = %.2e m\n", dg, dp);

    /* 100 x 100 stability sweep */
    sq_dyn_sweep_options spec;
    sq_dyn_sweep_defaults(&spec);
    sq_dyn_axis_parse(ctx, "friction pad_disc.beta=0:0.5:100", &spec.axis[0]);
    sq_dyn_axis_parse(ctx, "damper c1.damping=0.01:0.5:100", &spec.axis[1]);
    spec.naxis = 2;
    double wall[2] = {INFINITY, INFINITY}, pcpu[2] = {0, 0};
    for (int round = 0; round < rounds; round++)
        for (int th = 1; th <= 2; th++) {
            sq_dyn_sweep_result r;
            sq_ctx_set_threads(ctx, th);
            double t0 = now(), c0 = process_cpu();
            if (sq_dyn_sweep_run(ctx, m, &spec, &r) != SQ_OK) {
                fprintf(stderr, "%s\n", sq_ctx_last_error(ctx));
                return 1;
            }
            double dt = now() - t0;
            if (dt < wall[th - 1]) {
                wall[th - 1] = dt;
                pcpu[th - 1] = process_cpu() - c0;
            }
            sq_dyn_sweep_result_free(&r);
        }
    load_average(load, sizeof load);
    printf("100 x 100 stability sweep, best of %d: %.3f s on 1 thread, %.3f s on 2 (speed-up "
           "%.2f); CPU time of those runs %.3f s and %.3f s; load average %s", rounds, wall[0],
           wall[1], wall[0] / wall[1], pcpu[0], pcpu[1], load);
    sq_dyn_axis_clear(&spec.axis[0]);
    sq_dyn_axis_clear(&spec.axis[1]);
    sq_dyn_model_free(m);
    sq_config_free(cfg);
    sq_ctx_free(ctx);
    return 0;
}
