"""foothold.coefficients and foothold.descriptors: closed forms and the CLI's table."""

import csv
import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")

# The 8 neighbours as (dx, dy) in cells: columns run along x, rows along y.
RING = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)]


def angle_between(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))


@pytest.mark.parametrize("a, b, foot_dir", [(0.4, -0.9, (0.0, 0.0, -1.0)),
                                            (-1.2, 0.25, (0.3, -0.2, -1.0)),
                                            (0.05, 0.6, (-0.5, 0.1, -0.4))])
def test_tilted_plane_has_the_closed_form_coefficients(a, b, foot_dir):
    res, origin = 0.01, (0.3, -0.2)
    rows, cols = 8, 11
    x = origin[0] + res * np.arange(cols)
    y = origin[1] + res * np.arange(rows)
    m = foothold.Map(a * x[np.newaxis, :] + b * y[:, np.newaxis] + 0.1, resolution=res,
                     origin=origin)
    nominal = (0.35, -0.16)
    k = foothold.coefficients(m, foot_dir=foot_dir, nominal=nominal)
    assert set(k) == {"K1", "K2", "K3", "K4"}
    inner = (slice(1, -1), slice(1, -1))
    expected_k2 = sum(abs(a * dx * res + b * dy * res) for dx, dy in RING)
    np.testing.assert_allclose(k["K1"][inner], 0.0, atol=1e-12)
    np.testing.assert_allclose(k["K2"][inner], expected_k2, rtol=1e-9)
    np.testing.assert_allclose(k["K3"][inner], angle_between(foot_dir, (-a, -b, 1.0)), atol=1e-9)
    xx, yy = np.meshgrid(x, y)
    np.testing.assert_allclose(k["K4"], np.hypot(xx - nominal[0], yy - nominal[1]), atol=1e-12)
    # The border lacks neighbours: K1 and K2 are undefined there.
    assert np.isnan(k["K1"][0, :]).all() and np.isnan(k["K2"][:, -1]).all()


def test_step_edge_is_positive_on_top_and_negative_at_the_base():
    heights = np.zeros((7, 8))
    heights[:, 4:] = 0.03  # high for columns >= 4, i.e. larger x
    k = foothold.coefficients(foothold.Map(heights), nominal=(0, 0))
    assert k["K1"][3, 4] == pytest.approx(0.09)
    assert k["K1"][3, 3] == pytest.approx(-0.09)


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def test_equal_to_the_features_command_file(tmp_path):
    terrain = foothold.terrain("rough", seed=5, size_m=(0.3, 0.2))
    heights = terrain.heights
    heights[10, 20:24] = np.nan  # unknown cells spread NaN to their neighbours
    terrain.save(tmp_path / "map.csv")
    certainty = np.full(terrain.shape, 4.0)
    certainty[::3, ::5] = 1.0
    foothold.Map(certainty).save(tmp_path / "certainty.csv")
    out = tmp_path / "features.csv"
    subprocess.run([CLI, "features", "--map", str(tmp_path / "map.csv"), "--foot-dir",
                    "0.2,-0.1,-1", "--nominal", "0.12,0.07", "--descriptors", "--certainty",
                    str(tmp_path / "certainty.csv"), "--out", str(out)],
                   check=True, capture_output=True)
    table = read_table(out)
    rows, cols = terrain.shape
    assert (table["i"].reshape(rows, cols)[:, 0] == np.arange(rows)).all()
    k = foothold.coefficients(terrain, foot_dir=(0.2, -0.1, -1), nominal=(0.12, 0.07))
    for name in ("K1", "K2", "K3", "K4"):
        np.testing.assert_array_equal(k[name], table[name].reshape(rows, cols), err_msg=name)
    d = foothold.descriptors(terrain, certainty=certainty)
    assert list(d) == foothold.descriptor_names()
    for name, values in d.items():
        np.testing.assert_array_equal(values, table[name].reshape(rows, cols), err_msg=name)
    # The map's own certainty layer is used when none is given.
    terrain.certainty = certainty
    np.testing.assert_array_equal(foothold.descriptors(terrain)["certainty"], d["certainty"])
    assert np.nanmax(foothold.descriptors(terrain, certainty=False)["certainty"]) == 0.0


def test_bad_foot_direction_raises_the_cli_message():
    m = foothold.Map(np.zeros((4, 4)))
    with pytest.raises(foothold.InputError, match="foot_dir: the foot motion must be a non-zero"):
        foothold.coefficients(m, foot_dir=(0, 0, 0), nominal=(0, 0))
    with pytest.raises(foothold.InputError, match="nominal: expected a sequence of 2"):
        foothold.coefficients(m, nominal=(0, 0, 1))
    with pytest.raises(foothold.InputError, match="foot_radius"):
        foothold.descriptors(m, foot_radius=1.0)
