"""sinew.compile: files and text, closed forms, CompileError's diagnostics, params with units,
variants, import paths, -W flags, lint, and the model's description."""
import pathlib

import pytest

import sinew
from conftest import junction_text


def test_junction_closed_form(root):
    # examples/tutorial/3_junction.sinew: T_band 9.97 N, T_CS 11.08 N (docs/tutorial.md).
    model = sinew.compile(root / "examples/tutorial/3_junction.sinew")
    r = model.solve()
    assert r.converged and r.report.checked and r.report.status == "converged"
    assert r.case == "pull"
    assert r.tensions["CS"] == pytest.approx(11.08, abs=0.02)
    assert r.tensions["radial.LB"] == pytest.approx(9.97, abs=0.02)
    assert r.tensions["ulnar.LB"] == pytest.approx(r.tensions["radial.LB"], rel=1e-9)
    assert r.tensions["EC"] == pytest.approx(30, rel=1e-12)
    assert r.tension("CS") == r.tensions["CS"]


def test_v_cable_closed_form(root):
    # examples/tutorial/1_v_cable.sinew: T = 10 N / (2 cos a) = 6.23 N.
    r = sinew.compile(str(root / "examples/tutorial/1_v_cable.sinew")).solve()
    assert r.converged
    assert r.tensions["AC"] == pytest.approx(6.2294869239327335, abs=0.01)
    assert r.tensions["BC"] == pytest.approx(r.tensions["AC"], rel=1e-9)


def test_compile_error_has_code_place_and_rendering():
    text = "A = JOINT 0 0 0 1 /GROUNDED\nT = TENDON A B 10 1e9 0.5\n"
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=text, name="bad.sinew")
    e = info.value
    assert isinstance(e.diagnostics, list) and len(e.diagnostics) >= 1
    d = e.diagnostics[0]
    assert d.code == "E0201" and d.name == "unknown-joint" and d.level == "error"
    assert (d.file, d.line, d.column, d.length) == ("bad.sinew", 2, 14, 1)
    assert "B" in d.message
    assert isinstance(d.notes, list)
    shown = str(e)
    assert shown == e.diagnostics.text()
    assert "bad.sinew:2:14" in shown and "^" in shown and "1 error" in shown
    assert e.diagnostics.error_count == 1
    assert d.code in e.diagnostics.json()
    assert '"version": "2.1.0"' in e.diagnostics.sarif()
    assert e.diagnostics.codes() == ["E0201"]


def test_did_you_mean_is_a_note():
    text = "A = JOINT 0 0 0 1 /GROUNDED\nBODY = JOINT 10 0 0 1\nT = TENDON A BODX 10 1e9 0.5\n"
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=text)
    d = info.value.diagnostics[0]
    assert d.file == "<string>"
    assert [(n.level, n.message) for n in d.notes] == [("help", "did you mean `BODY`?")]
    assert all(n.level in ("note", "help") for n in d.notes)
    assert [(f.replacement, f.file, f.line, f.column, f.length) for f in d.fixes] == [
        ("BODY", "<string>", 3, 14, 4)]
    assert d.fixes[0].message == "did you mean `BODY`?"


def test_missing_file_has_no_place():
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile("/nonexistent/model.sinew")
    d = info.value.diagnostics[0]
    assert d.code == "E0001"
    assert d.file is None and d.line is None and d.column is None and d.length is None


def test_path_or_text():
    with pytest.raises(TypeError):
        sinew.compile()
    with pytest.raises(TypeError):
        sinew.compile("a.sinew", text="")


def test_params_with_units(junction):
    base = junction.solve().tensions["CS"]
    stiffer = sinew.compile(text=junction_text(), params={"E_slip": "2GPa"})
    assert stiffer.params["E_slip"].value == pytest.approx(2000)  # N/mm^2
    assert stiffer.params["E_slip"].unit == "GPa"
    cs = stiffer.solve().tensions["CS"]
    assert cs > base + 1
    # A number is read in the unit the param is written in (GPa), as `sinew run --set`.
    same = sinew.compile(text=junction_text(), params={"E_slip": 2}).solve()
    assert same.tensions["CS"] == pytest.approx(cs, rel=1e-12)
    mpa = sinew.compile(text=junction_text(), params={"E_slip": "2000 MPa"}).solve()
    assert mpa.tensions["CS"] == pytest.approx(cs, rel=1e-12)
    force = sinew.compile(text=junction_text(), params={"F": 45.5}).solve()
    assert force.tensions["EC"] == pytest.approx(45.5, rel=1e-12)
    assert float(junction.params["F"]) == 30


def test_bad_params_are_compile_errors():
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=junction_text(), params={"E_slip": "2mm"})  # wrong dimension
    assert info.value.diagnostics.error_count >= 1
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=junction_text(), params={"nope": "1"})  # no such param
    assert "E0311" in info.value.diagnostics.codes()
    with pytest.raises(TypeError):
        sinew.compile(text=junction_text(), params={"F": True})
    with pytest.raises(TypeError):
        sinew.compile(text=junction_text(), params={"F": [1]})


def test_variants(finger):
    assert finger.variants == {"topology": "winslow", "layout": "m2a"}
    other = sinew.compile(finger_path(), variants={"topology": "garcia_elias"})
    assert other.variants["topology"] == "garcia_elias"
    assert set(other.element_names) != set(finger.element_names)
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(finger_path(), variants={"topology": "rhombus"})
    assert info.value.diagnostics.error_count >= 1


def finger_path():
    return pathlib.Path(__file__).resolve().parents[2] / "studies/extensor/finger.sinew"


def test_import_paths(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "mine.sinew").write_text("let my_E = 1 GPa\n")
    text = ("import \"mine.sinew\"\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
            "T = TENDON A B 9 mm my_E 0.5 mm\ncase c { load B (2, 0, 0) N }\n")
    with pytest.raises(sinew.CompileError):
        sinew.compile(text=text)
    model = sinew.compile(text=text, import_paths=[tmp_path / "lib"])
    assert model.solve().tensions["T"] == pytest.approx(2, rel=1e-9)


def test_warnings_and_lint():
    # A param nobody uses: lint's W1010, a warning; -Werror makes it an error.
    text = ("param unused = 3 mm\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
            "T = TENDON A B 9 mm 1 GPa 0.5 mm\ncase c { load B (2, 0, 0) N }\n")
    plain = sinew.compile(text=text)
    assert "W1010" not in plain.diagnostics.codes()
    linted = sinew.compile(text=text, lint=True)
    assert "W1010" in linted.diagnostics.codes()
    assert linted.diagnostics[0].level == "warning"
    assert linted.diagnostics.warning_count >= 1
    assert "W1010" in str(linted.diagnostics)
    with pytest.raises(sinew.CompileError):
        sinew.compile(text=text, lint=True, warnings=["error"])
    quiet = sinew.compile(text=text, lint=True, warnings=["no-W1010"])
    assert "W1010" not in quiet.diagnostics.codes()


def test_model_description(junction):
    assert junction.cases == ["pull"]
    assert [n.name for n in junction.nodes] == ["O", "A", "C", "R", "U"] == junction.node_names
    assert junction.nodes[0].kind == "grounded" and junction.nodes[1].kind == "free"
    assert junction.nodes[2].position == (30.0, 0.0, 0.0)
    cs = {e.name: e for e in junction.elements}["CS"]
    assert (cs.kind, cs.law, cs.path) == ("tendon", "tension_linear", ["A", "C"])
    assert cs.rest_length == 30 and cs.modulus == 1000 and cs.radius == 0.5
    assert {e.name: e for e in junction.elements}["EC"].law == "force_source"
    assert set(junction.params) == {"F", "E_slip"}
    assert junction.variants == {}
    assert "CS" in junction.ir_text()
    assert len(junction.diagnostics) == 0 and isinstance(junction.diagnostics, sinew.Diagnostics)


def test_elaboration_limits(root):
    # examples/language/chain.sinew with n = 50: ~150 statements from its loops.
    text = (root / "examples/language/chain.sinew").read_text().replace("param n = 4", "param n = 50")
    assert sinew.compile(text=text, name="chain.sinew")
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=text, name="chain.sinew", expansion_limit=60)
    assert info.value.diagnostics.codes() == ["E0320"]
    assert "--expansion-limit" in str(info.value)
    assert sinew.compile(text=text, name="chain.sinew", expansion_limit=1000)
    big = text.replace("param n = 50", "param n = 20000")
    with pytest.raises(sinew.CompileError) as info:
        sinew.compile(text=big, name="big.sinew", memory_limit_mib=1)
    assert info.value.diagnostics.codes() == ["E0320"] and "1 MiB" in str(info.value)
    with pytest.raises(ValueError):
        sinew.compile(text=text, name="chain.sinew", expansion_limit=0)


# ---- text that is not ASCII or not UTF-8 -------------------------------------------------

def test_a_character_outside_ascii_is_a_compile_error_shown_whole():
    text = "A = JOINT 1 0 0 1\nT = TENDON A \u00e9 10 1e9 0.5\n"
    with pytest.raises(sinew.CompileError) as e:
        sinew.compile(text=text, name="u.sinew")
    d = e.value.diagnostics[0]
    assert d.code == "E0100"
    assert d.message == "unexpected `\u00e9`"       # the whole character, not its first byte
    assert (d.line, d.column, d.length) == (2, 14, 1)
    shown = str(e.value)
    assert "2 | T = TENDON A \u00e9 10 1e9 0.5\n  |              ^ " in shown


def test_a_latin1_byte_is_e0101_and_renders_as_text(tmp_path):
    path = tmp_path / "f.sinew"
    path.write_bytes(b"A = JOINT 1 0 0 1 % caf\xe9\nB = JOINT 2 0 0 1\n")
    with pytest.raises(sinew.CompileError) as e:
        sinew.compile(path)
    d = e.value.diagnostics[0]
    assert d.code == "E0101"
    assert (d.line, d.column) == (1, 24)
    shown = str(e.value)                      # no UnicodeDecodeError
    assert "1 | A = JOINT 1 0 0 1 % caf\ufffd\n  |                        ^ " in shown
    assert "\ufffd" in e.value.diagnostics.json() or "\\ufffd" in e.value.diagnostics.json()
    repr(d), d.message, d.label, d.file
    e.value.diagnostics.sarif()


def test_cli_stderr_is_utf8_for_a_latin1_file(tmp_path):
    import os
    import subprocess
    exe = pathlib.Path(os.environ.get("SINEW_BUILD_DIR", "build/ci")) / "bin/sinew"
    if not exe.exists():
        pytest.skip("no sinew executable at %s" % exe)
    path = tmp_path / "f.sinew"
    path.write_bytes(b"A = JOINT 1 0 0 1 % caf\xe9\n")
    run = subprocess.run([str(exe), "check", str(path)], capture_output=True)
    assert run.returncode != 0
    err = run.stderr.decode("utf-8")          # strict: raises on an invalid byte
    assert "E0101" in err and "caf\ufffd" in err


# ---- option types ------------------------------------------------------------------------

def test_one_str_is_one_warning_flag_or_import_path(tmp_path):
    text = ("param unused = 3 mm\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
            "T = TENDON A B 9 mm 1 GPa 0.5 mm\ncase c { load B (2, 0, 0) N }\n")
    with pytest.raises(sinew.CompileError) as e:   # -Werror, not five E0007s for e, r, r, o, r
        sinew.compile(text=text, lint=True, warnings="error")
    assert "E0007" not in e.value.diagnostics.codes()
    assert "W1010" in e.value.diagnostics.codes()
    quiet = sinew.compile(text=text, lint=True, warnings="no-W1010")
    assert "W1010" not in quiet.diagnostics.codes()
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "mine.sinew").write_text("let my_E = 1 GPa\n")
    text = ("import \"mine.sinew\"\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
            "T = TENDON A B 9 mm my_E 0.5 mm\ncase c { load B (2, 0, 0) N }\n")
    for one in (str(tmp_path / "lib"), tmp_path / "lib"):
        assert sinew.compile(text=text, import_paths=one).element_names == ["T"]
    with pytest.raises(TypeError, match="warnings"):
        sinew.compile(text=text, warnings=[1])
    with pytest.raises(TypeError, match="import_paths"):
        sinew.compile(text=text, import_paths=3)


def test_limits_must_be_positive():
    text = "A = JOINT 0 0 0 1 /GROUNDED\n"
    for bad in (0, -1):
        with pytest.raises(ValueError, match="expansion_limit must be a positive"):
            sinew.compile(text=text, expansion_limit=bad)
        with pytest.raises(ValueError, match="memory_limit_mib must be a positive"):
            sinew.compile(text=text, memory_limit_mib=bad)
    with pytest.raises(TypeError):
        sinew.compile(text=text, expansion_limit="10")


def test_a_huge_int_param_is_sinew_error(junction):
    with pytest.raises(sinew.Error, match="finite"):
        sinew.compile(text=junction_text(), params={"F": 10 ** 400})
    with pytest.raises(sinew.Error, match="finite"):
        junction.solver().solve(params={"F": 10 ** 400})
