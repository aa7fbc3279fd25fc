// The cylinder camera of type 2 (axis along right, from the location).
// Tests: the cylinder 2 projection, its angle and the straight extent from the length of
// up or right.
#include "cameras_world.inc"
camera { cylinder 2 angle 150 location <0.3, 0.2, -0.5> look_at <0, 0, 3> }
