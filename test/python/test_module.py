"""The module imports from the build tree, has a version, and documents every function."""
import inspect
import os
import pathlib

import sinew
from sinew import _sinew


def test_imports_from_the_build_tree():
    package = pathlib.Path(sinew.__file__).resolve().parent
    extension = pathlib.Path(_sinew.__file__).resolve()
    assert extension.parent == package
    assert extension.name.startswith("_sinew") and extension.suffix == ".so"
    # From PYTHONPATH (build/<preset>/python), not from the source folder python/.
    source = pathlib.Path(__file__).resolve().parents[2] / "python"
    assert package.parent != source
    pythonpath = os.environ.get("PYTHONPATH", "")
    if pythonpath:
        assert any(pathlib.Path(p).resolve() == package.parent
                   for p in pythonpath.split(os.pathsep) if p)


def test_version():
    assert sinew.__version__ == sinew.version() == _sinew.__version__
    parts = sinew.__version__.split(".")
    assert len(parts) == 3 and all(p.isdigit() for p in parts)


def test_exceptions():
    assert issubclass(sinew.Error, ValueError)
    assert issubclass(sinew.CompileError, Exception)
    assert issubclass(sinew.Diagnostics, list)


def public_callables():
    for name in sinew.__all__:
        obj = getattr(sinew, name)
        if inspect.isclass(obj):
            yield name, obj
            for attr in dir(obj):
                owner = next(c for c in obj.__mro__ if attr in vars(c))
                if not attr.startswith("_") and owner.__module__ != "builtins":
                    yield "%s.%s" % (name, attr), inspect.getattr_static(obj, attr)
        elif callable(obj):
            yield name, obj


def test_every_public_function_has_a_docstring():
    missing = [name for name, obj in public_callables()
               if not (getattr(obj, "__doc__", None) or "").strip()]
    assert not missing, missing


def test_docstrings_state_units():
    for f in (sinew.Model.solve, sinew.Solver.solve, sinew.Solver.set_load,
              sinew.Solver.set_length, sinew.Solver.set_modulus, sinew.Builder.node,
              sinew.Builder.strand, sinew.Builder.muscle, sinew.Result.positions,
              sinew.Result.reactions, sinew.Result.lengths, sinew.Result.tensions):
        doc = f.__doc__
        assert any(u in doc for u in (" N", "mm", "N/mm^2")), (f, doc)
