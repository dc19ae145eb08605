module gear(teeth) {
  assert(teeth >= 6, str("a gear needs 6 teeth or more, not ", teeth));
  cylinder(r = teeth, h = 2);
}
gear(12);
gear(4);
