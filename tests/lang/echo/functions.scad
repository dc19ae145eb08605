// Functions, literals, closures, recursion and tail recursion, printing of function values.
function fact(n) = n <= 1 ? 1 : n * fact(n - 1);
function cnt(n, acc = 0) = n == 0 ? acc : cnt(n - 1, acc + 1);
function add(a, b = 10) = a + b;
function adder(n) = function(x) x + n;
f = function(x) x * 2;
fib = function(n) n < 2 ? n : fib(n - 1) + fib(n - 2);
echo(fact(10), fact(20), fact(170), fact(171));
echo(cnt(100000), add(1), add(1, 2), add(b = 1, a = 5));
echo(f(4), (function(y) y + 1)(1), adder(3)(4), fib(15));
echo(f, function(x, y = 2) x * -y + (3 - x) % 2, function() true && false || undef);
echo(function(x) [for (i = [0:x]) if (i % 2 == 0) i else -i]);
echo(function(x) let(y = 1, z = "a\"b\n") assert(x > 0, "pos") echo("hi") x ^ 2);
echo(is_function(f), is_function(1), is_num(1), is_num(0/0), is_string("a"), is_list([]), is_bool(true), is_undef(undef));
