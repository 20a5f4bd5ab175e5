/* sq_fem.h: finite-element modal analysis of the rotor: structured hexahedral meshes of an
 * annular disc or a hat-section rotor, 8-node and 20-node isoparametric solid elements
 * (equal to CalculiX's C3D8 and C3D20), sparse assembly, modes by sq_eigen, mode
 * classification, VTK and CalculiX/Abaqus output. */
#ifndef SQ_FEM_H
#define SQ_FEM_H

#include <stddef.h>

#include "sq_config.h"
#include "sq_core.h"
#include "sq_plate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* CHOLMOD's matrix types (cholmod.h), declared so that users of this header that never touch
 * the assembled matrices need not see SuiteSparse (C11 allows the repeated typedef). */
typedef struct cholmod_sparse_struct cholmod_sparse;
typedef struct cholmod_common_struct cholmod_common;

/* [mesh]: a structured mesh of the friction ring (the hat and flange take the same size). */
typedef struct {
    long radial_elements;          /* across the ring, 1..10000 (default 8) */
    long circumferential_elements; /* around, 3..100000 (default 64) */
    long thickness_elements;       /* through the ring's thickness, 1..1000 (default 2) */
    long order;                    /* 1 = 8-node, 2 = 20-node serendipity hexahedra (default 2) */
} sq_fem_mesh_options;

void sq_fem_mesh_defaults(sq_fem_mesh_options *opt);

typedef enum { SQ_HAT_CLAMP_BOLT_CIRCLE, SQ_HAT_CLAMP_FLANGE_FACE } sq_hat_clamp;
/* Config names of sq_hat_clamp ("bolt_circle", "flange_face"), NULL-terminated. */
extern const char *const sq_hat_clamp_names[];

/* [hat]: a hat-section rotor.  The friction ring is [disc] (b <= r <= a, 0 <= z <= h); a
 * cylindrical wall b - t_w <= r <= b rises from it to a flange r_bore <= r <= b, whose top
 * face is at z = h + height.  The [disc] inner_edge is then ignored: the rotor is clamped
 * at the flange. */
typedef struct {
    int enabled;               /* 1 when the config has a [hat] section */
    double wall_thickness;     /* t_w, radial, m (0 < t_w < b - r_bore) */
    double height;             /* axial offset of the flange's top face above the ring's top
                                  face, m (> flange_thickness) */
    double flange_thickness;   /* t_f, m */
    double bore_radius;        /* the flange's inner radius, m (> 0) */
    double bolt_circle_radius; /* m, r_bore < r_bc < b - t_w (used by bolt_circle) */
    sq_hat_clamp clamp;        /* bolt_circle: every node on r = r_bc through the flange's
                                  thickness fixed; flange_face: the flange's whole top face */
} sq_hat;

/* The model of `squeal modes --method fe`. */
typedef struct {
    sq_disc disc;              /* friction ring geometry, edges and material ([disc]) */
    sq_hat hat;                /* [hat], when enabled */
    sq_fem_mesh_options mesh;  /* [mesh] */
} sq_fem_model;

/* Read [disc], [material], [mesh] and [hat]; problems are recorded in cfg. */
void sq_fem_load(sq_config *cfg, sq_fem_model *model);
/* Check counts, order, edges and the hat geometry (exit-2 problems, with keys). */
sq_status sq_fem_model_check(sq_ctx *ctx, const sq_fem_model *model);

/* A hexahedral mesh.  Node order in each element is CalculiX's/Abaqus's (and VTK's):
 * corners 1-4 of the bottom face, 5-8 of the top face, then mid-side nodes 9-12 (bottom),
 * 13-16 (top), 17-20 (vertical edges). */
typedef struct {
    size_t nnodes;
    double *xyz;            /* 3 * nnodes coordinates, m */
    size_t nelems;
    int order;              /* 1: 8-node, 2: 20-node elements */
    int nodes_per_elem;     /* 8 or 20 */
    int *conn;              /* nodes_per_elem * nelems node indices (0-based) */
    unsigned char *fixed;   /* nnodes flags: 1 = all three displacements held at zero */
    /* The friction ring's lattice (corner and mid-side lines; mode classification, plots):
     * node ring_node[(ir * ring_nz + iz) * ring_nt + it] at radius ring_r[ir], height
     * ring_z[iz] and angle 2 pi it / ring_nt, or -1 where a serendipity element has none. */
    size_t ring_nr, ring_nz, ring_nt;
    int *ring_node;
    double *ring_r, *ring_z;
} sq_fem_mesh;

sq_status sq_fem_mesh_build(sq_ctx *ctx, const sq_fem_model *model, sq_fem_mesh *out);
void sq_fem_mesh_free(sq_fem_mesh *mesh);

/* Element matrices of one hexahedron (8 or 20 nodes, xyz 3 * nn): stiffness and consistent
 * mass, each (3 nn) x (3 nn) column-major with DOF 3 a + i = node a, direction i, by full
 * Gauss integration (2x2x2 or 3x3x3).  SQ_ERR_INPUT on a non-positive Jacobian. */
sq_status sq_fem_element(sq_ctx *ctx, int nn, const double *xyz, const sq_material *mat,
                         double *Ke, double *Me);

/* The assembled system: K and M over the free DOFs, upper triangle (stype 1). */
typedef struct {
    size_t ndof;             /* free DOFs */
    int *dof;                /* 3 * nnodes: equation of (node, direction), -1 when fixed */
    cholmod_sparse *K, *M;   /* N/m, kg */
} sq_fem_system;

sq_status sq_fem_assemble(sq_ctx *ctx, const sq_fem_mesh *mesh, const sq_material *mat,
                          cholmod_common *cc, sq_fem_system *out);
void sq_fem_system_free(sq_fem_system *sys, cholmod_common *cc);

typedef enum {
    SQ_FEM_OUT_OF_PLANE,
    SQ_FEM_IN_PLANE_RADIAL,
    SQ_FEM_IN_PLANE_TANGENTIAL,
    SQ_FEM_RIGID
} sq_fem_family;
/* "out_of_plane", "in_plane_radial", "in_plane_tangential", "rigid". */
extern const char *const sq_fem_family_names[];

typedef struct {
    double frequency_hz;
    sq_fem_family family;
    int nodal_diameters;     /* n: dominant circumferential harmonic on the ring */
    int nodal_circles;       /* s: sign changes of that harmonic along the radius */
    double residual;         /* ||K x - lambda M x|| / ||K x|| */
} sq_fem_mode;

typedef struct {
    size_t nnodes;           /* mesh nodes */
    size_t dofs;             /* free DOFs solved for */
    size_t count;            /* elastic modes, ascending, both of each double pair */
    sq_fem_mode *modes;
    double *shapes;          /* count x (3 nnodes): nodal displacements, M-orthonormal */
    size_t rigid_count;      /* free-free: the six rigid-body modes, reported apart */
    sq_fem_mode *rigid;
    double *rigid_shapes;    /* rigid_count x (3 nnodes) */
} sq_fem_modes;

typedef struct {
    size_t count;            /* elastic modes wanted (default 20); with fmax_hz > 0 the lowest
                              * `count` are kept when they lie in the band, 0 = all of the band */
    double fmin_hz, fmax_hz; /* band of elastic modes when fmax_hz > 0, Hz */
    double tol;              /* ARPACK tolerance (default 1e-12) */
} sq_fem_options;

void sq_fem_defaults(sq_fem_options *opt);
/* Assemble, solve, classify.  SQ_ERR_INPUT for more modes than DOFs; SQ_ERR_NOCONV with
 * out->count = the converged modes when ARPACK stops short. */
sq_status sq_fem_modes_solve(sq_ctx *ctx, const sq_fem_mesh *mesh, const sq_material *mat,
                             const sq_fem_options *opt, sq_fem_modes *out);
void sq_fem_modes_free(sq_fem_modes *modes);

/* Family, n and s of one displacement field (3 nnodes) from its ring lattice. */
void sq_fem_classify(const sq_fem_mesh *mesh, const double *u, sq_fem_mode *mode);

/* The axial displacement through-thickness average on the ring lattice's corner lines:
 * value[ir * nt + it] for nr radii (ring_r[0] to ring_r[last], corner lines only) and nt
 * angles, as sq_plot_annulus wants.  value has room for ring_nr * ring_nt. */
void sq_fem_ring_field(const sq_fem_mesh *mesh, const double *u, size_t *nr, size_t *nt,
                       double *value);

/* VTK XML unstructured grid with every mode shape as a point vector field. */
sq_status sq_fem_write_vtu(sq_ctx *ctx, const char *path, const sq_fem_mesh *mesh,
                           const sq_fem_modes *modes);
/* The same model as a CalculiX/Abaqus input deck with a *FREQUENCY step for nmodes. */
sq_status sq_fem_write_inp(sq_ctx *ctx, const char *path, const sq_fem_mesh *mesh,
                           const sq_material *mat, size_t nmodes);

/* Process-wide: CHOLMOD's (SuiteSparse's) allocations of 4 MB and more are advised onto
 * transparent huge pages (Linux; elsewhere nothing changes).  Fewer page faults and TLB
 * misses in large factorisations; blocks are still malloc's.  Call once at program start,
 * before any CHOLMOD call (squeal's CLI does); never while CHOLMOD runs on another thread. */
void sq_fem_use_huge_pages(void);

#ifdef __cplusplus
}
#endif
#endif
