// Textures against POV-Ray (issue 15): planar mapping and the checker. texture_map.png (64 x 32
// texels, a white corner at its top left) lies on the x-y plane, one copy per 4 x 2 units, on a
// slab's top face (its sides get the image's edge texels drawn out, as POV-Ray's map_type 0),
// over a checker floor. The texels are larger than the pixels: both renderers interpolate the
// same texels bilinearly.
camera(eye = [1, -8, 7], center = [0, 0, 0], fov = 40);
light(direction = [-1, -2, 3]);
checker(colors = [[0.85, 0.85, 0.8], [0.25, 0.3, 0.4]], size = 1) translate([-6, -4, -0.41]) cube([12, 9, 0.4]);  // apart from the slab: no union
texture(file = "texture_map.png", mapping = "planar", scale = [4, 2, 1])
  translate([-2.5, -1.45, 0]) cube([5, 2.9, 0.5]);  // sides off texel boundaries
