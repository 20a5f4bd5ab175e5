/* fuzz_uff.c: the UFF reader (datasets 15, 55, 58, 58b, 164) on arbitrary bytes. */
#include "fuzz_input.h"
#include "squeal/sq_ema.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = sq_fuzz_file(data, size, path);
    sq_ctx *ctx = sq_ctx_create();
    if (fd >= 0 && ctx) {
        sq_uff_file f;
        sq_uff_read(ctx, path, &f);
        sq_uff_file_free(&f);
    }
    sq_ctx_free(ctx);
    if (fd >= 0)
        close(fd);
    return 0;
}
