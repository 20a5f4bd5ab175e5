/* vtu.c: mesh and mode shapes as a VTK XML unstructured grid (VTK File Formats, VTK 9
 * User's Guide, ch. 19; cell types 12 VTK_HEXAHEDRON and 25 VTK_QUADRATIC_HEXAHEDRON,
 * whose node order is CalculiX's), one point vector field per mode, for ParaView. */
#include <stdio.h>

#include "squeal/sq_core.h"
#include "fem_impl.h"

static void field(FILE *f, const char *name, const double *u, size_t nn)
{
    fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" "
               "format=\"ascii\">\n", name);
    for (size_t n = 0; n < nn; n++)
        fprintf(f, "%.9g %.9g %.9g\n", u[3 * n], u[3 * n + 1], u[3 * n + 2]);
    fprintf(f, "</DataArray>\n");
}

sq_status sq_fem_write_vtu(sq_ctx *ctx, const char *path, const sq_mesh *mesh,
                           const sq_fem_result *modes)
{
    sq_output o;
    sq_status st = sq_output_open(ctx, path, &o);
    if (st != SQ_OK)
        return st;
    FILE *f = o.fp;
    size_t nn = mesh->nnodes, ne = mesh->nelems;
    int npe = mesh->nodes_per_elem;
    fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n");
    size_t nm = modes ? modes->count : 0, nrig = modes ? modes->rigid_count : 0;
    /* Frequencies travel as field data, one value per mode, so scripts can read them. */
    if (nm) {
        fprintf(f, "<FieldData>\n<DataArray type=\"Float64\" Name=\"frequency_hz\" "
                   "NumberOfTuples=\"%zu\" format=\"ascii\">\n", nm);
        for (size_t k = 0; k < nm; k++)
            fprintf(f, "%.10g\n", modes->modes[k].frequency_hz);
        fprintf(f, "</DataArray>\n</FieldData>\n");
    }
    fprintf(f, "<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n<PointData>\n", nn, ne);
    char name[96];
    for (size_t k = 0; k < nm; k++) {
        const sq_fem_mode *m = &modes->modes[k];
        snprintf(name, sizeof name, "mode_%03zu_%.1fHz_%s_n%d_s%d", k + 1, m->frequency_hz,
                 sq_fem_family_names[m->family], m->nodal_diameters, m->nodal_circles);
        field(f, name, modes->shapes + k * 3 * nn, nn);
    }
    for (size_t k = 0; k < nrig; k++) {
        snprintf(name, sizeof name, "rigid_%zu", k + 1);
        field(f, name, modes->rigid_shapes + k * 3 * nn, nn);
    }
    fprintf(f, "<DataArray type=\"UInt8\" Name=\"fixed\" format=\"ascii\">\n");
    for (size_t n = 0; n < nn; n++)
        fprintf(f, "%d\n", mesh->fixed[n]);
    fprintf(f, "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" "
               "NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (size_t n = 0; n < nn; n++)
        fprintf(f, "%.12g %.12g %.12g\n", mesh->xyz[3 * n], mesh->xyz[3 * n + 1],
                mesh->xyz[3 * n + 2]);
    fprintf(f, "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
               "Name=\"connectivity\" format=\"ascii\">\n");
    for (size_t e = 0; e < ne; e++)
        for (int a = 0; a < npe; a++)
            fprintf(f, "%d%c", mesh->conn[e * (size_t)npe + (size_t)a], a + 1 == npe ? '\n' : ' ');
    fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (size_t e = 0; e < ne; e++)
        fprintf(f, "%zu\n", (e + 1) * (size_t)npe);
    fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (size_t e = 0; e < ne; e++)
        fprintf(f, "%d\n", npe == 8 ? 12 : 25);
    fprintf(f, "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    if (ferror(f)) {
        sq_output_abort(&o);
        return sq_error(ctx, SQ_ERR_IO, "%s: write failed", path);
    }
    return sq_output_commit(ctx, &o);
}
