// The five language differences BOSL2 and community models met (issue 18), each as
// OpenSCAD 2021.01 evaluates it. A: the C-style for's update runs left to right, each
// assignment seeing the ones before it, and a variable it adds stays in the loop.
x = [for (i = 0, s = 0; i < 3; d = i + 1, s = s + d, i = d) s];
echo(x = x);
echo([for (i = 0, j = 5; i < 3; j = j + i, i = i + 1) [i, j]]);
echo([for (i = 0, k = -1; i < 3; k = i, i = i + 1) [i, k]]);
echo([for (i = 0; i < 3; i = i + 1, k = i) i]);
// B: each before a generator spreads every list it makes.
echo([each if (true) [1, 2]]);
echo([for (i = [0:1]) each if (i >= 0) [i, 9]]);
echo([each for (i = [0:1]) [i, 9]]);
echo([each each [[1, 2], [3]]]);
echo([each each each [[[1], [2]]]]);
echo([each for (i = [0:1]) "ab"], [each for (i = [0:1]) [0:2]], [each for (i = [0:1]) [[i]]]);
echo([each let(a = [1, 2]) a], [each let(a = [1, 2]) [a, a]], [each if (false) [1] else [2, 3]]);
// C: a parameter listed twice: the last argument that reaches the name wins, else the
// last listing's default.
module m(a, r, b, r) echo(r = r);
m(1, r = 2);
m(1, 2, 3, 4);
m(1, 2, 3);
function f(h, x, h) = h;
echo(f(h = 4), f(1, 2, 3), f(1, 2));
function g(a = 1, a = 2) = a;
echo(g(), g(3), g(3, 4), g(a = 7));
module m3(a, r = 10, b, r = 20) echo(r = r);
m3();
m3(1, 2);
// D: str() of a function literal with function literals inside ?:.
h = function(x) x > 0 ? function(y) y : function(z) z + 1;
echo(str(h));
echo(h);
echo(function(x) x ? let(a = 1) a : echo("e") assert(true) 2);
// E: ranges with no values are equal; others compare begin, step and how many values.
// (Computed ends, so that OpenSCAD's check of literal ranges stays quiet.)
n = 0 / 0;
z = 0; one = 1; three = 3;
echo([2:1:z] == [5:1:three], [2:n:z] == [5:1:three], [1:n:5] == [1:n:5], [1:1:three] == [1:1:3.5]);
echo([0:0:3] == [1:0:one], [1:1:three] != [5:1:three], [2:1:z] != [5:1:three]);
echo([1:1:three] < [1:1:4], [5:1:three] < [6:1:three], [5:1:three] <= [5:1:three], [5:1:three] < [1:1:2]);
a = 2; b = 0; s1 = 1;
echo([a:1:0], [2:s1:0], [2:1:b], [0:-s1:1], [2 + 0:1:0]);
// A definition given twice: the last one, without a word.
function twice() = 1;
function twice() = 2;
module twice_m() echo("first");
module twice_m() echo("second");
echo(twice());
twice_m();
// A range of something other than numbers is undef, silently.
echo([1:true:5], [0:"a"], ["a":1:2], is_undef([1:undef:3]));
