// The first 100 numbers of seed() streams, integer and non-integer seeds, seeds past 32 bits, and
// seeds whose first number is exactly 1 or exactly 0; then three streams drawn interleaved, two
// of them from the same seed. POV-Ray's output is sequences.txt (see tests/random.rs).
#version 3.7;
#declare Seeds = array[22] {
  0, 1, 42, 123456, -5, 2147483655, 0.5, -0.5, 1.5, -1.5, 2.9999, -2.5,
  2147483647, -2147483648, 2147483648, 4294967299, 1e12, -1e20, 0.9999999,
  1595832142, -178849861, -924453151
}
#for (J, 0, 21)
  #declare R = seed(Seeds[J]);
  #debug concat("seed ", str(Seeds[J], 0, 7), "\n")
  #for (I, 1, 100)
    #debug concat(str(rand(R), 0, 20), "\n")
  #end
#end
#declare A = seed(7);
#declare B = seed(7);
#declare C = seed(-123);
#debug "interleaved\n"
#for (I, 0, 199)
  #debug concat("A ", str(rand(A), 0, 20), "\n")
  #if (mod(I, 3) = 0) #debug concat("B ", str(rand(B), 0, 20), "\n") #end
  #if (mod(I, 5) < 2) #debug concat("C ", str(rand(C), 0, 20), "\n") #end
#end
