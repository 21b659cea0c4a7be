"""What the Python CLI tests share: the checks they collect, how they call the binary, and the
runner that keeps one crashing test from hiding the others.

A test script calls `harness.setup(sys.argv)` (SINEW, ROOT and WORK, resolved; WORK created),
defines `test_*` functions that call `check(cond, what)`, and ends with
`sys.exit(harness.main(globals()))` (or, for a script that runs its steps itself,
`sys.exit(harness.report())`).
"""
import os
import pathlib
import subprocess

failures = []
SINEW = ROOT = WORK = None


def setup(argv, names=("SINEW", "ROOT", "WORK")):
    """Resolve the paths given on the command line (in `names` order) and create WORK."""
    global SINEW, ROOT, WORK
    paths = [pathlib.Path(a).resolve() for a in argv[1:1 + len(names)]]
    if len(paths) != len(names):
        raise SystemExit(f"usage: {argv[0]} {' '.join(names)}")
    found = dict(zip(names, paths))
    SINEW, ROOT, WORK = found.get("SINEW"), found.get("ROOT"), found.get("WORK")
    if WORK:
        WORK.mkdir(parents=True, exist_ok=True)
    return paths


def check(cond, what):
    """Record `what` as a failure when `cond` is false; return `cond` for early returns."""
    if not cond:
        failures.append(what)
    return cond


def sinew(*args, text=True, cwd=None, env=None, stdin=None):
    """Run the binary under test (from ROOT unless `cwd` is given) and capture its output."""
    return subprocess.run([str(SINEW), *map(os.fsdecode, args)], cwd=cwd or ROOT,
                          capture_output=True, text=text, input=stdin,
                          env=dict(os.environ, **env) if env else None)


def main(scope, shown=40):
    """Run every `test_*` function of `scope` in order, print one line each, then the failures;
    the exit status (0 when none failed)."""
    for name, test in [(k, v) for k, v in scope.items() if k.startswith("test_")]:
        before = len(failures)
        try:
            test()
        except Exception as e:  # a crash in one test must not hide the others
            failures.append(f"{name}: {type(e).__name__}: {e}")
        print(f"{'FAIL' if len(failures) > before else 'ok  '} {name}")
    return report(shown)


def report(shown=40):
    """Print the first `shown` failures and their count; the exit status."""
    for f in failures[:shown]:
        print("FAIL:", f)
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0
