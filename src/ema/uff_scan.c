/* uff_scan.c: line scanner of the Universal File Format reader.  Hand-written because no
 * Debian library reads UFF; tolerant of what real exports do (CRLF, D exponents, values
 * run together in fixed-width fields, short lines, tabs). */
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "uff_impl.h"

int uff_next_line(uff_scan *s)
{
    if (s->pos >= s->size)
        return 0;
    size_t start = s->pos, end = start;
    while (end < s->size && s->buf[end] != '\n')
        end++;
    s->pos = end < s->size ? end + 1 : end;
    size_t len = end - start;
    if (len > 0 && s->buf[start + len - 1] == '\r')
        len--;
    if (len >= sizeof s->cur)
        len = sizeof s->cur - 1;
    memcpy(s->cur, s->buf + start, len);
    s->cur[len] = '\0';
    for (size_t i = 0; i < len; i++)
        if (s->cur[i] == '\t' || s->cur[i] == '\0')
            s->cur[i] = ' ';
    s->curlen = len;
    s->line++;
    return 1;
}

int uff_is_delim(const char *line)
{
    while (*line == ' ')
        line++;
    if (line[0] != '-' || line[1] != '1')
        return 0;
    line += 2;
    while (*line == ' ')
        line++;
    return *line == '\0';
}

sq_status uff_fail(uff_scan *s, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (s->dataset > 0)
        return sq_error(s->ctx, SQ_ERR_INPUT, "%s:%d: dataset %d: %s", s->path, s->line,
                        s->dataset, msg);
    return sq_error(s->ctx, SQ_ERR_INPUT, "%s:%d: %s", s->path, s->line, msg);
}

sq_status uff_int(uff_scan *s, double v, int lo, int hi, const char *what, int *out)
{
    if (!isfinite(v) || v != floor(v) || v < lo || v > hi)
        return uff_fail(s, "%s %g: must be an integer in %d..%d", what, v, lo, hi);
    *out = (int)v;
    return SQ_OK;
}

int uff_numbers(const char *text, double *out, int max)
{
    char tmp[1024];
    size_t n = strlen(text);
    if (n >= sizeof tmp)
        n = sizeof tmp - 1;
    for (size_t i = 0; i < n; i++)
        tmp[i] = (text[i] == 'D' || text[i] == 'd') ? 'E' : text[i];
    tmp[n] = '\0';
    int count = 0;
    char *p = tmp;
    for (;;) {
        while (*p == ' ' || *p == ',')
            p++;
        if (*p == '\0')
            return count;
        char *end;
        double v = strtod(p, &end);
        if (end == p)
            return -1;
        if (count < max)
            out[count] = v;
        count++;
        p = end;
    }
}

int uff_field_int(const char *line, size_t col, size_t width, int def, int *out)
{
    size_t len = strlen(line);
    char f[32];
    size_t k = 0;
    for (size_t i = col; i < col + width && i < len && k < sizeof f - 1; i++)
        f[k++] = line[i];
    f[k] = '\0';
    char *p = f;
    while (*p == ' ')
        p++;
    if (*p == '\0') {
        *out = def;
        return 1;
    }
    char *end;
    long v = strtol(p, &end, 10);
    while (*end == ' ')
        end++;
    if (*end != '\0' || v < INT_MIN || v > INT_MAX)
        return 0;
    *out = (int)v;
    return 1;
}

void uff_field_str(const char *line, size_t col, size_t width, char *dst)
{
    size_t len = strlen(line), k = 0;
    for (size_t i = col; i < col + width && i < len; i++)
        dst[k++] = line[i];
    dst[k] = '\0';
    while (k > 0 && dst[k - 1] == ' ')
        dst[--k] = '\0';
    size_t lead = 0;
    while (dst[lead] == ' ')
        lead++;
    memmove(dst, dst + lead, k - lead + 1);
}

sq_status uff_read_values(uff_scan *s, double *out, size_t n, const char *what)
{
    size_t got = 0;
    double tmp[64];
    while (got < n) {
        if (!uff_next_line(s))
            return uff_fail(s, "file ends after %zu of %zu %s (truncated dataset)", got, n,
                            what);
        if (uff_is_delim(s->cur))
            return uff_fail(s, "dataset ends after %zu of %zu %s promised by its header", got,
                            n, what);
        int k = uff_numbers(s->cur, tmp, 64);
        if (k < 0)
            return uff_fail(s, "not a number in %s: \"%.40s\"", what, s->cur);
        if (k > 64 || got + (size_t)k > n)
            return uff_fail(s, "more %s than the header promises (%zu)", what, n);
        memcpy(out + got, tmp, (size_t)k * sizeof *tmp);
        got += (size_t)k;
    }
    return SQ_OK;
}

sq_status uff_expect_delim(uff_scan *s)
{
    for (;;) {
        if (!uff_next_line(s))
            return uff_fail(s, "file ends before the closing -1 (truncated dataset)");
        if (uff_is_delim(s->cur))
            return SQ_OK;
        const char *p = s->cur;
        while (*p == ' ')
            p++;
        if (*p != '\0')
            return uff_fail(s, "more values than the header promises: \"%.40s\"", s->cur);
    }
}

sq_status uff_skip_dataset(uff_scan *s)
{
    while (uff_next_line(s))
        if (uff_is_delim(s->cur))
            return SQ_OK;
    return uff_fail(s, "file ends before the closing -1 (truncated dataset)");
}

void uff_fmt_e(char *dst, int w, int digits, double v)
{
    /* C prints 1.234560E+00; Fortran readers accept it (Ew.d with a leading digit). */
    snprintf(dst, (size_t)w + 1, "%*.*E", w, digits, v);
}
