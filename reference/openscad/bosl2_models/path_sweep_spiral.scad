// BOSL2: a circle swept along a helix (path_sweep).
include <BOSL2/std.scad>
path = [for (t = [0:5:720]) [20 * cos(t), 20 * sin(t), t / 30]];
path_sweep(circle(r = 2, $fn = 12), path);
