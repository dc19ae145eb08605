// Math builtins, with OpenSCAD's exact values at special angles.
echo(sin(30), cos(60), sin(180), cos(90), tan(45), tan(90), sin(-30), cos(180), sin(270));
echo(asin(1), acos(0.5), atan(1), atan2(1, 1), atan2(-1, -1), asin(0.5) == 30, acos(-0.5) == 120);
echo(sin(17) * 1e16, cos(50) * 1e16, sin(200) * 1e16, sin(1e10), tan(30), tan(60));
echo(sqrt(2), pow(2, 10), exp(1), ln(10), log(100), log(2, 8), abs(-2), sign(-3), sign(0));
echo(round(2.5), round(-2.5), round(0.49999999999999994), floor(-1.5), ceil(1.2), 5 % 3, -5 % 3, 5.5 % 2);
echo(2 ^ 3 ^ 2, 2 * 3 ^ 2, -2 ^ 2, 2 ^ -1, (-2) ^ 2, sqrt(-1), log(0), exp(1000));
echo(rands(0, 1, 3, 42), rands(0, 10, 2, 1), rands(0, 1, 2, 1.5), rands(1, 1, 2, 5));
