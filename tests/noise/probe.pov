// Noise probes: what POV-Ray 3.7's noise gives at points Prism's noise is tested at
// (tests/noise.rs). record.sh writes POV-Ray's answers to probe.out. Each line:
//   S <generator> x y z <bozo value>        scalar noise, noise_generator 1, 2 or 3
//   V <octaves> <lambda> <omega> x y z <vturbulence x y z>
// The points are spread over negative and positive coordinates, far ones included.
#declare N1 = function { pattern { bozo noise_generator 1 } }
#declare N2 = function { pattern { bozo noise_generator 2 } }
#declare N3 = function { pattern { bozo noise_generator 3 } }
#declare R = seed(4711);
// Each coordinate is the number its printed form reads as, so both programs see one point.
#macro P(S) val(str((rand(R) * 2 - 1) * S, 0, 9)) #end
#macro F(V) str(V, 0, 9) #end
#macro G(V) str(V, 0, 15) #end
#declare I = 0;
#while (I < 300)
  #declare Sc = select(mod(I, 3) - 1, 3, 50, 3000);
  #declare X = P(Sc); #declare Y = P(Sc); #declare Z = P(Sc);
  #declare Gen = mod(I, 3) + 1;
  #declare V = select(Gen - 2, N1(X, Y, Z), N2(X, Y, Z), N3(X, Y, Z));
  #debug concat("S ", str(Gen, 0, 0), " ", F(X), " ", F(Y), " ", F(Z), " ", G(V), "\n")
  #declare I = I + 1;
#end
#declare I = 0;
#while (I < 100)
  #declare X = P(20); #declare Y = P(20); #declare Z = P(20);
  #declare Oct = mod(I, 7) + 1;
  #declare Lam = 1.55 + mod(I, 3) * 0.5;
  #declare Om = 0.3 + mod(I, 4) * 0.15;
  #declare T = vturbulence(Lam, Om, Oct, <X, Y, Z>);
  #debug concat("V ", str(Oct, 0, 0), " ", str(Lam, 0, 2), " ", str(Om, 0, 2), " ",
    F(X), " ", F(Y), " ", F(Z), "\n")
  #debug concat("  ", G(T.x), " ", G(T.y), " ", G(T.z), "\n")
  #declare I = I + 1;
#end
