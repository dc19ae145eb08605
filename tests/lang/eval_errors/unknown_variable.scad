module post(h) cylinder(h = height, r = 1);
post(5);
