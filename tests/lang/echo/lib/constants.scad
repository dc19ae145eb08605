size = 21;
label = "from constants.scad";
echo("included files run");
