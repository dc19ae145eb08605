// BOSL2: offset_sweep() of a rounded rectangle with rounded top and bottom edges.
include <BOSL2/std.scad>
include <BOSL2/rounding.scad>
offset_sweep(rect([30, 20], rounding = 4, $fn = 16), height = 10,
             top = os_circle(r = 2), bottom = os_circle(r = 1), steps = 6);
