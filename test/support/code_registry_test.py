#!/usr/bin/env python3
"""Every diagnostic code has its line in the registry (support/codes/*.def), its page for
`sinew explain` (docs/diagnostics/CODE.md, headed `# CODE name`), a place in the sources that
emits it, and a golden or a test that triggers it; every page belongs to a registered code.

usage: code_registry_test.py SOURCE_ROOT
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1])
LINE = re.compile(r'^SINEW_CODE\((\w+),\s*"(\w+)",\s*"([\w-]+)",\s*(\w+),\s*"(.*)"\)\s*$')
SOURCE_DIRS = ["support", "grammar", "frontend", "ir", "lint", "runtime", "engine", "report",
               "batch", "lsp", "studio", "apps", "python"]
GOLDEN_SIDECARS = (".stderr", ".json", ".sarif", ".runerr", ".out")
TEST_SUFFIXES = (".cpp", ".hpp", ".py", ".cmake", ".sh", ".sinew", ".json")


def registry():
    codes = []
    for path in sorted((ROOT / "support" / "codes").glob("*.def")):
        for n, text in enumerate(path.read_text().splitlines(), 1):
            if text.startswith("SINEW_CODE("):
                m = LINE.match(text)
                assert m, f"{path}:{n}: a registry line that does not parse: {text}"
                codes.append(m.groups())
    return codes


def read_all(paths):
    return "\n".join(p.read_text(errors="replace") for p in paths if p.is_file())


def main():
    failures = []
    codes = registry()
    seen_codes, seen_names = set(), set()
    sources = read_all(p for d in SOURCE_DIRS for p in (ROOT / d).rglob("*.[ch]pp"))
    golden = read_all(p for p in (ROOT / "test" / "golden").rglob("*")
                      if p.suffix in GOLDEN_SIDECARS)
    this = pathlib.Path(__file__).resolve()
    tests = read_all(p for p in (ROOT / "test").rglob("*")
                     if p.suffix in TEST_SUFFIXES and "golden" not in p.parts
                     and p.resolve() != this and "registry_test" not in p.name)
    for enum, code, name, severity, summary in codes:
        retired = "retired" in summary
        if code in seen_codes or name in seen_names:
            failures.append(f"{code} {name}: registered twice")
        seen_codes.add(code)
        seen_names.add(name)
        page = ROOT / "docs" / "diagnostics" / f"{code}.md"
        if not page.is_file():
            failures.append(f"{code}: no page docs/diagnostics/{code}.md")
        elif not re.match(rf"# {code} `?{name}`?(\s|:|$)", page.read_text()):
            failures.append(f"{code}: its page does not start with `# {code} {name}`")
        if retired:
            continue
        if not re.search(rf"\bCode::{enum}\b", sources):
            failures.append(f"{code}: no source emits Code::{enum}")
        if code not in golden and code not in tests:
            failures.append(f"{code}: no golden sidecar or test under test/ mentions it")
    for page in sorted((ROOT / "docs" / "diagnostics").glob("*.md")):
        if page.stem not in seen_codes and page.name != "README.md":
            failures.append(f"docs/diagnostics/{page.name}: a page without a registered code")
    print(f"{len(codes)} codes checked")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
