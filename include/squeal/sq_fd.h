/* sq_fd.h: the annular Kirchhoff plate D lap^2 lap^2 w + c w_t + rho h w_tt = p(r, theta, t)
 * by second-order finite differences on a polar grid (derivation: docs/theory-fd.md):
 * natural modes of the discrete operator, its explicit stability limit, the static
 * solution and the forced transient response to point loads at nodes. */
#ifndef SQ_FD_H
#define SQ_FD_H

#include <stddef.h>
#include "sq_core.h"
#include "sq_plate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The polar grid: r_i = b + i (a - b) / (radial_nodes - 1), i = 0 .. radial_nodes - 1 (both
 * edges are grid circles), theta_j = 2 pi j / circumferential_nodes (periodic). */
typedef struct {
    size_t radial_nodes;          /* >= 5 */
    size_t circumferential_nodes; /* >= 3 */
} sq_fd_grid;

/* The default grid: 21 radial x 64 circumferential nodes (the one place it is written). */
SQ_API void sq_fd_grid_defaults(sq_fd_grid *grid);
/* Read [grid] radial_nodes (5..2000) and circumferential_nodes (3..8192), starting from
 * sq_fd_grid_defaults.  Problems are recorded in cfg. */
SQ_API void sq_fd_grid_load(sq_config *cfg, sq_fd_grid *grid);

/* Compressed sparse rows (0-based; int indices as UMFPACK's di interface takes them). */
typedef struct {
    int n;         /* rows = columns */
    int *rowptr;   /* n + 1 offsets into col/val */
    int *col;      /* column of each entry, ascending within a row */
    double *val;   /* value of each entry */
} sq_fd_csr;

/* The discrete plate.  Unknowns are the deflections of the nodes not held by a clamped or
 * simply supported edge: radial indices i0 .. i1, all theta; unknown k = (i - i0) * nt + j.
 * The biharmonic is A = sum_p radial[p] (x) T^p with T the periodic second difference in
 * theta (T^p has a 2p + 1 point stencil), so every Fourier harmonic n decouples. */
typedef struct {
    sq_disc disc;            /* geometry and material (annulus: inner_radius > 0) */
    size_t nr, nt;           /* grid nodes, radial and circumferential */
    double dr, dtheta;       /* spacings, m and rad */
    double *r;               /* nr radii, m */
    size_t i0, i1;           /* first and last radial index that carries unknowns */
    size_t nu;               /* unknown radial nodes, i1 - i0 + 1 */
    size_t n;                /* unknowns, nu * nt */
    double *radial[3];       /* nu x nu row-major, 1/m^4 (p = 0), 1/m^2 (1), 1 (2) */
    double *weight;          /* nu x 5 x 5 stencil: (A w)_(i,j) = sum weight[iu][di+2][dj+2]
                              * w_(i+di, j+dj), 1/m^4 */
    double *area;            /* nu tributary areas r_i dr dtheta (half at a free edge), m^2 */
    double rigidity;         /* D, N m */
    double mass;             /* rho h, kg/m^2 */
} sq_fd_model;

/* Build the discrete operator (free with sq_fd_free).  A solid disc (inner_radius = 0) is refused with
 * SQ_ERR_INPUT: the polar stencil is singular at r = 0 (see docs/fd.md). */
SQ_API sq_status sq_fd_create(sq_ctx *ctx, const sq_disc *disc, const sq_fd_grid *grid,
                       sq_fd_model **out);
SQ_API void sq_fd_free(sq_fd_model *model);

/* y = A x over the unknowns (matrix-free, OpenMP), 1/m^4 times the unit of x. */
SQ_API void sq_fd_apply(const sq_fd_model *model, const double *x, double *y);
/* The same operator as a sparse matrix (assembled once per call; free with sq_fd_csr_free). */
SQ_API sq_status sq_fd_assemble(sq_ctx *ctx, const sq_fd_model *model, sq_fd_csr *out);
SQ_API void sq_fd_csr_free(sq_fd_csr *csr);

/* Nearest grid node to (radius m, angle rad); returns its radial and circumferential index.
 * *unknown gets its unknown index, or -1 when the node lies on a held edge (w = 0). */
SQ_API void sq_fd_nearest(const sq_fd_model *model, double radius, double angle, size_t *i, size_t *j,
                   long *unknown);
/* Node number in the thesis's convention: 1 + j * nr + i (ray by ray, inner to outer). */
SQ_API size_t sq_fd_node_number(const sq_fd_model *model, size_t i, size_t j);
/* Unknowns to the full nr x nt field (value[i * nt + j], zero on held edges). */
SQ_API void sq_fd_expand(const sq_fd_model *model, const double *u, double *field);

/* ---- natural modes of the discrete operator: the plate's modes analysis on the grid ---- */

/* Which modes are sought: as for the exact solution (count and/or fmax_hz, max_diameters). */
typedef sq_plate_options sq_fd_modes_options;
/* The modes found: the plate's result type, without shapes (has_shapes = 0, coef[] zero). */
typedef sq_plate_result sq_fd_modes_result;

/* sq_plate_defaults. */
SQ_API void sq_fd_modes_defaults(sq_fd_modes_options *opt);
/* The optional [modes] section, as sq_plate_config reads it. */
SQ_API void sq_fd_modes_config(sq_config *cfg, sq_fd_modes_options *opt);
/* Modes labelled (n, s) like the exact solution: n is the Fourier harmonic, s the sign
 * changes of the radial eigenvector. */
SQ_API sq_status sq_fd_modes_run(sq_ctx *ctx, const sq_fd_model *model, const sq_fd_modes_options *opt,
                          sq_fd_modes_result *result);
/* Frees what a result holds (not the struct); NULL and a zeroed result are accepted. */
SQ_API void sq_fd_modes_result_free(sq_fd_modes_result *result);
/* Into dir (created when missing): modes.csv, as sq_plate_write writes it. */
SQ_API sq_status sq_fd_modes_write(sq_ctx *ctx, const char *dir, const sq_fd_modes_result *result);

/* Highest natural angular frequency of the discrete operator, rad/s: the explicit central
 * difference is stable for time steps dt <= 2 / omega_max. */
SQ_API sq_status sq_fd_omega_max(sq_ctx *ctx, const sq_fd_model *model, double *omega_max);

/* Static deflection D A w = p for a pressure p at the unknowns (N/m^2); w in m. */
SQ_API sq_status sq_fd_static(sq_ctx *ctx, const sq_fd_model *model, const double *pressure,
                       double *w);

/* Time histories of a load. */
typedef enum {
    SQ_FD_CONSTANT,  /* magnitude for t >= 0 */
    SQ_FD_STEP,      /* magnitude for t >= start */
    SQ_FD_HARMONIC,  /* magnitude sin(2 pi frequency_hz (t - start)) for t >= start */
    SQ_FD_HALF_SINE, /* magnitude sin(pi (t - start) / width) for start <= t <= start + width */
    SQ_FD_TABLE      /* magnitude times the table's force, linear between rows, 0 outside */
} sq_fd_history;

SQ_API extern const char *const sq_fd_history_names[]; /* "constant", ..., NULL */

/* A point force at a node. */
typedef struct {
    char *name;            /* NAME of [load NAME] */
    double radius, angle;  /* asked position, m and rad */
    size_t i, j;           /* node it was snapped to */
    long unknown;          /* its unknown index, -1 on a held edge */
    double magnitude;      /* N (a factor for a table) */
    sq_fd_history history;
    double start;          /* s */
    double width;          /* s (half sine) */
    double frequency_hz;   /* harmonic */
    size_t table_n;        /* table rows */
    double *table_t;       /* s, ascending */
    double *table_f;       /* N */
} sq_fd_load;

/* Force of a load at time t, N. */
SQ_API double sq_fd_load_force(const sq_fd_load *load, double t);

/* A probe: deflection history at a node. */
typedef struct {
    char *name;            /* NAME of [probe NAME] */
    double radius, angle;  /* asked position */
    size_t i, j;           /* node it was snapped to */
    long unknown;          /* -1 on a held edge (always zero) */
} sq_fd_probe;

/* ---- forced transient response to the point loads: the respond analysis ---- */

typedef enum { SQ_FD_CENTRAL_DIFFERENCE, SQ_FD_NEWMARK } sq_fd_method;
SQ_API extern const char *const sq_fd_method_names[]; /* "central_difference", "newmark", NULL */

/* The [transient] options, with their defaults. */
typedef struct {
    double duration;       /* s; default 0.02 */
    double time_step;      /* s; default 0: at most 0.8 dt_max (central difference) or
                              duration / 20000 (Newmark) */
    sq_fd_method method;   /* explicit central difference (default) or Newmark average
                              acceleration */
    double damping;        /* c in rho h w_tt + c w_t, N s/m^3; default 0 */
    size_t snapshots;      /* deflection fields kept, evenly spaced; default 8 */
    size_t max_samples;    /* probe samples kept (every k-th step; 0 = every step); default
                              200000 (not read from the config) */
} sq_fd_respond_options;

/* The defaults quoted above: the one place they are written. */
SQ_API void sq_fd_respond_defaults(sq_fd_respond_options *opt);
/* Read [transient] (keys, units and ranges: docs/fd.md), starting from sq_fd_respond_defaults.
 * Problems are recorded in cfg. */
SQ_API void sq_fd_respond_config(sq_config *cfg, sq_fd_respond_options *opt);

/* A forced-response problem: the options, the loads and the probes. */
typedef struct {
    sq_fd_respond_options transient;
    size_t nloads;
    sq_fd_load *loads;
    size_t nprobes;
    sq_fd_probe *probes;
} sq_fd_problem;

/* Read [transient] (sq_fd_respond_config), every [load NAME] and [probe NAME], snapping
 * positions to model's nodes; table files are read now (relative to the config's
 * directory).  Problems are recorded in cfg; returns SQ_ERR_NOMEM or SQ_ERR_IO only for
 * failures outside the file.  Free with sq_fd_problem_free (also after a failure). */
SQ_API sq_status sq_fd_problem_load(sq_ctx *ctx, sq_config *cfg, const sq_fd_model *model,
                             sq_fd_problem *out);
SQ_API void sq_fd_problem_free(sq_fd_problem *problem);
/* Whether every load is SQ_FD_CONSTANT (the static problem then applies). */
SQ_API int sq_fd_problem_is_static(const sq_fd_problem *problem);
/* Nodal pressure of the loads at time t: force / tributary area (N/m^2), over unknowns. */
SQ_API void sq_fd_problem_pressure(const sq_fd_model *model, const sq_fd_problem *problem, double t,
                            double *pressure);

/* The time step the transient will use: the asked one, or the default.  Returns
 * SQ_ERR_INPUT naming the stability limit when an explicit step exceeds dt_max. */
SQ_API sq_status sq_fd_choose_step(sq_ctx *ctx, const sq_fd_respond_options *opt, double dt_max,
                            double *dt, size_t *steps);

/* Most spectrum peaks kept per probe (those above 5 % of the probe's largest amplitude). */
#define SQ_FD_MAX_PEAKS 8

typedef struct {
    const sq_fd_model *model;     /* borrowed: the model and the problem the response is of, */
    const sq_fd_problem *problem; /* which must outlive it (sq_fd_respond_write reads them) */
    double dt;             /* time step used, s */
    double dt_max;         /* explicit stability limit 2 / omega_max, s */
    size_t steps;          /* time steps taken */
    size_t nsamples;       /* probe samples */
    double *time;          /* nsamples, s */
    size_t nprobes;
    double *probe;         /* nprobes x nsamples (probe-major), m */
    size_t nsnap;          /* snapshots */
    double *snap_time;     /* nsnap, s */
    double *snap;          /* nsnap x (nr * nt) full fields, m */
    double max_abs;        /* largest |w| over all nodes and steps, m */
    size_t nfreq;          /* spectrum bins, nsamples / 2 + 1 (0 below 4 samples) */
    double *freq;          /* nfreq, Hz */
    double *amplitude;     /* nprobes x nfreq one-sided amplitude spectra (sq_fd_spectrum), m */
    size_t *npeaks;        /* nprobes: peaks found (sq_fd_peaks; 0 without a spectrum) */
    double *peak_hz;       /* nprobes x SQ_FD_MAX_PEAKS, by descending amplitude, Hz */
    double *peak_m;        /* their amplitudes, m */
    double *static_w;      /* when every load is constant: the static deflection D A w = p at
                              the unknowns (sq_fd_static), m; else NULL */
} sq_fd_respond_result;

/* Integrate from rest (w = w_t = 0 at t = 0), then the probes' spectra and peaks and, when
 * every load is constant, the static solution.  omega_max from sq_fd_omega_max, or 0 to
 * compute it here. */
SQ_API sq_status sq_fd_respond_run(sq_ctx *ctx, const sq_fd_model *model, const sq_fd_problem *problem,
                            double omega_max, sq_fd_respond_result *result);
/* Frees what a result holds (not the struct, nor the borrowed model and problem); NULL and a
 * zeroed result are accepted. */
SQ_API void sq_fd_respond_result_free(sq_fd_respond_result *result);
/* Into dir (created when missing): response.csv, spectrum.csv (with the peaks), response.png,
 * spectrum.png, snapshots.png, field_NNNN.vtu and response.pvd (ParaView) and, when the
 * static solution was found, static.csv and static.png. */
SQ_API sq_status sq_fd_respond_write(sq_ctx *ctx, const char *dir, const sq_fd_respond_result *result);

/* One-sided amplitude spectrum of a uniformly sampled signal (mean removed, Hann window,
 * amplitude-corrected), by FFTW: nfreq = n / 2 + 1 values at k / (n dt) Hz. */
SQ_API sq_status sq_fd_spectrum(sq_ctx *ctx, const double *x, size_t n, double dt, double *freq,
                         double *amplitude);
/* Local maxima of a spectrum above `rel` times its largest value, refined by a parabola
 * through the log amplitudes; at most `max` peaks, by descending amplitude. */
SQ_API size_t sq_fd_peaks(const double *freq, const double *amplitude, size_t nfreq, double rel,
                   size_t max, double *peak_f, double *peak_a);

/* VTK XML unstructured grid (.vtu) of a full nr x nt field on the mid-surface, with the
 * field as point data "deflection_m" and the surface displaced by it times `scale`. */
SQ_API sq_status sq_fd_write_vtu(sq_ctx *ctx, const sq_fd_model *model, const char *path,
                          const double *field, double scale);

#ifdef __cplusplus
}
#endif
#endif
