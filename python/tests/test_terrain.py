"""foothold.terrain and foothold.scene: every generator, seeded, as the CLI makes it."""

import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")

DEFAULT_SIZE = {"flat": 2.0, "rough": 2.0, "rocky": 1.5, "stairs": (2.0, 1.0)}


def test_names_are_the_cli_names():
    help_text = subprocess.run([CLI, "terrain", "--help"], check=True, capture_output=True,
                               text=True).stdout
    assert len(foothold.terrain_kinds()) == 10
    assert len(foothold.terrain_families()) == 10
    for name in foothold.terrain_kinds() + foothold.terrain_families():
        assert name in help_text


@pytest.mark.parametrize("kind", ["flat", "slope", "step-edge", "step-base", "hole", "hill",
                                  "ridge", "rough", "rocky", "stairs"])
def test_every_kind_has_the_documented_layout(kind):
    m = foothold.terrain(kind)
    w, h = DEFAULT_SIZE.get(kind, 0.5), DEFAULT_SIZE.get(kind, 0.5)
    if isinstance(w, tuple):
        w, h = w
    assert m.shape == (round(h / 0.005) + 1, round(w / 0.005) + 1)
    assert m.origin == (0.0, 0.0)
    assert np.isfinite(m.heights).all()


@pytest.mark.parametrize("kind", ["rough", "rocky"])
def test_seeded_kinds_are_deterministic_and_differ_by_seed(kind):
    a = foothold.terrain(kind, seed=7, size_m=(0.6, 0.4) if kind == "rough" else None)
    b = foothold.terrain(kind, seed=7, size_m=(0.6, 0.4) if kind == "rough" else None)
    c = foothold.terrain(kind, seed=8, size_m=(0.6, 0.4) if kind == "rough" else None)
    np.testing.assert_array_equal(a.heights, b.heights)
    assert not np.array_equal(a.heights, c.heights)


def test_knobs_shape_the_terrain():
    m = foothold.terrain("hill", size_m=(0.3, 0.2), resolution=0.01, origin=(1, 2),
                         height=0.03, feature_size=0.05, centre=(1.1, 2.05))
    assert m.shape == (21, 31)
    assert m.resolution == 0.01
    assert m.origin == (1.0, 2.0)
    assert np.nanmax(m.heights) == pytest.approx(0.03, abs=1e-3)
    row, col = np.unravel_index(np.argmax(m.heights), m.shape)
    assert m.cell_centre(row, col) == pytest.approx((1.1, 2.05))
    yawed = foothold.terrain("slope", yaw_deg=90)
    assert not np.array_equal(yawed.heights, foothold.terrain("slope").heights)


@pytest.mark.parametrize("family", ["stones-deep", "rubble", "mixed"])
def test_family_maps_equal_the_cli_files_and_are_seeded(tmp_path, family):
    out = tmp_path / "scene.csv"
    subprocess.run([CLI, "terrain", "--family", family, "--seed", "3", "--out", str(out)],
                   check=True, capture_output=True)
    m = foothold.terrain(family=family, seed=3)
    np.testing.assert_array_equal(m.heights, foothold.Map.load(out).heights)
    assert not np.array_equal(m.heights, foothold.terrain(family=family, seed=4).heights)


def test_scene_carries_start_path_and_parameters():
    s = foothold.scene("slope", seed=2)
    assert s.family == "slope"
    assert s.path == "forward 0.6"
    assert s.start == pytest.approx((0.30, 0.50, s.start[2]))
    assert 5.0 <= s.parameters["slope_deg"] <= 15.0
    np.testing.assert_array_equal(s.map.heights, foothold.terrain(family="slope", seed=2).heights)


def test_bad_requests_raise_the_messages():
    with pytest.raises(foothold.InputError, match="give kind=KIND or family=NAME"):
        foothold.terrain()
    with pytest.raises(foothold.InputError, match="exclude each other"):
        foothold.terrain("flat", family="rough")
    with pytest.raises(foothold.InputError, match="height does not apply to family"):
        foothold.terrain(family="rough", height=0.02)
    with pytest.raises(foothold.InputError, match="unknown terrain kind 'bogus'"):
        foothold.terrain("bogus")
    with pytest.raises(foothold.InputError, match="bogus"):
        foothold.scene("bogus")
    with pytest.raises(foothold.InputError):
        foothold.terrain("rocky", height=0.02)  # rocky takes no height
