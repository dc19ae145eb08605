union(){ cylinder(h=10,r=3,$fn=30); translate([2,0,5]) rotate([0,90,0]) cylinder(h=8,r1=2,r2=1,center=true,$fn=24); }
