// The omnimax camera looking up at the ceiling's edge (its angle is ignored).
// Tests: the omnimax projection: circle placement, its radial polynomial, the cut 45 degrees
// under the axis.
#include "cameras_world.inc"
camera { omnimax location <0, 0, -0.5> look_at <0, 1, 3> }
