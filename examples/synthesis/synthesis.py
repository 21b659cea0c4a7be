#!/usr/bin/env python3
"""Computational synthesis of an extensor-like tendon network (issue 20, docs/python.md).

The founding paper's motivating use of an API: a program that describes and solves models
automatically. This one generates candidate topologies of a small extensor-like hood (which
bands exist between a fixed set of nodes), gives each candidate's node placements as
continuous parameters, solves every candidate with a kept sinew.Solver over three load
cases, fits the placements, and ranks the candidates against a target tension table.

The network (mm, N; x distal, y radial, one plane): three force-source muscles pull on the
hood, EC from proximal on the midline at A, the radial and ulnar interossei DI and PI at the
lateral nodes G and I. The central slip CD runs from C to its insertion D, the terminal
tendon EH from E to H, and the lateral bands GE and IE join at E. Which of these optional
bands exist is the topology:

  central   AC            A to C along the midline
  oblique   AG, AI        A out to the lateral nodes
  medial    GC, IC        the lateral nodes in to the central slip
  triangular GI           between the lateral nodes, distal of A

Every strand rests unstressed at the start geometry, so placing a node is setting the rest
lengths of its strands: the placements xC (C's position along the midline) and yG (the
lateral nodes' distance from it) go to the kept solver as rest_lengths, warm-started, with no
recompile. The cases are the paper's: I (EC = DI = PI = 25 N), II (EC = 0), III (DI = PI = 0).

The target table is, by default, what one hidden candidate gives rounded to 0.1 N (as the
paper's tables are), so the ranking can be checked: the hidden topology and placement should
come first. --target FILE reads a CSV instead (case,element,tension_N; missing bands: 0 N).

  PYTHONPATH=build/ci/python python3 examples/synthesis/synthesis.py
"""

import argparse
import csv
import itertools
import math
import os
import sys
import time

import sinew

# ---- the hood ----------------------------------------------------------------------------

GROUNDED = {"EC0": (-40.0, 0.0, 0.0), "DI0": (-25.0, 14.0, 0.0), "PI0": (-25.0, -14.0, 0.0),
            "D": (32.0, 0.0, 0.0), "H": (60.0, 0.0, 0.0)}
MUSCLES = {"EC": ("EC0", "A"), "DI": ("DI0", "G"), "PI": ("PI0", "I")}
CORE = {"CD": ("C", "D"), "EH": ("E", "H"), "GE": ("G", "E"), "IE": ("I", "E")}
OPTIONAL = {"central": {"AC": ("A", "C")},
            "oblique": {"AG": ("A", "G"), "AI": ("A", "I")},
            "medial": {"GC": ("G", "C"), "IC": ("I", "C")},
            "triangular": {"GI": ("G", "I")}}
CASES = {"I": {"EC": 25.0, "DI": 25.0, "PI": 25.0},
         "II": {"EC": 0.0, "DI": 25.0, "PI": 25.0},
         "III": {"EC": 25.0, "DI": 0.0, "PI": 0.0}}
E_STRING, R_STRING = 1000.0, 0.5  # N/mm^2 (1 GPa), mm: EA = 785 N, as the extensor's strings
BOUNDS = {"xC": (12.0, 26.0), "yG": (4.0, 12.0)}  # mm
TIE = 0.005  # N: fits closer than this are equal, and the simpler topology ranks first
HIDDEN = (("central", "medial"), {"xC": 17.0, "yG": 9.0})


def free_positions(place):
    """The free nodes' start positions (mm) for placements {"xC": mm, "yG": mm}."""
    return {"A": (0.0, 0.0, 0.0), "C": (place["xC"], 0.0, 0.0), "E": (46.0, 0.0, 0.0),
            "G": (8.0, place["yG"], 0.0), "I": (8.0, -place["yG"], 0.0)}


def bands(topology):
    """Every band of a topology (a tuple of OPTIONAL group names): name -> (a, b)."""
    out = dict(CORE)
    for group in topology:
        out.update(OPTIONAL[group])
    return out


def build(topology, place):
    """The candidate as a model, through sinew.Builder."""
    b = sinew.Builder()
    for name, p in GROUNDED.items():
        b.node(name, p, "grounded")
    for name, p in free_positions(place).items():
        b.node(name, p)
    for name, (origin, insertion) in MUSCLES.items():
        b.muscle(name, origin, insertion, CASES["I"][name])
    for name, (a, c) in bands(topology).items():
        b.strand(name, [a, c], 0, E_STRING, R_STRING)  # rest length 0: its start length
    return b.build()


def rest_lengths(topology, place):
    """Each band unstressed at the start geometry of `place`: name -> mm."""
    pos = dict(GROUNDED, **free_positions(place))
    return {name: math.dist(pos[a], pos[c]) for name, (a, c) in bands(topology).items()}


# ---- evaluating and fitting a candidate -----------------------------------------------------

class Candidate:
    """One topology, compiled once, solved by one kept Solver for every placement and case."""

    def __init__(self, topology):
        self.topology = topology
        self.name = "+".join(topology) if topology else "(core only)"
        self.model = build(topology, mid_placement())
        self.solver = self.model.solver()
        self.solves = 0
        self.failed = 0
        self.why = ""

    def tensions(self, place):
        """{case: {element: N}} at placement `place`, or None when a case does not solve."""
        rests = rest_lengths(self.topology, place)
        out = {}
        for case, forces in CASES.items():
            r = self.solver.solve(forces=forces, rest_lengths=rests)
            self.solves += 1
            if not r.converged:
                self.failed += 1
                self.why = "%s at %s in case %s" % (r.report.status, r.report.worst_node, case)
                return None
            out[case] = r.tensions
        return out

    def error(self, place, target):
        """RMS difference from the target table, N (inf when a case does not solve)."""
        got = self.tensions(place)
        if got is None:
            return math.inf
        sq = [(got[case].get(element, 0.0) - want) ** 2
              for (case, element), want in target.items()]
        return math.sqrt(sum(sq) / len(sq))

    def fit(self, target, grid):
        """The best placement: a grid over BOUNDS, then Nelder-Mead from the grid's best.
        A topology that does not hold at the middle placement (a mechanism: some node is
        pulled with nothing to hold it) is not fitted; placements cannot change that."""
        if self.tensions(mid_placement()) is None:
            return math.inf, mid_placement()
        keys = list(BOUNDS)
        axes = [[lo + (hi - lo) * i / (grid - 1) for i in range(grid)]
                for lo, hi in BOUNDS.values()]

        def f(x):
            place = {k: min(hi, max(lo, v)) for k, (lo, hi), v in zip(keys, BOUNDS.values(), x)}
            return self.error(place, target)

        start = min(itertools.product(*axes), key=f)
        steps = [(hi - lo) / (grid - 1) / 2 for lo, hi in BOUNDS.values()]
        x = nelder_mead(f, list(start), steps)
        place = {k: min(hi, max(lo, v)) for k, (lo, hi), v in zip(keys, BOUNDS.values(), x)}
        return self.error(place, target), place


def nelder_mead(f, x0, steps, tolerance=1e-3, max_iterations=300):
    """Minimises f from x0 (a list), the first simplex spanning `steps`; a textbook
    Nelder-Mead, stopping when the simplex is smaller than `tolerance` in every coordinate."""
    n = len(x0)
    simplex = [list(x0)] + [[x0[j] + (steps[j] if j == i else 0) for j in range(n)]
                            for i in range(n)]
    values = [f(x) for x in simplex]
    for _ in range(max_iterations):
        order = sorted(range(n + 1), key=lambda i: values[i])
        simplex = [simplex[i] for i in order]
        values = [values[i] for i in order]
        if all(max(abs(p[j] - simplex[0][j]) for p in simplex) < tolerance for j in range(n)):
            break
        centroid = [sum(p[j] for p in simplex[:-1]) / n for j in range(n)]
        worst = simplex[-1]

        def towards(t):
            return [c + t * (w - c) for c, w in zip(centroid, worst)]

        reflected = towards(-1)
        fr = f(reflected)
        if fr < values[0]:
            expanded = towards(-2)
            fe = f(expanded)
            simplex[-1], values[-1] = (expanded, fe) if fe < fr else (reflected, fr)
        elif fr < values[-2]:
            simplex[-1], values[-1] = reflected, fr
        else:
            contracted = towards(0.5)
            fc = f(contracted)
            if fc < values[-1]:
                simplex[-1], values[-1] = contracted, fc
            else:  # shrink towards the best
                best = simplex[0]
                simplex = [best] + [[b + 0.5 * (p[j] - b) for j, b in enumerate(best)]
                                    for p in simplex[1:]]
                values = [values[0]] + [f(p) for p in simplex[1:]]
    return simplex[0]


def mid_placement():
    return {k: (lo + hi) / 2 for k, (lo, hi) in BOUNDS.items()}


def topologies():
    """Every subset of the optional groups."""
    groups = list(OPTIONAL)
    for n in range(len(groups) + 1):
        yield from itertools.combinations(groups, n)


# ---- the target table -------------------------------------------------------------------------

ELEMENTS = ["EC", "AC", "CD", "EH", "GE", "AG", "GC", "GI"]  # one side of the symmetric hood


def hidden_target():
    """The hidden candidate's tensions, rounded to 0.1 N: {(case, element): N}."""
    topology, place = HIDDEN
    cand = Candidate(topology)
    got = cand.tensions(place)
    assert got is not None, "the hidden candidate must solve"
    return {(case, e): round(got[case].get(e, 0.0), 1) for case in CASES for e in ELEMENTS}


def read_target(path):
    with open(path, newline="") as f:
        return {(row["case"], row["element"]): float(row["tension_N"])
                for row in csv.DictReader(f)}


# ---- main ----------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--target", help="CSV case,element,tension_N (default: the hidden candidate)")
    ap.add_argument("--grid", type=int, default=5, help="grid points per placement (>= 2)")
    ap.add_argument("--top", type=int, default=16, help="how many candidates to list")
    args = ap.parse_args(argv)
    if args.grid < 2:
        ap.error("--grid must be 2 or more")

    target = read_target(args.target) if args.target else hidden_target()
    print("sinew %s: %d candidate topologies, placements xC in %s mm, yG in %s mm, "
          "cases %s" % (sinew.__version__, len(list(topologies())), BOUNDS["xC"],
                        BOUNDS["yG"], ", ".join(CASES)))
    print("target: %s" % ("file " + args.target if args.target else
                          "hidden candidate %s at xC=%g, yG=%g mm, rounded to 0.1 N"
                          % ("+".join(HIDDEN[0]), HIDDEN[1]["xC"], HIDDEN[1]["yG"])))

    started = time.perf_counter()
    ranked = []
    solves = failed = 0
    for topology in topologies():
        try:
            cand = Candidate(topology)
        except sinew.CompileError as e:
            print("  %s does not compile:\n%s" % ("+".join(topology), e))
            continue
        err, place = cand.fit(target, args.grid)
        solves += cand.solves
        failed += cand.failed
        ranked.append((err, cand, place))
    elapsed = time.perf_counter() - started
    # Equal fits (RMS within TIE N: e.g. a band that stays slack in every case changes
    # nothing) go to the topology with fewer bands.
    ranked.sort(key=lambda t: (round(t[0] / TIE) if math.isfinite(t[0]) else math.inf,
                               len(bands(t[1].topology)), t[1].name))

    print("\n%4s  %-34s %6s %8s %8s %9s" % ("rank", "topology", "bands", "xC mm", "yG mm",
                                          "RMS N"))
    for i, (err, cand, place) in enumerate(ranked[:args.top], 1):
        if math.isfinite(err):
            print("%4d  %-34s %6d %8.2f %8.2f %9.3f" % (i, cand.name, len(bands(cand.topology)),
                                                       place["xC"], place["yG"], err))
        else:
            print("%4d  %-34s %6d   does not hold: %s" % (i, cand.name,
                                                          len(bands(cand.topology)), cand.why))

    err, best, place = ranked[0]
    got = best.tensions(place)
    print("\nbest: %s at xC=%.2f, yG=%.2f mm (tensions N, target in brackets)"
          % (best.name, place["xC"], place["yG"]))
    elements = sorted({e for (_, e) in target}, key=lambda e: ELEMENTS.index(e)
                      if e in ELEMENTS else len(ELEMENTS))
    print("%-5s" % "case" + "".join("%14s" % e for e in elements))
    for case in CASES:
        cells = []
        for e in elements:
            if (case, e) in target:
                cells.append("%6.1f [%5.1f]" % (got[case].get(e, 0.0), target[(case, e)]))
            else:
                cells.append("%14s" % "-")
        print("%-5s" % case + "".join(cells))
    print("\n%d kept solves (%d did not converge) in %.2f s: %.0f solves/s, one thread"
          % (solves, failed, elapsed, solves / elapsed))
    return ranked


if __name__ == "__main__":
    main()
    sys.exit(0)
