function wheel(r) = r * 2;
wheel(3);
