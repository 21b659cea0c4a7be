"""The kept solver: each solve from the compiled case plus the given changes agrees with a
fresh compile stating the same numbers, over many random inputs; keep=True accumulates;
params are recompiled and undone; mistakes are sinew.Error."""
import math
import random

import numpy as np
import pytest

import sinew
from conftest import junction_text


def fresh(**kw):
    params = kw.pop("params", None)
    return sinew.compile(text=junction_text(**kw), name="junction.sinew", params=params).solve()


def same(a, b, tol=1e-7):
    assert a.converged and b.converged
    assert a.element_names == b.element_names
    for name in a.element_names:
        assert a.tensions[name] == pytest.approx(b.tensions[name], abs=tol * 10, rel=tol), name
    assert np.abs(a.positions - b.positions).max() < 1e-6


def test_random_inputs_agree_with_fresh_compiles(junction):
    rng = random.Random(20)
    solver = junction.solver()
    for k in range(120):
        force = rng.uniform(1, 120)
        load = (rng.uniform(-5, 5), rng.uniform(-5, 5), 0.0)
        cx = rng.uniform(28, 34)
        lr = rng.uniform(31, 32.5)
        e_slip = rng.uniform(0.5, 3)
        what = k % 4
        if what == 0:  # a muscle force and a load
            kept = solver.solve(forces={"EC": force}, loads={"A": load})
            want = fresh(load=load, params={"F": "%r N" % force})
        elif what == 1:  # a grounded node moved and a rest length
            kept = solver.solve(positions={"C": (cx, 0, 0)}, rest_lengths={"LR": lr})
            want = fresh(cx=repr(cx), lr="%r mm" % lr)
        elif what == 2:  # a modulus, N/mm^2, against the param in GPa
            kept = solver.solve(moduli={"CS": e_slip * 1000})
            want = fresh(params={"E_slip": "%r GPa" % e_slip})
        else:  # a param through the kept solver (recompiled, set-up kept) and a force
            kept = solver.solve(params={"E_slip": "%r GPa" % e_slip}, forces={"EC": force})
            want = fresh(params={"E_slip": "%r GPa" % e_slip, "F": "%r N" % force})
        assert kept.report.checked
        same(kept, want)
    assert solver.warm_solves >= 110  # warm-started: only the first solve (or so) is cold


def test_each_solve_starts_from_the_compiled_case(junction):
    base = junction.solve()
    solver = junction.solver()
    same(solver.solve(), base)
    pulled = solver.solve(forces={"EC": 60}, loads={"A": (0, 3, 0)}, params={"E_slip": "2GPa"})
    assert pulled.tensions["EC"] == 60
    assert solver.params == {"E_slip": "2GPa"}
    same(solver.solve(), base)  # every change undone, the param too
    assert solver.params == {}
    assert solver.solve(forces={"EC": 45}).tensions["EC"] == 45
    assert solver.solve(loads={"A": (0, 1, 0)}).tensions["EC"] == 30  # the force is back


def test_keep_accumulates(junction):
    solver = junction.solver()
    solver.solve(forces={"EC": 60}, keep=True)
    r = solver.solve(loads={"A": (0, 2, 0)}, keep=True)
    same(r, fresh(load=(0, 2, 0), params={"F": "60 N"}))
    solver.set_modulus("CS", 2000)
    solver.set_param("E_slip", "3 GPa")  # recompiled: the other changes are replayed after it
    assert solver.params == {"E_slip": "3 GPa"}
    r = solver.solve(keep=True)
    same(r, fresh(load=(0, 2, 0), params={"F": "60 N", "E_slip": "2 GPa"}))  # set_modulus wins
    solver.set_param("F", "45 N")  # the kept force change (60 N) still wins over the param
    same(solver.solve(keep=True), r)
    solver.reset()
    assert solver.params == {}
    same(solver.solve(keep=True), junction.solve())


def test_setters_match_solve_arguments(junction):
    a = junction.solver()
    a.set_force("EC", 50)
    a.set_load("A", (1, 2, 0))
    a.set_rest_length("LU", 31.8)
    a.set_position("C", (31, 0, 0))
    b = junction.solver()
    same(a.solve(keep=True), b.solve(forces={"EC": 50}, loads={"A": (1, 2, 0)},
                                     rest_lengths={"LU": 31.8}, positions={"C": (31, 0, 0)}))


def test_lengths_and_activations():
    text = ("A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\nC = JOINT 20 0 0 1 /GROUNDED\n"
            "T = TENDON B C 10 mm 1 GPa 0.5 mm\n"
            "M = MUSCLE A B 10 mm 1 GPa 0.5 mm law=length_actuator\n"
            "case c { length M 9.5 mm }\n")
    model = sinew.compile(text=text)
    solver = model.solver()
    for mm in (9.0, 9.5, 9.9):
        kept = solver.solve(lengths={"M": mm})
        want = sinew.compile(text=text.replace("9.5 mm", "%r mm" % mm)).solve()
        same(kept, want)
    with pytest.raises(sinew.Error, match="length_actuator"):
        solver.solve(lengths={"T": 9})
    with pytest.raises(sinew.Error, match="hill"):
        solver.solve(activations={"M": 0.5})


def test_mistakes_are_errors(junction):
    solver = junction.solver()
    with pytest.raises(sinew.Error, match="did you mean `EC`"):
        solver.solve(forces={"EX": 1})
    with pytest.raises(sinew.Error, match="force_source"):
        solver.solve(forces={"CS": 1})
    with pytest.raises(sinew.Error, match="no node `Q`"):
        solver.solve(loads={"Q": (0, 0, 0)})
    with pytest.raises(sinew.Error, match="grounded"):
        solver.solve(positions={"A": (0, 0, 0)})
    with pytest.raises(sinew.Error):
        solver.solve(loads={"A": (math.nan, 0, 0)})
    with pytest.raises(sinew.Error):
        solver.solve(rest_lengths={"CS": -1})
    with pytest.raises(sinew.Error):
        solver.solve(params={"nope": "3"})
    with pytest.raises(sinew.Error, match="does not compile"):
        solver.solve(params={"E_slip": "3mm"})
    with pytest.raises(sinew.Error):
        solver.set_activation("EC", 2)
    with pytest.raises(sinew.Error, match="did you mean `pull`"):
        junction.solver(case="pul")
    with pytest.raises(TypeError):
        solver.solve(loads={"A": (1, 2)})
    assert isinstance(sinew.Error("x"), ValueError)
    same(solver.solve(), junction.solve())  # still usable, and back to the compiled case


def test_a_param_that_changes_the_shape_is_an_error():
    text = ("param n = 2\nA = JOINT 0 0 0 1 /GROUNDED\n"
            "for i in 1..n { N[i] = JOINT (10 * i, 0, 0) mm 1 mm\n"
            "  T[i] = TENDON A N[i] (10 * i) mm 1 GPa 0.5 mm }\n"
            "case c { load N[1] (1, 0, 0) N }\n")
    model = sinew.compile(text=text)
    solver = model.solver()
    with pytest.raises(sinew.Error, match="shape"):
        solver.solve(params={"n": 3})
    assert solver.solve().converged


def test_warm_start_off(junction):
    solver = junction.solver(warm_start=False)
    for f in (10.0, 20.0, 30.0):
        r = solver.solve(forces={"EC": f})
        same(r, fresh(params={"F": "%r N" % f}))
    assert r.report.strategy == "newton (kept)"  # the set-up reused, from the start geometry
    warm = junction.solver()
    warm.solve()
    assert warm.solve().report.strategy == "newton (warm)"


def test_params_in_any_unit_go_back_to_their_compiled_values():
    # Params written in a product of units, an inverse unit and a named unit: each set by a
    # solve and set back by the next.
    text = ("param k = 2 N * 3 mm\nparam inv = 2 / (1 mm)\nparam E = 1 GPa\n"
            "param a = 30 deg\nlet use = k * inv * cos(a) / cos(30 deg)\n"
            "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
            "T = TENDON A B 10 mm E 0.5 mm\ncase c { load B (use, 0 N, 0 N) }\n")
    model = sinew.compile(text=text)
    solver = model.solver()
    base = solver.solve()
    assert base.tensions["T"] == pytest.approx(12, rel=1e-9)
    changed = solver.solve(params={"k": "3 N * 1 mm", "inv": "1 / (1 mm)", "E": 2, "a": 60})
    assert changed.tensions["T"] == pytest.approx(3 * 0.5 / math.cos(math.pi / 6), rel=1e-9)
    assert set(solver.params) == {"k", "inv", "E", "a"}
    same(solver.solve(), base)
    assert solver.params == {}


def test_bools_are_not_numbers(junction):
    solver = junction.solver()
    with pytest.raises(TypeError, match="bool"):
        solver.solve(forces={"EC": True})
    with pytest.raises(TypeError, match="bool"):
        solver.solve(loads={"A": (True, 0, 0)})
    with pytest.raises(TypeError, match="bool"):
        solver.solve(rest_lengths={"CS": False})
    with pytest.raises(TypeError, match="bool"):
        solver.set_force("EC", True)
    with pytest.raises(TypeError, match="bool"):
        solver.set_load("A", (0, False, 0))
    with pytest.raises(TypeError, match="bool"):
        solver.solve(params={"F": True})      # as before: a bool param is a TypeError
    with pytest.raises(TypeError):
        solver.solve(forces={"EC": "10"})
    with pytest.raises(sinew.Error, match="finite"):
        solver.solve(forces={"EC": 10 ** 400})
    assert solver.solve(forces={"EC": 40}).converged   # ints and floats still are
    assert solver.solve(forces={"EC": np.float64(40.5)}).converged


def test_relax_reports_its_strategy_and_attempt(junction):
    r = junction.solve(solver="relax")
    assert r.report.solver == "relax"
    assert r.report.strategy == "relax"
    assert len(r.report.attempts) == 1
    a = r.report.attempts[0]
    assert (a.strategy, a.status, a.iterations) == ("relax", r.report.status,
                                                    r.report.iterations)


def test_the_wrong_law_message_reads(junction):
    with pytest.raises(sinew.Error, match="only a hill element takes an activation"):
        junction.solver().set_activation("EC", 0.5)
    with pytest.raises(sinew.Error, match="only a force_source element takes a force"):
        junction.solver().set_force("CS", 1)
