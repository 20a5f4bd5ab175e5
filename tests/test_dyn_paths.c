/* test_dyn_paths.c: the less travelled paths of the lumped friction models against closed
 * forms: a `table` friction law that reproduces linear_slope (Ibrahim, Appl. Mech. Rev. 47,
 * 1994: real part (beta N - c) / 2m), a tabulated ramp force on a spring-damper (the ramp
 * response by superposition: Rao, Mechanical Vibrations, 5th ed., sec. 4.5), two contacts
 * stuck at once (a block on a belt carrying a second block: stick forces from statics,
 * slip arcs of Popp & Stelter, Phil. Trans. R. Soc. A 332, 1990) and a contact that
 * separates while its normal load is negative (free oscillation between harmonic
 * normal-load zeros). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sq_test.h"
#include "dyn_test_model.h"
#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

static char tmpdir[64];

/* Write text to tmpdir/name; returns the path (in path). */
static const char *write_file(const char *name, const char *text, char *path, size_t size)
{
    snprintf(path, size, "%s/%s", tmpdir, name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

/* ---- table friction law = linear_slope where v_r >= 0 ---- */

static const char *belt_fmt =
    "[dof x]\nmass = 2\n[spring k]\ndofs = x\nstiffness = 3\n[damper c]\ndofs = x\n"
    "damping = 0.2\n[friction belt]\nslider = x\nspeed = 0.5\nnormal_preload = 1.5\n%s\n"
    "[simulate]\nduration = 80\ntime_step = 0.01\ninitial = x=0.05\nmethod = %s\n";

static void test_table_law(sq_ctx *ctx)
{
    /* mu = 0.6 - 0.3 v at rows 0 .. 1.5 m/s (collinear: linear interpolation is exact) */
    char csv[128], law[256], text[1024];
    write_file("mu.csv", "velocity_m_s,mu\n0,0.6\n0.2,0.54\n0.5,0.45\n1,0.3\n1.5,0.15\n", csv,
               sizeof csv);
    const double m = 2, k = 3, c = 0.2, N = 1.5, beta = 0.3;
    for (int method = 0; method < 2; method++) {
        const char *meth = method ? "rk4" : "adaptive";
        snprintf(text, sizeof text, belt_fmt, "law = linear_slope\nmu_s = 0.6\nbeta = 0.3", meth);
        sq_dyn_model *ml = model_from(ctx, text);
        snprintf(law, sizeof law, "law = table\ntable = %s", csv);
        snprintf(text, sizeof text, belt_fmt, law, meth);
        sq_dyn_model *mt = model_from(ctx, text);
        SQ_CHECK(ml && mt, "both belt models load");
        if (!ml || !mt) {
            sq_dyn_model_free(ml);
            sq_dyn_model_free(mt);
            return;
        }
        SQ_CHECK_REL(mt->frictions[0].mu_s, 0.6, 0, "table law: mu_s defaults to mu(0)");
        if (method == 0) {
            sq_dyn_stability_result sl_r = {0}, *sl = &sl_r, st_r = {0}, *st = &st_r;
            SQ_CHECK_STATUS(sq_dyn_stability_run(ctx, ml, NULL, sl), SQ_OK, ctx);
            SQ_CHECK_STATUS(sq_dyn_stability_run(ctx, mt, NULL, st), SQ_OK, ctx);
            if (sl && st) {
                SQ_CHECK_REL(st->max_real, (beta * N - c) / (2 * m), 1e-7,
                             "table law: real part (beta N - c) / 2m");
                SQ_CHECK_REL(st->max_real, sl->max_real, 1e-9, "table law = linear_slope");
                SQ_CHECK_REL(st->x_eq[0], (0.6 - beta * 0.5) * N / k, 1e-12,
                             "table law: equilibrium mu(V) N / k");
                SQ_CHECK(!st->stable, "beta N > c: unstable");
            }
            sq_dyn_stability_result_free(sl);
            sq_dyn_stability_result_free(st);
        }
        /* with c = 2 > beta N steady sliding is stable, and from 0.05 m off the
         * equilibrium v_r stays near V > 0, where the two laws are the same function: the
         * runs agree to rounding */
        ml->dampers[0].damping = mt->dampers[0].damping = 2;
        ml->x0[0] = mt->x0[0] = (0.6 - beta * 0.5) * N / k + 0.05;
        sq_dyn_simulate_result rl_r = {0}, *rl = &rl_r, rt_r = {0}, *rt = &rt_r;
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, ml, NULL, rl), SQ_OK, ctx);
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, mt, NULL, rt), SQ_OK, ctx);
        if (rl && rt && rl->nt == rt->nt) {
            double worst = 0, scale = 0, vrmin = INFINITY;
            for (size_t i = 0; i < rl->nt; i++) {
                worst = fmax(worst, fabs(rl->x[i] - rt->x[i]));
                scale = fmax(scale, fabs(rl->x[i]));
                vrmin = fmin(vrmin, 0.5 - rl->v[i]);
            }
            SQ_CHECK(vrmin > 0.4, "v_r stays near V");
            SQ_CHECK_REL(scale + worst, scale, 1e-12, "table-law history = linear_slope history");
            SQ_CHECK(rt->classification == SQ_DYN_STEADY_SLIDING, "c > beta N: steady sliding");
        } else {
            SQ_CHECK(0, "both runs succeed with the same length");
        }
        sq_dyn_simulate_result_free(rl);
        sq_dyn_simulate_result_free(rt);
        /* with c = 0.2 < beta N it grows into stick-slip.  On the belt v_r >= 0 except on
         * the integrator's probes just past v_r = 0 (before the switch is located or, for
         * RK4, the next step boundary), where the even table and the signed linear_slope
         * law differ: the limit cycles agree to the integrators' accuracy */
        ml->dampers[0].damping = mt->dampers[0].damping = 0.2;
        ml->x0[0] = mt->x0[0] = 0.05;
        rl = &rl_r;
        rt = &rt_r;
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, ml, NULL, rl), SQ_OK, ctx);
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, mt, NULL, rt), SQ_OK, ctx);
        if (rl && rt) {
            const double tol = method ? 1e-3 : 1e-6;
            SQ_CHECK(rl->nevent > 4, "the run sticks and slips");
            SQ_CHECK(rl->classification == SQ_DYN_LIMIT_CYCLE &&
                         rt->classification == SQ_DYN_LIMIT_CYCLE,
                     "both limit cycles");
            SQ_CHECK_REL(rt->period_s, rl->period_s, tol, "table law: same stick-slip period");
            SQ_CHECK_REL(rt->amplitude[0], rl->amplitude[0], tol, "table law: same amplitude");
            SQ_CHECK_REL(rt->stick_fraction, rl->stick_fraction, tol + 2 * ml->time_step / rl->period_s,
                         "table law: same stick fraction");
        }
        sq_dyn_simulate_result_free(rl);
        sq_dyn_simulate_result_free(rt);
        sq_dyn_model_free(ml);
        sq_dyn_model_free(mt);
    }
}

/* ---- tabulated ramp force on a spring-damper ---- */

/* Response of m x'' + c x' + k x = r t from rest (particular (r/k)(t - c/k) plus the
 * damped homogeneous part fitted to x(0) = x'(0) = 0). */
static double ramp_response(double m, double c, double k, double r, double t)
{
    if (t <= 0)
        return 0;
    const double sig = c / (2 * m), wd = sqrt(k / m - sig * sig);
    const double A = r * c / (k * k), B = (sig * A - r / k) / wd;
    return r / k * (t - c / k) + exp(-sig * t) * (A * cos(wd * t) + B * sin(wd * t));
}

static void test_table_force(sq_ctx *ctx)
{
    /* F = 0.5 t up to 5 s (rows at 0, 1, 5 s: collinear), held at 2.5 N after:
     * x = x_ramp(t) - x_ramp(t - 5) by superposition */
    char csv[128], text[1024];
    write_file("ramp.csv", "time_s,force_n\n0,0\n1,0.5\n5,2.5\n", csv, sizeof csv);
    const double m = 1, c = 0.4, k = 4, r = 0.5, T1 = 5;
    for (int method = 0; method < 2; method++) {
        snprintf(text, sizeof text,
                 "[dof x]\nmass = 1\n[spring k]\ndofs = x\nstiffness = 4\n[damper c]\ndofs = x\n"
                 "damping = 0.4\n[force ramp]\ndof = x\ntable = %s\n[simulate]\nduration = 12\n"
                 "time_step = 0.01\nrtol = 1e-10\natol = 1e-13\nmethod = %s\n",
                 csv, method ? "rk4" : "adaptive");
        sq_dyn_model *mo = model_from(ctx, text);
        SQ_CHECK(mo != NULL, "ramp model loads");
        if (!mo)
            continue;
        SQ_CHECK(mo->forces[0].ntable == 3, "three table rows");
        sq_dyn_simulate_result res_r = {0}, *res = &res_r;
        SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, mo, NULL, res), SQ_OK, ctx);
        if (res) {
            double worst = 0, scale = 0;
            for (size_t i = 0; i < res->nt; i++) {
                double t = res->t[i];
                double want = ramp_response(m, c, k, r, t) - ramp_response(m, c, k, r, t - T1);
                worst = fmax(worst, fabs(res->x[i] - want));
                scale = fmax(scale, fabs(want));
            }
            /* final value: held force 2.5 N / k */
            SQ_CHECK_REL(scale, 2.5 / k, 0.5, "the response reaches the static deflection scale");
            /* CVODE at rtol 1e-10; RK4 at h = 0.01 with omega = 2: (h omega)^4 omega t ~ 4e-8 */
            SQ_CHECK_REL(scale + worst, scale, method ? 1e-7 : 1e-8,
                         "tabulated ramp force: closed-form ramp response by superposition");
        }
        sq_dyn_simulate_result_free(res);
        sq_dyn_model_free(mo);
    }
}

/* ---- two contacts stuck at once ---- */

/* Block A (spring kA to ground) on a belt of speed V; block B (spring kB to ground) rides
 * on A.  From x = 0 with both at the belt speed both contacts stick, the pair translating at
 * V: statics gives the stick forces lambda_B = kB V t and lambda_A = (kA + kB) V t.  B
 * breaks away first, at t1 = mu_sB N_B / (kB V), and slips on A (which still moves at V)
 * along a harmonic arc about mu_kB N_B / kB, of offset D = x_B(t1) - mu_kB N_B / kB, until
 * its velocity is V again after the angle pi + 2 atan(V / (omega D)) (Popp & Stelter), at
 * x_B = mu_kB N_B / kB - D, where it sticks again.  Then A breaks away when
 * kA V t + kB (x_B(t2) + V (t - t2)) = mu_sA N_A. */
static const char *stacked =
    "[dof A]\nmass = 1\n[dof B]\nmass = 1\n[spring kA]\ndofs = A\nstiffness = 1\n"
    "[spring kB]\ndofs = B\nstiffness = 1\n"
    "[friction belt]\nslider = A\nspeed = 0.1\nnormal_preload = 2\nlaw = coulomb\nmu_s = 0.5\n"
    "mu_k = 0.3\n"
    "[friction top]\nslider = B\ncounter = A\nspeed = 0\nnormal_preload = 1\nlaw = coulomb\n"
    "mu_s = 0.3\nmu_k = 0.2\n"
    "[simulate]\nduration = 9\ntime_step = 0.001\ninitial = A'=0.1 B'=0.1\n";

static void test_two_stuck(sq_ctx *ctx, sq_dyn_method method, double rtol)
{
    sq_dyn_model *mo = model_from(ctx, stacked);
    SQ_CHECK(mo != NULL, "stacked model loads");
    if (!mo)
        return;
    mo->method = method;
    const double V = 0.1, kA = 1, kB = 1, NA = 2, NB = 1, musA = 0.5, musB = 0.3, mukB = 0.2;
    const double w = 1; /* sqrt(kB / mB) */
    const double t1 = musB * NB / (kB * V);
    const double D = V * t1 - mukB * NB / kB;
    const double t2 = t1 + (M_PI + 2 * atan(V / (w * D))) / w;
    const double xB2 = mukB * NB / kB - D;
    const double t3 = (musA * NA - kB * xB2 + kB * V * t2) / ((kA + kB) * V);
    SQ_CHECK(t1 < musA * NA / ((kA + kB) * V) && t3 > t2 && kB * xB2 <= musB * NB,
             "parameters give the event order B slips, B sticks, A slips");
    sq_dyn_simulate_options o;
    sq_dyn_simulate_defaults(&o);
    o.analyse = 0;
    sq_dyn_simulate_result r_r = {0}, *r = &r_r;
    SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, mo, &o, r), SQ_OK, ctx);
    if (r) {
        SQ_CHECK(r->mode[0] == SQ_DYN_STICK && r->mode[1] == SQ_DYN_STICK,
                 "both contacts start stuck");
        SQ_CHECK(r->nevent >= 3, "three transitions");
        if (r->nevent >= 3) {
            const sq_dyn_event *e = r->events;
            SQ_CHECK(e[0].contact == 1 && e[0].from == SQ_DYN_STICK && e[0].to == SQ_DYN_SLIP,
                     "first: the top block breaks away");
            SQ_CHECK_REL(e[0].t, t1, rtol, "break-away of B at mu_sB N_B / (kB V)");
            SQ_CHECK_REL(e[0].x_slider, V * t1, rtol, "B at V t1");
            SQ_CHECK(e[1].contact == 1 && e[1].to == SQ_DYN_STICK, "second: B sticks again");
            SQ_CHECK_REL(e[1].t, t2, rtol, "B re-sticks after the slip arc pi + 2 atan(V/(w D))");
            SQ_CHECK_REL(e[1].x_slider, xB2, rtol, "B re-sticks at mu_kB N_B / kB - D");
            SQ_CHECK(e[2].contact == 0 && e[2].to == SQ_DYN_SLIP, "third: A breaks away");
            SQ_CHECK_REL(e[2].t, t3, rtol, "A breaks away when its stick force reaches mu_sA N_A");
            SQ_CHECK_REL(e[2].x_slider, V * t3, rtol, "A at V t3");
        }
        /* while both stick (t < t1) the pair moves with the belt: the constrained
         * accelerations are zero, so either integrator gives x = V t to rounding */
        size_t i = (size_t)(0.5 * t1 / mo->time_step);
        SQ_CHECK_REL(r->x[2 * i], V * r->t[i], 1e-9, "A moves with the belt while both stick");
        SQ_CHECK_REL(r->x[2 * i + 1], V * r->t[i], 1e-9, "B moves with A while both stick");
    }
    sq_dyn_simulate_result_free(r);
    sq_dyn_model_free(mo);
}

/* ---- separation while the normal load is negative ---- */

/* Normal dof y (spring ky, no damping) oscillates as y = A cos(omega_y t) from y = A,
 * untouched by the tangential friction; the contact's normal load N = N0 - ky y is
 * negative while cos(omega_y t) > N0 / (ky A): the contact is separated for the intervals
 * |omega_y t - 2 pi j| < acos(N0 / (ky A)), a free flight of 2 acos(N0 / (ky A)) / omega_y,
 * during which x oscillates freely on its spring (no friction). */
static const char *bouncing =
    "[dof x]\nmass = 1\n[dof y]\nmass = 1\n[spring kx]\ndofs = x\nstiffness = 1\n"
    "[spring ky]\ndofs = y\nstiffness = 4\n"
    "[friction pad]\nslider = x\nspeed = 0.5\nnormal_preload = 2\nnormal_elements = -ky\n"
    "law = coulomb\nmu_k = 0.3\n"
    "[simulate]\nduration = 8\ntime_step = 0.001\ninitial = y=1\nrtol = 1e-10\natol = 1e-12\n";

static void test_separation(sq_ctx *ctx, sq_dyn_method method, double rtol)
{
    sq_dyn_model *mo = model_from(ctx, bouncing);
    SQ_CHECK(mo != NULL, "bouncing model loads");
    if (!mo)
        return;
    mo->method = method;
    const double wy = 2, A = 1, N0 = 2, ky = 4, wx = 1;
    const double half = acos(N0 / (ky * A)) / wy; /* half a free flight */
    sq_dyn_simulate_options o;
    sq_dyn_simulate_defaults(&o);
    o.analyse = 0;
    sq_dyn_simulate_result r_r = {0}, *r = &r_r;
    SQ_CHECK_STATUS(sq_dyn_simulate_run(ctx, mo, &o, r), SQ_OK, ctx);
    if (!r) {
        sq_dyn_model_free(mo);
        return;
    }
    SQ_CHECK(r->mode[0] == SQ_DYN_SEPARATED, "N(0) = N0 - ky A < 0: separated at the start");
    /* flights are centred on t = j Ty, Ty = 2 pi / wy */
    const double Ty = 2 * M_PI / wy;
    size_t seps = 0, contacts = 0;
    for (size_t k = 0; k < r->nevent; k++) {
        const sq_dyn_event *e = &r->events[k];
        if (e->to == SQ_DYN_SEPARATED) {
            double j = floor(e->t / Ty + 0.5);
            SQ_CHECK_REL(e->t, j * Ty - half, rtol, "separates when N0 - ky A cos(wy t) = 0");
            seps++;
        } else if (e->from == SQ_DYN_SEPARATED) {
            double j = floor(e->t / Ty + 0.5);
            SQ_CHECK_REL(e->t, j * Ty + half, rtol, "contact again when N0 - ky A cos(wy t) = 0");
            contacts++;
        }
    }
    SQ_CHECK(seps == 2 && contacts == 3, "two free flights after the first (t < 8 s)");
    /* normal load history and y are the harmonic closed forms */
    double worst_n = 0, worst_free = 0;
    for (size_t i = 0; i < r->nt; i++)
        worst_n = fmax(worst_n, fabs(r->normal[i] - (N0 - ky * A * cos(wy * r->t[i]))));
    /* y is a smooth harmonic: RK4 at h = 1e-3 and CVODE at rtol 1e-10 are accurate far
     * beyond the event times */
    SQ_CHECK_ABS(worst_n, 0, 1e-6, "N = N0 - ky A cos(wy t)");
    /* inside the second free flight (around t = Ty) x is a free harmonic oscillation */
    size_t i0 = (size_t)ceil((Ty - half) / mo->time_step) + 2;
    size_t i1 = (size_t)floor((Ty + half) / mo->time_step) - 2;
    SQ_CHECK(r->mode[i0] == SQ_DYN_SEPARATED && r->mode[i1] == SQ_DYN_SEPARATED,
             "the window lies in the flight");
    const double x0 = r->x[2 * i0], v0 = r->v[2 * i0], ts = r->t[i0];
    double scale = fabs(x0) + fabs(v0);
    for (size_t i = i0; i <= i1; i++) {
        double tau = r->t[i] - ts;
        worst_free = fmax(worst_free, fabs(r->x[2 * i] - (x0 * cos(wx * tau) + v0 / wx * sin(wx * tau))));
    }
    SQ_CHECK_ABS(worst_free / scale, 0, 1e-6, "no friction in flight: x free harmonic");
    sq_dyn_simulate_result_free(r);
    sq_dyn_model_free(mo);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/sq_dyn_paths_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        fprintf(stderr, "cannot create a temporary directory\n");
        return 1;
    }
    sq_ctx *ctx = sq_ctx_create();
    test_table_law(ctx);
    test_table_force(ctx);
    test_two_stuck(ctx, SQ_DYN_ADAPTIVE, 1e-6);
    test_two_stuck(ctx, SQ_DYN_RK4, 2e-3);
    test_separation(ctx, SQ_DYN_ADAPTIVE, 1e-6);
    test_separation(ctx, SQ_DYN_RK4, 2e-3);
    sq_ctx_free(ctx);
    char path[128];
    remove(write_file("mu.csv", "", path, sizeof path));
    remove(write_file("ramp.csv", "", path, sizeof path));
    rmdir(tmpdir);
    SQ_TEST_DONE();
}
