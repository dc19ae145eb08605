width = 10
cube(width);
