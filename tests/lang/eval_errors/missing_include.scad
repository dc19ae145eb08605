include <not_there.scad>
