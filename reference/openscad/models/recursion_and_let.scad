// A recursive module (a stepped tower), let(), and a ternary.
module tower(level, size) {
  if (level > 0) {
    cube([size, size, 1], center = true);
    translate([0, 0, 1]) tower(level - 1, let(s = size * 0.8) s > 1 ? s : 1);
  }
}
tower(6, 8);
translate([12, 0, 0]) intersection_for (a = [0, 60, 120]) rotate([0, 0, a]) cube([10, 3, 3], center = true);
