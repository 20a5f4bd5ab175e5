/* sq_mesh.h: the mesh module: the mesh type (nodes, elements, fixed nodes, the friction
 * ring's lattice) and the structured generators of the annular disc, the hat rotor and the
 * brake pads that conform to them. */
#ifndef SQ_MESH_H
#define SQ_MESH_H

#include <stddef.h>
#include "sq_core.h"
#include "sq_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* [mesh]: a structured mesh of the friction ring (the hat and flange take the same size). */
typedef struct {
    long radial_elements;          /* across the ring, 1..10000 (default 8) */
    long circumferential_elements; /* around, 3..100000 (default 64) */
    long thickness_elements;       /* through the ring's thickness, 1..1000 (default 2) */
    long order;                    /* 1 = 8-node, 2 = 20-node serendipity hexahedra (default 2) */
} sq_mesh_options;

SQ_API void sq_mesh_defaults(sq_mesh_options *opt);

typedef enum { SQ_HAT_CLAMP_BOLT_CIRCLE, SQ_HAT_CLAMP_FLANGE_FACE } sq_hat_clamp;
/* Config names of sq_hat_clamp ("bolt_circle", "flange_face"), NULL-terminated. */
SQ_API extern const char *const sq_hat_clamp_names[];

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
    sq_mesh_options mesh;  /* [mesh] */
} sq_mesh_rotor;

/* Every default of the rotor model: sq_mesh_defaults' mesh, no hat (clamp bolt_circle when
 * one is enabled), the disc zeroed (its keys are required). */
SQ_API void sq_mesh_rotor_defaults(sq_mesh_rotor *model);
/* Read [disc], [material], [mesh] and [hat], starting from sq_mesh_rotor_defaults; problems
 * are recorded in cfg. */
SQ_API void sq_mesh_rotor_config(sq_config *cfg, sq_mesh_rotor *model);
/* Check counts, order, edges and the hat geometry (exit-2 problems, with keys). */
SQ_API sq_status sq_mesh_rotor_check(sq_ctx *ctx, const sq_mesh_rotor *model);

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
} sq_mesh;

/* Natural coordinates (xi, eta, zeta in {-1, 0, 1}) of a hexahedron's nodes in the order
 * above: 20 rows, the first 8 being the 8-node element's. */
SQ_API const signed char (*sq_mesh_hex_nodes(void))[3];
/* Natural coordinates (u, v) of a serendipity quadrilateral face's 4 or 8 nodes: corners
 * (-1,-1) (1,-1) (1,1) (-1,1), then the mid-sides (0,-1) (1,0) (0,1) (-1,0). */
SQ_API const signed char (*sq_mesh_quad_nodes(void))[2];

SQ_API sq_status sq_mesh_rotor_build(sq_ctx *ctx, const sq_mesh_rotor *model, sq_mesh *out);
SQ_API void sq_mesh_free(sq_mesh *mesh);

/* ---- brake pads ----------------------------------------------------------------------- */

/* [pad inner] / [pad outer]: one pad, a lining (friction material, against the disc) and a
 * steel backplate, an annular sector snapped to the disc mesh's element lines. */
typedef struct {
    int enabled;               /* 1 when the config has the pad's section */
    int side;                  /* +1: on the face z = h ([pad outer]); -1: z = 0 ([pad inner]) */
    double angle_deg, arc_deg; /* centre and extent of the arc, degrees */
    double inner_radius, outer_radius; /* m */
    double lining_thickness, backplate_thickness; /* m */
} sq_mesh_pad;

/* A pad's hexahedral mesh (the rotor mesh's order), conforming to the rotor's ring lattice
 * over the contact patch: a structured lattice of lines in r, z and theta, node
 * id[(i nJ + j) nK + k] (-1 where a serendipity element has none) at the rotor's ring radius
 * ring_r[I0 + i] and angle 2 pi (K0 + k) / ring_nt.  Elements run r, then z, then theta
 * fastest: element (er, ez, et) is number (er nel_z + ez) nel_t + et. */
typedef struct {
    size_t nnodes, nelems;
    int nodes_per_elem;       /* 8 or 20, as the rotor's */
    double *xyz;              /* 3 * nnodes, m */
    int *conn;                /* nodes_per_elem * nelems, node order as sq_mesh */
    long nI, nJ, nK;          /* lattice lines in r, z, theta */
    long I0, K0;              /* the rotor's ring lattice line of the pad's first r and theta */
    long nel_r, nel_t, nel_z; /* elements in r, theta, z */
    long lining_lo, lining_hi; /* z elements [lo, hi) are lining, the others backplate */
    long contact_j, back_j;   /* z lattice line of the contact face and of the back face */
    int *id;                  /* nI * nJ * nK lattice -> node, -1 */
} sq_mesh_pad_mesh;

/* Mesh `pad` against the rotor mesh `rotor` of the disc `disc` (its thickness places the
 * outer pad).  SQ_ERR_INPUT when the pad covers no element of the rotor mesh.  out is zeroed
 * first; free it with sq_mesh_pad_mesh_free whatever the status. */
SQ_API sq_status sq_mesh_pad_build(sq_ctx *ctx, const sq_mesh *rotor, const sq_disc *disc,
                            const sq_mesh_pad *pad, sq_mesh_pad_mesh *out);
SQ_API void sq_mesh_pad_mesh_free(sq_mesh_pad_mesh *p);
/* The node at lattice line (i, j, k) of r, z, theta, or -1. */
SQ_API int sq_mesh_pad_node(const sq_mesh_pad_mesh *p, long i, long j, long k);

#ifdef __cplusplus
}
#endif
#endif
