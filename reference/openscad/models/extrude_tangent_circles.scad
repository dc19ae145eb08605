// Issue 591's neighbour: two circles that touch at a vertex, extruded in one linear_extrude
// (one mesh of two shells sharing an edge), minus a cylinder through the edge. OpenSCAD
// 2021.01 leaves such an extrusion out ("The given mesh is not closed!"), so it is given the
// two circles extruded one by one.
// openscad: $fn = 24; difference() { union() { linear_extrude(2) translate([-1, 0]) circle(1); linear_extrude(2) translate([1, 0]) circle(1); } translate([0, 0, -1]) cylinder(r = 0.3, h = 5); }
$fn = 24;
difference() {
  linear_extrude(2) { translate([-1, 0]) circle(1); translate([1, 0]) circle(1); }
  translate([0, 0, -1]) cylinder(r = 0.3, h = 5);
}
