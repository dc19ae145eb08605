// include brings in everything; use only modules and functions.
use <lib/shapes.scad>
include <lib/constants.scad>
echo(twice(size), label);
box_info();
