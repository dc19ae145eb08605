// BOSL2: skin() lofting a square into a circle, and a twisted pair of rectangles.
include <BOSL2/std.scad>
skin([square(10, center = true), circle(r = 6, $fn = 24)], z = [0, 15], slices = 8);
right(25) skin([rect([10, 4]), zrot(60, rect([10, 4]))], z = [0, 12], slices = 6);
