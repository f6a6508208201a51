"""MakeHuman macro weighting: partitions of unity, corner targets, height solving."""

from __future__ import annotations

import numpy as np
import pytest

from delta_core.model import phenotype

pytestmark = pytest.mark.unit


@pytest.mark.parametrize("var", ["gender", "age", "muscle", "weight", "cupsize"])
def test_level_weights_sum_to_one(var):
    values = np.linspace(0, 1, 37)
    total = sum(phenotype.level_weights(var, values).values())
    np.testing.assert_allclose(total, 1.0)


def test_height_levels_vanish_at_the_middle():
    w = phenotype.level_weights("height", np.array([0.0, 0.25, 0.5, 1.0]))
    np.testing.assert_allclose(w["minheight"], [1.0, 0.5, 0.0, 0.0])
    np.testing.assert_allclose(w["maxheight"], [0.0, 0.0, 0.0, 1.0])


def test_age_slider_follows_makehuman():
    np.testing.assert_allclose(phenotype.age_slider([1, 25, 90, 57.5]), [0, 0.5, 1, 0.75])


def test_macro_weights_pick_the_corner_target():
    names = ["macrodetails/universal-female-young-maxmuscle-averageweight",
             "macrodetails/universal-male-young-maxmuscle-averageweight",
             "macrodetails/caucasian-female-young",
             "macrodetails/height/female-young-maxmuscle-averageweight-maxheight"]
    sliders = {"gender": np.array([0.0]), "age": np.array([0.5]), "muscle": np.array([1.0]),
               "weight": np.array([0.5]), "height": np.array([0.75]),
               "proportions": np.array([0.5]), "cupsize": np.array([0.5]),
               "firmness": np.array([0.5]), "african": np.array([0.0]),
               "asian": np.array([0.2]), "caucasian": np.array([0.8])}
    np.testing.assert_allclose(phenotype.macro_weights(sliders, names), [[1.0, 0.0, 0.8, 0.5]])


def test_non_macro_names_are_recognised():
    assert phenotype.macro_target_levels("nose/nose-scale-vert-incr") is None
    assert phenotype.macro_target_levels("breast/female-young-averagemuscle-averageweight-"
                                         "maxcup-minfirmness") is not None


def test_local_weights_split_positive_and_negative():
    mods = [phenotype.LocalModifier(("a/l-incr", "a/r-incr"), ("a/l-decr", "a/r-decr")),
            phenotype.LocalModifier(("a/oval",), ())]
    w = phenotype.local_weights(mods, np.array([[0.5, 0.3], [-0.25, 0.0]]))
    np.testing.assert_allclose(w["a/l-incr"], [0.5, 0.0])
    np.testing.assert_allclose(w["a/r-decr"], [0.0, 0.25])
    np.testing.assert_allclose(w["a/oval"], [0.3, 0.0])


def test_solve_height_inverts_a_piecewise_linear_stature():
    rng = np.random.default_rng(0)
    at_min, at_mid, at_max = 1.3 + rng.random(50) * 0.1, 1.65 + rng.random(50) * 0.1, 2.1
    slider = rng.random(50)
    stature = np.where(slider < 0.5, at_min + 2 * slider * (at_mid - at_min),
                       at_mid + (2 * slider - 1) * (at_max - at_mid))
    np.testing.assert_allclose(phenotype.solve_height(stature, at_min, at_mid, at_max), slider)


def test_sampled_adults_are_in_range():
    s = phenotype.sample_adults("female", 500, np.random.default_rng(3))
    years = np.interp(s["age"], [0.0, 0.5, 1.0], [1.0, 25.0, 90.0])
    assert years.min() >= 18 and years.max() <= 70
    assert np.all(s["gender"] == 0.0)
    np.testing.assert_allclose(sum(s[r] for r in phenotype.RACES), 1.0)
    assert 1.6 < s["stature"].mean() < 1.66
