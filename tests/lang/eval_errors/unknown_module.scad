module house() {
  walls();
  roof();
}
module walls() cube([10, 8, 3]);
module roof() {
  translate([0, 0, 3]) arch(3);
}
house();
