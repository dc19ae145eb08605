size = 10;
cube(size);
size = 20;
