// compare: exact (2D and extrusions: same vertices as OpenSCAD, so 1e-6 after rounding as it does)
// A hole that a zero scale closes into a line: alone, because OpenSCAD 2021.01 drops this
// solid from a union with others (CGAL refuses the zero-thickness top edge).
linear_extrude(height = 5, scale = [0, 1]) difference() { square(4, center = true); rotate(10) square(1, center = true); }
