/* test_ema_uff_hostile.c: hostile UFF files refused with SQ_ERR_INPUT and a message naming
 * the file, the line, the dataset and the field: numbers that are not integers where an
 * integer is meant (nan, inf, 1e300, 2.5) in datasets 58, 55 and 15, and a dataset 58/58b
 * header declaring 10^9 values in a file of a few hundred bytes, refused before anything is
 * allocated (within a second). */
#include <time.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_ema.h"

static char dir[512];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Write `text` (`len` bytes) as dir/name, read it and expect SQ_ERR_INPUT within a second
 * with a message that holds the file's name and each of the `want` strings. */
static void expect_refused(sq_ctx *ctx, const char *name, const char *text, size_t len,
                           const char *want1, const char *want2)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    SQ_CHECK(f != NULL, "hostile file written");
    if (!f)
        return;
    fwrite(text, 1, len, f);
    fclose(f);
    sq_uff_file g;
    double t0 = now();
    SQ_CHECK_STATUS(sq_uff_read(ctx, path, &g), SQ_ERR_INPUT, ctx);
    double dt = now() - t0;
    const char *msg = sq_ctx_last_error(ctx);
    int ok = strstr(msg, path) && strstr(msg, want1) && (!want2 || strstr(msg, want2));
    SQ_CHECK(ok, name);
    SQ_CHECK(dt < 1.0, "refused within a second");
    if (!ok || dt >= 1.0)
        fprintf(stderr, "  %s (%.2f s): %s\n", name, dt, msg);
    unlink(path);
}

static void expect_text(sq_ctx *ctx, const char *name, const char *text, const char *want1,
                        const char *want2)
{
    expect_refused(ctx, name, text, strlen(text), want1, want2);
}

/* A dataset 58 whose record 7 is `rec7` and axis record 8 `rec8`, then `data`. */
static void make58(char *buf, size_t size, const char *header, const char *rec7, const char *rec8,
                   const char *data)
{
    snprintf(buf, size,
             "    -1\n%s\nid1\nid2\nid3\nid4\nid5\n"
             "    4         1    1         0       NONE         1   3       NONE         1   3\n"
             "%s\n%s\n"
             "        12    0    0    0 Acceleration         m/s^2\n"
             "        13    0    0    0 Force                N\n"
             "         0    0    0    0 NONE                 NONE\n%s",
             header, rec7, rec8, data);
}

#define REC8 "        18    0    0    0 Frequency            Hz"
#define DATA "  1.0E+00  2.0E+00  3.0E+00\n    -1\n"

int main(void)
{
    snprintf(dir, sizeof dir, "%s/sq_uff_hostile_XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    SQ_CHECK(mkdtemp(dir) != NULL, "temporary directory");
    sq_ctx *ctx = sq_ctx_create();
    char buf[4096];

    /* Record 7's integers: count nan, inf, 1e300, 2.5; data type 4.5; spacing nan. */
    static const char *const rec7s[][3] = {
        {"count_nan.uff", "         4       nan         1", ":9: dataset 58: record 7: number of values nan: must be an integer in 1..1000000000"},
        {"count_inf.uff", "         6       inf         1", "record 7: number of values inf"},
        {"count_1e300.uff", "         6    1e300         1", "record 7: number of values 1e+300"},
        {"count_frac.uff", "         4       2.5         1", "record 7: number of values 2.5"},
        {"otype_frac.uff", "       4.5         3         1", "record 7: ordinate data type 4.5"},
        {"spacing_nan.uff", "         4         3       nan", "record 7: abscissa spacing nan"},
    };
    for (size_t i = 0; i < sizeof rec7s / sizeof rec7s[0]; i++) {
        char rec[128];
        snprintf(rec, sizeof rec, "%s  0.0E+00  1.0E+00  0.0E+00", rec7s[i][1]);
        make58(buf, sizeof buf, "    58", rec, REC8, DATA);
        expect_text(ctx, rec7s[i][0], buf, rec7s[i][2], NULL);
    }

    /* An axis record out of its columns (free format) with a NaN data type or exponent. */
    const char *rec7 = "         4         3         1  0.0E+00  1.0E+00  0.0E+00";
    make58(buf, sizeof buf, "    58", rec7, "nan 0 0 0                 Frequency            Hz",
           DATA);
    expect_text(ctx, "axis_nan.uff", buf, ":10: dataset 58: record 8: data type nan", NULL);
    make58(buf, sizeof buf, "    58", rec7, "18 1e300 0 0              Frequency            Hz",
           DATA);
    expect_text(ctx, "axis_exp.uff", buf, "record 8: length unit exponent 1e+300", NULL);

    /* Record 6 in free format with a node number beyond int. */
    snprintf(buf, sizeof buf,
             "    -1\n    58\nid1\nid2\nid3\nid4\nid5\n"
             "4 1 1 0 NONE 99999999999 3 NONE 1 3\n%s\n%s\n"
             "        12    0    0    0 Acceleration         m/s^2\n"
             "        13    0    0    0 Force                N\n"
             "         0    0    0    0 NONE                 NONE\n%s",
             rec7, REC8, DATA);
    expect_text(ctx, "rec6_node.uff", buf, "record 6: response node 1e+11", NULL);

    /* 10^9 values declared (complex even, so 2 x 10^9 numbers) in a file of a few hundred
     * bytes: refused at once, naming the declared count and what the file holds. */
    make58(buf, sizeof buf, "    58",
           "         6 1000000000         1  0.0E+00  1.0E+00  0.0E+00", REC8, DATA);
    expect_text(ctx, "huge_ascii.uff", buf,
                "declares 1000000000 values (2000000000 numbers), but only 35 bytes", NULL);
    /* The same in binary (58b): 8 x 10^9 bytes declared, a few present. */
    make58(buf, sizeof buf,
           "    58b     1     2        11  8000000000     0     0     0     0",
           "         4 1000000000         1  0.0E+00  1.0E+00  0.0E+00", REC8, "");
    size_t len = strlen(buf);
    memcpy(buf + len, "\0\0\0\0\0\0\xf0\x3f\n    -1\n", 16);
    expect_refused(ctx, "huge_binary.uff", buf, len + 16,
                   "(8000000000 declared, 16 left in the file)", "need 8000000000");

    /* Dataset 55: record 6's values per node and data type, record 7's counts, a node. */
    const char *head55 = "    -1\n    55\nid1\nid2\nid3\nid4\nid5\n";
    const char *tail55 = "  1.0E+02  0.0E+00  1.0E-02  0.0E+00\n         1\n"
                         "  1.0E+00  0.0E+00  0.0E+00\n    -1\n";
    snprintf(buf, sizeof buf, "%s         1         2         3         8         2       inf\n"
             "         2         4         1         1\n%s", head55, tail55);
    expect_text(ctx, "ds55_ndv.uff", buf, ":8: dataset 55: record 6: values per node inf", NULL);
    snprintf(buf, sizeof buf, "%s         1         2         3         8       nan         3\n"
             "         2         4         1         1\n%s", head55, tail55);
    expect_text(ctx, "ds55_dtype.uff", buf, "record 6: data type nan", NULL);
    snprintf(buf, sizeof buf, "%s         1         2         3         8         2         3\n"
             "         2     1e300         1         1\n%s", head55, tail55);
    expect_text(ctx, "ds55_nreal.uff", buf, "record 7: number of real values 1e+300", NULL);
    snprintf(buf, sizeof buf, "%s         1         2         3         8         2         3\n"
             "         2         4         1         1\n"
             "  1.0E+02  0.0E+00  1.0E-02  0.0E+00\n       nan\n"
             "  1.0E+00  0.0E+00  0.0E+00\n    -1\n", head55);
    expect_text(ctx, "ds55_node.uff", buf, ":11: dataset 55: node number nan", NULL);
    /* The same shape with sane numbers is read (the test files are otherwise valid). */
    snprintf(buf, sizeof buf, "%s         1         2         3         8         2         3\n"
             "         2         4         1         1\n%s", head55, tail55);
    char path[600];
    snprintf(path, sizeof path, "%s/ds55_ok.uff", dir);
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(buf, f);
        fclose(f);
        sq_uff_file g;
        SQ_CHECK_STATUS(sq_uff_read(ctx, path, &g), SQ_OK, ctx);
        SQ_CHECK(g.nshapes == 1 && g.shapes[0].nnodes == 1 && g.shapes[0].nodes[0] == 1,
                 "the sane dataset 55 read");
        sq_uff_file_free(&g);
        unlink(path);
    }

    /* Datasets 15 and 2411: node labels and coordinate systems. */
    expect_text(ctx, "ds15_label.uff", "    -1\n    15\n  nan 0 0 0 0.0 0.0 0.0\n    -1\n",
                ":3: dataset 15: node label nan", NULL);
    expect_text(ctx, "ds2411_cs.uff",
                "    -1\n  2411\n  1 1e300 1 11\n  0.0 0.0 0.0\n    -1\n",
                ":3: dataset 2411: node coordinate system 1e+300", NULL);

    sq_ctx_free(ctx);
    rmdir(dir);
    SQ_TEST_DONE();
}
