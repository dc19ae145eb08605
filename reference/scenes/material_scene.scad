// A .scad scene that says how it is rendered: camera, light and materials (render3d's
// extensions), checked against POV-Ray.
camera(eye = [30, -42, 28], center = [0, 0, 4], fov = 40);
light(direction = [-1, -2, 3], color = [1, 0.95, 0.9]);
light(direction = [2, -1, 0.5], intensity = 0.4);
$fn = 64;
material(color = [0.8, 0.25, 0.2], ambient = 0.15, diffuse = 0.6, specular = 0.5, shininess = 40, shading = "phong")
  difference() {
    cube(16, center = true);
    sphere(r = 10.5);
  }
material(color = [0.2, 0.45, 0.85], specular = 0.2, shininess = 8, shading = "flat")
  translate([14, 6, -8]) cylinder(h = 12, r1 = 4, r2 = 2);
color("gold") translate([-14, 8, -8]) cube([5, 5, 3]);
