// $variables are dynamically scoped.
echo($fn, $fa, $fs, $t);
$fn = 5;
module k() { echo(k_fn = $fn); }
k($fn = 7);
k();
function f(x) = $fn + x;
echo(f(1), f(1, $fn = 100));
module m() { $x = 10; children(); }
m() echo($x);
function g() = $a;
module n() { $a = 3; echo(g()); }
n();
module outer() { $depth = 1; middle(); }
module middle() { echo(depth = $depth); }
outer();
echo(is_undef($nothing), is_undef(nothing));
