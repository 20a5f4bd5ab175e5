/* sq_core.h: status codes, the analysis context (errors, log, progress, threads). */
#ifndef SQ_CORE_H
#define SQ_CORE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SQ_VERSION "0.1.0"

/* X(name, exit code of the CLI, message).  Exit 2 = bad input, 1 = numerical failure. */
#define SQ_STATUS_LIST(X)                                                        \
    X(SQ_OK, 0, "success")                                                       \
    X(SQ_ERR_INPUT, 2, "invalid input")                                          \
    X(SQ_ERR_USAGE, 2, "invalid command-line usage")                             \
    X(SQ_ERR_IO, 2, "file input/output failed")                                  \
    X(SQ_ERR_NOMEM, 1, "out of memory")                                          \
    X(SQ_ERR_NOCONV, 1, "numerical method did not converge")                     \
    X(SQ_ERR_SINGULAR, 1, "matrix is singular or not positive definite")         \
    X(SQ_ERR_UNSTABLE, 1, "time integration became unstable")                    \
    X(SQ_ERR_LIBRARY, 1, "a numerical library reported an error")                \
    X(SQ_ERR_INTERNAL, 1, "internal error")

typedef enum {
#define SQ_STATUS_ENUM(name, code, msg) name,
    SQ_STATUS_LIST(SQ_STATUS_ENUM)
#undef SQ_STATUS_ENUM
    SQ_STATUS_COUNT
} sq_status;

/* Fixed English text for a status; never NULL. */
const char *sq_strerror(sq_status status);
/* Exit code the command-line tool uses for a status: 0, 1 (numerical) or 2 (bad input). */
int sq_status_exit_code(sq_status status);

typedef enum { SQ_LOG_DEBUG, SQ_LOG_INFO, SQ_LOG_WARNING } sq_log_level;

/* Log sink: receives one finished message (no trailing newline). */
typedef void (*sq_log_fn)(sq_log_level level, const char *message, void *user);
/* Progress sink: fraction in [0, 1] of the named stage.  A non-SQ_OK return cancels the analysis. */
typedef sq_status (*sq_progress_fn)(double fraction, const char *stage, void *user);

/* The context every analysis runs in: last-error detail, callbacks, thread count.
 * One context per thread of analyses; the library keeps no other mutable state. */
typedef struct sq_ctx sq_ctx;

sq_ctx *sq_ctx_create(void);
void sq_ctx_free(sq_ctx *ctx);
void sq_ctx_set_log(sq_ctx *ctx, sq_log_fn fn, void *user);
void sq_ctx_set_progress(sq_ctx *ctx, sq_progress_fn fn, void *user);
/* Threads used by parallel loops (OpenMP); 0 = the OpenMP default. */
void sq_ctx_set_threads(sq_ctx *ctx, int threads);
int sq_ctx_threads(const sq_ctx *ctx);
/* Every plot written as .png also gets an .svg copy beside it (the CLI's --svg). */
void sq_ctx_set_svg_copies(sq_ctx *ctx, int on);
int sq_ctx_svg_copies(const sq_ctx *ctx);

/* The detail of the last error ("file:line: ..."), possibly several lines; "" when none. */
const char *sq_ctx_last_error(const sq_ctx *ctx);
void sq_ctx_clear_error(sq_ctx *ctx);

/* Record an error detail (replacing the previous one) and return status, so that
 * "return sq_error(ctx, SQ_ERR_INPUT, "...", ...);" reads naturally.  ctx may be NULL. */
sq_status sq_error(sq_ctx *ctx, sq_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Append one more line to the error detail (for reporting every problem of a file). */
void sq_error_append(sq_ctx *ctx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

void sq_log(sq_ctx *ctx, sq_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Report progress; returns the callback's status (SQ_OK when none is set). */
sq_status sq_progress(sq_ctx *ctx, double fraction, const char *stage);

/* Small helpers shared by all modules. */
/* calloc that records an SQ_ERR_NOMEM detail in ctx on failure; free with free(). */
void *sq_calloc(sq_ctx *ctx, size_t count, size_t size);
char *sq_strdup(const char *s);

/* Failing allocator for tests that prove every error path frees what it allocated
 * (CSparse Tcov style): after `count` more successful sq_calloc calls on this context,
 * sq_calloc fails.  A negative count (the default) never fails. */
void sq_ctx_fail_alloc_after(sq_ctx *ctx, long count);

#ifdef __cplusplus
}
#endif
#endif
