module box() {
  cube(1);
}
}
