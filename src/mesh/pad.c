/* pad.c: brake pads meshed against a rotor mesh: an annular sector of lining and
 * backplate whose radii and arc snap to the rotor's element lines, so that the contact face
 * shares the rotor's ring lattice (conforming meshes), one quadratic (two linear) element
 * through each layer. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh_impl.h"

void sq_mesh_pad_mesh_free(sq_mesh_pad_mesh *p)
{
    if (!p)
        return;
    void *blocks[] = {p->id, p->xyz, p->conn};
    for (size_t k = 0; k < sizeof blocks / sizeof blocks[0]; k++)
        free(blocks[k]);
    memset(p, 0, sizeof *p);
}

int sq_mesh_pad_node(const sq_mesh_pad_mesh *p, long i, long j, long k)
{
    return p->id[(i * p->nJ + j) * p->nK + k];
}

sq_status sq_mesh_pad_build(sq_ctx *ctx, const sq_mesh *dm, const sq_disc *d,
                            const sq_mesh_pad *pad, sq_mesh_pad_mesh *p)
{
    memset(p, 0, sizeof *p);
    const signed char(*hex_nat)[3] = sq_mesh_hex_nodes(); /* xi = r, eta = theta, zeta = z */
    int q = dm->order;
    long ring_el_r = ((long)dm->ring_nr - 1) / q, NT = (long)dm->ring_nt / q;
    /* Snap the radii and the arc to the disc's element lines (conforming meshes). */
    long er0 = 0, er1 = ring_el_r;
    double best0 = INFINITY, best1 = INFINITY;
    for (long e = 0; e <= ring_el_r; e++) {
        double r = dm->ring_r[q * e];
        if (fabs(r - pad->inner_radius) < best0)
            best0 = fabs(r - pad->inner_radius), er0 = e;
        if (fabs(r - pad->outer_radius) < best1)
            best1 = fabs(r - pad->outer_radius), er1 = e;
    }
    double dth = 360.0 / (double)NT;
    long et0 = lround((pad->angle_deg - 0.5 * pad->arc_deg) / dth);
    long et1 = lround((pad->angle_deg + 0.5 * pad->arc_deg) / dth);
    if (er1 <= er0 || et1 <= et0)
        return sq_error(ctx, SQ_ERR_INPUT,
                        "mesh: the pad at %g deg (%g - %g m, arc %g deg) covers no element of "
                        "the disc mesh (%ld radial x %ld circumferential elements): refine "
                        "[mesh] or enlarge the pad", pad->angle_deg, pad->inner_radius,
                        pad->outer_radius, pad->arc_deg, ring_el_r, NT);
    /* Through the thickness: lining and backplate, one quadratic (two linear) element each. */
    long per = q == 1 ? 2 : 1;
    p->nel_r = er1 - er0;
    p->nel_t = et1 - et0;
    p->nel_z = 2 * per;
    p->nI = q * p->nel_r + 1;
    p->nK = q * p->nel_t + 1;
    p->nJ = q * p->nel_z + 1;
    p->I0 = q * er0;
    p->K0 = q * et0;
    double tl = pad->lining_thickness, tb = pad->backplate_thickness;
    double zb[5]; /* element boundaries, ascending */
    if (pad->side > 0) {
        for (long e = 0; e <= per; e++)
            zb[e] = d->thickness + tl * (double)e / (double)per;
        for (long e = 1; e <= per; e++)
            zb[per + e] = d->thickness + tl + tb * (double)e / (double)per;
        p->lining_lo = 0;
        p->lining_hi = per;
        p->contact_j = 0;
        p->back_j = p->nJ - 1;
    } else {
        for (long e = 0; e <= per; e++)
            zb[e] = -(tl + tb) + tb * (double)e / (double)per;
        for (long e = 1; e <= per; e++)
            zb[per + e] = -tl + tl * (double)e / (double)per;
        p->lining_lo = per;
        p->lining_hi = 2 * per;
        p->contact_j = p->nJ - 1;
        p->back_j = 0;
    }
    size_t nlat = (size_t)(p->nI * p->nJ * p->nK);
    p->id = sq_calloc(ctx, nlat, sizeof *p->id);
    if (!p->id)
        return SQ_ERR_NOMEM;
    for (long i = 0; i < p->nI; i++)
        for (long j = 0; j < p->nJ; j++)
            for (long k = 0; k < p->nK; k++) {
                int odd = (int)(i % 2) + (int)(j % 2) + (int)(k % 2);
                p->id[(i * p->nJ + j) * p->nK + k] = q == 1 || odd <= 1 ? (int)p->nnodes++ : -1;
            }
    p->nelems = (size_t)(p->nel_r * p->nel_t * p->nel_z);
    int npe = q == 1 ? 8 : 20;
    p->nodes_per_elem = npe;
    p->xyz = sq_calloc(ctx, 3 * p->nnodes, sizeof *p->xyz);
    p->conn = sq_calloc(ctx, p->nelems * (size_t)npe, sizeof *p->conn);
    if (!p->xyz || !p->conn)
        return SQ_ERR_NOMEM;
    for (long i = 0; i < p->nI; i++) {
        double r = dm->ring_r[p->I0 + i];
        for (long j = 0; j < p->nJ; j++) {
            double z = j % q ? 0.5 * (zb[j / q] + zb[j / q + 1]) : zb[j / q];
            for (long k = 0; k < p->nK; k++) {
                int n = p->id[(i * p->nJ + j) * p->nK + k];
                if (n < 0)
                    continue;
                double t = 2 * SQ_PI * (double)(p->K0 + k) / (double)dm->ring_nt;
                p->xyz[3 * n] = r * cos(t);
                p->xyz[3 * n + 1] = r * sin(t);
                p->xyz[3 * n + 2] = z;
            }
        }
    }
    size_t e = 0;
    for (long er = 0; er < p->nel_r; er++)
        for (long ez = 0; ez < p->nel_z; ez++)
            for (long et = 0; et < p->nel_t; et++, e++)
                for (int a = 0; a < npe; a++) {
                    long i = q * er + (hex_nat[a][0] + 1) * q / 2;
                    long k = q * et + (hex_nat[a][1] + 1) * q / 2;
                    long j = q * ez + (hex_nat[a][2] + 1) * q / 2;
                    p->conn[e * (size_t)npe + (size_t)a] = p->id[(i * p->nJ + j) * p->nK + k];
                }
    return SQ_OK;
}
