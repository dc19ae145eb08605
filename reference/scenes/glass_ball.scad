// Refraction against POV-Ray (issue 15): a glass ball (alpha 0.1, ior 1.5: Fresnel
// reflection, conserving energy; POV-Ray's interior { ior }) on a checker floor, before a red
// post and a blue box it bends the view of.
camera(eye = [6, -8, 4], center = [0, 0, 1.1], fov = 34);
light(position = [-5, -6, 11]);
for (i = [-5 : 4], j = [-5 : 4])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.2, 0.22, 0.3], shading = "flat")
    translate([i, j, -0.2]) cube([1, 1, 0.2]);
$fn = 64;
material(color = [0.95, 0.97, 1], alpha = 0.1, ior = 1.5, ambient = 0, diffuse = 0.05, specular = 0.9, shininess = 150)
  translate([0, 0, 1.25]) sphere(1.2);
material(color = [0.85, 0.2, 0.15], shading = "phong") translate([-0.8, 2.6, 0]) cylinder(h = 2.6, r = 0.35);
material(color = [0.2, 0.4, 0.85], shading = "flat") translate([1.2, 2.2, 0]) cube([1, 1, 1.4]);
