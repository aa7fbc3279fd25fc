// The fisheye camera at 200 degrees, tilted by look_at and sky: the circle, the black outside
// it, and what lies behind the camera near the rim.
// Tests: the fisheye's equidistant projection, its circle sized by right and up, angle.
#include "cameras_world.inc"
camera { fisheye angle 200 location <0.5, 0.2, -0.5> look_at <0, 0.5, 3> sky <0.2, 1, 0> }
