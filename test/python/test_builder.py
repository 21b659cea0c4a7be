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
        b.node("N1", (float("nan"), 0, 0))
    with pytest.raises(sinew.Error, match="floating"):
        b.node("N1", (0, 0, 0), "floating")
    with pytest.raises(sinew.Error):
        b.strand("S2", ["A"], 10, 1000, 0.5)
    with pytest.raises(sinew.Error, match="kind"):
        b.strand("S3", ["A", "A"], 10, 1000, 0.5, "rope")


def test_build_options():
    model = v_cable().build(lint=True, warnings=["no-W1010"])
    assert model.solve().converged
    with pytest.raises(sinew.CompileError):
        v_cable().build(params={"nope": "1"})


# ---- names are checked at the call --------------------------------------------------------

BAD_NAMES = ["Z = JOINT (0,0,0) mm 1 mm /GROUNDED\nQ", "let", "case", "for", "JOINT", "bone",
             "mm", "N", "pi", "true", "load", "J[1]", "A%b", "a;b", "my node", "1A", "",
             "J\u00e9", "radial.A"]


@pytest.mark.parametrize("bad", BAD_NAMES)
def test_a_name_that_is_not_a_plain_name_is_refused_at_the_call(bad):
    b = sinew.Builder().node("L", (-40, 0, 0), "grounded").node("J", (0, -30, 0))
    before = b.source()
    calls = [
        lambda: b.node(bad, (1, 0, 0)),
        lambda: b.hinge(bad, (1, 0, 0), (0, 0, 1)),
        lambda: b.slider(bad, (1, 0, 0), (1, 0, 0)),
        lambda: b.insertion(bad, "BN", 0.5),
        lambda: b.insertion("I", bad, 0.5),
        lambda: b.bone(bad, "L", "J"),
        lambda: b.bone("BN", bad, "J"),
        lambda: b.strand(bad, ["L", "J"]),
        lambda: b.strand("S", ["L", bad], 10),
        lambda: b.strand("S", ["L", "J"], wraps=[bad or "my node"]),  # "": no wrap there
        lambda: b.muscle(bad, "L", "J", 10),
        lambda: b.muscle("M", bad, "J", 10),
        lambda: b.muscle("M", "L", bad, 10),
        lambda: b.sphere(bad, (0, 0, 0), 5),
        lambda: b.cylinder(bad, (0, 0, 0), (0, 0, 1), 5),
        lambda: b.load(bad, (0, 1, 0)),
    ]
    for call in calls:
        with pytest.raises(sinew.Error) as e:
            call()
        assert "`" in str(e.value)
    assert b.source() == before               # nothing was written


def test_the_injection_builds_no_extra_node():
    b = sinew.Builder()
    with pytest.raises(sinew.Error, match=r"node `Z = JOINT .*\\nQ`: the name is not a name"):
        b.node("Z = JOINT (0,0,0) mm 1 mm /GROUNDED\nQ", (1, 0, 0))
    with pytest.raises(sinew.Error, match="node `let`: the name is a keyword"):
        b.node("let", (1, 0, 0))
    with pytest.raises(sinew.Error, match="node `mm`: the name is a unit"):
        b.node("mm", (1, 0, 0))
    with pytest.raises(sinew.Error, match=r"strand `S`: its path's node `J\[1\]` is not a name"):
        b.strand("S", ["L", "J[1]"], 10)


def test_plain_names_still_pass():
    model = (sinew.Builder().node("_a1", (-40, 0, 0), "grounded").node("Joint2", (40, 0, 0),
                                                                         "grounded")
             .node("mm2", (0, -30, 0)).strand("pin", ["_a1", "mm2"], modulus=2e6)
             .strand("Bone_", ["Joint2", "mm2"], modulus=2e6).load("mm2", (0, -10, 0)).build())
    assert model.solve().converged


# ---- rest lengths and the reasons for a missing start length -----------------------------

def test_a_negative_or_nan_rest_length_is_an_error():
    b = sinew.Builder().node("L", (-40, 0, 0), "grounded").node("J", (0, -30, 0))
    for bad in (-5, float("nan"), float("-inf")):
        with pytest.raises(sinew.Error, match="strand `S`: rest length"):
            b.strand("S", ["L", "J"], bad)
    assert "S = " not in b.source()


def test_a_missing_start_length_says_why():
    b = (sinew.Builder().node("L", (-40, 0, 0), "grounded").node("J", (0, -30, 0))
         .node("K", (-40, 0, 0)).bone("BN", "L", "J").insertion("I", "BN", 0.5))
    with pytest.raises(sinew.Error, match=r"unknown node `Q`"):
        b.strand("S", ["L", "Q"])
    with pytest.raises(sinew.Error, match=r"unknown node `j` \(did you mean `J`\?\)"):
        b.strand("S", ["L", "j"])
    with pytest.raises(sinew.Error, match="a path needs at least two nodes, got 1"):
        b.strand("S", ["L"])
    with pytest.raises(sinew.Error, match="zero length"):
        b.strand("S", ["L", "K"])
    with pytest.raises(sinew.Error, match="`I` is an insertion"):
        b.strand("S", ["L", "I"])
    with pytest.raises(sinew.Error, match="bone `B2`: its ends `L` and `K` coincide"):
        b.bone("B2", "L", "K")
    with pytest.raises(sinew.Error, match="bone `B3`: unknown node `Q`"):
        b.bone("B3", "L", "Q")
    b.strand("S", ["L", "I"], 30)             # a rest length given: the insertion is fine
    b.strand("S2", ["L", "Later"], 30)        # ... and so is a node named before it is given
    assert "S2 = TENDON L Later 30 mm" in b.source()
