// BOSL2: an involute spur gear with a shaft hole.
include <BOSL2/std.scad>
include <BOSL2/gears.scad>
spur_gear(circ_pitch = 5, teeth = 14, thickness = 4, shaft_diam = 5);
