// BOSL2: text3d() on a plate (Liberation Sans, OpenSCAD's default font).
include <BOSL2/std.scad>
cuboid([44, 14, 2], anchor = BOT);
up(2) text3d("BOSL2", h = 2, size = 8, anchor = BOT);
