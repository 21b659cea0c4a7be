#!/usr/bin/env python3
"""Independent check of the legacy examples: computes each model's equilibrium with its own
small solver (plain Python, no sinew code) and writes <model>.expected.json.

Mechanics (PHYSICS.md): a link of rest length L0 (mm) and axial stiffness EA = K * pi R^2
(K in Pa -> N/mm^2 by / 1e6) carries T = EA (l - L0) / L0 N; tendons, ligaments, pulleys and
muscles only pull (T = max(0, .)); a legacy MUSCLE is a length actuator whose L is its rest
length. Equilibrium: every free joint's resultant force is zero. Solved by Newton's method on
the residual with a finite-difference Jacobian and step halving, to 1e-10 N.

Run: python3 examples/legacy/compute_expected.py   (rewrites the sidecars beside the models)
"""
import json, math, pathlib, sys


def parse(path):
    joints, links = {}, []
    for raw in path.read_text().splitlines():
        line = raw.split('%', 1)[0].strip()
        if not line:
            continue
        name, rhs = (s.strip() for s in line.split('=', 1))
        words = rhs.split()
        kind = words[0].upper()
        if kind == 'JOINT':
            x, y, z, r = map(float, words[1:5])
            joints[name] = {'pos': [x, y, z], 'grounded': '/GROUNDED' in rhs.upper()}
        else:
            a, b = words[1], words[2]
            L0, K, R = map(float, words[3:6])
            links.append({'name': name, 'kind': kind.lower(), 'a': a, 'b': b, 'L0': L0,
                          'EA': K / 1e6 * math.pi * R * R})
    return joints, links


def tension(link, l):
    t = link['EA'] * (l - link['L0']) / link['L0']
    return t if link['kind'] == 'bone' else max(0.0, t)


def residual(joints, links, free, x):
    pos = {n: j['pos'] for n, j in joints.items()}
    for i, n in enumerate(free):
        pos[n] = x[3 * i:3 * i + 3]
    f = {n: [0.0, 0.0, 0.0] for n in free}
    for link in links:
        pa, pb = pos[link['a']], pos[link['b']]
        d = [pb[k] - pa[k] for k in range(3)]
        l = math.sqrt(sum(v * v for v in d))
        t = tension(link, l)
        for k in range(3):
            if link['a'] in f:
                f[link['a']][k] += t * d[k] / l
            if link['b'] in f:
                f[link['b']][k] -= t * d[k] / l
    return [v for n in free for v in f[n]], pos


def solve_linear(A, b):
    n = len(b)
    M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        M[c], M[p] = M[p], M[c]
        if abs(M[c][c]) < 1e-14:
            raise RuntimeError('singular Jacobian: a mechanism')
        for r in range(n):
            if r != c:
                factor = M[r][c] / M[c][c]
                for k in range(c, n + 1):
                    M[r][k] -= factor * M[c][k]
    return [M[i][n] / M[i][i] for i in range(n)]


def equilibrium(joints, links):
    free = [n for n, j in joints.items() if not j['grounded']]
    x = [v for n in free for v in joints[n]['pos']]
    norm = lambda r: max((abs(v) for v in r), default=0.0)
    for _ in range(200):
        r, _pos = residual(joints, links, free, x)
        if norm(r) < 1e-10:
            break
        h = 1e-7
        J = [[0.0] * len(x) for _ in x]
        for c in range(len(x)):
            xp = x[:]
            xp[c] += h
            rp, _ = residual(joints, links, free, xp)
            for row in range(len(x)):
                J[row][c] = (rp[row] - r[row]) / h
        step = solve_linear(J, [-v for v in r])
        alpha = 1.0
        while alpha > 1e-6:
            xn = [x[i] + alpha * step[i] for i in range(len(x))]
            if norm(residual(joints, links, free, xn)[0]) < norm(r):
                break
            alpha /= 2
        x = xn
    r, pos = residual(joints, links, free, x)
    if norm(r) > 1e-8:
        raise RuntimeError(f'no equilibrium (residual {norm(r)} N)')
    return pos, norm(r)


def main():
    here = pathlib.Path(__file__).resolve().parent
    for model in sorted(here.glob('*.sinew')):
        joints, links = parse(model)
        pos, res = equilibrium(joints, links)
        elements = {}
        for link in links:
            l = math.dist(pos[link['a']], pos[link['b']])
            elements[link['name']] = round(tension(link, l), 4)
        nodes = {n: [round(v, 4) for v in pos[n]] for n, j in joints.items() if not j['grounded']}
        out = {'computed_by': 'examples/legacy/compute_expected.py (independent of sinew)',
               'tolerance_N': 0.25,
               'cases': [{'name': 'default', 'tension_N': elements, 'free_node_position_mm': nodes}]}
        sidecar = model.with_suffix('.expected.json')
        sidecar.write_text(json.dumps(out, indent=2) + '\n')
        print(f'{model.name}: residual {res:.2e} N', json.dumps(elements))


if __name__ == '__main__':
    sys.exit(main())
