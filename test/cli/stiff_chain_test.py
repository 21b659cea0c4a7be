#!/usr/bin/env python3
"""Straight series chains with one near-rigid element, loaded along the chain (`sinew run`).

  stiff_chain_test.py SINEW ROOT WORK [COUNT]

The statics are trivial: every element carries the load, the ground reaction is its opposite.
A seeded family of COUNT (100) chains of 3-5 elements (tendons of 1e5-1e10 Pa and bones, one
element of 1e18-1e27 Pa, loads 0.1-100 N along the chain), and the reviewer's models in
stiff_chain/: each must either say it did not converge (exit 3, S7001) or give every tension
within 1e-6 of the load and a ground reaction balancing it. A wrong answer printed as
converged (exit 0) is what this catches: the residual was the size of the load, accepted as
"within the rounding floor" (docs/physics.md, "What converged means").
"""
import json
import math
import random
import sys

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
COUNT = int(sys.argv[4]) if len(sys.argv) > 4 else 100
FIXED = ROOT / "test/cli/stiff_chain"
check = harness.check
REL = 1e-6


def chain(rng):
    """One chain: (model text, load magnitude N)."""
    n = rng.randint(3, 5)
    moduli = [10 ** rng.uniform(5, 10) for _ in range(n)]
    kinds = ["TENDON"] * n
    stiff = rng.randrange(n)
    moduli[stiff] = 10 ** rng.uniform(18, 27)
    if rng.random() < 0.5:
        kinds[stiff] = "BONE"
    lengths = [rng.uniform(5, 50) for _ in range(n)]
    load = 10 ** rng.uniform(-1, 2)
    angle = rng.uniform(0, 2 * math.pi)
    d = (math.cos(angle), math.sin(angle))
    lines = ["N0 = JOINT 0 0 0 1 /GROUNDED"]
    x = 0.0
    for i in range(n):
        x += lengths[i]
        lines.append(f"N{i + 1} = JOINT ({x * d[0]!r}, {x * d[1]!r}, 0) mm 1 mm")
    for i in range(n):
        lines.append(f"S{i} = {kinds[i]} N{i} N{i + 1} {lengths[i]!r} mm {moduli[i]!r} Pa 0.5 mm")
    lines.append(f"case c {{ load N{n} ({load * d[0]!r}, {load * d[1]!r}, 0) N }}")
    return "\n".join(lines) + "\n", load


def load_of(text):
    """The load's magnitude (N) of a fixed model (its one `load` line)."""
    case = next(line for line in text.splitlines() if line.startswith("case"))
    inner = case[case.index("load"):].split("(", 1)[1].split(")", 1)[0]
    return math.sqrt(sum(float(v) ** 2 for v in inner.split(",")))


def verify(path, load):
    """Exit 3 with S7001, or exit 0 with the series statics. Returns whether it converged."""
    p = harness.sinew("run", path, "--format", "json", "--diagnostics-format", "json")
    name = path.name
    if p.returncode == 3:
        codes = [d["code"] for d in json.loads(p.stderr)["diagnostics"]]
        check("S7001" in codes, f"{name}: exit 3 without S7001: {codes}")
        return False
    if not check(p.returncode == 0, f"{name}: exit {p.returncode}: {p.stderr[-400:]}"):
        return False
    case = json.loads(p.stdout)["cases"][0]
    tensions = [e["tension_N"] for e in case["elements"]]
    worst = max(abs(t - load) for t in tensions)
    check(worst <= REL * load,
          f"{name}: converged by {case['strategy']} (residual {case['residual_N']:.3g} N) with "
          f"tensions {tensions}, load {load!r} N")
    reaction = next(n["reaction_N"] for n in case["nodes"] if n["name"] == "N0")
    check(abs(math.hypot(*reaction) - load) <= REL * load,
          f"{name}: ground reaction {reaction} does not balance the load {load!r} N")
    return True


def test_fixed_cases():
    # The reviewer's four: the rigid limit of a series chain is trivial, so these are solved.
    for path in sorted(FIXED.glob("*.sinew")):
        check(verify(path, load_of(path.read_text())), f"{path.name}: not solved")


def test_family():
    rng = random.Random(20261218)
    solved = 0
    for k in range(COUNT):
        text, load = chain(rng)
        path = WORK / f"chain_{k}.sinew"
        path.write_text(text)
        solved += verify(path, load)
    print(f"{solved} of {COUNT} chains solved, the others reported not converged")


sys.exit(harness.main(globals()))
