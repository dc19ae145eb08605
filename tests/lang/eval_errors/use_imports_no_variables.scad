use <../echo/lib/shapes.scad>
box_info();
echo(unit);
