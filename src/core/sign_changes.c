/* sign_changes.c: sign changes of a sampled shape (the nodal circles of the plate's exact
 * modes and of the FE modes' radial harmonic). */
#include <math.h>

#include "core_shared.h"

int sq_sign_changes(const double *v, size_t n, double tol)
{
    int changes = 0, last = 0;
    for (size_t i = 0; i < n; i++) {
        if (fabs(v[i]) < tol)
            continue;
        int sgn = v[i] > 0 ? 1 : -1;
        if (last && sgn != last)
            changes++;
        last = sgn;
    }
    return changes;
}
