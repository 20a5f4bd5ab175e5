/* fuzz_ini_model.c: the INI reader and the lumped-model loader on arbitrary text. */
#include "fuzz_input.h"
#include "squeal/sq_dyn.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = sq_fuzz_text(data, size);
    sq_ctx *ctx = sq_ctx_create();
    sq_config *cfg = NULL;
    if (text && ctx && sq_config_parse_string(ctx, "fuzz.ini", text, &cfg) == SQ_OK) {
        sq_dyn_model *m = NULL;
        if (sq_dyn_model_create(ctx, cfg, &m) == SQ_OK)
            sq_config_finish(ctx, cfg);
        sq_dyn_model_free(m);
    }
    sq_config_free(cfg);
    sq_ctx_free(ctx);
    free(text);
    return 0;
}
