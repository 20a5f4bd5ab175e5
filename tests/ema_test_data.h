/* ema_test_data.h: inputs for the ema tests that run the module's entry points end to end:
 * a hammer recording of a known two-mode system, its FRFs as UFF 58 functions, and mode
 * sets (JSON with shapes, CSV with labels) near its modes. */
#ifndef SQ_EMA_TEST_DATA_H
#define SQ_EMA_TEST_DATA_H

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "squeal/sq_core.h"
#include "squeal/sq_ema.h"

/* The FRFs of an estimate as UFF 58 functions (what sq_ema_frf_write puts in frf.uff). */
static inline sq_status ema_test_to_uff(sq_ctx *ctx, const sq_ema_frf *frf, sq_uff_file *u)
{
    memset(u, 0, sizeof *u);
    u->functions = sq_calloc(ctx, frf->nch, sizeof *u->functions);
    if (!u->functions)
        return SQ_ERR_NOMEM;
    for (size_t c = 0; c < frf->nch; c++) {
        sq_uff_function *fn = &u->functions[c];
        sq_uff_function_init(fn);
        if (sq_uff_function_alloc(ctx, fn, frf->nf) != SQ_OK)
            return SQ_ERR_NOMEM;
        u->nfunctions++;
        fn->resp_node = frf->resp_node[c];
        fn->resp_dir = frf->resp_dir[c];
        fn->ref_node = 0;
        fn->ref_dir = 3;
        fn->x0 = frf->freq[0];
        fn->dx = frf->freq[1] - frf->freq[0];
        fn->axis[1].data_type = 8; /* receptance */
        for (size_t k = 0; k < frf->nf; k++) {
            fn->x[k] = frf->freq[k];
            fn->y[k] = frf->h[c * frf->nf + k];
        }
    }
    return SQ_OK;
}

/* Two modes (40 and 95 Hz, unit modal masses) seen at two dofs, struck three times at dof
 * 1 by an 8-sample haversine; the response is the exact impulse response summed over the
 * force samples. */
static inline void ema_test_write_recording(const char *path)
{
    const double fs = 2000, fr[2] = {40, 95}, zr[2] = {0.02, 0.015};
    const double phi[2][2] = {{0.6, 0.8}, {0.8, -0.6}}; /* phi[dof][mode] */
    const size_t n = 12000, npulse = 8;
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    fprintf(f, "time_s,force_n,x1_m,x2_m\n");
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs, force = 0, x[2] = {0, 0};
        for (int h = 0; h < 3; h++) {
            size_t i0 = (size_t)(0.05 * fs) + (size_t)h * (size_t)(2 * fs);
            for (size_t j = 0; j < npulse; j++) {
                double fj = 0.5 * (1 - cos(2 * M_PI * (double)j / (double)npulse)) * 100;
                if (i == i0 + j)
                    force = fj;
                if (i < i0 + j)
                    continue;
                double tau = (double)(i - i0 - j) / fs;
                for (int r = 0; r < 2; r++) {
                    double w = 2 * M_PI * fr[r], wd = w * sqrt(1 - zr[r] * zr[r]);
                    double g = exp(-zr[r] * w * tau) * sin(wd * tau) / wd * fj / fs;
                    for (int d = 0; d < 2; d++)
                        x[d] += phi[d][r] * phi[0][r] * g;
                }
            }
        }
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", t, force, x[0], x[1]);
    }
    fclose(f);
}

static inline void ema_test_write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* Analysis modes with shapes at three dofs (the third labelled in-plane). */
static const char *const ema_test_analysis_json =
    "{\"method\": \"fe\", \"modes\": ["
    "{\"frequency_hz\": 41, \"nodal_diameters\": 2, \"nodal_circles\": 0, \"shape\": "
    "{\"nodes\": [1, 2, 3], \"directions\": [3, 3, 3], \"real\": [0.7, 1, 0.7], "
    "\"imag\": [0, 0, 0]}},"
    "{\"frequency_hz\": 93, \"nodal_diameters\": 3, \"nodal_circles\": 0, \"shape\": "
    "{\"nodes\": [1, 2, 3], \"directions\": [3, 3, 3], \"real\": [1, 0, -1], "
    "\"imag\": [0, 0.1, 0]}},"
    "{\"frequency_hz\": 120, \"family\": \"in_plane_radial\", \"shape\": "
    "{\"nodes\": [1, 2, 3], \"directions\": [3, 3, 3], \"real\": [0.7, -1, 0.7], "
    "\"imag\": [0, 0, 0]}}]}\n";
/* Test modes by frequency and nodal labels. */
static const char *const ema_test_test_csv = "frequency_hz,nodal_diameters,nodal_circles\n40,2,0\n95,3,0\n130,,\n";

#endif
