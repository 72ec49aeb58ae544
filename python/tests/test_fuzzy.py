"""proxemics.fuzzy: the FLL engine and the relationship model bit for bit as C++; the refusals."""

import math
import os

import numpy as np
import pytest

import proxemics
from proxemics import fuzzy, social

from conftest import SOURCE_DIR, assert_bits_equal, floats, reference

FLL = os.path.join(SOURCE_DIR, "examples", "data", "paper_social_relationship.fll")


def inputs(n, seed):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.integers(0, 2, n), rng.uniform(0, 1000, n), rng.uniform(0, 1, n)])


def test_fll_engine_equals_cpp_bit_for_bit():
    rows = inputs(300, 11)
    expected = floats(reference("fll", [len(rows)] + list(rows.ravel()), FLL))
    engine = fuzzy.Engine.from_file(FLL)
    assert engine.input_names == ["gender", "distance", "relationship"]
    assert engine.output_names == ["area"]
    out = engine.evaluate(rows)
    assert out.shape == (300, 1) and out.dtype == np.float64
    assert_bits_equal(out, expected)
    # A dict and a single row give the same numbers.
    g, d, r = rows[5]
    assert engine.evaluate({"gender": g, "distance": d, "relationship": r})["area"] == out[5, 0]
    assert_bits_equal(engine.evaluate(rows[5]), out[5])
    with open(FLL, encoding="utf-8") as text:
        assert_bits_equal(fuzzy.Engine.from_fll(text.read()).evaluate(rows), expected)


def test_sigma_si_equals_cpp_bit_for_bit():
    rows = inputs(200, 5)
    rng = np.random.default_rng(6)
    means = np.sort(rng.integers(0, 11, size=(200, 3)) / 10.0, axis=1)
    numbers = [len(rows)] + list(np.column_stack([rows, means]).ravel())
    expected = floats(reference("sigma_si", numbers)).reshape(-1, 2)
    model = fuzzy.RelationshipModel()
    for k, (g, d, r) in enumerate(rows):
        gender = social.Gender.female if g else social.Gender.male
        assert_bits_equal(model.sigma_si(gender, d, r), expected[k, 0])
        assert_bits_equal(model.sigma_si(gender, d, r, means=tuple(means[k])), expected[k, 1])
    # Arrays broadcast, one value per element, the same bits.
    male = rows[:, 0] == 0
    assert_bits_equal(model.sigma_si("male", rows[male, 1], rows[male, 2]), expected[male, 0])
    assert model.sigma_si("female", np.zeros((3, 4)), 0.5).shape == (3, 4)
    # The field's default lateral spread is this model, r_r in cm from the robot.
    f = social.SocialField([social.Person((2.0, 1.0), gender="female", relationship=0.3)],
                           robot=(0.5, 0.25))
    assert f.spreads[0, 2] == model.sigma_si("female", 100 * math.hypot(1.5, 0.75), 0.3)


def test_engine_refusals():
    engine = fuzzy.Engine.from_file(FLL)
    with pytest.raises(proxemics.InputError, match="missing input variable 'relationship'"):
        engine.evaluate({"gender": 0, "distance": 100})
    with pytest.raises(proxemics.InputError, match="unknown input variable 'age'"):
        engine.evaluate({"gender": 0, "distance": 100, "relationship": 0.5, "age": 3})
    with pytest.raises(proxemics.InputError, match="NaN"):
        engine.evaluate({"gender": 0, "distance": math.nan, "relationship": 0.5})
    with pytest.raises(TypeError):
        engine.evaluate({"gender": 0, "distance": "far", "relationship": 0.5})
    with pytest.raises(proxemics.InputError, match="row 1, input 'distance' is NaN"):
        engine.evaluate(np.array([[0, 1, 0.5], [0, math.nan, 0.5]]))
    with pytest.raises(proxemics.InputError, match=r"shape \(3,\) or \(N, 3\)"):
        engine.evaluate(np.zeros((4, 2)))
    with pytest.raises(TypeError):
        engine.evaluate(np.array([["a", "b", "c"]]))


def test_bad_fll_and_files():
    with pytest.raises(proxemics.InputError, match="FLL line"):
        fuzzy.Engine.from_fll("Engine: x\nInputVariable: a\n  range: 1 0\n  term: A Triangle 0 1\n")
    with pytest.raises(ValueError):
        fuzzy.read_fll("OutputVariable: y\n  term: Y Nope 1 2 3\n")
    with pytest.raises(proxemics.FileError, match="no_such.fll"):
        fuzzy.Engine.from_file("/nonexistent/no_such.fll")
    with pytest.raises(OSError, match="directory"):
        fuzzy.read_fll_file(SOURCE_DIR)


def test_model_parameters_are_checked_and_used():
    with pytest.raises(proxemics.InputError, match="means.familiar"):
        fuzzy.RelationshipModel(means=(-0.1, 0.5, 1.0))
    with pytest.raises(proxemics.InputError, match="means"):
        fuzzy.RelationshipModel().sigma_si("male", 100.0, 0.5, means=(0.0, 2.0, 1.0))
    with pytest.raises(proxemics.InputError, match="NaN"):
        fuzzy.RelationshipModel().sigma_si("male", math.nan, 0.5)
    base = fuzzy.RelationshipModel().sigma_si("male", 420.0, 0.65)
    assert fuzzy.RelationshipModel(relationship_sd=0.3).sigma_si("male", 420.0, 0.65) != base
    assert fuzzy.RelationshipModel(swapped_fpa_npa=True).sigma_si("male", 420.0, 0.65) != base
    assert fuzzy.RelationshipModel(resolution=50).sigma_si("male", 420.0, 0.65) != base
    assert tuple(fuzzy.RelationshipModel().with_means((0.2, 0.5, 0.8)).means) == (0.2, 0.5, 0.8)
