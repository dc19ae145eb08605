// compare: exact (2D and extrusions: same vertices as OpenSCAD, so 1e-6 after rounding as it does)
// linear_extrude(file=) and rotate_extrude(file=), deprecated in OpenSCAD but accepted: the
// DXF drawing is the shape, as import() reads it.
linear_extrude(file = "import_drawing.dxf", layer = "lines", height = 3);
translate([0, 0, 5]) linear_extrude(file = "import_drawing.dxf", layer = "round", height = 2, $fn = 9);
translate([200, 0, 0]) rotate_extrude(file = "import_drawing.dxf", layer = "lines", $fn = 24);
