// if/else, let, echo and assert as statements and expressions; modifiers.
if (1 > 2) echo("no"); else echo("yes");
if (false) echo("no");
if ([]) echo("no"); else if ("") echo("no"); else echo("empty list and string are false");
if (0/0) echo("nan is true");
if ([1:-1:0]) echo("ranges are true");
echo(1 ? 2 : 3 ? 4 : 5, true ? 1 : 2 + 3, !true == false);
echo(1 && 2, 0 || "", [] || [0], !"", !undef);
assert(1 == 1, "fine");
echo(assert(true) 5, echo("nested") 6);
*echo("disabled");
%echo("background still runs");
#echo("highlight");
let (a = 2) echo(a = a);
echo("x") echo("child of echo");
