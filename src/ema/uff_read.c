/* uff_read.c: reader of Universal File Format datasets 58 and 58b (functions at a DOF),
 * after the SDRC/Siemens "Universal File Datasets Summary" record layouts. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "uff_impl.h"

void sq_uff_function_init(sq_uff_function *fn)
{
    memset(fn, 0, sizeof *fn);
    fn->func_type = SQ_UFF_FRF;
    fn->is_complex = 1;
    fn->is_double = 1;
    fn->even = 1;
    strcpy(fn->resp_name, "NONE");
    strcpy(fn->ref_name, "NONE");
    for (int i = 0; i < 5; i++)
        strcpy(fn->id[i], "NONE");
    for (int a = 0; a < 4; a++) {
        strcpy(fn->axis[a].label, "NONE");
        strcpy(fn->axis[a].units, "NONE");
    }
}

sq_status sq_uff_function_alloc(sq_ctx *ctx, sq_uff_function *fn, size_t n)
{
    free(fn->x);
    free(fn->y);
    fn->x = sq_calloc(ctx, n ? n : 1, sizeof *fn->x);
    fn->y = sq_calloc(ctx, n ? n : 1, sizeof *fn->y);
    fn->n = n;
    if (!fn->x || !fn->y) {
        free(fn->x);
        free(fn->y);
        fn->x = NULL;
        fn->y = NULL;
        fn->n = 0;
        return SQ_ERR_NOMEM;
    }
    return SQ_OK;
}

void sq_uff_file_free(sq_uff_file *file)
{
    if (!file)
        return;
    for (size_t i = 0; i < file->nfunctions; i++) {
        free(file->functions[i].x);
        free(file->functions[i].y);
    }
    free(file->functions);
    free(file->nodes);
    for (size_t i = 0; i < file->nshapes; i++) {
        free(file->shapes[i].nodes);
        free(file->shapes[i].value);
    }
    free(file->shapes);
    memset(file, 0, sizeof *file);
}

/* Records 8-11: I10,3I5,2(1X,20A1). */
static sq_status read_axis(uff_scan *s, sq_uff_axis *ax, int record)
{
    if (!uff_next_line(s) || uff_is_delim(s->cur))
        return uff_fail(s, "record %d (axis description) missing (truncated dataset)", record);
    int ok = uff_field_int(s->cur, 0, 10, 0, &ax->data_type) &&
             uff_field_int(s->cur, 10, 5, 0, &ax->length_exp) &&
             uff_field_int(s->cur, 15, 5, 0, &ax->force_exp) &&
             uff_field_int(s->cur, 20, 5, 0, &ax->temp_exp);
    if (!ok) {
        /* Some writers do not keep the columns: fall back to the first four numbers. */
        double v[4];
        char head[26];
        uff_field_str(s->cur, 0, 25, head);
        if (uff_numbers(head, v, 4) != 4)
            return uff_fail(s, "record %d: expected 4 integers (data type, unit exponents)",
                            record);
        static const char *const field[4] = {"data type", "length unit exponent",
                                             "force unit exponent", "temperature unit exponent"};
        int *dst[4] = {&ax->data_type, &ax->length_exp, &ax->force_exp, &ax->temp_exp};
        for (int i = 0; i < 4; i++) {
            char what[64];
            snprintf(what, sizeof what, "record %d: %s", record, field[i]);
            /* The ranges of the I10 and I5 fields. */
            sq_status st = uff_int(s, v[i], i ? -9999 : 0, i ? 99999 : INT_MAX, what, dst[i]);
            if (st)
                return st;
        }
    }
    uff_field_str(s->cur, 26, 20, ax->label);
    uff_field_str(s->cur, 47, 20, ax->units);
    return SQ_OK;
}

/* Record 6: 2(I5,I10),2(1X,10A1,I10,I4). */
static sq_status read_record6(uff_scan *s, sq_uff_function *fn)
{
    if (!uff_next_line(s) || uff_is_delim(s->cur))
        return uff_fail(s, "record 6 (function and DOF identification) missing");
    const char *l = s->cur;
    int ok = uff_field_int(l, 0, 5, 0, &fn->func_type) &&
             uff_field_int(l, 5, 10, 0, &fn->func_id) && uff_field_int(l, 15, 5, 0, &fn->version) &&
             uff_field_int(l, 20, 10, 0, &fn->load_case) &&
             uff_field_int(l, 41, 10, 0, &fn->resp_node) &&
             uff_field_int(l, 51, 4, 0, &fn->resp_dir) &&
             uff_field_int(l, 66, 10, 0, &fn->ref_node) && uff_field_int(l, 76, 4, 0, &fn->ref_dir);
    if (ok) {
        uff_field_str(l, 31, 10, fn->resp_name);
        uff_field_str(l, 56, 10, fn->ref_name);
        return SQ_OK;
    }
    /* Free-format variant: ten whitespace-separated fields, names without blanks. */
    char name1[64], name2[64];
    long lv[8];
    int v[8];
    if (sscanf(l, "%ld %ld %ld %ld %63s %ld %ld %63s %ld %ld", &lv[0], &lv[1], &lv[2], &lv[3],
               name1, &lv[4], &lv[5], name2, &lv[6], &lv[7]) != 10)
        return uff_fail(s, "record 6: expected function type, ids, response and reference "
                           "entity/node/direction");
    static const char *const field[8] = {"function type", "function id", "version",
                                         "load case", "response node", "response direction",
                                         "reference node", "reference direction"};
    for (int i = 0; i < 8; i++) {
        char what[64];
        snprintf(what, sizeof what, "record 6: %s", field[i]);
        sq_status st = uff_int(s, (double)lv[i], INT_MIN, INT_MAX, what, &v[i]);
        if (st)
            return st;
    }
    fn->func_type = v[0];
    fn->func_id = v[1];
    fn->version = v[2];
    fn->load_case = v[3];
    snprintf(fn->resp_name, sizeof fn->resp_name, "%.10s", name1);
    fn->resp_node = v[4];
    fn->resp_dir = v[5];
    snprintf(fn->ref_name, sizeof fn->ref_name, "%.10s", name2);
    fn->ref_node = v[6];
    fn->ref_dir = v[7];
    return SQ_OK;
}

static int host_little_endian(void)
{
    uint16_t one = 1;
    unsigned char c;
    memcpy(&c, &one, 1);
    return c == 1;
}

/* Decode one binary value of `size` bytes (4 or 8) with the file's byte order. */
static double bin_value(const unsigned char *p, int size, int swap)
{
    unsigned char b[8];
    for (int i = 0; i < size; i++)
        b[i] = swap ? p[size - 1 - i] : p[i];
    if (size == 4) {
        float f;
        memcpy(&f, b, 4);
        return f;
    }
    double d;
    memcpy(&d, b, 8);
    return d;
}

/* Fill fn->x and fn->y from n * per numbers (x interleaved when uneven). */
static void unpack(sq_uff_function *fn, const double *v)
{
    int per = (fn->is_complex ? 2 : 1) + (fn->even ? 0 : 1);
    for (size_t k = 0; k < fn->n; k++) {
        const double *q = v + k * (size_t)per;
        int j = 0;
        fn->x[k] = fn->even ? fn->x0 + (double)k * fn->dx : q[j++];
        double re = q[j++], im = fn->is_complex ? q[j] : 0.0;
        fn->y[k] = re + I * im;
    }
}

static sq_status check_abscissa(uff_scan *s, const sq_uff_function *fn, int data_line)
{
    if (fn->even) {
        if (!(fn->dx > 0) && fn->n > 1)
            return sq_error(s->ctx, SQ_ERR_INPUT,
                            "%s:%d: dataset 58: abscissa increment %g must be > 0", s->path,
                            data_line - 4, fn->dx);
        return SQ_OK;
    }
    for (size_t k = 1; k < fn->n; k++)
        if (!(fn->x[k] > fn->x[k - 1]))
            return sq_error(s->ctx, SQ_ERR_INPUT,
                            "%s: dataset 58 (from line %d): abscissa not increasing at value "
                            "%zu (%g after %g)",
                            s->path, data_line, k + 1, fn->x[k], fn->x[k - 1]);
    return SQ_OK;
}

/* Binary header "58b byte_order fp_format nlines nbytes 0 0 0 0" (I6,1A1,I6,I6,I12,I12,...). */
sq_status uff_read58(uff_scan *s, sq_uff_file *f, const char *header)
{
    int binary = strchr(header, 'b') != NULL || strchr(header, 'B') != NULL;
    long byte_order = 1, fp_format = 2, nlines = 11, nbytes = 0;
    if (binary) {
        const char *p = strpbrk(header, "bB") + 1;
        char *end;
        byte_order = strtol(p, &end, 10);
        fp_format = strtol(end, &end, 10);
        nlines = strtol(end, &end, 10);
        nbytes = strtol(end, &end, 10);
        if (byte_order != 1 && byte_order != 2)
            return uff_fail(s, "58b byte ordering %ld: accepted 1 (little endian) or 2 (big endian)",
                            byte_order);
        if (fp_format != 2)
            return uff_fail(s, "58b floating-point format %ld: only 2 (IEEE 754) is supported",
                            fp_format);
        if (nbytes <= 0)
            return uff_fail(s, "58b: number of binary bytes %ld must be > 0", nbytes);
    }
    sq_uff_function fn;
    sq_uff_function_init(&fn);
    for (int i = 0; i < 5; i++) {
        if (!uff_next_line(s) || uff_is_delim(s->cur))
            return uff_fail(s, "ID line %d missing (truncated dataset)", i + 1);
        uff_field_str(s->cur, 0, 80, fn.id[i]);
    }
    sq_status st = read_record6(s, &fn);
    if (st)
        return st;
    if (!uff_next_line(s) || uff_is_delim(s->cur))
        return uff_fail(s, "record 7 (data form) missing (truncated dataset)");
    double r7[6] = {0};
    int k7 = uff_numbers(s->cur, r7, 6);
    if (k7 < 3)
        return uff_fail(s, "record 7: expected ordinate type, number of values, spacing, "
                           "minimum, increment, z value");
    int otype, spacing, count;
    st = uff_int(s, r7[0], INT_MIN, INT_MAX, "record 7: ordinate data type", &otype);
    if (!st)
        st = uff_int(s, r7[2], INT_MIN, INT_MAX, "record 7: abscissa spacing", &spacing);
    if (!st)
        st = uff_int(s, r7[1], 1, UFF_MAX_VALUES, "record 7: number of values", &count);
    if (st)
        return st;
    if (otype != 2 && otype != 4 && otype != 5 && otype != 6)
        return uff_fail(s, "record 7: ordinate data type %d: accepted 2, 4 (real single/double),"
                           " 5, 6 (complex single/double)", otype);
    if (spacing != 0 && spacing != 1)
        return uff_fail(s, "record 7: abscissa spacing %d: accepted 0 (uneven) or 1 (even)",
                        spacing);
    int rec7_line = s->line;
    fn.is_complex = otype >= 5;
    fn.is_double = otype == 4 || otype == 6;
    fn.even = spacing == 1;
    fn.x0 = r7[3];
    fn.dx = r7[4];
    fn.z_value = r7[5];
    size_t n = (size_t)count;
    for (int a = 0; a < 4; a++)
        if ((st = read_axis(s, &fn.axis[a], 8 + a)))
            return st;
    if (binary && nlines != 11)
        sq_log(s->ctx, SQ_LOG_WARNING, "%s:%d: dataset 58b says %ld ASCII lines; read 11",
               s->path, s->line, nlines);
    int per = (fn.is_complex ? 2 : 1) + (fn.even ? 0 : 1);
    /* The data must fit in what is left of the file before anything is allocated: binary
     * values take their size, text values at least one byte each. */
    size_t left = s->size - s->pos, numbers = n * (size_t)per;
    int size = fn.is_double ? 8 : 4;
    int xsize = size; /* some exports keep the uneven abscissa single in double files */
    size_t need = numbers * (size_t)(binary ? size : 1);
    if (binary && !fn.even && fn.is_double && (size_t)nbytes == n * (size_t)(4 + (per - 1) * 8))
        xsize = 4, need = (size_t)nbytes;
    if (binary && ((size_t)nbytes < need || need > left))
        return uff_fail(s, "58b holds %s bytes (%ld declared, %zu left in the file), %zu values "
                           "of %d bytes need %zu (fewer values than the header promises)",
                        (size_t)nbytes < need ? "fewer" : "too few remaining", nbytes, left,
                        numbers, size, need);
    if (need > left)
        return uff_fail(s, "record 7 (line %d) declares %zu values (%zu numbers), but only %zu "
                           "bytes of the file are left (fewer values than the header promises)",
                        rec7_line, n, numbers, left);
    double *v = sq_calloc(s->ctx, numbers, sizeof *v);
    if (!v)
        return SQ_ERR_NOMEM;
    if ((st = sq_uff_function_alloc(s->ctx, &fn, n))) {
        free(v);
        return st;
    }
    int data_line = s->line + 1;
    if (binary) {
        int swap = (byte_order == 1) != host_little_endian();
        const unsigned char *p = (const unsigned char *)s->buf + s->pos;
        for (size_t k = 0, j = 0; k < n; k++)
            for (int c = 0; c < per; c++) {
                int sz = (!fn.even && c == 0) ? xsize : size;
                v[j++] = bin_value(p, sz, swap);
                p += sz;
            }
        s->pos += (size_t)nbytes < left ? (size_t)nbytes : left;
        /* The binary block ends where the next line starts (its own end of line or none). */
        if (s->pos < s->size && s->buf[s->pos] == '\r')
            s->pos++;
        if (s->pos < s->size && s->buf[s->pos] == '\n')
            s->pos++;
    } else if ((st = uff_read_values(s, v, numbers, "values"))) {
        goto fail;
    }
    unpack(&fn, v);
    free(v);
    v = NULL;
    for (size_t k = 0; k < n; k++)
        if (!isfinite(creal(fn.y[k])) || !isfinite(cimag(fn.y[k])) || !isfinite(fn.x[k])) {
            st = sq_error(s->ctx, SQ_ERR_INPUT, "%s: dataset 58 (from line %d): value %zu is not "
                          "finite", s->path, data_line, k + 1);
            goto fail;
        }
    if ((st = check_abscissa(s, &fn, fn.even ? rec7_line + 4 : data_line)))
        goto fail;
    if ((st = uff_expect_delim(s)))
        goto fail;
    sq_uff_function *grown = sq_realloc(s->ctx, f->functions, f->nfunctions + 1, sizeof *grown);
    if (!grown) {
        st = sq_error(s->ctx, SQ_ERR_NOMEM, "out of memory");
        goto fail;
    }
    f->functions = grown;
    f->functions[f->nfunctions++] = fn;
    return SQ_OK;
fail:
    free(v);
    free(fn.x);
    free(fn.y);
    return st;
}

/* Label and coordinate system of a node record: I10 fields. */
static sq_status node_ids(uff_scan *s, const double *v, sq_uff_node *node)
{
    sq_status st = uff_int(s, v[0], INT_MIN, INT_MAX, "node label", &node->label);
    return st ? st : uff_int(s, v[1], INT_MIN, INT_MAX, "node coordinate system", &node->coord_sys);
}

/* Datasets 15 (4I10,1P3E13.5 per node) and 2411 (4I10 then 1P3D25.16). */
sq_status uff_read_nodes(uff_scan *s, sq_uff_file *f, int dataset)
{
    for (;;) {
        if (!uff_next_line(s))
            return uff_fail(s, "file ends before the closing -1 (truncated dataset)");
        if (uff_is_delim(s->cur))
            return SQ_OK;
        double v[7];
        int k = uff_numbers(s->cur, v, 7);
        if (k == 0)
            continue;
        sq_uff_node node = {0};
        sq_status st;
        if (dataset == 15) {
            if (k != 7)
                return uff_fail(s, "node record: expected label, 3 integers and x y z, got %d "
                                   "numbers", k);
            if ((st = node_ids(s, v, &node)))
                return st;
            memcpy(node.xyz, v + 4, sizeof node.xyz);
        } else {
            if (k != 4)
                return uff_fail(s, "node record 1: expected 4 integers, got %d numbers", k);
            if ((st = node_ids(s, v, &node)))
                return st;
            if (!uff_next_line(s) || uff_is_delim(s->cur))
                return uff_fail(s, "node %d: coordinates missing (truncated dataset)", node.label);
            if (uff_numbers(s->cur, node.xyz, 3) != 3)
                return uff_fail(s, "node %d: expected 3 coordinates", node.label);
        }
        sq_uff_node *grown = sq_realloc(s->ctx, f->nodes, f->nnodes + 1, sizeof *grown);
        if (!grown)
            return sq_error(s->ctx, SQ_ERR_NOMEM, "out of memory");
        f->nodes = grown;
        f->nodes[f->nnodes++] = node;
    }
}

/* Dataset 164: I10,20A1,I10 / 3D25.17 / D25.17. */
sq_status uff_read164(uff_scan *s, sq_uff_file *f)
{
    sq_uff_units u = {0};
    if (!uff_next_line(s) || uff_is_delim(s->cur))
        return uff_fail(s, "record 1 (units code) missing");
    if (!uff_field_int(s->cur, 0, 10, 0, &u.code))
        return uff_fail(s, "record 1: units code must be an integer");
    uff_field_str(s->cur, 10, 20, u.description);
    if (!uff_field_int(s->cur, 30, 10, 2, &u.temp_mode))
        u.temp_mode = 2;
    double v[4];
    sq_status st = uff_read_values(s, v, 4, "unit factors");
    if (st)
        return st;
    if (!(v[0] > 0) || !(v[1] > 0) || !(v[2] > 0))
        return uff_fail(s, "unit factors must be > 0 (length %g, force %g, temperature %g)",
                        v[0], v[1], v[2]);
    u.length = v[0];
    u.force = v[1];
    u.temperature = v[2];
    u.temperature_offset = v[3];
    if ((st = uff_expect_delim(s)))
        return st;
    f->units = u;
    f->has_units = 1;
    return SQ_OK;
}

sq_status sq_uff_read(sq_ctx *ctx, const char *path, sq_uff_file *out)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return sq_error(ctx, SQ_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    uff_scan s = {.path = path, .ctx = ctx};
    size_t cap = 1 << 16;
    s.buf = sq_malloc(ctx, cap, 1);
    size_t got;
    while (s.buf && (got = fread(s.buf + s.size, 1, cap - s.size, fp)) > 0) {
        s.size += got;
        if (s.size == cap) {
            char *grown = sq_realloc(ctx, s.buf, cap * 2, 1);
            if (!grown) {
                free(s.buf);
                s.buf = NULL;
                break;
            }
            s.buf = grown;
            cap *= 2;
        }
    }
    fclose(fp);
    if (!s.buf)
        return sq_error(ctx, SQ_ERR_NOMEM, "%s: out of memory reading the file", path);
    sq_status st = SQ_OK;
    int ndatasets = 0;
    while (uff_next_line(&s)) {
        const char *p = s.cur;
        while (*p == ' ')
            p++;
        if (*p == '\0')
            continue;
        if (!uff_is_delim(s.cur)) {
            st = uff_fail(&s, "expected the dataset delimiter \"    -1\", found \"%.40s\"", s.cur);
            break;
        }
        if (!uff_next_line(&s)) {
            st = uff_fail(&s, "file ends after a delimiter (truncated dataset)");
            break;
        }
        /* Some writers repeat the delimiter: the dataset number is the next other line. */
        while (uff_is_delim(s.cur) && uff_next_line(&s)) {
        }
        char header[1024];
        memcpy(header, s.cur, sizeof header);
        int number;
        char *end;
        number = (int)strtol(header, &end, 10);
        if (end == header || number == -1) {
            st = uff_fail(&s, "expected a dataset number, found \"%.40s\"", header);
            break;
        }
        s.dataset = number;
        if (number == 58)
            st = uff_read58(&s, out, header);
        else if (number == 15 || number == 2411)
            st = uff_read_nodes(&s, out, number);
        else if (number == 164)
            st = uff_read164(&s, out);
        else if (number == 55)
            st = uff_read55(&s, out);
        else {
            out->nskipped++;
            st = uff_skip_dataset(&s);
        }
        if (st)
            break;
        s.dataset = 0;
        ndatasets++;
    }
    if (!st && ndatasets == 0)
        st = sq_error(ctx, SQ_ERR_INPUT, "%s: no UFF dataset found", path);
    free(s.buf);
    if (st)
        sq_uff_file_free(out);
    return st;
}
