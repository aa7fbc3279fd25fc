// Which names share a stream: a copy by #declare, a macro parameter, a #local copy inside a
// macro, an array element, a stream made inside a macro and returned, a stream re-seeded.
// POV-Ray's output is sharing.txt (see tests/random.rs).
#version 3.7;
#macro Show(Name, X) #debug concat(Name, " ", str(X, 0, 20), "\n") #end
#declare R = seed(0);
Show("R", rand(R))
#declare R2 = R;
Show("R2", rand(R2))
Show("R2", rand(R2))
Show("R", rand(R))
#macro Draw(S) rand(S) #end
#macro DrawLocal(S) #local T = S; Show("local copy", rand(T)) #end
Show("macro parameter", Draw(R))
Show("macro parameter", Draw(R))
Show("R", rand(R))
DrawLocal(R)
Show("R", rand(R))
#declare Arr = array[2] {R, R2};
Show("array element", rand(Arr[0]))
Show("R", rand(R))
Show("array element", rand(Arr[1]))
#macro MakeStream(N) seed(N) #end
#declare M = MakeStream(0);
Show("made in a macro", rand(M))
Show("R", rand(R))
#declare R = seed(0);
Show("R re-seeded", rand(R))
Show("R2 after re-seeding R", rand(R2))
Show("inline seed(0)", rand(seed(0)))
