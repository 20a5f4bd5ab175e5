/* fuzz_hammer_csv.c: the hammer-test CSV reader (core's CSV reader under it) on arbitrary
 * bytes. */
#include "fuzz_input.h"
#include "squeal/sq_ema.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = sq_fuzz_file(data, size, path);
    sq_ctx *ctx = sq_ctx_create();
    if (fd >= 0 && ctx) {
        sq_ema_hammer rec;
        sq_ema_hammer_read(ctx, path, &rec);
        sq_ema_hammer_free(&rec);
    }
    sq_ctx_free(ctx);
    if (fd >= 0)
        close(fd);
    return 0;
}
