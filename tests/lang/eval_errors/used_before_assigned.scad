total = base + 1;
base = 4;
