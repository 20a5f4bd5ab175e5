/* kernel.c: the explicit kernels of the FD plate, ring by ring: y = A x, and the fused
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
#include <omp.h>
#include <sched.h>
#include <stdatomic.h>
#include <string.h>

#include "fd_impl.h"

/* The step is compiled for AVX-512, AVX2 and plain x86-64 (SSE2), chosen at load time (gcc's
 * function multi-versioning): wider vectors, the same arithmetic per node (ISO C mode does not
 * contract a * b + c into a fused multiply-add), so every version gives the same values. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SQ_FD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define SQ_FD_INLINE static inline __attribute__((always_inline))
#else
#define SQ_FD_CLONES
#define SQ_FD_INLINE static inline
#endif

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
SQ_FD_INLINE long wrap(long j, long nt)
{
    return j < 0 ? j + nt : (j >= nt ? j - nt : j);
}

/* A column whose theta neighbours wrap around (j < 2 or j >= nt - 2). */
SQ_FD_INLINE double at_wrap(const ring *r, long j)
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

SQ_FD_INLINE double row5(const double *restrict x, const double *k, long j)
{
    return k[2] * x[j] + k[1] * (x[j - 1] + x[j + 1]) + k[0] * (x[j - 2] + x[j + 2]);
}

SQ_FD_INLINE double row3(const double *restrict x, const double *k, long j)
{
    return k[2] * x[j] + k[1] * (x[j - 1] + x[j + 1]);
}

/* Interior columns 2 <= j < nt - 2: the 13-point cross (9 products) or the full block. */
SQ_FD_INLINE double at_cross(const double *const x[5], const double *k, long j)
{
    return k[2] * x[0][j] + row3(x[1], k + 3, j) + row5(x[2], k + 6, j) + row3(x[3], k + 9, j) +
           k[14] * x[4][j];
}

SQ_FD_INLINE double at_full(const double *const x[5], const double *k, long j)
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

/* Columns ja <= j < jb (inside 2 .. nt - 3) of one ring of the step (below); `cross` is a
 * constant at each call, so the inlined loop has no branch. */
SQ_FD_INLINE void cd_interior(const double *const x[5], const double *k, double kold, long ja,
                               long jb, int cross, double *restrict wo, double *big, double *sum)
{
    double b = *big, s = *sum;
#pragma omp simd reduction(max : b) reduction(+ : s)
    for (long j = ja; j < jb; j++) {
        double v = (cross ? at_cross(x, k, j) : at_full(x, k, j)) + kold * wo[j], av = fabs(v);
        wo[j] = v;
        b = av > b ? av : b;
        s += av;
    }
    *big = b;
    *sum = s;
}

/* One column whose theta neighbours wrap around. */
SQ_FD_INLINE void cd_wrap(const ring *r, double kold, long j, double *restrict wo, double *big,
                           double *sum)
{
    double v = at_wrap(r, j) + kold * wo[j], av = fabs(v);
    wo[j] = v;
    *big = av > *big ? av : *big;
    *sum += av;
}

static inline long lmax(long a, long b)
{
    return a > b ? a : b;
}

static inline long lmin(long a, long b)
{
    return a < b ? a : b;
}

/* Columns j0 <= j < j1 of ring iu of the step, w+ = [2 w - (1 - a) w- - k D (A w)] / (1 + a),
 * with the factors folded into the weights: w+ = sum_taps k' w + kold w-,
 * k' = -kD / (1 + a) weight (+ 2 / (1 + a) at the centre), kold = -(1 - a) / (1 + a).  w- is
 * overwritten by w+; *big = max |w+|, *sum += sum |w+| (NaN and inf survive a sum, not a max of
 * comparisons).  Every node's taps are summed in the same order whatever the column range, so
 * a ring split between threads gives the same values as a whole one. */
SQ_FD_CLONES static void cd_cols(const sq_fd_model *m, const double *w, double *restrict wold,
                    const sq_fd_cd *cd, size_t iu, long j0, long j1, double *big, double *sum)
{
    ring r;
    ring_init(m, w, iu, -cd->kd * cd->inv, 2 * cd->inv, &r);
    long nt = r.nt, jw = interior_end(nt);
    const double *const xs[5] = {r.x[0], r.x[1], r.x[2], r.x[3], r.x[4]};
    const double kold = -cd->one_minus_a * cd->inv;
    double *restrict wo = wold + (long)iu * nt;
    double b = *big, s = 0;
    long ja = lmax(j0, 2), jb = lmin(j1, jw);
    for (long j = j0; j < lmin(j1, 2); j++) /* the wrapping columns: j < 2 and j >= nt - 2 */
        cd_wrap(&r, kold, j, wo, &b, &s);
    for (long j = lmax(j0, jw); j < j1; j++)
        cd_wrap(&r, kold, j, wo, &b, &s);
    if (ja < jb) {
        if (r.cross)
            cd_interior(xs, r.k, kold, ja, jb, 1, wo, &b, &s);
        else
            cd_interior(xs, r.k, kold, ja, jb, 0, wo, &b, &s);
    }
    *big = b;
    *sum += s;
}

double sq_fd_cd_step(const sq_fd_model *m, const double *w, double *wold, const sq_fd_cd *cd)
{
    long nu = (long)m->nu, nt = (long)m->nt;
    double big = 0, sum = 0;
    if (m->n <= 32768) { /* small grids: a parallel region costs more than it saves */
        for (long iu = 0; iu < nu; iu++)
            cd_cols(m, w, wold, cd, (size_t)iu, 0, nt, &big, &sum);
        return isfinite(sum) ? big : sum;
    }
#pragma omp parallel for schedule(static) reduction(max : big) reduction(+ : sum)
    for (long iu = 0; iu < nu; iu++) {
        double b = 0, s = 0;
        cd_cols(m, w, wold, cd, (size_t)iu, 0, nt, &b, &s);
        big = b > big ? b : big;
        sum += s;
    }
    return isfinite(sum) ? big : sum;
}

size_t sq_fd_cd_levels(const sq_fd_model *m)
{
    /* the wavefront keeps about 3 K + 5 rings of each field; both fields within the budget:
     * the plain step already runs from cache.  16 levels at most: more measured no faster. */
    size_t ring = 2 * m->nt * sizeof(double), rings = SQ_FD_CACHE_BUDGET / ring;
    if (m->nu * ring <= SQ_FD_CACHE_BUDGET || rings < 3 * 2 + 5)
        return 1;
    size_t k = (rings - 5) / 3;
    return k > 16 ? 16 : k;
}

/* Columns of thread t of T at level L of K (r[0] .. r[1], then r[2] .. r[3]).  The shares
 * are skewed: the boundary x_t of threads t - 1 and t moves 2 columns left per level, and
 * thread 0's left edge 2 right (wrapping to the last thread), so a thread reads (two columns
 * past its edges) and overwrites only columns of its own or of threads before it, never data
 * that a thread before it still needs: thread t waits for t - 1 (and the last for 0 too),
 * and nobody waits for a later thread.  x_t = t nt / T + 2 K evens the work over the levels. */
static void share(long nt, long T, long t, long K, long L, long r[4])
{
    long x0 = t * nt / T + 2 * K, x1 = (t + 1) * nt / T + 2 * K;
    r[0] = t > 0 ? x0 - 2 * L : T > 1 ? 2 * L - 2 : 0;
    r[1] = t == T - 1 ? nt : x1 - 2 * L;
    r[2] = 0;
    r[3] = t == T - 1 && T > 1 ? 2 * L - 2 : 0;
}

/* Spin, then yield the core, until *done reaches c (acquire: its writes are then seen). */
static void wait_for(atomic_long *done, long c)
{
    for (int spins = 0; atomic_load_explicit(done, memory_order_acquire) < c; spins++)
        if (spins > 100)
            sched_yield();
}

/* Wavefront of `levels` steps in one radial sweep.  At sweep position c, level L (step s0 + L)
 * computes ring c - 3 (L - 1).  Its inputs, rings i - 2 .. i + 2 of level L - 1 and ring i of
 * level L - 2 (which it overwrites, the fields alternating), were all made at earlier
 * positions, and no level overwrites at position c a ring that another reads there: level L + 1
 * first overwrites ring i - 2 of level L - 1 at c + 1, and level L - 1 last read ring i of level
 * L - 2 at c - 1.  So a thread may do position c once the threads it depends on (share) have
 * done c - 1; the threads meet only at the end of the block. */
void sq_fd_cd_block(const sq_fd_model *m, double *w, double *wold, const sq_fd_cd *cd,
                    size_t levels, const sq_fd_hook *hook, double *big)
{
    enum { lag = 3, max_threads = 64 };
    long nu = (long)m->nu, nt = (long)m->nt, nl = (long)levels;
    long positions = nu + lag * (nl - 1);
    double sum[SQ_FD_MAX_LEVELS];
    atomic_long done[max_threads];
    for (long l = 0; l < nl; l++)
        big[l] = sum[l] = 0;
    for (int t = 0; t < max_threads; t++)
        atomic_init(&done[t], 0);
#pragma omp parallel if (m->n > 32768)
    {
        long T = omp_get_num_threads(), t = omp_get_thread_num();
        if (T > max_threads || nt < T * (4 * nl + 16)) /* too few columns to share: one thread */
            T = 1;
        double b[SQ_FD_MAX_LEVELS] = {0}, s[SQ_FD_MAX_LEVELS] = {0};
        for (long c = 0; c < positions && t < T; c++) {
            if (t > 0)
                wait_for(&done[t - 1], c);
            if (t == T - 1 && t > 1)
                wait_for(&done[0], c);
            for (long l = 0; l < nl && c - lag * l >= 0; l++) {
                long iu = c - lag * l, r[4];
                /* level l + 1 reads the field level l wrote: w^(s0 + 1) goes over w^(s0 - 1) */
                double *out = l % 2 == 0 ? wold : w;
                if (iu >= nu)
                    continue;
                share(nt, T, t, nl, l + 1, r);
                for (int p = 0; p < 4; p += 2)
                    if (r[p] < r[p + 1]) {
                        cd_cols(m, l % 2 == 0 ? w : wold, out, cd, (size_t)iu, r[p], r[p + 1],
                                &b[l], &s[l]);
                        hook->ring(hook->user, (size_t)l + 1, (size_t)iu, r[p], r[p + 1], out);
                    }
            }
            atomic_store_explicit(&done[t], c + 1, memory_order_release);
        }
#pragma omp critical(sq_fd_cd_block)
        for (long l = 0; l < nl; l++) {
            big[l] = b[l] > big[l] ? b[l] : big[l];
            sum[l] += s[l];
        }
    }
    for (long l = 0; l < nl; l++)
        if (!isfinite(sum[l]))
            big[l] = sum[l];
}
