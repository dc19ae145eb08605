include <broken_lib.inc>
cube(1);
