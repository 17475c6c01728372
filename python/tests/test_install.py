"""`cmake --install` puts an importable package under the prefix (docs/python.md)."""

import os
import pathlib
import subprocess
import sys

import pytest

BUILD_DIR = os.environ.get("FOOTHOLD_BUILD_DIR")
SITE = os.environ.get("FOOTHOLD_PYTHON_INSTALL_DIR")


@pytest.mark.skipif(not BUILD_DIR or not SITE, reason="run by ctest, which names the build")
def test_the_python_component_installs_into_a_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(prefix), "--component",
                    "python"], check=True, capture_output=True)
    package = prefix / SITE / "foothold"
    assert (package / "__init__.py").exists()
    assert any(p.name.startswith("_foothold.") and p.suffix == ".so" for p in package.iterdir())
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(prefix / SITE)
    printed = subprocess.run(
        [sys.executable, "-c",
         "import foothold; print(foothold.__file__); print(foothold.terrain('flat').shape)"],
        check=True, capture_output=True, text=True, env=env, cwd=tmp_path).stdout.split("\n")
    assert pathlib.Path(printed[0]).is_relative_to(prefix)
    assert printed[1] == "(401, 401)"
