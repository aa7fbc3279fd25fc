// File I/O: #fopen, #write, #read and #fclose. Writes 11_file_io.tmp beside this scene (POV-Ray
// allows writing only below the folder it runs in), reads it back, and reads 11_file_io.dat.
// #write prints floats as C's "%g" (6 significant digits) and vectors as "<x,y,z> ".
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 10), "\n")
#end
#macro ShowV(Label, V)
  #debug concat(Label, " = <", vstr(3, V, ", ", 0, 6), ">\n")
#end

#debug "-- write, then read back\n"
#fopen Out "11_file_io.tmp" write
#write (Out, 1.5, ",", pi, ",", -0.25, ",", 1e10, ",", 1e-5, ",", 1 / 3, ",\n")
#write (Out, 123456789, ",", 0.1 + 0.2, ",", -7, ",\n")
#write (Out, <1, 2, 3>, ",", <-0.5, 1 / 3, 1e6>, ",", <1, 2>, ",\n")
#write (Out, "\"hello\"", ",", "\"two words\"", ",\n")
#write (Out, "\"", str(pi, 0, 12), "\"", ",", str(pi, 0, 12), "\n")
#fclose Out

#fopen In "11_file_io.tmp" read
#read (In, F1, F2, F3, F4, F5, F6)
Show("1.5 read back", F1)
Show("pi read back", F2)
Show("-0.25 read back", F3)
Show("1e10 read back", F4)
Show("1e-5 read back", F5)
Show("1 / 3 read back", F6)
#read (In, F7, F8, F9)
Show("123456789 read back", F7)
Show("0.1 + 0.2 read back", F8)
Show("-7 read back", F9)
#read (In, V1, V2, V3)
ShowV("<1, 2, 3> read back", V1)
ShowV("<-0.5, 1 / 3, 1e6> read back", V2)
ShowV("<1, 2> read back", V3)
#read (In, S1, S2)
#debug concat("string read back = [", S1, "]\n")
#debug concat("second string read back = [", S2, "]\n")
#read (In, S3, F10)
#debug concat("str(pi, 0, 12) as a string read back = [", S3, "]\n")
Show("str(pi, 0, 12) unquoted, read back as a float", F10)
#fclose In

#debug "-- append, then read to the end\n"
#fopen Out "11_file_io.tmp" write
#write (Out, "1,2,\n")
#fclose Out
#fopen Out "11_file_io.tmp" append
#write (Out, "3,4\n")
#fclose Out
#fopen In "11_file_io.tmp" read
#declare Count = 0;
#declare Sum = 0;
#while (defined(In))
  #read (In, Item)
  #declare Count = Count + 1;
  #declare Sum = Sum + Item;
#end
Show("items read after append", Count)
Show("their sum", Sum)
#debug concat("defined(In) at the end = ", str(defined(In), 0, 0), "\n")

#debug "-- a data file\n"
#fopen Data "11_file_io.dat" read
#read (Data, D1, D2, D3, D4)
Show("D1", D1)
Show("D2", D2)
Show("D3", D3)
Show("D4", D4)
#read (Data, DV1, DV2)
ShowV("DV1", DV1)
ShowV("DV2", DV2)
#read (Data, DS1, DS2)
#debug concat("DS1 = [", DS1, "]\n")
#debug concat("DS2 = [", DS2, "]\n")
#read (Data, D5, DS3)
Show("D5", D5)
#debug concat("DS3 = [", DS3, "]\n")
#debug concat("defined(Data) after the last item = ", str(defined(Data), 0, 0), "\n")
#ifdef (Data) #fclose Data #end

#debug "-- a file written in a loop\n"
#fopen Out "11_file_io.tmp" write
#for (I, 1, 5)
  #write (Out, I * I)
  #if (I < 5) #write (Out, ",") #end
#end
#fclose Out
#fopen In "11_file_io.tmp" read
#declare Seen = "";
#while (defined(In))
  #read (In, Sq)
  #declare Seen = concat(Seen, " ", str(Sq, 0, 0));
#end
#debug concat("squares read back =", Seen, "\n")
#debug "-- end\n"
