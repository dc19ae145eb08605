// BOSL2: a metric threaded rod (a polyhedron of the thread) with a nut-sized hex beside it.
include <BOSL2/std.scad>
include <BOSL2/threading.scad>
$fn = 24;
threaded_rod(d = 10, l = 16, pitch = 1.5);
right(15) linear_extrude(5) hexagon(id = 8);
