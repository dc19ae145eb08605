// Modules, default arguments, children(), $children, parent_module().
a = 1;
module q(b = a + 1) { echo(b = b); }
q();
q(5);
q(b = 7);
module kids() { echo(n = $children); children([0:1]); children(2); children([1, 0]); }
kids() { echo("a"); echo("b"); echo("c"); }
module outer() { inner() children(); }
module inner() { echo("inner", $children); children(); }
outer() echo("leaf");
module second() children(1);
second() { echo(0); echo(1); }
module n2() m2();
module m2() { echo(parent_module(0), parent_module(1), $parent_modules); }
n2();
module r(n) { if (n > 0) { echo(n); r(n - 1); } }
r(3);
module block() { x = 3; children(); }
x = 1;
block() echo(x);
