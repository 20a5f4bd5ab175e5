/* test_plate_alloc.c: every error path of the plate module frees what it allocated: each
 * allocation in turn is made to fail (CSparse Tcov style); run under valgrind by ctest. */
#include "sq_test.h"
#include "squeal/sq_plate.h"

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    sq_disc rotor = {0.045, 0.133, 0.012, SQ_EDGE_CLAMPED, SQ_EDGE_FREE, {1.2e11, 0.211, 7200}};
    sq_plate_measured meas[2] = {{963, -1, -1, 2}, {1184, -1, -1, 3}};
    sq_plate_measured labelled[2] = {{963, 0, 0, 2}, {1184, 2, 0, 3}};
    int failures_seen = 0, successes = 0;
    /* Fail the k-th allocation, k = 0, 1, ..., until the call succeeds. */
    for (int variant = 0; variant < 2; variant++) /* the unlabelled fit runs sq_plate_run */ {
        for (long k = 0, done = 0; !done && k < 100; k++) {
            sq_ctx_fail_alloc_after(ctx, k);
            sq_status s;
            {
                sq_plate_fit_result r;
                s = variant == 0 ? sq_plate_fit_run(ctx, &rotor, &(sq_plate_fit_options){SQ_PLATE_FIT_THICKNESS}, meas, 2, "m", &r)
                                 : sq_plate_fit_run(ctx, &rotor, &(sq_plate_fit_options){SQ_PLATE_FIT_THICKNESS}, labelled, 2, "m", &r);
                if (s == SQ_OK)
                    sq_plate_fit_result_free(&r);
            }
            SQ_CHECK(s == SQ_OK || s == SQ_ERR_NOMEM, "only success or out of memory");
            failures_seen += s == SQ_ERR_NOMEM;
            successes += s == SQ_OK;
            done = s == SQ_OK;
        }
    }
    SQ_CHECK(failures_seen > 0 && successes > 0, "allocations failed and succeeded");
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
