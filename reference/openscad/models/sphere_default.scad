sphere(r=10);
