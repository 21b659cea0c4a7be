"""The installed module: `cmake --install` into a temporary prefix, moved elsewhere, imports in
a fresh python (no build tree on its path), finds libsinew.so through its $ORIGIN RPATH and
the stdlib through the library."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

BUILD = os.environ.get("SINEW_BUILD_DIR")
CMAKE = os.environ.get("SINEW_CMAKE", "cmake")

SCRIPT = """
import sinew, sys
assert sinew.__file__.startswith(sys.argv[1]), sinew.__file__
text = ("import materials\\nA = JOINT 0 0 0 1 /GROUNDED\\nB = JOINT 10 0 0 1\\n"
        "T = TENDON A B 9 mm string_E string_r\\ncase c { load B (2, 0, 0) N }\\n")
print(sinew.__version__, sinew.compile(text=text).solve().tensions["T"])
"""


@pytest.mark.skipif(not BUILD, reason="SINEW_BUILD_DIR is not set (CTest sets it)")
def test_install_moves_and_imports(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([CMAKE, "--install", BUILD, "--prefix", str(prefix)], check=True,
                   capture_output=True, text=True)
    moved = tmp_path / "moved"
    shutil.move(str(prefix), str(moved))
    site = moved / "lib" / "python3" / "dist-packages"
    assert (site / "sinew" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", SCRIPT, str(site)], env=env, cwd=tmp_path,
                         check=True, capture_output=True, text=True).stdout.split()
    assert out[0] == __import__("sinew").__version__
    assert float(out[1]) == pytest.approx(2, rel=1e-9)
