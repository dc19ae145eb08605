#!/usr/bin/env python3
"""BOSL2's own test suite (tests/*.scadtest) run through render3d with openscad-test's rules.

Each [[test]] entry's script is written into a scratch copy of BOSL2's layout (the library's
files linked, the scripts in tests/ so that `include <../std.scad>` resolves), exported as
`-o entry.echo` (the language only, as OpenSCAD's echo export), and judged as openscad-test
judges it: the run must succeed (or fail when `expect_success = false`), print no ECHO unless
`assert_no_echoes = false` and no WARNING unless `assert_no_warnings = false`.

By default one entry of every file runs (the CI subset); --all runs all 907. --openscad also
runs OpenSCAD on every entry and records both tools' CPU times; --markdown writes the table
that docs/openscad-compat.md holds. Exit status 1 when an entry fails.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

KNOWN_KEYS = {"name", "script", "expect_success", "assert_no_echoes", "assert_no_warnings"}


def load_entries(bosl2, pick_all):
    entries = []
    for f in sorted((bosl2 / "tests").glob("*.scadtest")):
        tests = tomllib.loads(f.read_text()).get("test", [])  # test_miscellaneous is empty
        for k, t in enumerate(tests if pick_all else tests[:1]):
            unknown = set(t) - KNOWN_KEYS
            if unknown:
                raise SystemExit(f"{f.name}: entry {t['name']}: keys this runner does not apply: {sorted(unknown)}")
            entries.append((f.stem, k, t))
    return entries


def scratch_tree(bosl2, root):
    """root/BOSL2 with every library file linked and an empty tests/ for the scripts."""
    lib = root / "BOSL2"
    (lib / "tests").mkdir(parents=True)
    for p in bosl2.iterdir():
        if p.name != "tests":
            (lib / p.name).symlink_to(p.resolve())
    return lib / "tests"


def cpu_of(cmd, timeout):
    """Runs cmd; returns (returncode, stdout, stderr, child CPU seconds)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, errors="replace")
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        rc, out, err = -1, "", f"timed out after {timeout} s"
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return rc, out, err, cpu


def judge(ok_run, echoes, warnings, t):
    """openscad-test's rules; returns None on a pass or the reason it failed."""
    if not t.get("expect_success", True):
        return None if not ok_run else "succeeded where an error is expected"
    if not ok_run:
        return "error"
    if t.get("assert_no_echoes", True) and echoes:
        return "ECHO: " + echoes[0][:200]
    if t.get("assert_no_warnings", True) and warnings:
        return "WARNING: " + warnings[0][:200]
    return None


def run_render3d(render3d, script, timeout):
    out = script.with_suffix(".echo")
    rc, _, err, cpu = cpu_of([render3d, "export", str(script), "-o", str(out), "--diagnostics", "json"], timeout)
    warnings, errors = [], []
    for line in err.splitlines():
        try:
            d = json.loads(line)
        except ValueError:
            if line.strip():
                errors.append(line)  # not a diagnostic: a crash or a timeout message
            continue
        (warnings if d.get("severity") == "warning" else errors).append(d.get("message", ""))
    echoes = out.read_text().splitlines() if rc == 0 and out.exists() else []
    return rc == 0, echoes, warnings, errors, cpu


def run_openscad(openscad, script, timeout):
    out = script.with_suffix(".oscad.echo")
    rc, _, err, cpu = cpu_of([openscad, "-o", str(out), str(script)], timeout)
    text = (out.read_text() if out.exists() else "") + err
    echoes = [l for l in text.splitlines() if l.startswith("ECHO:")]
    warnings = [l for l in text.splitlines() if l.startswith("WARNING:")]
    ok = rc == 0 and "ERROR:" not in text
    return ok, echoes, warnings, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--render3d", required=True)
    ap.add_argument("--bosl2", required=True, help="BOSL2's folder (../shared/data/BOSL2)")
    ap.add_argument("--all", action="store_true", help="every entry, not one a file")
    ap.add_argument("--openscad", help="also run OpenSCAD on every entry (times in the table)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--markdown", help="write the results table (docs/openscad-compat.md's)")
    ap.add_argument("--json", help="write every entry's result as JSON lines")
    args = ap.parse_args()

    bosl2 = Path(args.bosl2)
    entries = load_entries(bosl2, args.all)
    with tempfile.TemporaryDirectory(prefix="bosl2-suite-") as tmp:
        tests_dir = scratch_tree(bosl2, Path(tmp))

        def one(item):
            stem, k, t = item
            script = tests_dir / f"{stem}__{k:03d}.scad"
            script.write_text(t["script"])
            ok, echoes, warnings, errors, cpu = run_render3d(args.render3d, script, args.timeout)
            r = {"file": stem, "name": t["name"], "fail": judge(ok, echoes, warnings, t), "cpu": cpu,
                 "errors": errors[:3]}
            if args.openscad:
                ook, oechoes, owarnings, ocpu = run_openscad(args.openscad, script, args.timeout)
                r["openscad_fail"] = judge(ook, oechoes, owarnings, t)
                r["openscad_cpu"] = ocpu
            return r

        start = time.monotonic()
        with ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(one, entries))
        wall = time.monotonic() - start

    failed = [r for r in results if r["fail"]]
    for r in failed:
        print(f"FAIL {r['file']} {r['name']}: {r['fail']}")
        for e in r["errors"]:
            print(f"    {e[:300]}")
    print(f"BOSL2 suite: {len(results) - len(failed)}/{len(results)} entries pass "
          f"({len({r['file'] for r in results})} files, {wall:.0f} s wall)")
    if args.json:
        Path(args.json).write_text("".join(json.dumps(r) + "\n" for r in results))
    if args.markdown:
        write_markdown(results, Path(args.markdown), bool(args.openscad))
    return 1 if failed else 0


def write_markdown(results, path, with_openscad):
    files = sorted({r["file"] for r in results})
    head = "| file | entries | render3d passes | render3d CPU s |"
    rule = "|---|---:|---:|---:|"
    if with_openscad:
        head += " OpenSCAD 2021.01 passes | OpenSCAD CPU s | CPU ratio OpenSCAD / render3d |"
        rule += "---:|---:|---:|"
    lines = [head, rule]

    def row(name, rs):
        n = len(rs)
        mine = sum(r["cpu"] for r in rs)
        s = f"| {name} | {n} | {sum(not r['fail'] for r in rs)} | {mine:.1f} |"
        if with_openscad:
            theirs = sum(r["openscad_cpu"] for r in rs)
            s += f" {sum(not r['openscad_fail'] for r in rs)} | {theirs:.1f} | {theirs / mine:.2f} |"
        return s

    for f in files:
        lines.append(row(f, [r for r in results if r["file"] == f]))
    lines.append(row("**all**", results))
    path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
