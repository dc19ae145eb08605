// docs/cpp.md's example scene: rendered there by a C++ program built against the installed
// library, and here by the gallery; tests/consumer checks that both give the same bytes.
use <render3d/gear.scad>

difference() {
  gear(teeth = 12, mod = 2, thickness = 4, bore = 5);
  for (a = [0 : 60 : 300]) rotate(a) translate([6.5, 0, -1]) cylinder(r = 1.5, h = 6, $fn = 24);
}
