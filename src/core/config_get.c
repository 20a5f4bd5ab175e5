/* config_get.c: typed getters of the configuration; each records its problem with the
 * file, line, key and accepted range, and returns -1, so one run reports every problem. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "config_impl.h"

/* Look a key up, marking its section known and the key asked for. */
static sq_config_entry *lookup(sq_config *cfg, const char *section, const char *key)
{
    sq_config_note_query(cfg, section, key);
    sq_config_section_rec *s = sq_config_find_section(cfg, section);
    if (s)
        s->known = 1;
    sq_config_entry *e = sq_config_find_entry(cfg, section, key);
    if (e)
        e->used = 1;
    return e;
}

static void missing(sq_config *cfg, const char *section, const char *key, const char *what)
{
    sq_config_problem_at(cfg, NULL, section, "missing required key '%s' in [%s] (%s)", key,
                         section, what);
}

/* "(0, inf) m" style text of an accepted range. */
static void range_text(char *buf, size_t size, double lo, double hi, int lo_open, int hi_open,
                       const char *unit)
{
    char a[32], b[32];
    if (isinf(lo))
        snprintf(a, sizeof a, "-inf");
    else
        snprintf(a, sizeof a, "%g", lo);
    if (isinf(hi))
        snprintf(b, sizeof b, "inf");
    else
        snprintf(b, sizeof b, "%g", hi);
    snprintf(buf, size, "%c%s, %s%c%s%s", lo_open || isinf(lo) ? '(' : '[', a, b,
             hi_open || isinf(hi) ? ')' : ']', unit && *unit ? " " : "", unit ? unit : "");
}

int sq_config_real(sq_config *cfg, const char *section, const char *key, double *out,
                   sq_real_spec spec)
{
    *out = spec.def;
    char range[128];
    range_text(range, sizeof range, spec.lo, spec.hi, spec.lo_open, spec.hi_open, spec.unit);
    sq_config_entry *e = lookup(cfg, section, key);
    if (!e) {
        if (spec.required) {
            char what[160];
            snprintf(what, sizeof what, "a number in %s", range);
            missing(cfg, section, key, what);
            return -1;
        }
        return 0;
    }
    char *end = NULL;
    errno = 0;
    double v = strtod(e->value, &end);
    while (end && isspace((unsigned char)*end))
        end++;
    if (end == e->value || (end && *end) || !isfinite(v)) {
        sq_config_problem_at(cfg, e, section, "%s = '%s' in [%s] is not a number (expected %s)",
                             key, e->value, section, range);
        return -1;
    }
    int below = spec.lo_open ? !(v > spec.lo) : !(v >= spec.lo);
    int above = spec.hi_open ? !(v < spec.hi) : !(v <= spec.hi);
    if (below || above) {
        sq_config_problem_at(cfg, e, section, "%s = %g in [%s] is out of range; accepted: %s", key,
                             v, section, range);
        return -1;
    }
    *out = v;
    return 1;
}

int sq_parse_long(const char *text, long lo, long hi, long *out)
{
    const char *p = text;
    while (isspace((unsigned char)*p))
        p++;
    const char *digits = p + (*p == '+' || *p == '-');
    if (!isdigit((unsigned char)*digits))
        return -1; /* strtol would also skip a second sign or spaces after the sign */
    char *end = NULL;
    errno = 0;
    long v = strtol(p, &end, 10);
    while (isspace((unsigned char)*end))
        end++;
    if (*end)
        return -1;
    if (errno == ERANGE || v < lo || v > hi)
        return 1;
    *out = v;
    return 0;
}

int sq_config_int(sq_config *cfg, const char *section, const char *key, long *out, int required,
                  long def, long lo, long hi)
{
    *out = def;
    sq_config_entry *e = lookup(cfg, section, key);
    if (!e) {
        if (required) {
            char what[96];
            snprintf(what, sizeof what, "an integer in [%ld, %ld]", lo, hi);
            missing(cfg, section, key, what);
            return -1;
        }
        return 0;
    }
    long v = 0;
    int bad = sq_parse_long(e->value, lo, hi, &v);
    if (bad < 0) {
        sq_config_problem_at(cfg, e, section,
                             "%s = '%s' in [%s] is not an integer (expected [%ld, %ld])", key,
                             e->value, section, lo, hi);
        return -1;
    }
    if (bad > 0) {
        sq_config_problem_at(cfg, e, section, "%s = %s in [%s] is out of range; accepted: [%ld, %ld]",
                             key, e->value, section, lo, hi);
        return -1;
    }
    *out = v;
    return 1;
}

static void choices_text(char *buf, size_t size, const char *const *choices)
{
    buf[0] = '\0';
    for (size_t i = 0; choices[i]; i++) {
        size_t n = strlen(buf);
        snprintf(buf + n, size - n, "%s%s", i ? " | " : "", choices[i]);
    }
}

int sq_config_choice(sq_config *cfg, const char *section, const char *key, int *out, int required,
                     int def, const char *const *choices)
{
    *out = def;
    char list[512];
    choices_text(list, sizeof list, choices);
    sq_config_entry *e = lookup(cfg, section, key);
    if (!e) {
        if (required) {
            char what[560];
            snprintf(what, sizeof what, "one of %s", list);
            missing(cfg, section, key, what);
            return -1;
        }
        return 0;
    }
    for (int i = 0; choices[i]; i++)
        if (strcmp(e->value, choices[i]) == 0) {
            *out = i;
            return 1;
        }
    sq_config_problem_at(cfg, e, section, "%s = '%s' in [%s] is not accepted; accepted: %s", key,
                         e->value, section, list);
    return -1;
}

int sq_config_bool(sq_config *cfg, const char *section, const char *key, int *out, int required,
                   int def)
{
    *out = def;
    sq_config_entry *e = lookup(cfg, section, key);
    if (!e) {
        if (required) {
            missing(cfg, section, key, "true | false");
            return -1;
        }
        return 0;
    }
    static const char *const yes[] = {"true", "yes", "on", "1"}, *const no[] = {"false", "no", "off", "0"};
    for (int i = 0; i < 4; i++) {
        if (strcasecmp(e->value, yes[i]) == 0) {
            *out = 1;
            return 1;
        }
        if (strcasecmp(e->value, no[i]) == 0) {
            *out = 0;
            return 1;
        }
    }
    sq_config_problem_at(cfg, e, section, "%s = '%s' in [%s] is not a boolean; accepted: true | false",
                         key, e->value, section);
    return -1;
}

int sq_config_string(sq_config *cfg, const char *section, const char *key, const char **out,
                     int required, const char *def)
{
    *out = def;
    sq_config_entry *e = lookup(cfg, section, key);
    if (!e) {
        if (required) {
            missing(cfg, section, key, "a value");
            return -1;
        }
        return 0;
    }
    *out = e->value;
    return 1;
}
