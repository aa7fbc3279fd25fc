#declare Fine = 1;
#declare Broken = <1, 2> + "two";
