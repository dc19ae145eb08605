mirror([1,0,0]) difference(){ cube(3); sphere(2); }
