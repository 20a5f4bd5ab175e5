/* hex_nodes.c: the natural coordinates of a hexahedron's 8 or 20 nodes and of a
 * quadrilateral face's 4 or 8 nodes in the mesh's node order, CalculiX's and Abaqus's (ccx
 * manual sec. 6.2.1, 6.2.3 and 6.2.9). */
#include "squeal/sq_mesh.h"

static const signed char NODE20[20][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
    {-1, 1, 1},   {0, -1, -1}, {1, 0, -1}, {0, 1, -1},  {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},
    {0, 1, 1},    {-1, 0, 1},  {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},   {-1, 1, 0}};

const signed char (*sq_mesh_hex_nodes(void))[3] { return NODE20; }

static const signed char QUAD8[8][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1},
                                        {0, -1},  {1, 0},  {0, 1}, {-1, 0}};

const signed char (*sq_mesh_quad_nodes(void))[2] { return QUAD8; }
