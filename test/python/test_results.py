"""Results: numpy arrays (shapes, dtypes, read-only, NaN rows), the report, diagnostics,
solve options and solve_all."""
import numpy as np
import pytest

import sinew


def test_arrays(junction):
    r = junction.solve()
    n, m = len(junction.nodes), len(junction.elements)
    assert r.node_names == junction.node_names and r.element_names == junction.element_names
    for name, shape in (("positions", (n, 3)), ("reactions", (n, 3)), ("contacts", (n, 3)),
                        ("lengths", (m,)), ("rest_lengths", (m,))):
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.shape == shape and a.dtype == np.float64, name
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[0] = 1
    assert r.slack.dtype == np.bool_ and r.slack.shape == (m,)
    assert r.positions is r.positions  # made once
    i = r.node_names.index
    # Grounded nodes keep their places and have reactions; the free junction has none.
    assert tuple(r.positions[i("C")]) == (30, 0, 0)
    assert np.isnan(r.reactions[i("A")]).all()
    assert not np.isnan(r.reactions[i("O")]).any()
    assert r.reactions[i("O")][0] == pytest.approx(-30, abs=1e-6)
    assert np.isnan(r.contacts).all()  # no surfaces
    # Lengths are the distances between the equilibrium positions (straight strands).
    p = r.positions
    for e, info in enumerate(junction.elements):
        a, b = info.path
        assert r.lengths[e] == pytest.approx(np.linalg.norm(p[i(a)] - p[i(b)]), rel=1e-12)
    assert r.element_kinds == [e.kind for e in junction.elements]


def test_equilibrium_from_the_arrays(junction):
    r = junction.solve()
    i = r.node_names.index
    total = np.zeros(3)
    for e, info in enumerate(junction.elements):
        a, b = info.path
        other = b if a == "A" else a
        d = r.positions[i(other)] - r.positions[i("A")]
        total += r.tensions[info.name] * d / np.linalg.norm(d)
    assert np.abs(total).max() < 1e-6
    # The reactions balance: every support force sums to zero (no external load).
    assert np.abs(np.nansum(r.reactions, axis=0)).max() < 1e-6


def test_report(junction):
    r = junction.solve()
    rep = r.report
    assert rep.status == "converged" and rep.solver == "newton" and rep.strategy == "newton"
    assert rep.iterations > 0 and 0 <= rep.residual < 1e-9 and rep.checked
    assert rep.checked_residual < 1e-6
    assert isinstance(rep.worst_node, str) and rep.detail == ""
    assert len(rep.attempts) >= 1
    a = rep.attempts[-1]
    assert a.strategy == "newton" and a.status == "converged" and a.iterations == rep.iterations
    assert "converged" in repr(r)


def test_relax_and_options(junction):
    relaxed = junction.solve(solver="relax", threshold=0.01)
    assert relaxed.converged and relaxed.report.solver == "relax"
    assert relaxed.tensions["CS"] == pytest.approx(junction.solve().tensions["CS"], abs=0.05)
    assert junction.solve(max_iterations=50, case="pull").converged
    with pytest.raises(sinew.Error, match="did you mean `pull`"):
        junction.solve(case="pul")
    with pytest.raises(sinew.Error):
        junction.solve(solver="gauss")
    with pytest.raises(sinew.Error):
        junction.solve(tolerance=-1)
    with pytest.raises(sinew.Error):
        junction.solve().tension("XX")


def test_solve_all(finger):
    results = finger.solve_all()
    assert [r.case for r in results] == finger.cases == ["I", "II", "III"]
    assert all(r.converged for r in results)


def test_diagnostics_of_a_solve_point_at_the_source():
    text = ("A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\nC = JOINT 20 0 0 1\n"
            "T = TENDON A B 10 mm 1 GPa 0.5 mm\ncase c { load B (1, 0, 0) N }\n")
    r = sinew.compile(text=text, name="loose.sinew").solve()
    assert r.converged
    d = r.diagnostics
    assert isinstance(d, sinew.Diagnostics) and d.codes() == ["S7004"]
    assert (d[0].file, d[0].line, d[0].level) == ("loose.sinew", 3, "warning")
    assert "S7004" in str(d) and d.warning_count == 1 and d.error_count == 0
    # Loaded, C has nothing to hold it: not converged, S7001 at C's statement.
    lost = sinew.compile(text=text.replace("load B", "load C"), name="lost.sinew").solve()
    assert not lost.converged and lost.report.status != "converged"
    assert lost.diagnostics.codes()[0] == "S7001" and lost.diagnostics[0].line == 3
    assert lost.diagnostics.error_count >= 1
    assert len(lost.report.attempts) >= 3  # newton's whole ladder was tried
    default = sinew.compile(text=text.replace("case c {", "% {").replace("N }", "N")).solve()
    assert default.case == "default"


def test_moment_arms_and_joint_torques(root):
    # test/golden/cli/moment_arms.sinew: an extensor over a 5 mm pulley at a hinge (r = -5 mm),
    # a straight flexor (r = 13.574 mm); the supports balance the strands' torque.
    text = (root / "test/golden/cli/moment_arms.sinew").read_text()
    r = sinew.compile(text=text, name="moment_arms.sinew").solve()
    assert r.converged
    arms = {a["element"]: a for a in r.moment_arms}
    assert set(arms) == {"EX", "FL"}
    assert arms["EX"]["joint"] == "J" and arms["EX"]["axis_name"] == "flexion"
    assert arms["EX"]["axis"] == pytest.approx((0, 0, -1))
    assert arms["EX"]["moment_arm_mm"] == pytest.approx(-5, rel=1e-6)
    assert arms["FL"]["moment_arm_mm"] == pytest.approx(13.5737, rel=1e-4)
    (t,) = r.joint_torques
    assert t["torque_Nmm"] == pytest.approx(20 * -5 + 10 * 13.5737, rel=1e-4)
    assert t["torque_Nmm"] + t["other_torque_Nmm"] == pytest.approx(0, abs=1e-6)


def test_joint_mechanics_can_be_left_out(root):
    # joint_mechanics=False (model.solve, solve_all, solver): the same equilibrium, no moment
    # arms or torques in the Result.
    model = sinew.compile(str(root / "test/golden/cli/moment_arms.sinew"))
    full = model.solve()
    bare = model.solve(joint_mechanics=False)
    assert full.moment_arms and full.joint_torques
    assert bare.converged and not bare.moment_arms and not bare.joint_torques
    assert bare.tensions == full.tensions
    (every,) = model.solve_all(joint_mechanics=False)
    assert not every.moment_arms and every.tensions == full.tensions
    kept = model.solver(joint_mechanics=False)
    again = kept.solve()
    assert again.converged and not again.moment_arms and not again.joint_torques
    assert again.tensions == pytest.approx(full.tensions, abs=1e-9)
    assert model.solver().solve().moment_arms
