// A see-through teapot (alpha 0.4) over a checker floor, a red ball behind it: both of the
// teapot's walls, the ball and the floor show through in depth order, and its shadow is the
// light times 0.6 per wall crossed, as POV-Ray's transmit (docs/pipeline.md, Transparency).
camera(eye = [7, -8, 5.5], center = [0.2, 0.8, 1.2], fov = 36);
light(direction = [-1, -2, 3]);
for (i = [-5 : 4], j = [-4 : 5])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.2, 0.22, 0.3], shading = "flat")
    translate([i, j, -0.2]) cube([1, 1, 0.2]);
material(color = [0.85, 0.12, 0.1], specular = 0.5, shininess = 40) translate([-1.6, 2.8, 0.9]) sphere(r = 0.9, $fn = 64);
material(color = [0.3, 0.55, 0.9], alpha = 0.4, specular = 0.6, shininess = 60)
  translate([0, 0, 0.05]) teapot(steps = 16);
