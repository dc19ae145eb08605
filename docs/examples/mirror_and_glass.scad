// Ray tracing (render3d --renderer raytrace): a mirror ball and a glass ball on a checker
// floor, exact shadows; the glass refracts (ior 1.5) and reflects by Fresnel's law.
camera(eye = [7, -9, 4.5], center = [0, 0.3, 1.1], fov = 34);
light(position = [-6, -7, 12], size = 1.5, samples = 5);
for (i = [-7 : 6], j = [-6 : 7])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.15, 0.2, 0.35], shading = "flat")
    translate([i, j, -0.2]) cube([1, 1, 0.2]);
$fn = 96;
material(color = [0.92, 0.92, 0.95], ambient = 0.03, diffuse = 0.1, specular = 0.9, shininess = 100, reflect = 0.85)
  translate([-1.4, 0.6, 1.2]) sphere(1.2);
material(color = [0.95, 0.97, 1], alpha = 0.08, ior = 1.5, ambient = 0, diffuse = 0.05, specular = 0.9, shininess = 150)
  translate([1.5, -0.4, 1.0]) sphere(1.0);
material(color = [0.85, 0.2, 0.15]) translate([1.9, 2.6, 0]) cylinder(h = 2.4, r = 0.4);
material(color = [0.95, 0.7, 0.1]) translate([-0.3, 3.2, 0]) cube([1, 1, 1]);
