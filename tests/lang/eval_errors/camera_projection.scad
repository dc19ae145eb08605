camera(eye = [5, -5, 5], center = [0, 0, 0], projection = "fisheye");
cube(1);
