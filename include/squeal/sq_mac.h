/* sq_mac.h: the modal assurance criterion, shared by mode tracking (cea), pole stability
 * and test/analysis correlation (ema). */
#ifndef SQ_MAC_H
#define SQ_MAC_H

#include <complex.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b)) in [0, 1] (Allemang and Brown, 1982);
 * 0 when either vector is zero. */
double sq_mac(const double complex *a, const double complex *b, size_t n);

#ifdef __cplusplus
}
#endif
#endif
