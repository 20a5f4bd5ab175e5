/* compile_emit.c: C source for the all-slip RK4 stretch of one model, straight-line code
 * with the model's structure (which dofs each term couples) written out and its values read
 * from a coefficient array, the way modelling tools compile a declared model (Fritzson,
 * Principles of Object-Oriented Modeling and Simulation with Modelica, 2004, ch. 17).  The
 * arithmetic is that of dyn_accel_n and rk4_step (Hairer et al., Table 1.2). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dyn_compile.h"

static void put(dyn_source *src, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void put(dyn_source *src, const char *fmt, ...)
{
    if (src->fail)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = src->cap - src->len;
        int k = src->text ? vsnprintf(src->text + src->len, room, fmt, ap) : -1;
        va_end(ap);
        if (k >= 0 && (size_t)k < room) {
            src->len += (size_t)k;
            return;
        }
        size_t cap = src->cap ? 2 * src->cap : 16384;
        while (k >= 0 && cap - src->len <= (size_t)k)
            cap *= 2;
        char *t = sq_realloc(src->ctx, src->text, cap, 1);
        if (!t) {
            src->fail = 1;
            return;
        }
        src->text = t;
        src->cap = cap;
    }
}

/* Index of the next coefficient (of value v) in the array the code reads.  Stages 2-4
 * replay stage 1's sequence of coefficients, so they read the same entries. */
static size_t coef(dyn_source *src, double v)
{
    if (src->fail)
        return 0;
    if (src->replay)
        return src->cursor++;
    if (src->np == src->pcap) {
        size_t cap = src->pcap ? 2 * src->pcap : 64;
        double *p = sq_realloc(src->ctx, src->p, cap, sizeof *p);
        if (!p) {
            src->fail = 1;
            return 0;
        }
        src->p = p;
        src->pcap = cap;
    }
    src->p[src->np] = v;
    return src->np++;
}

/* `before`, then the sum (lead + sum_j row[j] q{s}_j) over the nonzero entries of a dense row
 * of n (q: 'x' or 'v'; lead: a coefficient index, or -1 for none) in parentheses; nothing
 * at all when there is no term.  Returns 1 when something was written. */
static int put_sum(dyn_source *src, const char *before, long lead, const double *row, int n,
                   char q, int s)
{
    int any = 0;
    if (lead >= 0) {
        put(src, "%s(p[%ld]", before, lead);
        any = 1;
    }
    for (int j = 0; j < n; j++)
        if (row[j] != 0) {
            size_t k = coef(src, row[j]);
            if (any)
                put(src, " + ");
            else
                put(src, "%s(", before);
            put(src, "p[%zu] * %c%d_%d", k, q, s, j);
            any = 1;
        }
    if (any)
        put(src, ")");
    return any;
}

/* Accelerations a{s}_i of stage s from the state x{s}_j, v{s}_j, as dyn_accel_n computes
 * them with every contact slipping: the displacement and velocity columns in two sums. */
static void put_stage(dyn_source *src, const dyn_sys *S, int s)
{
    const int n = S->n;
    double *rx = src->row, *rv = src->row + n;
    src->replay = s > 1;
    src->cursor = 0;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            rx[j] = S->KC[(size_t)j * n + i];
            rv[j] = S->KC[(size_t)(n + j) * n + i];
        }
        put(src, "        double a%d_%d = ", s, i);
        const long lead = S->a0[i] != 0 ? (long)coef(src, S->a0[i]) : -1;
        const int any = put_sum(src, "", lead, rx, n, 'x', s);
        if (!put_sum(src, any ? " + " : "", -1, rv, n, 'v', s) && !any)
            put(src, "0.0");
        put(src, ";\n");
    }
    for (int q = 0; q < S->n3; q++) {
        const int a = S->ca[q], b = S->cb[q];
        const size_t ka = coef(src, S->ck3[q] * S->invm[a]);
        put(src, "        { double d = x%d_%d", s, a);
        if (b < n)
            put(src, " - x%d_%d", s, b);
        put(src, "; d = d * d * d; a%d_%d -= p[%zu] * d;", s, a, ka);
        if (b < n) {
            const size_t kb = coef(src, S->ck3[q] * S->invm[b]);
            put(src, " a%d_%d += p[%zu] * d;", s, b, kb);
        }
        put(src, " }\n");
    }
    for (int c = 0; c < S->nc; c++) {
        const dyn_contact *ct = &S->c[c];
        const double *nl = S->NL + (size_t)c * 2 * n;
        put(src, "        double N%d_%d = ", s, c);
        put_sum(src, "", (long)coef(src, ct->preload), nl, n, 'x', s);
        put_sum(src, " + ", -1, nl + n, n, 'v', s);
        put(src, ";\n");
        for (int q = 0; q < ct->nterm; q++) {
            const dyn_term *t = &ct->term[q];
            const size_t k = coef(src, t->k3);
            put(src, "        { double d = x%d_%d", s, t->a);
            if (t->b < n)
                put(src, " - x%d_%d", s, t->b);
            put(src, "; N%d_%d += p[%zu] * (d * d * d); }\n", s, c, k);
        }
        put(src, "        double r%d_%d = p[%zu]", s, c, coef(src, ct->speed));
        if (ct->c < n)
            put(src, " + v%d_%d", s, ct->c);
        put(src, " - v%d_%d;\n", s, ct->s);
        if (ct->affine) {
            const size_t k0 = coef(src, ct->mu0), k1 = coef(src, ct->mu1);
            put(src, "        double m%d_%d = p[%zu] + p[%zu] * r%d_%d;\n", s, c, k0, k1, s, c);
        } else { /* stribeck */
            const size_t k0 = coef(src, ct->mu_k), k1 = coef(src, ct->mu_s - ct->mu_k),
                         k2 = coef(src, ct->v_s);
            put(src, "        double m%d_%d = p[%zu] + p[%zu] * exp(-fabs(r%d_%d) / p[%zu]);\n",
                s, c, k0, k1, s, c, k2);
        }
        put(src, "        double f%d_%d = m%d_%d * (N%d_%d > 0 ? N%d_%d : 0) * dir%d;\n", s, c, s,
            c, s, c, s, c, c);
        put(src, "        a%d_%d += f%d_%d * p[%zu];\n", s, ct->s, s, c,
            coef(src, S->invm[ct->s]));
        if (ct->c < n)
            put(src, "        a%d_%d -= f%d_%d * p[%zu];\n", s, ct->c, s, c,
                coef(src, S->invm[ct->c]));
    }
}

/* Stage s + 1's state from the step's start and stage s: x + c v_s, v + c a_s. */
static void put_next(dyn_source *src, int n, int s, const char *c)
{
    for (int i = 0; i < n; i++)
        put(src, "        double x%d_%d = x1_%d + %s * v%d_%d, v%d_%d = v1_%d + %s * a%d_%d;\n",
            s + 1, i, i, c, s, i, s + 1, i, i, c, s, i);
}

int dyn_compilable(const dyn_sys *S)
{
    if (S->ntf > 0 || S->n > DYN_COMPILE_MAX_DOF)
        return 0;
    for (int c = 0; c < S->nc; c++)
        if (!S->c[c].affine && S->c[c].law != SQ_DYN_LAW_STRIBECK)
            return 0;
    return 1;
}

int dyn_emit(sq_ctx *ctx, const dyn_sys *S, dyn_source *src)
{
    const int n = S->n;
    memset(src, 0, sizeof *src);
    src->ctx = ctx;
    src->row = sq_malloc(ctx, 2 * (size_t)n + 1, sizeof *src->row);
    if (!src->row)
        return -1;
    put(src, "/* squeal: the sliding equations of a lumped model, RK4 while every contact slips "
             "(generated) */\n#include <math.h>\n"
             "long " DYN_COMPILE_SYMBOL "(const double *restrict p, double *restrict y, double h, "
             "long k, long kend,\n                 const double *restrict dir)\n{\n"
             "    const double hh = 0.5 * h, h6 = h / 6.0;\n");
    for (int i = 0; i < n; i++)
        put(src, "    double x1_%d = y[%d], v1_%d = y[%d];\n", i, i, i, n + 1 + i);
    for (int c = 0; c < S->nc; c++)
        put(src, "    const double dir%d = dir[%d];\n", c, c);
    put(src, "    for (; k < kend; k++) {\n");
    put_stage(src, S, 1);
    /* a contact that must change mode (rk4.c's trigger) ends the stretch before the step */
    for (int c = 0; c < S->nc; c++)
        put(src, "        if (!(N1_%d > 0) || r1_%d * dir%d <= 0)\n            break;\n", c, c, c);
    put_next(src, n, 1, "hh");
    put_stage(src, S, 2);
    put_next(src, n, 2, "hh");
    put_stage(src, S, 3);
    put_next(src, n, 3, "h");
    put_stage(src, S, 4);
    for (int i = 0; i < n; i++)
        put(src, "        x1_%d += h6 * (v1_%d + 2.0 * (v2_%d + v3_%d) + v4_%d);\n"
                 "        v1_%d += h6 * (a1_%d + 2.0 * (a2_%d + a3_%d) + a4_%d);\n",
            i, i, i, i, i, i, i, i, i, i);
    /* the blow-up check of rk4.c, every 64 steps */
    put(src, "        if ((k & 63) == 63) {\n            double big = 0;\n");
    for (int i = 0; i < n; i++)
        put(src, "            big = fmax(big, fmax(fabs(x1_%d), fabs(v1_%d)));\n", i, i);
    put(src, "            if (!(big < %.17g)) {\n                k++;\n                break;\n"
             "            }\n        }\n    }\n", DYN_BLOWUP);
    for (int i = 0; i < n; i++)
        put(src, "    y[%d] = x1_%d;\n    y[%d] = v1_%d;\n", i, i, n + 1 + i, i);
    put(src, "    return k;\n}\n");
    return src->fail ? -1 : 0;
}

void dyn_source_clear(dyn_source *src)
{
    free(src->text);
    free(src->p);
    free(src->row);
    memset(src, 0, sizeof *src);
}
