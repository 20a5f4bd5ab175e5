/* frf_config.c: the [frf] section into sq_ema_frf_options, starting from sq_ema_frf_defaults
 * (a key absent keeps its default). */
#include <math.h>

#include "ema_impl.h"

void sq_ema_frf_config(sq_config *cfg, sq_ema_frf_options *o)
{
    const char *sec = "frf";
    sq_ema_frf_defaults(o);
    sq_config_accept_section(cfg, sec);
    sq_config_real(cfg, sec, "trigger", &o->trigger, (sq_real_spec){0, o->trigger, 0, 1, 1, 1, ""});
    sq_config_real(cfg, sec, "pretrigger_s", &o->pretrigger_s, SQ_NONNEGATIVE_OR(o->pretrigger_s, "s"));
    sq_config_real(cfg, sec, "block_s", &o->block_s, SQ_NONNEGATIVE_OR(o->block_s, "s"));
    sq_config_real(cfg, sec, "force_window_s", &o->force_window_s,
                   SQ_NONNEGATIVE_OR(o->force_window_s, "s"));
    sq_config_real(cfg, sec, "exp_tau_s", &o->exp_tau_s, SQ_NONNEGATIVE_OR(o->exp_tau_s, "s"));
    sq_config_real(cfg, sec, "double_hit_s", &o->double_hit_s, SQ_NONNEGATIVE_OR(o->double_hit_s, "s"));
    sq_config_real(cfg, sec, "double_hit_level", &o->double_hit_level,
                   (sq_real_spec){0, o->double_hit_level, 0, 1, 1, 1, ""});
    sq_config_real(cfg, sec, "overload", &o->overload, (sq_real_spec){0, o->overload, 0, 1, 1, 0, ""});
    long ns = o->overload_samples;
    sq_config_int(cfg, sec, "overload_samples", &ns, 0, ns, 1, 1000);
    o->overload_samples = (int)ns;
    sq_config_real(cfg, sec, "force_range_n", &o->force_range_n,
                   SQ_NONNEGATIVE_OR(o->force_range_n, "N"));
    sq_config_real(cfg, sec, "fmax_hz", &o->fmax, SQ_NONNEGATIVE_OR(o->fmax, "Hz"));
    static const char *const est[] = {"h1", "h2", NULL};
    int e = (int)o->estimator;
    sq_config_choice(cfg, sec, "estimator", &e, 0, e, est);
    o->estimator = (sq_ema_estimator)e;
}
