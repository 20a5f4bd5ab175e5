/* uff_read55.c: reader of UFF dataset 55 (data at nodes: normal and complex mode shapes),
 * after the SDRC "Universal File Datasets Summary" record layout. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ema_impl.h"
#include "uff_impl.h"

sq_status uff_read55(uff_scan *s, sq_uff_file *f)
{
    for (int i = 0; i < 5; i++)
        if (!uff_next_line(s) || uff_is_delim(s->cur))
            return uff_fail(s, "ID line %d missing (truncated dataset)", i + 1);
    double r6[6];
    if (!uff_next_line(s) || uff_numbers(s->cur, r6, 6) != 6)
        return uff_fail(s, "record 6: expected model type, analysis type, data characteristic, "
                           "specific data type, data type, values per node");
    int analysis, dtype, ndv;
    sq_status st = uff_int(s, r6[1], INT_MIN, INT_MAX, "record 6: analysis type", &analysis);
    if (!st)
        st = uff_int(s, r6[4], INT_MIN, INT_MAX, "record 6: data type", &dtype);
    if (!st)
        st = uff_int(s, r6[5], INT_MIN, INT_MAX, "record 6: values per node", &ndv);
    if (st)
        return st;
    if (dtype != 2 && dtype != 4 && dtype != 5 && dtype != 6)
        return uff_fail(s, "record 6: data type %d: accepted 2, 4 (real) or 5, 6 (complex)",
                        dtype);
    if (ndv < 1 || ndv > 64)
        return uff_fail(s, "record 6: values per node %d must be 1..64", ndv);
    int cplx = dtype >= 5;
    double r7[2];
    if (!uff_next_line(s) || uff_numbers(s->cur, r7, 2) < 2)
        return uff_fail(s, "record 7: expected the numbers of integer and real values");
    int nint, nreal;
    st = uff_int(s, r7[0], INT_MIN, INT_MAX, "record 7: number of integer values", &nint);
    if (!st)
        st = uff_int(s, r7[1], INT_MIN, INT_MAX, "record 7: number of real values", &nreal);
    if (st)
        return st;
    if (nint < 0 || nint > 64 || nreal < 0 || nreal > 64)
        return uff_fail(s, "record 7: %d integer and %d real values: accepted 0..64", nint, nreal);
    /* The integers (load case, mode number, ...) follow on the same and next lines. */
    double ints[72];
    int have = uff_numbers(s->cur, ints, 72) - 2;
    if (have < nint) {
        st = uff_read_values(s, ints + 2 + have, (size_t)(nint - have), "integers");
        if (st)
            return st;
    }
    double reals[64] = {0};
    st = nreal ? uff_read_values(s, reals, (size_t)nreal, "real values") : SQ_OK;
    if (st)
        return st;
    sq_uff_shape sh = {0};
    if (analysis == 2) {
        double w = (2 * SQ_PI) * reals[0], z = reals[2];
        sh.lambda = -z * w + I * w * sqrt(fmax(0.0, 1 - z * z));
    } else if (analysis == 3) {
        sh.lambda = reals[0] + I * reals[1];
    }
    size_t cap = 0;
    double vals[128];
    int per = ndv * (cplx ? 2 : 1);
    for (;;) {
        if (!uff_next_line(s)) {
            st = uff_fail(s, "file ends before the closing -1 (truncated dataset)");
            break;
        }
        if (uff_is_delim(s->cur))
            break;
        double nodev[2];
        int k = uff_numbers(s->cur, nodev, 2);
        if (k == 0)
            continue;
        if (k != 1) {
            st = uff_fail(s, "expected a node number line");
            break;
        }
        int node;
        if ((st = uff_int(s, nodev[0], INT_MIN, INT_MAX, "node number", &node)) ||
            (st = uff_read_values(s, vals, (size_t)per, "node values")))
            break;
        if (sh.nnodes == cap) {
            cap = cap ? 2 * cap : 16;
            int *gn = sq_realloc(s->ctx, sh.nodes, cap, sizeof *gn);
            double complex *gv = gn ? sq_realloc(s->ctx, sh.value, cap * 3, sizeof *gv) : NULL;
            if (gn)
                sh.nodes = gn;
            if (!gv) {
                st = sq_error(s->ctx, SQ_ERR_NOMEM, "out of memory");
                break;
            }
            sh.value = gv;
        }
        sh.nodes[sh.nnodes] = node;
        for (int c = 0; c < 3; c++)
            sh.value[sh.nnodes * 3 + (size_t)c] =
                c < ndv ? (cplx ? vals[2 * c] + I * vals[2 * c + 1] : vals[c]) : 0;
        sh.nnodes++;
    }
    sq_uff_shape *grown = st ? NULL : sq_realloc(s->ctx, f->shapes, f->nshapes + 1, sizeof *grown);
    if (!grown) {
        free(sh.nodes);
        free(sh.value);
        return st ? st : sq_error(s->ctx, SQ_ERR_NOMEM, "out of memory");
    }
    f->shapes = grown;
    f->shapes[f->nshapes++] = sh;
    return SQ_OK;
}
