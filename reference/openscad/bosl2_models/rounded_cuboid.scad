// BOSL2: a cuboid with rounded vertical edges and a chamfered top, attachments placing a
// cylinder on its top and a hole through it.
include <BOSL2/std.scad>
$fn = 24;
diff()
  cuboid([30, 20, 10], rounding = 3, edges = "Z")
    attach(TOP) cyl(d = 8, h = 6, anchor = BOT)
      tag("remove") cyl(d = 3, h = 40);
