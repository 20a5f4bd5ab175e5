/* vtk.c: complex mode shapes of the unstable modes as a VTK unstructured grid (.vtu, ASCII;
 * VTK File Formats, Kitware): the real displacement Re(phi e^{i phase}) at several phases. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cea_impl.h"
#include "squeal/sq_core.h"

/* The step of largest instability index (the most unstable state in the sweep). */
static size_t worst_step(const sq_cea_result *r)
{
    size_t best = 0;
    for (size_t k = 1; k < r->nsteps; k++)
        if (r->steps[k].instability_index > r->steps[best].instability_index)
            best = k;
    return best;
}

sq_status sq_cea_write_vtk(sq_ctx *ctx, const char *path, const sq_cea_system *sys,
                           const sq_cea_result *r, int phases)
{
    if (sys->nnodes == 0 || !sys->coords)
        return sq_error(ctx, SQ_ERR_INPUT, "cea: mode shapes need a model with geometry "
                        "(the disc-pad model); a [matrices] model has none");
    if (r->nsteps == 0)
        return sq_error(ctx, SQ_ERR_INPUT, "cea: no sweep step to write");
    if (phases < 1)
        phases = 1;
    size_t k = worst_step(r);
    const sq_cea_step *s = &r->steps[k];
    if (!s->vectors)
        return sq_error(ctx, SQ_ERR_INPUT, "cea: the vectors of step %zu were not kept", k);
    double complex *shape = sq_calloc(ctx, r->n, sizeof *shape);
    if (!shape)
        return SQ_ERR_NOMEM;
    sq_output out;
    sq_status st = sq_output_open(ctx, path, &out);
    if (st != SQ_OK) {
        free(shape);
        return st;
    }
    FILE *f = out.fp;
    size_t nn = sys->nnodes, nc = sys->ncells, cn = sys->cell_nodes;
    fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
               "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n<Points>\n"
               "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
            nn, nc);
    for (size_t i = 0; i < nn; i++)
        fprintf(f, "%.9g %.9g %.9g\n", sys->coords[3 * i], sys->coords[3 * i + 1],
                sys->coords[3 * i + 2]);
    fprintf(f, "</DataArray>\n</Points>\n<Cells>\n"
               "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
    for (size_t c = 0; c < nc; c++) {
        for (size_t j = 0; j < cn; j++)
            fprintf(f, "%d ", sys->cells[c * cn + j]);
        fputc('\n', f);
    }
    fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
    for (size_t c = 0; c < nc; c++)
        fprintf(f, "%zu\n", (c + 1) * cn);
    fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (size_t c = 0; c < nc; c++)
        fprintf(f, "%d\n", cn == 20 ? 25 : 12); /* VTK_QUADRATIC_HEXAHEDRON / VTK_HEXAHEDRON */
    fprintf(f, "</DataArray>\n</Cells>\n<PointData>\n");
    for (size_t j = 0; j < s->count && st == SQ_OK; j++) {
        const sq_cea_mode *m = &s->modes[j];
        if (!m->unstable)
            continue;
        st = sq_cea_mode_shape(ctx, r, k, j, shape);
        for (int p = 0; p < phases && st == SQ_OK; p++) {
            double ph = 2 * SQ_PI * p / phases;
            double complex rot = cexp(I * ph);
            fprintf(f, "<DataArray type=\"Float64\" Name=\"track%zu_%.1fHz_mu%.4g_phase%03d\" "
                       "NumberOfComponents=\"3\" format=\"ascii\">\n",
                    m->track, m->frequency_hz, s->mu, (int)lround(ph * 180 / SQ_PI));
            for (size_t i = 0; i < nn; i++) {
                for (int c = 0; c < 3; c++) {
                    long e = sys->dof_of ? sys->dof_of[3 * i + c] : (long)(3 * i + c);
                    double v = e >= 0 && (size_t)e < r->n ? creal(shape[e] * rot) : 0;
                    fprintf(f, "%.6g ", v);
                }
                fputc('\n', f);
            }
            fprintf(f, "</DataArray>\n");
        }
    }
    fprintf(f, "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    free(shape);
    if (st != SQ_OK) {
        sq_output_abort(&out);
        return st;
    }
    return sq_output_commit(ctx, &out);
}
