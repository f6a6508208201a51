import numpy as np
import pytest

from delta_core.synth.render import vertex_normals
from delta_core.synth.subject import DetailSpec, random_subject, surface_detail


def _draw(model, clean: bool, seed: int = 0):
    fine = model.fine
    rest = np.asarray(fine.template, dtype=np.float64)
    normals = vertex_normals(rest, np.asarray(fine.faces))
    return random_subject(fine.shape_dirs.shape[-1], fine.head_dirs.shape[-1], rest, normals,
                          np.asarray(fine.skin_weights), model.joint_names,
                          np.random.default_rng(seed), clean)


@pytest.mark.unit
def test_detail_is_along_the_normals_and_bounded():
    points = np.random.default_rng(1).normal(size=(2000, 3)) * 0.3
    normals = points / np.linalg.norm(points, axis=1, keepdims=True)
    spec = DetailSpec(fine_mm=3.0, local_mm=5.0)
    offsets = surface_detail(points, normals, np.ones(2000), np.arange(2000),
                             np.random.default_rng(0), spec)
    size = np.linalg.norm(offsets, axis=1)
    assert np.allclose(np.cross(offsets, normals), 0.0, atol=1e-12)
    assert size.max() <= (spec.fine_mm + spec.n_bulges * spec.local_mm) * 1e-3
    assert size.max() > 2e-3
    damped = surface_detail(points, normals, np.full(2000, 0.3), np.arange(2000),
                            np.random.default_rng(0), spec)
    assert np.allclose(damped, 0.3 * offsets)


def test_detail_lies_outside_the_pca_shape_space(female_model):
    """The body's personal detail is (almost) orthogonal to the 20 + 20 components."""
    fine = female_model.fine
    drawn = _draw(female_model, clean=False)
    basis = np.concatenate([np.asarray(fine.shape_dirs), np.asarray(fine.head_dirs)], axis=2)
    basis = basis.reshape(-1, basis.shape[-1]).astype(np.float64)
    assert basis.shape[1] >= 40
    x = drawn.offsets.reshape(-1)
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    residual = x - basis @ coef
    rms = lambda a: np.sqrt((a.reshape(-1, 3) ** 2).sum(1).mean()) * 1e3  # noqa: E731
    assert 0.5 < rms(x) < 4.0  # mm
    assert rms(residual) > 0.9 * rms(x)  # the shape space explains < 20 % of the detail


def test_clean_subject_is_in_the_shape_space_and_same_shape(female_model):
    clean, detailed = _draw(female_model, clean=True), _draw(female_model, clean=False)
    assert not clean.offsets.any()
    assert np.array_equal(clean.beta, detailed.beta)
    assert np.abs(clean.beta).max() <= 2.5
    assert len(clean.beta) == female_model.fine.shape_dirs.shape[-1]


def test_regional_fields_reach_their_peak_on_the_trunk_and_spare_the_head(female_model):
    """``regional_mm``: centimetre-scale fields on the trunk and thighs, nothing on the head,
    hands and feet, and left and right drawn apart."""
    fine = female_model.fine
    rest = np.asarray(fine.template, dtype=np.float64)
    normals = vertex_normals(rest, np.asarray(fine.faces))
    weights = np.asarray(fine.skin_weights)
    drawn = random_subject(fine.shape_dirs.shape[-1], fine.head_dirs.shape[-1], rest, normals,
                           weights, female_model.joint_names, np.random.default_rng(3), True,
                           DetailSpec(regional_mm=30.0))
    size = np.linalg.norm(drawn.offsets, axis=1)
    bone = np.array(female_model.joint_names)[weights.argmax(axis=1)]
    assert 10e-3 < size.max() <= 12 * 30e-3
    assert size[np.isin(bone, ["Head", "LeftHand", "RightFoot"])].max() < 3e-3  # faded
    mirror = rest * [-1.0, 1.0, 1.0]
    twin = np.argmin(((rest[size > 5e-3, None] - mirror[None]) ** 2).sum(-1), axis=1)
    assert np.abs(size[size > 5e-3] - size[twin]).max() > 3e-3  # asymmetric
