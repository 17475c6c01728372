"""The example of docs/python.md runs and draws its figure."""

import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "plot_footholds.py"


def test_plot_footholds_writes_a_png(tmp_path):
    out = tmp_path / "footholds.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    printed = subprocess.run([sys.executable, str(EXAMPLE), str(out)], check=True,
                             capture_output=True, text=True, env=env).stdout
    assert "14 searches" in printed
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 20000  # a drawn figure, not an empty canvas
