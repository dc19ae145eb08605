// Transparency against POV-Ray (issue 15): three nested see-through shells (hollow spheres:
// a ray through the middle crosses twelve surfaces, each seen through those in front of it)
// over a checker floor. Shells, not solid spheres: the scene is one union, as in OpenSCAD,
// and nested solids would merge into the outer one.
camera(eye = [0, -11, 5], center = [0, 0, 1.6], fov = 38);
light(direction = [-1, -2, 3]);
$fn = 96;
for (i = [-5 : 4], j = [-4 : 5])
  material(color = (i + j + 100) % 2 == 0 ? [0.85, 0.85, 0.8] : [0.2, 0.22, 0.3], shading = "flat")
    translate([i, j, -0.3]) cube([1, 1, 0.3]);
// A wall behind: nothing see-through is over the (transparent) background, where POV-Ray's
// alpha output differs from ours for highlights brighter than the alpha (docs/pipeline.md).
material(color = [0.75, 0.75, 0.7], shading = "flat") translate([-9, 5, -0.3]) cube([18, 0.3, 9]);
module shell(r, t) difference() { sphere(r = r); sphere(r = r - t); }
translate([0, 0, 2.4]) {
  material(color = [0.2, 0.4, 0.9], alpha = 0.2, specular = 0.5, shininess = 40) shell(2.3, 0.15);
  material(color = [0.2, 0.8, 0.3], alpha = 0.3) shell(1.5, 0.15);
  material(color = [0.95, 0.35, 0.1], alpha = 0.5) shell(0.75, 0.15);
}
