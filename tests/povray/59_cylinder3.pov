// The cylinder camera of type 3 (axis along up, rays from points along it).
// Tests: the cylinder 3 projection, its angle and the straight extent from the length of
// up or right.
#include "cameras_world.inc"
camera { cylinder 3 location <0.3, 0.5, -0.5> look_at <0, 0.5, 3> up 4*y }
