#!/usr/bin/env python3
"""`sinew check` as CI runs it: several files at once, JSON and SARIF that a code-scanning
service accepts, -Werror over everything, the stdlib, internal errors, scripts/lint-models.

  check_cli_test.py SINEW ROOT WORK

Every SARIF document (each golden's .sarif and each one made here) is validated against the
SARIF 2.1.0 schema in test/schema/ and against what GitHub code scanning also requires (a
location on every result, URIs that are valid RFC 3986 references). Runs from ROOT with
relative paths, as the goldens do.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys

import jsonschema

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
MODELS = "test/cli/models"
SCHEMA = json.loads((ROOT / "test/schema/sarif-schema-2.1.0.json").read_text())
VALIDATOR = jsonschema.Draft4Validator(SCHEMA)
# RFC 3986 URI-reference characters, with `%` only as the start of an escape.
URI = re.compile(r"^(?:[A-Za-z0-9\-._~/!$&'()*+,;=:@?#\[\]]|%[0-9A-F]{2})+$")
failures, check = harness.failures, harness.check


def sinew(*args, env=None):
    return harness.sinew(*args, text=False, env=env)  # bytes: UTF-8 validity is under test


def parse(stream, what):
    """JSON from bytes that must be UTF-8 (a document with invalid UTF-8 is no document)."""
    try:
        return json.loads(stream.decode("utf-8", errors="strict"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        failures.append(f"{what}: not a UTF-8 JSON document: {e}\n{stream[:400]!r}")
        return None


def validate_sarif(doc, what):
    if doc is None:
        return
    for err in VALIDATOR.iter_errors(doc):
        failures.append(f"{what}: schema: {err.message} at {list(err.absolute_path)}")
    run = doc["runs"][0]
    bases = run.get("originalUriBaseIds", {})
    for i, r in enumerate(run.get("results", [])):
        check(r.get("locations"), f"{what}: result {i} ({r.get('ruleId')}) has no location")
        for loc in r.get("locations", []) + r.get("relatedLocations", []):
            art = loc["physicalLocation"]["artifactLocation"]
            check(URI.match(art["uri"]), f"{what}: invalid URI {art['uri']!r}")
            if art["uri"].startswith("/"):
                failures.append(f"{what}: absolute path {art['uri']!r} is not a file:// URI")
            if "uriBaseId" in art:
                check(art["uriBaseId"] in bases, f"{what}: {art['uriBaseId']} is not declared")
    for rule in run["tool"]["driver"].get("rules", []):
        check("helpUri" not in rule or rule["helpUri"].startswith("https://"),
              f"{what}: rule {rule['id']} has a relative helpUri")
        check(rule.get("help", {}).get("text"), f"{what}: rule {rule['id']} has no help text")


def sarif_of(*args, env=None, what=None):
    p = sinew("check", "--diagnostics-format", "sarif", *args, env=env)
    doc = parse(p.stderr, what or " ".join(map(os.fsdecode, args)))
    validate_sarif(doc, what or " ".join(map(os.fsdecode, args)))
    return p.returncode, doc


def findings(doc):
    """(ruleId, file, suppressed) of every result, and the ids of the notifications."""
    if doc is None:
        return set(), set()
    run = doc["runs"][0]
    out = set()
    for r in run["results"]:
        uri = r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
        out.add((r["ruleId"], uri.rsplit("/", 1)[-1], bool(r.get("suppressions"))))
    notes = {n["descriptor"]["id"] for inv in run.get("invocations", [])
             for n in inv.get("toolExecutionNotifications", [])}
    return out, notes


def test_goldens_are_valid_sarif():
    goldens = sorted((ROOT / "test/golden").rglob("*.sarif"))
    check(goldens, "no SARIF goldens found")
    for g in goldens:
        validate_sarif(parse(g.read_bytes(), str(g)), str(g.relative_to(ROOT)))


def test_every_file_checked_on_its_own():
    rc, doc = sarif_of(f"{MODELS}/unknown_joint.sinew", f"{MODELS}/orphan.sinew",
                       f"{MODELS}/syntax_error.sinew", f"{MODELS}/suppressed.sinew")
    got, _ = findings(doc)
    check(rc == 1, f"multi-file check: exit {rc}, expected 1")
    for want in [("E0201", "unknown_joint.sinew", False), ("W1001", "orphan.sinew", False),
                 ("E0100", "syntax_error.sinew", False), ("W1001", "suppressed.sinew", True),
                 ("W1003", "suppressed.sinew", False)]:
        check(want in got, f"multi-file check: {want} missing from {sorted(got)}")
    # -Werror: every file's warnings are errors, not only the first file's.
    rc, doc = sarif_of("-Werror", f"{MODELS}/orphan.sinew", f"{MODELS}/suppressed.sinew")
    got, _ = findings(doc)
    levels = {(r["ruleId"], r["level"]) for r in doc["runs"][0]["results"]} if doc else set()
    check(("W1003", "suppressed.sinew", False) in got, f"-Werror: W1003 of the 2nd file: {got}")
    check({lv for _, lv in levels} == {"error"} and ("W1001", "error") in levels,
          f"-Werror levels: {levels}")


def test_unlocated_diagnostics_are_notifications():
    rc, doc = sarif_of("no_such_model.sinew", f"{MODELS}/orphan.sinew")
    got, notes = findings(doc)
    check(rc == 2, f"missing file: exit {rc}, expected 2")
    check("E0001" in notes, f"missing file: no E0001 notification: {notes}")
    check(("W1001", "orphan.sinew", False) in got, f"missing file: later file unchecked: {got}")
    if doc:
        inv = doc["runs"][0]["invocations"][0]
        check(inv["executionSuccessful"] is False, "missing file: executionSuccessful")


def test_uris_of_awkward_paths():
    odd = WORK / "a dir with spaces"
    shutil.rmtree(odd, ignore_errors=True)
    odd.mkdir(parents=True)
    shutil.copy(ROOT / MODELS / "orphan.sinew", odd / "or phan#1.sinew")
    raw = os.fsencode(WORK) + b"/bad\xffname.sinew"
    shutil.copy(ROOT / MODELS / "orphan.sinew", raw)
    for path in [odd / "or phan#1.sinew", os.path.relpath(odd / "or phan#1.sinew", ROOT), raw]:
        what = f"path {path!r}"
        rc, doc = sarif_of(path, what=what)
        check(rc == 0, f"{what}: exit {rc}")
        if doc and check(doc["runs"][0]["results"], f"{what}: no results"):
            uri = doc["runs"][0]["results"][0]["locations"][0]["physicalLocation"][
                "artifactLocation"]["uri"]
            if os.path.isabs(path):
                check(uri.startswith("file:///"), f"{what}: {uri} is not a file:// URI")
            check("%20" in uri or b"\xff" in os.fsencode(path), f"{what}: space not encoded")
        p = sinew("check", "--diagnostics-format", "json", path)
        parse(p.stderr, f"{what} (json)")
    p = sinew("check", "--diagnostics-format", "json", b"missing\xfe.sinew")
    parse(p.stderr, "missing non-UTF-8 file (json)")
    sarif_of(b"missing\xfe.sinew", what="missing non-UTF-8 file")


def test_json_keeps_suppressed_findings():
    p = sinew("check", "--diagnostics-format", "json", f"{MODELS}/suppressed.sinew")
    doc = parse(p.stderr, "json suppressed")
    if doc:
        got = {(d["code"], d["suppressed"]) for d in doc["diagnostics"]}
        check(("W1001", True) in got and ("W1003", False) in got and ("W1001", False) not in got,
              f"json suppressed: {got}")


def test_werror_covers_the_lint_config():
    model = "test/cli/bad_config/clean.sinew"
    rc, doc = sarif_of(model)
    check(rc == 0, f"bad config: exit {rc} without -Werror")
    check(("W1018", ".sinew-lint.json", False) in findings(doc)[0], "bad config: no W1018")
    rc, _ = sarif_of("-Werror", model)
    check(rc == 1, f"bad config under -Werror: exit {rc}, expected 1")


def test_stdlib_is_not_linted():
    rc, doc = sarif_of("-Werror", f"{MODELS}/import_bands.sinew")
    check(rc == 0, f"import bands under -Werror: exit {rc}")
    check(doc is None or doc["runs"][0]["results"] == [], "import bands: findings")
    stdlib = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "stdlib").glob("*.sinew"))
    rc, doc = sarif_of("-Werror", *stdlib)
    check(rc == 0 and doc and doc["runs"][0]["results"] == [], f"stdlib under -Werror: exit {rc}")


def test_internal_error_keeps_format_and_findings():
    env = {"SINEW_TEST_THROW": "syntax_error.sinew"}
    rc, doc = sarif_of(f"{MODELS}/orphan.sinew", f"{MODELS}/syntax_error.sinew",
                       f"{MODELS}/suppressed.sinew", env=env, what="internal error")
    got, notes = findings(doc)
    check(rc == 1, f"internal error: exit {rc}")
    check("E0009" in notes, f"internal error: no E0009 notification: {notes}")
    check(("W1001", "orphan.sinew", False) in got and ("W1003", "suppressed.sinew", False) in got,
          f"internal error: findings before and after it lost: {got}")
    for fmt in ["json", "sarif"]:
        p = sinew("check", "--diagnostics-format", fmt, f"{MODELS}/orphan.sinew",
                  env={"SINEW_TEST_THROW": "@start"})
        doc = parse(p.stderr, f"escaped internal error ({fmt})")
        if fmt == "sarif":
            validate_sarif(doc, "escaped internal error")
        check(p.returncode == 1, f"escaped internal error ({fmt}): exit {p.returncode}")


def test_usage_error_in_sarif_mode():
    rc, doc = sarif_of("--no-such-option", f"{MODELS}/orphan.sinew", what="usage error")
    check(rc == 2, f"usage error: exit {rc}")
    check(doc is None or "E0005" in findings(doc)[1], "usage error: no E0005 notification")


def lint_models(*args):
    out = WORK / "lint-models.sarif"
    out.unlink(missing_ok=True)
    p = subprocess.run(["bash", "scripts/lint-models", "-b", str(SINEW), "-o", str(out), *args],
                       cwd=ROOT, capture_output=True)
    doc = parse(out.read_bytes(), f"lint-models {args}") if out.exists() else None
    validate_sarif(doc, f"lint-models {args}")
    return p, doc


def test_lint_models_finds_every_expected_finding():
    p, doc = lint_models(MODELS)
    check(p.returncode == 1, f"lint-models {MODELS}: exit {p.returncode}, expected 1")
    got, _ = findings(doc)
    for model in sorted((ROOT / MODELS).glob("*.sinew")):
        first = model.read_text().splitlines()[0]
        check(first.startswith("% expect:"), f"{model.name}: no `% expect:` line")
        for code in first.split(":", 1)[1].split():
            check(any(c == code and f == model.name for c, f, _ in got),
                  f"lint-models: {code} in {model.name} not found in {sorted(got)}")
    p, doc = lint_models(MODELS, "--", "--bogus-flag")
    check(p.returncode == 2, f"lint-models -- --bogus-flag: exit {p.returncode}")
    check(doc is not None, "lint-models -- --bogus-flag: the .sarif is not SARIF")


def test_ci_md_command_passes_here():
    """docs/ci.md's lint step, as written there, on this repository."""
    text = (ROOT / "docs/ci.md").read_text()
    m = re.search(r"run: (scripts/lint-models .*)", text)
    if not check(m, "docs/ci.md: no `run: scripts/lint-models` line"):
        return
    args = m.group(1).split()[1:]
    args = [a.strip("'") for a in args]
    i = args.index("-b")
    args[i + 1] = str(SINEW)
    i = args.index("-o")
    args[i + 1] = str(WORK / "ci-md.sarif")
    p = subprocess.run(["bash", "scripts/lint-models", *args], cwd=ROOT, capture_output=True)
    check(p.returncode == 0, f"docs/ci.md's command: exit {p.returncode}\n{p.stdout[-2000:]!r}")
    validate_sarif(parse((WORK / "ci-md.sarif").read_bytes(), "ci-md.sarif"), "ci-md.sarif")


def test_lint_md_comment_styles_work():
    """Every comment style docs/lint.md offers for a suppression is accepted and suppresses."""
    text = (ROOT / "docs/lint.md").read_text()
    section = text[text.index("**In-source suppressions**"):text.index("## How the mechanism")]
    claimed = {"%"} | {m for m in ["//", "#"] if f"`{m}` comments work" in section}
    model = (ROOT / MODELS / "orphan.sinew").read_text()
    for style in sorted(claimed):
        path = WORK / f"comment_{len(style)}{'h' if style == '#' else ''}.sinew"
        path.write_text(model.replace("J9 = JOINT 40 0 0 1",
                                      f"J9 = JOINT 40 0 0 1 {style} sinew: allow(orphan-node)"))
        p = sinew("check", "--diagnostics-format", "json", path)
        doc = parse(p.stderr, f"comment style {style}")
        got = {(d["code"], d.get("suppressed")) for d in doc["diagnostics"]} if doc else None
        check(p.returncode == 0 and got == {("W1001", True)},
              f"docs/lint.md offers `{style}` suppressions: exit {p.returncode}, {got}")


def test_help_lists_every_command():
    commands = ["run", "sweep", "check", "ir", "explain", "help", "batch", "merge", "compare",
                "svg"]
    p = subprocess.run([str(SINEW), "help"], capture_output=True, text=True)
    check(p.returncode == 0 and all(f"\n  {c} " in p.stdout for c in commands),
          f"sinew help: exit {p.returncode}, not every command listed:\n{p.stdout}")
    for topic in ["language", "tutorial", "lint", "ci", "extensor"]:
        p = subprocess.run([str(SINEW), "help", topic], capture_output=True, text=True)
        first = (ROOT / "docs" / f"{topic}.md").read_text().splitlines()[0]
        check(p.returncode == 0 and p.stdout.startswith(first), f"sinew help {topic}")
    p = subprocess.run([str(SINEW), "help", "nope"], capture_output=True, text=True)
    check(p.returncode == 2 and all(c in p.stderr for c in commands),
          f"sinew help nope: exit {p.returncode}: {p.stderr}")


def test_file_larger_than_4_gib():
    big = WORK / "big.sinew"
    with open(big, "wb") as f:  # sparse: no disk is used, and sinew must not read it
        f.truncate((4 << 30) + 1)
    try:
        p = sinew("check", big)
        check(p.returncode == 2 and b"E0004" in p.stderr, f"4 GiB + 1: exit {p.returncode}")
    finally:
        big.unlink()


def test_compare_reference_mistakes():
    model = ROOT / "studies" / "extensor" / "finger.sinew"
    bad = WORK / "bad_reference.csv"
    bad.write_text("a,b\n1,2\n")
    p = sinew("compare", model, "--reference", bad)
    check(p.returncode == 1 and b"error[E0030]" in p.stderr, f"E0030: exit {p.returncode}")
    table = (ROOT / "studies" / "extensor" / "paper_table.csv").read_text()
    renamed = WORK / "renamed_reference.csv"
    renamed.write_text(table.replace(",AF,", ",ZZ,", 1))
    p = sinew("compare", model, "--reference", renamed, "--model1", "topology=winslow",
              "--model2", "topology=garcia_elias")
    check(p.returncode == 1 and b"E0031" in p.stderr and b"ZZ" in p.stderr,
          f"E0031: exit {p.returncode}: {p.stderr[-400:]!r}")


def test_run_moment_arms_json_and_csv():
    # test/golden/cli/moment_arms.sinew: EX over a 5 mm pulley (r = -5 mm), FL straight
    # (r = 13.5737 mm) about J's flexion axis (0, 0, -1); torque 35.737 N mm, balance 0.
    model = ROOT / "test/golden/cli/moment_arms.sinew"
    p = sinew("run", model, "--format", "json")
    doc = parse(p.stdout, "run --format json (moment arms)")
    if not check(p.returncode == 0 and doc is not None, f"run json: exit {p.returncode}"):
        return
    case = doc["cases"][0]
    arms = {a["element"]: a for a in case["moment_arms"]}
    check(set(arms) == {"EX", "FL"}, f"moment_arms: {case['moment_arms']}")
    check(set(arms["EX"]) == {"element", "joint", "axis_name", "axis", "moment_arm_mm"},
          f"moment_arms keys: {sorted(arms['EX'])}")
    check(arms["EX"]["joint"] == "J" and arms["EX"]["axis"] == [0, 0, -1],
          f"EX: {arms['EX']}")
    check(abs(arms["EX"]["moment_arm_mm"] + 5) < 1e-9, f"EX arm: {arms['EX']}")
    check(abs(arms["FL"]["moment_arm_mm"] - 13.5737) < 1e-4, f"FL arm: {arms['FL']}")
    (t,) = case["joint_torques"]
    check(abs(t["torque_Nmm"] - (20 * -5 + 10 * arms["FL"]["moment_arm_mm"])) < 1e-9
          and abs(t["balance_Nmm"]) < 1e-9 and t["axis_name"] == "flexion", f"torque: {t}")
    csv = sinew("run", model, "--format", "csv", "--csv-table", "moment_arms")
    lines = csv.stdout.decode().splitlines()
    check(csv.returncode == 0 and
          lines[0] == "case,solver,element,joint,axis_name,axis_x,axis_y,axis_z,moment_arm_mm"
          and len(lines) == 3 and lines[1].startswith("hold,newton,EX,J,flexion,0,0,-1,"),
          f"csv moment_arms: exit {csv.returncode}: {lines}")
    for table, header in (("nodes", "case,solver,node,kind,x_mm"), ("joints", "case,solver,joint,"),
                          ("joint_torques", "case,solver,joint,axis_name"),
                          ("wraps", "case,solver,element,segment,surface")):
        q = sinew("run", model, "--format", "csv", "--csv-table", table)
        out = q.stdout.decode().splitlines()
        check(q.returncode == 0 and out[0].startswith(header) and len(out) > 1,
              f"csv {table}: exit {q.returncode}: {out[:2]}")
        # a mirrored or negated zero coordinate is written 0, never -0
        check(not any(cell == "-0" for row in out for cell in row.split(",")),
              f"csv {table} writes -0: {out}")


def test_sweep_excursions():
    # test/golden/cli/moment_arms.sinew: EX wraps the 5 mm pulley at J with straight parts of
    # 5 mm, so at flexion f its length is 10 + 5 f (rad) and its moment arm -5 mm.
    model = ROOT / "test/golden/cli/moment_arms.sinew"
    p = subprocess.run([str(SINEW), "sweep", str(model), "--joint", "J=60..90deg:10deg",
                        "--format", "csv"], capture_output=True, text=True)
    check(p.returncode == 0, f"sinew sweep: exit {p.returncode}: {p.stderr}")
    lines = p.stdout.splitlines()
    check(lines[0] == "joint,flexion_deg,element,length_mm,excursion_mm,moment_arm_mm",
          f"sweep header: {lines[:1]}")
    rows = [line.split(",") for line in lines[1:]]
    ex = [r for r in rows if r[2] == "EX"]
    check(len(ex) == 4 and len(rows) == 8, f"sweep rows: {rows}")
    for r in ex:
        f = math.radians(float(r[1]))
        # (the model's coordinates are written to 1e-6 mm)
        check(abs(float(r[3]) - (10 + 5 * f)) < 1e-6, f"EX length at {r[1]} deg: {r[3]}")
        check(abs(float(r[4]) - 5 * (f - math.radians(60))) < 1e-6, f"EX excursion: {r[4]}")
        check(abs(float(r[5]) + 5) < 1e-6, f"EX moment arm: {r[5]}")
    bad = subprocess.run([str(SINEW), "sweep", str(model), "--joint", "J=90..60:10"],
                         capture_output=True, text=True)
    check(bad.returncode == 2 and "E0005" in bad.stderr, f"bad range: exit {bad.returncode}")
    # Each bad range has its own message (all E0005, exit 2), not the generic form.
    for joint, message in [("J=170..200:10", "flexion 200 deg is outside -90..180 deg"),
                           ("J=-100..0:10", "flexion -100 deg is outside -90..180 deg"),
                           ("J=90..30:10", "the range descends (90 > 30)"),
                           ("J=0..180:0.001", "180001 angles, more than the 10000"),
                           ("J=0..90:0", "STEP must be positive"),
                           ("J=0..x:5", "FROM, TO and STEP must be numbers"),
                           ("J0..90:5", "expected NAME=FROM..TO:STEP")]:
        q = subprocess.run([str(SINEW), "sweep", str(model), "--joint", joint],
                           capture_output=True, text=True)
        check(q.returncode == 2 and "E0005" in q.stderr and message in q.stderr,
              f"--joint {joint}: exit {q.returncode}: {q.stderr}")
    # Hyperextension (negative flexion) is allowed and printed signed, never `-0`.
    q = subprocess.run([str(SINEW), "sweep", str(model), "--joint", "J=-20..0:10",
                        "--format", "csv"], capture_output=True, text=True)
    angles = sorted({line.split(",")[1] for line in q.stdout.splitlines()[1:]}, key=float)
    check(q.returncode == 0 and angles == ["-20", "-10", "0"],
          f"negative sweep: exit {q.returncode}: {angles} {q.stderr}")
    nojoint = subprocess.run([str(SINEW), "sweep", str(model), "--joint", "Q=0..10:5"],
                             capture_output=True, text=True)
    check(nojoint.returncode == 2 and "no joint `Q`" in nojoint.stderr,
          f"unknown joint: exit {nojoint.returncode}: {nojoint.stderr}")


if __name__ == "__main__":
    sys.exit(harness.main(globals()))

