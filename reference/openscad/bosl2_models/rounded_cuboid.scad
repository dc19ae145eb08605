// BOSL2: a cuboid with rounded vertical edges, attachments placing a cylinder on its top
// (sunk 1 into it: standing exactly on the top, OpenSCAD 2021.01's export keeps the touching
// faces inside, two opposite annuli at z = 5; render3d merges them) and a hole through both.
include <BOSL2/std.scad>
$fn = 24;
diff()
  cuboid([30, 20, 10], rounding = 3, edges = "Z")
    attach(TOP, overlap = 1) cyl(d = 8, h = 6, anchor = BOT)
      tag("remove") cyl(d = 3, h = 40);
