// BOSL2: region operations (union, difference) of 2D paths, then extruded.
include <BOSL2/std.scad>
$fn = 32;
rgn = difference(union(square(20), move([20, 10], circle(r = 8))), move([10, 10], circle(r = 4)));
linear_extrude(3) region(rgn);
