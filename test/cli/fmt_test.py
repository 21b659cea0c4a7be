#!/usr/bin/env python3
"""`sinew fmt`: one canonical layout, idempotent, and meaning-preserving on every model file.

  fmt_test.py SINEW ROOT WORK [SEEDS [STRIDE]]

SEEDS messy layouts per file (3); every STRIDE-th file only (1: all; the ASan build uses a
subset, each sanitized process being ~10x slower).

Every .sinew under examples/, stdlib/ and test/ is copied to WORK (so relative imports still
resolve) and, for each of several seeded messy layouts of it (extra blanks and tabs, blanks
inside brackets and around `=` and `*`, random indentation, blank-line runs, trailing blanks,
CRLF line ends: changes the grammar reads past), checked that
  - `sinew fmt` of the messy text equals `sinew fmt` of the original (one layout per meaning),
  - formatting the result again changes nothing (`--check` passes),
  - the IR (`sinew ir`) is the same as the original's, or, for a file that does not compile,
    the same diagnostics (codes and messages);
and that a file with syntax errors is refused and left untouched, `--check` reports E0050 at
the first line that would change, and `-` formats standard input to standard output.
"""
import json
import os
import random
import re
import shutil
import subprocess
import sys

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
SEEDS = int(sys.argv[4]) if len(sys.argv) > 4 else 3
STRIDE = int(sys.argv[5]) if len(sys.argv) > 5 else 1
failures, check = harness.failures, harness.check


def sinew(*args, stdin=None, cwd=None):
    return subprocess.run([str(SINEW), *map(os.fsdecode, args)], capture_output=True,
                          input=stdin, cwd=cwd)


def split_comment(line):
    """(code, comment): the comment starts at the first `%` outside a string."""
    in_string = False
    i = 0
    while i < len(line):
        c = line[i]
        if in_string:
            if c == "\\":
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c == "%":
            return line[:i], line[i:]
        i += 1
    return line, ""


def messy_code(code, rng):
    """Blanks added where the grammar allows any number of them."""
    out, in_string, i = [], False, 0
    while i < len(code):
        c = code[i]
        nxt = code[i + 1] if i + 1 < len(code) else ""
        prev = code[i - 1] if i > 0 else ""
        if in_string:
            out.append(c)
            if c == "\\" and nxt:
                out.append(nxt)
                i += 1
            elif c == '"':
                in_string = False
            i += 1
            continue
        if c == '"':
            in_string = True
            out.append(c)
        elif c in " \t":
            out.append(rng.choice([" ", "  ", "\t", " \t "]))
        elif c in "([":
            out.append(c + rng.choice(["", " ", "  "]))
        elif c in ")]," :
            out.append(rng.choice(["", " "]) + c)
        elif c == "=" and nxt != "=" and prev not in "=!<>":
            out.append(rng.choice(["", " "]) + "=" + rng.choice(["", " "]))
        elif c == "*":
            out.append(rng.choice(["", " "]) + "*" + rng.choice(["", "  "]))
        else:
            out.append(c)
        i += 1
    return "".join(out)


def messy(text, rng):
    bom = "\ufeff" if text.startswith("\ufeff") else ""  # a byte-order mark stays first
    text = text[len(bom):]
    lines = []
    for line in text.split("\n"):
        code, comment = split_comment(line)
        # the blanks before a trailing comment are the author's (alignment): fmt keeps them
        body = code.rstrip(" \t")
        gap = code[len(body):] if comment and body.strip() else ""
        code = messy_code(body, rng)
        indent = rng.choice(["", "  ", "\t", "     "])
        line = indent + code.lstrip() + gap + comment
        lines.append(line + rng.choice(["", " ", "\t"]))
        if not line.strip() and rng.random() < 0.5:  # a blank line becomes a run of them
            lines.append(rng.choice(["", "   "]))
    eol = rng.choice(["\n", "\r\n"])
    return bom + rng.choice(["", "\n\n"]) + eol.join(lines) + rng.choice(["", "\n\n\n"])


def meaning(path):
    """The IR without its header line, or the diagnostics' codes and messages."""
    p = sinew("ir", path, cwd=path.parent)
    if p.returncode == 0:
        return "ir", p.stdout.split(b"\n", 1)[1]
    q = sinew("check", path, "--diagnostics-format", "json", cwd=path.parent)
    try:
        diags = json.loads(q.stdout or q.stderr)["diagnostics"]
    except (json.JSONDecodeError, KeyError):
        return "unreadable", q.stderr
    return "diagnostics", [(d["code"], d["message"]) for d in diags]


def fmt_text(path, text):
    path.write_bytes(text)
    p = sinew("fmt", path)
    return p, path.read_bytes()


def test_family(files):
    changed_originals = 0
    for rel in files:
        src = WORK / rel
        original = src.read_bytes()
        probe = src.with_name(".fmt-probe-" + src.name)
        p, canonical = fmt_text(probe, original)
        if p.returncode != 0:
            # only a file that does not parse may be refused, and it is left as it was
            check(b"E01" in p.stderr and canonical == original,
                  f"{rel}: fmt exit {p.returncode}: {p.stderr[-300:]!r}")
            continue
        changed_originals += canonical != original
        want = meaning(src)
        check(meaning(probe) == want, f"{rel}: the formatted file means something else")
        p = sinew("fmt", "--check", probe)
        check(p.returncode == 0, f"{rel}: fmt is not idempotent: {p.stderr[-300:]!r}")
        for seed in range(SEEDS):
            rng = random.Random(f"{rel}:{seed}")
            text = messy(original.decode("utf-8"), rng).encode("utf-8")
            p, out = fmt_text(probe, text)
            if not check(p.returncode == 0, f"{rel} seed {seed}: fmt exit {p.returncode}: "
                                            f"{p.stderr[-400:]!r}"):
                continue
            check(out == canonical, f"{rel} seed {seed}: the messy layout formats differently:\n"
                                    + first_diff(canonical, out))
            check(meaning(probe) == want, f"{rel} seed {seed}: formatted, it means something else")
        probe.unlink()
    return changed_originals


def first_diff(a, b):
    la, lb = a.decode().split("\n"), b.decode().split("\n")
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"  line {i + 1}: {x!r}\n  became: {y!r}"
    return f"  lengths {len(la)} and {len(lb)}"


def test_check_stdin_and_refusal():
    bad = WORK / "unformatted.sinew"
    bad.write_text("A = JOINT 0 0 0 1 /GROUNDED\nB=JOINT 10 0 0 1\nT = TENDON A B 9 1e9 0.5\n")
    p = sinew("fmt", "--check", "--diagnostics-format", "json", bad)
    doc = json.loads(p.stderr)["diagnostics"] if p.stderr else []
    check(p.returncode == 1 and [d["code"] for d in doc] == ["E0050"]
          and doc[0]["spans"][0]["line_start"] == 2, f"--check: exit {p.returncode}, {p.stderr[:400]!r}")
    check(bad.read_text().startswith("A = JOINT 0 0 0 1 /GROUNDED\nB=JOINT"), "--check wrote")
    p = sinew("fmt", "-", stdin=bad.read_bytes())
    check(p.returncode == 0 and b"B = JOINT 10 0 0 1\n" in p.stdout,
          f"fmt -: exit {p.returncode} {p.stdout[:200]!r}")
    mode = 0o640
    os.chmod(bad, mode)
    p = sinew("fmt", bad)
    check(p.returncode == 0 and "B = JOINT" in bad.read_text(), f"fmt FILE: {p.returncode}")
    check(os.stat(bad).st_mode & 0o777 == mode, "fmt changed the file's permissions")
    broken = WORK / "broken.sinew"
    text = "A = JOINT 0 0 0 1 /GROUNDED\nB  =  JOINT 10 0 ( 0 1\n"
    broken.write_text(text)
    p = sinew("fmt", broken)
    check(p.returncode == 1 and b"E0100" in p.stderr and broken.read_text() == text,
          f"syntax error: exit {p.returncode}, file changed: {broken.read_text() != text}")
    p = sinew("fmt", WORK / "no-such.sinew")
    check(p.returncode == 2 and b"E0001" in p.stderr, f"missing file: exit {p.returncode}")


def main():
    if WORK.exists():
        shutil.rmtree(WORK)
    WORK.mkdir(parents=True)
    files = []
    for top in ["examples", "studies", "stdlib", "test"]:
        for f in sorted((ROOT / top).rglob("*.sinew")):
            rel = f.relative_to(ROOT)
            if "blowup" in f.name:
                continue  # fuzz regressions that run into the memory limit: seconds each
            (WORK / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, WORK / rel)
            files.append(rel)
    # companions the models import or read (other extensions) come along too
    for top in ["examples", "test/golden"]:
        for f in (ROOT / top).rglob("*"):
            if f.is_file() and not (WORK / f.relative_to(ROOT)).exists():
                (WORK / f.relative_to(ROOT)).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy(f, WORK / f.relative_to(ROOT))
    check(len(files) > 100, f"only {len(files)} model files found")
    files = files[::STRIDE]
    changed = test_family(files)
    test_check_stdin_and_refusal()
    print(f"{len(files)} files x {SEEDS} messy layouts; {changed} originals not in the layout")


if __name__ == "__main__":
    main()
    sys.exit(harness.report())
