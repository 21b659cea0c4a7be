#!/usr/bin/env python3
"""Repeated kept solves of the extensor model from Python, against the C++ bench_api.

Each solve changes EC's force (20..30 N, a new value every time) on
studies/extensor/finger.sinew case I and solves through a kept sinew.Solver, warm-started,
as bench/api_bench.cpp's BM_KeptSolver does in C++. Measured, one thread and two threads
(one Solver per thread, one shared Model):

Also reported: CPU time per solve (the threads' CPU time over the solves they did). If it
rises from one thread to two, the threads do extra work for each other (GIL hand-offs, the
lock, the allocator). Waiting is not CPU time: whether the GIL serialises the threads shows
only in solves/s with two free cores.

  keep    solver.solve(forces={"EC": f}, keep=True): the same work as BM_KeptSolver
          (set_force + solve) plus the Python call and the Result object
  fresh   solver.solve(forces={"EC": f}): the default semantics, reset() to the compiled
          case first, then set_force + solve

With --bench-api PATH, BM_KeptSolver is run in the same session, interleaved with the Python
rounds. Reported: the median of --rounds rounds for each, and the ratios (Python / C++, two
threads / one) as medians of the ratios within each round, whose measurements are seconds
apart: on a shared VM the machine's speed drifts more between rounds than within one.

  PYTHONPATH=build/ci/python python3 python/bench_solver.py --bench-api build/ci/bench/bench_api
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def force_at(k):
    return 20 + (k % 1000) * 0.01


def run_python(model, threads, seconds, keep):
    """Total kept solves per second over `threads` threads, each with its own Solver."""
    solvers = [model.solver(case="I") for _ in range(threads)]
    for s in solvers:  # the first (cold) solve and a warm one, outside the timing
        s.solve(forces={"EC": 25.0}, keep=keep)
        s.solve(forces={"EC": 25.5}, keep=keep)
    counts = [0] * threads
    failed = [0] * threads
    cpu = [0.0] * threads
    start_barrier = threading.Barrier(threads + 1)
    stop = time.perf_counter() + 1e9
    stop_box = [stop]

    def work(i):
        s = solvers[i]
        k = 0
        bad = 0
        start_barrier.wait()
        end = stop_box[0]
        cpu0 = time.thread_time()
        while time.perf_counter() < end:
            for _ in range(50):
                r = s.solve(forces={"EC": force_at(k)}, keep=keep)
                bad += not r.converged
                k += 1
        counts[i] = k
        failed[i] = bad
        cpu[i] = time.thread_time() - cpu0

    workers = [threading.Thread(target=work, args=(i,)) for i in range(threads)]
    for w in workers:
        w.start()
    t0 = time.perf_counter()
    stop_box[0] = t0 + seconds
    start_barrier.wait()
    for w in workers:
        w.join()
    elapsed = time.perf_counter() - t0
    if sum(failed):
        print("  warning: %d solves did not converge" % sum(failed), file=sys.stderr)
    return sum(counts) / elapsed, sum(cpu) / sum(counts)


def run_cxx(bench_api, seconds):
    """BM_KeptSolver's (solves/s, CPU s per solve) for 1 and 2 threads, from Google
    Benchmark's JSON (its cpu_time: the CPU time of all threads per iteration of one)."""
    out = subprocess.run(
        [bench_api, "--benchmark_filter=BM_KeptSolver/mechanics:1/", "--benchmark_format=json",
         "--benchmark_min_time=%g" % seconds],
        check=True, capture_output=True, text=True).stdout
    rates = {}
    for b in json.loads(out)["benchmarks"]:
        threads = int(b["threads"])
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
        rate = b.get("items_per_second", b.get("solves/s"))  # solves/s, all threads together
        rates[threads] = (float(rate), float(b["cpu_time"]) * scale)
    return rates


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=os.path.join(ROOT, "studies/extensor/finger.sinew"))
    ap.add_argument("--seconds", type=float, default=1.0, help="per measurement")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--bench-api", help="build/<preset>/bench/bench_api, run interleaved")
    ap.add_argument("--json", help="write the medians here")
    args = ap.parse_args()

    # This script's folder holds the package's sources (python/sinew/, without _sinew):
    # import the built one from PYTHONPATH instead.
    sys.path[:] = [p for p in sys.path if os.path.abspath(p or os.curdir) != HERE]
    import sinew

    model = sinew.compile(args.model)
    print("sinew %s, %s, case I, %d nodes, %d elements; %d cores, load average %.1f"
          % (sinew.__version__, os.path.relpath(args.model, ROOT), len(model.nodes),
             len(model.elements), os.cpu_count(), os.getloadavg()[0]))
    samples = {}

    def add(key, value):
        samples.setdefault(key, []).append(value)

    for rnd in range(args.rounds):
        for threads in (1, 2):
            add(("python keep", threads), run_python(model, threads, args.seconds, True))
            add(("python fresh", threads), run_python(model, threads, args.seconds, False))
        if args.bench_api:
            for threads, sample in run_cxx(args.bench_api, args.seconds).items():
                add(("C++ BM_KeptSolver", threads), sample)
        print("  round %d done (load average %.1f)" % (rnd + 1, os.getloadavg()[0]))

    # The machine's speed drifts (a shared VM): ratios are taken within each round, where the
    # measurements are seconds apart, and their median is reported beside the medians.
    medians = {k: (statistics.median(r for r, _ in v), statistics.median(c for _, c in v))
               for k, v in samples.items()}

    def ratio(a, b):
        if a not in samples or b not in samples:
            return None
        return statistics.median(x[0] / y[0] for x, y in zip(samples[a], samples[b]))

    cxx = "C++ BM_KeptSolver"
    print("\n%-18s %7s %9s %15s %13s %7s %7s %9s" % ("", "threads", "solves/s", "min..max",
                                                    "CPU us/solve", "vs C++", "2T/1T", "2T/1T C++"))
    for name in (cxx, "python keep", "python fresh"):
        for threads in (1, 2):
            key = (name, threads)
            if key not in medians:
                continue
            rate, cpu = medians[key]
            spread = "%.0f..%.0f" % (min(r for r, _ in samples[key]),
                                     max(r for r, _ in samples[key]))
            vs = ratio(key, (cxx, threads)) if name != cxx else None
            scale = ratio(key, (name, 1)) if threads == 2 else None
            scale_cxx = ratio((cxx, 2), (cxx, 1)) if threads == 2 and name != cxx else None
            cell = lambda x, f: f % x if x is not None else ""  # noqa: E731
            print("%-18s %7d %9.0f %15s %13.1f %7s %7s %9s"
                  % (name, threads, rate, spread, cpu * 1e6, cell(vs, "%.2f"),
                     cell(scale, "%.2fx"), cell(scale_cxx, "%.2fx")))
    print("(vs C++, 2T/1T: medians of the ratios within each round)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"%s/%d" % k: {"solves_per_s": v[0], "cpu_s_per_solve": v[1],
                                     "samples": samples[k]}
                       for k, v in medians.items()}, f, indent=2)


if __name__ == "__main__":
    main()
