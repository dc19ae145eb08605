unit = 5;
module box_info() echo(box_unit = unit);
function twice(x) = 2 * x;
echo("not printed: use does not run instantiations");
