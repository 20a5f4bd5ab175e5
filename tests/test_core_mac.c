/* test_core_mac.c: the modal assurance criterion against hand-computed values. */
#include "sq_test.h"
#include "squeal/sq_core.h"

int main(void)
{
    double complex a[3] = {1, 2, 3}, b[3] = {2, 4, 6}, c[3] = {3, 0, -1}, z[3] = {0, 0, 0};
    double complex d[3] = {1 * I, 2 * I, 3 * I}, e[3] = {1, 0, 0};
    SQ_CHECK_REL(sq_mac(a, b, 3), 1.0, 1e-15, "parallel vectors");
    SQ_CHECK_REL(sq_mac(a, d, 3), 1.0, 1e-15, "a complex multiple is the same shape");
    SQ_CHECK_ABS(sq_mac(a, c, 3), 0.0, 1e-15, "orthogonal vectors: 1*3 + 3*(-1) = 0");
    SQ_CHECK_REL(sq_mac(a, e, 3), 1.0 / 14.0, 1e-15, "|a.e|^2 / (|a|^2 |e|^2) = 1 / 14");
    SQ_CHECK(sq_mac(a, z, 3) == 0, "zero vector");
    SQ_TEST_DONE();
}
