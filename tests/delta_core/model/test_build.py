"""Model building: target-space PCA, joint regressor, embedding, bone order; a real small build."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest
from scipy import sparse

from delta_core.errors import AssetError
from delta_core.model import build


def _targets(rng, n_dense=3, n_sparse=5, m=60):
    dense = rng.normal(size=(n_dense, m))
    sp = np.where(rng.random((n_sparse, m)) < 0.2, rng.normal(size=(n_sparse, m)), 0.0)
    return build.Targets(dense, sparse.csr_array(sp)), np.concatenate([dense, sp])


@pytest.mark.unit
def test_targets_blocks_match_the_dense_matrix():
    rng = np.random.default_rng(0)
    t, full = _targets(rng)
    w = rng.normal(size=(7, 8))
    np.testing.assert_allclose(t.combine(w), w @ full)
    m = rng.normal(size=(8, 2))
    np.testing.assert_allclose(t.transpose_apply(m), full.T @ m)
    np.testing.assert_allclose(t.gram(), full @ full.T)
    scale = rng.random(10)
    np.testing.assert_allclose(t.columns(slice(5, 15), scale).combine(w),
                               (w @ full)[:, 5:15] * scale)


@pytest.mark.unit
def test_pca_in_target_space_matches_svd_of_the_samples():
    rng = np.random.default_rng(1)
    t, full = _targets(rng)
    w = rng.normal(size=(300, 8)) * np.arange(1, 9)
    space = build.pca_in_target_space(w, t, 4)
    x = w @ full
    xc = x - x.mean(0)
    _, s, vt = np.linalg.svd(xc, full_matrices=False)
    np.testing.assert_allclose(space.mean, x.mean(0), atol=1e-10)
    np.testing.assert_allclose(space.var, s[:4] ** 2 / (len(x) - 1), rtol=1e-8)
    np.testing.assert_allclose(np.abs(space.basis.T @ vt[:4].T), np.eye(4), atol=1e-6)
    np.testing.assert_allclose(space.explained, s[:4] ** 2 / np.sum(s**2), rtol=1e-8)


@pytest.mark.unit
def test_fit_regressor_recovers_an_affine_combination():
    rng = np.random.default_rng(2)
    rest = rng.normal(size=(40, 3))
    true = np.zeros((2, 40))
    true[0, :4] = [0.4, 0.3, 0.2, 0.1]
    true[1, 10:12] = [0.5, 0.5]
    samples = rest + rng.normal(0, 0.1, (200, 40, 3))
    joints = true @ samples
    reg = build.fit_regressor(samples, joints, rest, true @ rest, support=40, ridge=1e-9)
    np.testing.assert_allclose(reg.sum(1), 1.0, atol=1e-9)
    np.testing.assert_allclose(reg @ samples[0], joints[0], atol=1e-4)


@pytest.mark.unit
def test_embed_gives_barycentrics_that_reproduce_surface_points():
    verts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.5]], dtype=np.float64)
    faces = np.array([[0, 1, 2], [1, 3, 2]])
    points = np.array([[0.2, 0.2, 0.0], [0.8, 0.8, 0.3], [0.1, 0.1, 0.3]])
    idx, bary = build.embed(points, verts, faces)
    mapped = (verts[idx] * bary[..., None]).sum(1)
    np.testing.assert_allclose(mapped[:2], points[:2], atol=1e-6)
    np.testing.assert_allclose(mapped[2], [0.1, 0.1, 0.0], atol=1e-6)  # projected
    assert np.all(bary >= 0) and np.allclose(bary.sum(1), 1.0)


@pytest.mark.unit
def test_bone_order_takes_sorted_passes_and_puts_parents_first():
    rig = {"B": {"parent": "Root"}, "A": {"parent": "B"}, "Root": {"parent": ""},
           "C": {"parent": "Root"}}
    names, parents = build.bone_order(rig)
    assert names == ("Root", "B", "C", "A")  # pass 1: Root; pass 2: B, C; pass 3: A
    assert parents == (-1, 0, 0, 1)
    with pytest.raises(ValueError, match="missing"):
        build.bone_order({"A": {"parent": "Nobody"}})


@pytest.fixture(scope="module")
def sources():
    from delta_core.io.assets import mpfb2_dir
    from delta_core.io.makehuman import load_sources
    from delta_core.settings import CoreSettings

    try:
        mpfb2 = mpfb2_dir(CoreSettings().assets_dir)
    except AssetError:
        pytest.skip("body-model assets not fetched (run `delta setup`)")
    return load_sources(mpfb2, mpfb2.parent / "segmentation")


SMALL = build.BuildConfig(n_train=80, n_test=10, n_head=80, seed=3)


@pytest.fixture(scope="module")
def small_model(sources):
    from delta_core.io.model_file import load_pose_prior

    return build.build_model(sources, "female", load_pose_prior(), SMALL)


def _bytes(model) -> bytes:
    import tempfile
    from pathlib import Path

    from delta_core.io.model_file import save_model

    with tempfile.TemporaryDirectory() as tmp:
        return save_model(model, Path(tmp) / "m.npz", {"wheel": "test"}).read_bytes()


@pytest.mark.slow
def test_build_is_deterministic(sources, small_model):
    from delta_core.io.model_file import load_pose_prior

    again = build.build_model(sources, "female", load_pose_prior(), SMALL)
    assert _bytes(small_model) == _bytes(again)
    with zipfile.ZipFile(io.BytesIO(_bytes(small_model))) as zf:
        assert "fine/shape_dirs.npy" in zf.namelist()


@pytest.mark.slow
def test_real_model_structure(small_model):
    m = small_model
    fine, coarse = m.fine, m.coarse
    assert 7000 <= fine.template.shape[0] <= 14000 and 800 <= coarse.template.shape[0] <= 1000
    assert fine.shape_dirs.shape[2] == 20 and coarse.shape_dirs.shape[2] == 10
    assert m.joint_names[:3] == ("Hips", "LHipJoint", "LeftUpLeg") and len(m.joint_names) == 31
    assert abs(float(np.min(fine.template[:, 1]))) < 1e-3  # feet on y = 0
    np.testing.assert_allclose(np.asarray(fine.skin_weights).sum(1), 1.0, atol=1e-5)
    np.testing.assert_allclose(np.asarray(coarse.joint_regressor).sum(1), 1.0, atol=1e-5)
    assert 0 < int(np.sum(m.head_mask)) < fine.template.shape[0] // 3
    assert m.meta["heldout_head_error_with_head_mm"] < m.meta["heldout_head_error_body_only_mm"]
    assert np.asarray(m.uv_faces).shape == np.asarray(fine.faces).shape


@pytest.mark.slow
def test_coarse_shape_equals_mapped_fine_shape_and_joints_agree(small_model):
    import jax.numpy as jnp

    from delta_core.model import coarse_from_fine, rest_joints, rest_vertices

    m = small_model
    rng = np.random.default_rng(0)
    for _ in range(3):
        beta = jnp.asarray(rng.normal(size=10), jnp.float32)
        beta_head = jnp.asarray(rng.normal(size=20), jnp.float32)
        fine = rest_vertices(m.fine, beta, beta_head)
        coarse = rest_vertices(m.coarse, beta, beta_head)
        np.testing.assert_allclose(coarse_from_fine(m, fine), coarse, atol=2e-5)
        err = np.linalg.norm(np.asarray(rest_joints(m.coarse, coarse) - rest_joints(m.fine, fine)),
                             axis=1)
        assert err.mean() < 0.01


@pytest.mark.fixtures
def test_joint_order_matches_the_fixtures_ground_truth(sources, shared_fixtures):
    import json

    names, parents = build.bone_order(sources.rig)
    for frames in sorted(shared_fixtures.glob("*/ground_truth/frames.json")):
        truth = json.loads(frames.read_text())
        assert list(names) == truth["joints"] and list(parents) == truth["parents"]
