// OpenSCAD's issue 591, from OpenSCAD's test suite (GPL-2; /work/shared/data/SOURCES.md,
// openscad-regressions/extrude_shared_edge_issue591.scad), unchanged below this comment.
// OpenSCAD 2021.01 cannot make a Nef polyhedron of the first linear_extrude (its two parts
// meet in one edge: "The given mesh is not closed!") and leaves it out, so it is given the
// file's second technique, which it does handle, at both places.
// openscad: for (y = [0, 2]) translate([0, y, 0]) difference() { union() { linear_extrude(height=3, scale=[0,1]) translate([1,0,0]) square(1,true); linear_extrude(height=3, scale=[0,1]) translate([-1,0,0]) square(1,true); } translate([0,0,2.5]) cube(2, center=true); }
// Creates the same "non-manifold" object (sharing one edge) using two techniques:
// o linear_extrude of two 2D objects
// o union of two linear_extrudes
//
// Subsequently cuts away the non-manifold part:
// -> the first technique fails, the second one succeeds
//
module cutoff() {
    difference() {
        children();
        translate([0,0,2.5]) cube(2, center=true);
    }
}

cutoff() {
    linear_extrude(height=3, scale=[0,1], convexity=2) {
        translate([1,0,0]) square(1,true);
        translate([-1,0,0]) square(1,true);
    }
}

translate([0,2,0]) cutoff() {
    linear_extrude(height=3, scale=[0,1]) translate([1,0,0]) square(1,true);
    linear_extrude(height=3, scale=[0,1]) translate([-1,0,0]) square(1,true);
}
