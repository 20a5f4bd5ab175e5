/* select.c: choosing the physical poles of a stabilisation diagram, automatically (clusters
 * of fully stable poles that persist over the model orders, as in the automated PolyMAX
 * interpretation of Peeters et al. 2004) or by the user's frequencies. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ema_impl.h"

static int cmp_pole_freq(const void *a, const void *b)
{
    const sq_ema_pole *p = a, *q = b;
    return (p->freq_hz > q->freq_hz) - (p->freq_hz < q->freq_hz);
}

static sq_status add_sel(sq_ctx *ctx, sq_ema_stab *stab, const sq_ema_pole *p)
{
    sq_ema_pole *g = sq_realloc(ctx, stab->sel, stab->nsel + 1, sizeof *g);
    if (!g)
        return sq_error(ctx, SQ_ERR_NOMEM, "out of memory");
    stab->sel = g;
    stab->sel[stab->nsel++] = *p;
    return SQ_OK;
}

/* Distinct orders among n poles (which hold few orders: count by marking). */
static size_t distinct_orders(const sq_ema_pole *p, size_t n)
{
    size_t count = 0;
    for (size_t i = 0; i < n; i++) {
        int seen = 0;
        for (size_t j = 0; j < i && !seen; j++)
            seen = p[j].order == p[i].order;
        count += !seen;
    }
    return count;
}

sq_status sq_ema_select_auto(sq_ctx *ctx, const sq_ema_lscf_options *opt, sq_ema_stab *stab)
{
    free(stab->sel);
    stab->sel = NULL;
    stab->nsel = 0;
    size_t n = 0;
    sq_ema_pole *s = sq_calloc(ctx, stab->npoles ? stab->npoles : 1, sizeof *s);
    double *tmp = sq_calloc(ctx, stab->npoles ? stab->npoles : 1, sizeof *tmp);
    if (!s || !tmp) {
        free(s);
        free(tmp);
        return SQ_ERR_NOMEM;
    }
    for (size_t i = 0; i < stab->npoles; i++)
        if ((stab->poles[i].flags & SQ_EMA_STAB_ALL) == SQ_EMA_STAB_ALL)
            s[n++] = stab->poles[i];
    qsort(s, n, sizeof *s, cmp_pole_freq);
    size_t need = (size_t)ceil(opt->min_fraction * stab->norders);
    if (need < 3)
        need = 3;
    sq_status st = SQ_OK;
    /* A cluster grows while each next pole is within tol_freq of the cluster's first. */
    for (size_t a = 0; a < n && !st;) {
        size_t b = a + 1;
        while (b < n && s[b].freq_hz - s[a].freq_hz <= opt->tol_freq * s[a].freq_hz)
            b++;
        if (distinct_orders(s + a, b - a) >= need) {
            for (size_t i = a; i < b; i++)
                tmp[i - a] = s[i].freq_hz;
            double med = ema_median(tmp, b - a);
            size_t best = a;
            for (size_t i = a; i < b; i++) {
                double di = fabs(s[i].freq_hz - med), db = fabs(s[best].freq_hz - med);
                if (di < db || (di == db && s[i].order > s[best].order))
                    best = i;
            }
            st = add_sel(ctx, stab, &s[best]);
        }
        a = b;
    }
    free(s);
    free(tmp);
    if (!st && stab->nsel == 0)
        st = sq_error(ctx, SQ_ERR_NOCONV, "automatic pole selection found no pole stable in "
                      "frequency, damping and vector at >= %zu of the %d model orders; raise "
                      "the highest model order (order_max), widen the band, or select poles by "
                      "frequency", need, stab->norders);
    return st;
}

sq_status sq_ema_select_manual(sq_ctx *ctx, sq_ema_stab *stab, const double *freq_hz, size_t n)
{
    free(stab->sel);
    stab->sel = NULL;
    stab->nsel = 0;
    for (size_t q = 0; q < n; q++) {
        double f = freq_hz[q];
        const sq_ema_pole *best = NULL;
        for (size_t i = 0; i < stab->npoles; i++) {
            const sq_ema_pole *p = &stab->poles[i];
            if (fabs(p->freq_hz - f) > 0.05 * f)
                continue;
            if (!best) {
                best = p;
                continue;
            }
            int ps = (p->flags & SQ_EMA_STAB_ALL) == SQ_EMA_STAB_ALL;
            int bs = (best->flags & SQ_EMA_STAB_ALL) == SQ_EMA_STAB_ALL;
            if (ps != bs) {
                if (ps)
                    best = p;
                continue;
            }
            if (p->order != best->order) {
                if (p->order > best->order)
                    best = p;
                continue;
            }
            if (fabs(p->freq_hz - f) < fabs(best->freq_hz - f))
                best = p;
        }
        if (!best)
            return sq_error(ctx, SQ_ERR_INPUT, "selected frequency %g Hz: no physical pole within 5%% of it "
                            "at any model order", f);
        sq_status st = add_sel(ctx, stab, best);
        if (st)
            return st;
    }
    return SQ_OK;
}
