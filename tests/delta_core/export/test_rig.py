"""Bone-aligned joint frames and retarget presets: in the maths and in the written GLB."""

from __future__ import annotations

import numpy as np
import pygltflib as gl
import pytest
from scipy.spatial.transform import Rotation

from delta_core.export.gltf import write_glb
from delta_core.export.retarget import PRESETS, RETARGET_MAPS, retarget_json, retarget_map
from delta_core.export.rig import bone_frames, bone_lengths, bone_rotations, bone_tails
from delta_core.export.rigged_mesh import Animation

pytestmark = pytest.mark.unit

#: A pelvis with a joint at its own head (like cmu_mb's LHipJoint), a spine and a leg.
NAMES = ("Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LowerBack", "Spine", "LeftFoot",
         "LeftToeBase")
PARENTS = (-1, 0, 1, 2, 0, 4, 3, 6)
JOINTS = np.array([[0, 0.9, 0], [0, 0.9, 0], [0.1, 0.88, 0], [0.12, 0.48, 0.02],
                   [0, 1.0, -0.03], [0, 1.15, 0], [0.14, 0.08, 0], [0.15, 0.02, 0.12]])
VRM_REQUIRED = ("hips", "spine", "head", "leftUpperLeg", "leftLowerLeg", "leftFoot",
                "rightUpperLeg", "rightLowerLeg", "rightFoot", "leftUpperArm", "leftLowerArm",
                "leftHand", "rightUpperArm", "rightLowerArm", "rightHand")


def test_tails_skip_coincident_children_and_follow_the_chain():
    tails = bone_tails(JOINTS, PARENTS)
    assert tails.tolist() == [4, 2, 3, 6, 5, -1, 7, -1]


def test_frames_are_rotations_with_y_along_each_bone():
    frames = bone_frames(JOINTS, PARENTS)
    np.testing.assert_allclose(frames.transpose(0, 2, 1) @ frames, np.tile(np.eye(3), (8, 1, 1)),
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(frames), 1.0)
    for j, tail in enumerate(bone_tails(JOINTS, PARENTS)):
        if tail >= 0:
            bone = JOINTS[tail] - JOINTS[j]
            np.testing.assert_allclose(frames[j][:, 1], bone / np.linalg.norm(bone), atol=1e-12)
    np.testing.assert_allclose(frames[5][:, 1], frames[4][:, 1])  # a leaf keeps its parent's
    assert frames[0][2, 2] > 0.9  # the spine's +Z faces forward
    assert frames[6][1, 2] > 0.3  # the foot points forward: its +Z rolls up


def test_no_bone_has_zero_length():
    assert np.all(bone_lengths(JOINTS, PARENTS) > 0.01)


def test_bone_rotations_reproduce_world_rotations():
    """Node rotations chained down the hierarchy, times the bind frame's inverse, give the
    model's world rotations."""
    rng = np.random.default_rng(3)
    model = Rotation.from_rotvec(rng.normal(0, 0.5, (2, 8, 3))).as_quat()
    frames = bone_frames(JOINTS, PARENTS)
    local = Rotation.from_quat(bone_rotations(model, PARENTS, frames).reshape(-1, 4)
                               ).as_matrix().reshape(2, 8, 3, 3)
    r = Rotation.from_quat(model.reshape(-1, 4)).as_matrix().reshape(2, 8, 3, 3)
    for t in range(2):
        world_node, world_model = {}, {}
        for j, p in enumerate(PARENTS):
            world_node[j] = (world_node[p] if p >= 0 else np.eye(3)) @ local[t, j]
            world_model[j] = (world_model[p] if p >= 0 else np.eye(3)) @ r[t, j]
            np.testing.assert_allclose(world_node[j] @ frames[j].T, world_model[j], atol=1e-9)


def _world(gltf: gl.GLTF2, node: int, parent: dict[int, int]) -> np.ndarray:
    n = gltf.nodes[node]
    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(n.rotation or [0, 0, 0, 1]).as_matrix()
    m[:3, 3] = n.translation or [0, 0, 0]
    return _world(gltf, parent[node], parent) @ m if node in parent else m


def test_glb_joints_point_along_their_bones_and_bind_matrices_invert_them(
        make_arm, read_accessor, gltf_validate):
    mesh = make_arm()
    glb = write_glb(mesh)
    gltf = gl.GLTF2.load_from_bytes(glb)
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}
    ibm = read_accessor(gltf, gltf.skins[0].inverseBindMatrices).reshape(-1, 4, 4)
    for j in range(3):
        world = _world(gltf, j, parent)
        np.testing.assert_allclose(world @ ibm[j].T, np.eye(4), atol=1e-6)
        np.testing.assert_allclose(world[:3, 3], mesh.joints[j], atol=1e-6)
        np.testing.assert_allclose(world[:3, 1], [1, 0, 0], atol=1e-6)  # the tube runs +X
    assert gltf.nodes[0].extras["bone_length_m"] == pytest.approx(0.25)
    assert gltf_validate(glb)["issues"]["numErrors"] == 0


def test_presets_name_distinct_bones_and_cover_vrm_required():
    for preset in PRESETS:
        names = [b for b in RETARGET_MAPS[preset].values() if b is not None]
        assert len(names) == len(set(names)), preset
        unmapped = [j for j, b in RETARGET_MAPS[preset].items() if b is None]
        assert not set(unmapped) & set(names)  # a kept Delta name cannot clash with a bone
    assert set(VRM_REQUIRED) <= set(RETARGET_MAPS["vrm"].values())
    assert retarget_map("mixamo")["Hips"] == "mixamorig:Hips"
    assert '"preset": "unity"' in retarget_json("unity")
    with pytest.raises(ValueError, match="unknown retarget preset"):
        retarget_map("fbx")


def test_rig_preset_renames_nodes_and_every_node_carries_the_maps(make_arm):
    base = make_arm()
    mesh = type(base)(**{**base.__dict__, "joint_names": ("Hips", "LowerBack", "Spine")})
    gltf = gl.GLTF2.load_from_bytes(write_glb(mesh, rig="mixamo"))
    assert [n.name for n in gltf.nodes[:3]] == ["mixamorig:Hips", "mixamorig:Spine",
                                                "mixamorig:Spine1"]
    assert gltf.nodes[1].extras["delta_joint"] == "LowerBack"
    assert gltf.nodes[1].extras["retarget"] == {"mixamo": "mixamorig:Spine", "unity": "Spine",
                                                "unreal": "spine_01", "vrm": "spine"}
    assert gltf.asset.extras["rig"]["names"] == "mixamo"


def test_animation_in_bone_frames_keeps_the_skinned_result(make_arm, skin_glb):
    """The glTF skinning of a bone-frame file equals the model's skinning (world-axis
    rotations about the joints)."""
    mesh = make_arm()
    rotations = np.tile([0.0, 0.0, 0.0, 1.0], (1, 3, 1))
    rotations[0, 0] = Rotation.from_euler("y", 30, degrees=True).as_quat()
    rotations[0, 1] = Rotation.from_euler("xz", [40, 50], degrees=True).as_quat()
    glb = write_glb(mesh, animation=Animation(30.0, rotations, np.zeros((1, 3))))
    from delta_core.export.gltf import split_uv_seams
    vertex_index, _, _ = split_uv_seams(mesh.faces, mesh.uv_faces)
    rest = mesh.vertices[vertex_index].astype(np.float64)
    r0 = Rotation.from_quat(rotations[0, 0]).as_matrix()
    r1 = r0 @ Rotation.from_quat(rotations[0, 1]).as_matrix()
    elbow = mesh.joints[1].astype(np.float64)
    lower = rest[:, 0] >= 0.3
    expected = (elbow @ r0.T) + (rest[lower] - elbow) @ r1.T
    np.testing.assert_allclose(skin_glb(glb, 0)[lower], expected, atol=1e-5)
