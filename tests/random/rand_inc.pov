// rand.inc's macros drawing from a stream: uniform, vector, normal, Gaussian and exponential
// numbers (needs POV-Ray's include files). POV-Ray's output is rand_inc.txt (see
// tests/random.rs). POV-Ray wraps #debug lines at 80 columns, so each line here is shorter.
#version 3.7;
#include "rand.inc"
#macro Show(Name, X) #debug concat(Name, " ", str(X, 0, 20), "\n") #end
#declare Q = seed(2024);
Show("SRand", SRand(Q))
Show("RRand", RRand(-3, 5, Q))
#declare V = VRand(Q);
Show("VRand x", V.x) Show("VRand y", V.y) Show("VRand z", V.z)
#declare V = VRand_In_Box(<-1, -2, -3>, <4, 5, 6>, Q);
Show("VRand_In_Box x", V.x) Show("VRand_In_Box y", V.y) Show("VRand_In_Box z", V.z)
Show("Rand_Normal", Rand_Normal(10, 2, Q))
Show("Rand_Gauss", Rand_Gauss(10, 2, Q))
Show("Rand_Exp", Rand_Exp(0.5, Q))
Show("Q", rand(Q))
