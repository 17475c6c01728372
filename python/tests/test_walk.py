"""foothold.walk: a simulated walk, against what `foothold walk` writes."""

import csv
import json
import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")

# Wall-clock numbers differ between any two runs.
TIMING_KEYS = {"wall_time_s", "real_time_factor"}


@pytest.fixture(scope="module")
def cli_walk(tmp_path_factory):
    out = tmp_path_factory.mktemp("walk")
    subprocess.run([CLI, "walk", "--kind", "rough", "--planner", "heuristic", "--seed", "1",
                    "--path", "forward 0.2", "--out", str(out)], check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def python_walk():
    return foothold.walk(kind="rough", planner="heuristic", seed=1, path="forward 0.2")


def test_summary_equals_the_walk_command(cli_walk, python_walk):
    expected = json.loads((cli_walk / "summary.json").read_text())
    summary = python_walk.summary
    assert set(summary) == set(expected)
    for key in set(expected) - TIMING_KEYS:
        assert summary[key] == expected[key], key
    assert summary["completed"] and not summary["fell"]
    assert summary["planner"] == "heuristic" and summary["seed"] == 1 and summary["seeded"]


def test_tables_equal_the_walk_command_files(cli_walk, python_walk):
    trajectory = python_walk.trajectory
    expected = np.genfromtxt(cli_walk / "trajectory.csv", delimiter=",", names=True)
    assert trajectory.dtype.names == expected.dtype.names
    for name in expected.dtype.names:
        np.testing.assert_array_equal(trajectory[name], expected[name], err_msg=name)
    assert trajectory["LF_contact"].dtype == bool
    stances = python_walk.stances
    with open(cli_walk / "stances.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(stances) == len(rows) == python_walk.summary["stances"]
    assert list(stances["leg"]) == [r["leg"] for r in rows]
    for name in ("start_time", "K1", "K3", "Q", "target_x", "slip"):
        np.testing.assert_array_equal(stances[name], [float(r[name]) for r in rows], err_msg=name)
    np.testing.assert_array_equal(stances["searched"], [r["searched"] == "1" for r in rows])
    slips = stances["slip"][~np.isnan(stances["slip"])]
    assert python_walk.summary["mean_slip"] == pytest.approx(slips.mean())


def test_walk_on_a_map_writes_the_result_files(tmp_path):
    flat = foothold.terrain("flat", size_m=(1.2, 1.0))
    w = foothold.walk(flat, planner="nominal", seed=2, path="forward 0.1")
    assert w.summary["completed"]
    assert w.trajectory["x"][-1] - w.trajectory["x"][0] == pytest.approx(0.1, abs=0.03)
    w.write(tmp_path / "out")
    for name in ("trajectory.csv", "stances.csv", "summary.json"):
        assert (tmp_path / "out" / name).stat().st_size > 0
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["seed"] == 2


def test_unseeded_walks_report_their_seed():
    w = foothold.walk(kind="flat", path="forward 0.05", record_trajectory=False)
    assert not w.summary["seeded"] and isinstance(w.summary["seed"], int)
    assert len(w.trajectory) == 0


def test_walk_errors_raise_input_error():
    with pytest.raises(foothold.InputError, match="walk: give terrain"):
        foothold.walk()
    with pytest.raises(foothold.InputError, match="exclude each other"):
        foothold.walk(foothold.terrain("flat"), kind="flat")
    with pytest.raises(foothold.InputError, match="planner: 'bogus' is not nominal"):
        foothold.walk(kind="flat", planner="bogus")
    with pytest.raises(foothold.InputError, match="map-source: 'x' is not one of truth, sensor"):
        foothold.walk(kind="flat", map_source="x")
    with pytest.raises(foothold.InputError, match="jump"):
        foothold.walk(kind="flat", path="jump 2")
