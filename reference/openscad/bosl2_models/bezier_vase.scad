// BOSL2: a vase from a Bezier profile, rotate_sweep'd.
include <BOSL2/std.scad>
include <BOSL2/beziers.scad>
bez = [[5, 0], [15, 10], [2, 20], [8, 35]];
profile = concat([[0, 0]], bezpath_curve(bez, splinesteps = 16), [[0, 35]]);
rotate_sweep(profile, 360, $fn = 36);
