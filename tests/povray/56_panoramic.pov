// The panoramic camera: 180 degrees across, the poles at the top and bottom edges.
// Tests: the panoramic projection with right, up and direction of their default lengths.
#include "cameras_world.inc"
camera { panoramic location <0.3, 0, -0.5> look_at <0, 0, 3> }
