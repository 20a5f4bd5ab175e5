/* merge.c: the zoom of each onset of instability: a fine friction sweep over one sweep
 * spacing either side of the critical mu, following the mode that turns unstable and its
 * partner, so the coalescence of the pair (mode coupling: Hoffmann, Fischer, Allgaier and
 * Gaul, Mech. Res. Commun. 29, 2002; Kinkaid, O'Reilly and Papadopoulos, J. Sound Vib. 267,
 * 2003) can be seen. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cea_impl.h"

/* Onset tracks (a critical mu inside the range, not unstable at the start) by critical mu. */
static int by_critical(const void *pa, const void *pb, const sq_cea_result *r)
{
    double a = r->tracks[*(const size_t *)pa].critical_mu;
    double b = r->tracks[*(const size_t *)pb].critical_mu;
    return a < b ? -1 : a > b;
}

/* Insertion sort (qsort has no context argument in C11; a handful of onsets). */
static void sort_onsets(size_t *t, size_t n, const sq_cea_result *r)
{
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && by_critical(&t[j - 1], &t[j], r) > 0; j--) {
            size_t x = t[j];
            t[j] = t[j - 1];
            t[j - 1] = x;
        }
}

/* At the window's upper end: the unstable mode nearest the onset frequency, and its partner,
 * the other mode nearest its mirror image -sigma + i omega (for an undamped system the
 * partner is exactly the mirror image).  0 when there is none. */
static int pair_at_top(const sq_cea_step *s, double hz, size_t pick[2])
{
    long u = -1, p = -1;
    double best = INFINITY;
    for (size_t j = 0; j < s->count; j++)
        if (s->modes[j].unstable && fabs(s->modes[j].frequency_hz - hz) < best) {
            best = fabs(s->modes[j].frequency_hz - hz);
            u = (long)j;
        }
    if (u < 0)
        return 0;
    double complex mirror = -s->modes[u].sigma + I * s->modes[u].omega;
    best = INFINITY;
    for (size_t j = 0; j < s->count; j++) {
        double d = cabs(s->modes[j].sigma + I * s->modes[j].omega - mirror);
        if (j != (size_t)u && d < best) {
            best = d;
            p = (long)j;
        }
    }
    if (p < 0)
        return 0;
    pick[0] = (size_t)u;
    pick[1] = (size_t)p;
    return 1;
}

/* The two modes of s that best match either reference shape (MAC): the pair continued from
 * the neighbouring zoom point.  Near the coalescence both members resemble both references,
 * so the pair is found whichever member is which. */
static int pair_by_mac(const sq_cea_step *s, const double complex *ref, size_t dim,
                       size_t pick[2])
{
    double best[2] = {-1, -1};
    long at[2] = {-1, -1};
    for (size_t j = 0; j < s->count; j++) {
        const double complex *v = s->vectors + j * s->dim;
        double m = fmax(sq_mac(ref, v, dim), sq_mac(ref + dim, v, dim));
        if (m > best[0]) {
            best[1] = best[0], at[1] = at[0];
            best[0] = m, at[0] = (long)j;
        } else if (m > best[1]) {
            best[1] = m, at[1] = (long)j;
        }
    }
    if (at[1] < 0)
        return 0;
    pick[0] = (size_t)at[0];
    pick[1] = (size_t)at[1];
    return 1;
}

static sq_status merge_alloc(sq_ctx *ctx, sq_cea_merge *m, size_t count)
{
    m->mu = sq_calloc(ctx, count, sizeof *m->mu);
    for (int i = 0; i < 2; i++) {
        m->hz[i] = sq_calloc(ctx, count, sizeof *m->hz[i]);
        m->sigma[i] = sq_calloc(ctx, count, sizeof *m->sigma[i]);
        m->unstable[i] = sq_calloc(ctx, count, 1);
    }
    if (!m->mu || !m->hz[0] || !m->hz[1] || !m->sigma[0] || !m->sigma[1] || !m->unstable[0] ||
        !m->unstable[1])
        return SQ_ERR_NOMEM;
    m->count = count;
    return SQ_OK;
}

/* Follow the pair of one onset from the window's top down to its bottom (where the pair is
 * defined by the unstable mode, above the onset).  *found = 0 when it cannot be followed. */
static sq_status follow(sq_ctx *ctx, sq_cea_solver *s, sq_cea_merge *m, int *found)
{
    const sq_cea_options *o = s->opt;
    double h = (o->mu_stop - o->mu_start) / (double)(o->mu_count - 1);
    double lo = fmax(o->mu_start, m->critical_mu - h);
    double hi = fmin(o->mu_stop, m->critical_mu + h);
    size_t P = o->merge_points < 3 ? 3 : o->merge_points;
    sq_status st = merge_alloc(ctx, m, P);
    double complex *ref = NULL;
    *found = 0;
    for (size_t q = P; st == SQ_OK && q-- > 0;) {
        /* mu_c itself is the middle point, also where the window is clipped by the range
         * (then the two halves have different spacings). */
        size_t mid = P / 2;
        double mu = q <= mid ? lo + (m->critical_mu - lo) * (double)q / (double)mid
                             : m->critical_mu + (hi - m->critical_mu) * (double)(q - mid) /
                                                    (double)(P - 1 - mid);
        sq_cea_step step;
        st = sq_cea_solve_at(ctx, s, mu, &step);
        if (st != SQ_OK)
            break;
        size_t pick[2];
        int ok = ref ? pair_by_mac(&step, ref, step.dim, pick)
                     : pair_at_top(&step, m->critical_hz, pick);
        if (ok && !ref) {
            ref = sq_calloc(ctx, 2 * step.dim, sizeof *ref);
            if (!ref)
                st = SQ_ERR_NOMEM;
        }
        if (ok && st == SQ_OK) {
            const sq_cea_mode *a = &step.modes[pick[0]], *b = &step.modes[pick[1]];
            int swap = a->unstable || b->unstable ? b->sigma > a->sigma
                                                  : b->frequency_hz < a->frequency_hz;
            if (swap) {
                const sq_cea_mode *t = a;
                a = b;
                b = t;
                size_t x = pick[0];
                pick[0] = pick[1];
                pick[1] = x;
            }
            m->mu[q] = mu;
            m->hz[0][q] = a->frequency_hz, m->sigma[0][q] = a->sigma;
            m->hz[1][q] = b->frequency_hz, m->sigma[1][q] = b->sigma;
            m->unstable[0][q] = (unsigned char)a->unstable;
            m->unstable[1][q] = (unsigned char)b->unstable;
            for (int i = 0; i < 2; i++)
                memcpy(ref + (size_t)i * step.dim, step.vectors + pick[i] * step.dim,
                       step.dim * sizeof *ref);
        }
        sq_cea_step_free(&step);
        if (!ok)
            break;
        if (q == 0)
            *found = 1;
    }
    free(ref);
    return st;
}

/* Which real modes merge (reduced): the two basis modes of largest combined participation
 * in the pair (the unstable mode and its partner, the mode nearest its mirror image) at the
 * first sweep step where the track is unstable, lower frequency first.  Past the merge each
 * member is a mixture of the same two real modes (a doublet's pair: two travelling waves of
 * its sine and cosine modes), so the pair's summed shares name them. */
static void origins(const sq_cea_result *r, sq_cea_merge *m)
{
    m->basis_mode[0] = m->basis_mode[1] = -1;
    m->basis_share[0] = m->basis_share[1] = NAN;
    if (r->method != SQ_CEA_REDUCED)
        return;
    for (size_t k = 0; k < r->nsteps; k++) {
        const sq_cea_step *s = &r->steps[k];
        for (size_t j = 0; j < s->count; j++) {
            if (s->modes[j].track != m->track || !s->modes[j].unstable)
                continue;
            size_t pick[2];
            if (!pair_at_top(s, s->modes[j].frequency_hz, pick))
                return;
            size_t id[2 * SQ_CEA_TOP];
            double share[2 * SQ_CEA_TOP];
            size_t n = 0;
            for (int i = 0; i < 2; i++)
                for (int t = 0; t < SQ_CEA_TOP; t++) {
                    const sq_cea_mode *x = &s->modes[pick[i]];
                    size_t u = 0;
                    while (u < n && id[u] != x->top[t])
                        u++;
                    if (u == n)
                        id[n] = x->top[t], share[n++] = 0;
                    share[u] += 0.5 * x->top_share[t];
                }
            size_t best[2] = {0, 0};
            for (size_t u = 1; u < n; u++)
                if (share[u] > share[best[0]])
                    best[0] = u;
            best[1] = best[0] == 0 ? 1 : 0;
            for (size_t u = 0; u < n; u++)
                if (u != best[0] && share[u] > share[best[1]])
                    best[1] = u;
            if (n < 2)
                return;
            int lo = r->basis_hz[id[best[1]]] < r->basis_hz[id[best[0]]];
            for (int i = 0; i < 2; i++) {
                size_t u = best[lo ? 1 - i : i];
                m->basis_mode[i] = (long)id[u];
                m->basis_share[i] = share[u];
            }
            return;
        }
    }
}

void sq_cea_merge_free(sq_cea_merge *m)
{
    free(m->mu);
    for (int i = 0; i < 2; i++) {
        free(m->hz[i]);
        free(m->sigma[i]);
        free(m->unstable[i]);
    }
    memset(m, 0, sizeof *m);
}

sq_status sq_cea_merges(sq_ctx *ctx, sq_cea_solver *s, sq_cea_result *r)
{
    size_t n = 0;
    for (size_t t = 0; t < r->ntracks; t++)
        n += !isnan(r->tracks[t].critical_mu) && !r->tracks[t].unstable_at_start;
    if (n == 0 || s->opt->mu_count < 2)
        return SQ_OK;
    size_t *order = sq_calloc(ctx, n, sizeof *order);
    r->merges = sq_calloc(ctx, n, sizeof *r->merges);
    if (!order || !r->merges) {
        free(order);
        return SQ_ERR_NOMEM;
    }
    n = 0;
    for (size_t t = 0; t < r->ntracks; t++)
        if (!isnan(r->tracks[t].critical_mu) && !r->tracks[t].unstable_at_start)
            order[n++] = t;
    sort_onsets(order, n, r);
    sq_status st = SQ_OK;
    for (size_t k = 0; k < n && st == SQ_OK; k++) {
        sq_cea_merge *m = &r->merges[r->nmerges];
        m->track = order[k];
        m->critical_mu = r->tracks[order[k]].critical_mu;
        m->critical_hz = r->tracks[order[k]].critical_hz;
        int found = 0;
        r->nmerges++; /* owned by r from here, so sq_cea_result_free frees it */
        origins(r, m);
        st = follow(ctx, s, m, &found);
        if (st == SQ_OK && !found) {
            sq_cea_merge_free(m); /* the pair could not be followed: leave it out */
            r->nmerges--;
        }
    }
    free(order);
    return st;
}
