module ok() cube(1);
module broken() { sphere(1) }
