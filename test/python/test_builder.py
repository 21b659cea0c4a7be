"""sinew.Builder: the C++ Builder mirrored; chained calls, closed forms, diagnostics naming
the caller's entities."""
import pytest

import sinew


def v_cable():
    # Two stiff strands from (-40, 0, 0) and (40, 0, 0) meet at J, 30 mm below; 10 N down:
    # T = 10 / (2 cos t), tan t = 40 / 30.
    return (sinew.Builder()
            .node("L", (-40, 0, 0), "grounded")
            .node("R", (40, 0, 0), "grounded")
            .node("J", (0, -30, 0))
            .strand("SL", ["L", "J"], 0, 2e6, 0.5)
            .strand("SR", ["R", "J"], modulus=2e6)
            .load("J", (0, -10, 0)))


def test_v_cable_closed_form():
    b = v_cable()
    assert isinstance(b, sinew.Builder)
    model = b.build()
    assert model.cases == ["loaded"]
    r = model.solve()
    assert r.converged
    assert r.tensions["SL"] == pytest.approx(10 / (2 * 0.6), rel=1e-4)
    assert r.tensions["SR"] == pytest.approx(r.tensions["SL"], rel=1e-9)
    assert "SL = TENDON L J 50 mm 2000000 MPa 0.5 mm" in b.source()


def test_calls_return_the_builder():
    b = sinew.Builder()
    assert b.node("A", (0, 0, 0), "grounded") is b
    for call in (lambda: b.hinge("H", (1, 0, 0), (0, 0, 1)),
                 lambda: b.slider("S", (2, 0, 0), (1, 0, 0)),
                 lambda: b.node("B", (10, 0, 0), "grounded", 2.0),
                 lambda: b.bone("BN", "A", "B"),
                 lambda: b.insertion("I", "BN", 0.5),
                 lambda: b.strand("T", ["A", "I"], 5, 1000, 0.5),
                 lambda: b.muscle("M", "A", "B", 10),
                 lambda: b.sphere("SP", (0, 5, 0), 1),
                 lambda: b.cylinder("CY", (0, -5, 0), (0, 0, 1), 1),
                 lambda: b.load("B", (1, 0, 0))):
        assert call() is b
    text = b.source()
    assert text.startswith("% written by sinew::Builder")
    assert "/HINGE" in text and "/SLIDER" in text and "bone=BN" in text and "SPHERE" in text


def test_wraps_bones_and_insertions():
    b = (sinew.Builder()
         .node("O", (0, 0, 0), "grounded").node("T", (60, 0, 0), "grounded")
         .bone("BN", "O", "T").insertion("I", "BN", 0.5)
         .node("A", (-10, -40, 0), "grounded").node("C", (10, -40, 0))
         .cylinder("P", (0, 0, 0), (0, 0, 1), 10)
         .strand("ROPE", ["A", "C"], 150, 1000, 0.5, "tendon", ["P"])
         .load("C", (0, -20, 0)))
    model = b.build()
    assert len(model.elements) == 2
    r = model.solve()
    assert r.converged
    assert r.tensions["ROPE"] == pytest.approx(20, rel=1e-6)


def test_mistakes():
    b = sinew.Builder().node("A", (0, 0, 0), "grounded").strand("S", ["A", "Bx"], 10, 1000, 0.5)
    with pytest.raises(sinew.CompileError) as info:
        b.build()
    d = info.value.diagnostics[0]
    assert "Bx" in d.message and d.file == "<builder>" and d.line is not None
    assert "Bx" in str(info.value)
    with pytest.raises(sinew.Error):
        b.node("N", (float("nan"), 0, 0))
    with pytest.raises(sinew.Error, match="floating"):
        b.node("N", (0, 0, 0), "floating")
    with pytest.raises(sinew.Error):
        b.strand("S2", ["A"], 10, 1000, 0.5)
    with pytest.raises(sinew.Error, match="kind"):
        b.strand("S3", ["A", "A"], 10, 1000, 0.5, "rope")


def test_build_options():
    model = v_cable().build(lint=True, warnings=["no-W1010"])
    assert model.solve().converged
    with pytest.raises(sinew.CompileError):
        v_cable().build(params={"nope": "1"})
