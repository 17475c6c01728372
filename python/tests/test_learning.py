"""Samples, learn, and the Surface and SlipModel predictors."""

import os
import subprocess

import numpy as np
import pytest

import foothold

CLI = os.environ.get("FOOTHOLD_CLI", "foothold")


def true_slip(k1, k2):
    return 0.1 + 2.0 * k2 + 20.0 * k1**2


@pytest.fixture(scope="module")
def samples():
    rng = np.random.default_rng(11)
    n = 2000
    k = np.column_stack([rng.uniform(-0.05, 0.05, n), rng.uniform(0.0, 0.1, n),
                         rng.uniform(2.8, 3.14, n), rng.uniform(0.0, 0.05, n)])
    slip = true_slip(k[:, 0], k[:, 1]) + rng.normal(0.0, 0.01, n)
    trials = [str(i % 25) for i in range(n)]
    return foothold.Samples(k, slip, labels={"trial": trials, "leg": ["LF"] * n})


def test_samples_round_trip_with_their_labels(tmp_path, samples):
    samples.save(tmp_path / "samples.csv")
    back = foothold.Samples.load(tmp_path / "samples.csv", inputs="K1,K2,K3,K4")
    assert len(back) == len(samples) == 2000
    np.testing.assert_array_equal(back.k, samples.k)
    np.testing.assert_array_equal(back.slip, samples.slip)
    assert back.labels == samples.labels
    assert back.labels["trial"][:3] == ["0", "1", "2"]


def test_learn_fits_the_slip_and_equals_the_learn_command(tmp_path, samples):
    samples.save(tmp_path / "samples.csv")
    surface = foothold.learn(samples, "K1,K2", bins=10, degree=2, ridge=0.0)
    assert surface.inputs == ["K1", "K2"]
    assert surface.degree == 2
    assert surface.validation["folds"] == 5 and surface.validation["group_by"] == "trial"
    assert surface.validation["r2"] > 0.9
    subprocess.run([CLI, "learn", "--samples", str(tmp_path / "samples.csv"), "--inputs",
                    "K1,K2", "--bins", "10", "--degree", "2", "--ridge", "0", "--out",
                    str(tmp_path / "surface.json")], check=True, capture_output=True)
    assert surface.to_json() == (tmp_path / "surface.json").read_text()
    # Inside the bounds the surface is near the true slip, and says so.
    k1, k2 = np.meshgrid(np.linspace(-0.04, 0.04, 9), np.linspace(0.01, 0.09, 9))
    p, inside = surface.predict({"K1": k1, "K2": k2})
    assert p.shape == inside.shape == (9, 9) and inside.all()
    np.testing.assert_allclose(p, true_slip(k1, k2), atol=0.02)
    _, outside = surface.predict(np.array([[0.5, 0.05, 3.0, 0.0]]))
    assert not outside[0]


def test_learn_searches_what_is_not_given(samples):
    surface = foothold.learn(samples, ["K1", "K2"], ridge=0.0, bins=8)
    v = surface.validation
    assert v["degree_searched"] and not v["bins_searched"] and not v["ridge_searched"]
    assert v["candidates"] == 4
    quick = foothold.learn(samples, "K1,K2", folds=0)
    assert quick.validation is None and quick.degree == 3


def test_surface_files_predict_bit_for_bit(tmp_path, samples):
    surface = foothold.learn(samples, "K1,K2,K3", bins=5, degree=2, ridge=0.01, folds=0)
    surface.save(tmp_path / "s.json")
    back = foothold.Surface.load(tmp_path / "s.json")
    k = samples.k
    np.testing.assert_array_equal(back.predict(k)[0], surface.predict(k)[0])
    assert isinstance(foothold.load_model(tmp_path / "s.json"), foothold.Surface)


def test_the_shipped_model_predicts_what_the_learned_selector_scores():
    model = foothold.load_model(os.path.join(os.environ.get("FOOTHOLD_SOURCE_DIR", "."),
                                             "models", "learned.json"))
    assert isinstance(model, foothold.SlipModel)
    assert "K3" in model.input_names and "edge_distance" in model.input_names
    m = foothold.terrain(family="rubble", seed=2)
    nominal, foot_dir = (0.5, 0.45), (0.1, 0.0, -1.0)
    choice = foothold.Selector(model).choose(m, nominal, foot_dir=foot_dir)
    inputs = dict(foothold.descriptors(m))
    inputs.update(foothold.coefficients(m, foot_dir=foot_dir, nominal=nominal))
    rows, cols = choice.window_rows, choice.window_cols
    window = {name: inputs[name][np.ix_(rows, cols)] for name in model.input_names}
    k = model.selection["k"]  # chosen by walking when the shipped model was trained
    assert k in model.selection["candidates"]
    expected = model.predict(window) + k * choice.features["K4"]
    np.testing.assert_allclose(choice.q_table, expected, rtol=1e-12, atol=1e-12)
    lo, hi = model.training_slip_range
    assert (model.predict(window) >= lo).all() and (model.predict(window) <= hi).all()


def test_slip_model_fits_round_trips_and_predicts_rows(tmp_path, samples):
    model = foothold.SlipModel.fit(samples, ["K1", "K2"], knots=4, ridge=1e-3)
    model.save(tmp_path / "model.json")
    back = foothold.SlipModel.load(tmp_path / "model.json")
    rows = samples.k[:50, :2]
    np.testing.assert_array_equal(back.predict(rows), model.predict(rows))
    np.testing.assert_allclose(model.predict(rows), true_slip(rows[:, 0], rows[:, 1]), atol=0.03)
    assert isinstance(foothold.load_model(tmp_path / "model.json"), foothold.SlipModel)


def test_slip_model_of_boosted_trees_round_trips(tmp_path, samples):
    model = foothold.SlipModel.fit(samples, ["K1", "K2"], basis="boosted_trees", trees=60, depth=3)
    assert model.options["basis"] == "boosted_trees" and model.options["trees"] == 60
    assert model.coefficients.size == 0
    model.save(tmp_path / "trees.json")
    back = foothold.load_model(tmp_path / "trees.json")
    rows = samples.k[:50, :2]
    np.testing.assert_array_equal(back.predict(rows), model.predict(rows))
    np.testing.assert_allclose(model.predict(rows), true_slip(rows[:, 0], rows[:, 1]), atol=0.05)
    with pytest.raises(foothold.InputError, match="boosted_trees"):
        foothold.SlipModel.fit(samples, ["K1"], basis="forest")


def test_learning_errors_raise_input_error(samples, tmp_path):
    with pytest.raises(foothold.InputError, match="K9"):
        foothold.learn(samples, "K1,K9")
    with pytest.raises(foothold.InputError, match="folds: 1 is not a number of folds"):
        foothold.learn(samples, "K1", folds=1)
    with pytest.raises(foothold.InputError, match="no_such_column"):
        foothold.learn(samples, "K1,K2", group_by="no_such_column")
    with pytest.raises(foothold.InputError, match="k: no column K2"):
        foothold.learn(samples, "K1,K2", folds=0).predict({"K1": np.zeros(3)})
    with pytest.raises(foothold.InputError, match="missing.json"):
        foothold.load_model(tmp_path / "missing.json")


def test_shared_variance_of_groups_computed_by_hand():
    # Means 2 and 6 about 4: ICC (16 - 2) / (16 + 2); the others' means 3, 1, 7, 5 correlate 0.6.
    s = foothold.shared_variance([1.0, 3.0, 5.0, 7.0, 9.0], ["a", "a", "b", "b", "alone"])
    assert s["groups"] == 2 and s["samples"] == 4
    assert s["intraclass_correlation"] == pytest.approx(7.0 / 9.0, abs=1e-15)
    assert s["others_correlation"] == pytest.approx(0.6, abs=1e-15)
    with pytest.raises(ValueError):
        foothold.shared_variance([1.0, float("nan")], [0, 0])
    with pytest.raises(ValueError):
        foothold.shared_variance([1.0, 2.0], [0])
