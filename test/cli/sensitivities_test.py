#!/usr/bin/env python3
"""`sinew run --sensitivities` (issue 18 item 4) on the extensor model.

  sensitivities_test.py SINEW ROOT

The JSON keys of docs/cli.md; derivatives with respect to params (which recompile the model)
against central differences of full re-solves with `--set NAME=VALUE` (1e-6 relative, or
1e-6 of that output's largest derivative for an entry that is ~0); the ranked table; relax
refused (exit 2); a case with unloaded nodes gets a note and no rows.
"""
import json
import subprocess
import sys

import harness

SINEW, ROOT = harness.setup(sys.argv, ("SINEW", "ROOT"))
MODEL = ROOT / "studies/extensor/finger.sinew"
failures, check = harness.failures, harness.check


def run(*args):
    return subprocess.run([str(SINEW), "run", str(MODEL), *args], capture_output=True, text=True)


def outputs(case_json):
    out = {}
    for e in case_json["elements"]:
        out["tension:" + e["name"]] = e["tension_N"]
    for n in case_json["nodes"]:
        for a, v in zip("xyz", n["position_mm"]):
            out[f"position:{n['name']}.{a}"] = v
        if n.get("reaction_N"):
            for a, v in zip("xyz", n["reaction_N"]):
                out[f"reaction:{n['name']}.{a}"] = v
    return out


def solved(*extra):
    p = run("--case", "I", "--format", "json", "--tolerance", "1e-11", *extra)
    check(p.returncode == 0, f"run {extra} exited {p.returncode}: {p.stderr[-400:]}")
    return json.loads(p.stdout)["cases"][0]


case = solved("--sensitivities")
rows = case["sensitivities"]
check("sensitivities_note" not in case, f"case I has a note: {case.get('sensitivities_note')}")
check(rows and all({"output", "parameter", "unit", "derivative", "elasticity"} <= r.keys()
                   for r in rows), "every row has output, parameter, unit, derivative, elasticity")
params = {r["parameter"] for r in rows}
for p in ("force:EC", "force:DI", "phi_F", "t_C", "shift_F"):
    check(p in params, f"parameter {p} listed")
check(any(p.startswith("modulus:") for p in params), "moduli listed")

largest = {}
for r in rows:
    largest[r["output"]] = max(largest.get(r["output"], 0), abs(r["derivative"] or 0))

# Params in internal units (rad, mm, a fraction): --set in the same units.
UNITS = {"rad": "rad", "mm": "mm", "": ""}
for name in ("phi_F", "t_C", "shift_F", "t_H"):
    mine = [r for r in rows if r["parameter"] == name]
    value, unit = mine[0]["parameter_value"], mine[0]["unit"].split("/")[-1]
    unit = unit if unit in ("rad", "mm") else ""
    h = 1e-4 * max(abs(value), 1.0 if unit == "mm" else 0.1)
    plus = outputs(solved("--set", f"{name}={value + h:.17g}{' ' + unit if unit else ''}"))
    minus = outputs(solved("--set", f"{name}={value - h:.17g}{' ' + unit if unit else ''}"))
    bad = 0
    for r in mine:
        fd = (plus[r["output"]] - minus[r["output"]]) / (2 * h)
        tol = 1e-6 * max(abs(r["derivative"]), largest[r["output"]]) + 1e-9
        if abs(r["derivative"] - fd) > tol:
            bad += 1
            if bad <= 3:
                failures.append(f"{r['output']} / {name}: {r['derivative']} against {fd}")
    check(bad == 0, f"{name}: {bad} of {len(mine)} derivatives off the re-solves")

table = run("--case", "I", "--sensitivities")
check(table.returncode == 0 and "sensitivities (the parameters that move each output most)"
      in table.stdout and "elasticity" in table.stdout, "the table has the ranked section")

relax = run("--sensitivities", "--solver", "relax")
check(relax.returncode == 2 and "--sensitivities needs newton" in relax.stderr,
      f"relax refused with exit 2 (got {relax.returncode})")

two = json.loads(run("--case", "II", "--format", "json", "--sensitivities").stdout)["cases"][0]
check(two["sensitivities"] == [] and "carry no force" in two.get("sensitivities_note", ""),
      "case II (unloaded nodes): a note, no rows")

# exact zeros times negative values (v_cable's grounded A at x = -30 mm) print as 0, not -0
cable = subprocess.run([str(SINEW), "run", str(ROOT / "examples/legacy/v_cable.sinew"),
                        "--sensitivities"], capture_output=True, text=True)
check(cable.returncode == 0 and "position:A.x" in cable.stdout, "v_cable sensitivities table")
check(not any(cell == "-0" for cell in cable.stdout.split()), "a -0 in the sensitivities table")

sys.exit(harness.report())
