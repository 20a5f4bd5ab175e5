/* dyn_test_model.h: a lumped model from INI text, for the dyn tests (prints the loader's
 * messages and returns NULL when the text is not a valid model). */
#ifndef SQ_DYN_TEST_MODEL_H
#define SQ_DYN_TEST_MODEL_H

#include <stdio.h>

#include "squeal/sq_core.h"
#include "squeal/sq_dyn.h"

static inline sq_dyn_model *model_from(sq_ctx *ctx, const char *text)
{
    sq_config *cfg = NULL;
    sq_dyn_model *m = NULL;
    if (sq_config_parse_string(ctx, "test.ini", text, &cfg) != SQ_OK)
        return NULL;
    sq_status s = sq_dyn_model_create(ctx, cfg, &m);
    if (sq_config_finish(ctx, cfg) != SQ_OK || s != SQ_OK) {
        fprintf(stderr, "model: %s\n", sq_ctx_last_error(ctx));
        sq_dyn_model_free(m);
        m = NULL;
    }
    sq_config_free(cfg);
    return m;
}

#endif
