"""Threads: one shared Model, one Solver per thread, solving at once (the GIL is released),
get exactly the answers of one thread; one Solver shared by threads is serialised, not raced."""
import threading

import sinew

FORCES = [20 + 0.37 * k for k in range(60)]


def solve_sequence(model, forces):
    solver = model.solver(case="I")
    return [solver.solve(forces={"EC": f}).tensions for f in forces]


def run_threads(n, target):
    errors = []
    results = [None] * n

    def work(i):
        try:
            results[i] = target(i)
        except BaseException as e:  # noqa: BLE001 (reported below)
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results


def test_two_solvers_on_two_threads_agree_with_one_thread(finger):
    alone = solve_sequence(finger, FORCES)
    backwards = solve_sequence(finger, FORCES[::-1])
    together = run_threads(2, lambda i: solve_sequence(finger, FORCES if i == 0 else FORCES[::-1]))
    # Same inputs in the same order from the same start: the same floating-point answers.
    assert together[0] == alone
    assert together[1] == backwards


def test_model_solve_and_compile_on_threads(finger, root):
    want = [r.tensions for r in finger.solve_all()]

    def work(i):
        model = sinew.compile(root / "studies/extensor/finger.sinew") if i % 2 else finger
        return [r.tensions for r in model.solve_all()]

    for got in run_threads(4, work):
        assert got == want


def test_one_solver_shared_by_threads_is_serialised(junction):
    solver = junction.solver()
    want = {f: junction.solver().solve(forces={"EC": f}).tensions["CS"] for f in (10.0, 50.0)}

    def work(i):
        f = 10.0 if i % 2 else 50.0
        return [(f, solver.solve(forces={"EC": f}).tensions["CS"]) for _ in range(40)]

    for pairs in run_threads(4, work):
        for f, cs in pairs:
            assert abs(cs - want[f]) < 1e-7
