// Transparency against POV-Ray (issue 15): a see-through cube (alpha 0.4, POV-Ray's transmit
// 0.6) in front of a red sphere, on a floor. The sphere and the floor show through both of the
// cube's faces; with shadows the cube's shadow is the light times 0.6 per face crossed.
camera(eye = [2, -12, 5], center = [0, 0, 1.2], fov = 36);
light(direction = [-1, -2, 3]);
$fn = 96;
material(color = [0.8, 0.8, 0.75], shading = "flat") translate([-7, -5, -0.5]) cube([14, 12, 0.5]);
material(color = [0.85, 0.12, 0.1], specular = 0.5, shininess = 40) translate([0.8, 1.5, 1.5]) sphere(r = 1.5);
material(color = [0.2, 0.5, 0.9], alpha = 0.4, shading = "flat") translate([-1.6, -2.2, 0]) cube(2.4);
