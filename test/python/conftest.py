"""Shared fixtures of the Python module's tests (run from CTest: PYTHONPATH is the build
tree's python/ folder, SINEW_SOURCE_DIR the source tree)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("SINEW_SOURCE_DIR",
                                   pathlib.Path(__file__).resolve().parents[2]))

# The tutorial's junction (examples/tutorial/3_junction.sinew, test/api/junction.hpp) written
# with its inputs as parameters of the text, so a fresh compile can state any change.
JUNCTION = """param F = 30 N
param E_slip = 1 GPa
O = JOINT (-50, 0, 0) mm 1 mm /GROUNDED
A = JOINT (0, 0, 0) mm 1 mm
C = JOINT ({cx}, 0, 0) mm 1 mm /GROUNDED
R = JOINT (30, 10, 0) mm 1 mm /GROUNDED
U = JOINT (30, -10, 0) mm 1 mm /GROUNDED
LR = TENDON A R ({lr}) 1 GPa 0.5 mm
LU = TENDON A U (norm((30, -10, 0) mm)) 1 GPa 0.5 mm
CS = TENDON A C 30 mm E_slip 0.5 mm
EC = MUSCLE A O 50 mm 1 GPa 0.5 mm law=force_source(F)
case pull {{
  force EC F
  {load}
}}
"""


def junction_text(cx=30, lr="norm((30, 10, 0) mm)", load=None):
    """The junction's text; cx: C's x, mm; lr: LR's rest length expression; load: (x, y, z) N
    on A."""
    extra = "load A (%r, %r, %r) N" % tuple(load) if load is not None else ""
    return JUNCTION.format(cx=cx, lr=lr, load=extra)


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def junction():
    import sinew
    return sinew.compile(text=junction_text(), name="junction.sinew")


@pytest.fixture(scope="session")
def finger():
    import sinew
    return sinew.compile(ROOT / "studies/extensor/finger.sinew")
