// Area lights against POV-Ray (issue 15): Newell's teapot on a floor under a square light
// of side 2.5 sampled at 9 x 9 points (POV-Ray's area_light, jitter off): soft shadows.
camera(eye = [6, -7, 5], center = [0.25, 0, 1.0], fov = 40);
light(position = [-4, -5, 8], size = 2.5, samples = 9);
material(color = [0.75, 0.75, 0.72], shading = "flat") translate([-5, -5, -0.2]) cube([10, 10, 0.2]);
// Lifted a little off the floor, as in transparent_teapot.scad: bottom and floor in one plane
// would make the contact a matter of rounding.
material(color = [0.8, 0.3, 0.15], ambient = 0.15, diffuse = 0.7, specular = 0.4, shininess = 40)
  translate([0, 0, 0.05]) teapot(steps = 16);
