"""The model adapter: GLBs of the real Delta model validate, and their skin poses like the core.

Needs the built model files (``delta setup``); skips when they are absent.
"""

from __future__ import annotations

import dataclasses
import io

import numpy as np
import pytest
import trimesh

from delta_core.export.from_model import (
    animation_from_poses,
    coarse_uvs,
    rigged_mesh_from_model,
    t_pose_theta,
)
from delta_core.export.gltf import split_uv_seams, strongest_influences, write_glb

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def model(male_model):
    return male_model


@pytest.fixture(scope="module")
def beta() -> np.ndarray:
    return np.array([1.0, -0.5, 0.3, 0.0, 0.8])


def poses(model, frames: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    theta = rng.normal(0.0, 0.25, (frames, len(model.joint_names), 3))
    trans = rng.normal(0.0, 0.2, (frames, 3))
    return theta, trans


def core_posed(body, mesh, theta, trans, weights=None):
    """The core's own posing of the exported mesh's rest vertices, in the export frame."""
    from delta_core.model import pose_vertices

    if weights is not None:
        body = dataclasses.replace(body, skin_weights=weights)
    offset = np.asarray(mesh.extras["offset_m"])
    rest = (mesh.vertices.astype(np.float64) - offset).astype(np.float32)
    verts, _ = pose_vertices(body, rest, np.float32(theta), np.float32(trans))
    return np.asarray(verts, np.float64) + offset


def top4_dense(skin_weights: np.ndarray) -> np.ndarray:
    joints, weights = strongest_influences(skin_weights)
    dense = np.zeros_like(skin_weights)
    rows = np.arange(len(dense))
    for k in range(joints.shape[1]):  # padding slots repeat joint 0 with weight 0: add, not set
        dense[rows, joints[:, k]] += weights[:, k]
    return dense


@pytest.mark.parametrize("lod", [1, 2])
def test_glb_skin_poses_like_the_core(model, beta, lod, gltf_validate, skin_glb):
    mesh = rigged_mesh_from_model(model, beta, lod=lod)
    theta, trans = poses(model, 2)
    glb = write_glb(mesh, animation=animation_from_poses(theta, trans, fps=30.0))
    report = gltf_validate(glb)
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    body = model.fine if lod == 1 else model.coarse
    vertex_index, _, _ = split_uv_seams(mesh.faces, mesh.uv_faces)
    for frame in range(2):
        posed = skin_glb(glb, frame)
        # the glTF equations with the file's 4 influences = the core's LBS with those weights
        same_weights = core_posed(body, mesh, theta[frame], trans[frame],
                                  top4_dense(mesh.skin_weights))[vertex_index]
        np.testing.assert_allclose(posed, same_weights, atol=2e-5)
        # and close to the core's posing with all its weights
        error = np.linalg.norm(posed - core_posed(body, mesh, theta[frame], trans[frame])
                               [vertex_index], axis=1)
        assert error.mean() < 5e-4 and error.max() < 0.02


def test_a_pose_glb_loads_in_trimesh_with_its_metadata(model, beta, gltf_validate):
    mesh = rigged_mesh_from_model(model, beta, beta_head=np.array([0.5]))
    assert len(mesh.vertices) == model.fine.template.shape[0]
    assert mesh.vertices[:, 1].min() == pytest.approx(0.0, abs=1e-6)
    np.testing.assert_allclose(mesh.joints[0, [0, 2]], 0.0, atol=1e-6)
    glb = write_glb(mesh)
    assert gltf_validate(glb)["issues"]["numErrors"] == 0
    scene = trimesh.load(io.BytesIO(glb), file_type="glb", process=False)
    (loaded,) = scene.geometry.values()
    assert len(loaded.vertices) == len(split_uv_seams(mesh.faces, mesh.uv_faces)[0])
    assert mesh.extras["sex"] == "male" and mesh.extras["beta"] == beta.tolist()
    assert mesh.extras["model"]["format_version"] == model.meta["format_version"]


def test_t_pose_has_horizontal_upper_arms(model, beta, gltf_validate, skin_glb):
    mesh = rigged_mesh_from_model(model, beta, pose="t-pose")
    index = {n: k for k, n in enumerate(mesh.joint_names)}
    for shoulder, elbow, side in (("LeftArm", "LeftForeArm", 1), ("RightArm", "RightForeArm", -1)):
        bone = mesh.joints[index[elbow]] - mesh.joints[index[shoulder]]
        np.testing.assert_allclose(bone / np.linalg.norm(bone), [side, 0, 0], atol=1e-4)
    rest = rigged_mesh_from_model(model, beta)
    assert np.ptp(mesh.vertices[:, 0]) > np.ptp(rest.vertices[:, 0]) + 0.2  # arms out wide
    glb = write_glb(mesh)
    assert gltf_validate(glb)["issues"]["numErrors"] == 0
    vertex_index, _, _ = split_uv_seams(mesh.faces, mesh.uv_faces)
    np.testing.assert_allclose(skin_glb(glb, None), mesh.vertices[vertex_index], atol=1e-5)
    with pytest.raises(ValueError, match="A-pose"):
        write_glb(mesh, animation=animation_from_poses(*poses(model, 1), fps=30.0))


def test_a_frames_pose_is_baked_as_the_core_poses_it(model, beta):
    theta, _ = poses(model, 1, seed=3)
    mesh = rigged_mesh_from_model(model, beta, pose=theta[0])
    rest = rigged_mesh_from_model(model, beta)
    expected = core_posed(model.fine, rest, theta[0], np.zeros(3))
    shift = mesh.vertices.astype(np.float64) - expected
    np.testing.assert_allclose(shift, np.broadcast_to(shift[0], shift.shape), atol=2e-5)
    assert mesh.vertices[:, 1].min() == pytest.approx(0.0, abs=1e-6)
    assert mesh.extras["pose"] == "custom"
    assert t_pose_theta(rest.joints, rest.joint_names)[0].tolist() == [0.0, 0.0, 0.0]


def test_coarse_uvs_do_not_stretch_across_seams(model):
    uvs, uv_faces = coarse_uvs(model)
    assert uv_faces.shape == np.asarray(model.coarse.faces).shape
    tri = uvs[uv_faces]
    longest = np.linalg.norm(tri - np.roll(tri, 1, axis=1), axis=2).max(axis=1)
    # a coarse edge spans ~8 fine edges (~0.05 in UV); torn triangles span the atlas (~0.5)
    assert np.mean(longest > 0.2) < 0.015
    assert np.all((uvs > -0.1) & (uvs < 1.1))
