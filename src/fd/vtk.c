/* vtk.c: a deflection field on the polar grid as a VTK XML unstructured grid of quads
 * (VTK File Formats, Kitware, "UnstructuredGrid"), for ParaView. */
#include <math.h>
#include <stdio.h>

#include "fd_impl.h"
#include "squeal/sq_core.h"

sq_status sq_fd_write_vtu(sq_ctx *ctx, const sq_fd_model *m, const char *path,
                          const double *field, double scale)
{
    sq_output o;
    sq_status st = sq_output_open(ctx, path, &o);
    if (st != SQ_OK)
        return st;
    size_t nr = m->nr, nt = m->nt, np = nr * nt, nc = (nr - 1) * nt;
    FILE *f = o.fp;
    fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
               "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n<Points>\n"
               "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
            np, nc);
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nt; j++) {
            double th = (double)j * m->dtheta;
            fprintf(f, "%.9g %.9g %.9g\n", m->r[i] * cos(th), m->r[i] * sin(th),
                    scale * field[i * nt + j]);
        }
    fprintf(f, "</DataArray>\n</Points>\n<Cells>\n"
               "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (size_t i = 0; i + 1 < nr; i++)
        for (size_t j = 0; j < nt; j++) {
            size_t j1 = (j + 1) % nt;
            fprintf(f, "%zu %zu %zu %zu\n", i * nt + j, (i + 1) * nt + j, (i + 1) * nt + j1,
                    i * nt + j1);
        }
    fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (size_t c = 1; c <= nc; c++)
        fprintf(f, "%zu\n", 4 * c);
    fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (size_t c = 0; c < nc; c++)
        fprintf(f, "9\n"); /* VTK_QUAD */
    fprintf(f, "</DataArray>\n</Cells>\n<PointData Scalars=\"deflection_m\">\n"
               "<DataArray type=\"Float64\" Name=\"deflection_m\" format=\"ascii\">\n");
    for (size_t k = 0; k < np; k++)
        fprintf(f, "%.9g\n", field[k]);
    fprintf(f, "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    return sq_output_commit(ctx, &o);
}
