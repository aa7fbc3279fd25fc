// How fast a function runs: every pixel evaluates it 1000 times through a function pattern
// (sum over i), so the trace time over pixels × 1000 is the rate of calls, for Prism and for
// POV-Ray measured the same way (scripts/vs-povray.sh; docs/performance.md).
#include "functions.inc"
#declare F = function { f_rounded_box(x, y, z, 0.2, 1, 0.7, 0.5) + f_torus(x, y, z, 1, 0.3) }
#declare G = function { sum(i, 1, 1000, F(x, y, z + i * 0.001)) * 0.001 }
camera { orthographic location <0, 0, -5> look_at 0 right 4*x up 3*y }
plane { z, 0 pigment { function { G(x, y, z) } } finish { ambient 1 diffuse 0 } }
