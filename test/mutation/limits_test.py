#!/usr/bin/env python3
"""The blow-ups of issue 14, generated here (no giant files in git), each through `sinew check`
under a time and a memory limit: every one must end at once in a diagnostic with its code
(and, for a statement, a caret), never in E0009, a signal, or minutes of work.

  limits_test.py SINEW WORK [--asan]

| input | expected |
|---|---|
| a submodel tree 20 levels deep, each level instantiating the next twice (2^20 leaves) | E0320 memory limit, with the instance chain |
| 2,000 mirrors of mirrors | E0320 at the 65th |
| a line of 100,000 `}` | one E0100 |
| a chain of 3,000 files, each importing the next | E0320 at the 65th |
| a 2 GB file (sparse) | E0004 from its size, without reading it |
"""
import json
import os
import pathlib
import resource
import shutil
import subprocess
import sys
import time

SINEW, WORK = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
ASAN = '--asan' in sys.argv[3:]
failures = []


def tree(folder, depth=20):
    lines = [f'submodel S{d}(A) {{\n  x = S{d + 1} A\n  y = S{d + 1} A\n}}' for d in range(depth)]
    lines.append(f'submodel S{depth}(A) {{\n  K = JOINT 1 2 3 1\n  T = TENDON A K 5 1e9 0.5\n}}')
    lines.append('G = JOINT 0 0 0 1 /GROUNDED\nroot = S0 G\n')
    (folder / 'm.sinew').write_text('\n'.join(lines))


def mirrors(folder, count=2000):
    lines = ['P = JOINT 0 0 0 1 /GROUNDED',
             'submodel Side(A) {\n  K = JOINT 20 8 5 0.5\n  T = TENDON A K 21 1e9 0.5\n}',
             'm0 = Side P']
    lines += [f'm{i} = MIRROR m{i - 1} normal=(0, 0, 1)' for i in range(1, count + 1)]
    (folder / 'm.sinew').write_text('\n'.join(lines) + '\n')


def closers(folder):
    (folder / 'm.sinew').write_text('}' * 100000 + '\n')


def imports(folder, count=3000):
    for i in range(count):
        head = f'import "f{i + 1}.sinew"\n' if i + 1 < count else ''
        (folder / f'f{i}.sinew').write_text(head + f'J{i} = JOINT {i} 0 0 1 /GROUNDED\n')
    (folder / 'f0.sinew').rename(folder / 'm.sinew')


def big(folder):
    with open(folder / 'm.sinew', 'wb') as f:
        f.truncate(2 << 30)  # sparse: no disk used


# name, make, code, words in a message, seconds allowed (ci), in the ASan build too
CASES = [
    ('submodel tree 2^20', tree, 'E0320', 'MiB of entities', 120, False),
    ('2,000 mirrors of mirrors', mirrors, 'E0320', 'mirrors of mirrors', 10, True),
    ('100,000 `}` on a line', closers, 'E0100', 'unexpected `}`', 10, True),
    ('3,000-file import chain', imports, 'E0320', 'imports are nested', 10, True),
    ('a 2 GB file', big, 'E0004', 'larger than', 5, True),
]


def limits():
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    if not ASAN:
        resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))


def run_case(name, make, code, words, seconds, in_asan):
    if ASAN and not in_asan:
        print(f'skip {name}: too slow under ASan')
        return
    folder = WORK / name.replace(' ', '_').replace('`', '').replace(',', '')
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    make(folder)
    limit = seconds * (10 if ASAN else 1)
    began = time.monotonic()
    try:
        p = subprocess.run([str(SINEW), 'check', 'm.sinew', '--diagnostics-format', 'json'],
                           cwd=folder, capture_output=True, timeout=limit, preexec_fn=limits)
    except subprocess.TimeoutExpired:
        failures.append(f'{name}: no answer in {limit} s')
        return
    secs = time.monotonic() - began
    err = p.stderr.decode('utf-8', 'replace')
    print(f'{name}: exit {p.returncode} in {secs:.2f} s')
    try:
        diags = json.loads(err)['diagnostics']
    except (ValueError, KeyError) as e:
        failures.append(f'{name}: exit {p.returncode}, diagnostics not JSON ({e}): {err[:300]}')
        return
    codes = [d['code'] for d in diags]
    hit = [d for d in diags if d['code'] == code and words in d['message']]
    if p.returncode not in (1, 2) or 'E0009' in codes or not hit:
        failures.append(f'{name}: exit {p.returncode}, codes {codes[:5]}, wanted {code} "{words}"')
    elif code != 'E0004' and not hit[0]['spans']:
        failures.append(f'{name}: {code} has no location')
    elif len(diags) > 3:
        failures.append(f'{name}: {len(diags)} diagnostics, wanted one or two')
    if name.startswith('submodel') and hit and 'in instance `root.' not in json.dumps(hit[0]):
        failures.append(f'{name}: the instance chain is not in the notes')
    shutil.rmtree(folder, ignore_errors=True)


for case in CASES:
    run_case(*case)
for f in failures:
    print('FAIL', f)
sys.exit(1 if failures else 0)
