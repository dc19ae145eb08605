// A small house: walls with a door and windows cut out, a gabled roof, a chimney.
$fn = 24;
module walls(w = 10, d = 8, h = 6, t = 0.4) {
  difference() {
    cube([w, d, h]);
    translate([t, t, -1]) cube([w - 2 * t, d - 2 * t, h + 2]);
    translate([w / 2 - 1, -1, 0]) cube([2, t + 2, 3.6]);                       // door
    for (x = [1.5, w - 3.5]) translate([x, -1, 2.5]) cube([2, t + 2, 1.8]);  // front windows
    translate([-1, d / 2 - 1, 2.5]) cube([t + 2, 2, 1.8]);                    // side window
  }
}
module roof(w = 10, d = 8, h = 6, rise = 3.5, over = 0.6) {
  translate([-over, -over, h])
    rotate([90, 0, 90]) linear_prism([[0, 0], [d + 2 * over, 0], [d / 2 + over, rise]], w + 2 * over);
}
// A triangular prism along x from a 2D profile in the y-z plane.
module linear_prism(profile, length) {
  polyhedron(
    points = concat([for (p = profile) [p[0], p[1], 0]], [for (p = profile) [p[0], p[1], length]]),
    faces = [[0, 1, 2], [5, 4, 3], [0, 3, 4, 1], [1, 4, 5, 2], [2, 5, 3, 0]]);
}
material(color = [0.85, 0.8, 0.7]) walls();
material(color = [0.6, 0.15, 0.1], specular = 0.1) roof();
material(color = [0.5, 0.45, 0.45]) translate([7, 5, 7]) cube([1, 1, 3.5]);
material(color = [0.35, 0.6, 0.3], specular = 0) translate([-4, -4, -0.2]) cube([18, 16, 0.2]);
