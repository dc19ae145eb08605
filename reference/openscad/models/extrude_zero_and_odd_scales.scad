// linear_extrude with a zero or non-uniform scale, with and without twist: OpenSCAD 2021.01
// splits the non-planar side quads along the diagonal shorter in the plane, takes the other in
// the top slice of a zero scale, and leaves out the top of a zero-scale extrusion. (Each alone
// agrees to 1e-15; OpenSCAD's union of the six rounds its vertices, so 1e-4 here.)
linear_extrude(height = 5, scale = 0) square(4, center = true);
translate([12, 0]) linear_extrude(height = 5, scale = [0, 0.5], twist = 90, slices = 4) translate([1, 0]) circle(2, $fn = 7);
translate([18, 0]) linear_extrude(height = 5, scale = [0.5, 0], twist = 45) square(4, center = true);
translate([0, 20]) linear_extrude(height = 5, scale = [0.3, 2]) translate([1, 0]) circle(2, $fn = 7);
translate([8, 20]) linear_extrude(height = 5, scale = [0.3, 2], twist = -70) difference() { square(4, center = true); rotate(10) square(1, center = true); }
translate([16, 20]) linear_extrude(height = 5, scale = [1e-9, 1]) square(4, center = true);
