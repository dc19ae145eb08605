// Exact CSG: a cube minus a sphere, beside a cone; colours survive the booleans.
$fn = 64;
color("tomato") difference() {
  cube(20, center = true);
  sphere(r = 13);
}
translate([25, 0, 0]) color([0.2, 0.5, 0.9]) cylinder(h = 20, r1 = 8, r2 = 0, center = true);
