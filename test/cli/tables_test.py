#!/usr/bin/env python3
"""Issue 18's tables: `case w[i]` in loops, `sinew batch --table NAME`, `sinew sweep --format svg`.

  tables_test.py SINEW ROOT WORK

- case loop: test/golden/frontend/case_loop.sinew makes cases w[1..3] (a load of 10 i N at
  the junction C of a V-cable); `--case 'w[2]'` selects one in run and batch, and each case's
  tendon forces balance its own load.
- batch --table: over a family of models, every table in csv and jsonl, each row's cells equal
  the values `sinew run --format json` gives for the same run (a param run against `--set`);
  the default table keeps its columns and its plan (no `table` key); a table of another
  `--table` is not resumed; an unknown table is a usage error (exit 2).
- sweep svg: well-formed XML; each plotted point carries the sweep CSV's numbers and sits
  where its panel's axes put them; one legend entry per strand; the figures in docs/cli.md
  are what their commands draw.
"""
import csv
import io
import json
import sys

import harness
import xml.etree.ElementTree as ET

SINEW, ROOT, WORK = harness.setup(sys.argv)
CASE_LOOP = ROOT / "test/golden/frontend/case_loop.sinew"
ARMS = ROOT / "test/golden/cli/moment_arms.sinew"
FAMILY = [CASE_LOOP, ARMS, ROOT / "test/golden/cli/posture_joint.sinew",
          ROOT / "examples/language/cases_variants.sinew", ROOT / "examples/legacy/v_cable.sinew",
          ROOT / "examples/tutorial/2_pulley.sinew"]
TABLES = ["elements", "nodes", "joints", "moment_arms", "joint_torques", "wraps"]
failures, check, sinew = harness.failures, harness.check, harness.sinew


def run_json(model, *extra):
    p = sinew("run", model, "--format", "json", *extra)
    check(p.returncode == 0, f"run {model.name} {extra}: exit {p.returncode} {p.stderr[-300:]}")
    return json.loads(p.stdout)


def expected_rows(case, table):
    """A table's entity cells from one case of `run --format json`, in the table's order."""
    def v3(v):
        return list(v) if v is not None else [None, None, None]
    if table == "elements":
        return [[e["name"], e["kind"], e["tension_N"], e["length_mm"], e["rest_length_mm"],
                 e["slack"]] for e in case["elements"]]
    if table == "nodes":  # contact_*: not in the JSON; checked only to be there
        return [[n["name"], n["kind"], *v3(n["position_mm"]), *v3(n["reaction_N"])]
                for n in case["nodes"]]
    if table == "joints":
        return [[j["name"], *j["bones"], j["flexion_deg"], j["start_flexion_deg"],
                 j["change_deg"], *v3(j["reaction_N"])] for j in case["joints"]]
    if table == "moment_arms":
        return [[a["element"], a["joint"], a["axis_name"], *a["axis"], a["moment_arm_mm"]]
                for a in case["moment_arms"]]
    if table == "joint_torques":
        return [[t["joint"], t["axis_name"], *t["axis"], t["torque_Nmm"], t["other_torque_Nmm"],
                 t["balance_Nmm"]] for t in case["joint_torques"]]
    return [[w["element"], w["segment"], w["surface"], w["in_contact"], w["wrap_angle_rad"],
             *w["tangent_in_mm"], *w["tangent_out_mm"]] for w in case["wraps"]]


def csv_value(text, like):
    """A CSV field read as the JSON value it should equal."""
    if text == "":
        return None
    if isinstance(like, bool):
        return {"true": True, "false": False}.get(text, text)
    if isinstance(like, (int, float)):
        return float(text)
    return text


def batch_table(model, table, fmt, *extra):
    out = WORK / f"{model.stem}.{table}.{fmt}"
    p = sinew("batch", model, "--table", table, "--format", fmt, "-o", out, "--no-progress",
              *extra)
    check(p.returncode == 0, f"batch {model.name} --table {table}: exit {p.returncode} "
          f"{p.stderr[-300:]}")
    lines = out.read_text().splitlines()
    if fmt == "jsonl":
        return json.loads(lines[0]), [json.loads(l) for l in lines[1:]]
    return json.loads(lines[0][len("# sinew-batch "):]), list(csv.DictReader(lines[1:]))


def compare(model, table, fmt, rows, doc, label):
    columns = None
    for case in doc["cases"]:
        mine = [r for r in rows if r["case"] == case["name"]]
        want = expected_rows(case, table)
        if not want:  # a case with no such entity: one row, no cells
            check(len(mine) == 1, f"{label} case {case['name']}: {len(mine)} rows for none")
            continue
        if not check(len(mine) == len(want), f"{label} case {case['name']}: {len(mine)} rows, "
                     f"run json has {len(want)}"):
            continue
        for r, w in zip(mine, want):
            columns = list(r)
            i0 = columns.index("case") + 1
            cells = [r[c] for c in columns[i0:i0 + len(w)]]
            got = cells if fmt == "jsonl" else [csv_value(t, x) for t, x in zip(cells, w)]
            exp = [float(x) if isinstance(x, (int, float)) and not isinstance(x, bool)
                   and fmt == "csv" else x for x in w]
            check(got == exp, f"{label} case {case['name']}: {got} != run json {exp}")
            check(r["status"] == "converged" and str(r["converged"]).lower() == "true",
                  f"{label}: status {r['status']}")


def test_case_loop():
    doc = run_json(CASE_LOOP)
    names = [c["name"] for c in doc["cases"]]
    check(names == ["w[1]", "w[2]", "w[3]"], f"case names {names}")
    for i, case in enumerate(doc["cases"], 1):
        c = next(n for n in case["nodes"] if n["name"] == "C")["position_mm"]
        up = 0.0  # the tendons' pull on C, upwards: it must carry the case's load, 10 i N
        for e in case["elements"]:
            a = next(n for n in case["nodes"] if n["name"] == e["name"][0])["position_mm"]
            d = [a[k] - c[k] for k in range(3)]
            up += e["tension_N"] * d[1] / sum(x * x for x in d) ** 0.5
        check(abs(up - 10 * i) < 1e-6, f"case w[{i}]: tendons carry {up} N, not {10 * i} N")
    one = run_json(CASE_LOOP, "--case", "w[2]")
    check([c["name"] for c in one["cases"]] == ["w[2]"] and
          one["cases"][0]["elements"] == doc["cases"][1]["elements"], "--case 'w[2]'")
    p = sinew("run", CASE_LOOP, "--case", "w[4]")
    check(p.returncode == 2 and "E0005" in p.stderr, f"--case w[4]: exit {p.returncode}")
    out = WORK / "case_loop.csv"
    p = sinew("batch", CASE_LOOP, "--case", "w[3]", "-o", out, "--no-progress")
    rows = list(csv.DictReader(out.read_text().splitlines()[1:]))
    check(p.returncode == 0 and {r["case"] for r in rows} == {"w[3]"} and len(rows) == 2,
          f"batch --case w[3]: exit {p.returncode}, rows {rows}")
    p = sinew("check", ROOT / "test/golden/frontend/fail_case_duplicate.sinew")
    check(p.returncode == 1 and "E0202" in p.stderr and "case `w[1]` is defined twice"
          in p.stderr, f"duplicate case: exit {p.returncode} {p.stderr[:300]}")


def test_batch_tables_equal_run_json():
    for model in FAMILY:
        doc = run_json(model)
        for table in TABLES:
            for fmt in ("csv", "jsonl"):
                header, rows = batch_table(model, table, fmt)
                check(header["plan"].get("table") == table, f"{model.name}: plan table")
                compare(model, table, fmt, rows, doc, f"{model.name} --table {table} {fmt}")


def test_batch_table_params():
    # A param run's rows equal `run --set` of the same value.
    model = ROOT / "examples/batch/rhombus.sinew"
    _, rows = batch_table(model, "nodes", "csv", "--param", "tendon_L=43mm,45mm")
    for run, value in (("0", "43mm"), ("1", "45mm")):
        doc = run_json(model, "--set", f"tendon_L={value}")
        compare(model, "nodes", "csv", [r for r in rows if r["run"] == run], doc,
                f"rhombus nodes tendon_L={value}")
        check(all(r["param.tendon_L_mm"] == value[:-2] for r in rows if r["run"] == run),
              f"param column {value}")


def test_batch_default_unchanged_and_resume():
    out = WORK / "default.csv"
    p = sinew("batch", ARMS, "-o", out, "--no-progress")
    lines = out.read_text().splitlines()
    header = json.loads(lines[0][len("# sinew-batch "):])
    check(p.returncode == 0 and lines[1] == "run,file,case,element,kind,tension_N,slack,"
          "converged,residual_N,iterations,status,message,run_rows" and
          "table" not in header["plan"], f"default batch table: {lines[:2]}")
    p = sinew("batch", ARMS, "--table", "nodes", "-o", out, "--resume", "--no-progress")
    check(p.returncode == 2 and "E0023" in p.stderr, f"resume with another table: exit "
          f"{p.returncode} {p.stderr[:300]}")
    # A --table table is read back run by run like the default one: resumed, nothing rerun.
    nodes = WORK / "nodes_resume.csv"
    model = ROOT / "examples/batch/rhombus.sinew"
    args = ["batch", model, "--param", "tendon_L=43mm,45mm", "--table", "nodes", "-o", nodes,
            "--no-progress"]
    p = sinew(*args)
    first = nodes.read_text()
    q = sinew(*args, "--resume")
    check(p.returncode == 0 and q.returncode == 0 and nodes.read_text() == first and
          "2 already there" in q.stderr, f"resume --table nodes: exit {q.returncode} "
          f"{q.stderr[-300:]}")
    p = sinew("batch", ARMS, "--table", "tendons", "--no-progress")
    check(p.returncode == 2 and "--table" in p.stderr, f"--table tendons: exit {p.returncode}")


def test_batch_table_from_spec():
    # The spec's "table" key is --table: the same table byte for byte; --table overrides it;
    # an unknown name is E0021 with a caret in the spec.
    model = ROOT / "examples/batch/rhombus.sinew"
    spec = WORK / "table_spec.json"
    spec.write_text(json.dumps({"files": [str(model)], "params": {"tendon_L": "43mm,45mm"},
                                "table": "nodes"}))
    a, b, c = WORK / "spec_nodes.csv", WORK / "flag_nodes.csv", WORK / "spec_joints.csv"
    p = sinew("batch", "--spec", spec, "-o", a, "--no-progress")
    q = sinew("batch", model, "--param", "tendon_L=43mm,45mm", "--table", "nodes", "-o", b,
              "--no-progress")
    check(p.returncode == 0 and q.returncode == 0 and
          a.read_text().splitlines()[1:] == b.read_text().splitlines()[1:],
          f"spec table: exit {p.returncode} {p.stderr[-300:]}")
    r = sinew("batch", "--spec", spec, "--table", "joints", "-o", c, "--no-progress")
    header = json.loads(c.read_text().splitlines()[0][len("# sinew-batch "):])
    check(r.returncode == 0 and header["plan"].get("table") == "joints" and
          ",joint,proximal,distal," in c.read_text().splitlines()[1], f"--table over spec: {r.returncode}")
    spec.write_text(json.dumps({"files": [str(model)], "table": "tendons"}))
    p = sinew("batch", "--spec", spec, "--no-progress")
    check(p.returncode == 2 and "E0021" in p.stderr and "`table` is one of" in p.stderr
          and "^" in p.stderr, f"bad spec table: exit {p.returncode} {p.stderr[-300:]}")


def test_sweep_svg():
    args = ["sweep", ARMS, "--joint", "J=60..90deg:5deg"]
    p = sinew(*args, "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(p.stdout)))
    svg_path = WORK / "sweep.svg"
    q = sinew(*args, "--format", "svg", "-o", svg_path)
    if not check(p.returncode == 0 and q.returncode == 0, f"sweep: {p.stderr} {q.stderr}"):
        return
    ns = {"s": "http://www.w3.org/2000/svg"}
    root = ET.parse(svg_path).getroot()  # raises if not well formed
    panels = root.findall("s:g[@class='panel']", ns)
    check([g.get("data-quantity") for g in panels] == ["moment_arm_mm", "excursion_mm"],
          f"panels {[g.get('data-quantity') for g in panels]}")
    elements = sorted({r["element"] for r in rows})
    legend = sorted(t.text for t in root.findall("s:g[@class='legend']/s:text", ns))
    check(legend == elements and len(elements) == 2, f"legend {legend} vs {elements}")
    for g in panels:
        q_name = g.get("data-quantity")
        x0, x1, y0, y1 = (float(g.get(k)) for k in ("data-x-min", "data-x-max", "data-y-min",
                                                     "data-y-max"))
        left, top, w, h = (float(g.get(k)) for k in ("data-left", "data-top", "data-width",
                                                      "data-height"))
        series = g.findall("s:g[@class='series']", ns)
        check(sorted(s.get("data-element") for s in series) == elements, f"{q_name} series")
        for s in series:
            want = [r for r in rows if r["element"] == s.get("data-element")]
            dots = s.findall("s:circle", ns)
            got = [(d.get("data-flexion-deg"), d.get("data-value")) for d in dots]
            check(got == [(r["flexion_deg"], r[q_name]) for r in want],
                  f"{q_name} {s.get('data-element')}: {got} vs csv")
            line = s.find("s:polyline", ns).get("points").split()
            check(line == [f"{d.get('cx')},{d.get('cy')}" for d in dots], "polyline != points")
            for d in dots:
                fx, v = float(d.get("data-flexion-deg")), float(d.get("data-value"))
                cx = left + (fx - x0) / (x1 - x0) * w
                cy = top + h - (v - y0) / (y1 - y0) * h
                check(abs(float(d.get("cx")) - cx) < 1e-3 and abs(float(d.get("cy")) - cy) < 1e-3
                      and left - 1e-3 <= cx <= left + w + 1e-3
                      and top - 1e-3 <= cy <= top + h + 1e-3,
                      f"{q_name} point ({fx}, {v}) drawn at ({d.get('cx')}, {d.get('cy')})")
    texts = " ".join(t.text or "" for t in root.iter("{http://www.w3.org/2000/svg}text"))
    for label in ("moment arm (mm)", "excursion (mm)", "flexion of J (deg)"):
        check(label in texts, f"axis label {label!r} missing")


def test_sweep_svg_many_strands():
    # The finger, re-solved, has more strands than colours: each legend entry keeps its own (colour, dash)
    # pair, drawn the same in the plots, and the picture is tall enough for the whole legend
    # and wide enough for its title.
    p = sinew("sweep", "studies/extensor/finger.sinew", "--joint", "MCP=0..30deg:10deg",
              "--solve", "--format", "svg")
    if not check(p.returncode == 0, f"finger sweep svg: {p.stderr[-300:]}"):
        return
    ns = {"s": "http://www.w3.org/2000/svg"}
    root = ET.fromstring(p.stdout)
    width, height = float(root.get("width")), float(root.get("height"))
    legend = root.findall("s:g[@class='legend']", ns)
    styles = {g.find("s:text", ns).text: (g.find("s:line", ns).get("stroke"),
                                          g.find("s:line", ns).get("stroke-dasharray"))
              for g in legend}
    check(len(legend) > 10 and len(set(styles.values())) == len(legend),
          f"{len(legend)} legend entries, {len(set(styles.values()))} distinct styles")
    check(all(float(g.find("s:text", ns).get("y")) < height for g in legend),
          f"legend runs past the picture's {height} px")
    for s in root.findall(".//s:g[@class='series']", ns):
        line = s.find("s:polyline", ns)
        check((line.get("stroke"), line.get("stroke-dasharray")) == styles[s.get("data-element")],
              f"{s.get('data-element')} drawn unlike its legend entry")
    title = root.find("s:text[@class='t']", ns)
    check(float(title.get("x")) + 9 * len(title.text) <= width,
          f"title of {len(title.text)} characters in {width} px")


def test_docs_sweep_figures_reproduce():
    # docs/cli.md shows each figure beside its command: the command must still draw it.
    for model, joint, image, extra in (
            ("test/golden/cli/moment_arms.sinew", "J=0..90deg:5deg", "sweep_moment_arms.svg", []),
            ("studies/extensor/finger.sinew", "MCP=0..70deg:5deg", "sweep_finger_mcp.svg", []),
            ("test/cli/sweep_solved.sinew", "J=0..90deg:5deg", "sweep_solved.svg", ["--solve"])):
        p = sinew("sweep", model, "--joint", joint, "--format", "svg", *extra)
        check(p.returncode == 0 and p.stdout == (ROOT / "docs/images" / image).read_text(),
              f"docs/images/{image} is not what its command draws (exit {p.returncode})")


if __name__ == "__main__":
    sys.exit(harness.main(globals()))
