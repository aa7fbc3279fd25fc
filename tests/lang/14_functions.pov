// User-defined functions: compiled where declared (a name takes its value there), their
// parameters, the float maths they take, select, sum and prod, calls of other functions,
// pattern, pigment and transform functions, and the function pattern's wrap.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 12), "\n")
#end

#declare A = 2;
#declare F = function { x*A + y*y - z }
#declare A = 5;
Show("F(1,2,3), A was 2", F(1,2,3))
#declare G = function(a, b) { select(a, -1, 0, b*F(a,b,0)) }
Show("select neg", G(-1,3))
Show("select zero", G(0,3))
Show("select pos", G(2,3))
#declare G3 = function(a) { select(a, 10, 20) }
Show("select3 neg", G3(-0.5))
Show("select3 zero", G3(0))
#declare S = function(n) { sum(i, 1, n, i*i) }
Show("sum squares 4", S(4))
Show("sum empty", S(0))
#declare P = function(n) { prod(i, 1, n, i) }
Show("prod 5", P(5))
#declare SS = function(n) { sum(i, 1, n, sum(j, 1, i, j)) }
Show("nested sums 4", SS(4))
#declare H = function { pow(x, 2) + sqrt(abs(y)) + mod(z, 3) + min(x, y, z) }
Show("pow sqrt mod min", H(1.5,-4,7.5))
#declare H2 = function { max(x, 1) + atan2(y, x) + int(-2.5) + floor(z) }
Show("max atan2 int floor", H2(1.5,-4,-2.5))
#declare H3 = function { ceil(x) + exp(y) + ln(z) + log(z) }
Show("ceil exp ln log", H3(2.2,1,2))
#declare L = function { degrees(x) + radians(y) + sinh(z) + cosh(z) + tanh(z) }
Show("degrees radians hyperbolic", L(pi,180,0.5))
#declare L2 = function { asinh(x) + acosh(y) + atanh(z) + asin(z) + acos(z) }
Show("inverse trig", L2(1,2,0.5))
#declare L3 = function { atan(x) + tan(x) + sin(y) + cos(z) }
Show("trig", L3(1,2,3))
#declare E = function(x, y) { (x < y) & (y < 2) | (x = 7) }
Show("logic 1", E(1,1.5))
Show("logic 2", E(1,3))
Show("logic 3", E(7,0))
#declare R = function(x, y) { (x <= y) + (x >= y) * 2 + (x != y) * 4 + (x > y) * 8 }
Show("relations 1 2", R(1,2))
Show("relations 2 2", R(2,2))
#declare U = function(u, v) { u*10 + v }
Show("u and v", U(1,2))
#declare XU = function(x, v) { u*10 + y }
Show("u is x, y is v", XU(3,4))
#declare W = function { F(x,y,z) + F(y,z,x) * 2 }
Show("calls", W(1,2,3))
#declare Neg = function { -x - -y + +z }
Show("signs", Neg(1,2,3))
#declare K = function { pattern { checker } }
Show("checker", K(0.5,0.5,0.5))
Show("checker odd", K(1.5,0.5,0.5))
#declare Q = function { pattern { gradient x } }
Show("gradient 0.25", Q(0.25,0,0))
Show("gradient 1.75", Q(1.75,0,0))
Show("gradient -0.25", Q(-0.25,0,0))
#declare QS = function { pattern { gradient x scale 2 } }
Show("scaled gradient", QS(0.5,0,0))
#declare C = function {
  pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } }
}
Show("pigment red", C(0.25,0,0).red)
Show("pigment blue", C(0.25,0,0).blue)
Show("pigment gray", C(0.25,0,0).gray)
#declare D = function { C(x,y,z).red * 2 + x*x }
Show("pigment in a body", D(0.5,0,0))
#declare T = function { transform { rotate 90*z scale 2 } }
#declare V = T(1,0,0);
Show("transform x", V.x)
Show("transform y", V.y)
#declare FP = function {
  pigment { function { x } color_map { [0 rgb 0] [1 rgb 1] } }
}
Show("function pattern 0.25", FP(0.25,0,0).red)
Show("function pattern 1", FP(1,0,0).red)
Show("function pattern 1.5", FP(1.5,0,0).red)
Show("function pattern 2", FP(2,0,0).red)
Show("function pattern -0.25", FP(-0.25,0,0).red)
Show("function pattern -1", FP(-1,0,0).red)
#declare FQ = function {
  pigment { function { x } frequency 2 color_map { [0 rgb 0] [1 rgb 1] } }
}
Show("frequency 2 at -1.2", FQ(-1.2,0,0).red)
Show("frequency 2 at 0.75", FQ(0.75,0,0).red)
Show("frequency 2 at 1.5", FQ(1.5,0,0).red)
#macro Twice(Fn) function { 2 * Fn(x, y, z) } #end
#declare F2 = Twice(F)
Show("a macro writes a function", F2(1,2,3))
