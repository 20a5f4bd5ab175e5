/* hex_nodes.c: the natural coordinates of a hexahedron's 8 or 20 nodes in the mesh's node
 * order, CalculiX's and Abaqus's (ccx manual sec. 6.2.1 and 6.2.3). */
#include "squeal/sq_mesh.h"

static const signed char NODE20[20][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
    {-1, 1, 1},   {0, -1, -1}, {1, 0, -1}, {0, 1, -1},  {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},
    {0, 1, 1},    {-1, 0, 1},  {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},   {-1, 1, 0}};

const signed char (*sq_mesh_hex_nodes(void))[3] { return NODE20; }
