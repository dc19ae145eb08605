// BOSL2: rounded_prism() with rounded top, bottom and vertical edges.
include <BOSL2/std.scad>
include <BOSL2/rounding.scad>
rounded_prism(rect(20), height = 10, joint_top = 2, joint_bot = 2, joint_sides = 3, splinesteps = 8);
