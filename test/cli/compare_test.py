#!/usr/bin/env python3
"""`sinew compare` as a general command: two variants of a model that is not the paper's, a
made-up reference table and findings file, the findings' truth against `sinew run`'s tensions,
and every mistake in the findings file as E0032 at its place.

  compare_test.py SINEW ROOT WORK
"""
import json
import sys

import harness

SINEW, ROOT, WORK = harness.setup(sys.argv)
MODEL = ROOT / "examples" / "language" / "cases_variants.sinew"
VARIANTS = ["--model1", "topology=winslow", "--model2", "topology=garcia_elias"]
failures, check, sinew = harness.failures, harness.check, harness.sinew


def tensions(variant, case):
    p = sinew("run", MODEL, "--variant", f"topology={variant}", "--case", case, "--format",
              "json")
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    return {e["name"]: e["tension_N"] for e in doc["cases"][0]["elements"]}


def write_reference():
    ref = WORK / "reference.csv"
    ref.write_text("# made up: the numbers are not anyone's results\n"
                   "case,inputs,element,model1_N,model2_N,pct_change\n"
                   "I,,T1,10,5,-50\nI,,M,20,20,0\nII,,T1,12,6,-50\nII,,M,24,24,0\n")
    return ref


FINDINGS = [
    ("t1_lower_in_2", "model 2 lowers T1 in case I", "T2(I, T1) < T1(I, T1)"),
    ("m_over_t1", "the muscle carries more than T1 (both models, case II)",
     "T1(II, M) > T1(II, T1) && T2(II, M) > T2(II, T1)"),
    ("more_in_II", "case II loads T1 more than case I in model 1", "T1(II, T1) > T1(I, T1)"),
]


def write_findings(items=FINDINGS, name="findings.json"):
    f = WORK / name
    f.write_text(json.dumps({"sinew_findings_version": 1, "findings": [
        {"id": i, "text": t, "holds": h, "value": "T2(I, T1) / T1(I, T1)"}
        for i, t, h in items]}, indent=1))
    return f


def test_findings_true_to_the_tensions():
    ref, fnd = write_reference(), write_findings()
    p = sinew("compare", MODEL, "--reference", ref, "--findings", fnd, *VARIANTS,
              "--format", "json")
    if not check(p.returncode == 0, f"compare: exit {p.returncode}: {p.stderr}"):
        return
    doc = json.loads(p.stdout)
    w = {c: tensions("winslow", c) for c in ("I", "II")}
    g = {c: tensions("garcia_elias", c) for c in ("I", "II")}
    want = {"t1_lower_in_2": g["I"]["T1"] < w["I"]["T1"],
            "m_over_t1": w["II"]["M"] > w["II"]["T1"] and g["II"]["M"] > g["II"]["T1"],
            "more_in_II": w["II"]["T1"] > w["I"]["T1"]}
    got = {f["id"]: f["holds"] for f in doc["findings"]}
    check(got == want, f"findings {got} != from `sinew run` {want}")
    paper = {f["id"]: f["paper_holds"] for f in doc["findings"]}
    check(paper == {"t1_lower_in_2": True, "m_over_t1": True, "more_in_II": True},
          f"findings on the reference's own numbers: {paper}")
    ratio = doc["findings"][0]["value"]
    check(abs(ratio - g["I"]["T1"] / w["I"]["T1"]) < 1e-6 * abs(ratio), f"value {ratio}")
    text = sinew("compare", MODEL, "--reference", ref, "--findings", fnd, *VARIANTS)
    check(text.returncode == 0 and "t1_lower_in_2: model 2 lowers T1" in text.stdout,
          f"table format: {text.stdout[-600:]}")
    bare = sinew("compare", MODEL, "--reference", ref, *VARIANTS, "--format", "json")
    check(bare.returncode == 0 and "findings" not in json.loads(bare.stdout),
          "without --findings the JSON has no findings key")


def test_two_files_and_one_file_without_models():
    ref = write_reference()
    p = sinew("compare", MODEL, "--reference", ref)
    check(p.returncode == 2 and "E0005" in p.stderr and "--model1" in p.stderr,
          f"one file, no --model1/--model2: exit {p.returncode}: {p.stderr}")
    q = sinew("compare", MODEL, MODEL, "--reference", ref, "--variant", "topology=winslow",
              "--format", "json")
    check(q.returncode == 0, f"two files: exit {q.returncode}: {q.stderr}")
    if q.returncode == 0:
        rows = json.loads(q.stdout)["rows"]
        check(all(r["model1_N"] == r["model2_N"] for r in rows), "the same model twice differs")


def test_findings_mistakes_are_located():
    ref = write_reference()
    cases = [
        ("T2(I, T1) << 1", "unexpected", 12),  # the second `<`
        ("T2(I, T9) > 1", "reference table has no row of case `I`, element `T9`", 1),
        ("effect(IV) > 1", "reference table has no case `IV`", 1),
        ("nosuch(1)", "unknown function", 1),
    ]
    for expr, message, column in cases:
        f = write_findings([("a", "t", expr)], "bad.json")
        lines = f.read_text().splitlines()
        line = next(i for i, t in enumerate(lines, 1) if expr in t)
        column += lines[line - 1].index(expr)  # 1-based: the offset within the expression
        p = sinew("compare", MODEL, "--reference", ref, "--findings", f, *VARIANTS)
        check(p.returncode == 1 and "error[E0032]" in p.stderr and message in p.stderr,
              f"{expr}: exit {p.returncode}: {p.stderr}")
        check(f"bad.json:{line}:{column}" in p.stderr and "^" in p.stderr,
              f"{expr}: not at {line}:{column} with a caret: {p.stderr}")
    for text in ["not json", '{"findings": []}', '{"sinew_findings_version": 1, "findings": '
                 '[{"id": "a", "text": "t", "holds": "1", "typo": 1}]}']:
        f = WORK / "bad2.json"
        f.write_text(text)
        p = sinew("compare", MODEL, "--reference", ref, "--findings", f, *VARIANTS)
        check(p.returncode == 1 and "error[E0032]" in p.stderr, f"{text}: {p.stderr}")
    p = sinew("compare", MODEL, "--reference", ref, "--findings", WORK / "missing.json",
              *VARIANTS)
    check(p.returncode == 2 and "E0001" in p.stderr, f"missing file: {p.returncode} {p.stderr}")


def test_robustness_counts_every_finding():
    ref, fnd = write_reference(), write_findings()
    model = WORK / "with_param.sinew"  # the same network, D's height a param
    model.write_text(MODEL.read_text().replace("D = JOINT 20 40 0 1 /GROUNDED",
                                               "param yD = 40 mm\nD = JOINT 20 yD 0 1 /GROUNDED"))
    common = ["compare", model, "--reference", ref, "--findings", fnd, *VARIANTS,
              "--samples", "3", "--seed", "5", "--amplitude", "1", "--perturb", "yD"]
    p = sinew(*common, "--format", "json")
    if not check(p.returncode == 0, f"robustness: exit {p.returncode}: {p.stderr}"):
        return
    doc = json.loads(p.stdout)
    ids = [i for i, _, _ in FINDINGS]
    check(sorted(doc["findings"]) == sorted(ids), f"tallies: {doc['findings']}")
    check(all(doc["findings"][i]["evaluated"] == 3 for i in ids), f"evaluated: {doc['findings']}")
    csv = sinew(*common, "--format", "csv").stdout.splitlines()
    want = "sample,converged," + ",".join(ids) + "," + ",".join(i + "_value" for i in ids)
    check(csv and csv[0] == want + ",yD_mm,reason", f"CSV header: {csv[:1]}")
    check(len(csv) == 4, f"CSV rows: {len(csv)}")
    bad = sinew(*common[:-1], "p_unused", "--format", "json")
    check(bad.returncode == 2 and "p_unused" in bad.stderr, f"unknown param: {bad.stderr}")


if __name__ == "__main__":
    sys.exit(harness.main(globals()))
