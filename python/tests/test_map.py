"""foothold.Map: the grid convention, the numpy views and the map files."""

import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")


def plane_map(a=0.3, b=-0.7, rows=9, cols=13, resolution=0.01, origin=(0.2, -0.1)):
    """A map of z = a*x + b*y on the documented grid: rows along y, columns along x."""
    x = origin[0] + resolution * np.arange(cols)
    y = origin[1] + resolution * np.arange(rows)
    heights = a * x[np.newaxis, :] + b * y[:, np.newaxis]
    return foothold.Map(heights, resolution=resolution, origin=origin), heights


def map_with_holes():
    rng = np.random.default_rng(4)
    heights = rng.uniform(-0.05, 0.12, size=(17, 23))
    heights[3, 5] = np.nan
    heights[0, :4] = np.nan
    heights[16, 22] = np.nan
    return foothold.Map(heights, resolution=0.004, origin=(1.5, -2.25)), heights


def test_rows_run_along_y_and_columns_along_x():
    m, heights = plane_map()
    assert m.shape == heights.shape == (9, 13)
    assert m.cell_centre(2, 5) == pytest.approx((0.2 + 5 * 0.01, -0.1 + 2 * 0.01))
    assert m.cell_at(0.2 + 5 * 0.01, -0.1 + 2 * 0.01) == (2, 5)
    assert m.cell_at(-5.0, 0.0) is None
    np.testing.assert_allclose(m.x, 0.2 + 0.01 * np.arange(13))
    np.testing.assert_allclose(m.y, -0.1 + 0.01 * np.arange(9))
    # Bilinear interpolation reproduces the plane between cell centres.
    assert m.height_at(0.2537, -0.0612) == pytest.approx(0.3 * 0.2537 - 0.7 * -0.0612, abs=1e-12)
    left, right, bottom, top = m.extent
    assert (left, right) == pytest.approx((0.195, 0.325))
    assert (bottom, top) == pytest.approx((-0.105, -0.015))


def test_heights_are_a_writable_view_of_the_map():
    m, heights = plane_map()
    view = m.heights
    np.testing.assert_array_equal(view, heights)
    view[4, 6] = 1.25
    assert m.heights[4, 6] == 1.25
    assert np.shares_memory(m.heights, view)
    # The map copied the array it was built from.
    assert heights[4, 6] != 1.25


@pytest.mark.parametrize("extension", [".csv", ".png"])
def test_round_trip_through_every_map_format_keeps_nan_and_geometry(tmp_path, extension):
    m, heights = map_with_holes()
    path = tmp_path / ("map" + extension)
    m.save(path)
    assert (tmp_path / "map.yaml").exists()
    back = foothold.Map.load(path)
    assert back.shape == m.shape
    assert back.resolution == pytest.approx(0.004)
    assert back.origin == pytest.approx((1.5, -2.25))
    np.testing.assert_array_equal(np.isnan(back.heights), np.isnan(heights))
    if extension == ".csv":
        np.testing.assert_array_equal(back.heights, heights)  # round-trip digits
    else:
        # 16 bits over the height range: at most half a step off.
        step = (np.nanmax(heights) - np.nanmin(heights)) / 65534
        np.testing.assert_allclose(back.heights, heights, rtol=0, atol=0.5 * step + 1e-12)


def test_load_options_override_the_sidecar(tmp_path):
    m, _ = map_with_holes()
    m.save(tmp_path / "map.csv")
    back = foothold.Map.load(tmp_path / "map.csv", resolution=0.02, origin=(0, 1))
    assert back.resolution == 0.02
    assert back.origin == (0.0, 1.0)


def test_certainty_layer_is_saved_and_loaded_like_the_scan_output(tmp_path):
    m, heights = map_with_holes()
    certainty = np.where(np.isnan(heights), 0.0, 3.0)
    certainty[5, 5] = 1.0
    m.certainty = certainty
    m.save(tmp_path / "map.csv")
    assert (tmp_path / "map.certainty.csv").exists()
    back = foothold.Map.load(tmp_path / "map.csv", certainty=tmp_path / "map.certainty.csv")
    np.testing.assert_array_equal(back.certainty, certainty)
    assert foothold.Map.load(tmp_path / "map.csv").certainty is None


def test_certainty_is_a_count_from_the_map_to_the_planners():
    m, heights = map_with_holes()
    m.certainty = np.where(np.isnan(heights), np.nan, 4.0)
    assert m.certainty.dtype == np.uint8
    assert (m.certainty[np.isnan(heights)] == 0).all()
    assert (m.certainty[~np.isnan(heights)] == 4).all()
    for bad in (2.5, -1.0, 256.0):
        values = np.full(heights.shape, 3.0)
        values[1, 2] = bad
        with pytest.raises(foothold.InputError, match="row 1, col 2 must be a whole number"):
            m.certainty = values


def test_a_map_the_cli_wrote_loads_as_the_generator_makes_it(tmp_path):
    for extension in (".csv", ".png"):
        out = tmp_path / ("hill" + extension)
        subprocess.run([CLI, "terrain", "--kind", "hill", "--height", "0.03", "--out", str(out)],
                       check=True, capture_output=True)
        from_cli = foothold.Map.load(out)
        generated = foothold.terrain("hill", height=0.03)
        assert from_cli.shape == generated.shape
        if extension == ".csv":
            np.testing.assert_array_equal(from_cli.heights, generated.heights)
        else:
            np.testing.assert_allclose(from_cli.heights, generated.heights, atol=0.03 / 65534)


def test_bad_arrays_and_files_raise_input_error_with_the_message(tmp_path):
    with pytest.raises(foothold.InputError, match="heights: expected a 2-D array"):
        foothold.Map(np.zeros(5))
    with pytest.raises(foothold.InputError, match="resolution"):
        foothold.Map(np.zeros((3, 3)), resolution=-1.0)
    with pytest.raises(foothold.InputError, match="origin: expected a sequence of 2"):
        foothold.Map(np.zeros((3, 3)), origin=(1, 2, 3))
    with pytest.raises(foothold.InputError, match="certainty: 2 x 2 cells, the heights 3 x 3"):
        foothold.Map(np.zeros((3, 3)), certainty=np.zeros((2, 2)))
    # An infinite height is refused as the map files refuse it; NaN is unknown.
    spike = np.zeros((3, 4))
    spike[1, 2] = np.inf
    with pytest.raises(foothold.InputError, match=r"heights: cell \(1, 2\) is inf"):
        foothold.Map(spike)
    m = foothold.Map(np.zeros((3, 4)))
    with pytest.raises(foothold.InputError, match=r"heights: cell \(0, 0\) is -inf"):
        m.heights = np.full((3, 4), -np.inf)
    assert not np.isnan(m.heights).any()  # the failed assignment changed nothing
    missing = tmp_path / "missing.csv"
    with pytest.raises(foothold.InputError, match="missing.csv"):
        foothold.Map.load(missing)
    bad = tmp_path / "bad.csv"
    bad.write_text("0,1\n0,x\n")
    with pytest.raises(foothold.InputError, match="bad.csv") as raised:
        foothold.Map.load(bad)
    assert isinstance(raised.value, ValueError)
