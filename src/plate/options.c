/* options.c: the plate module's options, written once here (sq_plate_defaults,
 * sq_plate_fit_defaults), and their optional config sections [modes] and [fit]. */
#include "squeal/sq_plate.h"

const char *const sq_plate_fit_parameter_names[] = {"thickness", "youngs_modulus", NULL};

void sq_plate_defaults(sq_plate_options *opt)
{
    opt->count = 10;
    opt->fmax_hz = 0;
    opt->max_diameters = 40;
}

void sq_plate_config(sq_config *cfg, sq_plate_options *opt)
{
    sq_plate_defaults(opt);
    sq_config_accept_section(cfg, "modes");
    long count = (long)opt->count, nmax = opt->max_diameters;
    int have_count = sq_config_int(cfg, "modes", "count", &count, 0, count, 0, 100000);
    int have_fmax = sq_config_real(cfg, "modes", "fmax_hz", &opt->fmax_hz,
                                   (sq_real_spec){0, opt->fmax_hz, 0, 1e12, 1, 0, "Hz"});
    sq_config_int(cfg, "modes", "max_diameters", &nmax, 0, nmax, 0, 10000);
    if (have_fmax == 1 && have_count == 0)
        count = 0; /* every mode up to fmax_hz */
    opt->count = (size_t)count;
    opt->max_diameters = (int)nmax;
    if (have_count == 1 && count == 0 && !(opt->fmax_hz > 0))
        sq_config_problem(cfg, "modes", "count",
                          "count = 0 in [modes] (no limit) needs fmax_hz > 0");
}

void sq_plate_fit_defaults(sq_plate_fit_options *opt)
{
    opt->parameter = SQ_PLATE_FIT_THICKNESS;
}

void sq_plate_fit_config(sq_config *cfg, sq_plate_fit_options *opt)
{
    sq_plate_fit_defaults(opt);
    sq_config_accept_section(cfg, "fit");
    int which = (int)opt->parameter;
    sq_config_choice(cfg, "fit", "parameter", &which, 0, which, sq_plate_fit_parameter_names);
    opt->parameter = (sq_plate_fit_parameter)which;
}
