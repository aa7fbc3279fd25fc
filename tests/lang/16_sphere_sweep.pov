// sphere_sweep through trace() and inside(): each spline's joints, envelopes (the sphere path
// and the straight segment's direct one) and ends; rays from inside; POV-Ray's inside test
// (only on some sphere of a segment) and what it does to CSG; the box of the spheres that
// clips an overshooting Catmull-Rom curve; a negative radius; the tolerance; a transform.
// Points to 9 decimals, normals to 6 (POV-Ray's root of a cubic segment stops a few 1e-8
// short, which its normals show). One case a line: "label = result". Recorded from POV-Ray
// 3.7 with tests/lang/record.sh; compared by tests/lang_suite.rs.

#macro Hit(Label, Obj, S, D)
  #local N = <0, 0, 0>;
  #local P = trace(Obj, S, D, N);
  #debug concat(Label, " = <", vstr(3, P, ", ", 0, 9), ">\n")
  #debug concat(Label, " normal = <", vstr(3, N, ", ", 0, 6), ">\n")
#end
#macro Point(Label, Obj, S, D)
  #debug concat(Label, " = <", vstr(3, trace(Obj, S, D), ", ", 0, 9), ">\n")
#end
#macro Ins(Label, Obj, P)
  #debug concat(Label, " = ", str(inside(Obj, P), 0, 0), "\n")
#end
#macro Box(Label, Obj)
  #debug concat(Label, " = <", vstr(3, min_extent(Obj), ", ", 0, 4), "> <",
    vstr(3, max_extent(Obj), ", ", 0, 4), ">\n")
#end

#declare L1 = sphere_sweep { linear_spline 3, <-2,0,0>,0.5, <0,0,0>,1, <2,1,0>,0.3 }
#declare B1 = sphere_sweep { b_spline 5, <-3,0,0>,0.5, <-1,1,0>,0.6, <1,-1,0>,0.4,
  <3,0,0>,0.5, <4,2,0>,0.3 }
#declare C1 = sphere_sweep { cubic_spline 5, <-3,0,0>,0.5, <-1,1,0>,0.6, <1,-1,0>,0.4,
  <3,0,0>,0.5, <4,2,0>,0.3 }
Hit("L1 joint", L1, <-2.2, 0.1, 5>, -z)
Hit("L1 square on", L1, <-1, 0.3, 5>, -z)
Hit("L1 cone", L1, <0.5, 0.2, 5>, -z)
Hit("L1 direct", L1, <10, 0.3, 0.02>, -x)
Hit("L1 slanted", L1, <3, 4, 3>, <-0.6, -0.8, -0.5>)
Hit("B1 before its start", B1, <-2.2, 0.1, 5>, -z)
Hit("B1 down", B1, <-1, 0.3, 5>, -z)
Hit("B1 start", B1, <-10, 0.05, 0.01>, x)
Hit("B1 end", B1, <10, 0.3, 0.02>, -x)
Hit("B1 slanted", B1, <3, 4, 3>, <-0.6, -0.8, -0.5>)
Hit("C1 control point", C1, <-1, 0.3, 5>, -z)
Hit("C1 from the left", C1, <-10, 0.05, 0.01>, x)
Hit("C1 end", C1, <10, 0.3, 0.02>, -x)
Hit("C1 from above", C1, <0.3, 5, 0.1>, -y)
Hit("C1 phantom", C1, <2.8, 0.05, 0.01>, x)
Box("L1 box", L1)
Box("C1 box", C1)

#declare L2 = sphere_sweep { linear_spline 2, <0,0,0>,1, <1,0,0>,1 }
Ins("L2 on the axis", L2, <0.5, 0, 0>)
Ins("L2 halfway out", L2, <0.5, 0.5, 0>)
Ins("L2 near the skin", L2, <0.5, 0.9, 0>)
Ins("L2 end", L2, <-0.5, 0, 0>)
Ins("L2 outside", L2, <0.5, 1.1, 0>)
Hit("L2 from inside", L2, <0.5, 0.3, 0.2>, <0.3, 0.4, -0.5>)
Hit("L2 minus nothing", difference { box { <0.3,-0.2,-0.2>, <0.7,0.2,0.2> } object { L2 } },
  <0.5, 0, 5>, -z)
Hit("L2 and a plane", intersection { object { L2 } plane { z, 0 } }, <0.5, 0.5, 5>, -z)

#declare B3 = sphere_sweep { b_spline 4, <0,0,0>,1, <1,0,0>,1, <2,0,0>,1, <3,0,0>,1 }
Ins("B3 middle", B3, <1.5, 0, 0>)
Hit("B3 start", B3, <-5, 0, 0.1>, x)

#declare C2 = sphere_sweep { cubic_spline 4, <0,10,0>,.1, <0,0,0>,.1, <1,0,0>,.1,
  <1,10,0>,.1 }
// Its normal here is a few 1e-7 off <0, -1, 0> in POV-Ray.
Point("C2 below its box", C2, <0.5, -5, 0>, y)
Hit("C2 beside its box", C2, <0.5, -1.2, 5>, -z)
#declare NEG = sphere_sweep { linear_spline 2, <0,0,0>,-1, <2,0,0>,1 }
Hit("negative radius", NEG, <0.5, 0.3, 5>, -z)
Hit("negative radius, its box", NEG, <1.5, 0.3, 5>, -z)
Box("negative radius box", NEG)

#declare T7C = sphere_sweep { b_spline 6, <0.5,1,0>,0.35, <-0.5,1,0>,0.25,
  <-0.5,0,0>,0.15, <0.5,0,0>,0.25, <0.5,1,0>,0.15, <-0.5,1,0>,0.10 tolerance 0.1 }
#declare T7D = sphere_sweep { b_spline 6, <0.5,1,0>,0.35, <-0.5,1,0>,0.25,
  <-0.5,0,0>,0.15, <0.5,0,0>,0.25, <0.5,1,0>,0.15, <-0.5,1,0>,0.10 }
Hit("tolerance 0.1", T7C, <0, 0.05, -0.25>, z)
Hit("default tolerance", T7D, <0, 0.05, -0.25>, z)
Hit("L1 stretched", object { L1 scale <1, 2, 1> }, <0.5, 0.4, 5>, -z)
Hit("L1 turned", object { L1 rotate 30*z translate x scale 2 }, <0.5, 0.4, 5>, -z)
