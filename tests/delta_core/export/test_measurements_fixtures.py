"""Measurements of the fixtures' ground truth: the scan and its rigged avatar.glb (the same
body at base resolution) must agree within the ISO 20685-1 tolerances where the landmarks are
well defined (under-bust is left out: male bodies have no under-bust fold)."""

from __future__ import annotations

import numpy as np
import pygltflib as gl
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from delta_core.export.measurements import measurements

pytestmark = [pytest.mark.fixtures, pytest.mark.slow]

TOLERANCE_M = {"height": 0.004, "inside_leg": 0.004, "shoulder_width": 0.004,
               "arm_length": 0.005, "neck_girth": 0.004, "chest_girth": 0.009,
               "waist_girth": 0.009, "hip_girth": 0.009, "thigh_girth": 0.009}


def skeleton(path) -> tuple[np.ndarray, tuple[str, ...]]:
    gltf = gl.GLTF2.load(str(path))
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}

    def world(i: int) -> np.ndarray:
        node, m = gltf.nodes[i], np.eye(4)
        m[:3, :3] = Rotation.from_quat(node.rotation or [0, 0, 0, 1]).as_matrix()
        m[:3, 3] = node.translation or [0, 0, 0]
        return world(parent[i]) @ m if i in parent else m

    joints = gltf.skins[0].joints
    return np.array([world(j)[:3, 3] for j in joints]), tuple(gltf.nodes[j].name for j in joints)


@pytest.mark.parametrize("name", ["static8-m101", "rotate-f102"])
def test_scan_and_avatar_measure_alike(shared_fixtures, name):
    truth = shared_fixtures / name / "ground_truth"
    joints, names = skeleton(truth / "avatar.glb")
    scan = trimesh.load(truth / "scan.ply", process=False)
    (avatar,) = trimesh.load(truth / "avatar.glb", process=False).geometry.values()
    on_scan = measurements(scan.vertices, scan.faces, joints, names)
    on_avatar = measurements(avatar.vertices, avatar.faces, joints, names)
    stature = {"static8-m101": 1.83, "rotate-f102": 1.64}[name]  # fixtures README
    assert on_scan["height"] == pytest.approx(stature, abs=0.01)
    for key, tolerance in TOLERANCE_M.items():
        assert abs(on_avatar[key] - on_scan[key]) <= tolerance, (key, on_scan[key],
                                                                 on_avatar[key])
