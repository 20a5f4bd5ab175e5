/* plate_basis.c: Bessel-function basis of the Kirchhoff plate equation in polar
 * coordinates and the edge conditions on it (Leissa, NASA SP-160, eqs. 2.4-2.12;
 * Timoshenko and Woinowsky-Krieger, Theory of Plates, ch. 4 for M_r and V_r). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>

#include "plate_impl.h"

/* The derivative recurrences: J_n' = n/x J_n - J_{n+1} (same for Y),
 * I_n' = n/x I_n + I_{n+1}, K_n' = n/x K_n - K_{n+1}; scaled I and K keep the factor. */
int sq_plate_basis(int n, double k, double r, double a, double b, double z[4], double dz[4])
{
    double x = k * r;
    gsl_sf_result v0, v1;
    int bad = 0;
    bad |= gsl_sf_bessel_Jn_e(n, x, &v0) | gsl_sf_bessel_Jn_e(n + 1, x, &v1);
    z[0] = v0.val;
    dz[0] = k * (n / x * v0.val - v1.val);
    if (b > 0) {
        bad |= gsl_sf_bessel_Yn_e(n, x, &v0) | gsl_sf_bessel_Yn_e(n + 1, x, &v1);
        z[1] = v0.val;
        dz[1] = k * (n / x * v0.val - v1.val);
    } else {
        z[1] = dz[1] = 0;
    }
    bad |= gsl_sf_bessel_In_scaled_e(n, x, &v0) | gsl_sf_bessel_In_scaled_e(n + 1, x, &v1);
    double e = exp(x - k * a);
    z[2] = e * v0.val;
    dz[2] = e * k * (n / x * v0.val + v1.val);
    if (b > 0) {
        bad |= gsl_sf_bessel_Kn_scaled_e(n, x, &v0) | gsl_sf_bessel_Kn_scaled_e(n + 1, x, &v1);
        e = exp(k * b - x);
        z[3] = e * v0.val;
        dz[3] = e * k * (n / x * v0.val - v1.val);
    } else {
        z[3] = dz[3] = 0;
    }
    for (int i = 0; i < 4; i++)
        if (!isfinite(z[i]) || !isfinite(dz[i]))
            bad = 1;
    return !bad;
}

/* For Z in {J, Y}: lap_n Z = -k^2 Z; for Z in {I, K}: lap_n Z = +k^2 Z, where
 * lap_n Z = Z'' + Z'/r - n^2 Z / r^2.  Hence, with w = W(r) cos(n theta):
 *   -M_r / D = lap_n W - (1 - nu) (W'/r - n^2 W / r^2)
 *   -V_r / D = (lap_n W)' - (1 - nu) n^2 (W'/r^2 - W/r^3)
 * (V_r = Q_r + (1/r) dM_rtheta/dtheta, the Kirchhoff effective shear). */
void sq_plate_edge_rows(sq_edge edge, int n, double k, double r, double a, double nu,
                        const double z[4], const double dz[4], double row0[4], double row1[4])
{
    static const double lap_sign[4] = {-1, -1, 1, 1};
    double n2 = (double)n * n;
    for (int i = 0; i < 4; i++) {
        double w = z[i], wr = dz[i];
        double m = lap_sign[i] * k * k * w - (1 - nu) * (wr / r - n2 * w / (r * r));
        double v = lap_sign[i] * k * k * wr - (1 - nu) * n2 * (wr / (r * r) - w / (r * r * r));
        switch (edge) {
        case SQ_EDGE_CLAMPED:
            row0[i] = w;
            row1[i] = a * wr;
            break;
        case SQ_EDGE_SIMPLY_SUPPORTED:
            row0[i] = w;
            row1[i] = a * a * m;
            break;
        case SQ_EDGE_FREE:
            row0[i] = a * a * m;
            row1[i] = a * a * a * v;
            break;
        }
    }
}
