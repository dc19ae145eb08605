echo("hello);
cube(1);
