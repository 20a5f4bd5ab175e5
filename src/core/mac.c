/* mac.c: modal assurance criterion (Allemang and Brown, Proc. 1st IMAC, 1982). */
#include "squeal/sq_core.h"

double sq_mac(const double complex *a, const double complex *b, size_t n)
{
    double complex ab = 0;
    double aa = 0, bb = 0;
    for (size_t i = 0; i < n; i++) {
        ab += conj(a[i]) * b[i];
        aa += creal(conj(a[i]) * a[i]);
        bb += creal(conj(b[i]) * b[i]);
    }
    return aa > 0 && bb > 0 ? creal(ab * conj(ab)) / (aa * bb) : 0.0;
}
