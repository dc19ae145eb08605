// Ray tracing (render3d --renderer raytrace): Newell's tea set under an area light, a square
// of side 2 sampled at 9 x 9 points: the shadows are soft, sharper near what casts them.
camera(eye = [9, -10, 7], center = [0.6, 0.4, 0.8], fov = 36);
light(position = [-7, -2, 5.5], size = 2, samples = 9);
material(color = [0.8, 0.8, 0.76], shading = "flat") translate([-6, -6, -0.2]) cube([13, 13, 0.2]);
material(color = [0.8, 0.3, 0.15], specular = 0.5, shininess = 40) translate([0, 0, 0.02]) teapot(steps = 16);
material(color = [0.2, 0.4, 0.8], specular = 0.5, shininess = 40) translate([3.2, 1.5, 0.02]) teacup();
material(color = [0.75, 0.75, 0.8], specular = 0.6, shininess = 60) translate([2.6, -1.8, 0.05]) rotate([0, 0, 20]) teaspoon();
