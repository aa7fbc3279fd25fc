// The cylinder camera of type 1 (axis along up, from the location).
// Tests: the cylinder 1 projection, its angle and the straight extent from the length of
// up or right.
#include "cameras_world.inc"
camera { cylinder 1 angle 180 location <0.3, 0.2, -0.5> look_at <0, 0, 3> up 3*y }
