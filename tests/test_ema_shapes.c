/* test_ema_shapes.c: identified mode shapes as UFF dataset 55 (sq_ema_modal_to_uff, then
 * sq_uff_write, sq_uff_read): the values, poles and DOF mapping survive the round trip to
 * the format's precision (E13.5), the records sit in the fixed columns of the SDRC
 * "Universal File Datasets Summary" (checked with sscanf, independently of squeal's reader),
 * and writing what was read gives the same bytes.  The shapes are the closed-form modes of a
 * fixed-fixed chain of three equal masses, phi_jr = sin(j r pi / 4) (Meirovitch), rotated by
 * a small phase so that the imaginary parts are exercised too. */
#include <complex.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_ema.h"

static const char *tmp_path(const char *name)
{
    static char buf[2][512];
    static int k;
    k ^= 1;
    snprintf(buf[k], sizeof buf[k], "%s/sq_test_ema_shapes_%d_%s",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (int)getpid(), name);
    return buf[k];
}

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)len + 1);
    *n = b ? fread(b, 1, (size_t)len, f) : 0;
    if (b)
        b[*n] = '\0';
    fclose(f);
    return b;
}

#define NCH 4
#define NM 3

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    /* Four channels: Z at node 1, Z and -X at node 2 (two DOFs of one node), scalar at node 3
     * (direction 0 fills Z). */
    sq_ema_frf frf;
    SQ_CHECK_STATUS(sq_ema_frf_alloc(ctx, &frf, 4, NCH), SQ_OK, ctx);
    const int node[NCH] = {1, 2, 2, 3}, dir[NCH] = {3, 3, -1, 0};
    for (int c = 0; c < NCH; c++) {
        frf.dof_node[c] = frf.resp_node[c] = node[c];
        frf.dof_dir[c] = frf.resp_dir[c] = dir[c];
    }
    sq_ema_modal modal = {0};
    modal.nmodes = NM;
    modal.nch = NCH;
    modal.modes = calloc(NM, sizeof *modal.modes);
    double complex want[NM][NCH];
    for (int r = 0; r < NM; r++) {
        sq_ema_mode *m = &modal.modes[r];
        /* omega_r = 2 sqrt(k/m) sin(r pi / 8), k/m = 2.5e6 s^-2; zeta_r = 2e-5 omega_r. */
        double w = 2 * sqrt(2.5e6) * sin((r + 1) * M_PI / 8), z = 2e-5 * w;
        m->lambda = -z * w + I * w * sqrt(1 - z * z);
        m->shape = calloc(NCH, sizeof *m->shape);
        double complex rot = cexp(I * 0.01 * (r + 1));
        for (int c = 0; c < NCH; c++) {
            int j = c < 2 ? c + 1 : c; /* channel 2 is the X DOF of node 2 */
            want[r][c] = sin(j * (r + 1) * M_PI / 4) * rot * (c == 2 ? 0.5 : 1.0);
            m->shape[c] = want[r][c];
        }
    }
    sq_uff_file u;
    SQ_CHECK_STATUS(sq_ema_modal_to_uff(ctx, &frf, &modal, &u), SQ_OK, ctx);
    SQ_CHECK(u.nshapes == NM && u.shapes[0].nnodes == 3, "three shapes at three nodes");
    const char *p1 = tmp_path("a.uff"), *p2 = tmp_path("b.uff");
    SQ_CHECK_STATUS(sq_uff_write(ctx, p1, &u, 0), SQ_OK, ctx);
    sq_uff_file g;
    SQ_CHECK_STATUS(sq_uff_read(ctx, p1, &g), SQ_OK, ctx);
    SQ_CHECK(g.nshapes == NM && g.nfunctions == 0, "three datasets 55 read back, nothing else");
    for (size_t r = 0; r < g.nshapes && r < NM; r++) {
        const sq_uff_shape *s = &g.shapes[r];
        SQ_CHECK(s->nnodes == 3 && s->nodes[0] == 1 && s->nodes[1] == 2 && s->nodes[2] == 3,
                 "node labels 1, 2, 3 in order");
        /* E13.5: 6 significant digits, half a unit of the last one relative. */
        double complex l = modal.modes[r].lambda;
        SQ_CHECK_REL(creal(s->lambda), creal(l), 5e-6, "pole real part (record 8, E13.5)");
        SQ_CHECK_REL(cimag(s->lambda), cimag(l), 5e-6, "pole imaginary part (record 8, E13.5)");
        if (s->nnodes != 3)
            continue;
        /* Expected X, Y, Z per node from the channel DOFs. */
        double complex ex[3][3] = {{0}};
        ex[0][2] = want[r][0];
        ex[1][2] = want[r][1];
        ex[1][0] = -want[r][2]; /* a -X measurement is minus the +X component */
        ex[2][2] = want[r][3];
        double err = 0;
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 3; c++)
                err = fmax(err, cabs(s->value[3 * k + c] - ex[k][c]));
        SQ_CHECK(err <= 5e-6, "shape components within E13.5 precision (max component 1)");
        printf("mode %zu: lambda %.6g%+.6gi, largest component error %.2e\n", r + 1,
               creal(s->lambda), cimag(s->lambda), err);
    }
    /* The text layout, read with fixed-width fields as other tools' readers do. */
    size_t n = 0;
    char *text = slurp(p1, &n);
    SQ_CHECK(text != NULL, "file readable");
    if (text) {
        int lines = 0, r6[6] = {0}, r7[4] = {0}, found = 0;
        char *save = NULL;
        for (char *ln = strtok_r(text, "\n", &save); ln; ln = strtok_r(NULL, "\n", &save)) {
            lines++;
            /* Dataset 55 starts at line 1 ("    -1"), 2 ("    55"), ID lines 3-7, record 6
             * at line 8, record 7 at line 9 (record numbers of the summary). */
            if (lines == 8)
                found += sscanf(ln, "%10d%10d%10d%10d%10d%10d", &r6[0], &r6[1], &r6[2], &r6[3],
                                &r6[4], &r6[5]) == 6;
            if (lines == 9)
                found += sscanf(ln, "%10d%10d%10d%10d", &r7[0], &r7[1], &r7[2], &r7[3]) == 4;
            if (lines == 2)
                found += strcmp(ln, "    55") == 0;
        }
        SQ_CHECK(found == 3, "dataset number, record 6 and record 7 in I10 fields");
        SQ_CHECK(r6[0] == 1 && r6[1] == 3 && r6[2] == 2 && r6[4] == 5 && r6[5] == 3,
                 "record 6: structural, complex eigenvalue, 3 DOF translation, complex single, 3 values");
        SQ_CHECK(r7[0] == 2 && r7[1] == 6 && r7[3] == 1, "record 7: 2 integers, 6 reals, mode 1");
        free(text);
    }
    /* Writing what was read gives the same bytes (the format is a fixed point). */
    SQ_CHECK_STATUS(sq_uff_write(ctx, p2, &g, 0), SQ_OK, ctx);
    size_t n1 = 0, n2 = 0;
    char *a = slurp(p1, &n1), *b = slurp(p2, &n2);
    SQ_CHECK(a && b && n1 == n2 && memcmp(a, b, n1) == 0, "second write byte-identical");
    free(a);
    free(b);
    unlink(p1);
    unlink(p2);
    sq_uff_file_free(&g);
    sq_uff_file_free(&u);
    for (int r = 0; r < NM; r++)
        free(modal.modes[r].shape);
    free(modal.modes);
    sq_ema_frf_free(&frf);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
