"""Result.sensitivities (issue 18 item 4): the tutorial's junction, its params F (a muscle
force, N) and E_slip (a modulus, in GPa in the text, differentiated per N/mm^2), against
central differences of full re-solves of the model compiled with the param changed."""
import pytest

import sinew
from conftest import junction_text


def solve(params=None, **kw):
    model = sinew.compile(text=junction_text(), name="junction.sinew", params=params or {})
    return model.solve(tolerance=1e-11, **kw)


def outputs(r):
    out = {"tension:" + e: t for e, t in r.tensions.items()}
    for i, name in enumerate(r.node_names):
        for axis, v in zip("xyz", r.positions[i]):
            out[f"position:{name}.{axis}"] = v
    return out


def test_sensitivities_against_resolves():
    r = solve(sensitivities=True)
    assert r.converged and r.sensitivities_note == ""
    rows = {(s["output"], s["parameter"]): s for s in r.sensitivities}
    assert {"F", "E_slip", "force:EC", "modulus:CS"} <= {p for _, p in rows}
    for name, value, text in (("F", 30.0, "{} N"), ("E_slip", 1000.0, "{} MPa")):
        h = 1e-4 * value
        plus = outputs(solve({name: text.format(repr(value + h))}))
        minus = outputs(solve({name: text.format(repr(value - h))}))
        for out in ("tension:LR", "tension:LU", "tension:CS", "position:A.x", "position:A.y"):
            s = rows[(out, name)]
            fd = (plus[out] - minus[out]) / (2 * h)
            assert s["derivative"] == pytest.approx(fd, rel=1e-6, abs=1e-9), (out, name)
            if out.startswith("tension:"):
                assert s["elasticity"] is not None, (out, name)
            if s["elasticity"] is not None:
                assert s["elasticity"] == pytest.approx(s["derivative"] * value / s["output_value"])
    # F sets EC's force, so the param and the muscle force move every output alike.
    assert rows[("tension:LR", "F")]["derivative"] == pytest.approx(
        rows[("tension:LR", "force:EC")]["derivative"], rel=1e-6)
    assert rows[("tension:LR", "F")]["unit"] == "N/N"


def test_no_sensitivities_unless_asked_or_converged():
    assert solve().sensitivities == []
    r = solve(sensitivities=True, max_iterations=1)
    assert not r.converged and r.sensitivities == [] and "did not converge" in r.sensitivities_note
