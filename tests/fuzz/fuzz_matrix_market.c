/* fuzz_matrix_market.c: the Matrix Market reader of [matrices] on arbitrary bytes. */
#include "fuzz_input.h"
#include "squeal/sq_sparse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = sq_fuzz_file(data, size, path);
    sq_ctx *ctx = sq_ctx_create();
    if (fd >= 0 && ctx) {
        sq_sparse *A = NULL;
        sq_sparse_read(ctx, path, "fuzzed matrix", &A);
        sq_sparse_free(A);
    }
    sq_ctx_free(ctx);
    if (fd >= 0)
        close(fd);
    return 0;
}
