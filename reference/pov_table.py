#!/usr/bin/env python3
"""Prints docs/testing.md's table of agreement with POV-Ray from the reference tests' results
(build/reference/pov/*/result.json, written by run_pov_diff.py):

    python3 reference/pov_table.py build/reference/pov
"""
import json
import os
import sys


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "build/reference/pov"
    print("| scene | compared px | over 2/255 | coverage mismatches | max | shadow masks |")
    print("|---|---|---|---|---|---|")
    for name in sorted(os.listdir(root)):
        path = os.path.join(root, name, "result.json")
        if not os.path.exists(path):
            continue
        r = json.load(open(path))
        shadows = ""
        if "shadow_pixels_render3d" in r:
            shadows = f"{r['shadow_pixels_render3d']} px each, {r['shadow_mask_mismatch']} mismatched"
            if "failed_outside_bands" in r:
                shadows += f"; outside the bands {r['failed_outside_bands']} of {r['compared_outside_bands']} over 2/255"
        print(f"| {name} | {r['compared']} | {r['failed']} | {r['coverage_mismatch']} | "
              f"{round(r['max_error'] * 255)} | {shadows} |")


if __name__ == "__main__":
    main()
