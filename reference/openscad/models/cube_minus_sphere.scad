difference(){ cube(10,center=true); sphere(r=6.5,$fn=40); }
