/* inp.c: the model as a CalculiX/Abaqus input deck (ccx manual 2.20, sec. 6.2.9 C3D20,
 * 7.52 *FREQUENCY): nodes, C3D8/C3D20 elements, the fixed nodes, material and a
 * frequency step, so that `ccx` solves exactly the model squeal solves. */
#include <stdio.h>
#include <string.h>

#include "squeal/sq_core.h"
#include "fem_impl.h"

/* ccx reads at most 20 characters a number: the most digits that fit. */
static const char *num(char *buf, double v)
{
    for (int digits = 17; digits > 6; digits--) {
        snprintf(buf, 32, "%.*g", digits, v);
        if (strlen(buf) <= 20)
            break;
    }
    return buf;
}

sq_status sq_fem_write_inp(sq_ctx *ctx, const char *path, const sq_mesh *mesh,
                           const sq_material *mat, size_t nmodes)
{
    sq_output o;
    sq_status st = sq_output_open(ctx, path, &o);
    if (st != SQ_OK)
        return st;
    FILE *f = o.fp;
    int npe = mesh->nodes_per_elem;
    fprintf(f, "*HEADING\nsqueal %s: %zu nodes, %zu C3D%d elements (SI units)\n", SQ_VERSION,
            mesh->nnodes, mesh->nelems, npe);
    fprintf(f, "*NODE, NSET=NALL\n");
    char b0[32], b1[32], b2[32];
    for (size_t n = 0; n < mesh->nnodes; n++)
        fprintf(f, "%zu, %s, %s, %s\n", n + 1, num(b0, mesh->xyz[3 * n]),
                num(b1, mesh->xyz[3 * n + 1]), num(b2, mesh->xyz[3 * n + 2]));
    fprintf(f, "*ELEMENT, TYPE=C3D%d, ELSET=EALL\n", npe);
    for (size_t e = 0; e < mesh->nelems; e++) {
        fprintf(f, "%zu", e + 1);
        for (int a = 0; a < npe; a++) /* at most 16 entries a line; ',' continues */
            fprintf(f, "%s%d", a == 15 ? ",\n" : ", ", mesh->conn[e * (size_t)npe + (size_t)a] + 1);
        fputc('\n', f);
    }
    size_t nfixed = 0;
    for (size_t n = 0; n < mesh->nnodes; n++)
        if (mesh->fixed[n]) {
            if (nfixed == 0)
                fprintf(f, "*NSET, NSET=FIXED\n");
            fprintf(f, "%zu%s", n + 1, ++nfixed % 16 ? ", " : ",\n");
        }
    if (nfixed) {
        if (nfixed % 16)
            fputc('\n', f);
        fprintf(f, "*BOUNDARY\nFIXED, 1, 3\n");
    }
    fprintf(f, "*MATERIAL, NAME=ROTOR\n*ELASTIC\n%s, %s\n", num(b0, mat->youngs_modulus),
            num(b1, mat->poisson_ratio));
    fprintf(f, "*DENSITY\n%s\n", num(b2, mat->density));
    fprintf(f, "*SOLID SECTION, ELSET=EALL, MATERIAL=ROTOR\n");
    /* Free-free: ccx would factorise the singular K at shift 0; rigid modes come first. */
    fprintf(f, "*STEP\n*FREQUENCY\n%zu\n*END STEP\n", nmodes + (nfixed ? 0 : 6));
    if (ferror(f)) {
        sq_output_abort(&o);
        return sq_error(ctx, SQ_ERR_IO, "%s: write failed", path);
    }
    return sq_output_commit(ctx, &o);
}
