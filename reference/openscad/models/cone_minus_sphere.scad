difference(){ cylinder(h=5,r1=3,r2=0); translate([0,0,1]) sphere(1.5); }
