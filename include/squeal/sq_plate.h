/* sq_plate.h: the rotor idealised as an annular Kirchhoff plate (the disc of sq_model.h):
 * exact natural modes (Bessel functions), and the equivalent-plate fit. */
#ifndef SQ_PLATE_H
#define SQ_PLATE_H

#include <stddef.h>
#include "sq_core.h"
#include "sq_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One natural mode of the plate. */
typedef struct {
    double frequency_hz;
    double lambda2;        /* omega a^2 sqrt(rho h / D) */
    int nodal_diameters;   /* n: w(r, theta) = W(r) cos(n theta) */
    int nodal_circles;     /* s: sign changes of W on (b, a), edges excluded */
    int multiplicity;      /* 1 for n = 0, 2 for n > 0 (sine and cosine) */
    double coef[4];        /* W = c0 J_n(kr) + c1 Y_n(kr) + c2 I_n(kr) e^{-ka} + c3 K_n(kr) e^{kb},
                              max |W| = 1 (I and K scaled so that no term overflows) */
    double k;              /* wavenumber lambda / a, 1/m */
} sq_plate_mode;

/* What a modes analysis finds: every field is set (the struct zeroed first). */
typedef struct {
    sq_disc disc;          /* the plate the modes belong to */
    int has_shapes;        /* 1: coef[] give each mode's exact radial shape (sq_plate_run);
                              0: frequencies and labels only (sq_fd_modes_run) */
    size_t count;          /* modes (n > 0 listed once, multiplicity 2) */
    sq_plate_mode *modes;  /* sorted by frequency */
    size_t rigid_count;    /* rigid-body modes of a free-free plate (0, 1 or 3 shapes) */
    sq_plate_mode *rigid;  /* frequency 0; n = 0 (translation) and n = 1 (tilt) */
} sq_plate_result;

/* Which modes are sought (also by the finite-difference modes, sq_fd_modes_run). */
typedef struct {
    size_t count;          /* the lowest `count` modes (0 = no limit, then fmax_hz must be set);
                              default 10 */
    double fmax_hz;        /* all modes up to this frequency (0 = no limit); default 0 */
    int max_diameters;     /* highest n searched; default 40 */
} sq_plate_options;

/* The defaults quoted above: the one place they are written. */
SQ_API void sq_plate_defaults(sq_plate_options *opt);
/* Read the optional [modes] section (count, fmax_hz, max_diameters), starting from
 * sq_plate_defaults.  fmax_hz without count asks for every mode up to fmax_hz (count = 0).
 * Problems are recorded in cfg. */
SQ_API void sq_plate_config(sq_config *cfg, sq_plate_options *opt);
/* Exact modes from the 4x4 (2x2 for a solid disc) boundary determinant. */
SQ_API sq_status sq_plate_run(sq_ctx *ctx, const sq_disc *disc, const sq_plate_options *opt,
                       sq_plate_result *result);
/* Frees what a result holds (not the struct); NULL and a zeroed result are accepted. */
SQ_API void sq_plate_result_free(sq_plate_result *result);
/* Into dir (created when missing): modes.csv (frequency_hz, nodal_diameters, nodal_circles,
 * lambda2, multiplicity) and, when the result has shapes, radial_shapes.csv (W of each mode
 * on 101 radii) and mode_shapes.png (the first nine modes on the disc). */
SQ_API sq_status sq_plate_write(sq_ctx *ctx, const char *dir, const sq_plate_result *result);

/* The lowest `count` modes with n nodal diameters (rigid-body motions excluded). */
SQ_API sq_status sq_plate_modes_of_order(sq_ctx *ctx, const sq_disc *disc, int n, size_t count,
                                  sq_plate_result *result);

/* Radial shape W(r) of a mode (unit maximum). */
SQ_API double sq_plate_mode_shape(const sq_plate_mode *mode, const sq_disc *disc, double r);
/* Residuals of the two boundary conditions at each edge, scaled to be dimensionless
 * (0 for an exact root): res[0], res[1] at r = b; res[2], res[3] at r = a. */
SQ_API void sq_plate_mode_residuals(const sq_plate_mode *mode, const sq_disc *disc, double res[4]);

/* ---- Equivalent plate fitted to measured frequencies ---- */

typedef enum { SQ_PLATE_FIT_THICKNESS, SQ_PLATE_FIT_YOUNGS_MODULUS } sq_plate_fit_parameter;
/* Names accepted in config files, indexed by sq_plate_fit_parameter, NULL-terminated. */
SQ_API extern const char *const sq_plate_fit_parameter_names[];

typedef struct {
    sq_plate_fit_parameter parameter; /* the one fitted; default thickness */
} sq_plate_fit_options;

/* The default quoted above: the one place it is written. */
SQ_API void sq_plate_fit_defaults(sq_plate_fit_options *opt);
/* Read the optional [fit] section (parameter = thickness | youngs_modulus), starting from
 * sq_plate_fit_defaults.  Problems are recorded in cfg. */
SQ_API void sq_plate_fit_config(sq_config *cfg, sq_plate_fit_options *opt);

/* A measured natural frequency, optionally labelled with its mode (n, s). */
typedef struct {
    double frequency_hz;
    int nodal_diameters;  /* -1 when unlabelled */
    int nodal_circles;    /* -1 when unlabelled */
    int line;             /* line in the measured file, for messages */
} sq_plate_measured;

/* Read CSV with header frequency_hz[,nodal_diameters,nodal_circles]; every problem is
 * reported ("file:line: ..."), SQ_ERR_INPUT.  Free *out with free(). */
SQ_API sq_status sq_plate_measured_load(sq_ctx *ctx, const char *path, sq_plate_measured **out,
                                 size_t *count);

/* One measured frequency paired with a model mode of the fitted plate. */
typedef struct {
    size_t measured;          /* index into the measured list */
    sq_plate_mode model;      /* the paired mode at the fitted parameter */
    double measured_hz;
    double deviation_percent; /* 100 (f_model - f_measured) / f_measured */
} sq_plate_fit_pair;

typedef struct {
    sq_plate_fit_parameter parameter;
    double initial_value;     /* thickness in m or Young's modulus in Pa before the fit */
    double fitted_value;      /* after */
    sq_disc fitted;           /* the disc with the fitted parameter */
    int labelled;             /* pairs from labels (1) or from the best order-preserving assignment */
    size_t npairs;
    sq_plate_fit_pair *pairs; /* in order of measured frequency */
    double rms_percent;       /* sqrt(mean(deviation_percent^2)) */
    double objective;         /* sum of (ln f_model - ln f_measured)^2 at the optimum */
} sq_plate_fit_result;

/* Minimise sum (ln f_model - ln f_measured)^2 over the parameter.  For a Kirchhoff plate
 * f is proportional to h and to sqrt(E), so the optimum for given pairs is closed-form;
 * without labels the pairing is the order-preserving assignment of least misfit, in
 * which a double mode (n > 0) may take two measured peaks (a split doublet).  `source`
 * names the measured list in messages. */
SQ_API sq_status sq_plate_fit_run(sq_ctx *ctx, const sq_disc *disc, const sq_plate_fit_options *opt,
                           const sq_plate_measured *measured, size_t count, const char *source,
                           sq_plate_fit_result *result);
/* Frees what a result holds (not the struct); NULL and a zeroed result are accepted. */
SQ_API void sq_plate_fit_result_free(sq_plate_fit_result *result);
/* Into dir (created when missing): fit.csv (measured_hz, model_hz, nodal_diameters,
 * nodal_circles, deviation_percent; the fitted value in its comment). */
SQ_API sq_status sq_plate_fit_write(sq_ctx *ctx, const char *dir, const sq_plate_fit_result *result);

#ifdef __cplusplus
}
#endif
#endif
