// Textures against POV-Ray (issue 15): spherical and cylindrical mappings. texture_map.png
// wrapped round a ball (u the angle round z, v the latitude) and round a cylinder (v = z, one
// copy of the image per 2 units of height), both turned so that their seams face away.
camera(eye = [0, -9, 3], center = [0, 0, 0.8], fov = 40);
light(direction = [-1, -2, 3]);
$fn = 96;
material(color = [0.8, 0.8, 0.75]) translate([-6, -3, -1.6]) cube([12, 8, 0.3]);
translate([-1.4, 0, 0.8]) rotate([0, 0, 60]) texture(file = "texture_map.png", mapping = "spherical") sphere(r = 1.6);
translate([2.2, 0.5, -1.29]) texture(file = "texture_map.png", mapping = "cylindrical", scale = [1, 1, 2])
  cylinder(r = 1, h = 3.2);
