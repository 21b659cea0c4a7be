"""Seeded mutators for .sinew models (issue 14).

`mutant(sources, seed, index)` returns one mutant, the same for the same arguments on any
machine: the random generator is seeded from (seed, index), so a single mutant of a campaign
is re-made from its number alone. Each mutant applies 1-3 operators to one source file.
"""
import random
import re

# Tokens: identifiers, numbers (with exponent and unit suffix), strings, then single bytes.
TOKEN = re.compile(rb'"[^"\n]*"|[A-Za-z_][A-Za-z0-9_]*|[0-9][0-9.]*(?:[eE][-+]?[0-9]+)?|\s+|.',
                   re.S)
NUMBER = re.compile(rb'(?<![A-Za-z_0-9.])-?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?')

EXTREMES = [b'1e308', b'-1e308', b'1e309', b'-0', b'-0.0', b'0', b'1e-320', b'4.9e-324',
            b'1e-300', b'99999999999999999999999999', b'-99999999999999999999999999',
            b'9223372036854775807', b'9223372036854775808', b'4294967296', b'2147483648',
            b'1e999', b'0.0000000000000000000001', b'1' + b'0' * 400, b'0x10', b'1e', b'.5',
            b'nan', b'inf', b'-inf', b'1e308*10', b'0/0', b'1/0', b'1..2']
BAD_BYTES = [b'\x00', b'\r', b'\r\n', b'\xff', b'\xfe', b'\xc3', b'\xc3\x28', b'\xe2\x82',
             b'\xed\xa0\x80', b'\xf4\x90\x80\x80', b'\xf0\x9f\x98', b'\xef\xbb\xbf', b'\x1b[31m',
             b'\t', b'\x0b', b'\x0c', b'\x7f', b'\xc0\x80', b'\xe2\x80\xae']
OPENERS = [(b'{', b'}'), (b'(', b')'), (b'[', b']'), (b'if 1 > 0 {\n', b'\n}\n'),
           (b'for i in 1..2 {\n', b'\n}\n'), (b'case Z {\n', b'\n}\n')]


def tokens(text):
    return TOKEN.findall(text)


def flip_bytes(rng, text, sources):
    data = bytearray(text)
    for _ in range(rng.randint(1, 4)):
        if data:
            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
    return bytes(data)


def _edit_token(rng, text, action):
    toks = tokens(text)
    solid = [i for i, t in enumerate(toks) if not t.isspace()]
    if not solid:
        return text
    i = rng.choice(solid)
    if action == 'delete':
        toks[i] = b''
    elif action == 'duplicate':
        toks[i] = toks[i] + rng.choice([b'', b' ']) + toks[i]
    else:  # move it elsewhere
        t, toks[i] = toks[i], b''
        toks.insert(rng.randrange(len(toks) + 1), t)
    return b''.join(toks)


def delete_token(rng, text, sources):
    return _edit_token(rng, text, 'delete')


def duplicate_token(rng, text, sources):
    return _edit_token(rng, text, 'duplicate')


def move_token(rng, text, sources):
    return _edit_token(rng, text, 'move')


def swap_lines(rng, text, sources):
    lines = text.split(b'\n')
    if len(lines) < 2:
        return text
    i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
    lines[i], lines[j] = lines[j], lines[i]
    return b'\n'.join(lines)


def edit_line(rng, text, sources):
    lines = text.split(b'\n')
    i = rng.randrange(len(lines))
    if rng.random() < 0.5:
        del lines[i]
    else:
        lines.insert(i, lines[i] * 1 if rng.random() < 0.7 else lines[i] + b' ' + lines[i])
    return b'\n'.join(lines)


def repeat_line(rng, text, sources):
    """One line many times: duplicate definitions, many strands on one node."""
    lines = text.split(b'\n')
    i = rng.randrange(len(lines))
    lines[i:i + 1] = [lines[i]] * rng.choice([10, 100, 1000, 3000])
    return b'\n'.join(lines)


def extreme_number(rng, text, sources):
    spots = list(NUMBER.finditer(text))
    if not spots:
        return text + b'\n' + rng.choice(EXTREMES)
    m = rng.choice(spots)
    return text[:m.start()] + rng.choice(EXTREMES) + text[m.end():]


def insert_bytes(rng, text, sources):
    at = rng.randrange(len(text) + 1)
    return text[:at] + rng.choice(BAD_BYTES) * rng.choice([1, 1, 2, 100]) + text[at:]


def line_endings(rng, text, sources):
    return text.replace(b'\n', rng.choice([b'\r\n', b'\r', b'\n\r', b'\r\r\n']))


def deep_nesting(rng, text, sources):
    """Brackets or blocks around a random part, 2-100000 deep, balanced or not."""
    opener, closer = rng.choice(OPENERS)
    depth = rng.choice([2, 10, 63, 64, 65, 100, 1000, 100000 if len(opener) == 1 else 3000])
    a, b = sorted((rng.randrange(len(text) + 1), rng.randrange(len(text) + 1)))
    balanced = rng.random() < 0.7
    return text[:a] + opener * depth + text[a:b] + (closer * depth if balanced else b'') + text[b:]


def long_chain(rng, text, sources):
    """A long operator chain, member chain or argument list in place of a number or a name."""
    n = rng.choice([100, 255, 256, 257, 1000, 10000])
    piece = rng.choice([b'1+', b'2*', b'-', b'a.', b'x[1]', b'(1)+', b'1mm+', b'sqrt(', b'A, '])
    chain = piece * n + b'1'
    spots = list(NUMBER.finditer(text))
    if not spots or rng.random() < 0.3:
        return text + b'\nlet zz = ' + chain + b'\n'
    m = rng.choice(spots)
    return text[:m.start()] + chain + text[m.end():]


def splice(rng, text, sources):
    """A line of another model inserted here: mixes constructs (contact=, over(), cases)."""
    other = rng.choice(sources)[1].split(b'\n')
    lines = text.split(b'\n')
    lines.insert(rng.randrange(len(lines) + 1), rng.choice(other))
    return b'\n'.join(lines)


def truncate(rng, text, sources):
    return text[:rng.randrange(len(text) + 1)]


def generated_tree(rng, text, sources):
    """Appends a submodel tree (each level instantiating the next k times) or a mirror chain."""
    depth = rng.choice([3, 8, 12, 20, 70])
    fan = rng.choice([1, 2, 3])
    out = [text]
    if rng.random() < 0.5:
        for d in range(depth):
            inner = ''.join(f'  x{k} = T{d + 1} A\n' for k in range(fan))
            out.append(f'submodel T{d}(A) {{\n{inner}  K = JOINT 1 2 3 1\n}}\n'.encode())
        out.append(f'submodel T{depth}(A) {{\n  K = JOINT 1 2 3 1\n  L = TENDON A K 5 1000 0.5\n'
                   f'}}\nG = JOINT 0 0 0 1 '
                   f'/GROUNDED\nroot = T0 G\n'.encode())
    else:
        out.append(b'Z = JOINT 1 2 3 1\nm0 = MIRROR Z normal=(0, 0, 1)\n')
        for d in range(1, depth * 10):
            out.append(f'm{d} = MIRROR m{d - 1} normal=(1, 0, 0)\n'.encode())
    return b'\n'.join(out)


OPERATORS = [flip_bytes, delete_token, duplicate_token, move_token, swap_lines, edit_line,
             repeat_line, extreme_number, insert_bytes, line_endings, deep_nesting, long_chain,
             splice, truncate, generated_tree]
# Weights: the structural operators most often; the expensive ones (huge files) seldom.
WEIGHTS = [10, 10, 6, 4, 6, 6, 2, 12, 8, 2, 4, 4, 8, 3, 2]


def mutant(sources, seed, index):
    """(source path, operator names, bytes) of mutant `index` of the campaign `seed`."""
    rng = random.Random(f'{seed}:{index}')
    path, text = sources[rng.randrange(len(sources))]
    names = []
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3])):
        op = rng.choices(OPERATORS, WEIGHTS)[0]
        text = op(rng, text, sources)
        names.append(op.__name__)
    return path, names, text
