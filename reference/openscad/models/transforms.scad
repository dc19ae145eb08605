// rotate (both forms), scale, resize, multmatrix, mirror.
$fn = 32;
rotate([20, 30, 40]) cube([4, 2, 1]);
translate([8, 0, 0]) rotate(45, [1, 1, 0]) scale([1, 2, 0.5]) sphere(2);
translate([0, 8, 0]) resize([6, 3, 2]) cylinder(h = 1, r = 1);
translate([8, 8, 0]) multmatrix([[1, 0.3, 0, 0], [0, 1, 0, 0], [0.2, 0, 1, 0]]) cube(3);
mirror([0, 1, 1]) translate([-6, 0, 0]) cube([2, 3, 4]);
