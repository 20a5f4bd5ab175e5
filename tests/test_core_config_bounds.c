/* test_core_config_bounds.c: what the configuration reader refuses at its limits: lines
 * longer than inih's buffer (which it would split, a long comment's tail becoming a live
 * setting), refused with their line number from a file and from text alike, and integers
 * beyond long's range, refused as out of range rather than read as LONG_MAX. */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_core.h"

static char text[1024];

/* "[cea]\n" then a line of `width` ';' followed by tail, then "last = 1\n". */
static const char *with_long_line(size_t width, const char *tail)
{
    size_t n = (size_t)snprintf(text, sizeof text, "[cea]\n");
    memset(text + n, ';', width);
    snprintf(text + n + width, sizeof text - n - width, "%s\nlast = 1\n", tail);
    return text;
}

/* The line a message names after "c.ini:", or 0. */
static int line_of(const char *msg)
{
    const char *p = strstr(msg, "c.ini:");
    return p ? atoi(p + 6) : 0;
}

/* Read body from a file and from memory: the same status, message line and line numbers;
 * *out is the one from memory, msg its message. */
static sq_status load_both(sq_ctx *ctx, const char *dir, const char *body, sq_config **out,
                           char *msg, size_t size)
{
    char path[128];
    snprintf(path, sizeof path, "%s/c.ini", dir);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(body, f);
        fclose(f);
    }
    sq_config *fc = NULL;
    sq_status a = sq_config_load(ctx, path, &fc);
    int fline = a == SQ_OK ? 0 : line_of(sq_ctx_last_error(ctx));
    sq_status b = sq_config_parse_string(ctx, "c.ini", body, out);
    snprintf(msg, size, "%s", b == SQ_OK ? "" : sq_ctx_last_error(ctx));
    SQ_CHECK(a == b && fline == line_of(msg), "a file and text read alike");
    if (fc && *out)
        SQ_CHECK(sq_config_line(fc, "cea", "last") == sq_config_line(*out, "cea", "last"),
                 "the same line numbers");
    sq_config_free(fc);
    remove(path);
    return b;
}

static void test_long_lines(sq_ctx *ctx, const char *dir)
{
    char msg[512];
    sq_config *cfg = NULL;
    /* the case: 199 ';' then mu_count = 7 must not set mu_count */
    SQ_CHECK_STATUS(load_both(ctx, dir, with_long_line(199, "mu_count = 7"), &cfg, msg,
                              sizeof msg), SQ_ERR_INPUT, ctx);
    SQ_CHECK(cfg == NULL, "no configuration from a file with an over-long line");
    SQ_CHECK(strstr(msg, "c.ini:2:") && strstr(msg, "longer than 199 characters"),
             "the message names the line and the limit");
    /* a comment of 250 characters: also refused */
    SQ_CHECK_STATUS(load_both(ctx, dir, with_long_line(250, ""), &cfg, msg, sizeof msg),
                    SQ_ERR_INPUT, ctx);
    /* up to 199 characters, with LF or CR LF, are read whole; the lines after keep
     * their numbers */
    static const char *const ends[] = {"", "\r"};
    for (int i = 0; i < 2; i++) {
        with_long_line(199, ends[i]);
        SQ_CHECK_STATUS(load_both(ctx, dir, text, &cfg, msg, sizeof msg), SQ_OK, ctx);
        SQ_CHECK(cfg && sq_config_line(cfg, "cea", "last") == 3, "199 characters: one line");
        sq_config_free(cfg);
        cfg = NULL;
    }
    SQ_CHECK_STATUS(load_both(ctx, dir, with_long_line(198, "\r"), &cfg, msg, sizeof msg), SQ_OK,
                    ctx);
    SQ_CHECK(cfg && sq_config_line(cfg, "cea", "last") == 3, "198 characters and CR LF");
    sq_config_free(cfg);
    cfg = NULL;
    /* 199 characters at the very end of the input, without a newline */
    size_t n = (size_t)snprintf(text, sizeof text, "[cea]\nlast = 1\n");
    memset(text + n, ';', 199);
    text[n + 199] = '\0';
    SQ_CHECK_STATUS(load_both(ctx, dir, text, &cfg, msg, sizeof msg), SQ_OK, ctx);
    sq_config_free(cfg);
}

static void test_integers(sq_ctx *ctx)
{
    long v = 5;
    SQ_CHECK(sq_parse_long("99999999999999999999", LONG_MIN, LONG_MAX, &v) == 1 && v == 5,
             "beyond long: out of range, not LONG_MAX");
    SQ_CHECK(sq_parse_long("-99999999999999999999", LONG_MIN, LONG_MAX, &v) == 1,
             "below long: out of range");
    SQ_CHECK(sq_parse_long(" 12 ", 0, 100, &v) == 0 && v == 12, "an integer with spaces");
    SQ_CHECK(sq_parse_long("101", 0, 100, &v) == 1, "above the range");
    static const char *const bad[] = {"", " ", "1 2", "+-1", "- 1", "0x10", "1.5", "1e3", "x"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        SQ_CHECK(sq_parse_long(bad[i], LONG_MIN, LONG_MAX, &v) == -1, "not an integer");

    sq_config *cfg = NULL;
    SQ_CHECK_STATUS(sq_config_parse_string(ctx, "i.ini", "[cea]\nmu_count = 99999999999999999999\n",
                                           &cfg), SQ_OK, ctx);
    if (!cfg)
        return;
    long count = 0;
    SQ_CHECK(sq_config_int(cfg, "cea", "mu_count", &count, 0, 101, 2, 1000000) == -1 &&
                 count == 101,
             "an integer beyond long is refused, the default kept");
    SQ_CHECK_STATUS(sq_config_finish(ctx, cfg), SQ_ERR_INPUT, ctx);
    SQ_CHECK(strstr(sq_ctx_last_error(ctx),
                    "i.ini:2: mu_count = 99999999999999999999 in [cea] is out of range; "
                    "accepted: [2, 1000000]") != NULL,
             "the message quotes the value and the range");
    sq_config_free(cfg);
}

int main(void)
{
    char dir[64] = "/tmp/sq_config_bounds_XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    sq_ctx *ctx = sq_ctx_create();
    test_long_lines(ctx, dir);
    test_integers(ctx);
    sq_ctx_free(ctx);
    rmdir(dir);
    SQ_TEST_DONE();
}
