// trace(): where a ray first meets an object, and the normal there (outward, not turned to
// the ray, inward on an inverted object; <0, 0, 0> on a miss), against shapes, transformed
// ones, CSG and an isosurface; the normal written into a declared name; values a macro
// writes from within a conditional, into a #local of the macro's caller.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = <", vstr(3, V, ", ", 0, 9), ">\n")
#end

#declare S = sphere { <1, 0, 0>, 1 scale 2 translate y }
#declare N = <9, 9, 9>;
Show("sphere hit", trace(S, <2, 1, -5>, <0, 0, 1>, N))
Show("sphere normal", N)
Show("miss", trace(S, <20, 1, -5>, <0, 0, 1>, N))
Show("miss normal", N)
Show("from inside", trace(S, <2, 1, 0>, <0, 0.5, 1>, N))
Show("from inside normal", N)
#declare B = box { -1, 1 inverse rotate 30*y }
Show("inverted box", trace(B, <0.5, 0.25, -5>, <0, 0, 1>, N))
Show("inverted box normal", N)
#declare U = difference {
  cylinder { -y, y, 1 }
  cylinder { -2*y, 2*y, 0.5 }
  translate <0, 0, 3>
}
#declare Fresh = <0, 0, 0>;
Show("csg hit", trace(U, <0.7, 5, 3.2>, <0, -1, 0>, Fresh))
Show("csg normal", Fresh)
#declare I = isosurface { function { x*x + y*y + z*z - 1 }
  contained_by { box { -2, 2 } } max_gradient 8 }
Show("isosurface hit", trace(I, <0.3, 0.2, -5>, <0, 0, 1>, N))
Show("isosurface normal", N)
Show("isosurface without normal", trace(I, <0, 5, 0>, <0.05, -1, 0.02>))

#macro Pick(A) #if (A > 0) 2 #else 3 #end #end
#debug concat("value ending a branch, then * 5 = ", str(Pick(1) * 5, 0, 3), "\n")
#debug concat("the other branch, then * 5 = ", str(Pick(-1) * 5, 0, 3), "\n")
#macro Val() #local Q = 7; Q; #end
#macro Outer() #local R = Val() R #end
#debug concat("a #local its value's macro ends = ", str(Outer(), 0, 3), "\n")
