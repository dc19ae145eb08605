// Spot with her own texture: import() keeps the OBJ's texture coordinates (vt) and
// texture() draws spot_texture.png on them through OpenImageIO's TextureSystem (MIP-mapped,
// anisotropic filtering), over a floor with the checker pattern (docs/pipeline.md, Textures).
// Spot is Keenan Crane's (public domain, spot-README.txt); her file is Y-up, turned Z-up here.
camera(eye = [2.3, -3.4, 1.7], center = [0.05, 0, 0.6], fov = 34);
light(direction = [-1, -2, 3]);
checker(colors = [[0.85, 0.85, 0.8], [0.25, 0.3, 0.4]], size = 0.5)
  translate([-4, -3, -0.1]) cube([8, 7, 0.095]);  // just under her feet: apart, so no union
translate([0, 0, 0.7368]) rotate([90, 0, 200]) texture(file = "spot_texture.png") import("spot.obj");
