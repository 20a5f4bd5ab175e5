/* test_ema_uff.c: UFF 58/58b/15/164/55 round trips (write, read, compare), variations real
 * exports contain, malformed files rejected with dataset and line, and the pyuff sample
 * compared with its plain-text copy (both from ladisk/pyuff). */
#include <complex.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_ema.h"

static const char *tmp_path(const char *name)
{
    static char buf[512];
    snprintf(buf, sizeof buf, "%s/sq_test_ema_uff_%d_%s", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp",
             (int)getpid(), name);
    return buf;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    fputs(text, f);
    fclose(f);
}

/* One function of each of the eight kinds of the format (real/complex, single/double,
 * even/uneven), written and read back in ASCII or binary. */
static void round_trip(sq_ctx *ctx, int binary)
{
    sq_uff_file f = {0};
    f.nfunctions = 8;
    f.functions = calloc(8, sizeof *f.functions);
    for (int i = 0; i < 8; i++) {
        sq_uff_function *fn = &f.functions[i];
        sq_uff_function_init(fn);
        fn->is_complex = i & 1;
        fn->is_double = (i >> 1) & 1;
        fn->even = !((i >> 2) & 1);
        fn->func_type = fn->is_complex ? SQ_UFF_FRF : SQ_UFF_TIME;
        fn->resp_node = 10 + i;
        fn->resp_dir = -3;
        fn->ref_node = 7;
        fn->ref_dir = 2;
        strcpy(fn->resp_name, "disc");
        strcpy(fn->id[0], "round trip");
        fn->axis[0].data_type = 18;
        strcpy(fn->axis[0].label, "Frequency");
        strcpy(fn->axis[0].units, "Hz");
        fn->axis[1].data_type = 12;
        fn->axis[2].data_type = 13;
        fn->x0 = 2.5;
        fn->dx = 0.5;
        sq_uff_function_alloc(ctx, fn, 37);
        for (size_t k = 0; k < fn->n; k++) {
            fn->x[k] = fn->even ? 2.5 + 0.5 * (double)k : 1.0 + 0.37 * (double)(k * k);
            fn->y[k] = sin(0.3 * (double)k) * 1e-3 + (fn->is_complex ? I * cos(0.7 * (double)k) : 0);
        }
    }
    f.nnodes = 2;
    f.nodes = calloc(2, sizeof *f.nodes);
    f.nodes[0] = (sq_uff_node){1, 0, {0.1, -0.2, 0.3}};
    f.nodes[1] = (sq_uff_node){2, 0, {1.5, 2.5, -3.5}};
    f.has_units = 1;
    f.units = (sq_uff_units){1, "SI", 2, 1.0, 1.0, 1.0, 273.15};
    const char *path = tmp_path(binary ? "rt.uffb" : "rt.uff");
    SQ_CHECK_STATUS(sq_uff_write(ctx, path, &f, binary), SQ_OK, ctx);
    sq_uff_file g;
    SQ_CHECK_STATUS(sq_uff_read(ctx, path, &g), SQ_OK, ctx);
    SQ_CHECK(g.nfunctions == 8 && g.nnodes == 2 && g.has_units, "every dataset read back");
    for (size_t i = 0; i < g.nfunctions && i < 8; i++) {
        const sq_uff_function *a = &f.functions[i], *b = &g.functions[i];
        /* Precision of the format: E13.5 (single, uneven abscissa) or E20.12 (double). */
        double tol = a->is_double ? 1e-11 : 1e-5;
        SQ_CHECK(b->n == a->n && b->is_complex == a->is_complex && b->is_double == a->is_double &&
                     b->even == a->even && b->resp_node == a->resp_node && b->resp_dir == -3 &&
                     b->ref_node == 7 && b->ref_dir == 2 && b->func_type == a->func_type,
                 "record 6 and 7 fields survive");
        SQ_CHECK(strcmp(b->resp_name, "disc") == 0 && strcmp(b->id[0], "round trip") == 0 &&
                     strcmp(b->axis[0].units, "Hz") == 0 && b->axis[1].data_type == 12,
                 "names and axis records survive");
        double ex = 0, ey = 0;
        for (size_t k = 0; k < a->n && k < b->n; k++) {
            ex = fmax(ex, fabs(b->x[k] - a->x[k]) / fabs(a->x[k]));
            ey = fmax(ey, cabs(b->y[k] - a->y[k]) / fmax(cabs(a->y[k]), 1e-3));
        }
        SQ_CHECK(ex <= (binary && a->is_double ? 1e-15 : 1e-5), "abscissa round trip");
        SQ_CHECK(ey <= (binary ? (a->is_double ? 1e-15 : 1e-7) : tol), "ordinate round trip");
    }
    SQ_CHECK_REL(g.nodes[1].xyz[2], -3.5, 1e-5, "node coordinate (E13.5)");
    SQ_CHECK_REL(g.units.temperature_offset, 273.15, 1e-12, "units record 3");
    sq_uff_file_free(&g);
    sq_uff_file_free(&f);
    unlink(path);
}

/* Text of a small dataset 58 with `nvalues` promised and the given data lines. */
static void make58(char *buf, size_t size, int nvalues, int spacing, int otype, const char *data)
{
    snprintf(buf, size,
             "    -1\n    58\nid1\nid2\nid3\nid4\nid5\n"
             "    4         1    1         0       NONE         1   3       NONE         1   3\n"
             "%10d%10d%10d  0.00000E+00  1.00000E+00  0.00000E+00\n"
             "        18    0    0    0 Frequency            Hz\n"
             "        12    0    0    0 Acceleration         m/s^2\n"
             "        13    0    0    0 Force                N\n"
             "         0    0    0    0 NONE                 NONE\n%s",
             otype, nvalues, spacing, data);
}

static void expect_reject(sq_ctx *ctx, const char *name, const char *text, const char *want)
{
    const char *path = tmp_path(name);
    write_text(path, text);
    sq_uff_file g;
    SQ_CHECK_STATUS(sq_uff_read(ctx, path, &g), SQ_ERR_INPUT, ctx);
    const char *msg = sq_ctx_last_error(ctx);
    int ok = strstr(msg, want) != NULL && strstr(msg, "dataset 58") != NULL;
    SQ_CHECK(ok, name);
    if (!ok)
        fprintf(stderr, "  message was: %s\n", msg);
    unlink(path);
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    round_trip(ctx, 0);
    round_trip(ctx, 1);

    /* Variations of real exports: CRLF ends, D exponents, values run together, short lines. */
    char buf[4096];
    make58(buf, sizeof buf, 3, 1, 4, "  1.0D+00-2.5D-01  3.0E+00\n    -1\n");
    char crlf[8192];
    size_t j = 0;
    for (size_t i = 0; buf[i]; i++) {
        if (buf[i] == '\n')
            crlf[j++] = '\r';
        crlf[j++] = buf[i];
    }
    crlf[j] = '\0';
    write_text(tmp_path("var.uff"), crlf);
    sq_uff_file g;
    SQ_CHECK_STATUS(sq_uff_read(ctx, tmp_path("var.uff"), &g), SQ_OK, ctx);
    if (g.nfunctions == 1) {
        SQ_CHECK_REL(creal(g.functions[0].y[1]), -0.25, 1e-15, "D exponent and touching fields");
        SQ_CHECK_REL(g.functions[0].x[2], 2.0, 1e-15, "even abscissa x0 + 2 dx");
        SQ_CHECK(strcmp(g.functions[0].axis[1].units, "m/s^2") == 0, "short axis line");
    }
    sq_uff_file_free(&g);
    unlink(tmp_path("var.uff"));

    /* Malformed files: dataset number and line in the message. */
    make58(buf, sizeof buf, 4, 1, 4, "  1.0E+00  2.0E+00  3.0E+00\n    -1\n");
    expect_reject(ctx, "fewer.uff", buf, "test_ema_uff_");
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), ":15: dataset 58") != NULL, "line 15 (the early -1) named");
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), "promised") != NULL, "fewer values than promised");
    make58(buf, sizeof buf, 4, 1, 4, "  1.0E+00  2.0E+00\n");
    expect_reject(ctx, "truncated.uff", buf, "truncated");
    make58(buf, sizeof buf, 3, 0, 4, "  1.0E+00  2.0E+00  3.0E+00  4.0E+00\n  2.5E+00  1.0E+00\n    -1\n");
    expect_reject(ctx, "nonmono.uff", buf, "not increasing");
    make58(buf, sizeof buf, 3, 1, 9, "  1.0E+00  2.0E+00  3.0E+00\n    -1\n");
    expect_reject(ctx, "otype.uff", buf, "ordinate data type 9");
    make58(buf, sizeof buf, 2, 1, 4, "  1.0E+00  abc\n    -1\n");
    expect_reject(ctx, "nan.uff", buf, "not a number");
    make58(buf, sizeof buf, 2, 1, 4, "  1.0E+00  2.0E+00  3.0E+00\n    -1\n");
    expect_reject(ctx, "more.uff", buf, "more values");

    /* The pyuff sample: three accelerance FRFs equal to the plain-text copies. */
    char p[1024], q[1024];
    if (!sq_test_shared("data/pyuff-beam/pyuff_meas_points_frf58.uff", p, sizeof p)) {
        printf("shared pyuff-beam data absent: its check skipped\n");
    } else {
        SQ_CHECK_STATUS(sq_uff_read(ctx, p, &g), SQ_OK, ctx);
        SQ_CHECK(g.nfunctions == 3 && g.functions[0].n == 1001, "three FRFs of 1001 values");
        for (int m = 0; m < 3 && g.nfunctions == 3; m++) {
            char rel[64];
            snprintf(rel, sizeof rel, "data/pyuff-beam/meas_point_%d.txt", m + 1);
            FILE *t = fopen(sq_test_shared(rel, q, sizeof q), "r");
            double emax = 0, re, im;
            size_t k = 0;
            while (t && k < 1001 && fscanf(t, " (%lf%lfj)", &re, &im) == 2) {
                emax = fmax(emax, cabs(g.functions[m].y[k] - (re + I * im)) / fmax(cabs(re + I * im), 1e-6));
                k++;
            }
            if (t)
                fclose(t);
            SQ_CHECK(k == 1001 && emax < 1e-11, "UFF values equal the text copy (E20.12)");
            SQ_CHECK(g.functions[m].ref_node == m + 1 && g.functions[m].resp_node == 1,
                     "reference nodes 1, 2, 3; response node 1");
        }
        sq_uff_file_free(&g);
    }
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
