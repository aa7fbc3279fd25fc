// The ultra wide angle camera, 240 degrees across, with a non-default right and up.
// Tests: the ultra wide angle projection, its height in proportion to up over right.
#include "cameras_world.inc"
camera { ultra_wide_angle angle 240 location <0.5, 0.2, -0.5> look_at <0, 0, 3> right 1.6*x up 0.9*y }
