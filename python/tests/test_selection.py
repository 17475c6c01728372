"""foothold.Selector: the choice, the window's score table, and `foothold score`."""

import csv
import os
import re
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")


@pytest.fixture(scope="module")
def rocky():
    return foothold.terrain("rocky", seed=1)


def score_command(tmp_path, map_path, nominal, *options):
    out = tmp_path / "scores.csv"
    printed = subprocess.run([CLI, "score", "--map", str(map_path), "--nominal",
                              f"{nominal[0]},{nominal[1]}", *options, "--out", str(out)],
                             check=True, capture_output=True, text=True).stdout
    with open(out, newline="") as f:
        table = list(csv.DictReader(f))
    return printed, table


@pytest.mark.parametrize("planner, options", [("learned", ["--selector", "learned"]),
                                              ("heuristic", ["--selector", "heuristic"]),
                                              ("random", ["--selector", "random", "--seed", "3"]),
                                              ("nominal", ["--selector", "nominal"])])
@pytest.mark.parametrize("nominal", [(0.40, 0.80), (0.93, 0.41)])
def test_choice_and_table_equal_the_score_command(tmp_path, rocky, planner, options, nominal):
    rocky.save(tmp_path / "rocky.csv")
    printed, table = score_command(tmp_path, tmp_path / "rocky.csv", nominal, *options)
    choice = foothold.Selector(planner, seed=3).choose(rocky, nominal)
    assert choice.found
    cell = re.search(r"chosen cell i=(\d+) j=(\d+)", printed)
    assert choice.cell == (int(cell[1]), int(cell[2]))
    w = choice.window
    assert len(table) == w * w
    q = np.array([float(r["Q"]) for r in table]).reshape(w, w)
    np.testing.assert_allclose(choice.q_table, q, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(np.isnan(choice.q_table), np.isnan(q))
    excluded = np.array([r["excluded"] for r in table]).reshape(w, w)
    np.testing.assert_array_equal(choice.exclusion, excluded)
    assert (np.array([int(r["i"]) for r in table]).reshape(w, w)[:, 0] == choice.window_rows).all()
    assert (np.array([int(r["j"]) for r in table]).reshape(w, w)[0, :] == choice.window_cols).all()


def test_the_choice_lies_in_the_window_and_is_the_best_acceptable_cell(rocky):
    selector = foothold.Selector("learned")
    nominal = (0.62, 0.55)
    choice = selector.choose(rocky, nominal)
    row, col = rocky.cell_at(*nominal)
    assert abs(choice.cell[0] - row) <= 7 and abs(choice.cell[1] - col) <= 7
    r, c = choice.window_index
    assert (choice.window_rows[r], choice.window_cols[c]) == choice.cell
    acceptable = choice.exclusion == "none"
    assert acceptable.sum() == choice.acceptable_cells
    assert choice.q == choice.q_table[r, c] == np.min(choice.q_table[acceptable])
    x, y = rocky.cell_centre(*choice.cell)
    assert choice.position == pytest.approx((x, y, rocky.heights[choice.cell]))
    assert (choice.exclusion_codes == 0).sum() == choice.acceptable_cells
    assert foothold.EXCLUSION_REASONS[0] == "none"


def test_on_a_plane_the_nearest_cell_wins_with_q_equal_to_p_plus_k_k4():
    res = 0.005
    x = res * np.arange(81)
    m = foothold.Map(np.tile(0.1 * x, (61, 1)), resolution=res)  # a 5.7 degree ramp along x
    rng = np.random.default_rng(2)
    k = np.column_stack([rng.uniform(-0.01, 0.01, 200), rng.uniform(0.0, 0.02, 200),
                         np.full(200, 3.0), np.zeros(200)])
    samples = foothold.Samples(k, 0.2 + 3.0 * k[:, 1] + k[:, 0])
    surface = foothold.learn(samples, "K1,K2", bins=5, degree=1, ridge=0.0, folds=0)
    nominal = (0.2012, 0.1488)
    choice = foothold.Selector(surface, k=8.0).choose(m, nominal)
    assert choice.cell == m.cell_at(*nominal)
    p, _ = surface.predict(choice.features)
    np.testing.assert_allclose(choice.q_table, p + 8.0 * choice.features["K4"], atol=1e-15)
    heuristic = foothold.Selector("heuristic").choose(m, nominal)
    assert heuristic.cell == m.cell_at(*nominal)
    assert heuristic.q == pytest.approx(np.hypot(*(np.array(m.cell_centre(*heuristic.cell)) -
                                                   nominal)))


def test_certainty_excludes_cells(rocky):
    nominal = (0.4, 0.8)
    selector = foothold.Selector("heuristic")
    nothing = selector.choose(rocky, nominal, certainty=np.zeros(rocky.shape))
    assert not nothing.found and nothing.cell is None and np.isnan(nothing.q)
    assert (nothing.exclusion == "low_certainty").all()
    # The map's own layer is used unless it is switched off.
    m = rocky.copy()
    m.certainty = np.zeros(rocky.shape)
    assert not selector.choose(m, nominal).found
    assert selector.choose(m, nominal, certainty=False).found
    assert foothold.Selector("heuristic", use_certainty=False).choose(m, nominal).found


def test_repeated_calls_reuse_the_workspace_and_keep_earlier_answers(rocky):
    selector = foothold.Selector("learned")
    first = selector.choose(rocky, (0.4, 0.8))
    table = first.q_table.copy()
    second = selector.choose(rocky, [0.9, 0.3], foot_dir=np.array([0.2, 0.0, -1.0]))
    assert second.cell != first.cell
    np.testing.assert_array_equal(first.q_table, table)
    again = selector.choose(rocky, (0.4, 0.8))
    assert again.cell == first.cell and again.q == first.q
    np.testing.assert_array_equal(again.q_table, table)
    # An answer outlives its selector.
    orphan = foothold.Selector("learned").choose(rocky, (0.4, 0.8))
    np.testing.assert_array_equal(orphan.q_table, table)
    assert (orphan.exclusion == first.exclusion).all()


def test_selector_errors_raise_input_error(rocky, monkeypatch, tmp_path):
    with pytest.raises(foothold.InputError, match="'bogus' is not nominal, random, heuristic"):
        foothold.Selector("bogus")
    with pytest.raises(foothold.InputError, match="window"):
        foothold.Selector("learned", window=4)
    selector = foothold.Selector("heuristic")
    with pytest.raises(foothold.InputError, match="nominal: expected a sequence of 2"):
        selector.choose(rocky, (0.4,))
    with pytest.raises(foothold.InputError, match="foot_dir"):
        selector.choose(rocky, (0.4, 0.4), foot_dir=(0, float("nan"), -1))
    with pytest.raises(foothold.InputError, match="certainty: expected a 2-D array"):
        selector.choose(rocky, (0.4, 0.4), certainty=np.zeros((3, 3)))
    monkeypatch.setenv("FOOTHOLD_MODEL", str(tmp_path / "none.json"))
    with pytest.raises(foothold.InputError, match="none.json does not exist"):
        foothold.Selector("learned")
