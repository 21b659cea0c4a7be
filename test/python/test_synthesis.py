"""examples/synthesis/synthesis.py, small: the hidden topology ranks first."""
import importlib.util
import io
import contextlib


def load(root):
    spec = importlib.util.spec_from_file_location(
        "synthesis", root / "examples/synthesis/synthesis.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_synthesis_recovers_the_hidden_candidate(root):
    synthesis = load(root)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        ranked = synthesis.main(["--grid", "3", "--top", "5"])
    err, best, place = ranked[0]
    assert best.topology == synthesis.HIDDEN[0]
    assert err < 0.05  # N: the target is rounded to 0.1 N
    assert abs(place["xC"] - synthesis.HIDDEN[1]["xC"]) < 1.0
    assert abs(place["yG"] - synthesis.HIDDEN[1]["yG"]) < 0.5
    assert len(ranked) == 16
    text = out.getvalue()
    assert "rank" in text and "does not hold" not in text.split("best:")[1]
    assert "kept solves" in text


def test_synthesis_reads_a_target_table(root, tmp_path):
    synthesis = load(root)
    table = tmp_path / "target.csv"
    table.write_text("case,element,tension_N\nI,EC,25\nI,CD,25\nI,AC,25\n"
                     "II,CD,0\nIII,CD,25\nIII,AC,25\n")
    with contextlib.redirect_stdout(io.StringIO()):
        ranked = synthesis.main(["--target", str(table), "--grid", "2"])
    assert all(len(r) == 3 for r in ranked)
