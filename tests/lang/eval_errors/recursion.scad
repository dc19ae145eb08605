function depth(n) = 1 + depth(n + 1);
echo(depth(0));
