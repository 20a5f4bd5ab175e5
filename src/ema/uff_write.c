/* uff_write.c: writer of UFF datasets 164, 15, 55 and 58/58b with the field widths of the
 * SDRC "Universal File Datasets Summary" (the formats other tools' fixed-column readers need). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_core.h"
#include "uff_impl.h"

static void put_e(FILE *fp, int w, int d, double v)
{
    char b[64];
    uff_fmt_e(b, w, d, v);
    fputs(b, fp);
}

static void put_id_lines(FILE *fp, const char (*id)[81], int have)
{
    for (int i = 0; i < 5; i++)
        fprintf(fp, "%-80.80s\n", have && id[i][0] ? id[i] : "NONE");
}

static void write164(FILE *fp, const sq_uff_units *u)
{
    fprintf(fp, "    -1\n   164\n%10d%-20.20s%10d\n", u->code, u->description, u->temp_mode);
    put_e(fp, 25, 16, u->length);
    put_e(fp, 25, 16, u->force);
    put_e(fp, 25, 16, u->temperature);
    fputs("\n", fp);
    put_e(fp, 25, 16, u->temperature_offset);
    fputs("\n    -1\n", fp);
}

static void write15(FILE *fp, const sq_uff_node *nodes, size_t n)
{
    fputs("    -1\n    15\n", fp);
    for (size_t i = 0; i < n; i++) {
        fprintf(fp, "%10d%10d%10d%10d", nodes[i].label, nodes[i].coord_sys, nodes[i].coord_sys, 11);
        for (int c = 0; c < 3; c++)
            put_e(fp, 13, 5, nodes[i].xyz[c]);
        fputs("\n", fp);
    }
    fputs("    -1\n", fp);
}

/* Complex eigenvalue analysis (type 3), three translations, complex single values. */
static void write55(FILE *fp, const sq_uff_shape *sh, int mode)
{
    fputs("    -1\n    55\n", fp);
    fprintf(fp, "%-80s\n%-80s\nNONE\nNONE\nNONE\n", "squeal ema mode shape",
            "complex eigenvalue, unit-maximum scaling");
    fprintf(fp, "%10d%10d%10d%10d%10d%10d\n", 1, 3, 2, 8, 5, 3);
    fprintf(fp, "%10d%10d%10d%10d\n", 2, 6, 1, mode);
    double r8[6] = {creal(sh->lambda), cimag(sh->lambda), 0, 0, 0, 0};
    for (int i = 0; i < 6; i++)
        put_e(fp, 13, 5, r8[i]);
    fputs("\n", fp);
    for (size_t k = 0; k < sh->nnodes; k++) {
        fprintf(fp, "%10d\n", sh->nodes[k]);
        for (int c = 0; c < 3; c++) {
            put_e(fp, 13, 5, creal(sh->value[k * 3 + (size_t)c]));
            put_e(fp, 13, 5, cimag(sh->value[k * 3 + (size_t)c]));
        }
        fputs("\n", fp);
    }
    fputs("    -1\n", fp);
}

static void put_le(FILE *fp, double v, int size)
{
    unsigned char b[8];
    if (size == 4) {
        float f = (float)v;
        memcpy(b, &f, 4);
    } else {
        memcpy(b, &v, 8);
    }
    uint16_t one = 1;
    unsigned char c;
    memcpy(&c, &one, 1);
    if (c != 1)
        for (int i = 0; i < size / 2; i++) {
            unsigned char t = b[i];
            b[i] = b[size - 1 - i];
            b[size - 1 - i] = t;
        }
    fwrite(b, 1, (size_t)size, fp);
}

static void write58(FILE *fp, const sq_uff_function *fn, int binary)
{
    int otype = fn->is_complex ? (fn->is_double ? 6 : 5) : (fn->is_double ? 4 : 2);
    int per = (fn->is_complex ? 2 : 1) + (fn->even ? 0 : 1);
    int size = fn->is_double ? 8 : 4;
    fputs("    -1\n", fp);
    if (binary)
        fprintf(fp, "%6d%c%6d%6d%12d%12ld%6d%6d%12d%12d\n", 58, 'b', 1, 2, 11,
                (long)(fn->n * (size_t)per * (size_t)size), 0, 0, 0, 0);
    else
        fputs("    58\n", fp);
    put_id_lines(fp, fn->id, 1);
    fprintf(fp, "%5d%10d%5d%10d %-10.10s%10d%4d %-10.10s%10d%4d\n", fn->func_type, fn->func_id,
            fn->version, fn->load_case, fn->resp_name[0] ? fn->resp_name : "NONE", fn->resp_node,
            fn->resp_dir, fn->ref_name[0] ? fn->ref_name : "NONE", fn->ref_node, fn->ref_dir);
    fprintf(fp, "%10d%10zu%10d", otype, fn->n, fn->even ? 1 : 0);
    put_e(fp, 13, 5, fn->even ? fn->x0 : 0.0);
    put_e(fp, 13, 5, fn->even ? fn->dx : 0.0);
    put_e(fp, 13, 5, fn->z_value);
    fputs("\n", fp);
    for (int a = 0; a < 4; a++)
        fprintf(fp, "%10d%5d%5d%5d %-20.20s %-20.20s\n", fn->axis[a].data_type,
                fn->axis[a].length_exp, fn->axis[a].force_exp, fn->axis[a].temp_exp,
                fn->axis[a].label[0] ? fn->axis[a].label : "NONE",
                fn->axis[a].units[0] ? fn->axis[a].units : "NONE");
    /* Values per line and field widths of the eight ASCII cases of the format. */
    int per_line = !fn->is_double ? 6 : (fn->even ? 4 : per == 2 ? 4 : 3);
    int col = 0;
    for (size_t k = 0; k < fn->n; k++) {
        double q[3];
        int j = 0;
        if (!fn->even)
            q[j++] = fn->x[k];
        q[j++] = creal(fn->y[k]);
        if (fn->is_complex)
            q[j++] = cimag(fn->y[k]);
        for (int c = 0; c < per; c++) {
            if (binary) {
                put_le(fp, q[c], size);
                continue;
            }
            int xfield = !fn->even && c == 0;
            if (!fn->is_double || xfield)
                put_e(fp, 13, 5, q[c]);
            else
                put_e(fp, 20, 12, q[c]);
            if (++col == per_line) {
                fputs("\n", fp);
                col = 0;
            }
        }
    }
    if (!binary && col)
        fputs("\n", fp);
    fputs("    -1\n", fp);
}

sq_status sq_uff_write(sq_ctx *ctx, const char *path, const sq_uff_file *file, int binary)
{
    for (size_t i = 0; i < file->nfunctions; i++) {
        const sq_uff_function *fn = &file->functions[i];
        if (fn->n == 0 || !fn->y || (!fn->even && !fn->x))
            return sq_error(ctx, SQ_ERR_INPUT, "%s: function %zu has no values", path, i + 1);
    }
    sq_output out;
    sq_status st = sq_output_open(ctx, path, &out);
    if (st)
        return st;
    if (file->has_units)
        write164(out.fp, &file->units);
    if (file->nnodes)
        write15(out.fp, file->nodes, file->nnodes);
    for (size_t i = 0; i < file->nshapes; i++)
        write55(out.fp, &file->shapes[i], (int)i + 1);
    for (size_t i = 0; i < file->nfunctions; i++)
        write58(out.fp, &file->functions[i], binary);
    return sq_output_commit(ctx, &out);
}
