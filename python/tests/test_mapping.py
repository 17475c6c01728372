"""The sensor and the elevation map: foothold.scan against `foothold scan`, and
frames taken and fused one by one."""

import json
import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")


@pytest.fixture(scope="module")
def terrain():
    return foothold.terrain("rough", seed=3, size_m=(0.8, 0.4))


def test_scan_equals_the_scan_command(tmp_path, terrain):
    terrain.save(tmp_path / "terrain.csv")
    subprocess.run([CLI, "scan", "--terrain", str(tmp_path / "terrain.csv"), "--seed", "2",
                    "--out", str(tmp_path / "map.csv")], check=True, capture_output=True)
    result = foothold.scan(terrain, seed=2)
    m = result.map
    np.testing.assert_array_equal(m.heights, foothold.Map.load(tmp_path / "map.csv").heights)
    np.testing.assert_array_equal(
        m.certainty, foothold.Map.load(tmp_path / "map.certainty.csv").heights)
    expected = json.loads((tmp_path / "map.json").read_text())
    expected.pop("terrain")
    summary = {k: list(v) if isinstance(v, tuple) else v for k, v in result.summary.items()}
    assert summary == expected


def test_scan_builds_an_accurate_map_with_certainty(terrain):
    result = foothold.scan(terrain, seed=1)
    m, s = result.map, result.summary
    known = ~np.isnan(m.heights)
    assert known.sum() == s["known_cells"] > 1000
    assert result.swept.dtype == bool and result.swept.sum() == s["swept_cells"]
    error = m.heights[known] - terrain.heights[known]
    assert np.sqrt(np.mean(error**2)) == pytest.approx(s["rms_error_m"])
    assert s["rms_error_m"] < 0.005
    # Measured cells have certainty; unknown and inferred ones have none.
    assert (m.certainty[~known] == 0).all()
    assert (m.certainty[known & ~m.inferred] >= 1).all()
    assert m.inferred.sum() == s["holes_filled"]
    other = foothold.scan(terrain, seed=1)
    np.testing.assert_array_equal(other.map.heights, m.heights)
    assert not np.array_equal(foothold.scan(terrain, seed=9).map.heights, m.heights,
                              equal_nan=True)


def test_frames_fused_one_by_one_map_the_terrain(terrain):
    sensor = foothold.Sensor(seed=4)
    emap = foothold.ElevationMap(size=(0.6, 0.4), centre=(0.3, 0.2), sensor=sensor)
    z = float(np.median(terrain.heights)) + 0.06
    points = 0
    for x in np.arange(0.05, 0.5, 0.05 * sensor.frame_period):
        frame = sensor.scan(terrain, (x, 0.2, z, 0.0, 0.0, 0.0))
        assert frame["points"].shape[1] == 3
        emap.integrate(frame["points"], frame["camera_position"])
        points += len(frame["points"])
    assert emap.totals["points_used"] + emap.totals["points_outside"] == points
    m = emap.snapshot(like=terrain)
    assert m.shape == terrain.shape
    known = ~np.isnan(m.heights)
    assert known.sum() > 1000
    error = m.heights[known] - terrain.heights[known]
    assert np.sqrt(np.mean(error**2)) < 0.005
    # The stripe falls ahead of the trunk: nothing is known behind the start.
    assert not known[:, m.x < 0.05].any()
    window = emap.snapshot()
    assert window.shape == (80, 120)


def test_pose_as_a_matrix_equals_the_pose_as_angles(terrain):
    yaw = 0.3
    matrix = np.eye(4)
    matrix[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    matrix[:3, 3] = (0.2, 0.2, 0.07)
    a = foothold.Sensor(seed=1).scan(terrain, matrix)
    b = foothold.Sensor(seed=1).scan(terrain, (0.2, 0.2, 0.07, 0.0, 0.0, yaw))
    np.testing.assert_allclose(a["points"], b["points"], atol=1e-12)


def test_bad_input_raises_input_error(terrain, tmp_path):
    with pytest.raises(foothold.InputError, match=r"map filter 'median' \(expected none or cas"):
        foothold.scan(terrain, filter="median")
    with pytest.raises(foothold.InputError, match="pose: expected"):
        foothold.Sensor().scan(terrain, (0, 0, 0))
    with pytest.raises(foothold.InputError, match="points: expected an n x 3"):
        foothold.ElevationMap().integrate(np.zeros((4, 2)), (0, 0, 0))
    with pytest.raises(foothold.InputError, match="sensor.yaml"):
        foothold.Sensor(tmp_path / "sensor.yaml")
