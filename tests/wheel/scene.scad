// The wheel's test scene (tests/wheel/run.sh): exact CSG, text() and a PNG, rendered by the
// wheel inside a bare Debian 12 and by the CLI of the same build.
difference() {
  cube([40, 24, 10], center = true);
  translate([0, 0, 2]) cylinder(r = 8, h = 10, $fn = 48);
}
translate([-18, -14, 5]) linear_extrude(2) text("r3d", size = 8);
camera(eye = [40, -70, 60], center = [0, 0, 0]);
