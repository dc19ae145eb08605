#!/usr/bin/env python3
"""Copies each ```cpp block of a Markdown page into OUT/example_N.cpp, as it is on the page.
Usage: docs_examples.py PAGE OUT EXPECTED_COUNT"""
import os
import re
import sys

page, out, expected = sys.argv[1], sys.argv[2], int(sys.argv[3])
blocks = re.findall(r"^```cpp\n(.*?)^```$", open(page, encoding="utf-8").read(), re.S | re.M)
if len(blocks) != expected:
    sys.exit(f"{page}: expected {expected} C++ examples, found {len(blocks)}")
os.makedirs(out, exist_ok=True)
for n, code in enumerate(blocks, 1):
    with open(os.path.join(out, f"example_{n}.cpp"), "w", encoding="utf-8") as f:
        f.write(code)
