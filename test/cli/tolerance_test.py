#!/usr/bin/env python3
"""newton's `--tolerance` (N) on run, svg and batch, and the floor rule of S7005.

  tolerance_test.py SINEW ROOT WORK

tolerance/floor_chain.sinew carries ~6e4 N tensions 10 m from the origin: 1e-9 N (the default) is below the
rounding floor of its forces, so it ends with S7005, whose help names a tolerance at or above
the floor; that tolerance runs clean with the same tensions. Non-positive or non-finite
tolerances are usage errors (exit 2); a batch spec's `tolerance_N` is checked the same way.
"""
import csv
import json
import re
import sys

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
MODEL = ROOT / "test/cli/tolerance/floor_chain.sinew"
failures, check = harness.failures, harness.check


sinew = harness.sinew


def run_json(*extra):
    p = sinew("run", MODEL, "--format", "json", "--diagnostics-format", "json", *extra)
    return p, json.loads(p.stdout) if p.stdout else None


def codes(stderr):
    return [d["code"] for d in json.loads(stderr)["diagnostics"]] if stderr.strip() else []


def tensions(doc):
    return {e["name"]: e["tension_N"] for c in doc["cases"] for e in c["elements"]}


def batch_rows(path):
    lines = [l for l in path.read_text().splitlines() if not l.startswith("#")]
    return list(csv.DictReader(lines))


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    p, default = run_json()
    check(p.returncode == 0, f"default tolerance: exit {p.returncode}: {p.stderr[-400:]}")
    check(codes(p.stderr) == ["S7005"], f"default tolerance: expected S7005, got {p.stderr[:400]}")
    m = re.search(r"`--tolerance ([0-9.e+-]+)`", p.stderr)
    if not check(m, f"S7005 help names no --tolerance: {p.stderr[:600]}"):
        return
    suggested = m.group(1)

    p, clean = run_json("--tolerance", suggested)
    check(p.returncode == 0 and codes(p.stderr) == [],
          f"--tolerance {suggested}: exit {p.returncode}, diagnostics {p.stderr[:400]}")
    if default and clean:
        a, b = tensions(default), tensions(clean)
        check(a.keys() == b.keys(), "the two runs report different elements")
        worst = max(abs(a[k] - b[k]) / max(1.0, abs(a[k])) for k in a)
        check(worst < 1e-9, f"--tolerance {suggested} moved a tension by {worst:.3g} (relative)")

    # A loose tolerance stops earlier, and reports the residual it stopped at.
    p, loose = run_json("--tolerance", "1")
    check(p.returncode == 0, f"--tolerance 1: exit {p.returncode}")
    if loose:
        for c in loose["cases"]:
            check(c["residual_N"] < 1, f"--tolerance 1: residual {c['residual_N']} N")

    for bad in ["0", "-1", "nan", "inf", "1e400", "abc"]:
        p = sinew("run", MODEL, "--tolerance", bad)
        check(p.returncode == 2 and "--tolerance" in p.stderr,
              f"--tolerance {bad}: exit {p.returncode}, stderr {p.stderr[:200]!r}")
    p = sinew("svg", MODEL, "--tolerance", suggested, "-o", WORK / "floor.svg")
    check(p.returncode == 0 and "S7005" not in p.stderr, f"svg --tolerance: {p.returncode} {p.stderr[:300]}")

    # batch: the option, the spec key, and the message column's S7005.
    out = WORK / "default.csv"
    p = sinew("batch", MODEL, "-o", out)
    check(p.returncode == 0 and all("S7005" in r["message"] for r in batch_rows(out)),
          f"batch default: exit {p.returncode}; rows without S7005")
    out = WORK / "clean.csv"
    p = sinew("batch", MODEL, "--tolerance", suggested, "-o", out)
    check(p.returncode == 0 and all(r["message"] == "" for r in batch_rows(out)),
          f"batch --tolerance: exit {p.returncode}; a row still carries a message")
    spec = WORK / "spec.json"
    spec.write_text(json.dumps({"files": [str(MODEL)], "tolerance_N": float(suggested)}))
    out = WORK / "spec.csv"
    p = sinew("batch", "--spec", spec, "-o", out)
    check(p.returncode == 0 and all(r["message"] == "" for r in batch_rows(out)),
          f"batch spec tolerance_N: exit {p.returncode} {p.stderr[-300:]}")
    for key, bad in [("tolerance_N", -1), ("tolerance_N", 0), ("threshold_N", -0.5),
                     ("under_relaxation", 1.5), ("under_relaxation", 0)]:
        spec.write_text(json.dumps({"files": [str(MODEL)], key: bad}))
        p = sinew("batch", "--spec", spec, "-o", WORK / "bad.csv")
        check(p.returncode == 2 and "E0021" in p.stderr and key in p.stderr,
              f"spec {key}={bad}: exit {p.returncode}, stderr {p.stderr[:300]!r}")


if __name__ == "__main__":
    main()
    sys.exit(harness.report())
