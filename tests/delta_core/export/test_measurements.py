"""Measurements on shapes with known answers: capped cylinders standing in for a body."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from delta_core.errors import FitError
from delta_core.export.measurements import (
    CMU_MB,
    DEFINITIONS,
    _Body,
    horizontal_girth,
    measurements,
)

pytestmark = pytest.mark.unit

SECTIONS = 128
POLYGON = SECTIONS * np.sin(np.pi / SECTIONS) / np.pi  # inscribed polygon / circle perimeter


def cylinder(radius: float, a, b) -> trimesh.Trimesh:
    return trimesh.creation.cylinder(radius=radius, segment=[a, b], sections=SECTIONS)


def stick_body() -> tuple[trimesh.Trimesh, np.ndarray, tuple[str, ...], dict[str, float]]:
    """A body of capped cylinders and a sphere, its cmu_mb-named joints and its measurements
    by construction: trunk r = 15 cm from 0.80 to 1.45 m, legs r = 7 cm, neck r = 5 cm, head
    r = 10 cm on top (1.80 m), arms r = 4 cm at 45 degrees down (shoulder joints at
    x = +-0.2 m, the upper arms reaching 5 cm beyond them into the trunk)."""
    joints = {
        "Hips": (0, 0.85, 0), "LowerBack": (0, 0.95, 0), "Spine": (0, 1.10, 0),
        "Spine1": (0, 1.25, 0), "Neck": (0, 1.45, 0), "Head": (0, 1.60, 0),
        "LeftUpLeg": (0.1, 0.80, 0), "RightUpLeg": (-0.1, 0.80, 0),
        "LeftLeg": (0.1, 0.45, 0), "RightLeg": (-0.1, 0.45, 0),
        "LeftArm": (0.2, 1.40, 0), "RightArm": (-0.2, 1.40, 0),
        "LeftForeArm": (0.4, 1.20, 0), "RightForeArm": (-0.4, 1.20, 0),
        "LeftHand": (0.6, 1.00, 0), "RightHand": (-0.6, 1.00, 0),
    }
    pos = {k: np.array(v, float) for k, v in joints.items()}
    parts = [cylinder(0.15, (0, 0.80, 0), (0, 1.45, 0)), cylinder(0.05, (0, 1.44, 0), (0, 1.61, 0)),
             trimesh.creation.icosphere(subdivisions=4, radius=0.1).apply_translation((0, 1.7, 0))]
    for side in ("Left", "Right"):
        hip = pos[f"{side}UpLeg"]
        parts.append(cylinder(0.07, (hip[0], 0.0, 0), (hip[0], 0.80, 0)))
        shoulder, elbow = pos[f"{side}Arm"], pos[f"{side}ForeArm"]
        parts.append(cylinder(0.04, shoulder + 0.25 * (shoulder - elbow), elbow))
        parts.append(cylinder(0.04, pos[f"{side}ForeArm"], pos[f"{side}Hand"]))
    body = trimesh.util.concatenate(parts)
    top_of_arm = 1.40 + 0.04 * np.sqrt(2)  # the arm's upper side at 45 degrees, above the joint
    acromion = np.array([0.2, top_of_arm, 0.0])
    arm = np.linalg.norm(acromion - pos["LeftForeArm"]) + np.linalg.norm(
        pos["LeftForeArm"] - pos["LeftHand"])
    trunk = 2 * np.pi * 0.15
    expected = {"height": 1.80, "inside_leg": 0.80, "waist_girth": trunk, "hip_girth": trunk,
                "chest_girth": trunk, "underbust_girth": trunk, "neck_girth": 2 * np.pi * 0.05,
                "thigh_girth": 2 * np.pi * 0.07, "shoulder_width": 0.4, "arm_length": arm}
    names = tuple(joints)
    return body, np.array([pos[n] for n in names]), names, expected


def test_girth_of_a_cylinder_is_its_circumference():
    tube = cylinder(0.12, (0, 0, 0), (0, 1, 0))
    girth = horizontal_girth(_Body(tube.vertices, tube.faces), 0.37, np.zeros(2))
    assert girth == pytest.approx(2 * np.pi * 0.12, rel=0.01)
    assert girth == pytest.approx(2 * np.pi * 0.12 * POLYGON, rel=1e-6)


def test_girth_of_an_elliptic_prism_matches_ramanujan():
    tube = cylinder(1.0, (0, 0, 0), (0, 1, 0)).apply_scale((0.16, 1.0, 0.10))
    a, b = 0.16, 0.10
    h = ((a - b) / (a + b)) ** 2
    ramanujan = np.pi * (a + b) * (1 + 3 * h / (10 + np.sqrt(4 - 3 * h)))
    girth = horizontal_girth(_Body(tube.vertices, tube.faces), 0.5, np.zeros(2))
    assert girth == pytest.approx(ramanujan, rel=0.005)


def prism(polygon_xz: np.ndarray, height: float = 1.0) -> trimesh.Trimesh:
    """An open prism along +Y over a closed (N, 2) polygon in the x-z plane."""
    n = len(polygon_xz)
    ring = np.stack([polygon_xz[:, 0], np.zeros(n), polygon_xz[:, 1]], axis=1)
    vertices = np.concatenate([ring, ring + [0, height, 0]])
    k = np.arange(n)
    faces = np.concatenate([np.stack([k, (k + 1) % n, k + n], 1),
                            np.stack([(k + 1) % n, (k + 1) % n + n, k + n], 1)])
    return trimesh.Trimesh(vertices, faces, process=False)


def test_girth_bridges_concavities_like_a_tape():
    """A star-shaped section: the tape (hull) runs over the 8 tips, not into the notches."""
    angles = np.arange(16) * np.pi / 8
    radius = np.where(np.arange(16) % 2 == 0, 0.15, 0.08)
    star = prism(np.stack([radius * np.cos(angles), radius * np.sin(angles)], axis=1))
    girth = horizontal_girth(_Body(star.vertices, star.faces), 0.5, np.zeros(2))
    assert girth == pytest.approx(2 * 8 * 0.15 * np.sin(np.pi / 8), rel=1e-6)


def test_girth_picks_the_loop_around_the_landmark_not_the_arm():
    trunk = cylinder(0.15, (0, 0, 0), (0, 1, 0))
    arm = cylinder(0.04, (0.25, 0, 0), (0.25, 1, 0))
    body = _Body(*_merged(trunk, arm))
    assert horizontal_girth(body, 0.5, np.zeros(2)) == pytest.approx(
        2 * np.pi * 0.15 * POLYGON, rel=1e-6)
    assert horizontal_girth(body, 0.5, np.array([0.25, 0.0])) == pytest.approx(
        2 * np.pi * 0.04 * POLYGON, rel=1e-6)
    assert np.isnan(horizontal_girth(body, 0.5, np.array([0.5, 0.0])))


def test_measurements_of_a_stick_body():
    body, joints, names, expected = stick_body()
    measured = measurements(body.vertices, body.faces, joints, names)
    assert set(measured) == set(DEFINITIONS)
    for name, value in expected.items():
        assert measured[name] == pytest.approx(value, rel=0.01, abs=0.002), name


def test_measurements_do_not_depend_on_uv_seam_duplicates():
    body, joints, names, _ = stick_body()
    # duplicate every vertex of the first half of the faces, as a GLB's seams do
    faces = body.faces.copy()
    half = faces[: len(faces) // 2]
    extra = np.unique(half)
    remap = np.full(len(body.vertices), -1)
    remap[extra] = len(body.vertices) + np.arange(len(extra))
    faces[: len(faces) // 2] = remap[half]
    vertices = np.concatenate([body.vertices, body.vertices[extra]])
    assert measurements(vertices, faces, joints, names) == pytest.approx(
        measurements(body.vertices, body.faces, joints, names))


def test_missing_joints_are_named():
    body, joints, names, _ = stick_body()
    with pytest.raises(FitError, match="LeftHand"):
        measurements(body.vertices, body.faces, joints[:-2], names[:-2])
    assert CMU_MB.wrists == ("LeftHand", "RightHand")


def _merged(*meshes: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    mesh = trimesh.util.concatenate(list(meshes))
    return mesh.vertices, mesh.faces


def test_report_gives_unit_standard_and_landmarks_and_keeps_version_1_fields():
    from delta_core.export.measurements import DEFINITIONS, measurement_report

    report = measurement_report({"waist_girth": 0.71234, "height": 1.6549, "hip_girth": np.nan})
    assert report["format_version"] == 2 and report["unit"] == "m"
    waist = report["measurements"]["waist_girth"]
    assert waist["value"] == 0.7123 and waist["unit"] == "m"
    assert waist["standard"].startswith("ISO 8559-1") and waist["landmarks"]
    assert waist["definition"] == DEFINITIONS["waist_girth"]
    assert report["measurements"]["hip_girth"]["value"] is None
    assert report["values"]["height"] == 1.6549 and report["units"] == "metres"
    assert set(report["definitions"]) == {"waist_girth", "height", "hip_girth"}
