// The spherical camera: 300 degrees across and 150 up, the frame turned by look_at.
// Tests: the spherical (equirectangular) projection with both of its angles.
#include "cameras_world.inc"
camera { spherical angle 300, 150 location <0.3, 0.2, -0.5> look_at <1, 0.5, 3> }
