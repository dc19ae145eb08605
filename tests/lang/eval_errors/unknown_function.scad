r = radius_of(10);
sphere(r);
