// Ranges and for over them.
echo([0:3], [0:2:10], [1:0.5:2], [5:-1:1]);
echo([for (i = [0:3]) i], [for (i = [0:0.3:1]) i], [for (i = [5:-1:1]) i], [for (i = [0:0.1:1]) i]);
for (i = [1:3]) echo(i = i);
for (i = [1:2], j = [3, 4]) echo(i, j);
for (i = [1:3], j = [i:3]) echo(i * 10 + j);
for (c = "ab") echo(c);
for (x = 5) echo(x);
for (v = [[1, 2], [3, 4]]) echo(v);
