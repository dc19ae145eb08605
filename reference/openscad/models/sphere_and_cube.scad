intersection(){ sphere(5,$fn=50); cube(8,center=true); }
