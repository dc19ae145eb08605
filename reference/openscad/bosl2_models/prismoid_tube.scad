// BOSL2: a prismoid, a tube and a rounded cylinder, positioned with its move helpers.
include <BOSL2/std.scad>
$fn = 32;
prismoid(size1 = [30, 30], size2 = [10, 20], h = 15, shift = [5, 0]);
right(40) tube(h = 12, or = 10, ir = 7);
back(40) cyl(h = 15, r = 8, rounding = 2);
