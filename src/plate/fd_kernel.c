/* fd_kernel.c: the explicit kernels of the FD plate, ring by ring: y = A x, and the fused
 * central-difference step (1 + a) w+ = 2 w - (1 - a) w- + k (p - D A w) of docs/theory-fd.md
 * (Hughes, The Finite Element Method, 1987, sec. 9.1).
 *
 * Ring iu of A x needs rings iu - 2 .. iu + 2 of x, with the ring's 5 x 5 weights
 * (model->weight).  One pass per output ring evaluates every tap and, for the time step, the
 * update, so w^(n+1) overwrites w^(n-1) with each value streamed once.  The periodic theta wrap
 * touches only the first and last two columns, done apart; the columns between are a
 * branch-free loop that the compiler vectorises.  Interior rings have the 13-point cross
 * (taps (+-2, 0), (+-1, -1..1), (0, -2..2)); the two rings next to an edge carry the ghost-node
 * corrections and take the full 5 x 5 block, a missing ring (beyond the unknowns) having zero
 * weights.  The theta symmetry of the weights halves the products (9 for the cross). */
#include <math.h>
#include <string.h>

#include "fd_impl.h"

/* Rings iu - 2 .. iu + 2 of x and the weights of ring iu, scaled.  The stencil is symmetric
 * in theta (every weight is a polynomial in the symmetric T), so a ring offset d has three
 * weights: k[3 d + 2] at dj = 0, k[3 d + 1] at dj = +-1, k[3 d] at dj = +-2. */
typedef struct {
    const double *x[5]; /* a ring outside the unknowns points at ring iu: its weights are 0 */
    double k[15];       /* k[3 d + q] */
    long nt;
    int cross;          /* all five rings exist and only the 13 cross taps are nonzero */
} ring;

/* k = scale * weight, plus `shift` on the centre tap (the time step folds 2 w into it). */
static void ring_init(const sq_fd_model *m, const double *x, size_t iu, double scale,
                      double shift, ring *r)
{
    long nu = (long)m->nu, nt = (long)m->nt;
    const double *c = m->weight + iu * 25;
    int cross = 1;
    for (int d = 0; d < 5; d++) {
        long ku = (long)iu + d - 2;
        int ok = ku >= 0 && ku < nu;
        r->x[d] = x + (ok ? ku : (long)iu) * nt;
        for (int q = 0; q < 3; q++)
            r->k[3 * d + q] = scale * c[d * 5 + q];
        /* the cross: no (+-1, +-2) taps, and only (+-2, 0) on the outer rings */
        if (d != 2)
            cross &= ok && c[d * 5] == 0 && (d == 1 || d == 3 || c[d * 5 + 1] == 0);
    }
    r->k[8] += shift;
    r->nt = nt;
    r->cross = cross;
}

/* Periodic column of j in [-2, nt + 1]; nt >= 3, so one correction is enough. */
static inline long wrap(long j, long nt)
{
    return j < 0 ? j + nt : (j >= nt ? j - nt : j);
}

/* A column whose theta neighbours wrap around (j < 2 or j >= nt - 2). */
static double at_wrap(const ring *r, long j)
{
    long nt = r->nt;
    double y = 0;
    for (int d = 0; d < 5; d++) {
        const double *x = r->x[d], *k = r->k + 3 * d;
        y += k[2] * x[j] + k[1] * (x[wrap(j - 1, nt)] + x[wrap(j + 1, nt)]) +
             k[0] * (x[wrap(j - 2, nt)] + x[wrap(j + 2, nt)]);
    }
    return y;
}

static inline double row5(const double *restrict x, const double *k, long j)
{
    return k[2] * x[j] + k[1] * (x[j - 1] + x[j + 1]) + k[0] * (x[j - 2] + x[j + 2]);
}

static inline double row3(const double *restrict x, const double *k, long j)
{
    return k[2] * x[j] + k[1] * (x[j - 1] + x[j + 1]);
}

/* Interior columns 2 <= j < nt - 2: the 13-point cross (9 products) or the full block. */
static inline double at_cross(const double *const x[5], const double *k, long j)
{
    return k[2] * x[0][j] + row3(x[1], k + 3, j) + row5(x[2], k + 6, j) + row3(x[3], k + 9, j) +
           k[14] * x[4][j];
}

static inline double at_full(const double *const x[5], const double *k, long j)
{
    return row5(x[0], k, j) + row5(x[1], k + 3, j) + row5(x[2], k + 6, j) + row5(x[3], k + 9, j) +
           row5(x[4], k + 12, j);
}

/* First wrapping column at the end of a ring (nt = 3, 4: no interior columns). */
static inline long interior_end(long nt)
{
    return nt - 2 > 2 ? nt - 2 : 2;
}

void sq_fd_apply_row(const sq_fd_model *m, const double *restrict x, size_t iu,
                     double *restrict yr)
{
    ring r;
    ring_init(m, x, iu, 1, 0, &r);
    long nt = r.nt, j1 = interior_end(nt);
    const double *const xs[5] = {r.x[0], r.x[1], r.x[2], r.x[3], r.x[4]};
    const double *k = r.k;
    for (long j = 0; j < 2; j++)
        yr[j] = at_wrap(&r, j);
    if (r.cross) {
#pragma omp simd
        for (long j = 2; j < j1; j++)
            yr[j] = at_cross(xs, k, j);
    } else {
#pragma omp simd
        for (long j = 2; j < j1; j++)
            yr[j] = at_full(xs, k, j);
    }
    for (long j = j1; j < nt; j++)
        yr[j] = at_wrap(&r, j);
}

void sq_fd_apply(const sq_fd_model *m, const double *x, double *y)
{
    long nu = (long)m->nu;
    if (m->n <= 32768) { /* small grids: a parallel region costs more than it saves */
        for (long iu = 0; iu < nu; iu++)
            sq_fd_apply_row(m, x, (size_t)iu, y + iu * (long)m->nt);
        return;
    }
#pragma omp parallel for schedule(static)
    for (long iu = 0; iu < nu; iu++)
        sq_fd_apply_row(m, x, (size_t)iu, y + iu * (long)m->nt);
}

/* Interior columns of one ring of the step (below); `cross` is a constant at each call, so the
 * inlined loop has no branch. */
static inline void cd_interior(const double *const x[5], const double *k, double kold, long j1,
                               int cross, double *restrict wo, double *big, double *sum)
{
    double b = *big, s = *sum;
#pragma omp simd reduction(max : b) reduction(+ : s)
    for (long j = 2; j < j1; j++) {
        double v = (cross ? at_cross(x, k, j) : at_full(x, k, j)) + kold * wo[j], av = fabs(v);
        wo[j] = v;
        b = av > b ? av : b;
        s += av;
    }
    *big = b;
    *sum = s;
}

/* One ring of the step, w+ = [2 w - (1 - a) w- - k D (A w)] / (1 + a), with the factors folded
 * into the weights: w+ = sum_taps k' w + kold w-, k' = -kD / (1 + a) weight (+ 2 / (1 + a) at
 * the centre), kold = -(1 - a) / (1 + a).  w- is overwritten by w+; *big = max |w+|,
 * *sum = sum |w+| (NaN and inf survive a sum, not a max of comparisons). */
static void cd_ring(const sq_fd_model *m, const double *w, double *restrict wold,
                    const sq_fd_cd *cd, size_t iu, double *big, double *sum)
{
    ring r;
    ring_init(m, w, iu, -cd->kd * cd->inv, 2 * cd->inv, &r);
    long nt = r.nt, j1 = interior_end(nt);
    const double *const xs[5] = {r.x[0], r.x[1], r.x[2], r.x[3], r.x[4]};
    const double kold = -cd->one_minus_a * cd->inv;
    double *restrict wo = wold + (long)iu * nt;
    double b = 0, s = 0;
    for (long j = 0; j < nt; j = (j == 1 ? j1 : j + 1)) { /* the wrapping columns */
        double v = at_wrap(&r, j) + kold * wo[j], av = fabs(v);
        wo[j] = v;
        b = av > b ? av : b;
        s += av;
    }
    if (r.cross)
        cd_interior(xs, r.k, kold, j1, 1, wo, &b, &s);
    else
        cd_interior(xs, r.k, kold, j1, 0, wo, &b, &s);
    *big = b > *big ? b : *big;
    *sum += s;
}

double sq_fd_cd_step(const sq_fd_model *m, const double *w, double *wold, const sq_fd_cd *cd)
{
    long nu = (long)m->nu;
    double big = 0, sum = 0;
    if (m->n <= 32768) { /* small grids: a parallel region costs more than it saves */
        for (long iu = 0; iu < nu; iu++)
            cd_ring(m, w, wold, cd, (size_t)iu, &big, &sum);
        return isfinite(sum) ? big : sum;
    }
#pragma omp parallel for schedule(static) reduction(max : big) reduction(+ : sum)
    for (long iu = 0; iu < nu; iu++) {
        double b = 0, s = 0;
        cd_ring(m, w, wold, cd, (size_t)iu, &b, &s);
        big = b > big ? b : big;
        sum += s;
    }
    return isfinite(sum) ? big : sum;
}
