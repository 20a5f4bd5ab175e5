/* ctx.c: the analysis context: last-error detail, log and progress callbacks, threads. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "squeal/sq_core.h"

struct sq_ctx {
    char *error;          /* last-error detail, "" when none */
    size_t error_len;
    sq_log_fn log;
    void *log_user;
    sq_progress_fn progress;
    void *progress_user;
    int threads;
    int svg_copies;
    long fail_alloc_after; /* tests: sq_calloc fails after this many successes; < 0 never */
};

/* The context's own storage (itself and its error text) is the one allocation outside the
 * sq_malloc family: it exists before any context does, and an error detail must not be lost
 * to the test allocator's countdown. */
sq_ctx *sq_ctx_create(void)
{
    sq_ctx *ctx = calloc(1, sizeof *ctx);
    if (!ctx)
        return NULL;
    ctx->error = calloc(1, 1);
    if (!ctx->error) {
        free(ctx);
        return NULL;
    }
    ctx->fail_alloc_after = -1;
    return ctx;
}

void sq_ctx_free(sq_ctx *ctx)
{
    if (!ctx)
        return;
    free(ctx->error);
    free(ctx);
}

void sq_ctx_set_log(sq_ctx *ctx, sq_log_fn fn, void *user)
{
    ctx->log = fn;
    ctx->log_user = user;
}

void sq_ctx_set_progress(sq_ctx *ctx, sq_progress_fn fn, void *user)
{
    ctx->progress = fn;
    ctx->progress_user = user;
}

void sq_ctx_set_threads(sq_ctx *ctx, int threads) { ctx->threads = threads > 0 ? threads : 0; }
void sq_ctx_set_svg_copies(sq_ctx *ctx, int on) { ctx->svg_copies = on != 0; }
int sq_ctx_svg_copies(const sq_ctx *ctx) { return ctx ? ctx->svg_copies : 0; }
int sq_ctx_threads(const sq_ctx *ctx) { return ctx ? ctx->threads : 0; }
void sq_ctx_fail_alloc_after(sq_ctx *ctx, long count) { ctx->fail_alloc_after = count; }

const char *sq_ctx_last_error(const sq_ctx *ctx) { return ctx && ctx->error ? ctx->error : ""; }

void sq_ctx_clear_error(sq_ctx *ctx)
{
    if (ctx && ctx->error) {
        ctx->error[0] = '\0';
        ctx->error_len = 0;
    }
}

/* Append a formatted line; keeps the old text when memory runs out. */
static void append_v(sq_ctx *ctx, const char *fmt, va_list ap)
{
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap2);
    va_end(ap2);
    if (n < 0)
        return;
    size_t sep = ctx->error_len > 0 ? 1 : 0;
    char *grown = realloc(ctx->error, ctx->error_len + sep + (size_t)n + 1);
    if (!grown)
        return;
    ctx->error = grown;
    if (sep)
        ctx->error[ctx->error_len++] = '\n';
    vsnprintf(ctx->error + ctx->error_len, (size_t)n + 1, fmt, ap);
    ctx->error_len += (size_t)n;
}

sq_status sq_error(sq_ctx *ctx, sq_status status, const char *fmt, ...)
{
    if (!ctx)
        return status;
    sq_ctx_clear_error(ctx);
    va_list ap;
    va_start(ap, fmt);
    append_v(ctx, fmt, ap);
    va_end(ap);
    return status;
}

void sq_error_append(sq_ctx *ctx, const char *fmt, ...)
{
    if (!ctx)
        return;
    va_list ap;
    va_start(ap, fmt);
    append_v(ctx, fmt, ap);
    va_end(ap);
}

void sq_log(sq_ctx *ctx, sq_log_level level, const char *fmt, ...)
{
    if (!ctx || !ctx->log)
        return;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    ctx->log(level, buf, ctx->log_user);
}

sq_status sq_progress(sq_ctx *ctx, double fraction, const char *stage)
{
    if (!ctx || !ctx->progress)
        return SQ_OK;
    return ctx->progress(fraction, stage, ctx->progress_user);
}

/* The test allocator's countdown: 1 when this allocation is to fail (recorded in ctx). */
static int fail_now(sq_ctx *ctx)
{
    if (ctx && ctx->fail_alloc_after >= 0) {
        if (ctx->fail_alloc_after == 0) {
            sq_error(ctx, SQ_ERR_NOMEM, "out of memory (test allocator)");
            return 1;
        }
        ctx->fail_alloc_after--;
    }
    return 0;
}

void *sq_calloc(sq_ctx *ctx, size_t count, size_t size)
{
    if (fail_now(ctx))
        return NULL;
    void *p = calloc(count ? count : 1, size ? size : 1);
    if (!p)
        sq_error(ctx, SQ_ERR_NOMEM, "out of memory allocating %zu x %zu bytes", count, size);
    return p;
}

/* count x size in *n, checked for overflow and against the test countdown: 0 when the
 * allocation must fail (the detail recorded in ctx). */
static int block_size(sq_ctx *ctx, size_t count, size_t size, size_t *n)
{
    if (size && count > SIZE_MAX / size) {
        sq_error(ctx, SQ_ERR_NOMEM, "out of memory: %zu x %zu bytes overflow", count, size);
        return 0;
    }
    *n = count * size;
    return !fail_now(ctx);
}

void *sq_malloc(sq_ctx *ctx, size_t count, size_t size)
{
    size_t n;
    if (!block_size(ctx, count, size, &n))
        return NULL;
    void *p = malloc(n ? n : 1);
    if (!p)
        sq_error(ctx, SQ_ERR_NOMEM, "out of memory allocating %zu x %zu bytes", count, size);
    return p;
}

void *sq_realloc(sq_ctx *ctx, void *block, size_t count, size_t size)
{
    size_t n;
    if (!block_size(ctx, count, size, &n))
        return NULL;
    void *p = realloc(block, n ? n : 1);
    if (!p)
        sq_error(ctx, SQ_ERR_NOMEM, "out of memory growing a block to %zu x %zu bytes", count,
                 size);
    return p;
}

void sq_free_all(void *const *blocks, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(blocks[i]);
}

char *sq_strdup(sq_ctx *ctx, const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = sq_malloc(ctx, n, 1);
    if (d)
        memcpy(d, s, n);
    return d;
}
