// List comprehensions: for, C-style for, if/else, each, let, nesting.
echo([for (i = [0:3]) i * i]);
echo([for (i = 0; i < 4; i = i + 1) i]);
echo([for (i = 0, j = 10; i < 3; i = i + 1, j = j - 1) [i, j]]);
echo([for (i = [1:5]) if (i % 2 == 0) i else -i]);
echo([for (i = [1:3]) each [i, i]], [each [1, 2], each "ab", each [0:2]]);
echo([for (i = [1:3]) let (j = i * 2) j], [let (a = 1) for (i = [a:3]) i]);
echo([for (i = [1, 2], j = [3, 4]) [i, j]], [for (i = [1:2]) for (j = [1:2]) [i, j]]);
echo([(1), (for (i = [1:2]) i)], [if (true) 1], [if (false) 1], [for (i = undef) i]);
flat = [for (row = [[1, 2], [3]]) each row];
echo(flat, len([for (i = [0:999]) i]));
