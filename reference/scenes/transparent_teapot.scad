// Transparency against POV-Ray (issue 15): Newell's teapot, see-through (alpha 0.45), over a
// checker floor; with shadows its shadow is attenuated as POV-Ray's transmit attenuates it.
camera(eye = [6, -7, 5], center = [0.25, 0, 1.2], fov = 38);
light(direction = [-1, -2, 3]);
for (i = [-5 : 4], j = [-4 : 5])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.2, 0.22, 0.3], shading = "flat")
    translate([i, j, -0.2]) cube([1, 1, 0.2]);
// Lifted a little off the floor: its bottom and the floor's top in one plane would make the
// shadow of the bottom on the floor a matter of rounding in both renderers.
material(color = [0.8, 0.3, 0.15], alpha = 0.45, ambient = 0.15, diffuse = 0.7, specular = 0.4, shininess = 40)
  translate([0, 0, 0.05]) teapot(steps = 16);
