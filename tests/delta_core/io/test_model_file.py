"""The model file: round trip, same model -> same bytes, clear errors when missing."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

from delta_core.errors import AssetError
from delta_core.io import model_file
from delta_core.model import BodyModel, DeltaModel, PosePrior, StaticDict

pytestmark = pytest.mark.unit


def _model(seed: int = 0) -> DeltaModel:
    rng = np.random.default_rng(seed)
    v, j, k = 6, 2, 3

    def body(n):
        w = rng.random((n, j))
        return BodyModel(template=jnp.asarray(rng.normal(size=(n, 3)), jnp.float32),
                         shape_dirs=jnp.asarray(rng.normal(size=(n, 3, k)), jnp.float32),
                         shape_std=jnp.ones(k), head_dirs=jnp.zeros((n, 3, 2)),
                         head_std=jnp.ones(2), faces=jnp.array([[0, 1, 2]], jnp.int32),
                         skin_weights=jnp.asarray(w / w.sum(1, keepdims=True)),
                         joint_regressor=jnp.full((j, n), 1.0 / n), parents=(-1, 0))

    return DeltaModel(fine=body(v), coarse=body(4), coarse_idx=jnp.zeros((4, 3), jnp.int32),
                      coarse_bary=jnp.full((4, 3), 1 / 3), uvs=jnp.zeros((5, 2)),
                      uv_faces=jnp.array([[0, 1, 2]], jnp.int32),
                      head_mask=jnp.array([True, False] * 3),
                      pose_prior=PosePrior(jnp.zeros(3), jnp.eye(3), -jnp.ones(3), jnp.ones(3),
                                           joint_index=(1,)),
                      sex="male", joint_names=("Hips", "Spine"),
                      meta=StaticDict(seed=seed, body_explained=[0.5, 0.2]))


def test_round_trip_keeps_arrays_and_statics(tmp_path):
    m = _model()
    path = model_file.save_model(m, model_file.model_path(tmp_path, "male"), {"wheel": "x"})
    back = model_file.load_model("male", tmp_path)
    assert back.sex == "male" and back.joint_names == m.joint_names
    assert back.fine.parents == (-1, 0) and back.pose_prior.joint_index == (1,)
    np.testing.assert_array_equal(back.fine.shape_dirs, m.fine.shape_dirs)
    np.testing.assert_array_equal(back.head_mask, m.head_mask)
    assert back.meta["seed"] == 0 and back.meta["source"] == {"wheel": "x"}
    assert model_file.read_header(path)["format_version"] == model_file.FORMAT_VERSION


def test_same_model_gives_same_bytes(tmp_path):
    a = model_file.save_model(_model(), tmp_path / "a.npz", {"wheel": "x"}).read_bytes()
    b = model_file.save_model(_model(), tmp_path / "b.npz", {"wheel": "x"}).read_bytes()
    c = model_file.save_model(_model(1), tmp_path / "c.npz", {"wheel": "x"}).read_bytes()
    assert a == b and a != c


def test_missing_model_says_run_setup(tmp_path):
    with pytest.raises(AssetError, match="delta setup"):
        model_file.load_model("female", tmp_path)


def test_unknown_sex_and_corrupt_file_are_asset_errors(tmp_path):
    with pytest.raises(AssetError, match="unknown sex"):
        model_file.load_model("other", tmp_path)
    model_file.model_path(tmp_path, "female").write_bytes(b"not a zip")
    with pytest.raises(AssetError, match="unreadable"):
        model_file.load_model("female", tmp_path)


def test_setup_step_is_idempotent_when_files_exist(tmp_path):
    class Settings:
        assets_dir = tmp_path / "no-assets"
        models_dir = tmp_path

    for sex in model_file.SEXES:
        model_file.save_model(_model(), model_file.model_path(tmp_path, sex), {})
    assert "present" in model_file.setup_step(Settings())
