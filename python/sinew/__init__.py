"""sinew: compile and solve tendon-network models from Python.

A thin layer over sinew's public C++ API (libsinew.so, include/sinew/sinew.hpp)::

    import sinew
    model = sinew.compile("examples/tutorial/3_junction.sinew")
    result = model.solve()
    result.tensions["CS"]          # N
    result.positions               # numpy (nodes x 3), mm

    solver = model.solver()        # kept: set up once, warm-started
    solver.solve(forces={"EC": 40}).tensions

Units everywhere: lengths mm, forces N, moduli N/mm^2 (MPa), angles rad. A param or
variant value is a str as the model language writes it ("40mm", "2 GPa") or a number, read
in the unit the param is written in (as `sinew run --set`).

Errors: a mistake in a model raises CompileError (its .diagnostics, str() the text rendering);
a mistake in using the API (an unknown node, element or case name, a wrong kind of element
for a setting, a non-finite value) raises sinew.Error, a ValueError.

Threads: compiling, setting up a solver and solving release the GIL. A Model is immutable and
shared freely; give each thread its own Solver. See docs/python.md.
"""

import os as _os

try:
    from . import _sinew
except ImportError as _e:  # e.g. the source folder python/ on sys.path before the build tree
    raise ImportError(
        "sinew: the compiled module _sinew is not beside %s; import sinew from the build tree "
        "(PYTHONPATH=build/<preset>/python) or an installed copy, not from the source folder "
        "python/ (%s)" % (_os.path.dirname(__file__), _e)) from _e
from ._sinew import (  # noqa: F401  (re-exported)
    Attempt,
    Diagnostic,
    ElementInfo,
    Error,
    Model,
    NodeInfo,
    Note,
    Param,
    Result,
    SolveReport,
    Solver,
)

__version__ = _sinew.version()

# Shown as sinew.X (tracebacks, repr of the types), not sinew._sinew.X.
for _cls in (Attempt, Diagnostic, ElementInfo, Error, Model, NodeInfo, Note, Param, Result,
             SolveReport, Solver):
    _cls.__module__ = __name__
del _cls

__all__ = [
    "__version__", "compile", "Builder", "CompileError", "Diagnostics", "Diagnostic", "Note",
    "Error", "Model", "Solver", "Result", "SolveReport", "Attempt", "NodeInfo", "ElementInfo",
    "Param", "version",
]


def version():
    """The library's version, e.g. "0.1.0" (also sinew.__version__)."""
    return _sinew.version()


class Diagnostics(list):
    """The diagnostics of one compile or solve: a list of Diagnostic, in source order, with
    the CLI's renderers. str() is the text rendering (source lines and carets, then
    "N errors, M warnings")."""

    def __init__(self, raw):
        super().__init__(raw.all())
        self._raw = raw

    @property
    def error_count(self):
        """How many errors (after -W flags)."""
        return self._raw.error_count

    @property
    def warning_count(self):
        """How many warnings."""
        return self._raw.warning_count

    @property
    def errors(self):
        """The diagnostics of level "error"."""
        return [d for d in self if d.level == "error"]

    @property
    def warnings(self):
        """The diagnostics of level "warning"."""
        return [d for d in self if d.level == "warning"]

    def codes(self):
        """The diagnostics' codes, in order, e.g. ["E0201"]."""
        return [d.code for d in self]

    def text(self, color=False):
        """The text rendering (color: ANSI escapes)."""
        return self._raw.text(color)

    def json(self):
        """The diagnostics JSON of docs/cli.md (a str)."""
        return self._raw.json()

    def sarif(self):
        """SARIF 2.1.0 (a str)."""
        return self._raw.sarif()

    def __str__(self):
        return self._raw.text(False)

    def __repr__(self):
        return "Diagnostics(%s)" % list.__repr__(self)


class CompileError(Exception):
    """A model that does not compile (or verify). .diagnostics: the Diagnostics (a list of
    Diagnostic with code, name, level, file, line, column, length, message, notes); str():
    their text rendering."""

    def __init__(self, diagnostics):
        self.diagnostics = diagnostics
        super().__init__(diagnostics.text())

    def __str__(self):
        return self.diagnostics.text()


def _items(values, what, paths=False):
    """A list option (warnings, import_paths): None, one str (one item, not its characters;
    for paths also an os.PathLike), or an iterable of them; anything else is a TypeError."""
    if values is None:
        return []
    one = (str, _os.PathLike) if paths else (str,)
    if isinstance(values, one):
        values = [values]
    elif isinstance(values, (bytes, dict)) or not hasattr(values, "__iter__"):
        raise TypeError("sinew: %s: expected a str or a list of str, got %s"
                        % (what, type(values).__name__))
    out = []
    for v in values:
        if not isinstance(v, one):
            raise TypeError("sinew: %s: expected a str%s, got %s %r"
                            % (what, " or os.PathLike" if paths else "", type(v).__name__, v))
        out.append(_os.fspath(v) if paths else v)
    return out


def _limit(value, what):
    """expansion_limit / memory_limit_mib: a positive int, else TypeError / ValueError."""
    if isinstance(value, bool) or not hasattr(type(value), "__index__"):
        raise TypeError("sinew.compile: %s must be an int, got %s" % (what, type(value).__name__))
    value = value.__index__()
    if not 0 < value < 2 ** 63:
        raise ValueError("sinew.compile: %s must be a positive number (1 or more, below 2**63), "
                         "got %d" % (what, value))
    return value


def _model_or_raise(compiled):
    model, diagnostics = compiled
    if model is None:
        raise CompileError(diagnostics)
    return model


def compile(path=None, *, text=None, name="<string>", params=None, variants=None,
            import_paths=(), warnings=(), lint=False, expansion_limit=10_000_000,
            memory_limit_mib=512):
    """Compiles a model and returns a Model, or raises CompileError.

    path: a file (str or os.PathLike); imports resolve from its folder, then import_paths.
    text, name: source text instead, and the file name diagnostics show (relative imports
    resolve from the working directory).
    params: {name: value} param overrides, a str with a unit ("40mm", "2GPa") or a number read
    in the param's written unit. variants: {name: choice}. import_paths: folders searched
    after the importing file's (a list, or one str or os.PathLike). warnings: -W values
    ("error", "no-W1010", ...; a list, or one str). lint: also run the lint passes (as
    `sinew check`); their findings are model.diagnostics.
    expansion_limit: statements loops and instances may generate; memory_limit_mib: MiB of
    entities they may build (beyond either: CompileError with E0320; raise them only for a
    model that really is that large); each a positive int (else ValueError).

    Warnings of a successful compile are model.diagnostics. Releases the GIL while
    compiling.
    """
    if (path is None) == (text is None):
        raise TypeError("sinew.compile: give a path or text=, not both or neither")
    options = dict(params=params, variants=variants,
                   import_paths=_items(import_paths, "import_paths", paths=True),
                   warnings=_items(warnings, "warnings"), lint=bool(lint),
                   expansion_limit=_limit(expansion_limit, "expansion_limit"),
                   memory_limit_mib=_limit(memory_limit_mib, "memory_limit_mib"))
    if path is not None:
        return _model_or_raise(_sinew.compile_file(_os.fspath(path), **options))
    return _model_or_raise(_sinew.compile_string(text, name, **options))


class Builder(_sinew._Builder):
    """Describes a model programmatically: node, hinge, slider, insertion, bone, strand,
    muscle, sphere, cylinder and load each return the builder, so calls chain. build() writes
    the model as a sinew script (source()) and compiles it, so its diagnostics name the
    caller's entities and point into that script. Units: mm, N, N/mm^2.

        model = (sinew.Builder()
                 .node("L", (-40, 0, 0), "grounded").node("R", (40, 0, 0), "grounded")
                 .node("J", (0, -30, 0))
                 .strand("SL", ["L", "J"]).strand("SR", ["R", "J"])
                 .load("J", (0, -10, 0))
                 .build())

    Loads go into a case named "loaded". A Builder is used by one thread at a time.
    """

    def build(self, *, params=None, variants=None, import_paths=(), warnings=(), lint=False):
        """Compiles source() and returns a Model, or raises CompileError. Options as
        sinew.compile(). Releases the GIL while compiling."""
        return _model_or_raise(self._build(params=params, variants=variants,
                                           import_paths=_items(import_paths, "import_paths",
                                                               paths=True),
                                           warnings=_items(warnings, "warnings"),
                                           lint=bool(lint)))

    def __repr__(self):
        return "<sinew.Builder, %d lines>" % self.source().count("\n")
