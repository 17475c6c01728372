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


OUTSIDE = EXAMPLE.parent / "outside_terrains.py"


def _outside_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("outside_terrains", OUTSIDE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_outside_terrains_are_drawn_the_same_and_start_flat():
    import numpy as np

    outside = _outside_module()
    for kind in outside.KINDS:
        a = outside.scene.__wrapped__(kind, 0).heights
        b = outside.scene.__wrapped__(kind, 0).heights
        other = outside.scene.__wrapped__(kind, 1).heights
        assert a.shape == (401, 401) and np.isfinite(a).all(), kind
        assert np.array_equal(a, b), kind
        assert not np.array_equal(a, other), kind
        start = a[:, : int(outside.START_AREA / outside.RESOLUTION)]
        # Flat where the robot starts (a plane across the side slope).
        assert np.ptp(start, axis=1).max() < 1e-9, kind
    slats = outside.scene.__wrapped__("slats", 0).heights
    assert set(np.unique(slats)) == {0.0, -0.04}


def test_outside_terrains_walks_and_writes_every_walk(tmp_path):
    out = tmp_path / "walks.csv"
    printed = subprocess.run(
        [sys.executable, str(OUTSIDE), "--kinds", "slats,tiles", "--scenes", "1", "--planners",
         "heuristic,learned", "--jobs", "2", "--csv", str(out)],
        check=True, capture_output=True, text=True).stdout
    lines = printed.splitlines()
    assert lines[0].split() == ["kind", "heuristic", "learned"]
    assert lines[1].startswith("slats") and lines[2].startswith("tiles")
    import csv

    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 4
    assert {(r["kind"], r["planner"]) for r in rows} == {
        (k, p) for k in ("slats", "tiles") for p in ("heuristic", "learned")}
    for r in rows:
        assert r["map_source"] == "truth"
        assert r["outcome"] in ("completed", "fell", "stopped")
        assert 0.0 <= float(r["mean_slip"]) < 1.0


def test_outside_terrains_walks_on_the_sensors_map(tmp_path):
    out = tmp_path / "walks.csv"
    subprocess.run([sys.executable, str(OUTSIDE), "--kinds", "tiles", "--scenes", "1",
                    "--planners", "learned", "--map-source", "sensor", "--csv", str(out)],
                   check=True, capture_output=True, text=True)
    import csv

    (row,) = list(csv.DictReader(out.open()))
    assert row["kind"] == "tiles" and row["planner"] == "learned"
    assert row["map_source"] == "sensor"
    assert row["fall_cause"] == "" or row["outcome"] == "fell"


def test_outside_terrains_refuses_an_unknown_kind():
    run = subprocess.run([sys.executable, str(OUTSIDE), "--kinds", "lava"], capture_output=True,
                         text=True)
    assert run.returncode != 0 and "unknown kind 'lava'" in run.stderr
