// Modules with defaults and children, for loops, functions and list comprehensions.
$fa = 6; $fs = 0.5;
function ring(n, r) = [for (i = [0:n-1]) [r * cos(360 * i / n), r * sin(360 * i / n), 0]];
module post(h = 4, r = 0.6) { cylinder(h = h, r = r); }
module on_points(pts) { for (p = pts) translate(p) children(); }
difference() {
  union() {
    cylinder(h = 1, r = 6);
    on_points(ring(7, 4.5)) post(h = 3.5);
  }
  translate([0, 0, -1]) cylinder(h = 3, r = 2);
}
