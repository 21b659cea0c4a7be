#!/usr/bin/env python3
"""Mutation test of the sinew binary (issue 14): seeded mutants of every example and golden,
each through `sinew check` and (when it checks clean) `sinew run --format json`, under a time
and a memory limit. Exits 1 when any mutant ends in a signal, a sanitizer report, an internal
error (E0009), a time-out, an exit code that docs/cli.md does not allow, invalid JSON, a
non-finite number in a converged result, or an error without a code and a location.

  run_mutants.py --binary build/ci/bin/sinew --root . --seed 1 --count 400 --jobs 2
  run_mutants.py ... --only 1234 --keep /tmp/m   # re-make one mutant (and keep it)

docs/robustness.md has the campaigns run so far and how to run a long one.
"""
import argparse
import collections
import concurrent.futures as futures
import json
import math
import os
import pathlib
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import mutate  # noqa: E402

CHECK_CODES = {0, 1, 2}
RUN_CODES = {0, 1, 2, 3}
# E0009 as a diagnostic's code (text or JSON), not quoted in a source line.
INTERNAL = re.compile(r'error\[E0009\]|"code": ?"E0009"')
SANITIZER = ('ERROR: AddressSanitizer', 'ERROR: LeakSanitizer', 'runtime error:',
             'ERROR: UndefinedBehaviorSanitizer')


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument('--binary', required=True, help='the sinew executable')
    p.add_argument('--root', default='.', help='source root (examples/, test/golden/)')
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--count', type=int, default=400, help='mutants to run')
    p.add_argument('--start', type=int, default=0, help='number of the first mutant')
    p.add_argument('--only', type=int, help='run this one mutant')
    p.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    p.add_argument('--timeout', type=float, default=20.0, help='seconds per command')
    p.add_argument('--mem-mb', type=int, default=2048, help='address-space limit (not with --asan)')
    p.add_argument('--max-iterations', type=int, default=2000, help='solver iteration cap')
    p.add_argument('--asan', action='store_true', help='the binary is a sanitizer build')
    p.add_argument('--keep', help='folder for failing mutants (and --only\'s mutant)')
    p.add_argument('--slow', type=float, default=5.0, help='report commands slower than this')
    return p.parse_args(argv)


def sources(root):
    files = sorted(pathlib.Path(root).glob('examples/**/*.sinew'))
    files += sorted(pathlib.Path(root).glob('studies/**/*.sinew'))
    files += sorted(pathlib.Path(root).glob('test/golden/**/*.sinew'))
    return [(str(f.relative_to(root)), f.read_bytes()) for f in files]


def limits(mem_mb):
    def apply():
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if mem_mb:
            resource.setrlimit(resource.RLIMIT_AS, (mem_mb << 20, mem_mb << 20))
    return apply


def child_env(asan):
    env = dict(os.environ)
    if asan:  # a sanitizer report must not look like exit 1 (compile errors)
        env['ASAN_OPTIONS'] = env.get('ASAN_OPTIONS', 'detect_leaks=1') + ':exitcode=86'
        env['UBSAN_OPTIONS'] = env.get('UBSAN_OPTIONS', '') + ':halt_on_error=1:exitcode=87'
    return env


def execute(args, cmd, cwd):
    """(returncode or 'timeout', stdout, stderr, seconds)."""
    began = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, start_new_session=True,
                            preexec_fn=limits(0 if args.asan else args.mem_mb),
                            env=child_env(args.asan))
    try:
        out, err = proc.communicate(timeout=args.timeout)
        rc = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        rc = 'timeout'
    return rc, out.decode('utf-8', 'replace'), err.decode('utf-8', 'replace'), \
        time.monotonic() - began


def finite_json(text):
    """The document, or raises ValueError for invalid JSON or a non-finite number."""
    def number(s):
        x = float(s)
        if not math.isfinite(x):
            raise ValueError(f'non-finite number {s}')
        return x

    def constant(s):
        raise ValueError(f'non-finite number {s}')
    return json.loads(text, parse_float=number, parse_constant=constant)


def exit_problem(rc, err, allowed):
    if rc == 'timeout':
        return 'timeout', 'no answer within the time limit'
    if any(s in err for s in SANITIZER) or rc in (86, 87):
        return 'sanitizer', 'a sanitizer report'
    if rc < 0 or rc >= 128:
        return 'signal', f'killed by signal {-rc if rc < 0 else rc - 128}'
    if INTERNAL.search(err):
        return 'internal', 'an internal error (E0009)'
    if rc not in allowed:
        return 'exit', f'exit code {rc} is not one of {sorted(allowed)}'
    return None


def diagnostics_problem(rc, err):
    """What is wrong with `check --diagnostics-format json`'s stderr, or None."""
    try:
        doc = finite_json(err)
    except ValueError as e:
        return 'json', f'diagnostics are not valid JSON: {e}'
    errors = [d for d in doc.get('diagnostics', []) if d.get('level') == 'error']
    if rc == 1 and not errors:
        return 'nodiag', 'exit 1 without an error diagnostic'
    for d in errors:
        if not d.get('code'):
            return 'nodiag', f'an error without a code: {d.get("message")}'
        if rc == 1 and not d.get('spans'):
            return 'nolocation', f'{d["code"]} has no location: {d.get("message")}'
    return None


def result_problem(out):
    """What is wrong with `run --format json`'s stdout, or None."""
    try:
        doc = finite_json(out)
    except ValueError as e:
        if 'non-finite' in str(e):
            return 'nonfinite', str(e)
        return 'json', f'the result is not valid JSON: {e}'
    for case in doc.get('cases', []):
        if not case.get('converged'):
            continue
        for e in case.get('elements', []):
            for key in ('tension_N', 'length_mm', 'rest_length_mm'):
                if not isinstance(e.get(key), (int, float)):
                    return 'nonfinite', f'converged case {case["name"]}: {e["name"]} {key} is {e.get(key)}'
    return None


def check_mutant(args, work, index, source):
    """A list of (kind, reason, command, seconds) problems and the slowest command's time."""
    problems, slowest, outcome = [], 0.0, []
    model = work / pathlib.Path(source).name
    check = [args.binary, 'check', model.name, '--color=never', '--diagnostics-format', 'json']
    rc, out, err, secs = execute(args, check, work)
    slowest = max(slowest, secs)
    outcome.append(f'check {rc}')
    bad = exit_problem(rc, err, CHECK_CODES) or diagnostics_problem(rc, err)
    if bad:
        return [(*bad, check, secs)], slowest, outcome
    if rc != 0:
        return [], slowest, outcome
    solver = 'relax' if index % 3 == 2 else 'newton'
    run = [args.binary, 'run', model.name, '--color=never', '--format', 'json', '--solver',
           solver, '--max-iterations', str(args.max_iterations)]
    rc, out, err, secs = execute(args, run, work)
    slowest = max(slowest, secs)
    outcome.append(f'run {rc}')
    bad = exit_problem(rc, err, RUN_CODES)
    if not bad and rc in (0, 3):
        bad = result_problem(out)
    if bad:
        problems.append((*bad, run, secs))
    return problems, slowest, outcome


def one(args, corpus, scratch, index):
    source, names, text = mutate.mutant(corpus, args.seed, index)
    work = pathlib.Path(tempfile.mkdtemp(prefix=f'm{index}-', dir=scratch))
    (work / pathlib.Path(source).name).write_bytes(text)
    problems, slowest, outcome = check_mutant(args, work, index, source)
    if (problems or args.only is not None) and args.keep:
        keep(args, index, source, names, text, problems)
    shutil.rmtree(work, ignore_errors=True)
    return index, source, names, problems, slowest, len(text), outcome


def keep(args, index, source, names, text, problems):
    folder = pathlib.Path(args.keep)
    folder.mkdir(parents=True, exist_ok=True)
    kind = problems[0][0] if problems else 'ok'
    stem = f'seed{args.seed}-{index}-{kind}'
    (folder / f'{stem}.sinew').write_bytes(text)
    lines = [f'mutant {index} of seed {args.seed}: {pathlib.Path(source)} via {", ".join(names)}']
    for kind, reason, cmd, secs in problems:
        lines.append(f'{kind}: {reason} ({secs:.1f} s): {" ".join(map(str, cmd))}')
    (folder / f'{stem}.txt').write_text('\n'.join(lines) + '\n')


def report(results, began, args):
    kinds, ops, outcomes = collections.Counter(), collections.Counter(), collections.Counter()
    failed = 0
    for index, source, names, problems, slowest, size, outcome in sorted(results):
        outcomes.update(outcome)
        for kind, reason, cmd, secs in problems:
            failed += 1
            kinds[kind] += 1
            ops.update(names)
            print(f'FAIL mutant {index} ({source} via {", ".join(names)}, {size} bytes): '
                  f'{kind}: {reason} [{secs:.1f} s]\n  re-make: {sys.argv[0]} --binary '
                  f'{args.binary} --root {args.root} --seed {args.seed} --only {index} --keep DIR')
        if slowest > args.slow and not problems:
            print(f'slow mutant {index} ({source} via {", ".join(names)}): {slowest:.1f} s')
    elapsed = time.monotonic() - began
    print('exit codes: ' + ', '.join(f'{k}: {v}' for k, v in sorted(outcomes.items())))
    print(f'{len(results)} mutants (seed {args.seed}, from {args.start}) in {elapsed:.1f} s: '
          f'{failed} failures' + (f' {dict(kinds)}; operators {dict(ops)}' if failed else ''))
    return 1 if failed else 0


def main(argv):
    args = parse_args(argv)
    args.binary = str(pathlib.Path(args.binary).resolve())
    corpus = sources(args.root)
    if not corpus:
        sys.exit(f'no .sinew files under {args.root}/examples or {args.root}/test/golden')
    indices = [args.only] if args.only is not None else range(args.start, args.start + args.count)
    began = time.monotonic()
    with tempfile.TemporaryDirectory(prefix='sinew-mutants-') as scratch:
        with futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results = list(pool.map(lambda i: one(args, corpus, scratch, i), indices))
    return report(results, began, args)


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
