// The cylinder camera of type 4 (axis along right, rays from points along it).
// Tests: the cylinder 4 projection, its angle and the straight extent from the length of
// up or right.
#include "cameras_world.inc"
camera { cylinder 4 angle 200 location <0.3, 0.5, -0.5> look_at <0, 0.5, 3> right 5*x }
