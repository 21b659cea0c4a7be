#!/usr/bin/env python3
"""Issue 18's re-solved posture sweeps: `sinew sweep --solve`.

  sweep_solved_test.py SINEW ROOT WORK

- closed forms (test/cli/sweep_solved.sinew, a hinge with a 5 mm pulley): SP over the
  pulley is 10 + 5 f mm long at flexion f (rad), slack (0 N) below 12 mm and EA (L - 12) / 12
  above; the series chain Q -> N -> X re-equilibrates its free junction N at every posture:
  tension EA (5 + 5 f) / 30 in both strands, each L0 (1 + strain) long; every strand is
  listed, Q1 (not crossing the joint) with moment arm 0;
  lengths and moment arms equal the kinematic sweep's; excursion from the first posture.
- the formats agree (csv, json, table, svg with a tension panel whose points are the csv's).
- a case that does not hold the joint (posture mode, a free bone) is refused (exit 2), not
  swept; every posture's solve is checked (no NaN anywhere in the output).
"""
import csv
import io
import json
import math
import sys
import xml.etree.ElementTree as ET

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
MODEL = ROOT / "test/cli/sweep_solved.sinew"
failures, check, sinew = harness.failures, harness.check, harness.sinew
EA = 1e9 * 1e-6 * math.pi * 0.5**2  # N: E 1 GPa = 1000 N/mm^2 over a 0.5 mm radius
RANGE = "J=0..90deg:10deg"


def csv_rows(*extra):
    p = sinew("sweep", MODEL, "--joint", RANGE, "--format", "csv", *extra)
    check(p.returncode == 0, f"sweep {extra}: exit {p.returncode}: {p.stderr[-400:]}")
    return list(csv.DictReader(io.StringIO(p.stdout)))


def close(a, b, tol=1e-6):
    return abs(a - b) <= tol * max(1.0, abs(b))


def test_closed_forms():
    rows = csv_rows("--solve")
    check(len(rows) == 30 and sorted({r["element"] for r in rows}) == ["Q1", "Q2", "SP"],
          f"rows {[(r['flexion_deg'], r['element']) for r in rows]}")
    for r in rows:
        f = math.radians(float(r["flexion_deg"]))
        check(r["status"] == "converged", f"{r['flexion_deg']} deg: {r['status']}")
        tension, length = float(r["tension_N"]), float(r["length_mm"])
        if r["element"] == "SP":
            want_len = 10 + 5 * f
            want = max(0.0, EA * (want_len - 12) / 12)
            check(close(length, want_len), f"SP length at {r['flexion_deg']}: {length}")
            check(close(tension, want, 1e-6), f"SP tension at {r['flexion_deg']}: {tension} vs {want}")
            check((r["slack"] == "true") == (want_len < 12), f"SP slack at {r['flexion_deg']}")
            check(close(float(r["excursion_mm"]), 5 * f), f"SP excursion {r['excursion_mm']}")
        else:
            strain = (5 + 5 * f) / 30
            check(close(tension, EA * strain, 1e-6),
                  f"{r['element']} tension at {r['flexion_deg']}: {tension} vs {EA * strain}")
            rest = 16 if r["element"] == "Q2" else 14
            check(close(length, rest * (1 + strain), 1e-6),
                  f"{r['element']} length at {r['flexion_deg']}: {length}")
        crosses = r["element"] != "Q1"  # Q -> N: both ends on the proximal bone's side
        check(r["crosses"] == ("true" if crosses else "false"), f"{r['element']} crosses")
        check(close(float(r["moment_arm_mm"]), -5 if crosses else 0),
              f"{r['element']} arm {r['moment_arm_mm']}")


def test_matches_kinematic_geometry():
    # SP's ends are held: re-solving changes its tension, not its path.
    solved = {(r["flexion_deg"], r["element"]): r for r in csv_rows("--solve")}
    for k in csv_rows():
        if k["element"] != "SP":
            continue
        s = solved[(k["flexion_deg"], "SP")]
        for col in ("length_mm", "excursion_mm", "moment_arm_mm"):
            check(close(float(s[col]), float(k[col]), 1e-9), f"SP {col} at {k['flexion_deg']}")


def test_formats_agree():
    rows = csv_rows("--solve")
    p = sinew("sweep", MODEL, "--joint", RANGE, "--solve", "--format", "json")
    doc = json.loads(p.stdout)
    check(doc["solved"] is True and doc["case"] == "hold" and len(doc["postures"]) == 10,
          f"json head {list(doc)}")
    flat = [(pst["flexion_deg"], row["element"], row["tension_N"])
            for pst in doc["postures"] for row in pst["rows"]]
    want = [(float(r["flexion_deg"]), r["element"], float(r["tension_N"])) for r in rows]
    check(flat == want, f"json rows {flat[:3]} vs csv {want[:3]}")
    table = sinew("sweep", MODEL, "--joint", RANGE, "--solve").stdout
    check("solved again at each posture" in table and "tension (N)" in table, table[:300])
    svg = sinew("sweep", MODEL, "--joint", RANGE, "--solve", "--format", "svg").stdout
    ns = {"s": "http://www.w3.org/2000/svg"}
    root = ET.fromstring(svg)
    panels = {g.get("data-quantity"): g for g in root.findall("s:g[@class='panel']", ns)}
    check(sorted(panels) == ["excursion_mm", "moment_arm_mm", "tension_N"], f"panels {list(panels)}")
    sp = panels["tension_N"].find("s:g[@data-element='SP']", ns)
    got = [float(c.get("data-value")) for c in sp.findall("s:circle", ns)]
    check(got == [float(r["tension_N"]) for r in rows if r["element"] == "SP"], f"svg SP {got}")
    for out in (table, svg, p.stdout):
        check("nan" not in out.lower() and "inf" not in out.lower(), "a non-finite number printed")


def test_at_its_own_posture_it_is_run():
    # A family: the finger's three joints, Models 1 and 2, perturbed placements, every case.
    # Swept to the angle the case already has, the re-solve is `sinew run`'s solve: every
    # strand's tension equal to run's within 1e-6 N (both solve to 1e-9 N from nearby starts).
    finger = ROOT / "studies/extensor/finger.sinew"
    for sets in ([], ["--set", "shift_B=1.5mm", "--set", "shift_F=-2mm"],
                 ["--variant", "topology=garcia_elias"]):
        doc = json.loads(sinew("run", finger, "--format", "json", *sets).stdout)
        for case in doc["cases"]:
            want = {e["name"]: e["tension_N"] for e in case["elements"] if e["kind"] != "bone"}
            for joint in case["joints"]:
                a = joint["flexion_deg"]
                p = sinew("sweep", finger, "--joint", f"{joint['name']}={a}..{a}:1", "--solve",
                          "--case", case["name"], "--format", "json", *sets)
                what = f"{sets} case {case['name']} {joint['name']}={a}"
                if not check(p.returncode in (0, 1), f"{what}: exit {p.returncode} {p.stderr[-300:]}"):
                    continue
                posture = json.loads(p.stdout)["postures"][0]
                got = {r["element"]: r["tension_N"] for r in posture["rows"]}
                check(posture["status"] == "converged" and sorted(got) == sorted(want), what)
                worst = max(abs(got[k] - want[k]) for k in want)
                check(worst < 1e-6, f"{what}: tensions differ from run by {worst} N")


def test_posture_not_held():
    model = ROOT / "test/golden/cli/posture_joint.sinew"
    p = sinew("sweep", model, "--joint", "PIP=30..40deg:5deg", "--solve")
    check(p.returncode == 2 and "does not hold `PIP`" in p.stderr and p.stdout == "",
          f"posture mode: exit {p.returncode}: {p.stderr[-400:]}")
    q = sinew("sweep", model, "--joint", "PIP=30..40deg:5deg")  # kinematic: still allowed
    check(q.returncode == 0, f"kinematic: exit {q.returncode}")


if __name__ == "__main__":
    sys.exit(harness.main(globals()))
