#!/usr/bin/env python3
"""The elaboration memory limit (CompileOptions::memory_limit) against the real peak RSS of
`sinew check`, for three families of generated models: wide loops, deep submodel trees,
mirrors of mirrors. Each family runs at a size under the limit and at one far past it.

  memory_test.py SINEW WORK [--asan]   (--asan: skipped, shadow memory is not the model's)

Prints a table (family, size, outcome, peak RSS in MiB, peak / limit) and fails when
- a model under the limit stops with E0320, or peaks above the limit;
- a model past the limit does not stop with E0320 (code, location, the instance chain for a
  tree), or its peak RSS is not within 25 % of the limit (what was charged when it stopped).
Memory, not time, is asserted: the seconds are printed for the record only.
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

SINEW, WORK = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
LIMIT_MIB = 512  # the default CompileOptions::memory_limit (frontend/compile.hpp)
TOLERANCE = 0.25
if '--asan' in sys.argv[3:]:
    print('skip: peak RSS under ASan is mostly shadow memory')
    sys.exit(0)


def loop(n):
    """n joints and n tendons from one loop (2n statements)."""
    return ('G = JOINT 0 0 0 1 /GROUNDED\n'
            f'for i in 1..{n} {{\n  J[i] = JOINT i 0 0 1\n  T[i] = TENDON G J[i] 10 1e9 0.5\n}}\n')


def tree(depth):
    """S0 instantiates S1 twice, ..., S<depth> holds a joint and a tendon: 2^depth leaves."""
    lines = [f'submodel S{d}(A) {{\n  x = S{d + 1} A\n  y = S{d + 1} A\n}}' for d in range(depth)]
    lines.append(f'submodel S{depth}(A) {{\n  K = JOINT 1 2 3 1\n  T = TENDON A K 5 1e9 0.5\n}}')
    return '\n'.join(lines) + '\nG = JOINT 0 0 0 1 /GROUNDED\nroot = S0 G\n'


def mirrors(width):
    """A submodel of `width` joints and tendons, mirrored 60 times, each image of the last."""
    s = ('P = JOINT 0 0 0 1 /GROUNDED\nsubmodel Side(A) {\n'
         f'  for i in 1..{width} {{\n    K[i] = JOINT 20 8 i 0.5\n'
         '    T[i] = TENDON A K[i] 21 1e9 0.5\n  }\n}\nm0 = Side P\n')
    return s + ''.join(f'm{i} = MIRROR m{i - 1} normal=(0, 0, 1)\n' for i in range(1, 61))


# family, make, a size under the limit (small: `check` also lints it, which takes more than
# elaboration), a size past it
CASES = [
    ('wide loop', loop, 10_000, 4_000_000),
    ('submodel tree', tree, 12, 20),
    ('mirrors of mirrors', mirrors, 100, 60_000),
]


def run(family, make, size):
    folder = WORK / family.replace(' ', '_')
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    (folder / 'm.sinew').write_text(make(size))
    began = time.monotonic()
    # GNU time reports the peak RSS of the child alone (%M, KiB) on the last line of stderr.
    p = subprocess.run(['/usr/bin/time', '-f', '%M', str(SINEW), 'check', 'm.sinew',
                        '--diagnostics-format', 'json'],
                       cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    lines = p.stderr.decode('utf-8', 'replace').rstrip('\n').split('\n')
    # (preceded by "Command exited with non-zero status N" when it fails)
    body = [l for l in lines[:-1] if not l.startswith('Command exited with non-zero status')]
    err, peak_mib = '\n'.join(body), int(lines[-1]) / 1024
    secs = time.monotonic() - began
    shutil.rmtree(folder, ignore_errors=True)
    try:
        diags = json.loads(err)['diagnostics'] if err.strip() else []
    except (ValueError, KeyError):
        diags = [{'code': 'unparsed', 'message': err[:300], 'spans': []}]
    return p.returncode, diags, peak_mib, secs


def check(family, make, size, past):
    code, diags, peak, secs = run(family, make, size)
    stops = [d for d in diags if d['code'] == 'E0320' and 'MiB of entities' in d['message']]
    outcome = 'E0320' if stops else f'exit {code}'
    print(f'| {family} | {size} | {outcome} | {peak:.0f} | {peak / LIMIT_MIB:.2f} | {secs:.1f} |')
    fails = []
    if past:
        if not stops:
            fails.append(f'wanted E0320, got exit {code}, codes {[d["code"] for d in diags][:5]}')
        elif not stops[0]['spans']:
            fails.append('E0320 without a location')
        elif make is tree and 'in instance `root.' not in json.dumps(stops[0]):
            fails.append('E0320 without the instance chain')
        if abs(peak / LIMIT_MIB - 1) > TOLERANCE:
            fails.append(f'peak {peak:.0f} MiB is not within 25 % of the {LIMIT_MIB} MiB charged')
    else:
        if stops or code != 0:
            fails.append(f'wanted a clean check, got exit {code}, {outcome}')
        if peak > LIMIT_MIB:
            fails.append(f'peak {peak:.0f} MiB above the {LIMIT_MIB} MiB limit')
    return [f'{family} at {size}: {f}' for f in fails]


print(f'limit {LIMIT_MIB} MiB\n\n| family | size | outcome | peak RSS (MiB) | peak / limit | s |')
print('|---|---|---|---|---|---|')
failures = []
for family, make, under, over in CASES:
    failures += check(family, make, under, past=False)
    failures += check(family, make, over, past=True)
for f in failures:
    print('FAIL', f)
sys.exit(1 if failures else 0)
