// echo() argument forms.
echo(1, "a", [1, 2]);
echo(x = 5);
echo();
echo(a = 1, 2, b = [3]);
echo(undef, true, false, [], [[]], [undef]);
echo(version = version());
x = [0:2:8];
echo(x = x, len = len([for (i = x) i]));
