// Scoping: assignments before instantiations, lexical variables, shadowing.
echo(late);
late = "assigned later in the file, evaluated first";
v = echo("inside an assignment") 7;
echo(v);
b = 1;
module k() { b = b + 1; echo(b = b); }
k();
module m(a) { a = a + 1; echo(a = a); }
m(1);
function g(x) = let(x = x + 1) x;
echo(g(1));
x = 1;
if (true) { x = 2; echo(inner = x); }
echo(outer = x);
module lexical() { echo(from_definition = x); }
module caller() { x = 99; lexical(); }
caller();
let (p = 2, q = p * 3) echo(p, q);
echo(let(a = 1, b = a + 1) [a, b]);
