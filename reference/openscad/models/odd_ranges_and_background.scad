// Odd ranges as OpenSCAD 2021.01 takes them: [5:1] swapped (with its deprecation warning),
// a zero step or a boolean step makes no values; a background child (%) takes no part in the
// difference it is in.
for (r = [5:1]) translate([r * 3, 0, 0]) cube(1);
for (r = [1:0:5]) translate([r * 3, 5, 0]) cube(1);
for (r = [1:true:5]) translate([r * 3, 10, 0]) cube(1);
module cut() difference() { translate([0, 0, -12]) cube(10); %children(); }
cut() translate([5, 5, -7]) cube(10);
