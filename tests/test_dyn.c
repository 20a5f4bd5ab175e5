/* test_dyn.c: lumped friction models against closed forms: belt oscillator stability
 * (Ibrahim, Appl. Mech. Rev. 47, 1994: effective damping c - beta N), stick-slip period and
 * stick interval (Popp & Stelter, Phil. Trans. R. Soc. A 332, 1990), Shin-type boundary
 * N beta = c/2 (Shin et al., J. Sound Vib. 254, 2002), mode-coupling flutter threshold
 * (Hoffmann et al., Tribology Int. 35, 2002), RK4 order and energy conservation. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sq_test.h"
#include "dyn_test_model.h"
#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

static const char *belt_slope =
    "[dof x]\nmass = 2\n[spring k]\ndofs = x\nstiffness = 3\n[damper c]\ndofs = x\n"
    "damping = 0.2\n[friction belt]\nslider = x\nspeed = 0.5\nnormal_preload = 1.5\n"
    "law = linear_slope\nmu_s = 0.6\nbeta = 0.1\n";

/* 1-dof belt, mu = mu_s - beta v_r: s = ((beta N - c) +- sqrt(...)) / 2m. */
static void test_belt_stability(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, belt_slope);
    SQ_CHECK(m != NULL, "belt model loads");
    if (!m)
        return;
    const double mass = 2, k = 3, c = 0.2, N = 1.5;
    for (double beta = 0.05; beta < 0.3; beta += 0.1) {
        m->frictions[0].beta = beta;
        sq_dyn_stability_result r_r = {0}, *r = &r_r;
        SQ_CHECK_STATUS(sq_dyn_stability_run(ctx, m, NULL, r), SQ_OK, ctx);
        if (!r)
            continue;
        double sigma = (beta * N - c) / (2 * mass);
        double omega = sqrt(k / mass - sigma * sigma);
        SQ_CHECK_REL(r->max_real, sigma, 1e-7, "real part (beta N - c) / 2m");
        SQ_CHECK_REL(r->eig[r->neig - 1].imag, omega, 1e-9, "omega = sqrt(k/m - sigma^2)");
        SQ_CHECK(r->stable == (beta * N < c), "unstable exactly when beta N > c");
        double mu = 0.6 - beta * 0.5;
        SQ_CHECK_REL(r->x_eq[0], mu * N / k, 1e-10, "equilibrium mu(v) N / k");
        sq_dyn_stability_result_free(r);
    }
    sq_dyn_model_free(m);
}

static const char *belt_coulomb =
    "[dof x]\nmass = 1\n[spring k]\ndofs = x\nstiffness = 4\n[friction belt]\nslider = x\n"
    "speed = 0.1\nnormal_preload = 2\nlaw = coulomb\nmu_s = 0.4\nmu_k = 0.25\n"
    "[simulate]\nduration = 60\ntime_step = 0.002\n";

/* Undamped belt stick-slip: T = 2D/v + (pi + 2 atan(v/(omega D)))/omega, D = (mu_s-mu_k)N/k;
 * stick from x = (2 mu_k - mu_s) N / k to mu_s N / k, during 2D / v. */
static void test_stick_slip(sq_ctx *ctx, sq_dyn_method method, double rtol)
{
    sq_dyn_model *m = model_from(ctx, belt_coulomb);
    if (!m)
        return;
    m->method = method;
    if (method == SQ_DYN_RK4)
        m->time_step = 2e-4;
    const double k = 4, N = 2, v = 0.1, mus = 0.4, muk = 0.25, w = 2;
    const double D = (mus - muk) * N / k;
    const double T = 2 * D / v + (M_PI + 2 * atan(v / (w * D))) / w;
    sq_dyn_simulate_result r_r = {0}, *r = &r_r;
    SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, m, NULL, r), SQ_OK, ctx);
    if (r) {
        SQ_CHECK(r->classification == SQ_DYN_LIMIT_CYCLE, "stick-slip is a limit cycle");
        SQ_CHECK_REL(r->period_s, T, rtol, "stick-slip period closed form");
        SQ_CHECK_REL(r->stick_fraction, 2 * D / v / T, 20 * m->time_step / T,
                     "stick fraction (2D/v)/T within the sampling");
        SQ_CHECK_REL(r->amplitude[0], sqrt(D * D + v * v / (w * w)), fmax(rtol, 1e-5),
                     "slip amplitude sqrt(D^2 + (v/omega)^2) (peak sampled at dt)");
        /* the last complete stick phase */
        size_t got = 0;
        for (size_t i = r->nevent; i-- > 1 && !got;)
            if (r->events[i].to == SQ_DYN_SLIP && r->events[i - 1].to == SQ_DYN_STICK) {
                SQ_CHECK_REL(r->events[i - 1].x_slider, (2 * muk - mus) * N / k, rtol,
                             "stick starts at (2 mu_k - mu_s) N / k");
                SQ_CHECK_REL(r->events[i].x_slider, mus * N / k, rtol, "stick ends at mu_s N / k");
                SQ_CHECK_REL(r->events[i].t - r->events[i - 1].t, 2 * D / v, rtol,
                             "stick interval 2 D / v");
                got = 1;
            }
        SQ_CHECK(got, "a complete stick phase was recorded");
    }
    sq_dyn_simulate_result_free(r);
    sq_dyn_model_free(m);
}

static const char *shin =
    "[dof pad]\nmass = 1\n[dof disc]\nmass = 1\n[spring kp]\ndofs = pad\nstiffness = 1\n"
    "[spring kd]\ndofs = disc\nstiffness = 1\n[damper cp]\ndofs = pad\ndamping = 0.1\n"
    "[damper cd]\ndofs = disc\ndamping = 0.1\n[friction f]\nslider = pad\ncounter = disc\n"
    "speed = 1\nnormal_preload = 1\nlaw = linear_slope\nmu_s = 0.5\nbeta = 0.02\n";

/* Shin: damping eigenvalues c and c - 2 N beta (equal modes): boundary N beta = c / 2. */
static void test_shin(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, shin);
    if (!m)
        return;
    const double c = 0.1, N = 1;
    for (int i = 0; i < 5; i++) {
        double beta = 0.02 + 0.015 * i;
        m->frictions[0].beta = beta;
        sq_dyn_stability_result r_r = {0}, *r = &r_r;
        SQ_CHECK_STATUS(sq_dyn_stability_run(ctx, m, NULL, r), SQ_OK, ctx);
        if (!r)
            continue;
        double want = fmax(-c / 2, (2 * N * beta - c) / 2);
        SQ_CHECK_REL(r->max_real, want, 1e-7, "Shin: max((2 N beta - c) / 2m, -c / 2m)");
        SQ_CHECK(r->stable == (N * beta <= c / 2 + 1e-12), "Shin boundary N beta = c/2");
        sq_dyn_stability_result_free(r);
    }
    /* on the boundary the real part vanishes */
    m->frictions[0].beta = 0.05;
    sq_dyn_stability_result r_r = {0}, *r = &r_r;
    if (sq_dyn_stability_run(ctx, m, NULL, r) == SQ_OK)
        SQ_CHECK_ABS(r->max_real, 0, 1e-9, "Shin: real part 0 at N beta = c/2");
    sq_dyn_stability_result_free(r);
    sq_dyn_model_free(m);
}

static const char *coupling =
    "[dof x]\nmass = 1\n[dof y]\nmass = 1\n[spring kx]\ndofs = x\nstiffness = 1\n"
    "[spring ky]\ndofs = y\nstiffness = 1.5\n[spring kc]\ndofs = x y\nstiffness = 0.5\n"
    "[friction f]\nslider = x\nspeed = 1\nnormal_preload = 1\nnormal_elements = -ky\n"
    "law = coulomb\nmu_k = 0.3\n";

/* Mode coupling: K = [[kx+kc, -kc + mu ky], [-kc, ky+kc]], s^2 = -eig(K). */
static void test_mode_coupling(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, coupling);
    if (!m)
        return;
    const double kx = 1, ky = 1.5, kc = 0.5;
    SQ_CHECK_REL(((kx - ky) * (kx - ky) + 4 * kc * kc) / (4 * ky * kc), 0.4166666666667, 1e-12,
                 "threshold arithmetic");
    const double mus[] = {0.3, 0.41, 0.42, 0.6, 1.0};
    for (int i = 0; i < 5; i++) {
        m->frictions[0].mu_k = m->frictions[0].mu_s = mus[i];
        double K11 = kx + kc, K12 = -kc + mus[i] * ky, K21 = -kc, K22 = ky + kc;
        double complex disc = csqrt((K11 - K22) * (K11 - K22) + 4 * K12 * K21 + 0 * I);
        double complex l1 = (K11 + K22 + disc) / 2, l2 = (K11 + K22 - disc) / 2;
        double want = fmax(fabs(cimag(csqrt(-l1))), fabs(cimag(csqrt(-l2))));
        want = fmax(want, fmax(creal(csqrt(-l1)), creal(csqrt(-l2))));
        sq_dyn_stability_result r_r = {0}, *r = &r_r;
        SQ_CHECK_STATUS(sq_dyn_stability_run(ctx, m, NULL, r), SQ_OK, ctx);
        if (!r)
            continue;
        double flutter = mus[i] > 0.4166666666667;
        if (flutter)
            SQ_CHECK_REL(r->max_real, fabs(creal(csqrt(-l1))) > fabs(creal(csqrt(-l2)))
                                          ? fabs(creal(csqrt(-l1)))
                                          : fabs(creal(csqrt(-l2))),
                         1e-6, "flutter growth rate from the closed-form eigenvalues");
        else
            SQ_CHECK_ABS(r->max_real, 0, 1e-8, "no flutter below the threshold: real part 0");
        SQ_CHECK(r->stable == !flutter, "flutter exactly above the threshold");
        (void)want;
        sq_dyn_stability_result_free(r);
    }
    sq_dyn_model_free(m);
}

static const char *oscillator =
    "[dof x]\nmass = 1\n[spring k]\ndofs = x\nstiffness = 1\n"
    "[simulate]\nduration = 10\nmethod = rk4\ntime_step = 0.1\ninitial = x=1\n";

/* Classical RK4: global error O(h^4) on x'' = -x. */
static void test_rk4_order(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, oscillator);
    if (!m)
        return;
    double err[3];
    for (int i = 0; i < 3; i++) {
        double h = 0.1 / (1 << i), x = 1, v = 0;
        size_t steps = (size_t)(10 / h + 0.5);
        SQ_CHECK_STATUS(sq_dyn_rk4_run(ctx, m, &x, &v, h, steps), SQ_OK, ctx);
        err[i] = hypot(x - cos(10.0), v + sin(10.0));
    }
    SQ_CHECK_REL(log2(err[0] / err[1]), 4, 0.02, "RK4 fourth order (h, h/2)");
    SQ_CHECK_REL(log2(err[1] / err[2]), 4, 0.02, "RK4 fourth order (h/2, h/4)");
    sq_dyn_model_free(m);
}

static const char *chain =
    "[dof a]\nmass = 1\n[dof b]\nmass = 2\n[spring ka]\ndofs = a\nstiffness = 3\n"
    "[spring kab]\ndofs = a b\nstiffness = 1\ncubic = 0.5\n[spring kb]\ndofs = b\n"
    "stiffness = 2\n[simulate]\nduration = 100\ntime_step = 0.01\ninitial = a=0.5 b'=0.3\n";

static double energy(const double *x, const double *v)
{
    double d = x[0] - x[1];
    return 0.5 * v[0] * v[0] + v[1] * v[1] + 1.5 * x[0] * x[0] + 0.5 * d * d +
           0.125 * d * d * d * d + x[1] * x[1];
}

/* No friction, no damping: the energy (with the cubic spring's d^4/4 term) is conserved. */
static void test_energy(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, chain);
    if (!m)
        return;
    const double e0 = energy(m->x0, m->v0);
    for (int method = 0; method < 2; method++) {
        m->method = method ? SQ_DYN_RK4 : SQ_DYN_ADAPTIVE;
        sq_dyn_simulate_result r_r = {0}, *r = &r_r;
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, m, NULL, r), SQ_OK, ctx);
        if (!r)
            continue;
        double worst = 0;
        for (size_t i = 0; i < r->nt; i++)
            worst = fmax(worst, fabs(energy(r->x + 2 * i, r->v + 2 * i) - e0));
        /* CVODE at rtol 1e-8 over ~20 periods; RK4 h = 0.01: h^4 omega^5 t ~ 1e-7 */
        SQ_CHECK_REL(e0 + worst, e0, method ? 1e-6 : 1e-5, "energy conserved");
        sq_dyn_simulate_result_free(r);
    }
    sq_dyn_model_free(m);
}

/* A sweep gives the same numbers on 1 and 2 threads, and the Shin closed form per point. */
static void test_sweep(sq_ctx *ctx)
{
    sq_dyn_model *m = model_from(ctx, shin);
    if (!m)
        return;
    sq_dyn_sweep_options spec = {0};
    SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "friction f.beta=0:0.1:11", &spec.axis[0]), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_dyn_axis_parse(ctx, "damper cp.damping=0.1:0.1:1", &spec.axis[1]), SQ_OK,
                    ctx);
    spec.naxis = 2;
    sq_dyn_sweep_result r1_r = {0}, *r1 = &r1_r, r2_r = {0}, *r2 = &r2_r;
    sq_ctx_set_threads(ctx, 1);
    SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &spec, r1), SQ_OK, ctx);
    sq_ctx_set_threads(ctx, 2);
    SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &spec, r2), SQ_OK, ctx);
    if (r1 && r2) {
        SQ_CHECK(r1->npoint == 11, "11 points");
        SQ_CHECK(memcmp(r1->max_real, r2->max_real, r1->npoint * sizeof(double)) == 0,
                 "identical results on 1 and 2 threads");
        for (size_t p = 0; p < r1->npoint; p++)
            SQ_CHECK_REL(r1->max_real[p], fmax(-0.05, (2 * r1->value0[p] - 0.1) / 2), 1e-7,
                         "Shin closed form at each sweep point");
        /* a share of the points (one process of squeal-mpi): the same numbers there,
         * "not computed" elsewhere; a share beyond the points is refused */
        sq_dyn_sweep_result rs_r = {0}, *rs = &rs_r;
        spec.first = 3;
        spec.count = 5;
        SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &spec, rs), SQ_OK, ctx);
        for (size_t p = 0; rs && p < rs->npoint; p++) {
            int in = p >= 3 && p < 8;
            SQ_CHECK(in ? rs->max_real[p] == r1->max_real[p] && rs->stable[p] == r1->stable[p]
                        : isnan(rs->max_real[p]) && rs->stable[p] == -1,
                     in ? "share: the full sweep's numbers" : "outside the share: not computed");
        }
        sq_dyn_sweep_result_free(rs);
        spec.first = 8;
        spec.count = 4;
        rs = &rs_r;
        SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &spec, rs), SQ_ERR_USAGE, ctx);
        spec.first = spec.count = 0;
    }
    sq_dyn_axis_parse(ctx, "friction f.nothing=0:1:3", &spec.axis[1]);
    sq_dyn_sweep_result bad_r = {0}, *bad = &bad_r;
    SQ_CHECK_STATUS(sq_dyn_sweep_run(ctx, m, &spec, bad), SQ_ERR_INPUT, ctx);
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), "accepted") != NULL, "unknown field names the keys");
    sq_dyn_sweep_result_free(r1);
    sq_dyn_sweep_result_free(r2);
    sq_dyn_axis_clear(&spec.axis[0]);
    sq_dyn_axis_clear(&spec.axis[1]);
    sq_dyn_model_free(m);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    test_belt_stability(ctx);
    test_stick_slip(ctx, SQ_DYN_ADAPTIVE, 1e-6);
    test_stick_slip(ctx, SQ_DYN_RK4, 2e-3);
    test_shin(ctx);
    test_mode_coupling(ctx);
    test_rk4_order(ctx);
    test_energy(ctx);
    test_sweep(ctx);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
