// Reflection against POV-Ray (issue 15): a mirror ball on a checker floor, ray traced
// (material(reflect=) is POV-Ray's finish { reflection }), with exact shadows.
camera(eye = [6, -8, 4.5], center = [0, 0, 1], fov = 36);
light(position = [-6, -5, 12]);
for (i = [-5 : 4], j = [-5 : 4])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.2, 0.22, 0.3], shading = "flat")
    translate([i, j, -0.2]) cube([1, 1, 0.2]);
$fn = 64;
material(color = [0.9, 0.9, 0.95], ambient = 0.05, diffuse = 0.15, specular = 0.8, shininess = 80, reflect = 0.8)
  translate([0, 0, 1.25]) sphere(1.2);
material(color = [0.85, 0.3, 0.2], shading = "phong") translate([2.2, 1.2, 0.6]) sphere(0.6);
