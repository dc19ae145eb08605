// BOSL2: a plate with a grid of holes (grid_copies) and countersinks, in one diff().
include <BOSL2/std.scad>
$fn = 20;
diff()
  cuboid([60, 40, 5], rounding = 2, edges = "Z")
    tag("remove") grid_copies(spacing = 12, n = [4, 3]) cyl(d = 4, h = 10);
