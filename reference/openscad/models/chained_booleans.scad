intersection(){
  difference(){ union(){ cube(2); translate([1,1,1]) cube(2); } translate([2,2,0.3]) sphere(0.8,$fn=12); }
  translate([1.2,1.1,1.3]) rotate([30,20,10]) cube([1.7,1.3,1.1],center=true);
}
